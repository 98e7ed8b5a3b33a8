// SPDX-License-Identifier: Apache-2.0
#pragma once

// Shared by `tamp render` and `tamp bench render`: size parsing and world → draw data.

#include <optional>
#include <string>
#include <utility>

#include <memory>

#include "render/camera.h"
#include "render/draw_data.h"
#include "render/offscreen_context.h"
#include "render/renderer.h"
#include "robot/robot_model.h"
#include "tamp/execution_record.h"
#include "world/world_file.h"

namespace ts::cli {

/// "1280x720" → (1280, 720); nullopt (after printing why) when malformed or out of range.
[[nodiscard]] std::optional<std::pair<int, int>> parseImageSize(const std::string& command,
                                                                const std::string& text);

/// What `tamp render` draws besides the scene.
struct WorldRenderOptions {
    bool withRobot = true;
    bool labels = false; ///< a name label above every item
    bool shadows = true;
    bool grid = true;
    render::NamedView view = render::NamedView::Iso;
};

/// An OSMesa context and a renderer on it (members in that order, so the renderer goes first).
struct OffscreenRenderer {
    std::unique_ptr<render::OffscreenContext> context;
    std::unique_ptr<render::Renderer> renderer;
};

/// Creates both; nullopt after printing why ("tamp <command>: cannot ...").
[[nodiscard]] std::optional<OffscreenRenderer>
makeOffscreenRenderer(const std::string& command, int width, int height, int samples);

/// The world as `tamp render` shows it: at the start, or (with a record and the robot model)
/// at time t of the recorded run: robot configuration, items where they were (resting or in
/// the gripper), the run's base path and the block facts learned by t. The camera is fitted
/// to the result from options.view at `aspect`. `unknownItems` counts attachment events
/// naming items the world lacks.
[[nodiscard]] render::DrawData worldDrawData(const world::WorldDocument& doc,
                                             const robot::RobotModel* model,
                                             const tamp::ExecutionRecord* record, double t,
                                             double aspect, const WorldRenderOptions& options = {},
                                             int* unknownItems = nullptr);

} // namespace ts::cli
