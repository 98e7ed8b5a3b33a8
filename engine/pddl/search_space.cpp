// SPDX-License-Identifier: Apache-2.0
#include "pddl/search_space.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <string>

#include "pddl/heuristics.h"

namespace ts::pddl {

SearchSpace::SearchSpace(const GroundTask& task)
    : task_(task), words_(wordsFor(task.facts.size())), axioms_(task) {
    const std::size_t n = task.actions.size();
    cost_.resize(n);
    hasClauses_.assign(n, 0);
    conditional_.assign(n, 0);
    effectBegin_.assign(n + 1, 0);
    delEnd_.assign(n, 0);
    std::vector<ActionId> order;
    for (std::size_t a = 0; a < n; ++a) {
        const GroundAction& action = task.actions[a];
        cost_[a] = task.unitCost ? 1 : action.cost;
        hasClauses_[a] = action.clauses.empty() ? 0 : 1;
        conditional_[a] = action.effects.empty() ? 0 : 1;
        effectBegin_[a] = std::int32_t(effectFacts_.size());
        effectFacts_.insert(effectFacts_.end(), action.del.begin(), action.del.end());
        delEnd_[a] = std::int32_t(effectFacts_.size());
        effectFacts_.insert(effectFacts_.end(), action.add.begin(), action.add.end());
        const auto& clauses = action.clauses;
        bool impossible =
            std::any_of(clauses.begin(), clauses.end(), [](const auto& c) { return c.empty(); });
        if (!impossible) order.push_back(ActionId(a));
    }
    effectBegin_[n] = std::int32_t(effectFacts_.size());
    std::stable_sort(order.begin(), order.end(), [&](ActionId x, ActionId y) {
        return task.actions[std::size_t(x)].pre < task.actions[std::size_t(y)].pre;
    });
    build(order, 0, order.size(), 0);
    goalMask_ = packState(task.goal, task.facts.size());
}

std::int32_t SearchSpace::build(std::vector<ActionId>& order, std::size_t lo, std::size_t hi,
                                std::size_t depth) {
    std::int32_t index = std::int32_t(nodes_.size());
    nodes_.push_back({});
    std::int32_t immediateBegin = std::int32_t(immediate_.size());
    std::size_t i = lo;
    while (i < hi && task_.actions[std::size_t(order[i])].pre.size() == depth)
        immediate_.push_back(order[i++]);
    // Immediate actions keep increasing id order inside a node.
    std::sort(immediate_.begin() + immediateBegin, immediate_.end());
    std::int32_t immediateEnd = std::int32_t(immediate_.size());
    std::vector<std::pair<FactId, std::pair<std::size_t, std::size_t>>> groups;
    while (i < hi) {
        FactId f = task_.actions[std::size_t(order[i])].pre[depth];
        std::size_t j = i;
        while (j < hi && task_.actions[std::size_t(order[j])].pre[depth] == f)
            ++j;
        groups.push_back({f, {i, j}});
        i = j;
    }
    std::vector<std::pair<FactId, std::int32_t>> kids;
    for (const auto& [f, range] : groups)
        kids.emplace_back(f, build(order, range.first, range.second, depth + 1));
    Node& node = nodes_[std::size_t(index)];
    node.immediateBegin = immediateBegin;
    node.immediateEnd = immediateEnd;
    node.childBegin = std::int32_t(children_.size());
    children_.insert(children_.end(), kids.begin(), kids.end());
    node.childEnd = std::int32_t(children_.size());
    // Children come in increasing fact order; a switch keeps that order.
    constexpr std::size_t kSwitchFrom = 6;
    if (kids.size() >= kSwitchFrom) {
        const FactId base = kids.front().first, last = kids.back().first;
        if (std::size_t(last - base) <= 16 * kids.size() + 64) {
            node.switchBegin = std::int32_t(switch_.size());
            for (const auto& [f, child] : kids) {
                const auto w = std::int32_t(f >> 6);
                if (switch_.size() == std::size_t(node.switchBegin) || switch_.back().first != w)
                    switch_.emplace_back(w, 0);
                switch_.back().second |= 1ull << (f & 63);
            }
            node.switchEnd = std::int32_t(switch_.size());
            node.lookupBegin = std::int32_t(childOf_.size());
            node.lookupBase = base;
            childOf_.resize(childOf_.size() + std::size_t(last - base) + 1, -1);
            for (const auto& [f, child] : kids)
                childOf_[std::size_t(node.lookupBegin + (f - base))] = child;
        }
    }
    return index;
}

bool SearchSpace::clausesHold(const std::uint64_t* state, ActionId a) const {
    for (const auto& clause : task_.actions[std::size_t(a)].clauses) {
        bool any = false;
        for (FactId f : clause)
            if (test(state, f)) {
                any = true;
                break;
            }
        if (!any) return false;
    }
    return true;
}

void SearchSpace::collect(std::int32_t index, const std::uint64_t* state,
                          std::vector<ActionId>& out) const {
    const Node& node = nodes_[std::size_t(index)];
    auto emit = [&](const Node& n) {
        for (std::int32_t k = n.immediateBegin; k < n.immediateEnd; ++k) {
            ActionId a = immediate_[std::size_t(k)];
            if (!hasClauses_[std::size_t(a)] || clausesHold(state, a)) out.push_back(a);
        }
    };
    // Leaves (most nodes reached) are handled here rather than by a call.
    auto visit = [&](std::int32_t child) {
        const Node& c = nodes_[std::size_t(child)];
        if (c.childBegin == c.childEnd)
            emit(c);
        else
            collect(child, state, out);
    };
    emit(node);
    if (node.switchEnd > node.switchBegin) {
        for (std::int32_t k = node.switchBegin; k < node.switchEnd; ++k) {
            const auto [w, mask] = switch_[std::size_t(k)];
            std::uint64_t bits = state[std::size_t(w)] & mask;
            while (bits) {
                const FactId f = FactId(w * 64 + std::countr_zero(bits));
                bits &= bits - 1;
                visit(childOf_[std::size_t(node.lookupBegin + (f - node.lookupBase))]);
            }
        }
        return;
    }
    for (std::int32_t k = node.childBegin; k < node.childEnd; ++k) {
        const auto& [f, child] = children_[std::size_t(k)];
        if (test(state, f)) visit(child);
    }
}

void SearchSpace::applicable(const std::uint64_t* state, std::vector<ActionId>& out) const {
    out.clear();
    if (!nodes_.empty()) collect(0, state, out);
}

bool SearchSpace::isApplicable(const std::uint64_t* state, ActionId a) const {
    const GroundAction& action = task_.actions[std::size_t(a)];
    for (FactId f : action.pre)
        if (!test(state, f)) return false;
    for (const auto& clause : action.clauses)
        if (std::none_of(clause.begin(), clause.end(), [&](FactId f) { return test(state, f); }))
            return false;
    return true;
}

void SearchSpace::applyConditional(const std::uint64_t* state, ActionId a,
                                   std::uint64_t* out) const {
    std::memcpy(out, state, words_ * 8);
    auto clear = [&](FactId f) { out[std::size_t(f) >> 6] &= ~(1ull << (f & 63)); };
    auto set = [&](FactId f) { out[std::size_t(f) >> 6] |= 1ull << (f & 63); };
    const auto ai = std::size_t(a);
    const GroundAction& action = task_.actions[ai];
    // Conditions are evaluated in the state before the action; deletes before adds.
    std::uint64_t firedSmall = 0;
    std::vector<char> firedLarge;
    std::size_t n = action.effects.size();
    if (n > 64) firedLarge.assign(n, 0);
    for (std::size_t e = 0; e < n; ++e) {
        const auto& cond = action.effects[e].condition;
        bool holds =
            std::all_of(cond.begin(), cond.end(), [&](FactId f) { return test(state, f); });
        if (!holds) continue;
        if (n > 64)
            firedLarge[e] = 1;
        else
            firedSmall |= 1ull << e;
    }
    auto fired = [&](std::size_t e) {
        return n > 64 ? firedLarge[e] != 0 : ((firedSmall >> e) & 1u);
    };
    for (FactId f : action.del)
        clear(f);
    for (std::size_t e = 0; e < n; ++e)
        if (fired(e))
            for (FactId f : action.effects[e].del)
                clear(f);
    for (FactId f : action.add)
        set(f);
    for (std::size_t e = 0; e < n; ++e)
        if (fired(e))
            for (FactId f : action.effects[e].add)
                set(f);
}

bool SearchSpace::isGoal(const std::uint64_t* state) const {
    for (std::size_t w = 0; w < words_; ++w)
        if ((state[w] & goalMask_[w]) != goalMask_[w]) return false;
    for (const auto& clause : task_.goalClauses)
        if (std::none_of(clause.begin(), clause.end(), [&](FactId f) { return test(state, f); }))
            return false;
    return true;
}

std::vector<std::uint64_t> SearchSpace::initialState() const {
    std::vector<std::uint64_t> s = packState(task_.init, task_.facts.size());
    axioms_.evaluate(s.data());
    return s;
}

SearchLimits::SearchLimits(const SearchOptions& options)
    : deadline_(options.timeoutSeconds, options.cancel),
      memoryLimit_(options.memoryLimitMB * std::size_t(1024) * 1024), progress_(options.progress) {}

bool SearchLimits::check(std::size_t bytes, const char* phase) {
    peakBytes_ = std::max(peakBytes_, bytes);
    if (deadline_.cancelled()) {
        reason_ = SearchStatus::Cancelled;
        return true;
    }
    double now = deadline_.elapsed();
    if (deadline_.expired()) {
        reason_ = SearchStatus::Timeout;
        return true;
    }
    if (memoryLimit_ > 0 && bytes > memoryLimit_) {
        reason_ = SearchStatus::MemoryLimit;
        return true;
    }
    if (progress_ && now - lastProgress_ >= 0.1) {
        lastProgress_ = now;
        core::Progress p;
        p.phase = "search";
        p.detail = std::string(phase);
        if (expandedCounter) p.detail += ": " + std::to_string(*expandedCounter) + " expanded";
        progress_(p);
    }
    return false;
}

} // namespace ts::pddl
