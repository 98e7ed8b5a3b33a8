// SPDX-License-Identifier: Apache-2.0
// `tamp bench NAME`: dispatches to the benchmarks of benchCommands() (commands.cpp in
// tamp-engine, commands_light.cpp in the light tamp).
#include <cstdio>

#include "cli.h"

namespace ts::cli {

CommandSpec benchCommand() {
    CommandSpec spec;
    spec.name = "bench";
    spec.summary = "run a benchmark: pddl, collision, ik, motion, tamp, render";
    spec.usage = "tamp bench NAME [options] [--json]";
    spec.description = "Benchmarks print a table, or with --json one JSON object with their "
                       "figures. `tamp bench NAME --help` lists each one's options.\n\nBenchmarks:";
    for (const auto& b : benchCommands())
        spec.description += "\n  " + b.name + ": " + b.summary;
    spec.minPositional = 1;
    spec.maxPositional = -1;
    spec.run = [](const ParsedArgs& raw) {
        const std::string& name = raw.positional.front();
        for (const auto& b : benchCommands()) {
            if (b.name != name) continue;
            std::vector<std::string> rest(raw.positional.begin() + 1, raw.positional.end());
            for (const auto& a : rest)
                if (a == "--help" || a == "-h") {
                    std::fputs(commandHelp(b).c_str(), stdout);
                    return int(kExitOk);
                }
            auto parsed = parseArgs(b, rest);
            if (!parsed) return int(kExitBadInput);
            return b.run(*parsed);
        }
        std::fprintf(stderr, "tamp bench: unknown benchmark '%s' (see 'tamp bench --help')\n",
                     name.c_str());
        return int(kExitBadInput);
    };
    return spec;
}

} // namespace ts::cli
