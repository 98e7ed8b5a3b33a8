// SPDX-License-Identifier: Apache-2.0
#include <cstdio>

#include "cli.h"

namespace ts::cli {

CommandSpec benchCollisionCommand() {
    CommandSpec spec;
    spec.name = "collision";
    spec.summary = "collision queries and grid-map build";
    spec.usage = "tamp bench collision [--json]";
    spec.minPositional = 0;
    spec.maxPositional = 0;
    spec.options = {{"json", "", "print one JSON object with the figures"}};
    spec.run = [](const ParsedArgs&) {
        std::fprintf(stderr, "tamp: 'collision' is not available in this build yet\n");
        return int(kExitInternal);
    };
    return spec;
}

}  // namespace ts::cli
