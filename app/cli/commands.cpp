// SPDX-License-Identifier: Apache-2.0
#include "cli.h"

namespace ts::cli {

const std::vector<CommandSpec>& benchCommands() {
    static const std::vector<CommandSpec> list = [] {
        std::vector<CommandSpec> v{
            benchPddlCommand(), benchCollisionCommand(), benchIkCommand(),   benchMotionCommand(),
            benchTampCommand(), benchRenderCommand(),    benchMergeCommand()};
        for (auto& b : v) {
            b.name = b.name.empty() ? "?" : b.name;
            b.usage = b.usage.empty() ? "tamp bench " + b.name + " [--json]" : b.usage;
        }
        return v;
    }();
    return list;
}

const std::vector<CommandSpec>& commands() {
    static const std::vector<CommandSpec> list{
        planCommand(),   validateCommand(),   checkCommand(),     solveCommand(),
        renderCommand(), exportPddlCommand(), exportRosCommand(), benchCommand(),
    };
    return list;
}

} // namespace ts::cli
