// SPDX-License-Identifier: Apache-2.0
#pragma once

// One path from robot description files to a RobotModel: URDF (with its meshes), optional SRDF,
// the model options. For the world file's <robot urdf= srdf=>, the CLI's --robot/--srdf/
// --package-path and the GUI's File ▸ Robot (issue 18).

#include <string>
#include <vector>

#include "core/log.h"
#include "core/result.h"
#include "robot/robot_model.h"
#include "robot/urdf.h"

namespace ts::robot {

struct RobotFiles {
    std::string urdf;                     ///< required
    std::string srdf;                     ///< optional: groups, named poses, collision pairs
    std::vector<std::string> packagePath; ///< extra package folders (--package-path)
    /// "right" or "left": the arm to plan with on a two-armed robot (world file <robot side>);
    /// empty: the robot's only arm. Used by tiago::loadCompatible.
    std::string armSide;
};

/// Loads the URDF (UrdfOptions from `urdfOptions`, with files.packagePath added in front),
/// applies the SRDF when given (applySrdf over `options`), and builds the model. Errors carry
/// the file they are about.
[[nodiscard]] core::Result<RobotModelPtr> loadRobot(const RobotFiles& files,
                                                    ModelOptions options = {},
                                                    UrdfOptions urdfOptions = {},
                                                    const core::LogSink& log = {});

} // namespace ts::robot
