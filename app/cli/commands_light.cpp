// SPDX-License-Identifier: Apache-2.0
// The command table of the light `tamp` (CMakeLists.txt): plan, validate and bench pddl run
// here; the geometric commands are listed for `tamp --help` and run by tamp-engine, which
// main_light.cpp execs before this table is consulted. A CLI test checks that `tamp --help`
// and `tamp-engine --help` print the same text, so these summaries cannot drift from the
// commands' own (cmd_check.cpp, cmd_solve.cpp, cmd_render.cpp).
#include <cstdio>
#include <string>
#include <utility>

#include "cli.h"

namespace ts::cli {
namespace {

CommandSpec inEngine(std::string name, std::string summary) {
    CommandSpec spec;
    spec.name = name;
    spec.summary = std::move(summary);
    spec.usage = "tamp " + name + " ...";
    spec.maxPositional = -1;
    spec.run = [name](const ParsedArgs&) {
        std::fprintf(stderr, "tamp %s: internal error: this command runs in tamp-engine\n",
                     name.c_str());
        return int(kExitInternal);
    };
    return spec;
}

} // namespace

const std::vector<CommandSpec>& benchCommands() {
    static const std::vector<CommandSpec> list{benchPddlCommand()};
    return list;
}

const std::vector<CommandSpec>& commands() {
    static const std::vector<CommandSpec> list{
        planCommand(),
        validateCommand(),
        inEngine("check", "load a world and report entities, surfaces, collisions"),
        inEngine("solve", "run the task-and-motion loop on a world"),
        inEngine("render", "render a world (or a moment of a run) to PNG off-screen"),
        inEngine("export-pddl", "write the PDDL domain and problem of a world"),
        inEngine("export-ros", "write a run's motions as ROS 2 trajectories and paths"),
        benchCommand(),
    };
    return list;
}

} // namespace ts::cli
