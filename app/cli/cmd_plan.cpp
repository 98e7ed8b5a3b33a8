// SPDX-License-Identifier: Apache-2.0
#include <cstdio>

#include "cli.h"

namespace ts::cli {

CommandSpec planCommand() {
    CommandSpec spec;
    spec.name = "plan";
    spec.summary = "solve a PDDL problem with the FF-style or optimal planner";
    spec.usage = "tamp plan DOMAIN PROBLEM [options]";
    spec.minPositional = 2;
    spec.maxPositional = 2;
    spec.options = {};
    spec.run = [](const ParsedArgs&) {
        std::fprintf(stderr, "tamp: 'plan' is not available in this build yet\n");
        return int(kExitInternal);
    };
    return spec;
}

CommandSpec validateCommand() {
    CommandSpec spec;
    spec.name = "validate";
    spec.summary = "check a plan against a PDDL domain and problem";
    spec.usage = "tamp validate DOMAIN PROBLEM PLAN";
    spec.minPositional = 3;
    spec.maxPositional = 3;
    spec.options = {};
    spec.run = [](const ParsedArgs&) {
        std::fprintf(stderr, "tamp: 'validate' is not available in this build yet\n");
        return int(kExitInternal);
    };
    return spec;
}

}  // namespace ts::cli
