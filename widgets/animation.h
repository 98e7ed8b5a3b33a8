// SPDX-License-Identifier: Apache-2.0
#pragma once

// Replays an ExecutionRecord: the robot's configuration and every item's world pose at a
// time t on the record's common time axis (base motion, arm and gripper trajectories, items
// riding in the gripper between their attach and release events). The state after the last
// action persists for t beyond the end.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "document.h"
#include "tamp/execution_record.h"

namespace ts::widgets {

class RobotDrawer;

class Animation {
public:
    struct Frame {
        Eigen::VectorXd q;                  ///< robot configuration (RobotDrawer layout)
        std::map<Id, geometry::Pose> items; ///< world poses of the items the record moves
        int action = -1;                    ///< index into record.trajectories, -1 before
    };

    Animation() = default;
    /// Binds the record to the scene's entities (by PDDL name) and the robot model.
    void setRecord(std::shared_ptr<const tamp::ExecutionRecord> record, const world::Scene& scene,
                   const world::RobotStart& start, RobotDrawer* robot);
    void clear() { record_.reset(); }
    [[nodiscard]] bool valid() const { return record_ != nullptr; }
    [[nodiscard]] const tamp::ExecutionRecord* record() const { return record_.get(); }

    [[nodiscard]] double duration() const;
    [[nodiscard]] std::vector<double> actionStarts() const;
    [[nodiscard]] Frame at(double t) const;
    /// Items that change parent, with their final support (entity id) — for "apply result".
    [[nodiscard]] std::map<Id, Id> finalSupports() const;
    [[nodiscard]] Id entityOf(const std::string& pddlName) const;

private:
    [[nodiscard]] Eigen::VectorXd configurationAt(double t, int* action) const;

    std::shared_ptr<const tamp::ExecutionRecord> record_;
    RobotDrawer* robot_ = nullptr;
    Eigen::VectorXd q0_;
    std::map<std::string, Id> byName_;
    std::map<Id, geometry::Pose> start_;         ///< world pose of each item at t = 0
    std::map<Id, Eigen::Vector3d> centreOffset_; ///< origin − AABB centre, world frame
    std::string arm_;
};

} // namespace ts::widgets
