// SPDX-License-Identifier: Apache-2.0
#pragma once

// The editor's frame of the document's world: engine/render's scene_draw builders (the same
// ones `tamp render` uses) with the editor's selection, hover, drag and set-goal state. The
// robot stands at its start pose (id kRobotId); pinned goal placements are ghosts.

#include <QSet>
#include <utility>
#include <vector>

#include "document.h"
#include "render/draw_data.h"
#include "robot/robot_model.h"

namespace ts::widgets {

struct WorldDrawOptions {
    QSet<Id> selected;
    Id hovered = 0;
    QSet<Id> hidden;     ///< not drawn (e.g. entities replaced by an animation)
    QSet<Id> unpickable; ///< drawn but invisible to picking (the dragged entity)
    bool drawRobot = true;
    bool highlightSurfaces = false; ///< tint every support surface (set-goal mode)
    /// Semi-transparent previews of entities at other poses (pinned goal placements).
    std::vector<std::pair<Id, geometry::Pose>> ghosts;
};

/// Appends the world's entities and the robot at its start pose (the model's visuals, or the
/// silhouette without a model) to `out`.
void buildWorldDraw(const world::WorldDocument& world, const robot::RobotModel* robot,
                    const WorldDrawOptions& options, render::DrawData& out);

/// The robot at configuration q: the model's visuals, or the silhouette at q's base pose
/// (q = x, y, yaw, …) without a model or for a q of another size.
void appendRobot(const robot::RobotModel* robot, const Eigen::VectorXd& q, std::uint32_t pickId,
                 std::uint32_t flags, render::DrawData& out);

} // namespace ts::widgets
