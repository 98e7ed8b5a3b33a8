// SPDX-License-Identifier: Apache-2.0
#include "tamp/world_robot.h"

#include "robot/tiago.h"

namespace ts::tamp {

core::Result<robot::RobotModelPtr> worldRobot(const world::RobotDescription& description,
                                              const std::vector<std::string>& packagePath,
                                              const core::LogSink& log) {
    if (description.empty()) {
        if (!description.srdf.empty() || !description.side.empty())
            return core::fail(core::badInput(
                "an SRDF or an arm side needs a URDF (the bundled TIAGo has its own)"));
        static const core::Result<robot::RobotModelPtr> bundled = robot::tiago::loadTiago();
        return bundled;
    }
    robot::RobotFiles files;
    files.urdf = description.path(description.urdf);
    files.srdf = description.path(description.srdf);
    files.packagePath = packagePath;
    files.armSide = description.side;
    return robot::tiago::loadCompatible(files, log);
}

} // namespace ts::tamp
