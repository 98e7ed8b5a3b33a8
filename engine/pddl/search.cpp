// SPDX-License-Identifier: Apache-2.0
#include "pddl/search.h"

#include <algorithm>
#include <deque>
#include <map>
#include <memory>
#include <optional>

#include "pddl/heuristics.h"
#include "pddl/search_space.h"
#include "pddl/state_registry.h"

namespace ts::pddl {

const char* toString(SearchStatus status) {
    switch (status) {
    case SearchStatus::Solved: return "solved";
    case SearchStatus::Unsolvable: return "unsolvable";
    case SearchStatus::Timeout: return "timeout";
    case SearchStatus::MemoryLimit: return "memory-limit";
    case SearchStatus::Cancelled: return "cancelled";
    }
    return "?";
}

const char* toString(PlannerKind kind) {
    switch (kind) {
    case PlannerKind::FF: return "ff";
    case PlannerKind::AStar: return "astar";
    case PlannerKind::Auto: return "auto";
    }
    return "?";
}

const char* toString(HeuristicKind kind) {
    switch (kind) {
    case HeuristicKind::LmCut: return "lmcut";
    case HeuristicKind::HMax: return "hmax";
    case HeuristicKind::Blind: return "blind";
    }
    return "?";
}

namespace {

// Rebuilds the plan by walking parent pointers back to the root.
std::vector<ActionId> tracePlan(StateId goal, const std::vector<StateId>& parent,
                                const std::vector<ActionId>& action) {
    std::vector<ActionId> plan;
    for (StateId s = goal; parent[s] != kNoState; s = parent[s])
        plan.push_back(action[s]);
    std::reverse(plan.begin(), plan.end());
    return plan;
}

std::int64_t planCost(const SearchSpace& space, const std::vector<ActionId>& plan) {
    std::int64_t c = 0;
    for (ActionId a : plan)
        c += space.cost(a);
    return c;
}

// h_FF with FF's helpful actions and FD's preferred operators.
class FFEvaluator {
public:
    FFEvaluator(const SearchSpace& space, const SearchOptions& options)
        : space_(space),
          exploration_(space.task(), options.ffActionCosts ? CostType::PlusOne : CostType::Unit),
          planStamp_(space.task().actions.size(), 0) {}

    /// h_FF; afterwards relaxedPlan() holds the relaxed plan's actions.
    std::int64_t evaluate(const std::uint64_t* state) {
        ++evaluations_;
        return exploration_.hFF(state, plan_);
    }
    [[nodiscard]] const std::vector<ActionId>& relaxedPlan() const { return plan_; }

    /// Splits `applicable` into preferred (relaxed-plan) actions first, then the others.
    /// Returns the number of preferred actions.
    std::size_t orderPreferred(std::vector<ActionId>& applicable) {
        if (++stamp_ == 0) {
            std::fill(planStamp_.begin(), planStamp_.end(), 0);
            stamp_ = 1;
        }
        for (ActionId a : plan_)
            planStamp_[std::size_t(a)] = stamp_;
        auto mid = std::stable_partition(applicable.begin(), applicable.end(), [&](ActionId a) {
            return planStamp_[std::size_t(a)] == stamp_;
        });
        return std::size_t(mid - applicable.begin());
    }

    /// True when the relaxed plan deletes `fact` (FF's added-goal deletion).
    [[nodiscard]] bool planDeletes(FactId fact) const {
        for (ActionId a : plan_) {
            const auto& del = space_.task().actions[std::size_t(a)].del;
            if (std::binary_search(del.begin(), del.end(), fact)) return true;
        }
        return false;
    }

