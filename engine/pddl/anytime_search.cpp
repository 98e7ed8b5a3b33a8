// SPDX-License-Identifier: Apache-2.0
#include "pddl/anytime_search.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "pddl/landmarks.h"
#include "pddl/lazy_search.h"
#include "pddl/search_space.h"

namespace ts::pddl {

namespace {

std::int64_t costOf(const SearchSpace& space, const std::vector<ActionId>& plan) {
    std::int64_t c = 0;
    for (ActionId a : plan)
        c += space.cost(a);
    return c;
}

std::string weightedEngine(double weight) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "lazy-wastar(w=%g)", weight);
    return buf;
}

} // namespace

bool eliminateRedundantActions(const SearchSpace& space, std::vector<ActionId>& plan,
                               const core::Deadline& deadline) {
    const std::size_t words = space.words();
    // prefix[i]: the state before step i (prefix[n]: the final state). Kept up to date as steps
    // go, so each trial simulates from the step it removes, not from the initial state.
    std::vector<std::uint64_t> prefix;
    auto rebuild = [&] {
        prefix.assign((plan.size() + 1) * words, 0);
        const std::vector<std::uint64_t> init = space.initialState();
        std::copy(init.begin(), init.end(), prefix.begin());
        for (std::size_t i = 0; i < plan.size(); ++i)
            space.apply(&prefix[i * words], plan[i], &prefix[(i + 1) * words]);
    };
    rebuild();
    std::vector<std::uint64_t> state(words), next(words);
    std::vector<char> kept;
    bool shorter = false;
    for (std::size_t i = 0; i < plan.size();) {
        if (deadline.stop()) break;
        // Drop step i, then every later step that is no longer applicable.
        std::copy_n(&prefix[i * words], words, state.begin());
        kept.assign(plan.size(), 1);
        kept[i] = 0;
        for (std::size_t j = i + 1; j < plan.size(); ++j) {
            if (!space.isApplicable(state.data(), plan[j])) {
                kept[j] = 0;
                continue;
            }
            space.apply(state.data(), plan[j], next.data());
            state.swap(next);
        }
        if (!space.isGoal(state.data())) {
            ++i;
            continue;
        }
        std::vector<ActionId> reduced;
        reduced.reserve(plan.size());
        for (std::size_t j = 0; j < plan.size(); ++j)
            if (kept[j]) reduced.push_back(plan[j]);
        plan = std::move(reduced);
        shorter = true;
        rebuild(); // steps before i are unchanged: try step i (a new one now) again
    }
    return shorter;
}

SearchResult anytimeSearch(const GroundTask& task, const SearchOptions& options,
                           std::span<const double> weights) {
    const core::Deadline clock(options.timeoutSeconds, options.cancel);
    SearchOptions first = options;
    first.anytime = false;
    first.onPlan = {};
    SearchResult best = search(task, first);
    if (best.status != SearchStatus::Solved) return best;
    best.improvements.push_back({best.cost, best.plan.size(), clock.elapsed(), 0.0});
    if (options.onPlan) options.onPlan(best);
    if (best.provedOptimal || weights.empty()) return best;

    const SearchSpace space(task);
    double limit = options.timeoutSeconds; // since the start; <= 0: none
    if (options.anytimeSeconds > 0)
        limit = limit > 0 ? std::min(limit, clock.elapsed() + options.anytimeSeconds)
                          : clock.elapsed() + options.anytimeSeconds;
    auto remaining = [&] { return limit > 0 ? limit - clock.elapsed() : 0.0; };
    // Every plan found gets its redundant steps removed; a cheaper result is a plan of its own.
    auto eliminate = [&](double weight) {
        std::vector<ActionId> reduced = best.plan;
        const core::Deadline until(limit > 0 ? std::max(1e-3, remaining()) : 0.0, options.cancel);
        if (!eliminateRedundantActions(space, reduced, until)) return;
        const std::int64_t cost = costOf(space, reduced);
        if (cost >= best.cost) return; // zero-cost steps only: keep the reported plan
        best.plan = std::move(reduced);
        best.steps = planSteps(task, best.plan);
        best.cost = cost;
        best.stats.engine += "+action-elimination";
        best.stats.planLength = best.plan.size();
        best.improvements.push_back({cost, best.plan.size(), clock.elapsed(), weight, true});
        if (options.onPlan) options.onPlan(best);
    };
    eliminate(0.0);
    // Landmarks once for every restart (the first search may have generated them too, but
    // does not hand them out).
    const LandmarkGraph graph =
        findLandmarks(task, core::Deadline(std::max(1e-3, remaining()), options.cancel), 1.0);
    std::size_t next = 0;
    while (!clock.stop() && (limit <= 0 || remaining() > 1e-3)) {
        const double weight = weights[std::min(next, weights.size() - 1)];
        SearchOptions run = options;
        run.anytime = false;
        run.onPlan = {};
        run.costBound = std::min(options.costBound, best.cost);
        run.timeoutSeconds = limit > 0 ? remaining() : 0.0;
        run.ffActionCosts = options.ffActionCosts || !task.unitCost;
        LazySearchConfig config;
        config.weight = weight;
        config.reopen = true;
        config.graph = &graph;
        SearchLimits limits(run);
        SearchStats stats;
        limits.expandedCounter = &stats.expanded;
        LazySearchResult r = lazySearch(space, run, config, limits, stats);
        best.stats.expanded += stats.expanded;
        best.stats.evaluated += stats.evaluated;
        best.stats.generated += stats.generated;
        best.stats.memoryBytes = std::max(best.stats.memoryBytes, limits.peakBytes());
        if (r.status == SearchStatus::Unsolvable) {
            // Exhausted under the bound with sound pruning only: nothing cheaper exists.
            best.provedOptimal = true;
            break;
        }
        if (r.status != SearchStatus::Solved) break; // the limit: keep the best plan
        const std::int64_t cost = costOf(space, r.plan);
        if (cost >= best.cost) break; // cannot happen (the bound prunes it); never worse
        best.plan = std::move(r.plan);
        best.steps = planSteps(task, best.plan);
        best.cost = cost;
        best.stats.engine = weightedEngine(weight);
        best.stats.planLength = best.plan.size();
        best.improvements.push_back({cost, best.plan.size(), clock.elapsed(), weight});
        if (options.onPlan) options.onPlan(best);
        eliminate(weight);
        ++next;
    }
    best.stats.seconds = clock.elapsed();
    return best;
}

} // namespace ts::pddl
