// SPDX-License-Identifier: Apache-2.0
#include "pddl/search_space.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "pddl/heuristics.h"

namespace ts::pddl {

SearchSpace::SearchSpace(const GroundTask& task)
    : task_(task), words_(wordsFor(task.facts.size())) {
    cost_.resize(task.actions.size());
    std::vector<ActionId> order;
    for (std::size_t a = 0; a < task.actions.size(); ++a) {
        cost_[a] = task.unitCost ? 1 : task.actions[a].cost;
        const auto& clauses = task.actions[a].clauses;
        bool impossible =
            std::any_of(clauses.begin(), clauses.end(), [](const auto& c) { return c.empty(); });
        if (!impossible) order.push_back(ActionId(a));
    }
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
    nodes_[std::size_t(index)].childEnd = std::int32_t(children_.size());
    return index;
}

void SearchSpace::collect(std::int32_t index, const std::uint64_t* state,
                          std::vector<ActionId>& out) const {
    const Node& node = nodes_[std::size_t(index)];
    for (std::int32_t k = node.immediateBegin; k < node.immediateEnd; ++k) {
        ActionId a = immediate_[std::size_t(k)];
        const auto& clauses = task_.actions[std::size_t(a)].clauses;
        bool ok = true;
        for (const auto& clause : clauses) {
            bool any = false;
            for (FactId f : clause)
                if (test(state, f)) {
                    any = true;
                    break;
                }
            if (!any) {
                ok = false;
                break;
            }
        }
        if (ok) out.push_back(a);
    }
    for (std::int32_t k = node.childBegin; k < node.childEnd; ++k) {
        const auto& [f, child] = children_[std::size_t(k)];
        if (test(state, f)) collect(child, state, out);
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

void SearchSpace::apply(const std::uint64_t* state, ActionId a, std::uint64_t* out) const {
    const GroundAction& action = task_.actions[std::size_t(a)];
    std::memcpy(out, state, words_ * 8);
    auto clear = [&](FactId f) { out[std::size_t(f) >> 6] &= ~(1ull << (f & 63)); };
    auto set = [&](FactId f) { out[std::size_t(f) >> 6] |= 1ull << (f & 63); };
    if (action.effects.empty()) {
        for (FactId f : action.del)
            clear(f);
        for (FactId f : action.add)
            set(f);
        return;
    }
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
    return packState(task_.init, task_.facts.size());
}

SearchLimits::SearchLimits(const SearchOptions& options)
    : deadline_(options.timeoutSeconds, options.cancel),
      memoryLimit_(options.memoryLimitMB * std::size_t(1024) * 1024), progress_(options.progress) {}

bool SearchLimits::stop(std::size_t bytes, std::uint32_t mask, const char* phase) {
    if ((++calls_ & mask) != 0) return false;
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
