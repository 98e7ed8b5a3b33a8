// SPDX-License-Identifier: Apache-2.0
#pragma once

// The robot's collision primitives inside a CollisionWorld: one object per <collision>
// element (group kRobotGroup, owner = link index), placed from a configuration. Self-collision
// tests only the checked link pairs (the rest go into the world's allowed-collision matrix),
// and an attached object (group kAttachedGroup) moves rigidly with a robot frame.
//
// It is also the IK's DistanceQuery: signed distances of every robot link to the scene,
// to the attached object and between checked link pairs. Obstacle keys are the scene
// objects' ObjectInfo::owner (world::EntityId for SceneCollision).

#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "collision/collision_world.h"
#include "core/log.h"
#include "ik/ik_solver.h"
#include "robot/robot_model.h"

namespace ts::ik {

struct RobotCollisionOptions {
    /// Link-name pairs the self-collision check tests; empty: the model's
    /// RobotModel::selfCollisionPairs() (TIAGo: tiago::selfCollisionPairs()), or, when the
    /// model has none, every pair of links with geometry except those rigidly connected or
    /// adjacent (through geometry-less links).
    std::vector<std::pair<std::string, std::string>> checkedPairs;
    bool selfCollision = true;
    double padding = 0.0; ///< m added to every primitive (sphere/capsule/cylinder radius, box)
};

class RobotCollision final : public DistanceQuery {
public:
    /// Adds the link primitives to `world` (which must outlive this object); removes them in
    /// the destructor. Meshes are imported (their convex hull collides); a mesh that fails to
    /// load is skipped with a warning on `log`.
    RobotCollision(robot::RobotModelPtr model, collision::CollisionWorld& world,
                   RobotCollisionOptions options = {}, const core::LogSink& log = {});
    ~RobotCollision() override;
    RobotCollision(const RobotCollision&) = delete;
    RobotCollision& operator=(const RobotCollision&) = delete;

    /// Runs FK and moves the link objects (and the attached object).
    void setConfiguration(const Eigen::VectorXd& q);
    /// Moves the link objects to poses already computed by forwardKinematics.
    void update(const robot::KinematicsData& kin);
    [[nodiscard]] const robot::KinematicsData& kinematics() const { return kin_; }

    /// Any checked robot-robot pair penetrating at the current configuration.
    [[nodiscard]] bool selfCollision() const;
    [[nodiscard]] std::vector<std::pair<robot::FrameId, robot::FrameId>> selfContacts() const;
    /// Robot (links or attached object) against the scene, ignoring `ignore` scene objects.
    [[nodiscard]] bool sceneCollision(std::span<const collision::ObjectId> ignore = {}) const;
    /// Scene obstacle keys the robot penetrates at the current configuration.
    [[nodiscard]] std::vector<ObstacleKey> collidingObstacles() const;

    /// Attaches `shape` rigidly to `frame` at frame_T_object (e.g. the grasped item at the
    /// grasp frame). Contacts with the links of the hand's rigid body and the fingers are
    /// allowed. Replaces any attached object. `key` names it in distances.
    collision::ObjectId attach(const geometry::Shape& shape, robot::FrameId frame,
                               const Eigen::Isometry3d& frame_T_object, ObstacleKey key,
                               std::string name);
    void detach();
    [[nodiscard]] std::optional<collision::ObjectId> attached() const { return attached_; }

    /// Robot objects of a link; the link of a robot object (-1 if not one of ours).
    [[nodiscard]] const std::vector<collision::ObjectId>& objectsOf(robot::FrameId link) const;
    [[nodiscard]] robot::FrameId linkOf(collision::ObjectId object) const;
    [[nodiscard]] bool pairChecked(robot::FrameId a, robot::FrameId b) const;
    [[nodiscard]] collision::CollisionWorld& world() { return *world_; }

    // DistanceQuery
    void distances(const robot::KinematicsData& kin, double margin,
                   std::span<const char> movingLinks, std::vector<LinkContact>& out) override;
    [[nodiscard]] std::string obstacleName(ObstacleKey key) const override;

private:
    struct Part {
        collision::ObjectId id;
        robot::FrameId link;
        Eigen::Isometry3d link_T_shape;
    };
    void addLinkShapes(const core::LogSink& log);
    void configurePairs();

    robot::RobotModelPtr model_;
    collision::CollisionWorld* world_;
    RobotCollisionOptions options_;
    robot::KinematicsData kin_;
    std::vector<Part> parts_;
    std::vector<std::vector<collision::ObjectId>> linkObjects_;
    std::unordered_map<std::uint32_t, robot::FrameId> linkOfObject_;
    std::vector<std::vector<char>> checked_; // [link][link]
    std::optional<collision::ObjectId> attached_;
    robot::FrameId attachedFrame_ = -1;
    Eigen::Isometry3d frame_T_attached_ = Eigen::Isometry3d::Identity();
    ObstacleKey attachedKey_ = 0;
    std::string attachedName_;
};

} // namespace ts::ik