    RelaxedExploration& exploration() { return exploration_; }
    [[nodiscard]] std::uint64_t evaluations() const { return evaluations_; }

private:
    const SearchSpace& space_;
    RelaxedExploration exploration_;
    std::vector<ActionId> plan_;
    std::vector<std::uint32_t> planStamp_;
    std::uint32_t stamp_ = 0;
    std::uint64_t evaluations_ = 0;
};

// Facts relaxed-reachable from `state` without the actions that delete `kept`.
std::vector<char> reachableWithout(const GroundTask& task, std::vector<char> reached, FactId kept) {
    auto holds = [&](FactId f) { return reached[std::size_t(f)] != 0; };
    std::vector<char> usable(task.actions.size(), 1);
    for (std::size_t k = 0; k < task.actions.size(); ++k) {
        const auto& del = task.actions[k].del;
        usable[k] = !std::binary_search(del.begin(), del.end(), kept);
    }
    for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t k = 0; k < task.actions.size(); ++k) {
            if (!usable[k]) continue;
            const GroundAction& a = task.actions[k];
            if (!std::all_of(a.pre.begin(), a.pre.end(), holds)) continue;
            if (!std::all_of(a.clauses.begin(), a.clauses.end(),
                             [&](const auto& c) { return std::any_of(c.begin(), c.end(), holds); }))
                continue;
            auto reach = [&](const std::vector<FactId>& adds) {
                for (FactId f : adds)
                    if (!reached[std::size_t(f)]) {
                        reached[std::size_t(f)] = 1;
                        changed = true;
                    }
            };
            reach(a.add);
            bool allEffects = true;
            for (const auto& e : a.effects) {
                if (std::all_of(e.condition.begin(), e.condition.end(), holds))
                    reach(e.add);
                else
                    allEffects = false;
            }
            if (allEffects) usable[k] = 0; // nothing more to gain from it
        }
    }
    return reached;
}

// The goal agenda (Koehler & Hoffmann 2000, as in FF): goal B is ordered before goal A when
// B is not relaxed-reachable from the initial state plus A without deleting A. Entries are
// the layers of the ordering graph's condensation; clauses join the last entry.
std::vector<std::vector<FactId>> goalAgenda(const SearchSpace& space) {
    const GroundTask& task = space.task();
    std::size_t n = task.goal.size();
    if (n <= 1) return {task.goal};
    // One relaxed reachability per goal: skip the agenda when that would cost more than
    // a few hundred milliseconds.
    std::size_t size = 0;
    for (const auto& a : task.actions)
        size += a.pre.size() + a.add.size() + 1;
    if (double(n) * double(size) > 3e7) return {task.goal};
    std::vector<std::vector<char>> before(n, std::vector<char>(n, 0)); // before[b][a]
    std::vector<char> init(task.facts.size(), 0);
    for (FactId f : task.init)
        init[std::size_t(f)] = 1;
    bool any = false;
    for (std::size_t ai = 0; ai < n; ++ai) {
        FactId a = task.goal[ai];
        std::vector<char> start = init;
        start[std::size_t(a)] = 1;
        std::vector<char> reach = reachableWithout(task, std::move(start), a);
        for (std::size_t bi = 0; bi < n; ++bi)
            if (bi != ai && !reach[std::size_t(task.goal[bi])]) {
                before[bi][ai] = 1;
                any = true;
            }
    }
    if (!any) return {task.goal};
    // Transitive closure (goal counts are small), then SCCs are mutual reachability.
    for (std::size_t k = 0; k < n; ++k)
        for (std::size_t i = 0; i < n; ++i)
            if (before[i][k])
                for (std::size_t j = 0; j < n; ++j)
                    if (before[k][j]) before[i][j] = 1;
    // Layer of a goal: the number of goals strictly before it (outside its own SCC).
    std::vector<std::size_t> layer(n, 0);
    for (std::size_t j = 0; j < n; ++j)
        for (std::size_t i = 0; i < n; ++i)
            if (i != j && before[i][j] && !before[j][i]) ++layer[j];
    std::vector<std::size_t> layers(layer);
    std::sort(layers.begin(), layers.end());
    layers.erase(std::unique(layers.begin(), layers.end()), layers.end());
    std::vector<std::vector<FactId>> agenda;
    std::vector<FactId> cumulative;
    for (std::size_t l : layers) {
        for (std::size_t i = 0; i < n; ++i)
            if (layer[i] == l) cumulative.push_back(task.goal[i]);
        std::vector<FactId> entry = cumulative;
        std::sort(entry.begin(), entry.end());
        agenda.push_back(std::move(entry));
    }
    return agenda;
}

