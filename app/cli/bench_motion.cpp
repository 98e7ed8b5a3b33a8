// SPDX-License-Identifier: Apache-2.0
#include <cstdio>

#include "cli.h"

namespace ts::cli {

CommandSpec benchMotionCommand() {
    CommandSpec spec;
    spec.name = "motion";
    spec.summary = "arm and base motion planning";
    spec.usage = "tamp bench motion [--json]";
    spec.minPositional = 0;
    spec.maxPositional = 0;
    spec.options = {{"json", "", "print one JSON object with the figures"}};
    spec.run = [](const ParsedArgs&) {
        std::fprintf(stderr, "tamp: 'motion' is not available in this build yet\n");
        return int(kExitInternal);
    };
    return spec;
}

}  // namespace ts::cli
