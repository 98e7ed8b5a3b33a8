// SPDX-License-Identifier: Apache-2.0
#include <cstdio>

#include "cli.h"

namespace ts::cli {

CommandSpec checkCommand() {
    CommandSpec spec;
    spec.name = "check";
    spec.summary = "load a world and report entities, surfaces, collisions";
    spec.usage = "tamp check WORLD";
    spec.minPositional = 1;
    spec.maxPositional = 1;
    spec.options = {};
    spec.run = [](const ParsedArgs&) {
        std::fprintf(stderr, "tamp: 'check' is not available in this build yet\n");
        return int(kExitInternal);
    };
    return spec;
}

}  // namespace ts::cli