struct Outcome {
    SearchStatus status = SearchStatus::Unsolvable;
    std::vector<ActionId> plan;
};

// Enforced hill-climbing with helpful actions, goal agenda and added-goal deletion
// (Hoffmann & Nebel 2001). Returns Unsolvable when it gets stuck (which proves nothing).
Outcome enforcedHillClimbing(const SearchSpace& space, FFEvaluator& ff,
                             const SearchOptions& options, SearchLimits& limits,
                             SearchStats& stats) {
    const GroundTask& task = space.task();
    std::vector<std::vector<FactId>> agenda =
        options.goalAgenda ? goalAgenda(space) : std::vector<std::vector<FactId>>{task.goal};
    std::vector<std::uint64_t> current = space.initialState();
    std::vector<ActionId> plan;
    StateRegistry local(space.words());
    std::vector<StateId> parent;
    std::vector<ActionId> via;
    std::vector<std::uint32_t> helpfulBegin;
    std::vector<ActionId> helpfulPool;
    std::vector<ActionId> applicable;
    std::vector<std::uint64_t> succ(space.words());
    std::vector<std::uint32_t> factStamp(task.facts.size(), 0);
    std::uint32_t stamp = 0;
    std::vector<char> goalFact(task.facts.size(), 0);

    // FF's helpful actions: applicable actions adding a fact that the relaxed plan needs
    // and achieves with an applicable step.
    auto helpful = [&](const std::uint64_t* state, std::vector<ActionId>& out) {
        space.applicable(state, applicable);
        ++stamp;
        for (ActionId a : ff.relaxedPlan()) {
            if (!space.isApplicable(state, a)) continue;
            for (FactId f : task.actions[std::size_t(a)].add)
                if (!SearchSpace::test(state, f)) factStamp[std::size_t(f)] = stamp;
            for (const auto& e : task.actions[std::size_t(a)].effects)
                for (FactId f : e.add)
                    if (!SearchSpace::test(state, f)) factStamp[std::size_t(f)] = stamp;
        }
        for (ActionId a : applicable) {
            const GroundAction& action = task.actions[std::size_t(a)];
            bool adds = std::any_of(action.add.begin(), action.add.end(),
                                    [&](FactId f) { return factStamp[std::size_t(f)] == stamp; });
            for (std::size_t e = 0; !adds && e < action.effects.size(); ++e)
                adds = std::any_of(action.effects[e].add.begin(), action.effects[e].add.end(),
                                   [&](FactId f) { return factStamp[std::size_t(f)] == stamp; });
            if (adds) out.push_back(a);
        }
    };

    for (std::size_t stage = 0; stage < agenda.size(); ++stage) {
        const std::vector<FactId>& goal = agenda[stage];
        bool last = stage + 1 == agenda.size();
        std::vector<std::vector<FactId>> clauses;
        if (last) clauses = task.goalClauses;
        ff.exploration().setGoal(goal, clauses);
        std::fill(goalFact.begin(), goalFact.end(), 0);
        for (FactId g : goal)
            goalFact[std::size_t(g)] = 1;

        std::int64_t h = ff.evaluate(current.data());
        ++stats.evaluated;
        if (h >= kInfiniteCost) {
            ff.exploration().resetGoal();
            return {SearchStatus::Unsolvable, {}};
        }
        std::vector<ActionId> currentHelpful;
        helpful(current.data(), currentHelpful);
        while (h > 0) {
            // Breadth-first search from `current` for a strictly better state.
            local.clear();
            parent.clear();
            via.clear();
            helpfulBegin.clear();
            helpfulPool.clear();
            local.insert(current.data());
            parent.push_back(kNoState);
            via.push_back(-1);
            helpfulBegin.push_back(0);
            helpfulPool = currentHelpful;
            helpfulBegin.push_back(std::uint32_t(helpfulPool.size()));
            std::optional<StateId> better;
            std::int64_t betterH = h;
            for (StateId u = 0; u < local.size() && !better; ++u) {
                ++stats.expanded;
                std::size_t hb = helpfulBegin[u], he = helpfulBegin[u + 1];
                for (std::size_t k = hb; k < he; ++k) {
                    ActionId a = helpfulPool[k];
                    space.apply(local.state(u), a, succ.data());
                    ++stats.generated;
                    auto [v, fresh] = local.insert(succ.data());
                    if (!fresh) continue;
                    parent.push_back(u);
                    via.push_back(a);
                    std::size_t bytes =
                        local.bytes() + helpfulPool.capacity() * 4 + parent.capacity() * 12;
                    if (limits.stop(bytes, 7, "enforced hill-climbing")) {
                        ff.exploration().resetGoal();
                        return {limits.reason(), {}};
                    }
                    std::int64_t hv = ff.evaluate(local.state(v));
                    ++stats.evaluated;
                    bool dead = hv >= kInfiniteCost;
                    if (!dead) {
                        // Added-goal deletion: a goal this action just achieved and that the
                        // relaxed plan would delete again.
                        for (FactId f : task.actions[std::size_t(a)].add)
                            if (goalFact[std::size_t(f)] && !SearchSpace::test(local.state(u), f) &&
                                ff.planDeletes(f)) {
                                dead = true;
                                break;
                            }
                    }
                    if (dead) {
                        helpfulBegin.push_back(std::uint32_t(helpfulPool.size()));
                        continue;
                    }
                    std::vector<ActionId> vh;
                    helpful(local.state(v), vh);
                    if (hv < betterH) {
                        better = v;
                        betterH = hv;
                        currentHelpful = std::move(vh);
                        helpfulBegin.push_back(std::uint32_t(helpfulPool.size()));
                        break;
                    }
                    helpfulPool.insert(helpfulPool.end(), vh.begin(), vh.end());
                    helpfulBegin.push_back(std::uint32_t(helpfulPool.size()));
                }
            }
            if (!better) {
                ff.exploration().resetGoal();
                return {SearchStatus::Unsolvable, {}};
            }
            std::vector<ActionId> segment;
            for (StateId s = *better; parent[s] != kNoState; s = parent[s])
                segment.push_back(via[s]);
            plan.insert(plan.end(), segment.rbegin(), segment.rend());
            std::copy(local.state(*better), local.state(*better) + space.words(), current.begin());
            h = betterH;
        }
    }
    ff.exploration().resetGoal();
    if (!space.isGoal(current.data())) return {SearchStatus::Unsolvable, {}};
    return {SearchStatus::Solved, std::move(plan)};
}

