// SPDX-License-Identifier: Apache-2.0
#include <cstdio>

#include "cli.h"

namespace ts::cli {

CommandSpec benchPddlCommand() {
    CommandSpec spec;
    spec.name = "pddl";
    spec.summary = "task planners over a PDDL suite";
    spec.usage = "tamp bench pddl [--suite DIR] [--json]";
    spec.minPositional = 0;
    spec.maxPositional = 0;
    spec.options = {{"json", "", "print one JSON object with the figures"}};
    spec.run = [](const ParsedArgs&) {
        std::fprintf(stderr, "tamp: 'pddl' is not available in this build yet\n");
        return int(kExitInternal);
    };
    return spec;
}

}  // namespace ts::cli
