// SPDX-License-Identifier: Apache-2.0
#pragma once

// The `tamp` command-line tool: the command table, exit codes and typed access to parsed
// arguments. Each subcommand lives in its own cmd_*.cpp and is registered in commands.cpp;
// cli.cpp turns the table into a CLI11 parser (options, help, errors).

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/cancel.h"
#include "core/error.h"

namespace ts::cli {

/// The exit-code contract, documented in `tamp --help` and the README.
enum ExitCode : int {
    kExitOk = 0,
    kExitBadInput = 1,   ///< bad input: message names file, line and what was expected
    kExitUnsolvable = 2, ///< the problem was proved unsolvable / the goal unreachable
    kExitLimit = 3,      ///< time, memory or sampling limit reached (gave up: nothing proved)
    kExitCancelled = 4,  ///< cancelled (SIGINT / SIGTERM)
    kExitInternal = 70,  ///< internal error (a bug: please report it)
};

[[nodiscard]] int exitCodeFor(core::ErrorCode code);

struct OptionSpec {
    std::string name;      ///< without the leading "--"
    std::string valueName; ///< empty: a flag without a value
    std::string help;
    bool repeatable = false;
};

class ParsedArgs {
public:
    std::vector<std::string> positional;
    std::map<std::string, std::vector<std::string>> options;

    [[nodiscard]] bool has(const std::string& name) const { return options.contains(name); }
    [[nodiscard]] std::optional<std::string> value(const std::string& name) const;
    [[nodiscard]] std::string valueOr(const std::string& name, const std::string& fallback) const;
    [[nodiscard]] std::vector<std::string> values(const std::string& name) const;
    /// Parses --name as a finite decimal number (no nan, inf, hex or spaces); on a
    /// malformed value prints an error naming the option and returns nullopt.
    [[nodiscard]] std::optional<double> number(const std::string& name, double fallback) const;
    /// A duration or limit in seconds: a finite number >= 0 (--timeout, --time-limit).
    [[nodiscard]] std::optional<double> seconds(const std::string& name, double fallback) const;
    [[nodiscard]] std::optional<long long> integer(const std::string& name,
                                                   long long fallback) const;
};

// The one strict number syntax of the CLI is core::parseFiniteNumber / core::parseSeconds
// (core/parse.h): number() and seconds() above use it.

struct CommandSpec {
    std::string name;
    std::string summary;     ///< one line for `tamp --help`
    std::string usage;       ///< "tamp plan DOMAIN PROBLEM [options]"
    std::string description; ///< a paragraph for `tamp NAME --help`
    int minPositional = 0;
    int maxPositional = 0; ///< -1: unbounded
    std::vector<OptionSpec> options;
    std::vector<CommandSpec> subcommands; ///< `tamp bench NAME`: run gets a non-empty
                                          ///< positional when NAME is none of them
    std::function<int(const ParsedArgs&)> run;
};

/// All subcommands, in the order `tamp --help` lists them.
[[nodiscard]] const std::vector<CommandSpec>& commands();

/// SIGINT/SIGTERM cancel interruptToken() instead of killing the process. Idempotent; main()
/// calls it before anything else, runCli() again.
void installInterruptHandlers();

/// Set by the light `tamp` when it execs tamp-engine with SIGINT/SIGTERM blocked (so that a
/// signal during the engine's dynamic loading waits instead of killing it);
/// installInterruptHandlers() then lifts the block once the handlers are in place.
inline constexpr const char* kInterruptsBlockedEnv = "TS_INTERRUPTS_BLOCKED";

/// Runs the CLI; returns the process exit code. Never throws. A command that succeeded but
/// could not write its standard output exits 1 ("cannot write to standard output").
int runCli(int argc, char** argv);

/// Prints an engine error as one line on stderr and returns its exit code.
int reportError(const std::string& command, const core::Error& error);

/// Cancelled by SIGINT/SIGTERM while a command runs.
[[nodiscard]] core::CancelToken interruptToken();

// Subcommands: each cmd_*.cpp defines its spec (options, help) and its run function.
[[nodiscard]] CommandSpec planCommand();       // cmd_plan.cpp
[[nodiscard]] CommandSpec validateCommand();   // cmd_plan.cpp
[[nodiscard]] CommandSpec checkCommand();      // cmd_check.cpp
[[nodiscard]] CommandSpec solveCommand();      // cmd_solve.cpp
[[nodiscard]] CommandSpec renderCommand();     // cmd_render.cpp
[[nodiscard]] CommandSpec exportPddlCommand(); // cmd_solve.cpp
[[nodiscard]] CommandSpec exportRosCommand();  // cmd_export_ros.cpp

/// `tamp bench NAME` subcommands (bench_*.cpp); every one takes --json and then prints a
/// single JSON object with its figures.
[[nodiscard]] CommandSpec benchPddlCommand();      // bench_pddl.cpp
[[nodiscard]] CommandSpec benchCollisionCommand(); // bench_collision.cpp
[[nodiscard]] CommandSpec benchIkCommand();        // bench_ik.cpp
[[nodiscard]] CommandSpec benchMotionCommand();    // bench_motion.cpp
[[nodiscard]] CommandSpec benchTampCommand();      // bench_tamp.cpp
[[nodiscard]] CommandSpec benchMergeCommand();     // bench_tamp.cpp: bench tamp --jsonl shards
[[nodiscard]] CommandSpec benchRenderCommand();    // bench_render.cpp
[[nodiscard]] const std::vector<CommandSpec>& benchCommands();
/// `tamp bench`: runs one of benchCommands() (bench_command.cpp).
[[nodiscard]] CommandSpec benchCommand();

} // namespace ts::cli
