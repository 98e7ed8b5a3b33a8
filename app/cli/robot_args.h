// SPDX-License-Identifier: Apache-2.0
#pragma once

// The robot a command plans for or exports: --robot URDF [--srdf SRDF] [--package-path DIR]...
// over the world file's <robot urdf= srdf=>, else the bundled TIAGo (issue 18).

#include <vector>

#include "cli.h"
#include "core/log.h"
#include "core/result.h"
#include "robot/robot_model.h"

namespace ts::world {
struct WorldDocument;
}

namespace ts::cli {

/// --robot, --srdf and --package-path, for the commands that load a robot.
[[nodiscard]] std::vector<OptionSpec> robotOptions();

/// The robot for `args` and the world (null: none loaded): --robot replaces the world's
/// <robot urdf srdf side>; --srdf and --package-path without --robot apply to the world's
/// URDF; an SRDF without any URDF is bad input. A user's URDF must provide the joints the
/// planner moves (robot::tiago::loadCompatible). URDF warnings and notes go to `log`.
[[nodiscard]] core::Result<robot::RobotModelPtr>
robotFor(const ParsedArgs& args, const world::WorldDocument* doc,
         const core::LogSink& log = core::LogSink::stderrSink(core::LogLevel::Warning));

} // namespace ts::cli
