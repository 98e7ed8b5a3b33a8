// SPDX-License-Identifier: Apache-2.0
#include <cstdio>

#include "cli.h"

namespace ts::cli {

CommandSpec renderCommand() {
    CommandSpec spec;
    spec.name = "render";
    spec.summary = "render a world (or a moment of a run) to PNG off-screen";
    spec.usage = "tamp render WORLD --out FILE.png [options]";
    spec.minPositional = 1;
    spec.maxPositional = 1;
    spec.options = {};
    spec.run = [](const ParsedArgs&) {
        std::fprintf(stderr, "tamp: 'render' is not available in this build yet\n");
        return int(kExitInternal);
    };
    return spec;
}

}  // namespace ts::cli
