// SPDX-License-Identifier: Apache-2.0
#pragma once

// How long and how far the robot moves in an execution record, and a lower bound on the
// motion time of the same task, so that duration / bound shows what better trajectories could
// gain (issue 17, "Measure it"). Computed from the record's timed trajectories alone.
//
// The bound keeps the run's choices (its base poses, grasps and releases) and asks how fast
// a robot within `MotionLimits` could go through them, moving base and arm in turn as the
// executors do (thesis 6.1.1: the arm is in a carrying configuration while the base drives):
// - each base move (one action's base trajectory, start to end pose): the straight line at
//   full speed or the yaw change at the full yaw rate, whichever takes longer,
//   max(d / v_max, |dyaw| / w_max). Not their sum: a base that turns while it drives (a
//   curved lattice motion, or a time-optimal follower) does both at once, and the bound
//   must hold for it too;
// - the arm (torso + arm joints) from its first configuration to the one at each grasp and
//   each release in turn: the slowest joint at its velocity limit, max_j |dq_j| / v_j
//   (joint-space distance at the joint limits; any path between the two takes at least
//   that long, however it is shaped);
// - nothing for the gripper (a lower bound without it stays a lower bound).
// Joints listed in MotionLimits::whileDriving (TIAGo's torso: the executors lift it while the
// base drives) may overlap the base moves, so the bound is the larger of
//   base + sum_i max_{j not while driving} |dq_ij| / v_j   (base and arm in turn), and
//   sum_i max_j |dq_ij| / v_j                               (every arm move, base overlapped).
// Both parts stay below the time the record's motions take as long as they respect the
// limits (the base follower and the arm timing do), so bound <= duration.

#include <map>
#include <string>
#include <vector>

#include "core/json.h"

namespace ts::tamp {

struct ExecutionRecord;

/// The speed limits the bound assumes. A limit <= 0 (or a joint not listed) is unknown: its
/// part of the bound is left out (the bound stays a lower bound, only a weaker one).
struct MotionLimits {
    double baseSpeed = 0.0;                      ///< m/s, forward
    double baseYawRate = 0.0;                    ///< rad/s
    std::map<std::string, double> jointVelocity; ///< by joint name: rad/s (m/s for the torso)
    /// Joints the executors may move while the base drives (their time can overlap it).
    std::vector<std::string> whileDriving;
    [[nodiscard]] bool empty() const {
        return baseSpeed <= 0 && baseYawRate <= 0 && jointVelocity.empty();
    }
};

struct ExecutionMetrics {
    double duration = 0.0;     ///< s: the end of the last motion (the time axis starts at 0)
    double baseTravel = 0.0;   ///< m: length of the driven base path (x, y)
    double baseRotation = 0.0; ///< rad: total |yaw change| along the base path
    /// Length of the arm's path in joint space (torso + arm_1..7, Euclidean, the metric the
    /// arm planner uses; the torso's metres count as radians).
    double armPathLength = 0.0;
    int baseMoves = 0;      ///< actions whose base trajectory moved the base
    int gripperEvents = 0;  ///< grasps and releases the arm bound goes through
    double boundBase = 0.0; ///< s
    double boundArm = 0.0;  ///< s: the arm moves without the joints that may move while driving
    /// s: the arm moves with every joint, the joints that may move while driving included
    /// (their time may overlap the base moves).
    double boundArmAll = 0.0;
    /// s: max(boundBase + boundArm, boundArmAll); boundBase + boundArm when no joint moves
    /// while driving.
    double bound = 0.0;
    /// duration / bound (>= 1); 0 when there is no bound (nothing moved, no limits).
    [[nodiscard]] double ratio() const { return bound > 0 ? duration / bound : 0.0; }

    [[nodiscard]] core::Json toJson() const;
    /// Lenient like the record: absent or mistyped members read as zero.
    [[nodiscard]] static ExecutionMetrics fromJson(const core::Json& json);
    friend bool operator==(const ExecutionMetrics&, const ExecutionMetrics&) = default;
};

/// The figures of `record` under `limits` (see the top of this header). Linear in the
/// number of trajectory samples.
[[nodiscard]] ExecutionMetrics computeMetrics(const ExecutionRecord& record,
                                              const MotionLimits& limits);

} // namespace ts::tamp