// Lazy greedy best-first search with h_FF and a second queue for preferred operators,
// boosted by 1000 whenever h improves (Richter & Helmert 2009, as in LAMA). Complete.
Outcome greedySearch(const SearchSpace& space, FFEvaluator& ff, const SearchOptions& options,
                     SearchLimits& limits, SearchStats& stats) {
    struct Entry {
        StateId parent;
        ActionId action;
    };
    using Queue = std::map<std::int64_t, std::deque<Entry>>;
    Queue queues[2]; // 0: all successors, 1: preferred successors
    std::size_t queued = 0;
    int priority[2] = {0, 0};
    StateRegistry registry(space.words());
    std::vector<StateId> parent;
    std::vector<ActionId> via;
    std::vector<std::int64_t> g;
    std::vector<ActionId> applicable;
    std::vector<std::uint64_t> succ(space.words());
    std::int64_t best = kInfiniteCost;

    auto visit = [&](const std::uint64_t* state, StateId p, ActionId a) -> std::optional<Outcome> {
        auto [id, fresh] = registry.insert(state);
        if (!fresh) return std::nullopt;
        parent.push_back(p);
        via.push_back(a);
        g.push_back(p == kNoState ? 0 : g[p] + space.cost(a));
        ++stats.expanded;
        if (space.isGoal(registry.state(id)))
            return Outcome{SearchStatus::Solved, tracePlan(id, parent, via)};
        if (g[id] >= options.costBound) return std::nullopt;
        std::int64_t h = ff.evaluate(registry.state(id));
        ++stats.evaluated;
        if (h >= kInfiniteCost) return std::nullopt;
        if (h < best) {
            if (best != kInfiniteCost) priority[1] -= 1000;
            best = h;
        }
        space.applicable(registry.state(id), applicable);
        std::size_t preferred = ff.orderPreferred(applicable);
        auto& all = queues[0][h];
        for (ActionId b : applicable)
            all.push_back({id, b});
        auto& pref = queues[1][h];
        for (std::size_t k = 0; k < preferred; ++k)
            pref.push_back({id, applicable[k]});
        if (preferred == 0) queues[1].erase(h);
        queued += applicable.size() + preferred;
        stats.generated += applicable.size();
        return std::nullopt;
    };

    std::vector<std::uint64_t> init = space.initialState();
    if (auto done = visit(init.data(), kNoState, -1)) return *done;
    while (queued > 0) {
        std::size_t bytes = registry.bytes() + parent.capacity() * 16 + queued * 8;
        if (limits.stop(bytes, 7, "greedy best-first search")) return {limits.reason(), {}};
        int q = 1;
        if (queues[1].empty() || (!queues[0].empty() && priority[0] < priority[1])) q = 0;
        ++priority[q];
        auto it = queues[q].begin();
        Entry e = it->second.front();
        it->second.pop_front();
        if (it->second.empty()) queues[q].erase(it);
        --queued;
        space.apply(registry.state(e.parent), e.action, succ.data());
        if (auto done = visit(succ.data(), e.parent, e.action)) return *done;
    }
    return {SearchStatus::Unsolvable, {}};
}

