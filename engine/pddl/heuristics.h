// SPDX-License-Identifier: Apache-2.0
#pragma once

// Delete-relaxation heuristics over a GroundTask (task.h), all evaluated on a packed state
// (one bit per fact, 64 facts per word, see state_registry.h):
// - h_max and h_add (Bonet & Geffner 2001) by a Dijkstra-style, counter-based relaxed
//   exploration over one relaxed operator per (action, effect);
// - h_FF (Hoffmann & Nebel 2001): a relaxed plan extracted along h_add's cheapest supporters,
//   its cost, and the actions it uses (for helpful / preferred actions);
// - LM-cut (Helmert & Domshlak 2009), admissible, on splitDisjunctions(task).
// Axioms (derived predicates, task.h) are relaxed operators of cost 0 that never appear in a
// relaxed plan's actions. Clauses (disjunctive preconditions) are nodes of the relaxed graph that
// are reached when their cheapest fact is. Conditional effects are separate relaxed operators;
// LM-cut shares one cost among the effects of an action, which keeps it admissible. Evaluators are
// not thread-safe: use one per thread. Ties break on the lowest index.

#include <cstdint>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "pddl/task.h"

namespace ts::pddl {

inline constexpr std::int64_t kInfiniteCost = std::numeric_limits<std::int64_t>::max() / 4;

/// How relaxed heuristics price actions: the task's costs, every action 1, or cost + 1
/// (LAMA's choice for satisficing search with zero-cost actions).
enum class CostType { Actual, Unit, PlusOne };

/// Packs a sorted fact list into a bitset of `wordsFor(task)` words.
[[nodiscard]] std::size_t wordsFor(std::size_t factCount);
[[nodiscard]] std::vector<std::uint64_t> packState(std::span<const FactId> facts,
                                                   std::size_t factCount);

/// The relaxed planning graph shared by h_max, h_add and h_FF.
class RelaxedExploration {
public:
    RelaxedExploration(const GroundTask& task, CostType costType);

    /// Replaces the goal (a subset of the task's goal, used by the goal agenda). Clauses must
    /// be clauses of the task's goal.
    void setGoal(std::span<const FactId> goal, std::span<const std::vector<FactId>> clauses);
    void resetGoal();

    /// h_add of the state (kInfiniteCost when the goal is relaxed-unreachable).
    [[nodiscard]] std::int64_t hAdd(const std::uint64_t* state);
    [[nodiscard]] std::int64_t hMax(const std::uint64_t* state);
    /// h_FF: the cost of a relaxed plan along h_add supporters; `relaxedPlan` receives its
    /// distinct actions (in extraction order, goal side first).
    [[nodiscard]] std::int64_t hFF(const std::uint64_t* state, std::vector<ActionId>& relaxedPlan);

    /// Relaxed operators after merging (see the constructor).
    [[nodiscard]] std::size_t operatorCount() const { return ops_.size(); }

private:
    /// A relaxed operator. Operators of equal cost and adds whose preconditions differ in one
    /// fact only (pick with any current arm position) are merged into one whose differing
    /// facts form a clause node; `choices` then maps that clause's supporting fact to the
    /// concrete action. Values are unchanged: a clause costs what its cheapest fact costs.
    struct Op {
        ActionId action; ///< -1 for a merged operator
        std::int32_t preBegin;
        std::int32_t preCount;
        std::int32_t addBegin;
        std::int32_t addCount;
        std::int64_t cost;
        std::int32_t choiceNode = -1;
        std::int32_t choiceBegin = 0, choiceCount = 0; ///< into choices_, sorted by fact
    };
    [[nodiscard]] ActionId supportingAction(const Op& op) const;
    template <bool kMax> std::int64_t explore(const std::uint64_t* state, bool stopAtGoal);
    void push(std::int64_t cost, std::int32_t node);

    std::int32_t facts_ = 0;
    std::int32_t actions_ = 0; ///< of the task; relaxed ops of axioms come after (task.h)
    std::int32_t nodes_ = 0;   ///< facts, then clause nodes
    std::vector<Op> ops_;
    std::vector<std::int32_t> opPre_; ///< nodes
    std::vector<FactId> opAdd_;
    std::vector<std::int32_t> nodeOpsBegin_, nodeOps_;         ///< CSR: node -> ops
    std::vector<std::int32_t> factClausesBegin_, factClauses_; ///< CSR: fact -> clause nodes
    std::vector<std::int32_t> clauseFactsBegin_, clauseFacts_; ///< CSR: clause -> facts
    std::vector<std::int32_t> zeroPreOps_;
    std::vector<std::vector<FactId>> taskGoalClauses_;
    std::vector<std::int32_t> goalClauseNode_; ///< per task goal clause
    std::vector<FactId> taskGoal_;
    std::vector<std::int32_t> goalNodes_;
    std::vector<char> isGoalNode_;
    std::vector<std::int64_t> actionCost_;
    std::vector<std::vector<FactId>> actionDel_;

