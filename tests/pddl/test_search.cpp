// SPDX-License-Identifier: Apache-2.0
// The planner contract test: every planner configuration solves trivial and small tasks
// with valid plans, proves small unsolvable tasks unsolvable, honours timeout, cancel and
// memory limits; A* plans are optimal (cross-checked against Dijkstra and each other).

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "pddl/search.h"
#include "search_test_tasks.h"

namespace ts::pddl {
namespace {

using testing::simulate;

struct Config {
    const char* name;
    PlannerKind planner;
    HeuristicKind heuristic;
    bool optimal;
    bool ehc;
};

const Config kConfigs[] = {
    {"ff", PlannerKind::FF, HeuristicKind::LmCut, false, true},
    {"gbfs", PlannerKind::FF, HeuristicKind::LmCut, false, false},
    {"astar-lmcut", PlannerKind::AStar, HeuristicKind::LmCut, true, true},
    {"astar-hmax", PlannerKind::AStar, HeuristicKind::HMax, true, true},
    {"astar-blind", PlannerKind::AStar, HeuristicKind::Blind, true, true},
    {"auto", PlannerKind::Auto, HeuristicKind::LmCut, false, true},
    {"auto-optimal", PlannerKind::Auto, HeuristicKind::LmCut, true, true},
};

SearchOptions optionsFor(const Config& c) {
    SearchOptions o;
    o.planner = c.planner;
    o.heuristic = c.heuristic;
    o.optimal = c.optimal;
    o.enforcedHillClimbing = c.ehc;
    o.timeoutSeconds = 30.0; // a hang guard only
    return o;
}

class PlannerContract : public ::testing::TestWithParam<Config> {};

TEST_P(PlannerContract, SolvesTrivialTask) {
    testing::TaskBuilder b;
    FactId p = b.fact("(p)"), q = b.fact("(q)");
    b.action("(make-q)", {p}, {q}, {});
    b.init(p);
    b.goal(q);
    GroundTask task = b.build();
    SearchResult r = search(task, optionsFor(GetParam()));
    ASSERT_EQ(r.status, SearchStatus::Solved);
    EXPECT_EQ(simulate(task, r.plan), "");
    EXPECT_EQ(r.plan.size(), 1u);
    EXPECT_EQ(r.cost, 1);
    EXPECT_EQ(r.stats.planLength, 1u);
}

TEST_P(PlannerContract, GoalTrueInitiallyGivesEmptyPlan) {
    testing::TaskBuilder b;
    FactId p = b.fact("(p)");
    b.action("(noop)", {p}, {p}, {});
    b.init(p);
    b.goal(p);
    GroundTask task = b.build();
    SearchResult r = search(task, optionsFor(GetParam()));
    ASSERT_EQ(r.status, SearchStatus::Solved);
    EXPECT_TRUE(r.plan.empty());
}

TEST_P(PlannerContract, SolvesGripper) {
    GroundTask task = testing::gripper(4);
    SearchResult r = search(task, optionsFor(GetParam()));
    ASSERT_EQ(r.status, SearchStatus::Solved);
    std::int64_t cost = 0;
    EXPECT_EQ(simulate(task, r.plan, &cost), "");
    EXPECT_EQ(cost, r.cost);
    if (GetParam().optimal) {
        EXPECT_EQ(r.cost, 11);
        EXPECT_TRUE(r.provedOptimal);
    }
}

TEST_P(PlannerContract, SolvesHanoi) {
    GroundTask task = testing::hanoi(3);
    SearchResult r = search(task, optionsFor(GetParam()));
    ASSERT_EQ(r.status, SearchStatus::Solved);
    EXPECT_EQ(simulate(task, r.plan), "");
    if (GetParam().optimal) {
        EXPECT_EQ(r.cost, 7);
    }
}

TEST_P(PlannerContract, HonoursActionCostsOnGrid) {
    std::int64_t optimal = 0;
    GroundTask task = testing::weightedGrid(7, 6, &optimal);
    SearchResult r = search(task, optionsFor(GetParam()));
    ASSERT_EQ(r.status, SearchStatus::Solved);
    std::int64_t cost = 0;
    EXPECT_EQ(simulate(task, r.plan, &cost), "");
    EXPECT_EQ(cost, r.cost);
    if (GetParam().optimal) {
        EXPECT_EQ(r.cost, optimal);
    } else {
        EXPECT_GE(r.cost, optimal);
    }
}

TEST_P(PlannerContract, ProvesRelaxedUnreachableGoalUnsolvable) {
    testing::TaskBuilder b;
    FactId p = b.fact("(p)"), q = b.fact("(q)"), r0 = b.fact("(r)");
    b.action("(make-q)", {p}, {q}, {});
    b.action("(make-r)", {r0}, {q}, {});
    b.init(p);
    b.goal(r0);
    GroundTask task = b.build();
    SearchResult r = search(task, optionsFor(GetParam()));
    EXPECT_EQ(r.status, SearchStatus::Unsolvable);
    EXPECT_TRUE(r.plan.empty());
}

TEST_P(PlannerContract, ProvesRelaxedSolvableTaskUnsolvable) {
    GroundTask task = testing::exclusiveToggles(3);
    SearchResult r = search(task, optionsFor(GetParam()));
    EXPECT_EQ(r.status, SearchStatus::Unsolvable);
}

TEST_P(PlannerContract, ConditionalEffectsAndClauses) {
    // A briefcase: moving it carries what is inside (conditional effects: the only way a
    // thing gets to work); leaving the house needs the door open or the window open (a
    // clause); the goal wants the keys or the phone at work (a goal clause) and the wallet
    // at work. A search that ignored the effects' conditions would find "open-window, go"
    // (cost 5, rejected by simulate); one that ignored the effects finds nothing.
    testing::TaskBuilder b;
    FactId home = b.fact("(case-at home)"), work = b.fact("(case-at work)");
    FactId door = b.fact("(open door)"), window = b.fact("(open window)");
    const char* things[] = {"wallet", "keys", "phone"};
    std::vector<FactId> in, atHome, atWork;
    for (const char* t : things) {
        in.push_back(b.fact(std::string("(in ") + t + ")"));
        atHome.push_back(b.fact(std::string("(at ") + t + " home)"));
        atWork.push_back(b.fact(std::string("(at ") + t + " work)"));
    }
    for (std::size_t i = 0; i < 3; ++i) {
        b.action(std::string("(put-in ") + things[i] + ")", {atHome[i], home}, {in[i]}, {});
        b.action(std::string("(take-out ") + things[i] + ")", {in[i]}, {}, {in[i]});
    }
    GroundAction& go = b.action("(go-to-work)", {home}, {work}, {home}, 3);
    go.clauses.push_back({door, window});
    for (std::size_t i = 0; i < 3; ++i)
        go.effects.push_back({{in[i]}, {atWork[i]}, {atHome[i]}});
    b.action("(open-window)", {}, {window}, {}, 2);
    b.init(home);
    for (FactId f : atHome)
        b.init(f);
    b.goal(atWork[0]);
    b.goalClause({atWork[1], atWork[2]});
    b.costs(true);
    GroundTask task = b.build();
    SearchResult r = search(task, optionsFor(GetParam()));
    ASSERT_EQ(r.status, SearchStatus::Solved);
    std::int64_t cost = 0;
    EXPECT_EQ(simulate(task, r.plan, &cost), "") << toString(GetParam().planner);
    EXPECT_GE(cost, 1 + 1 + 2 + 3);
    // put-in wallet, put-in keys (or phone), open-window, go.
    if (GetParam().optimal) {
        EXPECT_EQ(r.cost, 1 + 1 + 2 + 3);
    }
}

TEST_P(PlannerContract, TimeoutStopsTheSearch) {
    GroundTask task = testing::bigCounter(40);
    SearchOptions o = optionsFor(GetParam());
    o.timeoutSeconds = 0.05;
    auto start = std::chrono::steady_clock::now();
    SearchResult r = search(task, o);
    double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.status, SearchStatus::Timeout);
    EXPECT_LT(seconds, 5.0); // hang guard, not a speed assertion
}

TEST_P(PlannerContract, CancelFromAnotherThread) {
    GroundTask task = testing::bigCounter(40);
    SearchOptions o = optionsFor(GetParam());
    o.timeoutSeconds = 60.0;
    core::CancelSource source;
    o.cancel = source.token();
    std::thread canceller([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        source.cancel();
    });
    auto start = std::chrono::steady_clock::now();
    SearchResult r = search(task, o);
    double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    canceller.join();
    EXPECT_EQ(r.status, SearchStatus::Cancelled);
    std::printf("[ info ] %s returned %.3f s after start (cancel at 0.05 s)\n", GetParam().name,
                seconds);
    EXPECT_LT(seconds, 5.0); // hang guard
}

TEST_P(PlannerContract, MemoryLimitStopsTheSearch) {
    GroundTask task = testing::bigCounter(40);
    SearchOptions o = optionsFor(GetParam());
    o.memoryLimitMB = 2;
    o.timeoutSeconds = 60.0;
    SearchResult r = search(task, o);
    EXPECT_EQ(r.status, SearchStatus::MemoryLimit);
    EXPECT_GT(r.stats.memoryBytes, 2u * 1024 * 1024);
}

TEST_P(PlannerContract, IsDeterministic) {
    GroundTask task = testing::gripper(6);
    SearchResult a = search(task, optionsFor(GetParam()));
    SearchResult b = search(task, optionsFor(GetParam()));
    ASSERT_EQ(a.status, SearchStatus::Solved);
    EXPECT_EQ(a.plan, b.plan);
    EXPECT_EQ(a.stats.expanded, b.stats.expanded);
}

INSTANTIATE_TEST_SUITE_P(AllPlanners, PlannerContract, ::testing::ValuesIn(kConfigs),
                         [](const auto& param) {
                             std::string n = param.param.name;
                             std::replace(n.begin(), n.end(), '-', '_');
                             return n;
                         });

TEST(Search, StatisticsAreFilled) {
    GroundTask task = testing::gripper(4);
    task.stats.seconds = 0.25;
    SearchOptions o;
    SearchResult r = search(task, o);
    ASSERT_EQ(r.status, SearchStatus::Solved);
    EXPECT_GT(r.stats.evaluated, 0u);
    EXPECT_GT(r.stats.expanded, 0u);
    EXPECT_GT(r.stats.generated, 0u);
    EXPECT_EQ(r.stats.groundingSeconds, 0.25);
    EXPECT_FALSE(r.stats.engine.empty());
}

TEST(Search, CostBoundPrunesPlansThatAreNotCheaper) {
    GroundTask task = testing::gripper(2); // optimal 5
    SearchOptions o;
    o.planner = PlannerKind::AStar;
    o.costBound = 5;
    EXPECT_EQ(search(task, o).status, SearchStatus::Unsolvable);
    o.costBound = 6;
    SearchResult r = search(task, o);
    ASSERT_EQ(r.status, SearchStatus::Solved);
    EXPECT_EQ(r.cost, 5);
}

TEST(Search, AutoOptimalProvesTheFFPlanOrImprovesIt) {
    std::int64_t optimal = 0;
    GroundTask task = testing::weightedGrid(9, 8, &optimal);
    SearchOptions o;
    o.planner = PlannerKind::Auto;
    o.optimal = true;
    SearchResult r = search(task, o);
    ASSERT_EQ(r.status, SearchStatus::Solved);
    EXPECT_TRUE(r.provedOptimal);
    EXPECT_EQ(r.cost, optimal);
    EXPECT_EQ(simulate(task, r.plan), "");
}

TEST(Search, ProgressIsReported) {
    GroundTask task = testing::bigCounter(40);
    SearchOptions o;
    o.planner = PlannerKind::AStar;
    o.heuristic = HeuristicKind::Blind;
    o.timeoutSeconds = 0.35;
    int calls = 0;
    o.progress = [&](const core::Progress& p) {
        ++calls;
        EXPECT_EQ(p.phase, "search");
    };
    EXPECT_EQ(search(task, o).status, SearchStatus::Timeout);
    EXPECT_GE(calls, 1);
}

// Random tasks: every A* heuristic agrees on the optimal cost and with blind search; FF
// plans validate and FF agrees with A* on solvability.
TEST(Search, RandomTasksCrossCheck) {
    const std::uint64_t seed = 20261212;
    std::printf("[ info ] seed %llu\n", static_cast<unsigned long long>(seed));
    core::Rng rng(seed);
    int solvable = 0;
    for (int round = 0; round < 150; ++round) {
        GroundTask task = testing::randomTask(rng, 8 + int(rng.below(5)), 6 + int(rng.below(10)));
        SearchOptions o;
        o.planner = PlannerKind::AStar;
        o.heuristic = HeuristicKind::Blind;
        SearchResult blind = search(task, o);
        o.heuristic = HeuristicKind::HMax;
        SearchResult hmax = search(task, o);
        o.heuristic = HeuristicKind::LmCut;
        SearchResult lmcut = search(task, o);
        SearchOptions f;
        SearchResult ff = search(task, f);
        ASSERT_EQ(blind.status, hmax.status) << "round " << round;
        ASSERT_EQ(blind.status, lmcut.status) << "round " << round;
        ASSERT_EQ(blind.status, ff.status) << "round " << round;
        if (blind.status != SearchStatus::Solved) continue;
        ++solvable;
        EXPECT_EQ(simulate(task, blind.plan), "") << "round " << round;
        EXPECT_EQ(simulate(task, lmcut.plan), "") << "round " << round;
        EXPECT_EQ(simulate(task, ff.plan), "") << "round " << round;
        EXPECT_EQ(blind.cost, hmax.cost) << "round " << round;
        EXPECT_EQ(blind.cost, lmcut.cost) << "round " << round;
        EXPECT_GE(ff.cost, blind.cost) << "round " << round;
    }
    EXPECT_GT(solvable, 20);
}

} // namespace
} // namespace ts::pddl
