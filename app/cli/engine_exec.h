// SPDX-License-Identifier: Apache-2.0
#pragma once

// The light `tamp` front end and the `tamp-engine` executable behind it (CMakeLists.txt):
// which commands the engine answers, where it is, and the hand-over (exec, so exit codes,
// signals, standard streams and the working directory stay the caller's).

#include <string>
#include <vector>

namespace ts::cli {

/// True when `args` (argv without argv[0]) name a command the light front end does not link:
/// check, solve, render, export-pddl, `bench` with any benchmark but pddl (and `bench` alone
/// or `bench --help`, whose list names them all).
[[nodiscard]] bool runsInEngine(const std::vector<std::string>& args);

/// tamp-engine next to this executable (the build tree), or in ../libexec/tamp-studio
/// relative to its folder (an installed prefix). Empty when neither exists.
[[nodiscard]] std::string enginePath();

/// The light `tamp` that belongs with this executable: itself when it is the light one,
/// else next to it (build tree) or ../../../bin/tamp from libexec. Empty when not found.
[[nodiscard]] std::string frontEndPath();

/// Replaces this process by tamp-engine with the same argv. Returns only on failure, after
/// printing why, with the internal-error exit code.
int execEngine(char** argv);

} // namespace ts::cli
