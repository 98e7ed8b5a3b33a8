// SPDX-License-Identifier: Apache-2.0
// `tamp bench NAME`: one subcommand per entry of benchCommands() (commands.cpp in
// tamp-engine, commands_light.cpp in the light tamp).
#include <cstdio>

#include "cli.h"

namespace ts::cli {

CommandSpec benchCommand() {
    CommandSpec spec;
    spec.name = "bench";
    spec.summary = "run a benchmark: pddl, collision, ik, motion, tamp, render (merge: shards)";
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

} // namespace ts::cli
