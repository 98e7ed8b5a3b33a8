// SPDX-License-Identifier: Apache-2.0
#pragma once

// The robot a world is planned with (issue 18): the world file's <robot urdf srdf side> or the
// bundled TIAGo. One path for the CLI (with --robot/--srdf/--package-path over the world's),
// the GUI and the tests.

#include <string>
#include <vector>

#include "core/log.h"
#include "core/result.h"
#include "robot/robot_model.h"
#include "world/world_document.h"

namespace ts::tamp {

/// `description` empty: the bundled TIAGo (loaded once per process, shared). Otherwise its
/// URDF and SRDF (paths resolved against description.baseDir) through
/// robot::tiago::loadCompatible, package:// meshes searched in `packagePath` first. Errors
/// name the file and, for a robot the planner cannot move, every joint that is missing.
[[nodiscard]] core::Result<robot::RobotModelPtr>
worldRobot(const world::RobotDescription& description,
           const std::vector<std::string>& packagePath = {}, const core::LogSink& log = {});

} // namespace ts::tamp
