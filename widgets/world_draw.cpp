// SPDX-License-Identifier: Apache-2.0
#include "world_draw.h"

#include "render/scene_draw.h"

namespace ts::widgets {

namespace {

std::vector<world::EntityId> entityIds(const QSet<Id>& ids) {
    std::vector<world::EntityId> out;
    for (Id id : ids)
        if (id != kRobotId) out.push_back(toEntityId(id));
    return out;
}

std::uint32_t robotFlags(const WorldDrawOptions& options) {
    std::uint32_t flags = 0;
    if (options.selected.contains(kRobotId)) flags |= render::kSelected;
    if (options.hovered == kRobotId) flags |= render::kHovered;
    if (options.unpickable.contains(kRobotId)) flags |= render::kNoPick;
    return flags;
}

} // namespace

void appendRobot(const robot::RobotModel* robot, const Eigen::VectorXd& q, std::uint32_t pickId,
                 std::uint32_t flags, render::DrawData& out) {
    if (robot != nullptr && q.size() == robot->nq()) {
        render::RobotDrawOptions options;
        options.pickId = pickId;
        options.flags = flags;
        render::addRobot(out, *robot, q, options);
        return;
    }
    const auto entry = [&](int i) { return q.size() > i ? q[i] : 0.0; };
    render::addRobotSilhouette(out, entry(0), entry(1), entry(2), flags, pickId);
}

void buildWorldDraw(const world::WorldDocument& world, const robot::RobotModel* robot,
                    const WorldDrawOptions& options, render::DrawData& out) {
    render::SceneDrawOptions scene;
    scene.selected = entityIds(options.selected);
    if (options.hovered != 0 && options.hovered != kRobotId)
        scene.hovered.push_back(toEntityId(options.hovered));
    scene.hidden = entityIds(options.hidden);
    scene.unpickable = entityIds(options.unpickable);
    scene.highlightSurfaces = options.highlightSurfaces;
    for (const auto& [id, pose] : options.ghosts)
        scene.ghosts.emplace_back(toEntityId(id), pose);
    render::addScene(out, world.scene, scene);
    if (!options.drawRobot || options.hidden.contains(kRobotId)) return;
    const world::RobotStart& start = world.robot;
    const Eigen::VectorXd q = robot != nullptr
                                  ? render::startConfiguration(*robot, start)
                                  : Eigen::VectorXd(Eigen::Vector3d(start.x, start.y, start.yaw));
    appendRobot(robot, q, kRobotId, robotFlags(options), out);
}

} // namespace ts::widgets
