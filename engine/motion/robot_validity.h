// SPDX-License-Identifier: Apache-2.0
#pragma once

// The arm planner's validity checker for a real robot: the RobotModel's collision geometry is
// mirrored into a CollisionWorld (group kRobotGroup, owner = link index) and posed by forward
// kinematics for each checked configuration of the planned joints (the rest of the
// configuration, base pose included, stays fixed). Checks the robot against the scene and
// itself, and an attached (grasped) object against the scene and the robot, with a per-query
// blacklist (thesis 6.1.1: the grasped object is blacklisted against the gripper tips).
//
// Self-collision: when the model lists its checked pairs (RobotModel::selfCollisionPairs,
// TIAGo's from tiago.md section 5) exactly those are checked. Otherwise pairs are allowed
// the way MoveIt's setup assistant does it: links joined by
// a joint (or rigidly through fixed joints), pairs in contact at the neutral configuration or
// at one of the model's named configurations (collision-free on the real robot, so a contact
// there means two approximating primitives overlap), and pairs in contact in nearly every
// random configuration.

#include <memory>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "collision/collision_world.h"
#include "core/result.h"
#include "geometry/pose.h"
#include "geometry/shape.h"
#include "motion/joint_space.h"
#include "motion/state_validity.h"
#include "robot/robot_model.h"

namespace ts::motion {

struct RobotValidityOptions {
    int selfCollisionSamples = 300; ///< random configurations for the "always" rule
    double alwaysFraction = 0.95;   ///< pairs colliding this often are allowed
    std::uint64_t samplingSeed = 0x7a11;
};

class RobotValidity final : public StateValidity {
public:
    /// `fullQ`: the whole configuration (model.nq() entries) with the fixed joints' values;
    /// `planned`: configuration indices the planner moves (e.g. tiago::kArmTorsoIndices).
    /// The robot's shapes are added to `world`, which must outlive this object; they are
    /// removed again by the destructor. Meshes in the robot description are skipped.
    [[nodiscard]] static core::Result<std::unique_ptr<RobotValidity>>
    create(robot::RobotModelPtr model, collision::CollisionWorld& world, Eigen::VectorXd fullQ,
           std::vector<int> planned, const RobotValidityOptions& options = {});
    ~RobotValidity() override;
    RobotValidity(const RobotValidity&) = delete;
    RobotValidity& operator=(const RobotValidity&) = delete;

    /// Names, limits and velocity limits of the planned joints, from the model.
    [[nodiscard]] JointSpace jointSpace() const;
    /// Values of the planned joints within a full configuration.
    [[nodiscard]] JointVector plannedPart(const Eigen::VectorXd& fullQ) const;
    /// A full configuration: the fixed part with the planned joints set to q.
    [[nodiscard]] Eigen::VectorXd fullConfiguration(std::span<const double> q) const;
    /// Replaces the fixed part (e.g. after the base moved).
    void setFixedConfiguration(const Eigen::VectorXd& fullQ);

    /// Attaches an object rigidly to `frame` at frame_T_object (a grasp). Contacts between it
    /// and the links rigidly joined to `frame` or listed in `touchingLinks` (the fingers) are
    /// allowed. One object at a time; attaching again
    /// replaces it.
    void attach(const geometry::Shape& shape, robot::FrameId frame,
                const geometry::Pose& frame_T_object, std::string name,
                std::vector<robot::FrameId> touchingLinks);
    void detach();
    [[nodiscard]] std::optional<collision::ObjectId> attached() const { return attached_; }

    /// Objects left out of every check until changed (e.g. the item being grasped).
    void setBlacklist(std::vector<collision::ObjectId> ignored) { blacklist_ = std::move(ignored); }

    [[nodiscard]] bool valid(std::span<const double> q) override;
    [[nodiscard]] std::optional<CollidingPair> explain(std::span<const double> q) override;

    [[nodiscard]] std::size_t robotObjectCount() const { return objects_.size(); }
    [[nodiscard]] std::size_t allowedSelfPairs() const { return allowedSelf_; }
    [[nodiscard]] std::size_t skippedMeshes() const { return skippedMeshes_; }

private:
    RobotValidity(robot::RobotModelPtr model, collision::CollisionWorld& world);
    void place(std::span<const double> q);
    void computeAllowedSelfCollisions(const RobotValidityOptions& options);
    [[nodiscard]] collision::QueryFilter filter() const;

    struct RobotObject {
        collision::ObjectId id;
        robot::FrameId link;
        Eigen::Isometry3d link_T_shape;
        bool moving = false; ///< moved by a planned joint
    };
    /// Poses every object (all = false: only those the planned joints move).
    void placeObjects(bool all);
    robot::RobotModelPtr model_;
    collision::CollisionWorld* world_;
    robot::KinematicsData kin_;
    Eigen::VectorXd q_;
    std::vector<int> planned_;
    std::vector<RobotObject> objects_;
    std::optional<collision::ObjectId> attached_;
    robot::FrameId attachedFrame_ = -1;
    Eigen::Isometry3d frame_T_attached_ = Eigen::Isometry3d::Identity();
    std::vector<collision::ObjectId> attachedAllowed_;
    std::vector<collision::ObjectId> blacklist_;
    std::size_t allowedSelf_ = 0;
    std::size_t skippedMeshes_ = 0;
    std::vector<char> movedFrames_; // [link]: moved by a planned joint
};

} // namespace ts::motion
