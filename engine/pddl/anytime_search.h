// SPDX-License-Identifier: Apache-2.0
#pragma once

// Anytime plan improvement, as in LAMA (Richter & Westphal 2010, section 6): the first plan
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

#include "pddl/search.h"

namespace ts::pddl {

/// The weights of the restarts after the first plan (the last one repeats).
inline constexpr double kAnytimeWeights[] = {5.0, 3.0, 2.0, 1.5, 1.0};

/// Runs the first search and the improvement loop. options.anytime is ignored (the first
/// search runs without it); options.onPlan, when set, is called with every plan found.
/// `weights` must not be empty.
[[nodiscard]] SearchResult anytimeSearch(const GroundTask& task, const SearchOptions& options,
                                         std::span<const double> weights = kAnytimeWeights);

} // namespace ts::pddl
