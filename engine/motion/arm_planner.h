// SPDX-License-Identifier: Apache-2.0
#pragma once

// Collision-free arm paths in joint space (thesis section 6.1.1): a sampling planner from
// OMPL (RRTConnect by default, Kuffner & LaValle 2000; RRT; RRT*, Karaman & Frazzoli 2011),
// then shortcutting and energy minimisation (path_smoothing.h), then Catmull-Rom timing at
// the joint velocity limits (trajectory.h). OMPL stays private to this module.
//
// Determinism: every random draw comes from core::Rng seeded by ArmPlanRequest::seed (a
// custom OMPL state sampler, the planners' own RNG re-seeded before each solve, and a
// deterministic nearest-neighbour structure), so the same request gives the same trajectory
// bit for bit, whatever ran before in the process, provided the solve finishes within its
// time limit. The time limits count the calling thread's CPU time, so the load of the
// machine does not change where a search stops (a sanitizer build's slowdown does).

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/cancel.h"
#include "core/error.h"
#include "core/result.h"
#include "motion/joint_space.h"
#include "motion/path_smoothing.h"
#include "motion/state_validity.h"
#include "motion/trajectory.h"

namespace ts::motion {

enum class ArmPlannerType : std::uint8_t {
    RRTConnect, ///< bidirectional, the default: fastest on manipulation queries
    RRT,        ///< single tree with goal bias
    RRTstar,    ///< asymptotically optimal; refines after its first solution (see request)
};

[[nodiscard]] const char* toString(ArmPlannerType type);
/// Case-insensitive: "rrtconnect", "rrt", "rrtstar" (also "rrt*").
[[nodiscard]] core::Result<ArmPlannerType> parseArmPlanner(std::string_view name);
[[nodiscard]] std::span<const ArmPlannerType> allArmPlanners();

enum class ArmPlanStatus : std::uint8_t {
    Solved,
    StartInvalid, ///< outside the limits or in collision (ArmPlan::collision names the pair)
    GoalInvalid,  ///< every goal is outside the limits or in collision
    BadRequest,   ///< wrong dimensions, no goal, non-finite values
    Timeout,      ///< no path within the time limit
    Cancelled,
    Internal, ///< OMPL threw, or timing could not keep the path valid
};
[[nodiscard]] const char* toString(ArmPlanStatus status);

struct ArmPlanRequest {
    JointVector start;
    std::vector<JointVector> goals; ///< any one of them will do (e.g. several IK solutions)
    ArmPlannerType planner = ArmPlannerType::RRTConnect;
    double timeLimit = 1.0; ///< s of this thread's CPU time for the planner's search (> 0)
    /// After its first solution an asymptotically optimal planner keeps refining for this
    /// many iterations (deterministic) or optimizationTime seconds, whichever ends first
    /// (within timeLimit). Only the iteration bound keeps results repeatable across machines.
    int optimizationIterations = 1000;
    double optimizationTime = 0.5;
    std::uint64_t seed = 0;
    core::CancelToken cancel;
    SmoothingOptions smoothing;
    double smoothingTimeLimit = 0.5; ///< s of CPU time; smoothing stops early with a valid path
    bool timeTrajectory = true;
    TimingOptions timing;
    /// Shortcut and smooth in time coordinates (the search stays in joint units): each joint
    /// divided by its velocity limit, so the length the post-processing minimises is (close
    /// to) the time the motion takes and a slow joint (TIAGo's torso, 0.07 m/s against about
    /// 2 rad/s for the arm) no longer counts as cheap as a fast one. Collision checks stay
    /// at the resolution in joint units (JointSpace::stepScale).
    /// Measured on the thesis worlds: about 3 % shorter executions, within the noise of
    /// the seeds, so it is off by default.
    bool timeMetric = false;
};

struct ArmPlan {
    ArmPlanStatus status = ArmPlanStatus::Internal;
    std::string message;
    std::optional<CollidingPair> collision; ///< for StartInvalid / GoalInvalid, when known
    std::size_t goalIndex = 0;              ///< which of the request's goals was reached
    JointPath rawPath;                      ///< as the planner returned it
    JointPath path;                         ///< after smoothing: the trajectory's waypoints
    JointTrajectory trajectory;             ///< when timeTrajectory
    SmoothingStats smoothing;
    double planningTime = 0;          ///< s
    double smoothingTime = 0;         ///< s
    double timingTime = 0;            ///< s
    std::uint64_t validityChecks = 0; ///< all phases
    std::uint64_t planningChecks = 0; ///< up to the raw path
    std::uint64_t smoothingChecks = 0;

    [[nodiscard]] bool solved() const { return status == ArmPlanStatus::Solved; }
    /// The failure as an engine Error (Unsolvable, Limit, Cancelled, BadInput, Internal).
    [[nodiscard]] core::Error error() const;
};

/// One planner per joint space and validity checker. plan() is not re-entrant: use one
/// ArmPlanner (and one StateValidity) per thread.
class ArmPlanner {
public:
    /// motionResolution: the largest per-joint step (rad, m) between checked states along
    /// every straight motion, in the planner and in the post-processing.
    ArmPlanner(JointSpace space, StateValidity& validity, double motionResolution = 0.02);

    [[nodiscard]] ArmPlan plan(const ArmPlanRequest& request);

    [[nodiscard]] const JointSpace& space() const { return space_; }
    [[nodiscard]] double motionResolution() const { return resolution_; }

private:
    /// plan() in the space's own coordinates.
    [[nodiscard]] ArmPlan planDirect(const ArmPlanRequest& request);

    JointSpace space_;
    StateValidity* validity_;
    double resolution_;
};

} // namespace ts::motion
