// SPDX-License-Identifier: Apache-2.0
#pragma once

// A tiny, obviously correct uniform-cost search over a GroundTask, written straight from the
// semantics in task.h. The tests use it to check the grounder independently of the real
// searches (which are tested in their own files).

#include <algorithm>
#include <cstdint>
#include <map>
#include <queue>
#include <set>
#include <string>
#include <vector>

#include "pddl/plan_io.h"
#include "pddl/task.h"

namespace ts::pddl::testing {

using State = std::vector<char>;

inline bool holds(const State& s, const std::vector<FactId>& conj) {
    return std::all_of(conj.begin(), conj.end(), [&](FactId f) { return s[std::size_t(f)] != 0; });
}

inline bool holdsClauses(const State& s, const std::vector<std::vector<FactId>>& clauses) {
    return std::all_of(clauses.begin(), clauses.end(), [&](const std::vector<FactId>& c) {
        return std::any_of(c.begin(), c.end(), [&](FactId f) { return s[std::size_t(f)] != 0; });
    });
}

inline bool applicable(const GroundAction& a, const State& s) {
    return holds(s, a.pre) && holdsClauses(s, a.clauses);
}

inline State apply(const GroundAction& a, const State& s) {
    State next = s;
    std::vector<FactId> adds = a.add;
    std::vector<FactId> dels = a.del;
    for (const auto& e : a.effects)
        if (holds(s, e.condition)) {
            adds.insert(adds.end(), e.add.begin(), e.add.end());
            dels.insert(dels.end(), e.del.begin(), e.del.end());
        }
    for (auto f : dels)
        next[std::size_t(f)] = 0;
    for (auto f : adds)
        next[std::size_t(f)] = 1;
    return next;
}

inline State initialState(const GroundTask& t) {
    State s(t.facts.size(), 0);
    for (auto f : t.init)
        s[std::size_t(f)] = 1;
    return s;
}

inline bool isGoal(const GroundTask& t, const State& s) {
    return holds(s, t.goal) && holdsClauses(s, t.goalClauses);
}

struct UcsResult {
    bool solved = false;
    std::int64_t cost = 0;
    std::vector<ActionId> plan;
    std::size_t states = 0; ///< states reached (all of them when unsolved or exhaustive)
};

/// Uniform-cost search; with exhaustive, keeps going to count every reachable state.
inline UcsResult uniformCost(const GroundTask& t, bool exhaustive = false,
                             std::size_t maxStates = 500000) {
    UcsResult r;
    std::map<State, std::pair<std::int64_t, std::pair<ActionId, State>>> best;
    using Entry = std::pair<std::int64_t, State>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    const State init = initialState(t);
    best[init] = {0, {-1, {}}};
    open.push({0, init});
    std::set<State> closed;
    while (!open.empty() && best.size() < maxStates) {
        const std::int64_t g = open.top().first;
        const State s = open.top().second;
        open.pop();
        if (closed.contains(s)) continue;
        closed.insert(s);
        if (!r.solved && isGoal(t, s)) {
            r.solved = true;
            r.cost = g;
            State cur = s;
            while (true) {
                const auto& info = best.at(cur).second;
                if (info.first < 0) break;
                r.plan.push_back(info.first);
                cur = info.second;
            }
            std::reverse(r.plan.begin(), r.plan.end());
            if (!exhaustive) break;
        }
        for (std::size_t i = 0; i < t.actions.size(); ++i) {
            const auto& a = t.actions[i];
            if (!applicable(a, s)) continue;
            State next = apply(a, s);
            const std::int64_t ng = g + (t.unitCost ? 1 : a.cost);
            auto it = best.find(next);
            if (it == best.end() || ng < it->second.first) {
                best[next] = {ng, {ActionId(i), s}};
                open.push({ng, next});
            }
        }
    }
    r.states = best.size();
    return r;
}

inline std::vector<PlanStep> toSteps(const GroundTask& t, const std::vector<ActionId>& plan) {
    std::vector<PlanStep> steps;
    for (auto id : plan) {
        auto step = parseStep(t.actions[std::size_t(id)].name);
        if (step) steps.push_back(*step);
    }
    return steps;
}

} // namespace ts::pddl::testing
