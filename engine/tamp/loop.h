// SPDX-License-Identifier: Apache-2.0
#pragma once

// The task-and-motion loop (thesis section 6.4): geometry → PDDL problem → task planner →
// execute the plan action by action → on a refusal, inference turns it into facts and new
// poses → replan, until the goal holds (checked in geometry too) or is proved unreachable.
//
// Threading: run() works on the backend it is given (which owns its own world copy) and
// calls the event sink on the calling thread. Cancel via options.cancel is honoured within
// the planner's and motion layer's polling interval (well under 100 ms).
// Determinism: every random choice draws from core::Rng streams forked from options.seed;
// the same backend state, goal and seed give the same plan and trajectories.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/cancel.h"
#include "core/error.h"
#include "tamp/backend.h"
#include "tamp/events.h"
#include "tamp/execution_record.h"
#include "tamp/inference.h"
#include "tamp/symbolic_state.h"
#include "tamp/task_planner.h"
#include "world/goal_pin.h"

namespace ts::tamp {

struct SolveOptions {
    std::vector<Atom> goal;
    /// Pinned placements by item (PDDL name), each for the item's (attached_to item support)
    /// atom of `goal`. The loop adds a position object at the pose the backend resolves
    /// (goal (obj_at item P) too) and, at the end, requires the item within
    /// kPinPositionTolerance / kPinYawTolerance. Made by solveOptions() (solve_request.h).
    std::map<std::string, world::GoalPin> pins;
    std::uint64_t seed = 0;
    bool optimal = false;
    double timeoutSeconds = 0.0; ///< overall budget; <= 0: none
    core::CancelToken cancel;
    int maxIterations = 100;
    int maxNoPlanRounds = 6; ///< consecutive "no plan" rounds before giving up
    int maxBasePoses = 0;    ///< > 0: base poses per item before giving up (InferenceMemory)
    /// > 0: stop right after the task planner ran in this iteration (for PDDL export).
    int stopAfterIteration = 0;
    /// The task planner improves its first plan for up to anytimeSeconds (PlanOptions).
    bool anytime = false;
    double anytimeSeconds = 0.5;
    std::string worldName; ///< stored in the record
    /// The speed limits of the record's lower bound (execution_metrics.h); solveOptions()
    /// sets the executors' own (executorLimits(), solve_request.h).
    MotionLimits limits;
};

struct SolveResult {
    SolveStatus status = SolveStatus::Failed;
    core::ErrorCode errorCode = core::ErrorCode::Internal; ///< when status is Failed
    std::string message;                                   ///< one sentence: why it ended
    ExecutionRecord record;
    SymbolicState finalState;
};

/// The symbolic state of a world: one object per item and the arm, an arm_pos per item's
/// position, initial_base_pos, and the default facts. Supports are the furniture with
/// surfaces, what something rests on, and the items with a surface that a positive
/// (attached_to X item) of `goal` names as destination.
[[nodiscard]] core::Result<SymbolicState> buildSymbolicState(const WorldSnapshot& world,
                                                             const std::vector<Atom>& goal = {});

/// Adds a position object per pin to `state` (free on its support, or where the item is
/// when it already rests there within the tolerances) and returns the (obj_at item P) atoms
/// the goal gains. Bad input when a pin's item has no (attached_to item support) in `goal`
/// or the backend refuses the pin (the message says which and why).
[[nodiscard]] core::Result<std::vector<Atom>>
addPinnedPositions(SymbolicState& state, const WorldSnapshot& world,
                   const std::map<std::string, world::GoalPin>& pins, const Backend& backend,
                   const std::vector<Atom>& goal);

/// The PDDL problem of the loop's first iteration for this backend and options: the symbolic
/// state of the backend's world with the pins' positions, and the goal plus their obj_at
/// atoms (what `tamp export-pddl --iteration 1` and the editor's export write).
[[nodiscard]] core::Result<std::string>
initialProblem(const Backend& backend, const SolveOptions& options, const std::string& problemName);

/// Why `it` misses its pin (beyond kPinPositionTolerance, or kPinYawTolerance modulo its
/// yawPeriod); nullopt when it is there.
[[nodiscard]] std::optional<std::string> pinMiss(const ItemInfo& it, const ArmPosInfo& pin);

/// Parses PDDL goal atoms ("(attached_to c1 table-2)") over symbols, for backends that know
/// no world (tests). World goals go through world::parseGoal and solveOptions().
[[nodiscard]] core::Result<std::vector<Atom>> parseGoal(const std::vector<std::string>& atoms);

[[nodiscard]] SolveResult solve(Backend& backend, TaskPlanner& planner,
                                const std::string& domainText, const SolveOptions& options,
                                const EventSink& sink = {});

/// "(pick ...)\n...; cost = N (unit cost)\n"
[[nodiscard]] std::string planText(const std::vector<std::string>& plan);

} // namespace ts::tamp
