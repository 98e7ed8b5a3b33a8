// SPDX-License-Identifier: Apache-2.0
#pragma once

// The search-side view of a GroundTask: a trie-based successor generator over the
// conjunctive preconditions (clauses checked at the leaves), state progression on packed
// states, the goal test, and the stop conditions every search polls.

#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "core/cancel.h"
#include "core/progress.h"
#include "pddl/axioms.h"
#include "pddl/search.h"
#include "pddl/task.h"

namespace ts::pddl {

class SearchSpace {
public:
    explicit SearchSpace(const GroundTask& task);

    [[nodiscard]] std::size_t words() const { return words_; }
    [[nodiscard]] const GroundTask& task() const { return task_; }
    [[nodiscard]] std::int64_t cost(ActionId a) const { return cost_[std::size_t(a)]; }

    /// Applicable actions of `state`, in an order fixed by the task (deterministic).
    void applicable(const std::uint64_t* state, std::vector<ActionId>& out) const;
    [[nodiscard]] bool isApplicable(const std::uint64_t* state, ActionId a) const;
    /// Writes the successor of `state` under `a` into `out` (words() words), its derived
    /// facts evaluated (axioms.h).
    void apply(const std::uint64_t* state, ActionId a, std::uint64_t* out) const {
        const auto ai = std::size_t(a);
        if (conditional_[ai]) {
            applyConditional(state, a, out);
        } else {
            std::memcpy(out, state, words_ * 8);
            const FactId* facts = effectFacts_.data();
            for (std::int32_t k = effectBegin_[ai]; k < delEnd_[ai]; ++k)
                out[std::size_t(facts[k]) >> 6] &= ~(1ull << (facts[k] & 63));
            for (std::int32_t k = delEnd_[ai]; k < effectBegin_[ai + 1]; ++k)
                out[std::size_t(facts[k]) >> 6] |= 1ull << (facts[k] & 63);
        }
        if (!axioms_.empty()) axioms_.evaluate(out);
    }
    [[nodiscard]] bool isGoal(const std::uint64_t* state) const;
    [[nodiscard]] std::vector<std::uint64_t> initialState() const;

    [[nodiscard]] static bool test(const std::uint64_t* s, FactId f) {
        return (s[std::size_t(f) >> 6] >> (f & 63)) & 1u;
    }

private:
    /// A trie node: the actions whose preconditions end here, and children by next
    /// precondition fact. A node with many children (typically one per value of a state
    /// variable, "(at truck1 ?l)") finds the true ones from the state's words under a mask
    /// instead of testing each: the decision-tree switch of Fast Downward's successor
    /// generator without needing the variables.
    struct Node {
        std::int32_t immediateBegin, immediateEnd;   ///< into immediate_
        std::int32_t childBegin, childEnd;           ///< into children_
        std::int32_t switchBegin = 0, switchEnd = 0; ///< into switch_: (word, mask) pairs
        std::int32_t lookupBegin = 0;                ///< into childOf_, indexed by fact - base
        FactId lookupBase = 0;
    };
    std::int32_t build(std::vector<ActionId>& order, std::size_t lo, std::size_t hi,
                       std::size_t depth);
    void collect(std::int32_t node, const std::uint64_t* state, std::vector<ActionId>& out) const;
    [[nodiscard]] bool clausesHold(const std::uint64_t* state, ActionId a) const;
    void applyConditional(const std::uint64_t* state, ActionId a, std::uint64_t* out) const;

    const GroundTask& task_;
    std::size_t words_;
    std::vector<std::int64_t> cost_;
    std::vector<Node> nodes_;
    std::vector<ActionId> immediate_;
    std::vector<std::pair<FactId, std::int32_t>> children_;
    std::vector<std::pair<std::int32_t, std::uint64_t>> switch_;
    std::vector<std::int32_t> childOf_;
    std::vector<char> hasClauses_;
    /// Unconditional effects in one array (actions without conditional effects are applied
    /// from here): per action [effectBegin_[a], delEnd_[a]) deletes, then adds up to
    /// effectBegin_[a + 1].
    std::vector<std::int32_t> effectBegin_, delEnd_;
    std::vector<FactId> effectFacts_;
    std::vector<char> conditional_;
    std::vector<std::uint64_t> goalMask_;
    AxiomEvaluator axioms_;
};

/// The stop conditions: deadline, cancel token, memory limit, and progress reports.
class SearchLimits {
public:
    explicit SearchLimits(const SearchOptions& options);
    /// Checks the clock every (mask + 1) calls; true when the search must stop.
    bool stop(std::size_t bytes, std::uint32_t mask, const char* phase = "search") {
        if ((++calls_ & mask) != 0) return false;
        return check(bytes, phase);
    }
    [[nodiscard]] SearchStatus reason() const { return reason_; }
    [[nodiscard]] double elapsed() const { return deadline_.elapsed(); }
    [[nodiscard]] std::size_t peakBytes() const { return peakBytes_; }
    void note(std::size_t bytes) { peakBytes_ = std::max(peakBytes_, bytes); }
    std::uint64_t* expandedCounter = nullptr; ///< for progress reports

private:
    bool check(std::size_t bytes, const char* phase);
    core::Deadline deadline_;
    std::size_t memoryLimit_;
    core::ProgressCallback progress_;
    std::uint32_t calls_ = 0;
    double lastProgress_ = 0.0;
    std::size_t peakBytes_ = 0;
    SearchStatus reason_ = SearchStatus::Solved;
};

} // namespace ts::pddl
