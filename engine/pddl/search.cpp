// SPDX-License-Identifier: Apache-2.0
#include "pddl/search.h"

#include <algorithm>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "pddl/anytime_search.h"
#include "pddl/heuristics.h"
#include "pddl/lazy_search.h"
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
    case PlannerKind::Lama: return "lama";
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
    // Without axioms in its reachability test, derived goals would look unreachable.
    if (n <= 1 || !task.derivedFacts.empty()) return {task.goal};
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
            const std::uint64_t plateauStart = stats.evaluated;
            for (StateId u = 0; u < local.size() && !better; ++u) {
                // A large plateau: greedy best-first search does better there.
                if (options.ehcPlateauEvaluations > 0 &&
                    stats.evaluated - plateauStart > options.ehcPlateauEvaluations) {
                    ff.exploration().resetGoal();
                    return {SearchStatus::Unsolvable, {}};
                }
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

// LIFO stacks of state ids in blocks of one page from a shared pool: a block freed by one
// stack is reused by the next, so an open list whose f layers fill and drain in turn keeps
// recycling the same memory instead of growing and copying vectors.
class BlockStacks {
public:
    using Stack = std::int32_t; ///< the top block, -1 when empty
    static constexpr Stack kEmpty = -1;

    void push(Stack& stack, StateId e) {
        if (stack == kEmpty || pool_[std::size_t(stack)].used == kBlock) {
            std::int32_t b;
            if (!free_.empty()) {
                b = free_.back();
                free_.pop_back();
            } else {
                b = std::int32_t(pool_.size());
                pool_.append();
            }
            Block& block = pool_[std::size_t(b)];
            block.prev = stack;
            block.used = 0;
            stack = b;
        }
        Block& block = pool_[std::size_t(stack)];
        block.items[block.used++] = e;
    }
    StateId pop(Stack& stack) {
        Block& block = pool_[std::size_t(stack)];
        const StateId e = block.items[--block.used];
        if (block.used == 0) {
            free_.push_back(stack);
            stack = block.prev;
        }
        return e;
    }
    [[nodiscard]] std::size_t bytes() const { return pool_.bytes() + free_.capacity() * 4; }

private:
    static constexpr std::uint32_t kBlock = 1022;
    struct Block {
        std::int32_t prev;
        std::uint32_t used;
        StateId items[kBlock];
    };
    ChunkedArray<Block, 6> pool_;
    std::vector<std::int32_t> free_;
};

// The A* open list. Keys are (f, h), lower first; among equal keys the last pushed comes
// first (depth-first tie-breaking, deterministic). With small integer keys entries live in
// buckets indexed by f and h (no comparisons, no allocation once warm); otherwise a binary
// heap orders them.
class AStarOpen {
public:
    using Entry = StateId;

    explicit AStarOpen(bool useBuckets) : buckets_(useBuckets) {}

    [[nodiscard]] bool empty() const { return size_ == 0; }
    [[nodiscard]] std::size_t size() const { return size_; }

    void push(std::int64_t f, std::int64_t h, Entry e) {
        ++size_;
        if (buckets_ && f < kMaxBucketKey && h < kMaxBucketKey) {
            const auto fi = std::size_t(f), hi = std::size_t(h);
            if (fi >= byF_.size()) byF_.resize(fi + 1);
            auto& row = byF_[fi];
            if (hi >= row.size()) row.resize(hi + 1, BlockStacks::kEmpty);
            stacks_.push(row[hi], e);
            if (fi < minF_) minF_ = fi;
            return;
        }
        heap_.push_back({f, h, seq_++, e});
        std::push_heap(heap_.begin(), heap_.end(), later);
    }

    /// Removes and returns the first entry and its f (the open list must not be empty).
    Entry pop(std::int64_t& f) {
        --size_;
        BlockStacks::Stack* bucket = nullptr;
        std::size_t bucketH = 0;
        for (; minF_ < byF_.size(); ++minF_) {
            auto& row = byF_[minF_];
            for (std::size_t h = 0; h < row.size(); ++h)
                if (row[h] != BlockStacks::kEmpty) {
                    bucket = &row[h];
                    bucketH = h;
                    break;
                }
            if (bucket) break;
        }
        bool fromHeap = !heap_.empty();
        if (fromHeap && bucket) {
            const HeapEntry& top = heap_.front();
            fromHeap = top.f < std::int64_t(minF_) ||
                       (top.f == std::int64_t(minF_) && top.h < std::int64_t(bucketH));
        }
        if (!fromHeap) {
            f = std::int64_t(minF_);
            return stacks_.pop(*bucket);
        }
        std::pop_heap(heap_.begin(), heap_.end(), later);
        f = heap_.back().f;
        Entry e = heap_.back().entry;
        heap_.pop_back();
        return e;
    }

    [[nodiscard]] std::size_t bytes() const {
        std::size_t b = heap_.capacity() * sizeof(HeapEntry) + stacks_.bytes();
        for (const auto& row : byF_)
            b += row.capacity() * sizeof(BlockStacks::Stack);
        return b;
    }

private:
    static constexpr std::int64_t kMaxBucketKey = 1 << 16;
    struct HeapEntry {
        std::int64_t f, h;
        std::uint64_t seq;
        Entry entry;
    };
    static bool later(const HeapEntry& a, const HeapEntry& b) {
        if (a.f != b.f) return a.f > b.f;
        if (a.h != b.h) return a.h > b.h;
        return a.seq < b.seq; // the last pushed first
    }
    bool buckets_;
    std::vector<std::vector<BlockStacks::Stack>> byF_;
    BlockStacks stacks_;
    std::size_t minF_ = 0;
    std::vector<HeapEntry> heap_;
    std::uint64_t seq_ = 0;
    std::size_t size_ = 0;
};

// A* with reopening; ties broken on lower h, then last in.
Outcome astar(const SearchSpace& space, const SearchOptions& options, std::int64_t bound,
              SearchLimits& limits, SearchStats& stats) {
    std::unique_ptr<LmCut> lmcut;
    std::unique_ptr<RelaxedExploration> hmax;
    if (options.heuristic == HeuristicKind::LmCut)
        lmcut = std::make_unique<LmCut>(space.task());
    else if (options.heuristic == HeuristicKind::HMax)
        hmax = std::make_unique<RelaxedExploration>(space.task(), CostType::Actual);
    auto heuristic = [&](const std::uint64_t* s) -> std::int64_t {
        if (lmcut) return lmcut->evaluate(s);
        if (hmax) return hmax->hMax(s);
        return 0;
    };
    const std::uint32_t mask = lmcut ? 0 : (hmax ? 7 : 1023);

    const bool blind = !lmcut && !hmax;
    // Blind search with one cost for every action expands states in order of g, so a state
    // seen before already has g <= g(parent) + cost: duplicates never need their record.
    bool breadthFirst = blind;
    for (std::size_t a = 0; a < space.task().actions.size() && breadthFirst; ++a)
        breadthFirst = space.cost(ActionId(a)) == space.cost(0);
    AStarOpen open(true);
    StateRegistry registry(space.words());
    // Per state, in chunks that never move: parent and creating action; g unless
    // breadth-first (there g = f); h unless blind (kInfiniteCost marks a dead end). An
    // open-list entry is stale when the state was reached more cheaply after it was pushed
    // (f - h > g); a state is pushed once per g value, so no closed flag is needed.
    struct Link {
        StateId parent;
        ActionId via;
    };
    ChunkedArray<Link> link;
    ChunkedArray<std::int64_t> gOf, hOf;
    auto hAt = [&](StateId s) -> std::int64_t { return blind ? 0 : hOf[s]; };
    std::vector<ActionId> applicable;
    auto memory = [&] {
        return registry.bytes() + link.bytes() + gOf.bytes() + hOf.bytes() + open.bytes();
    };

    std::vector<std::uint64_t> init = space.initialState();
    registry.insert(init.data());
    std::int64_t h0 = heuristic(init.data());
    ++stats.evaluated;
    link.push_back({kNoState, -1});
    if (!breadthFirst) gOf.push_back(0);
    if (!blind) hOf.push_back(h0);
    if (h0 >= kInfiniteCost || h0 >= bound) return {SearchStatus::Unsolvable, {}};
    // Successors of one expansion are generated first and inserted after, so that the cache
    // misses of the hash table, and then of the states and records it points to, overlap
    // (prefetch).
    const std::size_t words = space.words();
    std::vector<std::uint64_t> succs;
    std::vector<std::uint32_t> hashes;
    open.push(h0, h0, 0);
    auto trace = [&](StateId goal) {
        std::vector<ActionId> plan;
        for (StateId s = goal; link[s].parent != kNoState; s = link[s].parent)
            plan.push_back(link[s].via);
        std::reverse(plan.begin(), plan.end());
        return plan;
    };
    std::size_t bytes = memory();
    std::uint32_t pops = 0;
    while (!open.empty()) {
        if ((++pops & 1023) == 0) bytes = memory();
        if (limits.stop(bytes, mask, "A*")) {
            limits.note(memory());
            return {limits.reason(), {}};
        }
        std::int64_t f = 0;
        const StateId id = open.pop(f);
        const std::int64_t g = breadthFirst ? f : gOf[id];
        if (f - hAt(id) > g) continue;
        const std::uint64_t* state = registry.state(id);
        if (space.isGoal(state)) return {SearchStatus::Solved, trace(id)};
        ++stats.expanded;
        space.applicable(state, applicable);
        stats.generated += applicable.size();
        succs.resize(applicable.size() * words);
        hashes.resize(applicable.size());
        for (std::size_t k = 0; k < applicable.size(); ++k) {
            std::uint64_t* out = succs.data() + k * words;
            space.apply(state, applicable[k], out);
            hashes[k] = registry.hash(out);
            registry.prefetch(hashes[k]);
        }
        for (std::size_t k = 0; k < applicable.size(); ++k) {
            const StateId guess = registry.guess(hashes[k]);
            if (guess == kNoState) continue;
            registry.prefetchState(guess);
            if (!breadthFirst) __builtin_prefetch(&gOf[guess]);
        }
        for (std::size_t k = 0; k < applicable.size(); ++k) {
            const ActionId a = applicable[k];
            std::int64_t gs = g + space.cost(a);
            auto [s, fresh] = registry.insert(succs.data() + k * words, hashes[k]);
            std::int64_t hs;
            if (fresh) {
                hs = heuristic(registry.state(s));
                ++stats.evaluated;
                link.push_back({id, a});
                if (!breadthFirst) gOf.push_back(gs);
                if (!blind) hOf.push_back(hs);
                if (mask == 0 && limits.stop(bytes, 0, "A*")) return {limits.reason(), {}};
            } else {
                if (breadthFirst) continue;
                std::int64_t& old = gOf[s];
                if (gs >= old) continue;
                hs = hAt(s);
                if (hs >= kInfiniteCost) continue;
                old = gs;
                link[s] = {id, a};
            }
            if (hs >= kInfiniteCost || gs + hs >= bound) continue;
            open.push(gs + hs, hs, s);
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
    if (options.lamaFallback) {
        LazySearchResult lazy = lazySearch(space, options, {}, limits, stats);
        return {lazy.status, std::move(lazy.plan)};
    }
    stats.engine = "gbfs";
    return greedySearch(space, ff, options, limits, stats);
}

} // namespace

std::vector<std::string> planSteps(const GroundTask& task, const std::vector<ActionId>& plan) {
    std::vector<std::string> steps;
    steps.reserve(plan.size());
    SearchSpace space(task);
    std::vector<std::uint64_t> state = space.initialState(), next(space.words());
    for (ActionId a : plan) {
        const GroundAction& action = task.actions[std::size_t(a)];
        if (action.freeParameters.empty()) {
            steps.push_back(action.name);
        } else {
            // "(name arg0 arg1 ...)": fill in the free arguments' ?variable slots.
            std::vector<std::string> tokens;
            std::string inner = action.name.substr(1, action.name.size() - 2);
            std::size_t i = 0;
            while (i < inner.size()) {
                std::size_t j = inner.find(' ', i);
                if (j == std::string::npos) j = inner.size();
                if (j > i) tokens.push_back(inner.substr(i, j - i));
                i = j + 1;
            }
            for (const auto& fp : action.freeParameters) {
                const auto index = std::size_t(fp.argument) + 1;
                for (const auto& [fact, object] : fp.choices)
                    if (index < tokens.size() && SearchSpace::test(state.data(), fact)) {
                        tokens[index] = object;
                        break;
                    }
            }
            std::string name = "(";
            for (std::size_t k = 0; k < tokens.size(); ++k)
                name += (k ? " " : "") + tokens[k];
            steps.push_back(name + ")");
        }
        space.apply(state.data(), a, next.data());
        state.swap(next);
    }
    return steps;
}

SearchResult search(const GroundTask& task, const SearchOptions& options) {
    if (options.anytime) return anytimeSearch(task, options);
    SearchResult result;
    SearchLimits limits(options);
    limits.expandedCounter = &result.stats.expanded;
    SearchSpace space(task);
    Outcome out;
    switch (options.planner) {
    case PlannerKind::FF: out = ffStyle(space, options, limits, result.stats); break;
    case PlannerKind::Lama: {
        LazySearchResult lazy = lazySearch(space, options, {}, limits, result.stats);
        out = {lazy.status, std::move(lazy.plan)};
        break;
    }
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
    result.steps = planSteps(task, result.plan);
    result.cost = planCost(space, result.plan);
    result.stats.seconds = limits.elapsed();
    result.stats.groundingSeconds = task.stats.seconds;
    result.stats.planLength = result.plan.size();
    result.stats.memoryBytes = limits.peakBytes();
    return result;
}

} // namespace ts::pddl
