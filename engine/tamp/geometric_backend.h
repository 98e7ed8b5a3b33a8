// SPDX-License-Identifier: Apache-2.0
#pragma once

// The real executors (thesis section 6.1) over the world, robot, collision, IK, motion and
// navigation modules, behind the loop's Backend interface.
//
// pick: grasp candidates around the item (side grasps from 8 directions, a top grasp when
// allowed), ordered by how squarely they face the robot → IK: arm+torso from the current
// base first, then whole-body (the base moves; "IK with base") → the base drives there on
// the grid → RRTConnect to the grasp configuration → Catmull-Rom timing → the item is
// blacklisted against the fingers, then attached to the gripper → RRT back to the first
// reachable carrying configuration (the set of up positions). Among candidates that all
// collide, the one with the fewest colliding items is reported.
// place: the same with the held item's grasp transform and a few yaw variants of the
// target; the release resets the blacklist.
//
// Owns its own copy of the world; not thread-safe (one per worker thread).

#include <memory>
#include <optional>
#include <string>

#include "core/result.h"
#include "robot/robot_model.h"
#include "tamp/backend.h"
#include "world/world_document.h"

namespace ts::tamp {

struct GeometricOptions {
    bool topGrasp = true;
    bool sideGrasp = true;
    int ikAttempts = 12;        ///< IK restarts per solve (whole body: twice as many)
    double ikTimeBudget = 0.25; ///< s per IK solve, a safety cap
    /// After an IK success, this many more solves of the same target; the solution the
    /// robot reaches soonest (base travel, then the slowest joint) is taken.
    int ikAlternatives = 2;
    int maxGraspCandidates = 9;   ///< candidates tried per mode
    double armPlanTime = 1.5;     ///< s per RRTConnect query
    double basePlanTime = 1.0;    ///< s per grid query
    double trajectoryRate = 10.0; ///< Hz of the recorded samples
};

class GeometricBackend final : public Backend {
public:
    /// Builds the collision world for `document` and the robot at its start pose.
    [[nodiscard]] static core::Result<std::unique_ptr<GeometricBackend>>
    create(const world::WorldDocument& document, robot::RobotModelPtr model, std::uint64_t seed,
           const GeometricOptions& options = {});
    ~GeometricBackend() override;

    [[nodiscard]] WorldSnapshot snapshot() const override;
    ActionOutcome pick(const PickRequest& request, const core::Deadline& stop) override;
    ActionOutcome place(const PlaceRequest& request, const core::Deadline& stop) override;
    ActionOutcome moveBase(const MoveBaseRequest& request, const core::Deadline& stop) override;
    ActionOutcome moveArm(const MoveArmRequest& request, const core::Deadline& stop) override;
    std::optional<BasePose> sampleBasePose(const std::string& furniture, core::Rng& rng) override;
    std::optional<ArmPosInfo> samplePlacePosition(const std::string& item,
                                                  const std::string& support,
                                                  const std::vector<Vec3>& reserved,
                                                  core::Rng& rng) override;
    std::optional<std::string> provablyUnreachable(const std::string& item,
                                                   const std::string& support) const override;
    /// The pose world::pinnedPose gives in the scene as it is now.
    [[nodiscard]] core::Result<ArmPosInfo> resolvePin(const std::string& item,
                                                      const std::string& support,
                                                      const world::GoalPin& pin) const override;
    [[nodiscard]] GoalCheck checkGoal(const std::vector<Atom>& goal) const override;

    /// The scene as it is now (items moved by the executed actions).
    [[nodiscard]] const world::Scene& scene() const;

private:
    struct Impl;
    explicit GeometricBackend(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

} // namespace ts::tamp
