// SPDX-License-Identifier: Apache-2.0
#pragma once

// Turns the document's world into render::DrawData: one draw item per entity shape (picking
// id = entity id), the robot's start pose as a simplified TIAGo silhouette (id kRobotId),
// selection/hover flags, support-surface highlights and goal ghosts.

#include <QSet>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "document.h"
#include "render/draw_data.h"

namespace ts::widgets {

class RobotDrawer;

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

/// Caches converted meshes by their TriangleMesh identity so the renderer's own cache hits.
class WorldDrawBuilder {
public:
    void build(const world::WorldDocument& world, const WorldDrawOptions& options,
               render::DrawData& out);
    /// Draw items for one entity's shapes at its current world pose.
    void appendEntity(const world::Scene& scene, const world::Entity& e, std::uint32_t flags,
                      render::DrawData& out, const geometry::Pose* world_T_entity = nullptr,
                      float alpha = 1.0f);

    /// Draws the robot with this drawer (owned elsewhere); the silhouette when unset.
    void setRobotDrawer(RobotDrawer* drawer) { robot_ = drawer; }

private:
    RobotDrawer* robot_ = nullptr;
    std::shared_ptr<const render::MeshData> meshFor(const geometry::Mesh& mesh);
    std::map<const geometry::TriangleMesh*, std::shared_ptr<const render::MeshData>> meshes_;
};

/// The robot's simplified body at a base pose: base, torso column, head, upper-arm segment.
void appendRobotSilhouette(double x, double y, double yaw, std::uint32_t flags,
                           render::DrawData& out, float alpha = 1.0f);

} // namespace ts::widgets

namespace ts::robot {
class RobotModel;
struct KinematicsData;
} // namespace ts::robot

namespace ts::widgets {

/// Draws the TIAGo from its URDF visuals at a configuration (forward kinematics). Falls back
/// to the silhouette when the model does not load.
class RobotDrawer {
public:
    RobotDrawer();
    ~RobotDrawer();
    [[nodiscard]] bool loaded() const { return model_ != nullptr; }
    [[nodiscard]] int nq() const;
    /// The model's configuration for the start pose: base set, the named arm pose (or home).
    [[nodiscard]] Eigen::VectorXd startConfiguration(const world::RobotStart& start) const;
    /// Index of a joint in q, -1 when unknown.
    [[nodiscard]] int qIndex(const std::string& joint) const;
    void append(const Eigen::VectorXd& q, std::uint32_t pickId, std::uint32_t flags,
                render::DrawData& out, float alpha = 1.0f);
    /// World pose of the grasp frame at q (identity when unknown).
    [[nodiscard]] Eigen::Isometry3d graspPose(const Eigen::VectorXd& q);

private:
    std::shared_ptr<const robot::RobotModel> model_;
    std::unique_ptr<robot::KinematicsData> data_;
};

} // namespace ts::widgets
