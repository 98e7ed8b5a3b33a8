// SPDX-License-Identifier: Apache-2.0
#include "pddl/heuristics.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <functional>
#include <map>
#include <tuple>

namespace ts::pddl {

namespace {

std::int64_t priced(const GroundTask& task, const GroundAction& action, CostType type) {
    std::int64_t cost = task.unitCost ? 1 : action.cost;
    switch (type) {
    case CostType::Actual: return cost;
    case CostType::Unit: return 1;
    case CostType::PlusOne: return cost + 1;
    }
    return cost;
}

template <class F> void forEachBit(const std::uint64_t* state, std::size_t words, F&& f) {
    for (std::size_t w = 0; w < words; ++w) {
        std::uint64_t bits = state[w];
        while (bits) {
            int b = std::countr_zero(bits);
            bits &= bits - 1;
            f(std::int32_t(w * 64 + std::size_t(b)));
        }
    }
}

void buildCsr(std::size_t keys, const std::vector<std::pair<std::int32_t, std::int32_t>>& pairs,
              std::vector<std::int32_t>& begin, std::vector<std::int32_t>& list) {
    begin.assign(keys + 1, 0);
    for (const auto& [k, v] : pairs)
        ++begin[std::size_t(k) + 1];
    for (std::size_t i = 0; i < keys; ++i)
        begin[i + 1] += begin[i];
    list.assign(pairs.size(), 0);
    std::vector<std::int32_t> fill(begin.begin(), begin.end() - 1);
    for (const auto& [k, v] : pairs)
        list[std::size_t(fill[std::size_t(k)]++)] = v;
}

} // namespace

std::size_t wordsFor(std::size_t factCount) {
    return std::max<std::size_t>(1, (factCount + 63) / 64);
}

std::vector<std::uint64_t> packState(std::span<const FactId> facts, std::size_t factCount) {
    std::vector<std::uint64_t> words(wordsFor(factCount), 0);
    for (FactId f : facts)
        if (f >= 0 && std::size_t(f) < factCount) words[std::size_t(f) >> 6] |= 1ull << (f & 63);
    return words;
}

// ---------------------------------------------------------------------------------------
// RelaxedExploration

RelaxedExploration::RelaxedExploration(const GroundTask& task, CostType costType) {
    facts_ = std::int32_t(task.facts.size());
    std::map<std::vector<FactId>, std::int32_t> clauseIds;
    std::vector<std::vector<FactId>> clauses;
    // -1: an empty clause (never satisfied); a fact id for unit clauses.
    auto clauseNode = [&](const std::vector<FactId>& clause) -> std::int32_t {
        if (clause.empty()) return -1;
        if (clause.size() == 1) return clause[0];
        auto [it, inserted] = clauseIds.try_emplace(clause, facts_ + std::int32_t(clauses.size()));
        if (inserted) clauses.push_back(clause);
        return it->second;
    };

    // Axioms are relaxed actions of cost 0 after the task's actions (task.h).
    const std::vector<GroundAction> axioms = axiomActions(task);
    actions_ = std::int32_t(task.actions.size());
    const std::size_t total = task.actions.size() + axioms.size();
    actionCost_.resize(total);
    actionDel_.resize(total);
    struct RawOp {
        ActionId action;
        std::vector<std::int32_t> pre; // sorted nodes
        std::vector<FactId> add;       // sorted
        std::int64_t cost;
    };
    std::vector<RawOp> raw;
    for (std::size_t a = 0; a < total; ++a) {
        const bool isAxiom = a >= task.actions.size();
        const GroundAction& action = isAxiom ? axioms[a - task.actions.size()] : task.actions[a];
        actionCost_[a] = isAxiom ? 0 : priced(task, action, costType);
        actionDel_[a] = action.del;
        std::vector<std::int32_t> base(action.pre.begin(), action.pre.end());
        bool impossible = false;
        for (const auto& clause : action.clauses) {
            std::int32_t node = clauseNode(clause);
            if (node < 0) impossible = true;
            base.push_back(node);
        }
        if (impossible) continue;
        auto addOp = [&](std::vector<std::int32_t> nodes, std::vector<FactId> adds) {
            if (adds.empty()) return;
            std::sort(nodes.begin(), nodes.end());
            nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
            std::sort(adds.begin(), adds.end());
            raw.push_back({ActionId(a), std::move(nodes), std::move(adds), actionCost_[a]});
        };
        addOp(base, action.add);
        for (const auto& effect : action.effects) {
            std::vector<std::int32_t> pre = base;
            pre.insert(pre.end(), effect.condition.begin(), effect.condition.end());
            addOp(pre, effect.add);
        }
    }

    // Merge operators that differ in one precondition fact (see Op). Candidates (operator,
    // dropped position) are hashed and sorted, groups formed greedily, largest first; the
    // hash is our own, so the result is deterministic.
    auto mix = [](std::uint64_t h, std::uint64_t v) {
        h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
        return h * 0xff51afd7ed558ccdull;
    };
    struct Candidate {
        std::uint64_t hash;
        std::int32_t op, pos;
    };
    std::vector<Candidate> candidates;
    for (std::size_t o = 0; o < raw.size(); ++o) {
        const RawOp& r = raw[o];
        std::uint64_t base = mix(mix(0, std::uint64_t(r.cost)), r.add.size());
        for (FactId f : r.add)
            base = mix(base, std::uint64_t(f));
        for (std::size_t i = 0; i < r.pre.size(); ++i) {
            if (r.pre[i] >= facts_) continue; // only facts vary
            std::uint64_t h = mix(base, 0x51ed27ull);
            for (std::size_t j = 0; j < r.pre.size(); ++j)
                if (j != i) h = mix(h, std::uint64_t(r.pre[j]));
            candidates.push_back({h, std::int32_t(o), std::int32_t(i)});
        }
    }
    std::sort(candidates.begin(), candidates.end(), [](const auto& x, const auto& y) {
        return std::tie(x.hash, x.op, x.pos) < std::tie(y.hash, y.op, y.pos);
    });
    auto sameKey = [&](const Candidate& x, const Candidate& y) {
        const RawOp& a = raw[std::size_t(x.op)];
        const RawOp& b = raw[std::size_t(y.op)];
        if (a.cost != b.cost || a.add != b.add || a.pre.size() != b.pre.size()) return false;
        for (std::size_t i = 0, j = 0;; ++i, ++j) {
            if (i == std::size_t(x.pos)) ++i;
            if (j == std::size_t(y.pos)) ++j;
            if (i >= a.pre.size() || j >= b.pre.size()) break;
            if (a.pre[i] != b.pre[j]) return false;
        }
        return true;
    };
    std::vector<std::pair<std::size_t, std::size_t>> runs; // [begin, end) of equal hashes
    for (std::size_t i = 0; i < candidates.size();) {
        std::size_t j = i;
        while (j < candidates.size() && candidates[j].hash == candidates[i].hash)
            ++j;
        if (j - i >= 2) runs.emplace_back(i, j);
        i = j;
    }
    std::stable_sort(runs.begin(), runs.end(), [](const auto& x, const auto& y) {
        return x.second - x.first > y.second - y.first;
    });
    std::vector<char> assigned(raw.size(), 0);
    auto emit = [&](ActionId action, const std::vector<std::int32_t>& nodes,
                    const std::vector<FactId>& adds, std::int64_t cost) -> Op& {
        Op op{action,
              std::int32_t(opPre_.size()),
              std::int32_t(nodes.size()),
              std::int32_t(opAdd_.size()),
              std::int32_t(adds.size()),
              cost};
        opPre_.insert(opPre_.end(), nodes.begin(), nodes.end());
        opAdd_.insert(opAdd_.end(), adds.begin(), adds.end());
        ops_.push_back(op);
        return ops_.back();
    };
    for (const auto& [begin, end] : runs) {
        std::vector<std::pair<FactId, ActionId>> members;
        std::vector<std::int32_t> memberOps;
        const Candidate* leader = nullptr;
        for (std::size_t k = begin; k < end; ++k) {
            const Candidate& c = candidates[k];
            if (assigned[std::size_t(c.op)]) continue;
            if (leader && !sameKey(*leader, c)) continue; // a hash collision
            if (!leader) leader = &c;
            members.emplace_back(raw[std::size_t(c.op)].pre[std::size_t(c.pos)],
                                 raw[std::size_t(c.op)].action);
            memberOps.push_back(c.op);
        }
        std::sort(members.begin(), members.end());
        members.erase(std::unique(members.begin(), members.end(),
                                  [](const auto& x, const auto& y) { return x.first == y.first; }),
                      members.end());
        if (members.size() < 2) continue;
        for (std::int32_t o : memberOps)
            assigned[std::size_t(o)] = 1;
        std::vector<FactId> alternatives;
        for (const auto& m : members)
            alternatives.push_back(m.first);
        std::int32_t choice = clauseNode(alternatives);
        const RawOp& model = raw[std::size_t(leader->op)];
        std::vector<std::int32_t> nodes;
        for (std::size_t i = 0; i < model.pre.size(); ++i)
            if (i != std::size_t(leader->pos)) nodes.push_back(model.pre[i]);
        nodes.push_back(choice);
        std::sort(nodes.begin(), nodes.end());
        Op& op = emit(-1, nodes, model.add, model.cost);
        op.choiceNode = choice;
        op.choiceBegin = std::int32_t(choices_.size());
        op.choiceCount = std::int32_t(members.size());
        choices_.insert(choices_.end(), members.begin(), members.end());
    }
    for (std::size_t o = 0; o < raw.size(); ++o)
        if (!assigned[o]) emit(raw[o].action, raw[o].pre, raw[o].add, raw[o].cost);
    taskGoal_ = task.goal;
    taskGoalClauses_ = task.goalClauses;
    for (const auto& clause : task.goalClauses)
        goalClauseNode_.push_back(clauseNode(clause));
    nodes_ = facts_ + std::int32_t(clauses.size());

    std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
    for (std::size_t o = 0; o < ops_.size(); ++o) {
        if (ops_[o].preCount == 0) zeroPreOps_.push_back(std::int32_t(o));
        for (std::int32_t i = 0; i < ops_[o].preCount; ++i)
            pairs.emplace_back(opPre_[std::size_t(ops_[o].preBegin + i)], std::int32_t(o));
    }
    buildCsr(std::size_t(nodes_), pairs, nodeOpsBegin_, nodeOps_);
    pairs.clear();
    for (std::size_t c = 0; c < clauses.size(); ++c)
        for (FactId f : clauses[c])
            pairs.emplace_back(f, facts_ + std::int32_t(c));
    buildCsr(std::size_t(facts_), pairs, factClausesBegin_, factClauses_);
    pairs.clear();
    for (std::size_t c = 0; c < clauses.size(); ++c)
        for (FactId f : clauses[c])
            pairs.emplace_back(std::int32_t(c), f);
    buildCsr(clauses.size(), pairs, clauseFactsBegin_, clauseFacts_);

    nodeCost_.assign(std::size_t(nodes_), kInfiniteCost);
    nodeSupport_.assign(std::size_t(nodes_), -1);
    opStateInit_.resize(ops_.size());
    for (std::size_t o = 0; o < ops_.size(); ++o)
        opStateInit_[o] = {0, ops_[o].preCount};
    opState_ = opStateInit_;
    opMark_.assign(ops_.size(), 0);
    actionMark_.assign(total, 0);
    nodeMark_.assign(std::size_t(nodes_), 0);
    availMark_.assign(std::size_t(facts_), 0);
    availAt_.assign(std::size_t(facts_), 0);
    isGoalNode_.assign(std::size_t(nodes_), 0);
    resetGoal();
}

void RelaxedExploration::resetGoal() {
    setGoal(taskGoal_, taskGoalClauses_);
}

void RelaxedExploration::setGoal(std::span<const FactId> goal,
                                 std::span<const std::vector<FactId>> clauses) {
    for (std::int32_t n : goalNodes_)
        if (n >= 0) isGoalNode_[std::size_t(n)] = 0;
    goalNodes_.clear();
    for (FactId f : goal)
        goalNodes_.push_back(f);
    for (const auto& clause : clauses) {
        auto it = std::find(taskGoalClauses_.begin(), taskGoalClauses_.end(), clause);
        assert(it != taskGoalClauses_.end());
        if (it == taskGoalClauses_.end()) continue;
        goalNodes_.push_back(goalClauseNode_[std::size_t(it - taskGoalClauses_.begin())]);
    }
    std::sort(goalNodes_.begin(), goalNodes_.end());
    goalNodes_.erase(std::unique(goalNodes_.begin(), goalNodes_.end()), goalNodes_.end());
    for (std::int32_t n : goalNodes_)
        if (n >= 0) isGoalNode_[std::size_t(n)] = 1;
}

void RelaxedExploration::push(std::int64_t cost, std::int32_t node) {
    constexpr std::int64_t kMaxBucket = 1 << 16;
    if (!useHeap_ && cost >= kMaxBucket) {
        // Large costs: move to a binary heap for the rest of this evaluation.
        for (std::size_t b = bucketCursor_; b < buckets_.size(); ++b) {
            for (std::size_t i = b == bucketCursor_ ? bucketHead_ : 0; i < buckets_[b].size(); ++i)
                heap_.emplace_back(std::int64_t(b), buckets_[b][i]);
            buckets_[b].clear();
        }
        bucketHead_ = 0;
        std::make_heap(heap_.begin(), heap_.end(), std::greater<>());
        bucketCount_ = 0;
        useHeap_ = true;
    }
    if (useHeap_) {
        heap_.emplace_back(cost, node);
        std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
        return;
    }
    if (std::size_t(cost) >= buckets_.size()) buckets_.resize(std::size_t(cost) + 1);
    buckets_[std::size_t(cost)].push_back(node);
    ++bucketCount_;
}

template <bool kMax>
std::int64_t RelaxedExploration::explore(const std::uint64_t* state, bool stopAtGoal) {
    if (!goalNodes_.empty() && goalNodes_.front() < 0) return kInfiniteCost; // empty clause
    std::fill(nodeCost_.begin(), nodeCost_.end(), kInfiniteCost);
    std::copy(opStateInit_.begin(), opStateInit_.end(), opState_.begin());
    heap_.clear();
    for (std::size_t b = 0; b < buckets_.size(); ++b)
        buckets_[b].clear();
    bucketCount_ = 0;
    bucketCursor_ = 0;
    bucketHead_ = 0;
    useHeap_ = false;
    std::size_t goalLeft = goalNodes_.size();
    std::int64_t goalCost = 0;
    if (goalLeft == 0 && stopAtGoal) return 0;

    forEachBit(state, wordsFor(std::size_t(facts_)), [&](std::int32_t f) {
        if (f >= facts_) return;
        nodeCost_[std::size_t(f)] = 0;
        nodeSupport_[std::size_t(f)] = -1;
        push(0, f);
    });

    auto fire = [&](std::int32_t o) {
        const Op& op = ops_[std::size_t(o)];
        std::int64_t c = opState_[std::size_t(o)].preCost + op.cost;
        for (std::int32_t i = 0; i < op.addCount; ++i) {
            FactId f = opAdd_[std::size_t(op.addBegin + i)];
            if (c < nodeCost_[std::size_t(f)]) {
                nodeCost_[std::size_t(f)] = c;
                nodeSupport_[std::size_t(f)] = o;
                push(c, f);
            }
        }
    };
    for (std::int32_t o : zeroPreOps_)
        fire(o);

    // Returns true when the goal is complete and the caller may stop.
    auto settle = [&](std::int64_t c, std::int32_t n) {
        if (isGoalNode_[std::size_t(n)]) {
            goalCost = kMax ? std::max(goalCost, c) : goalCost + c;
            if (--goalLeft == 0 && stopAtGoal) return true;
        }
        for (std::int32_t k = nodeOpsBegin_[std::size_t(n)]; k < nodeOpsBegin_[std::size_t(n) + 1];
             ++k) {
            std::int32_t o = nodeOps_[std::size_t(k)];
            OpState& st = opState_[std::size_t(o)];
            if constexpr (kMax)
                st.preCost = std::max(st.preCost, c);
            else
                st.preCost += c;
            if (--st.remaining == 0) fire(o);
        }
        return false;
    };

    for (;;) {
        std::int64_t c;
        std::int32_t n;
        if (useHeap_) {
            if (heap_.empty()) break;
            std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
            c = heap_.back().first;
            n = heap_.back().second;
            heap_.pop_back();
        } else {
            // First in, first out within a bucket: ties go to the earlier-reached fact.
            if (bucketCount_ == 0) break;
            while (bucketHead_ == buckets_[bucketCursor_].size()) {
                buckets_[bucketCursor_].clear();
                bucketHead_ = 0;
                ++bucketCursor_;
            }
            c = std::int64_t(bucketCursor_);
            n = buckets_[bucketCursor_][bucketHead_++];
            --bucketCount_;
        }
        if (c > nodeCost_[std::size_t(n)]) continue;
        if (n >= facts_) continue;
        for (std::int32_t k = factClausesBegin_[std::size_t(n)];
             k < factClausesBegin_[std::size_t(n) + 1]; ++k) {
            std::int32_t cl = factClauses_[std::size_t(k)];
            if (nodeCost_[std::size_t(cl)] != kInfiniteCost) continue;
            nodeCost_[std::size_t(cl)] = c;
            nodeSupport_[std::size_t(cl)] = n;
            if (settle(c, cl)) return goalCost;
        }
        if (settle(c, n)) return goalCost;
    }
    return goalLeft == 0 ? goalCost : kInfiniteCost;
}

std::int64_t RelaxedExploration::hAdd(const std::uint64_t* state) {
    return explore<false>(state, true);
}

std::int64_t RelaxedExploration::hMax(const std::uint64_t* state) {
    return explore<true>(state, true);
}

std::int64_t RelaxedExploration::hFF(const std::uint64_t* state,
                                     std::vector<ActionId>& relaxedPlan) {
    relaxedPlan.clear();
    if (explore<false>(state, true) >= kInfiniteCost) return kInfiniteCost;
    if (++epoch_ == 0) {
        std::fill(opMark_.begin(), opMark_.end(), 0);
        std::fill(actionMark_.begin(), actionMark_.end(), 0);
        std::fill(nodeMark_.begin(), nodeMark_.end(), 0);
        std::fill(availMark_.begin(), availMark_.end(), 0);
        epoch_ = 1;
    }
    // Subgoals are processed from the most expensive down (FF's layer-by-layer order), and
    // a fact an already selected action adds counts as achieved, so one pick that also
    // adds "(not (free arm))" is not joined by a second action just for that fact. As in
    // FF's layers, it counts only for a subgoal costlier than that action's preconditions:
    // otherwise two moves into neighbouring cells would each support the other and the
    // relaxed plan would lose its connection to the state (visitall).
    auto available = [&](std::int32_t f, std::int64_t need) {
        if (nodeCost_[std::size_t(f)] == 0 && nodeSupport_[std::size_t(f)] < 0) return true;
        return availMark_[std::size_t(f)] == epoch_ && availAt_[std::size_t(f)] < need;
    };
    std::int64_t h = 0;
    heap_.clear();
    auto pending = [&](std::int32_t n) {
        if (nodeMark_[std::size_t(n)] != epoch_) heap_.emplace_back(nodeCost_[std::size_t(n)], n);
    };
    for (std::int32_t n : goalNodes_)
        pending(n);
    std::make_heap(heap_.begin(), heap_.end());
    while (!heap_.empty()) {
        std::pop_heap(heap_.begin(), heap_.end());
        std::int32_t n = heap_.back().second;
        heap_.pop_back();
        if (nodeMark_[std::size_t(n)] == epoch_) continue;
        nodeMark_[std::size_t(n)] = epoch_;
        std::int32_t support = nodeSupport_[std::size_t(n)];
        if (n >= facts_) {
            bool achieved = false;
            for (std::int32_t k = clauseFactsBegin_[std::size_t(n - facts_)];
                 k < clauseFactsBegin_[std::size_t(n - facts_) + 1] && !achieved; ++k)
                achieved = available(clauseFacts_[std::size_t(k)], nodeCost_[std::size_t(n)]);
            if (!achieved) {
                pending(support);
                std::push_heap(heap_.begin(), heap_.end());
            }
            continue;
        }
        if (support < 0) continue; // true in the state
        if (available(n, nodeCost_[std::size_t(n)])) continue;
        if (opMark_[std::size_t(support)] == epoch_) continue;
        opMark_[std::size_t(support)] = epoch_;
        const Op& op = ops_[std::size_t(support)];
        ActionId action = supportingAction(op);
        if (actionMark_[std::size_t(action)] != epoch_ && action < actions_) {
            actionMark_[std::size_t(action)] = epoch_;
            relaxedPlan.push_back(action);
            h += actionCost_[std::size_t(action)];
        }
        for (std::int32_t i = 0; i < op.addCount; ++i) {
            FactId f = opAdd_[std::size_t(op.addBegin + i)];
            if (nodeCost_[std::size_t(f)] >= kInfiniteCost) continue;
            const std::int64_t at = opState_[std::size_t(support)].preCost;
            if (availMark_[std::size_t(f)] != epoch_ || at < availAt_[std::size_t(f)]) {
                availMark_[std::size_t(f)] = epoch_;
                availAt_[std::size_t(f)] = at;
            }
        }
        for (std::int32_t i = 0; i < op.preCount; ++i) {
            std::int32_t p = opPre_[std::size_t(op.preBegin + i)];
            if (nodeMark_[std::size_t(p)] == epoch_) continue;
            heap_.emplace_back(nodeCost_[std::size_t(p)], p);
            std::push_heap(heap_.begin(), heap_.end());
        }
    }
    return h;
}

ActionId RelaxedExploration::supportingAction(const Op& op) const {
    if (op.choiceCount == 0) return op.action;
    FactId f = nodeSupport_[std::size_t(op.choiceNode)];
    if (op.choiceNode < facts_) f = op.choiceNode;
    auto begin = choices_.begin() + op.choiceBegin, end = begin + op.choiceCount;
    auto it = std::lower_bound(begin, end, std::pair<FactId, ActionId>{f, -1});
    return it != end && it->first == f ? it->second : begin->second;
}

// ---------------------------------------------------------------------------------------
// LM-cut

LmCut::LmCut(const GroundTask& original) {
    GroundTask task = splitDisjunctions(original);
    facts_ = std::int32_t(task.facts.size());
    origFacts_ = std::int32_t(original.facts.size());
    origWords_ = std::int32_t(wordsFor(original.facts.size()));
    baseCost_.resize(task.actions.size());
    std::vector<std::pair<std::int32_t, std::int32_t>> actionOps;
    for (std::size_t a = 0; a < task.actions.size(); ++a) {
        const GroundAction& action = task.actions[a];
        baseCost_[a] = task.unitCost ? 1 : action.cost;
        auto addOp = [&](std::vector<FactId> pre, const std::vector<FactId>& adds) {
            if (adds.empty()) return;
            std::sort(pre.begin(), pre.end());
            pre.erase(std::unique(pre.begin(), pre.end()), pre.end());
            // An operator without preconditions needs the artificial fact, true in every
            // state, so that every operator has a supporter.
            if (pre.empty()) pre.push_back(facts_);
            Op op{};
            op.preBegin = std::int32_t(opPre_.size());
            op.preCount = std::int32_t(pre.size());
            op.addBegin = std::int32_t(opAdd_.size());
            op.addCount = std::int32_t(adds.size());
            op.action = std::int32_t(a);
            actionOps.emplace_back(std::int32_t(a), std::int32_t(ops_.size()));
            ops_.push_back(op);
            opPre_.insert(opPre_.end(), pre.begin(), pre.end());
            opAdd_.insert(opAdd_.end(), adds.begin(), adds.end());
        };
        // splitDisjunctions leaves no clauses; an action with a remaining empty clause is
        // never applicable.
        if (!action.clauses.empty()) continue;
        addOp(action.pre, action.add);
        for (const auto& effect : action.effects) {
            std::vector<FactId> pre = action.pre;
            pre.insert(pre.end(), effect.condition.begin(), effect.condition.end());
            addOp(pre, effect.add);
        }
    }
    goal_ = task.goal;
    goalImpossible_ = !task.goalClauses.empty(); // cannot happen after splitting
    const std::size_t nodes = std::size_t(facts_) + 1;
    std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
    for (std::size_t o = 0; o < ops_.size(); ++o)
        for (std::int32_t i = 0; i < ops_[o].preCount; ++i)
            pairs.emplace_back(opPre_[std::size_t(ops_[o].preBegin + i)], std::int32_t(o));
    buildCsr(nodes, pairs, factOpsBegin_, factOps_);
    pairs.clear();
    for (std::size_t o = 0; o < ops_.size(); ++o)
        for (std::int32_t i = 0; i < ops_[o].addCount; ++i)
            pairs.emplace_back(opAdd_[std::size_t(ops_[o].addBegin + i)], std::int32_t(o));
    buildCsr(nodes, pairs, achieversBegin_, achievers_);
    buildCsr(baseCost_.size(), actionOps, actionOpsBegin_, actionOps_);
    factCost_.assign(nodes, kInfiniteCost);
    zone_.assign(nodes, 0);
    before_.assign(nodes, 0);
    actionInCut_.assign(baseCost_.size(), 0);
}

void LmCut::Queue::push(std::int64_t cost, std::int32_t fact) {
    ++count_;
    if (cost >= kBucketLimit) {
        heap_.emplace_back(cost, fact);
        std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
        return;
    }
    const auto c = std::size_t(cost);
    if (c >= buckets_.size()) buckets_.resize(c + 1);
    buckets_[c].push_back(fact);
    cursor_ = std::min(cursor_, c);
}

bool LmCut::Queue::pop(std::int64_t& cost, std::int32_t& fact) {
    if (count_ == 0) {
        cursor_ = kNoCursor;
        return false;
    }
    --count_;
    for (; cursor_ < buckets_.size(); ++cursor_) {
        auto& bucket = buckets_[cursor_];
        if (!bucket.empty()) {
            cost = std::int64_t(cursor_);
            fact = bucket.back();
            bucket.pop_back();
            return true;
        }
    }
    std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
    cost = heap_.back().first;
    fact = heap_.back().second;
    heap_.pop_back();
    return true;
}

void LmCut::firstExploration(const std::uint64_t* state) {
    std::fill(factCost_.begin(), factCost_.end(), kInfiniteCost);
    for (Op& op : ops_) {
        op.remaining = op.preCount;
        op.supporter = -1;
        op.cost = baseCost_[std::size_t(op.action)];
    }
    forEachBit(state, std::size_t(origWords_), [&](std::int32_t f) {
        if (f < origFacts_) enqueueIfCheaper(f, 0);
    });
    enqueueIfCheaper(facts_, 0);
    std::int64_t c;
    std::int32_t f;
    while (queue_.pop(c, f)) {
        if (c > factCost_[std::size_t(f)]) continue;
        for (std::int32_t k = factOpsBegin_[std::size_t(f)]; k < factOpsBegin_[std::size_t(f) + 1];
             ++k) {
            Op& op = ops_[std::size_t(factOps_[std::size_t(k)])];
            if (--op.remaining != 0) continue;
            // The last precondition reached is a costliest one.
            op.supporter = f;
            op.supporterCost = c;
            const std::int64_t target = c + op.cost;
            for (std::int32_t i = 0; i < op.addCount; ++i)
                enqueueIfCheaper(opAdd_[std::size_t(op.addBegin + i)], target);
        }
    }
}

// After the cut's costs dropped (the cut operators' effects are queued): h_max only ever
// decreases, so a Dijkstra from the cheaper facts, re-choosing the supporter of an operator
// whose supporter got cheaper, restores it.
void LmCut::incrementalExploration() {
    std::int64_t c;
    std::int32_t f;
    while (queue_.pop(c, f)) {
        if (c > factCost_[std::size_t(f)]) continue;
        for (std::int32_t k = factOpsBegin_[std::size_t(f)]; k < factOpsBegin_[std::size_t(f) + 1];
             ++k) {
            Op& op = ops_[std::size_t(factOps_[std::size_t(k)])];
            if (op.supporter != f || op.supporterCost <= c) continue;
            const std::int64_t old = op.supporterCost;
            std::int64_t best = -1;
            for (std::int32_t i = 0; i < op.preCount; ++i) {
                const FactId p = opPre_[std::size_t(op.preBegin + i)];
                if (factCost_[std::size_t(p)] > best) {
                    best = factCost_[std::size_t(p)];
                    op.supporter = p;
                }
            }
            op.supporterCost = best;
            if (best == old) continue;
            const std::int64_t target = best + op.cost;
            for (std::int32_t i = 0; i < op.addCount; ++i)
                enqueueIfCheaper(opAdd_[std::size_t(op.addBegin + i)], target);
        }
    }
}

// The goal acts as an operator of cost 0 whose supporter is the costliest goal fact.
std::int64_t LmCut::goalCost(FactId& designated) const {
    designated = -1;
    if (goalImpossible_) return kInfiniteCost;
    std::int64_t c = 0;
    for (FactId g : goal_)
        if (designated < 0 || factCost_[std::size_t(g)] > c) {
            c = factCost_[std::size_t(g)];
            designated = g;
        }
    return c;
}

std::int64_t LmCut::evaluate(const std::uint64_t* state) {
    lastLandmarks_ = 0;
    firstExploration(state);
    FactId goal = -1;
    std::int64_t gc = goalCost(goal);
    if (gc >= kInfiniteCost) return kInfiniteCost;
    std::int64_t h = 0;
    while (gc > 0) {
        if (++round_ == 0) {
            std::fill(zone_.begin(), zone_.end(), 0);
            std::fill(before_.begin(), before_.end(), 0);
            std::fill(actionInCut_.begin(), actionInCut_.end(), 0);
            round_ = 1;
        }
        // Goal zone: facts from which the goal is reached over zero-cost supporter edges.
        stack_.clear();
        zone_[std::size_t(goal)] = round_;
        stack_.push_back(goal);
        while (!stack_.empty()) {
            const FactId g = stack_.back();
            stack_.pop_back();
            for (std::int32_t k = achieversBegin_[std::size_t(g)];
                 k < achieversBegin_[std::size_t(g) + 1]; ++k) {
                const Op& op = ops_[std::size_t(achievers_[std::size_t(k)])];
                if (op.cost != 0 || op.supporter < 0) continue;
                if (zone_[std::size_t(op.supporter)] == round_) continue;
                zone_[std::size_t(op.supporter)] = round_;
                stack_.push_back(op.supporter);
            }
        }
        // Forward from the state over supporter edges without entering the goal zone: the
        // operators that would enter it form the cut.
        cutActions_.clear();
        auto reach = [&](FactId f) {
            if (before_[std::size_t(f)] == round_) return;
            before_[std::size_t(f)] = round_;
            stack_.push_back(f);
        };
        forEachBit(state, std::size_t(origWords_), [&](std::int32_t f) {
            if (f < origFacts_) reach(f);
        });
        reach(facts_);
        while (!stack_.empty()) {
            const FactId f = stack_.back();
            stack_.pop_back();
            for (std::int32_t k = factOpsBegin_[std::size_t(f)];
                 k < factOpsBegin_[std::size_t(f) + 1]; ++k) {
                const Op& op = ops_[std::size_t(factOps_[std::size_t(k)])];
                if (op.supporter != f) continue;
                bool entersZone = false;
                for (std::int32_t i = 0; i < op.addCount && !entersZone; ++i)
                    entersZone = zone_[std::size_t(opAdd_[std::size_t(op.addBegin + i)])] == round_;
                if (entersZone) {
                    if (actionInCut_[std::size_t(op.action)] != round_) {
                        actionInCut_[std::size_t(op.action)] = round_;
                        cutActions_.push_back(op.action);
                    }
                    continue;
                }
                for (std::int32_t i = 0; i < op.addCount; ++i)
                    reach(opAdd_[std::size_t(op.addBegin + i)]);
            }
        }
        if (cutActions_.empty()) break; // cannot happen with h_max(goal) > 0
        std::int64_t c = kInfiniteCost;
        for (std::int32_t a : cutActions_)
            c = std::min(
                c,
                ops_[std::size_t(actionOps_[std::size_t(actionOpsBegin_[std::size_t(a)])])].cost);
        if (c <= 0) break; // cannot happen: zero-cost achievers lead into the goal zone
        h += c;
        ++lastLandmarks_;
        // Every operator of a cut action gets cheaper (effects share the action's cost).
        for (std::int32_t a : cutActions_)
            for (std::int32_t k = actionOpsBegin_[std::size_t(a)];
                 k < actionOpsBegin_[std::size_t(a) + 1]; ++k) {
                Op& op = ops_[std::size_t(actionOps_[std::size_t(k)])];
                op.cost -= c;
                if (op.supporter < 0) continue;
                const std::int64_t target = op.supporterCost + op.cost;
                for (std::int32_t i = 0; i < op.addCount; ++i)
                    enqueueIfCheaper(opAdd_[std::size_t(op.addBegin + i)], target);
            }
        incrementalExploration();
        gc = goalCost(goal);
    }
    return h;
}

} // namespace ts::pddl
