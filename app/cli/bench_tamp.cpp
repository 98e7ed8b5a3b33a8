// SPDX-License-Identifier: Apache-2.0
#include <cstdio>

#include "cli.h"

namespace ts::cli {

CommandSpec benchTampCommand() {
    CommandSpec spec;
    spec.name = "tamp";
    spec.summary = "the thesis experiments over many seeds";
    spec.usage = "tamp bench tamp [--json]";
    spec.minPositional = 0;
    spec.maxPositional = 0;
    spec.options = {{"json", "", "print one JSON object with the figures"}};
    spec.run = [](const ParsedArgs&) {
        std::fprintf(stderr, "tamp: 'tamp' is not available in this build yet\n");
        return int(kExitInternal);
    };
    return spec;
}

}  // namespace ts::cli
