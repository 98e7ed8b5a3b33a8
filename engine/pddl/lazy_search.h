// SPDX-License-Identifier: Apache-2.0
#pragma once

// LAMA-style lazy greedy best-first search (Richter & Westphal 2010; Richter & Helmert 2009):
// h_FF and the landmark-count heuristic (landmarks.h), each with an open list of all
// successors and one of preferred successors (h_FF's relaxed-plan actions, optionally h_LM's
// landmark achievers), used in turn; the preferred lists get 1000 turns ahead whenever either
// heuristic reaches a new best value. Lazy evaluation: a successor is queued under its
// parent's heuristic values and evaluated only when it is taken out. No reopening: the search
// is complete (it exhausts the reachable states and then reports Unsolvable; only states with
// a relaxed-unreachable goal or a needed landmark without achievers are pruned, which is
// sound). Ties: first in, first out, over a deterministic successor order.

#include <cstdint>
#include <vector>

#include "pddl/landmarks.h"
#include "pddl/search.h"
#include "pddl/search_space.h"

namespace ts::pddl {

struct LazySearchConfig {
    bool landmarks = true;   ///< use h_LM next to h_FF (false: h_FF alone, two lists)
    bool ffPreferred = true; ///< h_FF's relaxed-plan actions are preferred
    /// Applicable achievers of needed leaf landmarks are preferred too. Off by default, as in
    /// lama-first: on the shared suite it misleads the search in childsnack (pfile05 times
    /// out with it and takes 0.1 s without) and does not help in visitall or barman.
    bool landmarkPreferred = false;
    int boost = 1000; ///< turns given to the preferred lists on progress
    /// Landmark generation's time budget (it then keeps the goal landmarks only); <= 0: none.
    double landmarkBudgetSeconds = 1.0;
    /// > 0: lazy weighted A* (LAMA's later iterations): the lists are ordered by
    /// g + weight * h, g of the successor and h of its parent; 0: greedy (h alone).
    double weight = 0.0;
    /// A state reached again with a lower g is taken up again (reopened) and re-expanded.
    /// With it and only sound pruning, exhausting the lists proves that no plan cheaper than
    /// options.costBound exists.
    bool reopen = false;
    /// Landmarks computed before (copied instead of generated again); null: generate them.
    const LandmarkGraph* graph = nullptr;
};

struct LazySearchResult {
    SearchStatus status = SearchStatus::Unsolvable;
    std::vector<ActionId> plan;
};

/// Runs the search from the initial state; heuristics price actions at 1 (or at cost + 1 with
/// options.ffActionCosts). Honours options.costBound (prunes g >= bound), the limits (time,
/// cancel, memory, polled every 8 expansions) and fills stats (engine "lazy-lama", or
/// "lazy-ff" without landmarks).
[[nodiscard]] LazySearchResult lazySearch(const SearchSpace& space, const SearchOptions& options,
                                          const LazySearchConfig& config, SearchLimits& limits,
                                          SearchStats& stats);

} // namespace ts::pddl
