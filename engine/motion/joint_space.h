// SPDX-License-Identifier: Apache-2.0
#pragma once

// The configuration space the arm planner searches: a box of joint positions with a velocity
// limit per joint. Kept free of the robot model so motion planning can be tested on synthetic
// spaces and fed from any RobotModel.

#include <span>
#include <string>
#include <vector>

#include "core/result.h"

namespace ts::motion {

using JointVector = std::vector<double>;
using JointPath = std::vector<JointVector>;

struct JointSpace {
    std::vector<std::string> names;
    std::vector<double> lower; ///< position limits (rad, or m for prismatic joints)
    std::vector<double> upper;
    std::vector<double> maxVelocity; ///< rad/s or m/s, > 0
    /// Per joint, the factor applied to a checker's resolution in that joint (empty: 1 for
    /// every joint). A space in scaled coordinates (ArmPlanRequest::timeMetric) carries its
    /// scale here, so collision checks stay as fine as in the joint's own units.
    std::vector<double> stepScale;

    [[nodiscard]] std::size_t dimension() const { return names.size(); }
    /// Sizes agree, lower <= upper, limits finite, velocities positive.
    [[nodiscard]] core::Status validate() const;
    [[nodiscard]] bool contains(std::span<const double> q, double tolerance = 1e-9) const;
    /// Index of a joint by name, or -1.
    [[nodiscard]] int indexOf(const std::string& name) const;
    /// max_j |a_j - b_j| / stepScale_j: the step a checker's resolution is compared with.
    [[nodiscard]] double scaledDelta(std::span<const double> a, std::span<const double> b) const;
};

/// TIAGo torso_lift_joint + arm_1..7 with the hard limits and the controller velocity limits
/// of tiago_robot 4.2.4 (see shared/reference/tiago.md, rows 19 and 28-34).
[[nodiscard]] JointSpace tiagoArmTorsoSpace();

/// Euclidean distance in joint space (the metric the planners use).
[[nodiscard]] double jointDistance(std::span<const double> a, std::span<const double> b);
/// Largest absolute per-joint difference.
[[nodiscard]] double maxJointDelta(std::span<const double> a, std::span<const double> b);

} // namespace ts::motion