    // Per evaluation.
    std::vector<std::int64_t> nodeCost_;
    std::vector<std::int32_t> nodeSupport_; ///< fact: op; clause: fact
    struct OpState {
        std::int64_t preCost;   ///< sum (h_add) or max (h_max) of the reached preconditions
        std::int32_t remaining; ///< preconditions not reached yet
    };
    std::vector<OpState> opState_, opStateInit_; ///< one cache line holds both counters
    std::vector<std::pair<FactId, ActionId>> choices_;
    std::vector<std::pair<std::int64_t, std::int32_t>> heap_;
    std::vector<std::vector<std::int32_t>> buckets_; ///< monotone bucket queue, small costs
    std::size_t bucketCursor_ = 0, bucketHead_ = 0, bucketCount_ = 0;
    bool useHeap_ = false;
    std::vector<std::uint32_t> opMark_, actionMark_, nodeMark_;
    std::vector<std::uint32_t> availMark_; ///< h_FF: fact added by a selected action ...
    std::vector<std::int64_t> availAt_;    ///< ... whose preconditions cost this much
    std::uint32_t epoch_ = 0;
    std::vector<std::int32_t> stack_;
};

/// LM-cut (Helmert & Domshlak 2009) on the STRIPS-with-conditional-effects task
/// splitDisjunctions(task); admissible for the original task's action costs. As in Fast
/// Downward: one full h_max exploration per state (bucket queue, every operator remembers its
/// h_max supporter), then per landmark only the goal zone, the cut and an incremental h_max
/// update from the operators whose cost the cut lowered.
class LmCut {
public:
    explicit LmCut(const GroundTask& task);
    /// h^LM-cut of a packed state of the original task (kInfiniteCost on a dead end).
    [[nodiscard]] std::int64_t evaluate(const std::uint64_t* state);
    /// Landmarks (cuts) found by the last evaluate().
    [[nodiscard]] std::size_t lastLandmarks() const { return lastLandmarks_; }

private:
    struct Op {
        std::int32_t preBegin, preCount, addBegin, addCount;
        std::int32_t action;    ///< action of the split task (cost shared by its effects)
        std::int32_t remaining; ///< preconditions not reached yet
        std::int32_t supporter; ///< h_max supporter (a costliest precondition), -1: unreached
        std::int32_t pad = 0;
        std::int64_t cost;          ///< the action's current (cut-reduced) cost
        std::int64_t supporterCost; ///< h_max of the supporter
    };
    /// Dijkstra queue of (cost, fact): buckets for costs below a bound, a heap above.
    class Queue {
    public:
        void push(std::int64_t cost, std::int32_t fact);
        bool pop(std::int64_t& cost, std::int32_t& fact);

    private:
        static constexpr std::int64_t kBucketLimit = 1 << 14;
        static constexpr std::size_t kNoCursor = ~std::size_t(0);
        std::vector<std::vector<std::int32_t>> buckets_;
        std::size_t cursor_ = kNoCursor, count_ = 0;
        std::vector<std::pair<std::int64_t, std::int32_t>> heap_;
    };
    void firstExploration(const std::uint64_t* state);
    void incrementalExploration();
    void enqueueIfCheaper(FactId f, std::int64_t cost) {
        if (cost < factCost_[std::size_t(f)]) {
            factCost_[std::size_t(f)] = cost;
            queue_.push(cost, f);
        }
    }
    [[nodiscard]] std::int64_t goalCost(FactId& designated) const;

    std::int32_t facts_ = 0; ///< of the split task; fact facts_ is the artificial "true" fact
    std::int32_t origFacts_ = 0, origWords_ = 0;
    std::vector<Op> ops_;
    std::vector<FactId> opPre_, opAdd_;
    std::vector<std::int32_t> factOpsBegin_, factOps_;     ///< CSR: fact -> ops needing it
    std::vector<std::int32_t> achieversBegin_, achievers_; ///< CSR: fact -> ops adding it
    std::vector<std::int32_t> actionOpsBegin_, actionOps_; ///< CSR: action -> its ops
    std::vector<FactId> goal_;
    bool goalImpossible_ = false;
    std::vector<std::int64_t> baseCost_; ///< per split action

    std::vector<std::int64_t> factCost_; ///< h_max under the current costs
    Queue queue_;
    std::vector<std::uint32_t> zone_, before_, actionInCut_; ///< round stamps
    std::uint32_t round_ = 0;
    std::vector<std::int32_t> stack_, cutActions_;
    std::size_t lastLandmarks_ = 0;
};

} // namespace ts::pddl
