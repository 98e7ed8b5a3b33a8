// SPDX-License-Identifier: Apache-2.0
#pragma once

// Anytime plan improvement, as in LAMA (Richter & Westphal 2010, section 6), with action
// elimination (Nakhost & Müller 2010) after every plan found. The first plan
// comes from the configured search (SearchOptions::planner); then lazy weighted A* with h_FF
// and the landmark-count heuristic restarts with weights 5, 3, 2, 1.5, 1 (and 1 after that),
// each run pruning every state whose g reaches the best cost so far, so each plan it finds is
// strictly cheaper. Reopening is on: a run that exhausts its lists proves that no cheaper plan
// exists (the prunings, g >= bound and relaxed dead ends, are sound), and the loop stops with
// provedOptimal. Action costs: g and the bound use the task's costs, the heuristics price an
// action at cost + 1 (LAMA's choice; unit costs stay unit). The time limit, the memory limit
// and the cancel token end the loop; the best plan found so far is kept and the status is
// Solved once a first plan exists.

#include <span>

#include <vector>

#include "core/cancel.h"
#include "pddl/search.h"
#include "pddl/search_space.h"

namespace ts::pddl {

/// Action elimination: removes each step whose removal, together with the later steps that it
/// makes inapplicable, still leaves a plan that reaches the goal; repeated until no step can
/// go. Polynomial (a pass is O(length^2) successor computations), so it runs after every plan
/// the searches find: greedy plans carry detours a search would need seconds to avoid
/// (barman's extra shaker cleaning). Returns true when the plan got shorter; stops early, with
/// a valid plan, when the deadline does.
bool eliminateRedundantActions(const SearchSpace& space, std::vector<ActionId>& plan,
                               const core::Deadline& deadline);

/// The weights of the restarts after the first plan (the last one repeats).
inline constexpr double kAnytimeWeights[] = {5.0, 3.0, 2.0, 1.5, 1.0};

/// Runs the first search and the improvement loop. options.anytime is ignored (the first
/// search runs without it); options.onPlan, when set, is called with every plan found.
/// `weights` must not be empty.
[[nodiscard]] SearchResult anytimeSearch(const GroundTask& task, const SearchOptions& options,
                                         std::span<const double> weights = kAnytimeWeights);

} // namespace ts::pddl
