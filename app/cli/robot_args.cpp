// SPDX-License-Identifier: Apache-2.0
#include "robot_args.h"

#include "robot/robot_files.h"
#include "robot/tiago.h"
#include "world/world_document.h"

namespace ts::cli {

std::vector<OptionSpec> robotOptions() {
    return {
        {"robot", "URDF",
         "plan for this robot description (default: the world's, else the "
         "bundled TIAGo)"},
        {"srdf", "SRDF", "its MoveIt SRDF (groups, named poses, collision pairs)"},
        {"package-path", "DIR", "where package:// meshes are looked for first", true},
    };
}

core::Result<robot::RobotModelPtr> robotFor(const ParsedArgs& args,
                                            const world::WorldDocument* doc) {
    (void)doc;
    robot::RobotFiles files;
    files.urdf = args.valueOr("robot", "");
    files.srdf = args.valueOr("srdf", "");
    files.packagePath = args.values("package-path");
    if (files.urdf.empty()) {
        if (!files.srdf.empty())
            return core::fail(core::badInput("--srdf needs --robot (the bundled TIAGo has its "
                                             "own groups)"));
        return robot::tiago::loadTiago();
    }
    return robot::tiago::loadCompatible(files);
}

} // namespace ts::cli
