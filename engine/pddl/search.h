// SPDX-License-Identifier: Apache-2.0
#pragma once

// Searches over a GroundTask (task.h):
// - FF-style: h_FF from a relaxed planning graph with helpful actions, enforced
//   hill-climbing with goal agenda and added-goal deletion, falling back to complete greedy
//   best-first search with h_FF and a preferred-operator queue (Hoffmann & Nebel 2001;
//   thesis section 3.4).
// - A*: optimal with LM-cut (Helmert & Domshlak 2009), h_max, or blind (h = 0).
// - Lama: LAMA-style lazy greedy search with h_FF and landmark counting (lazy_search.h),
//   without enforced hill-climbing; FF-style falls back to it when lamaFallback is set.
// - Auto: FF-style first; with `optimal`, A* afterwards bounded by the FF plan's cost
//   (the thesis's FF-then-Fast-Downward strategy).
// Every search polls the deadline/cancel token at least every few milliseconds, enforces
// the memory limit, and breaks ties deterministically.

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/cancel.h"
#include "core/progress.h"
#include "pddl/task.h"

namespace ts::pddl {

enum class SearchStatus { Solved, Unsolvable, Timeout, MemoryLimit, Cancelled };
enum class PlannerKind { FF, AStar, Auto, Lama };
enum class HeuristicKind { LmCut, HMax, Blind };

[[nodiscard]] const char* toString(SearchStatus status);
[[nodiscard]] const char* toString(PlannerKind kind);
[[nodiscard]] const char* toString(HeuristicKind kind);

struct SearchResult;

struct SearchOptions {
    PlannerKind planner = PlannerKind::FF;
    HeuristicKind heuristic = HeuristicKind::LmCut; ///< for A*
    bool optimal = false;          ///< with Auto: run A* after FF for a proved-optimal plan
    double timeoutSeconds = 0.0;   ///< <= 0: none
    std::size_t memoryLimitMB = 0; ///< 0: none; counts the search's own state storage
    core::CancelToken cancel;
    std::int64_t costBound = std::numeric_limits<std::int64_t>::max(); ///< prune g+h >= bound
    core::ProgressCallback progress;  ///< optional, called at most ~10 times a second
    bool goalAgenda = true;           ///< FF-style: enforced hill-climbing over a goal agenda
    bool enforcedHillClimbing = true; ///< FF-style: false goes straight to greedy search
    bool ffActionCosts = false;       ///< h_FF prices actions at cost + 1 instead of 1
    /// FF-style: enforced hill-climbing gives up (and greedy search takes over) when one
    /// breadth-first plateau search needs more heuristic evaluations than this; 0: never.
    std::uint64_t ehcPlateauEvaluations = 4000;
    /// FF-style: when enforced hill-climbing fails, the complete search is LAMA-style lazy
    /// search (h_FF and h_LM, lazy_search.h) instead of greedy best-first search with h_FF.
    bool lamaFallback = true;
    /// After the first plan, keep improving it until the time limit: restarting lazy
    /// weighted A* with the best cost as a bound, as LAMA does (anytime_search.h). The
    /// result is the cheapest plan found; reaching the limit after a plan is not a failure.
    bool anytime = false;
    /// With anytime: called with the first plan and with every cheaper one after it.
    std::function<void(const SearchResult&)> onPlan;
    /// With anytime, > 0: the improvement stops this many seconds after the first plan (and
    /// at timeoutSeconds at the latest); <= 0: at timeoutSeconds.
    double anytimeSeconds = 0.0;
};

struct SearchStats {
    std::uint64_t expanded = 0;
    std::uint64_t evaluated = 0; ///< heuristic evaluations
    std::uint64_t generated = 0;
    double seconds = 0.0;          ///< search time (grounding not included)
    double groundingSeconds = 0.0; ///< copied from task.stats
    std::size_t planLength = 0;
    std::size_t memoryBytes = 0; ///< peak bytes of the search's state storage
    std::string engine;          ///< which search produced the result: "ehc", "gbfs", "astar"
};

struct SearchResult {
    SearchStatus status = SearchStatus::Unsolvable;
    std::vector<ActionId> plan; ///< indices into task.actions, in order
    /// The plan as PDDL calls "(pick cube1 shelf1 arm1 pos1 up_pos base1)", free parameters
    /// (task.h) resolved: use these rather than task.actions[a].name.
    std::vector<std::string> steps;
    std::int64_t cost = 0; ///< sum of action costs (plan length with unit costs)
    bool provedOptimal = false;
    SearchStats stats;
    /// With SearchOptions::anytime: every plan found, the first one first, each cheaper.
    struct Improvement {
        std::int64_t cost = 0;
        std::size_t length = 0;
        double seconds = 0.0;    ///< since the search started
        double weight = 0.0;     ///< of the weighted A* iteration; 0 for the first plan
        bool eliminated = false; ///< found by removing redundant actions from the plan before
    };
    std::vector<Improvement> improvements;
};

[[nodiscard]] SearchResult search(const GroundTask& task, const SearchOptions& options);

/// The PDDL calls of a plan of the task: action names with their free parameters resolved in
/// the states along the plan from the initial state.
[[nodiscard]] std::vector<std::string> planSteps(const GroundTask& task,
                                                 const std::vector<ActionId>& plan);

} // namespace ts::pddl
