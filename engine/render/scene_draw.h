// SPDX-License-Identifier: Apache-2.0
#pragma once

// Builders of DrawData from the world and robot state. The renderer itself knows nothing of
// these types; the GUI and `tamp render` call these, then Renderer::render.
//
// Pick ids: an entity's pick id is its world::EntityId value (never 0); the robot's is
// kRobotPickId.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "geometry/pose.h"
#include "render/draw_data.h"
#include "robot/robot_model.h"
#include "world/scene.h"
#include "world/support.h"
#include "world/world_file.h"

namespace ts::render {

inline constexpr std::uint32_t kRobotPickId = 0xFFFFFFFEu;

[[nodiscard]] inline std::uint32_t pickId(world::EntityId id) {
    return world::toIndex(id);
}
/// The entity with this pick id, if it is one (not the floor, the robot or 0).
[[nodiscard]] inline world::EntityId entityOfPick(std::uint32_t pick) {
    return world::EntityId{pick};
}

[[nodiscard]] Rgba toRgba(const world::Colour& c);

struct SceneDrawOptions {
    std::vector<world::EntityId> selected;
    std::vector<world::EntityId> hovered;
    /// Entities not drawn at their scene pose (e.g. an item drawn attached to the gripper).
    std::vector<world::EntityId> hidden;
    /// Drawn but invisible to picking (kNoPick; the entity being dragged).
    std::vector<world::EntityId> unpickable;
    bool labelItems = false;        ///< a name label above every item
    bool highlightSurfaces = false; ///< tint every support surface, the hovered ones brighter
    /// Previews of entities at other poses (pinned goal placements): kGhost, not pickable.
    std::vector<std::pair<world::EntityId, geometry::Pose>> ghosts;
};

inline constexpr Rgba kSurfaceTint{0.2f, 0.75f, 0.35f, 0.22f};
inline constexpr Rgba kSurfaceHoverTint{0.2f, 0.85f, 0.35f, 0.55f};

/// Appends every entity's shapes at its global pose (pick id = entity id). Furniture and
/// items keep their colours; frames have no shapes and draw nothing.
void addScene(DrawData& data, const world::Scene& scene, const SceneDrawOptions& options = {});

/// A DrawData with the scene and a camera fitted to it from `view`.
[[nodiscard]] DrawData fromScene(const world::Scene& scene, const SceneDrawOptions& options = {},
                                 NamedView view = NamedView::Iso, double aspect = 16.0 / 9.0);

/// One entity's shapes at an arbitrary world pose (a goal placement, an item in the hand).
void addEntityAt(DrawData& data, const world::Entity& entity, const geometry::Pose& world_T_entity,
                 std::uint32_t flags = 0, std::uint32_t pickId = 0);

/// An item held by the robot: drawn at world_T_frame(frame) * frame_T_item.
struct Attachment {
    world::EntityId item{};
    robot::FrameId frame = -1; ///< -1: the model's grasp frame
    geometry::Pose frame_T_item;
};

struct RobotDrawOptions {
    std::uint32_t pickId = kRobotPickId;
    std::uint32_t flags = 0;                     ///< e.g. kGhost for a preview configuration
    Rgba defaultColour{0.7f, 0.7f, 0.72f, 1.0f}; ///< visuals without a material colour
    std::vector<Attachment> attached;
};

/// The robot's visual geometry at configuration q (model.nq() entries), and the attached
/// items (looked up in `scene`, which may be null when nothing is attached). Mesh visuals
/// are imported once per file and cached; ones that fail to load are skipped.
void addRobot(DrawData& data, const robot::RobotModel& model, const Eigen::VectorXd& q,
              const RobotDrawOptions& options = {}, const world::Scene* scene = nullptr);

/// The robot's simplified body (base, torso column, head, upper arm, a nose for the heading)
/// at a base pose: what is drawn when no robot model loads.
void addRobotSilhouette(DrawData& data, double x, double y, double yaw, std::uint32_t flags = 0,
                        std::uint32_t pickId = kRobotPickId);

/// The world pose of every robot frame at q (for attachments and end-effector paths).
[[nodiscard]] std::vector<Eigen::Isometry3d> robotFramePoses(const robot::RobotModel& model,
                                                             const Eigen::VectorXd& q);

/// A support surface highlighted (on hover).
void addSurfaceHighlight(DrawData& data, const world::Scene& scene,
                         const world::SurfaceRef& surface,
                         const Rgba& colour = {0.2f, 0.8f, 0.35f, 0.35f});

/// A learned (block blocker blocked) fact: an arrow from the top of the blocking item to the
/// top of the blocked one, labelled (default label: "block <blocker> <blocked>").
void addBlockArrow(DrawData& data, const world::Scene& scene, world::EntityId blocker,
                   world::EntityId blocked, std::string label = {});

/// A base path (x, y, yaw) as a polyline just above the floor.
void addBasePath(DrawData& data, const std::vector<Eigen::Vector3d>& xyYaw,
                 const Rgba& colour = {0.1f, 0.45f, 0.95f, 1.0f});

/// An end-effector path: the world position of `frame` along a joint path.
void addFramePath(DrawData& data, const robot::RobotModel& model,
                  const std::vector<Eigen::VectorXd>& path, robot::FrameId frame,
                  const Rgba& colour = {0.95f, 0.55f, 0.1f, 1.0f});

/// The robot's configuration at a world's start: base pose from `start`, arm in the named
/// pose start.armPose (or "home" when empty or unknown), everything else neutral.
[[nodiscard]] Eigen::VectorXd startConfiguration(const robot::RobotModel& model,
                                                 const world::RobotStart& start);

/// A whole world document as `tamp render` shows it: the scene, the robot (when given) at
/// the start configuration, and a camera fitted to both from `view`.
[[nodiscard]] DrawData fromWorld(const world::WorldDocument& doc, const robot::RobotModel* robot,
                                 NamedView view = NamedView::Iso, double aspect = 16.0 / 9.0);

} // namespace ts::render
