// SPDX-License-Identifier: Apache-2.0
#include "pddl/lazy_search.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "pddl/heuristics.h"
#include "pddl/landmarks.h"
#include "pddl/state_registry.h"

namespace ts::pddl {

namespace {

struct Entry {
    StateId parent;
    ActionId action;
};

// Buckets by key, lowest key first, first in first out inside a bucket.
class BucketQueue {
public:
    [[nodiscard]] bool empty() const { return size_ == 0; }
    [[nodiscard]] std::size_t size() const { return size_; }

    /// The bucket of `key`, to push several entries in a row.
    std::vector<Entry>& bucket(std::int64_t key) { return buckets_[key].items; }
    void pushed(std::size_t n) { size_ += n; }

    Entry pop() {
        auto it = buckets_.begin();
        Bucket& b = it->second;
        Entry e = b.items[b.head++];
        if (b.head == b.items.size()) buckets_.erase(it);
        --size_;
        return e;
    }

private:
    struct Bucket {
        std::vector<Entry> items;
        std::size_t head = 0;
    };
    std::map<std::int64_t, Bucket> buckets_;
    std::size_t size_ = 0;
};

} // namespace

LazySearchResult lazySearch(const SearchSpace& space, const SearchOptions& options,
                            const LazySearchConfig& config, SearchLimits& limits,
                            SearchStats& stats) {
    const GroundTask& task = space.task();
    const CostType costType = options.ffActionCosts ? CostType::PlusOne : CostType::Unit;
    stats.engine = config.landmarks ? "lazy-lama" : "lazy-ff";
    RelaxedExploration ff(task, costType);
    std::unique_ptr<LandmarkCount> lmCount;
    if (config.landmarks) {
        const double remaining = options.timeoutSeconds > 0
                                     ? std::max(1e-3, options.timeoutSeconds - limits.elapsed())
                                     : 0.0;
        LandmarkGraph graph = config.graph
                                  ? *config.graph
                                  : findLandmarks(task, core::Deadline(remaining, options.cancel),
                                                  config.landmarkBudgetSeconds);
        if (options.cancel.cancelled()) return {SearchStatus::Cancelled, {}};
        if (graph.unreachableGoal) return {SearchStatus::Unsolvable, {}};
        lmCount = std::make_unique<LandmarkCount>(task, std::move(graph), costType);
    }
    const std::size_t heuristics = lmCount ? 2 : 1;
    const std::size_t statusWords = lmCount ? lmCount->statusWords() : 0;

    // Lists 2k: all successors by heuristic k; 2k + 1: preferred successors by heuristic k.
    BucketQueue queues[4];
    int priority[4] = {0, 0, 0, 0};
    std::int64_t best[2] = {kInfiniteCost, kInfiniteCost};
    StateRegistry registry(space.words());
    std::vector<StateId> parent;
    std::vector<ActionId> via;
    std::vector<std::int64_t> g;
    std::vector<std::uint64_t> status; ///< statusWords per state
    std::vector<ActionId> applicable, relaxedPlan, lmPreferred, preferred;
    std::vector<std::uint32_t> prefStamp(task.actions.size(), 0);
    std::uint32_t stamp = 0;
    std::vector<std::uint64_t> succ(space.words());

    auto trace = [&](StateId goal) {
        std::vector<ActionId> plan;
        for (StateId s = goal; parent[s] != kNoState; s = parent[s])
            plan.push_back(via[s]);
        std::reverse(plan.begin(), plan.end());
        return plan;
    };
    auto queued = [&] {
        std::size_t n = 0;
        for (const auto& q : queues)
            n += q.size();
        return n;
    };

    // Weighted A*: keys are g + weight * h in tenths (weights such as 1.5 stay exact).
    const std::int64_t weightTenths = std::llround(config.weight * 10.0);
    auto push = [&](BucketQueue& queue, StateId id, std::int64_t h,
                    const std::vector<ActionId>& actions) {
        if (actions.empty()) return;
        if (weightTenths <= 0) {
            auto& bucket = queue.bucket(h);
            for (ActionId a : actions)
                bucket.push_back({id, a});
        } else {
            std::vector<Entry>* bucket = nullptr;
            std::int64_t last = -1;
            for (ActionId a : actions) {
                const std::int64_t key = 10 * (g[id] + space.cost(a)) + weightTenths * h;
                if (!bucket || key != last) bucket = &queue.bucket(key);
                last = key;
                bucket->push_back({id, a});
            }
        }
        queue.pushed(actions.size());
    };

    // Evaluates a freshly registered state and queues its successors (unless a dead end).
    auto expand = [&](StateId id) {
        const std::uint64_t* state = registry.state(id);
        std::int64_t h[2] = {0, 0};
        h[0] = ff.hFF(state, relaxedPlan);
        ++stats.evaluated;
        if (h[0] >= kInfiniteCost) return;
        if (lmCount) {
            h[1] = lmCount->evaluate(state, status.data() + std::size_t(id) * statusWords);
            if (h[1] >= kInfiniteCost) return;
        }
        ++stats.expanded;
        bool progress = false;
        for (std::size_t k = 0; k < heuristics; ++k)
            if (h[k] < best[k]) {
                if (best[k] != kInfiniteCost) progress = true;
                best[k] = h[k];
            }
        if (progress)
            for (std::size_t k = 0; k < heuristics; ++k)
                priority[2 * k + 1] -= config.boost;

        space.applicable(state, applicable);
        stats.generated += applicable.size();
        if (applicable.empty()) return;
        if (++stamp == 0) {
            std::fill(prefStamp.begin(), prefStamp.end(), 0);
            stamp = 1;
        }
        if (config.ffPreferred)
            for (ActionId a : relaxedPlan)
                prefStamp[std::size_t(a)] = stamp;
        if (lmCount && config.landmarkPreferred) {
            lmPreferred.clear();
            lmCount->preferred(state, status.data() + std::size_t(id) * statusWords, applicable,
                               lmPreferred);
            for (ActionId a : lmPreferred)
                prefStamp[std::size_t(a)] = stamp;
        }
        preferred.clear();
        for (ActionId a : applicable)
            if (prefStamp[std::size_t(a)] == stamp) preferred.push_back(a);
        for (std::size_t k = 0; k < heuristics; ++k) {
            push(queues[2 * k], id, h[k], applicable);
            push(queues[2 * k + 1], id, h[k], preferred);
        }
    };

    // Registers a state reached from `p` by `a` (p = kNoState: the initial state).
    enum class Reached { Known, Fresh, Goal };
    auto reach = [&](const std::uint64_t* s, StateId p, ActionId a, StateId& id) {
        auto [sid, fresh] = registry.insert(s);
        id = sid;
        const std::int64_t gs = p == kNoState ? 0 : g[p] + space.cost(a);
        if (!fresh) {
            // A state pruned by the cost bound is taken up again when reached more cheaply
            // (the only reopening: otherwise the bound could hide a plan).
            if (gs >= g[sid] || (!config.reopen && g[sid] < options.costBound))
                return Reached::Known;
            parent[sid] = p;
            via[sid] = a;
            g[sid] = gs;
        } else {
            parent.push_back(p);
            via.push_back(a);
            g.push_back(gs);
            if (lmCount) status.resize(status.size() + statusWords);
        }
        if (lmCount) {
            std::uint64_t* st = status.data() + std::size_t(sid) * statusWords;
            if (p == kNoState)
                lmCount->initialStatus(registry.state(sid), st);
            else
                lmCount->progress(status.data() + std::size_t(p) * statusWords, registry.state(sid),
                                  st);
        }
        // Beyond the bound: neither a solution nor expanded.
        if (g[sid] >= options.costBound) return Reached::Known;
        return space.isGoal(registry.state(sid)) ? Reached::Goal : Reached::Fresh;
    };

    std::vector<std::uint64_t> init = space.initialState();
    StateId id = kNoState;
    Reached r = reach(init.data(), kNoState, -1, id);
    if (r == Reached::Goal) return {SearchStatus::Solved, {}};
    if (r == Reached::Fresh) expand(id);
    const std::size_t listCount = 2 * heuristics;
    for (;;) {
        const std::size_t open = queued();
        if (open == 0) break;
        const std::size_t bytes = registry.bytes() + parent.capacity() * 16 +
                                  status.capacity() * 8 + open * sizeof(Entry);
        if (limits.stop(bytes, 7, "lazy greedy search")) return {limits.reason(), {}};
        std::size_t q = listCount;
        for (std::size_t k = 0; k < listCount; ++k)
            if (!queues[k].empty() && (q == listCount || priority[k] < priority[q])) q = k;
        ++priority[q];
        const Entry e = queues[q].pop();
        space.apply(registry.state(e.parent), e.action, succ.data());
        r = reach(succ.data(), e.parent, e.action, id);
        if (r == Reached::Goal) return {SearchStatus::Solved, trace(id)};
        if (r == Reached::Fresh) expand(id);
    }
    limits.note(registry.bytes() + parent.capacity() * 16 + status.capacity() * 8);
    return {SearchStatus::Unsolvable, {}};
}

} // namespace ts::pddl
