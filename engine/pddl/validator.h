// SPDX-License-Identifier: Apache-2.0
#pragma once

// An independent plan validator: simulates the plan on the LIFTED domain and problem with
// its own implementation of the ADL semantics (quantifiers over typed objects, conditional
// effects evaluated in the state before the action, deletes before adds, derived predicates
// recomputed after every step by applying their rules stratum by stratum), sharing nothing
// with the grounder but the syntax tree, so it cross-checks the grounder and the searches.

#include <cstdint>
#include <string>
#include <vector>

#include "core/result.h"
#include "pddl/ast.h"
#include "pddl/plan_io.h"

namespace ts::pddl {

struct ValidationReport {
    bool valid = false;       ///< every step applicable and the goal holds at the end
    int failedStep = -1;      ///< 0-based index of the first inapplicable step, or -1
    std::string failedAction; ///< that step, "(pick c1 shelf1 ...)"
    std::string reason;       ///< the unsatisfied precondition / goal part, substituted
    std::size_t stepsApplied = 0;
    bool goalSatisfied = false;
    std::int64_t cost = 0; ///< total cost of the applied steps
    bool unitCost = true;  ///< no (:metric minimize (total-cost)): cost = length

    /// One line: "plan valid, cost 7 (unit cost)" or "step 3 (move d1 d2 peg3): ...".
    [[nodiscard]] std::string summary() const;
};

[[nodiscard]] ValidationReport validatePlan(const Domain& domain, const Problem& problem,
                                            const std::vector<PlanStep>& plan);

/// The number of states reachable from the initial state by lifted simulation (breadth
/// first, up to `limit` states; returns limit+1 when there are more). For cross-checks on
/// tiny problems only: it enumerates every action instantiation in every state.
[[nodiscard]] std::size_t countReachableStates(const Domain& domain, const Problem& problem,
                                               std::size_t limit);

} // namespace ts::pddl
