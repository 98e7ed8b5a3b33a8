// SPDX-License-Identifier: Apache-2.0
#include <cstdio>

#include "cli.h"

namespace ts::cli {

CommandSpec benchIkCommand() {
    CommandSpec spec;
    spec.name = "ik";
    spec.summary = "inverse kinematics success and speed";
    spec.usage = "tamp bench ik [--json]";
    spec.minPositional = 0;
    spec.maxPositional = 0;
    spec.options = {{"json", "", "print one JSON object with the figures"}};
    spec.run = [](const ParsedArgs&) {
        std::fprintf(stderr, "tamp: 'ik' is not available in this build yet\n");
        return int(kExitInternal);
    };
    return spec;
}

}  // namespace ts::cli
