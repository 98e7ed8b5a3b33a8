// SPDX-License-Identifier: Apache-2.0
#pragma once

// What one run of the loop did, enough to animate it and to re-export any iteration's
// PDDL: the iterations with their problem text, solver figures, plan and learned facts,
// and the timed trajectories of base, arm, gripper and attached items on one time axis.
// Written and read as JSON (format "tamp-studio.execution-record", version 1; "metrics" is
// an optional member).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/json.h"
#include "core/result.h"
#include "tamp/execution_metrics.h"
#include "tamp/task_planner.h"
#include "tamp/trajectory.h"

namespace ts::tamp {

using core::Json;

/// Stopped: ended on request after planning (SolveOptions::stopAfterIteration).
/// Unsolvable: proved (relaxed reachability, no surface, a surface too small, enclosed).
/// GaveUp: a sampling or iteration limit ran out; nothing is proved ("gave-up" in records).
enum class SolveStatus { Solved, Unsolvable, Timeout, Cancelled, Failed, Stopped, GaveUp };
[[nodiscard]] const char* toString(SolveStatus status);

struct IterationRecord {
    int index = 0; ///< 1-based
    std::string problemText;
    PlanStatus planStatus = PlanStatus::NoPlan;
    std::string solver;
    double seconds = 0.0;
    std::uint64_t evaluated = 0;
    std::uint64_t generated = 0;
    std::size_t groundActions = 0;
    std::vector<std::string> plan;
    int executedActions = 0;          ///< how many plan steps succeeded
    std::string failedAction;         ///< "" when the plan ran through or none was found
    std::string failure;              ///< the failure's sentence
    std::vector<std::string> learned; ///< facts learned after this iteration
    std::vector<std::string> sampled; ///< position objects added after this iteration
};

struct Totals {
    double solver = 0.0; ///< task planning (parse, ground, search)
    double ik = 0.0;
    double armPlanning = 0.0;
    double basePlanning = 0.0;
    double sampling = 0.0;
    double trajectoryDuration = 0.0; ///< how long the robot moves (animation time)
    double wall = 0.0;               ///< the loop's own wall-clock time
    int iterations = 0;
    int actions = 0; ///< executed plan steps
    int learnedFacts = 0;
};

/// An item's pose at the start, for animation.
struct InitialItem {
    std::string item;
    std::string parent;
    Vec3 position;
    double yaw = 0.0;
};

struct ExecutionRecord {
    std::string world; ///< world file path as given
    std::uint64_t seed = 0;
    bool optimal = false;
    std::vector<std::string> goal;
    std::string domainText;
    BasePose initialBase;
    std::vector<InitialItem> initialItems;
    std::vector<IterationRecord> iterations;
    std::vector<ActionTrajectory> trajectories;
    std::vector<std::string> executedPlan;
    SolveStatus status = SolveStatus::Failed;
    std::string message;
    Totals totals;
    /// Duration, travel and the lower bound (execution_metrics.h), filled by solve();
    /// absent in records written before them.
    std::optional<ExecutionMetrics> metrics;

    [[nodiscard]] Json toJson() const;
    [[nodiscard]] static core::Result<ExecutionRecord> fromJson(const Json& json);
    [[nodiscard]] core::Status write(const std::string& path) const;
    [[nodiscard]] static core::Result<ExecutionRecord> read(const std::string& path);
};

} // namespace ts::tamp
