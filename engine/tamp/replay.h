// SPDX-License-Identifier: Apache-2.0
#pragma once

// The state of the world at a time t of an execution record: the robot's configuration,
// every item's pose and parent, and the block facts the loop knew by then. One replay serves
// the GUI's animation, `tamp render --record --time` and "Apply result".
//
// Semantics (those of GeometricBackend, which wrote the record):
// - the robot starts at record.initialBase with the world's named arm pose; every action that
//   started by t applies its base, arm and gripper samples, interpolated linearly (yaw along
//   the shorter way) and held at their last sample once the action ends;
// - an attachment event whose parent is no entity of the scene (the arm's name) puts the item
//   in the gripper: from then on it keeps its pose relative to the grasp frame and its parent
//   is the world;
// - a release event rests the item at (position, yaw) (its origin, upright) and parents it to
//   the named support, on the support's surface under the item when there is one.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "robot/robot_model.h"
#include "tamp/execution_record.h"
#include "world/scene.h"
#include "world/world_file.h"

namespace ts::tamp {

/// The world at one time of a record.
struct ReplayState {
    /// The start scene with every item the record moved by t at its pose then; parents as at
    /// t (the support after a release, the world while held).
    world::Scene scene;
    /// The robot's configuration (the model's layout; (x, y, yaw) when replayed without one).
    Eigen::VectorXd q;
    int action = -1; ///< index into record.trajectories of the last action started by t
    std::vector<world::EntityId> moved; ///< items the record has moved by t (held ones too)
    std::vector<world::EntityId> held;  ///< items in the gripper at t
    /// (block blocker blocked) facts learned in iterations whose motions ended by t.
    std::vector<std::pair<world::EntityId, world::EntityId>> blocks;
    int unknownItems = 0; ///< attachment events of the record naming items the scene lacks
};

/// End time of a record's last trajectory (s); 0 without trajectories.
[[nodiscard]] double recordEnd(const ExecutionRecord& record);

/// The base poses (x, y, yaw) the whole run drove through, consecutive repeats left out.
[[nodiscard]] std::vector<Eigen::Vector3d> recordBasePath(const ExecutionRecord& record);

/// The entities of a scene by the object names a record uses: the PDDL object name the loop
/// gave each (pddlName, duplicates numbered "_2", "_3", …; frames have none), and the entity
/// name itself.
[[nodiscard]] std::map<std::string, world::EntityId> recordNames(const world::Scene& scene);

/// A record bound to the world it was made in. The events are resolved once (grasp offsets,
/// resting poses and supports), so at() costs one scene copy and one forward kinematics.
class Replay {
public:
    /// `start` is the scene the record was made in, `robot` its robot start (the base comes
    /// from the record). Without `model` the robot is its base pose alone and held items stay
    /// where they were picked up. The record and the model are shared, not copied.
    Replay(std::shared_ptr<const ExecutionRecord> record, world::Scene start,
           const world::RobotStart& robot, robot::RobotModelPtr model);

    [[nodiscard]] const ExecutionRecord& record() const { return *record_; }
    [[nodiscard]] const world::Scene& start() const { return start_; }
    [[nodiscard]] double duration() const { return recordEnd(*record_); }
    [[nodiscard]] std::vector<double> actionStarts() const;
    /// The entity a record name (item or support) refers to.
    [[nodiscard]] std::optional<world::EntityId> entityOf(const std::string& name) const;
    /// Attachment events naming items the scene does not have (a record of another world).
    [[nodiscard]] int unknownItems() const { return unknownItems_; }

    /// The robot's configuration at t; `action` receives the last action started by t.
    [[nodiscard]] Eigen::VectorXd configurationAt(double t, int* action = nullptr) const;
    [[nodiscard]] ReplayState at(double t) const;

private:
    /// One attachment event, resolved against the scene.
    struct Step {
        double time = 0.0;
        world::EntityId item{};
        bool toGripper = false;
        Eigen::Isometry3d grasp_T_item = Eigen::Isometry3d::Identity(); ///< toGripper
        geometry::Pose rest;                                            ///< !toGripper
        world::EntityId support{};                                      ///< !toGripper
        std::string surface; ///< the support's surface under the item ("" = its frame)
    };
    [[nodiscard]] Eigen::Isometry3d graspPose(const Eigen::VectorXd& q) const;
    static void apply(const Step& step, world::Scene& scene);

    std::shared_ptr<const ExecutionRecord> record_;
    world::Scene start_;
    robot::RobotModelPtr model_;
    Eigen::VectorXd q0_;
    std::map<std::string, world::EntityId> names_;
    std::vector<Step> steps_; ///< in time order
    int unknownItems_ = 0;
};

/// Replay{record, scene, robot, model}.at(t) without keeping the record: the one call for a
/// single moment (`tamp render --record --time`, Apply result at the end).
[[nodiscard]] ReplayState replayAt(const ExecutionRecord& record, const world::Scene& scene,
                                   const world::RobotStart& robot, const robot::RobotModel* model,
                                   double t);

} // namespace ts::tamp
