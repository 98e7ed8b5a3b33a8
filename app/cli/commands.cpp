// SPDX-License-Identifier: Apache-2.0
#include <cstdio>

#include "cli.h"

namespace ts::cli {
namespace {

CommandSpec benchCommand() {
    CommandSpec spec;
    spec.name = "bench";
    spec.summary = "run a benchmark: pddl, collision, ik, motion, tamp, render";
    spec.usage = "tamp bench NAME [options] [--json]";
    spec.description = "Benchmarks print a table, or with --json one JSON object with their "
                       "figures. `tamp bench NAME --help` lists each one's options.";
    spec.minPositional = 1;
    spec.maxPositional = -1;
    spec.subcommands = benchCommands();
    spec.run = [](const ParsedArgs& args) {
        // Reached only when NAME is none of the benchmarks.
        std::fprintf(stderr, "tamp bench: unknown benchmark '%s' (see 'tamp bench --help')\n",
                     args.positional.front().c_str());
        return int(kExitBadInput);
    };
    return spec;
}

} // namespace

const std::vector<CommandSpec>& benchCommands() {
    static const std::vector<CommandSpec> list = [] {
        std::vector<CommandSpec> v{benchPddlCommand(), benchCollisionCommand(),
                                   benchIkCommand(),   benchMotionCommand(),
                                   benchTampCommand(), benchRenderCommand()};
        for (auto& b : v) {
            b.name = b.name.empty() ? "?" : b.name;
            b.usage = b.usage.empty() ? "tamp bench " + b.name + " [--json]" : b.usage;
        }
        return v;
    }();
    return list;
}

const std::vector<CommandSpec>& commands() {
    static const std::vector<CommandSpec> list{
        planCommand(),   validateCommand(),   checkCommand(), solveCommand(),
        renderCommand(), exportPddlCommand(), benchCommand(),
    };
    return list;
}

} // namespace ts::cli
