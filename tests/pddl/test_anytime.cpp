// SPDX-License-Identifier: Apache-2.0
// The anytime loop (anytime_search.h) and the weighted, reopening lazy search it restarts:
// plans only get cheaper, every one is valid, the cost bound prunes exactly the plans that are
// not cheaper (with action costs, zero costs included), an exhausted run proves the best plan
// optimal, and a stop after the first plan keeps it.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/cancel.h"
#include "core/rng.h"
#include "pddl/anytime_search.h"
#include "pddl/lazy_search.h"
#include "pddl/search.h"
#include "pddl/search_space.h"
#include "search_test_tasks.h"

namespace ts::pddl {
namespace {

using testing::simulate;
using testing::TaskBuilder;

/// From s0, a direct action to the goal (cost 10) and a chain s0 -> s1 -> s2 -> goal of
/// cost 1 each. FF prices actions at 1 and takes the direct one first.
GroundTask shortcutTask() {
    TaskBuilder b;
    const FactId s0 = b.fact("(s0)"), s1 = b.fact("(s1)"), s2 = b.fact("(s2)"),
                 g = b.fact("(goal)");
    b.action("(direct)", {s0}, {g}, {s0}, 10);
    b.action("(step1)", {s0}, {s1}, {s0}, 1);
    b.action("(step2)", {s1}, {s2}, {s1}, 1);
    b.action("(step3)", {s2}, {g}, {s2}, 1);
    b.init(s0);
    b.goal(g);
    b.costs(true);
    return b.build();
}

std::int64_t costOf(const GroundTask& task, const std::vector<ActionId>& plan) {
    std::int64_t c = 0;
    for (ActionId a : plan)
        c += task.actions[std::size_t(a)].cost;
    return c;
}

TEST(Anytime, ImprovesASuboptimalFirstPlanToTheOptimum) {
    const GroundTask task = shortcutTask();
    SearchOptions first;
    const SearchResult ff = search(task, first);
    ASSERT_EQ(ff.status, SearchStatus::Solved);
    ASSERT_EQ(ff.cost, 10) << "the premise: FF's first plan takes the expensive shortcut";

    SearchOptions o;
    o.anytime = true;
    std::vector<std::int64_t> seen;
    o.onPlan = [&](const SearchResult& r) {
        EXPECT_EQ(simulate(task, r.plan), "");
        EXPECT_EQ(costOf(task, r.plan), r.cost);
        seen.push_back(r.cost);
    };
    const SearchResult r = search(task, o);
    ASSERT_EQ(r.status, SearchStatus::Solved);
    EXPECT_EQ(simulate(task, r.plan), "");
    EXPECT_EQ(r.cost, 3);
    EXPECT_TRUE(r.provedOptimal);
    ASSERT_EQ(seen.size(), 2u);
    EXPECT_EQ(seen.front(), 10);
    EXPECT_EQ(seen.back(), 3);
    ASSERT_EQ(r.improvements.size(), 2u);
    EXPECT_EQ(r.improvements[0].weight, 0.0);
    EXPECT_EQ(r.improvements[1].weight, 5.0);
    EXPECT_EQ(r.steps.size(), 3u);
    EXPECT_EQ(r.steps.front(), "(step1)");
}

// Weighted lazy search with reopening under a bound: it finds a plan exactly when one cheaper
// than the bound exists, and the plan it finds is cheaper than the bound.
TEST(Anytime, BoundPrunesExactlyThePlansThatAreNotCheaper) {
    std::int64_t optimal = 0;
    const GroundTask task = testing::weightedGrid(6, 5, &optimal);
    ASSERT_GT(optimal, 0);
    const SearchSpace space(task);
    for (double weight : {5.0, 1.5, 1.0})
        for (std::int64_t bound : {optimal, optimal + 1, optimal + 5}) {
            SearchOptions o;
            o.costBound = bound;
            o.ffActionCosts = true;
            LazySearchConfig config;
            config.weight = weight;
            config.reopen = true;
            SearchLimits limits(o);
            SearchStats stats;
            const LazySearchResult r = lazySearch(space, o, config, limits, stats);
            if (bound == optimal) {
                EXPECT_EQ(r.status, SearchStatus::Unsolvable) << "w " << weight;
            } else {
                ASSERT_EQ(r.status, SearchStatus::Solved) << "w " << weight << " bound " << bound;
                EXPECT_EQ(simulate(task, r.plan), "");
                EXPECT_LT(costOf(task, r.plan), bound);
            }
        }
}

// Random tasks with action costs from 0 to 4, clauses and conditional effects: without a time
// limit the loop ends in the optimal cost (blind A* as the reference) with the proof; every
// plan reported is valid and cheaper than the one before.
TEST(Anytime, RandomTasksReachTheOptimumThroughCheaperValidPlans) {
    const std::uint64_t seed = 20261217;
    std::printf("[ info ] seed %llu\n", static_cast<unsigned long long>(seed));
    core::Rng rng(seed);
    int solvable = 0, improved = 0;
    for (int round = 0; round < 150; ++round) {
        const GroundTask task =
            testing::randomTask(rng, 8 + int(rng.below(5)), 6 + int(rng.below(10)));
        SearchOptions blind;
        blind.planner = PlannerKind::AStar;
        blind.heuristic = HeuristicKind::Blind;
        const SearchResult reference = search(task, blind);
        SearchOptions o;
        o.anytime = true;
        std::vector<std::int64_t> costs;
        o.onPlan = [&](const SearchResult& r) {
            EXPECT_EQ(simulate(task, r.plan), "") << "round " << round;
            EXPECT_EQ(costOf(task, r.plan), r.cost) << "round " << round;
            if (!costs.empty()) {
                EXPECT_LT(r.cost, costs.back()) << "round " << round;
            }
            costs.push_back(r.cost);
        };
        const SearchResult r = search(task, o);
        ASSERT_EQ(r.status, reference.status) << "round " << round;
        if (r.status != SearchStatus::Solved) continue;
        ++solvable;
        improved += costs.size() > 1;
        EXPECT_EQ(simulate(task, r.plan), "") << "round " << round;
        EXPECT_EQ(r.cost, reference.cost) << "round " << round;
        EXPECT_TRUE(r.provedOptimal) << "round " << round;
        ASSERT_FALSE(costs.empty());
        EXPECT_EQ(costs.back(), r.cost);
    }
    EXPECT_GT(solvable, 20);
    EXPECT_GT(improved, 0);
}

// A stop (here: cancel, from the first plan's report) during the improvement keeps the plan
// found: the result is solved, not cancelled.
TEST(Anytime, AStopAfterTheFirstPlanKeepsIt) {
    const GroundTask task = shortcutTask();
    core::CancelSource cancel;
    SearchOptions o;
    o.anytime = true;
    o.cancel = cancel.token();
    o.onPlan = [&](const SearchResult&) { cancel.cancel(); };
    const SearchResult r = search(task, o);
    ASSERT_EQ(r.status, SearchStatus::Solved);
    EXPECT_EQ(r.cost, 10);
    EXPECT_EQ(simulate(task, r.plan), "");
    EXPECT_FALSE(r.provedOptimal);
    EXPECT_EQ(r.improvements.size(), 1u);
}

// Action elimination: a walk a -> b -> a -> b -> c loses its detour (the first step, and the
// step back that it leaves inapplicable), a plan without redundant steps stays as it is, and
// a stopped deadline leaves the plan untouched.
TEST(Anytime, ActionEliminationRemovesADetour) {
    TaskBuilder b;
    const FactId a = b.fact("(at a)"), bb = b.fact("(at b)"), c = b.fact("(at c)"),
                 seen = b.fact("(seen b)");
    b.action("(go a b)", {a}, {bb, seen}, {a}, 1);
    b.action("(go b a)", {bb}, {a}, {bb}, 1);
    b.action("(go b c)", {bb}, {c}, {bb}, 1);
    const ActionId ab{0}, ba{1}, bc{2};
    b.init(a);
    b.goal(c);
    b.goal(seen);
    const GroundTask task = b.build();
    const SearchSpace space(task);
    std::vector<ActionId> plan{ab, ba, ab, bc};
    ASSERT_EQ(simulate(task, plan), "");
    EXPECT_TRUE(eliminateRedundantActions(space, plan, core::Deadline{}));
    EXPECT_EQ(plan, (std::vector<ActionId>{ab, bc}));
    EXPECT_EQ(simulate(task, plan), "");
    EXPECT_FALSE(eliminateRedundantActions(space, plan, core::Deadline{}));
    EXPECT_EQ(plan, (std::vector<ActionId>{ab, bc}));
    core::CancelSource cancel;
    cancel.cancel();
    std::vector<ActionId> stopped{ab, ba, ab, bc};
    EXPECT_FALSE(eliminateRedundantActions(space, stopped, core::Deadline(0.0, cancel.token())));
    EXPECT_EQ(stopped.size(), 4u);
}

// On random tasks (costs 0 to 4, clauses, conditional effects) every plan action elimination
// returns is valid and never costlier than the plan it started from, which it may shorten
// only by removing steps (a subsequence).
TEST(Anytime, ActionEliminationKeepsRandomPlansValid) {
    const std::uint64_t seed = 424242;
    std::printf("[ info ] seed %llu\n", static_cast<unsigned long long>(seed));
    core::Rng rng(seed);
    int shortened = 0;
    for (int round = 0; round < 150; ++round) {
        const GroundTask task =
            testing::randomTask(rng, 8 + int(rng.below(5)), 6 + int(rng.below(10)));
        SearchOptions o; // FF-style first plans: greedy, often with detours
        const SearchResult r = search(task, o);
        if (r.status != SearchStatus::Solved) continue;
        const SearchSpace space(task);
        std::vector<ActionId> plan = r.plan;
        const bool changed = eliminateRedundantActions(space, plan, core::Deadline{});
        EXPECT_EQ(simulate(task, plan), "") << "round " << round;
        EXPECT_LE(costOf(task, plan), r.cost) << "round " << round;
        EXPECT_EQ(changed, plan.size() < r.plan.size()) << "round " << round;
        // A subsequence of the original plan.
        std::size_t k = 0;
        for (ActionId step : r.plan)
            if (k < plan.size() && plan[k] == step) ++k;
        EXPECT_EQ(k, plan.size()) << "round " << round;
        shortened += changed;
    }
    std::printf("[ info ] %d plans shortened\n", shortened);
}

// Before a first plan there is nothing to keep: the limit is reported as usual.
TEST(Anytime, AStopBeforeTheFirstPlanIsReported) {
    const GroundTask task = testing::gripper(12);
    core::CancelSource cancel;
    cancel.cancel();
    SearchOptions o;
    o.anytime = true;
    o.cancel = cancel.token();
    EXPECT_EQ(search(task, o).status, SearchStatus::Cancelled);
}

} // namespace
} // namespace ts::pddl
