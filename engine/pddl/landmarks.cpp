// SPDX-License-Identifier: Apache-2.0
#include "pddl/landmarks.h"

#include <algorithm>
#include <chrono>
#include <deque>
#include <map>
#include <string>

namespace ts::pddl {

namespace {

// A relaxed operator: an action's unconditional part, or one conditional effect of it (with
// the effect condition among the preconditions).
struct RelaxedOp {
    ActionId action;
    std::vector<FactId> pre; ///< sorted, unique
    std::vector<FactId> add;
};

bool sortedContains(const std::vector<FactId>& v, FactId f) {
    return std::binary_search(v.begin(), v.end(), f);
}

void unionInto(std::vector<FactId>& into, const std::vector<FactId>& other,
               std::vector<FactId>& scratch) {
    scratch.clear();
    std::set_union(into.begin(), into.end(), other.begin(), other.end(),
                   std::back_inserter(scratch));
    into.swap(scratch);
}

void intersectInto(std::vector<FactId>& into, const std::vector<FactId>& other,
                   std::vector<FactId>& scratch) {
    scratch.clear();
    std::set_intersection(into.begin(), into.end(), other.begin(), other.end(),
                          std::back_inserter(scratch));
    into.swap(scratch);
}

// CSR adjacency from (key, value) pairs.
void buildCsr(std::size_t keys, std::vector<std::pair<std::int32_t, std::int32_t>>& pairs,
              std::vector<std::int32_t>& begin, std::vector<std::int32_t>& values) {
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    begin.assign(keys + 1, 0);
    for (const auto& [k, v] : pairs)
        ++begin[std::size_t(k) + 1];
    for (std::size_t k = 0; k < keys; ++k)
        begin[k + 1] += begin[k];
    values.resize(pairs.size());
    std::vector<std::int32_t> fill(begin.begin(), begin.end() - 1);
    for (const auto& [k, v] : pairs)
        values[std::size_t(fill[std::size_t(k)]++)] = v;
}

} // namespace

LandmarkGraph findLandmarks(const GroundTask& task, const core::Deadline& deadline,
                            double budgetSeconds) {
    if (!task.axioms.empty() || !task.negatedDerived.empty()) {
        // Axioms as actions of cost 0 (task.h): their ids follow the task's actions.
        GroundTask relaxed;
        relaxed.facts = task.facts;
        relaxed.init = task.init;
        relaxed.goal = task.goal;
        relaxed.goalClauses = task.goalClauses;
        relaxed.unitCost = task.unitCost;
        relaxed.actions = task.actions;
        for (auto& a : axiomActions(task))
            relaxed.actions.push_back(std::move(a));
        return findLandmarks(relaxed, deadline, budgetSeconds);
    }
    const auto start = std::chrono::steady_clock::now();
    auto outOfTime = [&] {
        if (deadline.stop()) return true;
        if (budgetSeconds <= 0) return false;
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >
               budgetSeconds;
    };
    LandmarkGraph graph;
    const std::size_t n = task.facts.size();

    // Relaxed operators; actions with an empty clause can never apply.
    std::vector<RelaxedOp> ops;
    for (std::size_t a = 0; a < task.actions.size(); ++a) {
        const GroundAction& action = task.actions[a];
        if (std::any_of(action.clauses.begin(), action.clauses.end(),
                        [](const auto& c) { return c.empty(); }))
            continue;
        if (!action.add.empty()) ops.push_back({ActionId(a), action.pre, action.add});
        for (const auto& e : action.effects) {
            if (e.add.empty()) continue;
            RelaxedOp op{ActionId(a), action.pre, e.add};
            op.pre.insert(op.pre.end(), e.condition.begin(), e.condition.end());
            std::sort(op.pre.begin(), op.pre.end());
            op.pre.erase(std::unique(op.pre.begin(), op.pre.end()), op.pre.end());
            ops.push_back(std::move(op));
        }
    }
    // Clauses of the actions, each a node reached with its first fact.
    std::vector<std::int32_t> actionClauseBegin(task.actions.size() + 1, 0);
    std::vector<const std::vector<FactId>*> clauses;
    for (std::size_t a = 0; a < task.actions.size(); ++a) {
        actionClauseBegin[a] = std::int32_t(clauses.size());
        for (const auto& c : task.actions[a].clauses)
            clauses.push_back(&c);
    }
    actionClauseBegin[task.actions.size()] = std::int32_t(clauses.size());

    std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
    std::vector<std::int32_t> factOpsBegin, factOps; // fact -> ops with it as a precondition
    for (std::size_t o = 0; o < ops.size(); ++o)
        for (FactId f : ops[o].pre)
            pairs.push_back({f, std::int32_t(o)});
    buildCsr(n, pairs, factOpsBegin, factOps);
    pairs.clear();
    std::vector<std::int32_t> factClausesBegin, factClauses; // fact -> clauses with it
    for (std::size_t c = 0; c < clauses.size(); ++c)
        for (FactId f : *clauses[c])
            pairs.push_back({f, std::int32_t(c)});
    buildCsr(n, pairs, factClausesBegin, factClauses);
    pairs.clear();
    std::vector<std::int32_t> clauseOpsBegin, clauseOps; // clause -> ops of its action
    for (std::size_t o = 0; o < ops.size(); ++o) {
        const auto a = std::size_t(ops[o].action);
        for (std::int32_t c = actionClauseBegin[a]; c < actionClauseBegin[a + 1]; ++c)
            pairs.push_back({c, std::int32_t(o)});
    }
    buildCsr(clauses.size(), pairs, clauseOpsBegin, clauseOps);

    std::vector<std::vector<FactId>> lm(n);
    std::vector<char> reached(n, 0), initial(n, 0), clauseReached(clauses.size(), 0);
    std::vector<std::int32_t> remaining(ops.size());
    std::vector<char> queued(ops.size(), 0);
    std::deque<std::int32_t> queue;
    for (std::size_t o = 0; o < ops.size(); ++o) {
        const auto a = std::size_t(ops[o].action);
        remaining[o] =
            std::int32_t(ops[o].pre.size()) + (actionClauseBegin[a + 1] - actionClauseBegin[a]);
        if (remaining[o] == 0) {
            queue.push_back(std::int32_t(o));
            queued[o] = 1;
        }
    }
    auto enqueue = [&](std::int32_t o) {
        if (remaining[std::size_t(o)] == 0 && !queued[std::size_t(o)]) {
            queued[std::size_t(o)] = 1;
            queue.push_back(o);
        }
    };
    auto decrement = [&](std::int32_t o) {
        if (--remaining[std::size_t(o)] == 0) enqueue(o);
    };
    // A fact reached for the first time, or whose landmark set shrank.
    auto touched = [&](FactId f, bool first) {
        const auto fi = std::size_t(f);
        for (std::int32_t k = factOpsBegin[fi]; k < factOpsBegin[fi + 1]; ++k) {
            if (first)
                decrement(factOps[std::size_t(k)]);
            else
                enqueue(factOps[std::size_t(k)]);
        }
        for (std::int32_t k = factClausesBegin[fi]; k < factClausesBegin[fi + 1]; ++k) {
            const auto c = std::size_t(factClauses[std::size_t(k)]);
            const bool firstOfClause = !clauseReached[c];
            clauseReached[c] = 1;
            for (std::int32_t j = clauseOpsBegin[c]; j < clauseOpsBegin[c + 1]; ++j) {
                if (firstOfClause)
                    decrement(clauseOps[std::size_t(j)]);
                else
                    enqueue(clauseOps[std::size_t(j)]);
            }
        }
    };
    for (FactId f : task.init) {
        initial[std::size_t(f)] = 1;
        reached[std::size_t(f)] = 1;
        lm[std::size_t(f)] = {f};
    }
    for (FactId f : task.init)
        touched(f, true);

    // The landmarks of an operator: the union over its preconditions (a clause: the
    // intersection over its reached facts).
    std::vector<FactId> opLm, scratch, clauseLm;
    // The landmarks every reached fact of a disjunction shares (empty when none is reached).
    auto commonLandmarks = [&](const std::vector<FactId>& facts) -> const std::vector<FactId>& {
        clauseLm.clear();
        bool firstFact = true;
        for (FactId f : facts) {
            if (!reached[std::size_t(f)]) continue;
            if (firstFact)
                clauseLm = lm[std::size_t(f)];
            else
                intersectInto(clauseLm, lm[std::size_t(f)], scratch);
            firstFact = false;
        }
        return clauseLm;
    };
    auto operatorLandmarks = [&](const RelaxedOp& op, std::vector<FactId>& out) {
        out.clear();
        for (FactId q : op.pre)
            unionInto(out, lm[std::size_t(q)], scratch);
        const auto a = std::size_t(op.action);
        for (std::int32_t c = actionClauseBegin[a]; c < actionClauseBegin[a + 1]; ++c) {
            unionInto(out, commonLandmarks(*clauses[std::size_t(c)]), scratch);
        }
    };

    bool timedOut = false;
    std::size_t pops = 0;
    std::vector<FactId> cand;
    while (!queue.empty()) {
        if ((pops++ & 255) == 0 && outOfTime()) {
            timedOut = true;
            break;
        }
        const std::int32_t o = queue.front();
        queue.pop_front();
        queued[std::size_t(o)] = 0;
        const RelaxedOp& op = ops[std::size_t(o)];
        operatorLandmarks(op, opLm);
        for (FactId p : op.add) {
            const auto pi = std::size_t(p);
            if (initial[pi]) continue;
            cand = opLm;
            cand.insert(std::lower_bound(cand.begin(), cand.end(), p), p);
            if (!reached[pi]) {
                reached[pi] = 1;
                lm[pi] = std::move(cand);
                cand.clear();
                touched(p, true);
                continue;
            }
            const std::size_t before = lm[pi].size();
            intersectInto(lm[pi], cand, scratch);
            if (lm[pi].size() < before) touched(p, false);
        }
    }

    auto reachedClause = [&](const std::vector<FactId>& c) {
        return std::any_of(c.begin(), c.end(), [&](FactId f) { return reached[std::size_t(f)]; });
    };
    graph.unreachableGoal =
        !timedOut && (!std::all_of(task.goal.begin(), task.goal.end(), [&](FactId g) {
            return reached[std::size_t(g)] != 0;
        }) || !std::all_of(task.goalClauses.begin(), task.goalClauses.end(), reachedClause));
    graph.complete = !timedOut && !graph.unreachableGoal;

    // The landmark set: fact landmarks first (by fact id), then the goal clauses.
    std::vector<char> isLm(n, 0);
    for (FactId g : task.goal)
        isLm[std::size_t(g)] = 1;
    if (graph.complete) {
        for (FactId g : task.goal)
            for (FactId q : lm[std::size_t(g)])
                isLm[std::size_t(q)] = 1;
        for (const auto& c : task.goalClauses) {
            for (FactId q : commonLandmarks(c))
                isLm[std::size_t(q)] = 1;
        }
    }
    std::vector<std::int32_t> factIndex(n, -1);
    std::vector<char> isGoal(n, 0);
    for (FactId g : task.goal)
        isGoal[std::size_t(g)] = 1;
    for (std::size_t f = 0; f < n; ++f) {
        if (!isLm[f]) continue;
        factIndex[f] = std::int32_t(graph.landmarks.size());
        Landmark l;
        l.facts = {FactId(f)};
        l.goal = isGoal[f] != 0;
        l.initial = initial[f] != 0;
        graph.landmarks.push_back(std::move(l));
    }
    for (const auto& c : task.goalClauses) {
        if (c.empty()) continue;
        if (c.size() == 1 && factIndex[std::size_t(c[0])] >= 0) {
            graph.landmarks[std::size_t(factIndex[std::size_t(c[0])])].goal = true;
            continue;
        }
        Landmark l;
        l.facts = c;
        l.goal = true;
        l.initial =
            std::any_of(c.begin(), c.end(), [&](FactId f) { return initial[std::size_t(f)]; });
        graph.landmarks.push_back(std::move(l));
    }
    // Achievers: every action with an effect adding one of the landmark's facts.
    pairs.clear();
    for (std::size_t l = 0; l < graph.landmarks.size(); ++l)
        for (FactId f : graph.landmarks[l].facts)
            pairs.push_back({f, std::int32_t(l)});
    std::vector<std::int32_t> factLmBegin, factLm;
    buildCsr(n, pairs, factLmBegin, factLm);
    for (std::size_t a = 0; a < task.actions.size(); ++a) {
        const GroundAction& action = task.actions[a];
        auto note = [&](const std::vector<FactId>& adds) {
            for (FactId f : adds)
                for (std::int32_t k = factLmBegin[std::size_t(f)];
                     k < factLmBegin[std::size_t(f) + 1]; ++k) {
                    auto& ach = graph.landmarks[std::size_t(factLm[std::size_t(k)])].achievers;
                    if (ach.empty() || ach.back() != ActionId(a)) ach.push_back(ActionId(a));
                }
        };
        note(action.add);
        for (const auto& e : action.effects)
            note(e.add);
    }

    if (graph.complete) {
        // Natural orderings: q -> p for q in LM(p).
        for (std::size_t f = 0; f < n; ++f) {
            if (factIndex[f] < 0) continue;
            for (FactId q : lm[f])
                if (q != FactId(f) && factIndex[std::size_t(q)] >= 0)
                    graph.natural.push_back({factIndex[std::size_t(q)], factIndex[f]});
        }
        for (std::size_t l = 0; l < graph.landmarks.size(); ++l) {
            if (graph.landmarks[l].facts.size() == 1) continue;
            for (FactId q : commonLandmarks(graph.landmarks[l].facts))
                if (factIndex[std::size_t(q)] >= 0)
                    graph.natural.push_back({factIndex[std::size_t(q)], std::int32_t(l)});
        }
        // Greedy-necessary orderings: q is a precondition of every first achiever of p.
        pairs.clear();
        for (std::size_t o = 0; o < ops.size(); ++o)
            for (FactId p : ops[o].add)
                if (factIndex[std::size_t(p)] >= 0 && !initial[std::size_t(p)])
                    pairs.push_back({p, std::int32_t(o)});
        std::vector<std::int32_t> addersBegin, adders;
        buildCsr(n, pairs, addersBegin, adders);
        // Predicate of every fact ("(on a b)" -> "on", "(not (free x))" -> "not free"), for
        // the disjunctive landmarks below.
        std::vector<std::int32_t> predicate(n, -1);
        {
            std::map<std::string, std::int32_t, std::less<>> ids;
            for (std::size_t f = 0; f < n; ++f) {
                const std::string& name = task.facts[f];
                std::size_t end = name.find_first_of(" )", 1);
                if (name.rfind("(not (", 0) == 0) end = name.find_first_of(" )", 6);
                const std::string key = name.substr(0, std::min(end, name.size()));
                predicate[f] = ids.try_emplace(key, std::int32_t(ids.size())).first->second;
            }
        }
        std::vector<FactId> common;
        std::vector<std::int32_t> first;
        std::vector<std::pair<std::vector<FactId>, std::int32_t>> disjunctive; // (facts, child)
        for (std::size_t p = 0; p < n; ++p) {
            if (factIndex[p] < 0 || initial[p]) continue;
            first.clear();
            for (std::int32_t k = addersBegin[p]; k < addersBegin[p + 1]; ++k) {
                const std::int32_t o = adders[std::size_t(k)];
                if (remaining[std::size_t(o)] != 0) continue; // unreachable
                bool needsP = false;
                for (FactId q : ops[std::size_t(o)].pre)
                    if (sortedContains(lm[std::size_t(q)], FactId(p))) {
                        needsP = true;
                        break;
                    }
                if (!needsP) first.push_back(o); // a first achiever
            }
            if (first.empty()) continue;
            common = ops[std::size_t(first[0])].pre;
            for (std::size_t k = 1; k < first.size() && !common.empty(); ++k)
                intersectInto(common, ops[std::size_t(first[k])].pre, scratch);
            for (FactId q : common)
                if (q != FactId(p) && factIndex[std::size_t(q)] >= 0)
                    graph.greedyNecessary.push_back({factIndex[std::size_t(q)], factIndex[p]});
            // Disjunctive landmarks (as in RHW): when every first achiever has a precondition
            // of one predicate, the set of those facts must hold right before p first does.
            // Kept when small (at most 4 facts), not true initially and not implied by a fact
            // landmark.
            if (first.size() < 2) continue;
            std::vector<std::int32_t> preds;
            for (FactId q : ops[std::size_t(first[0])].pre)
                preds.push_back(predicate[std::size_t(q)]);
            std::sort(preds.begin(), preds.end());
            preds.erase(std::unique(preds.begin(), preds.end()), preds.end());
            for (std::int32_t pred : preds) {
                std::vector<FactId> set;
                bool everyAchiever = true, usable = true;
                for (std::int32_t o : first) {
                    bool has = false;
                    for (FactId q : ops[std::size_t(o)].pre) {
                        if (predicate[std::size_t(q)] != pred) continue;
                        has = true;
                        set.push_back(q);
                    }
                    if (!has) {
                        everyAchiever = false;
                        break;
                    }
                }
                if (!everyAchiever) continue;
                std::sort(set.begin(), set.end());
                set.erase(std::unique(set.begin(), set.end()), set.end());
                if (set.size() < 2 || set.size() > 4) continue;
                for (FactId q : set)
                    if (initial[std::size_t(q)] || factIndex[std::size_t(q)] >= 0 || q == FactId(p))
                        usable = false;
                if (usable) disjunctive.push_back({std::move(set), factIndex[p]});
            }
        }
        std::sort(disjunctive.begin(), disjunctive.end());
        std::map<std::vector<FactId>, std::int32_t> disjunctiveIndex;
        for (auto& [facts, child] : disjunctive) {
            auto [it, fresh] =
                disjunctiveIndex.try_emplace(facts, std::int32_t(graph.landmarks.size()));
            if (fresh) {
                Landmark l;
                l.facts = facts;
                graph.landmarks.push_back(std::move(l));
            }
            graph.greedyNecessary.push_back({it->second, child});
        }
        if (!disjunctiveIndex.empty()) {
            std::vector<char> inNew(n, 0);
            for (const auto& [facts, index] : disjunctiveIndex)
                for (FactId f : facts)
                    inNew[std::size_t(f)] = 1;
            pairs.clear();
            for (const auto& [facts, index] : disjunctiveIndex)
                for (FactId f : facts)
                    pairs.push_back({f, index});
            std::vector<std::int32_t> newBegin, newLm;
            buildCsr(n, pairs, newBegin, newLm);
            for (std::size_t a = 0; a < task.actions.size(); ++a) {
                const GroundAction& action = task.actions[a];
                auto note = [&](const std::vector<FactId>& adds) {
                    for (FactId f : adds) {
                        if (!inNew[std::size_t(f)]) continue;
                        for (std::int32_t k = newBegin[std::size_t(f)];
                             k < newBegin[std::size_t(f) + 1]; ++k) {
                            auto& ach =
                                graph.landmarks[std::size_t(newLm[std::size_t(k)])].achievers;
                            if (ach.empty() || ach.back() != ActionId(a))
                                ach.push_back(ActionId(a));
                        }
                    }
                };
                note(action.add);
                for (const auto& e : action.effects)
                    note(e.add);
            }
        }
        std::sort(graph.natural.begin(), graph.natural.end());
        graph.natural.erase(std::unique(graph.natural.begin(), graph.natural.end()),
                            graph.natural.end());
        std::sort(graph.greedyNecessary.begin(), graph.greedyNecessary.end());
    }
    graph.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return graph;
}

LandmarkCount::LandmarkCount(const GroundTask& task, LandmarkGraph graph, CostType costType)
    : task_(task), graph_(std::move(graph)) {
    const std::size_t count = graph_.landmarks.size();
    statusWords_ = std::max<std::size_t>(1, (count + 63) / 64);
    cost_.assign(count, 1);
    for (std::size_t l = 0; l < count; ++l) {
        const auto& achievers = graph_.landmarks[l].achievers;
        if (achievers.empty()) {
            cost_[l] = kInfiniteCost; // needed again but never achievable: a dead end
            continue;
        }
        std::int64_t best = kInfiniteCost;
        for (ActionId a : achievers) {
            if (std::size_t(a) >= task.actions.size()) { // an axiom (findLandmarks)
                best = std::min<std::int64_t>(best, 0);
                continue;
            }
            const std::int64_t c = task.unitCost ? 1 : task.actions[std::size_t(a)].cost;
            const std::int64_t price =
                costType == CostType::Unit ? 1 : (costType == CostType::PlusOne ? c + 1 : c);
            best = std::min(best, price);
        }
        cost_[l] = std::max<std::int64_t>(1, best);
    }
    for (std::size_t l = 0; l < count; ++l)
        if (graph_.landmarks[l].goal) goalLms_.push_back(std::int32_t(l));
    std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
    for (std::size_t l = 0; l < count; ++l)
        for (FactId f : graph_.landmarks[l].facts)
            pairs.push_back({f, std::int32_t(l)});
    buildCsr(task.facts.size(), pairs, factLmBegin_, factLm_);
    pairs.clear();
    for (const auto& [before, after] : graph_.natural)
        pairs.push_back({after, before});
    buildCsr(count, pairs, parentsBegin_, parents_);
    pairs.clear();
    for (const auto& [before, after] : graph_.greedyNecessary)
        pairs.push_back({after, before});
    buildCsr(count, pairs, gnParentsBegin_, gnParents_);
    mark_.assign(count, 0);
}

bool LandmarkCount::holds(std::int32_t lm, const std::uint64_t* state) const {
    for (FactId f : graph_.landmarks[std::size_t(lm)].facts)
        if ((state[std::size_t(f) >> 6] >> (f & 63)) & 1u) return true;
    return false;
}

void LandmarkCount::initialStatus(const std::uint64_t* state, std::uint64_t* status) const {
    std::fill(status, status + statusWords_, 0);
    for (std::size_t l = 0; l < graph_.landmarks.size(); ++l)
        if (holds(std::int32_t(l), state)) status[l >> 6] |= 1ull << (l & 63);
}

void LandmarkCount::progress(const std::uint64_t* parentStatus, const std::uint64_t* state,
                             std::uint64_t* status) const {
    std::copy(parentStatus, parentStatus + statusWords_, status);
    for (std::size_t l = 0; l < graph_.landmarks.size(); ++l)
        if (!((status[l >> 6] >> (l & 63)) & 1u) && holds(std::int32_t(l), state))
            status[l >> 6] |= 1ull << (l & 63);
}

std::int64_t LandmarkCount::evaluate(const std::uint64_t* state, const std::uint64_t* status) {
    if (++epoch_ == 0) {
        std::fill(mark_.begin(), mark_.end(), 0);
        epoch_ = 1;
    }
    auto reached = [&](std::size_t l) { return ((status[l >> 6] >> (l & 63)) & 1u) != 0; };
    std::int64_t h = 0;
    auto need = [&](std::size_t l) {
        if (mark_[l] == epoch_) return;
        mark_[l] = epoch_;
        h = std::min(kInfiniteCost, h + cost_[l]);
    };
    const std::size_t count = graph_.landmarks.size();
    for (std::size_t l = 0; l < count; ++l) {
        if (reached(l)) continue;
        need(l);
        for (std::int32_t k = gnParentsBegin_[l]; k < gnParentsBegin_[l + 1]; ++k) {
            const auto q = std::size_t(gnParents_[std::size_t(k)]);
            if (reached(q) && !holds(std::int32_t(q), state)) need(q);
        }
    }
    for (std::int32_t g : goalLms_)
        if (!holds(g, state)) need(std::size_t(g));
    return h;
}

void LandmarkCount::preferred(const std::uint64_t* state, const std::uint64_t* status,
                              std::span<const ActionId> applicable, std::vector<ActionId>& out) {
    auto reached = [&](std::size_t l) { return ((status[l >> 6] >> (l & 63)) & 1u) != 0; };
    auto interesting = [&](FactId f) {
        if ((state[std::size_t(f) >> 6] >> (f & 63)) & 1u) return false;
        for (std::int32_t k = factLmBegin_[std::size_t(f)]; k < factLmBegin_[std::size_t(f) + 1];
             ++k) {
            const auto l = std::size_t(factLm_[std::size_t(k)]);
            if (mark_[l] != epoch_) continue; // not needed (after evaluate on this state)
            if (reached(l)) return true;      // required again
            bool leaf = true;
            for (std::int32_t j = parentsBegin_[l]; j < parentsBegin_[l + 1] && leaf; ++j)
                leaf = reached(std::size_t(parents_[std::size_t(j)]));
            if (leaf) return true;
        }
        return false;
    };
    for (ActionId a : applicable) {
        const GroundAction& action = task_.actions[std::size_t(a)];
        bool pick = std::any_of(action.add.begin(), action.add.end(), interesting);
        for (std::size_t e = 0; !pick && e < action.effects.size(); ++e) {
            const auto& eff = action.effects[e];
            const bool fires =
                std::all_of(eff.condition.begin(), eff.condition.end(), [&](FactId f) {
                    return ((state[std::size_t(f) >> 6] >> (f & 63)) & 1u) != 0;
                });
            if (fires) pick = std::any_of(eff.add.begin(), eff.add.end(), interesting);
        }
        if (pick) out.push_back(a);
    }
}

} // namespace ts::pddl
