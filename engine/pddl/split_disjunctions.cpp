// SPDX-License-Identifier: Apache-2.0
#include <algorithm>
#include <string>

#include "pddl/task.h"

namespace ts::pddl {

namespace {

// More copies than this per action would blow up the task; beyond it the widest clauses
// are dropped instead. Dropping a precondition is a relaxation, so heuristics computed on
// the result stay admissible for the original task.
constexpr std::size_t kMaxCopiesPerAction = 256;

bool isSubset(const std::vector<FactId>& a, const std::vector<FactId>& b) {
    return std::includes(b.begin(), b.end(), a.begin(), a.end());
}

} // namespace

GroundTask splitDisjunctions(const GroundTask& task) {
    GroundTask out;
    out.facts = task.facts;
    out.init = task.init;
    out.goal = task.goal;
    // Axioms become actions of cost 0 (task.h), after the task's own.
    const std::vector<GroundAction> axioms = axiomActions(task);
    out.unitCost = task.unitCost && task.goalClauses.empty() && axioms.empty();
    out.stats = task.stats;
    out.actions.reserve(task.actions.size() + axioms.size());

    for (std::size_t k = 0; k < task.actions.size() + axioms.size(); ++k) {
        const bool isAxiom = k >= task.actions.size();
        const GroundAction& action = isAxiom ? axioms[k - task.actions.size()] : task.actions[k];
        std::int64_t cost = isAxiom ? 0 : (task.unitCost ? 1 : action.cost);
        // Clauses already satisfied by the conjunctive precondition go away.
        std::vector<std::vector<FactId>> clauses;
        bool impossible = false;
        for (const auto& clause : action.clauses) {
            bool satisfied = std::any_of(clause.begin(), clause.end(), [&](FactId f) {
                return std::binary_search(action.pre.begin(), action.pre.end(), f);
            });
            if (satisfied) continue;
            if (clause.empty()) impossible = true;
            clauses.push_back(clause);
        }
        if (impossible) continue;
        std::sort(clauses.begin(), clauses.end());
        clauses.erase(std::unique(clauses.begin(), clauses.end()), clauses.end());
        // A clause that contains another clause is implied by it.
        std::vector<std::vector<FactId>> kept;
        for (std::size_t i = 0; i < clauses.size(); ++i) {
            bool implied = false;
            for (std::size_t j = 0; j < clauses.size() && !implied; ++j)
                implied = j != i && isSubset(clauses[j], clauses[i]) &&
                          (clauses[j].size() < clauses[i].size() || j < i);
            if (!implied) kept.push_back(clauses[i]);
        }
        clauses = std::move(kept);
        std::stable_sort(clauses.begin(), clauses.end(),
                         [](const auto& a, const auto& b) { return a.size() < b.size(); });
        std::size_t copies = 1;
        std::size_t usable = 0;
        while (usable < clauses.size() && copies * clauses[usable].size() <= kMaxCopiesPerAction)
            copies *= clauses[usable++].size();
        clauses.resize(usable);

        std::vector<std::vector<FactId>> pres{action.pre};
        for (const auto& clause : clauses) {
            std::vector<std::vector<FactId>> next;
            for (const auto& pre : pres)
                for (FactId f : clause) {
                    std::vector<FactId> p = pre;
                    auto it = std::lower_bound(p.begin(), p.end(), f);
                    if (it == p.end() || *it != f) p.insert(it, f);
                    next.push_back(std::move(p));
                }
            std::sort(next.begin(), next.end());
            next.erase(std::unique(next.begin(), next.end()), next.end());
            pres = std::move(next);
        }
        // Drop dominated copies: a copy whose precondition contains another's.
        std::stable_sort(pres.begin(), pres.end(),
                         [](const auto& a, const auto& b) { return a.size() < b.size(); });
        std::vector<std::vector<FactId>> minimal;
        for (const auto& pre : pres) {
            bool dominated = std::any_of(minimal.begin(), minimal.end(),
                                         [&](const auto& m) { return isSubset(m, pre); });
            if (!dominated) minimal.push_back(pre);
        }
        for (auto& pre : minimal) {
            GroundAction copy;
            copy.name = action.name;
            copy.pre = std::move(pre);
            copy.add = action.add;
            copy.del = action.del;
            copy.effects = action.effects;
            copy.cost = cost;
            out.actions.push_back(std::move(copy));
        }
    }

    for (std::size_t i = 0; i < task.goalClauses.size(); ++i) {
        const auto& clause = task.goalClauses[i];
        FactId aux = FactId(out.facts.size());
        out.facts.push_back("(goal-clause-" + std::to_string(i) + ")");
        out.goal.push_back(aux);
        for (FactId f : clause) {
            GroundAction achieve;
            achieve.name = "(achieve-goal-clause-" + std::to_string(i) + " " +
                           task.facts[std::size_t(f)] + ")";
            achieve.pre = {f};
            achieve.add = {aux};
            achieve.cost = 0;
            out.actions.push_back(std::move(achieve));
        }
    }
    std::sort(out.goal.begin(), out.goal.end());
    out.goal.erase(std::unique(out.goal.begin(), out.goal.end()), out.goal.end());
    out.stats.actions = out.actions.size();
    out.stats.facts = out.facts.size();
    return out;
}

} // namespace ts::pddl
