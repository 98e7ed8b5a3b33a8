// SPDX-License-Identifier: Apache-2.0
#pragma once

// Landmarks of a GroundTask (task.h) and the landmark-count heuristic of LAMA (Richter &
// Westphal 2010).
//
// Generation: the h^m landmarks for m = 1 (Zhu & Givan 2003; Keyder, Richter & Helmert 2010),
// a fixpoint over the delete relaxation: LM(p) = {p} for an initial fact, and otherwise
// LM(p) = {p} ∪ ⋂ over the relaxed operators o adding p of LM(o), with LM(o) the union of
// LM(q) over o's preconditions (a clause contributes the intersection over its facts). Every
// fact in LM(p) is true at some point of every plan that reaches p, so the union over the goal
// facts are landmarks of the task (sound for conditional effects, which are relaxed operators
// of their own with the effect condition added to the preconditions). Goal clauses become
// disjunctive landmarks.
// Orderings: q -> p is "natural" when q ∈ LM(p); "greedy-necessary" when q is a precondition
// of every first achiever of p (an achiever o with p ∉ LM(o)), so q must hold right before p
// first becomes true.
//
// Heuristic: the landmarks not yet reached on the path to a state, plus the reached ones that
// are required again (a false goal, or a false greedy-necessary parent of an unreached
// landmark), each priced at its cheapest achiever. It is path-dependent: a state's status
// (the reached landmarks, one bit each) is progressed from its parent's. It is 0 exactly at
// goal states (goal facts and goal clauses are landmarks).

#include <cstdint>
#include <span>
#include <vector>

#include "core/cancel.h"
#include "pddl/heuristics.h"
#include "pddl/task.h"

namespace ts::pddl {

struct Landmark {
    std::vector<FactId> facts;       ///< a disjunction, sorted; one fact for a fact landmark
    bool goal = false;               ///< must hold in the goal state
    bool initial = false;            ///< true in the initial state
    std::vector<ActionId> achievers; ///< actions with a (possibly conditional) effect adding it
};

struct LandmarkGraph {
    std::vector<Landmark> landmarks;
    /// (before, after) index pairs into landmarks, sorted.
    std::vector<std::pair<std::int32_t, std::int32_t>> natural;
    std::vector<std::pair<std::int32_t, std::int32_t>> greedyNecessary;
    /// False when the fixpoint ran out of time: then only the goal landmarks are kept.
    bool complete = true;
    /// The goal is relaxed-unreachable from the initial state (the task is unsolvable).
    bool unreachableGoal = false;
    double seconds = 0.0;
};

/// The h^1 landmarks of the task. The fixpoint stops when `deadline` expires (or after
/// `budgetSeconds` > 0) and then keeps the goal landmarks only.
[[nodiscard]] LandmarkGraph findLandmarks(const GroundTask& task, const core::Deadline& deadline,
                                          double budgetSeconds = 0.0);

/// The landmark-count heuristic over a LandmarkGraph. Not thread-safe (scratch buffers).
class LandmarkCount {
public:
    LandmarkCount(const GroundTask& task, LandmarkGraph graph, CostType costType);

    [[nodiscard]] const LandmarkGraph& graph() const { return graph_; }
    /// Words of one status bitset (one bit per landmark: reached on the path).
    [[nodiscard]] std::size_t statusWords() const { return statusWords_; }

    /// The status of the initial state `state`: the landmarks true in it.
    void initialStatus(const std::uint64_t* state, std::uint64_t* status) const;
    /// The status after a transition into `state`: the parent's plus those true in `state`.
    void progress(const std::uint64_t* parentStatus, const std::uint64_t* state,
                  std::uint64_t* status) const;
    /// The heuristic value of `state` with its status: the summed cost of the landmarks still
    /// needed; 0 exactly when every goal landmark holds.
    [[nodiscard]] std::int64_t evaluate(const std::uint64_t* state, const std::uint64_t* status);
    /// Appends to `out` the actions of `applicable` that achieve a landmark still needed whose
    /// natural parents are all reached (LAMA's preferred operators for h_LM).
    void preferred(const std::uint64_t* state, const std::uint64_t* status,
                   std::span<const ActionId> applicable, std::vector<ActionId>& out);

private:
    [[nodiscard]] bool holds(std::int32_t lm, const std::uint64_t* state) const;

    const GroundTask& task_;
    LandmarkGraph graph_;
    std::size_t statusWords_ = 0;
    std::vector<std::int64_t> cost_;                       ///< per landmark
    std::vector<std::int32_t> factLmBegin_, factLm_;       ///< CSR: fact -> landmarks with it
    std::vector<std::int32_t> parentsBegin_, parents_;     ///< CSR: natural parents
    std::vector<std::int32_t> gnParentsBegin_, gnParents_; ///< CSR: greedy-necessary parents
    std::vector<std::int32_t> goalLms_;
    std::vector<char> needed_; ///< scratch, per landmark
    std::vector<std::uint32_t> mark_;
    std::uint32_t epoch_ = 0;
};

} // namespace ts::pddl