// A* with reopening; ties broken on lower h, then first in.
Outcome astar(const SearchSpace& space, const SearchOptions& options, std::int64_t bound,
              SearchLimits& limits, SearchStats& stats) {
    std::unique_ptr<LmCut> lmcut;
    std::unique_ptr<RelaxedExploration> hmax;
    if (options.heuristic == HeuristicKind::LmCut)
        lmcut = std::make_unique<LmCut>(space.task());
    else if (options.heuristic == HeuristicKind::HMax)
        hmax = std::make_unique<RelaxedExploration>(space.task(), CostType::Actual);
    auto heuristic = [&](const std::uint64_t* s) -> std::int64_t {
        ++stats.evaluated;
        if (lmcut) return lmcut->evaluate(s);
        if (hmax) return hmax->hMax(s);
        return 0;
    };
    const std::uint32_t mask = lmcut ? 0 : (hmax ? 7 : 255);

    struct Entry {
        StateId id;
        std::int64_t g;
    };
    std::map<std::pair<std::int64_t, std::int64_t>, std::deque<Entry>> open;
    std::size_t queued = 0;
    StateRegistry registry(space.words());
    std::vector<StateId> parent;
    std::vector<ActionId> via;
    std::vector<std::int64_t> g, h;
    std::vector<char> closed;
    std::vector<ActionId> applicable;
    std::vector<std::uint64_t> succ(space.words());

    std::vector<std::uint64_t> init = space.initialState();
    registry.insert(init.data());
    parent.push_back(kNoState);
    via.push_back(-1);
    g.push_back(0);
    h.push_back(heuristic(init.data()));
    closed.push_back(0);
    if (h[0] >= kInfiniteCost || h[0] >= bound) return {SearchStatus::Unsolvable, {}};
    open[{h[0], h[0]}].push_back({0, 0});
    queued = 1;
    auto lastKey = open.begin();
    while (queued > 0) {
        std::size_t bytes = registry.bytes() + parent.capacity() * 29 + queued * 16;
        if (limits.stop(bytes, mask, "A*")) return {limits.reason(), {}};
        auto it = open.begin();
        Entry e = it->second.front();
        it->second.pop_front();
        if (it->second.empty()) {
            if (lastKey == it) lastKey = open.end();
            open.erase(it);
        }
        --queued;
        if (e.g > g[e.id] || closed[e.id]) continue;
        closed[e.id] = 1;
        if (space.isGoal(registry.state(e.id)))
            return {SearchStatus::Solved, tracePlan(e.id, parent, via)};
        ++stats.expanded;
        space.applicable(registry.state(e.id), applicable);
        stats.generated += applicable.size();
        for (ActionId a : applicable) {
            space.apply(registry.state(e.id), a, succ.data());
            std::int64_t gs = g[e.id] + space.cost(a);
            auto [s, fresh] = registry.insert(succ.data());
            if (fresh) {
                parent.push_back(e.id);
                via.push_back(a);
                g.push_back(gs);
                closed.push_back(0);
                h.push_back(heuristic(registry.state(s)));
                if (mask == 0 && limits.stop(bytes, 0, "A*")) return {limits.reason(), {}};
            } else {
                if (gs >= g[s] || h[s] >= kInfiniteCost) continue;
                g[s] = gs;
                parent[s] = e.id;
                via[s] = a;
                closed[s] = 0;
            }
            if (h[s] >= kInfiniteCost || gs + h[s] >= bound) continue;
            std::pair<std::int64_t, std::int64_t> key{gs + h[s], h[s]};
            if (lastKey == open.end() || lastKey->first != key)
                lastKey = open.try_emplace(key).first;
            lastKey->second.push_back({s, gs});
            ++queued;
        }
    }
    return {SearchStatus::Unsolvable, {}};
}

