// SPDX-License-Identifier: Apache-2.0
#include <cstdio>

#include "cli.h"

namespace ts::cli {

CommandSpec solveCommand() {
    CommandSpec spec;
    spec.name = "solve";
    spec.summary = "run the task-and-motion loop on a world";
    spec.usage = "tamp solve WORLD [options]";
    spec.minPositional = 1;
    spec.maxPositional = 1;
    spec.options = {};
    spec.run = [](const ParsedArgs&) {
        std::fprintf(stderr, "tamp: 'solve' is not available in this build yet\n");
        return int(kExitInternal);
    };
    return spec;
}

CommandSpec exportPddlCommand() {
    CommandSpec spec;
    spec.name = "export-pddl";
    spec.summary = "write the PDDL domain and problem of a world";
    spec.usage = "tamp export-pddl WORLD --out DIR [options]";
    spec.minPositional = 1;
    spec.maxPositional = 1;
    spec.options = {};
    spec.run = [](const ParsedArgs&) {
        std::fprintf(stderr, "tamp: 'export-pddl' is not available in this build yet\n");
        return int(kExitInternal);
    };
    return spec;
}

}  // namespace ts::cli
