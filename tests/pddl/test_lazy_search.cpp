// SPDX-License-Identifier: Apache-2.0
// LAMA-style lazy search (lazy_search.h), alone (PlannerKind::Lama) and as the FF-style
// fallback: plans validate with the lifted validator on the tests/pddl tasks, the thesis
// library problems and a few shared-suite problems (skipped when absent); small unsolvable
// tasks are proved unsolvable; cancel, cost bound and determinism are honoured.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "ground_search.h"
#include "library_problem.h"
#include "pddl/grounder.h"
#include "pddl/lazy_search.h"
#include "pddl/plan_io.h"
#include "pddl/search.h"
#include "pddl/search_space.h"
#include "pddl/validator.h"
#include "search_test_tasks.h"
#include "test_support.h"

namespace ts::pddl {
namespace {

SearchOptions lamaOptions() {
    SearchOptions o;
    o.planner = PlannerKind::Lama;
    o.timeoutSeconds = 60.0; // a hang guard only
    return o;
}

// FF-style with enforced hill-climbing off: straight to the lazy fallback.
SearchOptions fallbackOptions() {
    SearchOptions o;
    o.planner = PlannerKind::FF;
    o.enforcedHillClimbing = false;
    o.lamaFallback = true;
    o.timeoutSeconds = 60.0;
    return o;
}

void expectValid(const Domain& d, const Problem& p, const GroundTask& t, const SearchResult& r) {
    ASSERT_EQ(r.status, SearchStatus::Solved);
    EXPECT_EQ(testing::simulate(t, r.plan), "");
    std::vector<PlanStep> steps;
    for (const auto& name : r.steps) {
        auto step = parseStep(name);
        ASSERT_TRUE(step.has_value()) << name;
        steps.push_back(*step);
    }
    ValidationReport report = validatePlan(d, p, steps);
    EXPECT_TRUE(report.valid) << report.summary();
    EXPECT_EQ(report.cost, r.cost);
}

TEST(LazySearch, PlansOfTheTestTasksValidate) {
    const std::pair<const char*, const char*> cases[] = {
        {"hanoi-domain.pddl", "hanoi-3.pddl"},
        {"forall-domain.pddl", "forall-problem.pddl"},
        {"exists-domain.pddl", "exists-problem.pddl"},
        {"imply-domain.pddl", "imply-problem.pddl"},
        {"when-domain.pddl", "when-problem.pddl"},
        {"or-domain.pddl", "or-problem.pddl"},
        {"equality-domain.pddl", "equality-problem.pddl"},
        {"negative-domain.pddl", "negative-problem.pddl"},
        {"costs-domain.pddl", "costs-problem.pddl"},
        {"either-domain.pddl", "either-problem.pddl"},
        {"tiago-domain.pddl", "tiago-one-cube.pddl"},
        {"tiago-domain.pddl", "tiago-blocked.pddl"},
        {"trucks-domain.pddl", "trucks-1.pddl"},
    };
    for (const auto& [domain, problem] : cases) {
        SCOPED_TRACE(problem);
        auto l = testing::load(domain, problem);
        for (bool compiled : {false, true}) {
            GroundOptions go;
            go.compileFreeParameters = compiled;
            auto t = ground(l.domain, l.problem, core::Deadline(), go);
            ASSERT_TRUE(t.has_value()) << t.error().format();
            for (const SearchOptions& o : {lamaOptions(), fallbackOptions()}) {
                SearchResult r = search(*t, o);
                expectValid(l.domain, l.problem, *t, r);
                EXPECT_EQ(r.stats.engine, "lazy-lama");
                EXPECT_EQ(r.stats.planLength, r.plan.size());
            }
        }
    }
}

TEST(LazySearch, ThesisLibraryProblemsValidate) {
    auto d = parseDomain(testing::readData("tiago-domain.pddl"), "tiago");
    ASSERT_TRUE(d.has_value());
    for (int cubes : {1, 3, 5}) {
        for (bool hampered : {false, true}) {
            SCOPED_TRACE(std::to_string(cubes) + (hampered ? " hampered" : ""));
            auto p = parseProblem(testing::libraryProblem(cubes, 2, hampered), "library", *d);
            ASSERT_TRUE(p.has_value()) << p.error().format();
            GroundOptions go;
            go.compileFreeParameters = true;
            auto t = ground(*d, *p, core::Deadline(), go);
            ASSERT_TRUE(t.has_value());
            expectValid(*d, *p, *t, search(*t, lamaOptions()));
        }
    }
}

TEST(LazySearch, HandBuiltTasks) {
    for (const GroundTask& t :
         {testing::gripper(4), testing::hanoi(4), testing::weightedGrid(9, 7)}) {
        for (const SearchOptions& o : {lamaOptions(), fallbackOptions()}) {
            SearchResult r = search(t, o);
            ASSERT_EQ(r.status, SearchStatus::Solved);
            std::int64_t cost = 0;
            EXPECT_EQ(testing::simulate(t, r.plan, &cost), "");
            EXPECT_EQ(cost, r.cost);
            EXPECT_GT(r.stats.expanded, 0u);
            EXPECT_GE(r.stats.evaluated, r.stats.expanded);
        }
    }
}

TEST(LazySearch, WithoutLandmarksOrPreferredOperators) {
    GroundTask t = testing::gripper(6);
    SearchSpace space(t);
    for (int variant = 0; variant < 4; ++variant) {
        LazySearchConfig config;
        config.landmarks = variant != 1;
        config.ffPreferred = variant != 2;
        config.landmarkPreferred = variant != 3;
        SearchOptions o = lamaOptions();
        SearchLimits limits(o);
        SearchStats stats;
        LazySearchResult r = lazySearch(space, o, config, limits, stats);
        ASSERT_EQ(r.status, SearchStatus::Solved) << variant;
        EXPECT_EQ(testing::simulate(t, r.plan), "");
        EXPECT_EQ(stats.engine, variant == 1 ? "lazy-ff" : "lazy-lama");
    }
}

TEST(LazySearch, GoalTrueInitiallyGivesEmptyPlan) {
    testing::TaskBuilder b;
    FactId p = b.fact("(p)");
    b.action("(noop)", {p}, {p}, {});
    b.init(p);
    b.goal(p);
    SearchResult r = search(b.build(), lamaOptions());
    ASSERT_EQ(r.status, SearchStatus::Solved);
    EXPECT_TRUE(r.plan.empty());
}

TEST(LazySearch, ProvesUnsolvableTasksUnsolvable) {
    // Relaxed-solvable, 2^6 * 4 states: the search must exhaust them.
    GroundTask toggles = testing::exclusiveToggles(6);
    ASSERT_FALSE(testing::uniformCost(toggles).solved);
    for (const SearchOptions& o : {lamaOptions(), fallbackOptions()}) {
        SearchResult r = search(toggles, o);
        EXPECT_EQ(r.status, SearchStatus::Unsolvable);
        EXPECT_GT(r.stats.expanded, 64u);
    }
    // Relaxed-unreachable goal: rejected by the landmark generation at once.
    testing::TaskBuilder b;
    FactId p = b.fact("(p)"), q = b.fact("(q)"), r0 = b.fact("(r)");
    b.action("(make-q)", {p}, {q}, {});
    b.init(p);
    b.goal(r0);
    SearchResult r = search(b.build(), lamaOptions());
    EXPECT_EQ(r.status, SearchStatus::Unsolvable);
}

TEST(LazySearch, RandomTasksAgreeWithUniformCostSearch) {
    const std::uint64_t seed = 77;
    std::printf("[ info ] seed %llu\n", static_cast<unsigned long long>(seed));
    core::Rng rng(seed);
    int solved = 0;
    for (int round = 0; round < 200; ++round) {
        SCOPED_TRACE("round " + std::to_string(round));
        GroundTask t = testing::randomTask(rng, 10, 16);
        testing::UcsResult ucs = testing::uniformCost(t);
        SearchResult r = search(t, lamaOptions());
        ASSERT_EQ(r.status, ucs.solved ? SearchStatus::Solved : SearchStatus::Unsolvable);
        if (!ucs.solved) continue;
        ++solved;
        std::int64_t cost = 0;
        EXPECT_EQ(testing::simulate(t, r.plan, &cost), "");
        EXPECT_GE(cost, ucs.cost);
    }
    EXPECT_GT(solved, 30);
}

TEST(LazySearch, CostBoundPrunes) {
    GroundTask t = testing::gripper(4);
    SearchOptions o = lamaOptions();
    o.costBound = 11; // the optimum is 11: nothing strictly cheaper exists
    EXPECT_EQ(search(t, o).status, SearchStatus::Unsolvable);
    o.costBound = 40;
    SearchResult r = search(t, o);
    ASSERT_EQ(r.status, SearchStatus::Solved);
    EXPECT_LT(r.cost, 40);
}

TEST(LazySearch, StatePrunedByTheBoundIsTakenUpWhenReachedMoreCheaply) {
    // The heuristics lead through (jump) first, which reaches (t) at cost 10, beyond the
    // bound; the detour through (u) reaches it at cost 2 and the goal at 3.
    testing::TaskBuilder b;
    FactId s = b.fact("(s)"), t = b.fact("(t)"), u = b.fact("(u)"), done = b.fact("(done)");
    b.action("(jump)", {s}, {t}, {s}, 10);
    b.action("(step)", {s}, {u}, {s}, 1);
    b.action("(step2)", {u}, {t}, {u}, 1);
    b.action("(finish)", {t}, {done}, {}, 1);
    b.init(s);
    b.goal(done);
    b.costs(true);
    GroundTask task = b.build();
    SearchOptions o = lamaOptions();
    o.costBound = 5;
    SearchResult r = search(task, o);
    ASSERT_EQ(r.status, SearchStatus::Solved);
    EXPECT_EQ(r.cost, 3);
    EXPECT_EQ(testing::simulate(task, r.plan), "");
}

TEST(LazySearch, CancelFromAnotherThread) {
    GroundTask t = testing::bigCounter(22);
    SearchOptions o = lamaOptions();
    core::CancelSource source;
    o.cancel = source.token();
    std::thread canceller([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        source.cancel();
    });
    const auto start = std::chrono::steady_clock::now();
    SearchResult r = search(t, o);
    canceller.join();
    EXPECT_EQ(r.status, SearchStatus::Cancelled);
    std::printf("[ info ] returned %.3f s after start (cancel at 0.05 s)\n",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

TEST(LazySearch, TimeoutAndMemoryLimitStopTheSearch) {
    GroundTask t = testing::bigCounter(22);
    SearchOptions o = lamaOptions();
    o.timeoutSeconds = 0.05;
    EXPECT_EQ(search(t, o).status, SearchStatus::Timeout);
    o.timeoutSeconds = 60.0;
    o.memoryLimitMB = 2;
    EXPECT_EQ(search(t, o).status, SearchStatus::MemoryLimit);
}

TEST(LazySearch, IsDeterministic) {
    GroundTask t = testing::hanoi(5);
    SearchResult a = search(t, lamaOptions()), b = search(t, lamaOptions());
    ASSERT_EQ(a.status, SearchStatus::Solved);
    EXPECT_EQ(a.plan, b.plan);
    EXPECT_EQ(a.stats.expanded, b.stats.expanded);
}

// A few shared-suite problems that FF-style without landmarks found hard; skipped when the
// suite is absent. Plans must validate; the generous limit is a hang guard.
TEST(LazySearch, SharedSuiteProblemsValidate) {
    namespace fs = std::filesystem;
    const fs::path root(testing::benchmarksDir());
    if (!fs::exists(root)) GTEST_SKIP() << root << " not present";
    const std::pair<const char*, const char*> cases[] = {
        {"childsnack-sat14-strips", "child-snack_pfile05-2.pddl"},
        {"visitall-sat11-strips", "problem12.pddl"},
        {"pathways", "p05.pddl"},
        {"miconic-simpleadl", "s9-4.pddl"},
    };
    for (const auto& [dir, file] : cases) {
        SCOPED_TRACE(file);
        fs::path domainPath = root / dir / "domain.pddl";
        if (!fs::exists(domainPath)) domainPath = root / dir / (std::string("domain_") + file);
        auto d = parseDomainFile(domainPath.string());
        ASSERT_TRUE(d.has_value()) << d.error().format();
        auto p = parseProblemFile((root / dir / file).string(), *d);
        ASSERT_TRUE(p.has_value()) << p.error().format();
        GroundOptions go;
        go.compileFreeParameters = true;
        auto t = ground(*d, *p, core::Deadline(120.0), go);
        ASSERT_TRUE(t.has_value()) << t.error().format();
        SearchOptions o = lamaOptions();
        o.timeoutSeconds = 120.0;
        SearchResult r = search(*t, o);
        std::printf("[ info ] %s/%s: %s, %zu steps, %llu expanded, %.2f s\n", dir, file,
                    toString(r.status), r.plan.size(),
                    static_cast<unsigned long long>(r.stats.expanded), r.stats.seconds);
        expectValid(*d, *p, *t, r);
    }
}

} // namespace
} // namespace ts::pddl