Outcome ffStyle(const SearchSpace& space, const SearchOptions& options, SearchLimits& limits,
                SearchStats& stats) {
    FFEvaluator ff(space, options);
    if (options.enforcedHillClimbing) {
        stats.engine = "ehc";
        Outcome ehc = enforcedHillClimbing(space, ff, options, limits, stats);
        if (ehc.status == SearchStatus::Solved && planCost(space, ehc.plan) >= options.costBound)
            ehc.status = SearchStatus::Unsolvable;
        if (ehc.status != SearchStatus::Unsolvable) return ehc;
    }
    stats.engine = "gbfs";
    return greedySearch(space, ff, options, limits, stats);
}

} // namespace

SearchResult search(const GroundTask& task, const SearchOptions& options) {
    SearchResult result;
    SearchLimits limits(options);
    limits.expandedCounter = &result.stats.expanded;
    SearchSpace space(task);
    Outcome out;
    switch (options.planner) {
    case PlannerKind::FF: out = ffStyle(space, options, limits, result.stats); break;
    case PlannerKind::AStar:
        result.stats.engine = "astar";
        out = astar(space, options, options.costBound, limits, result.stats);
        // Every A* heuristic here (LM-cut, h_max, blind) is admissible.
        result.provedOptimal = out.status == SearchStatus::Solved;
        break;
    case PlannerKind::Auto: {
        out = ffStyle(space, options, limits, result.stats);
        if (out.status == SearchStatus::Solved && options.optimal) {
            std::int64_t ffCost = planCost(space, out.plan);
            Outcome opt =
                astar(space, options, std::min(options.costBound, ffCost), limits, result.stats);
            if (opt.status == SearchStatus::Solved) {
                out = std::move(opt);
                result.provedOptimal = true;
                result.stats.engine = "astar";
            } else if (opt.status == SearchStatus::Unsolvable) {
                result.provedOptimal = true; // nothing cheaper than the FF plan exists
            }
        }
        break;
    }
    }
    result.status = out.status;
    result.plan = std::move(out.plan);
    result.cost = planCost(space, result.plan);
    result.stats.seconds = limits.elapsed();
    result.stats.groundingSeconds = task.stats.seconds;
    result.stats.planLength = result.plan.size();
    result.stats.memoryBytes = limits.peakBytes();
    return result;
}

} // namespace ts::pddl
