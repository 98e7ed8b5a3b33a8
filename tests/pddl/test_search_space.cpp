// SPDX-License-Identifier: Apache-2.0
// The search's building blocks against brute force: the successor generator returns exactly
// the applicable actions and progression matches the semantics of task.h on states reached by
// random walks (small tasks of tests/pddl/data, generated thesis problems, and a few problems
// of the shared suite when present); the state registry keeps ids dense and unique; LM-cut is
// admissible on every state it sees; A* finds the known optimal costs of small suite problems.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "ground_search.h"
#include "library_problem.h"
#include "pddl/grounder.h"
#include "pddl/heuristics.h"
#include "pddl/parser.h"
#include "pddl/search.h"
#include "pddl/search_space.h"
#include "pddl/state_registry.h"
#include "search_test_tasks.h"
#include "test_support.h"

namespace ts::pddl {
namespace {

namespace fs = std::filesystem;

std::vector<std::uint64_t> pack(const testing::State& s) {
    std::vector<FactId> facts;
    for (std::size_t f = 0; f < s.size(); ++f)
        if (s[f]) facts.push_back(FactId(f));
    return packState(facts, s.size());
}

testing::State unpack(const std::uint64_t* s, std::size_t facts) {
    testing::State out(facts, 0);
    for (std::size_t f = 0; f < facts; ++f)
        out[f] = SearchSpace::test(s, FactId(f)) ? 1 : 0;
    return out;
}

std::optional<GroundTask> groundPair(const std::string& domainPath, const std::string& problemPath,
                                     bool compile) {
    auto d = parseDomainFile(domainPath);
    if (!d) return std::nullopt;
    auto p = parseProblemFile(problemPath, *d);
    if (!p) return std::nullopt;
    GroundOptions go;
    go.compileFreeParameters = compile;
    auto t = ground(*d, *p, core::Deadline(60.0), go);
    if (!t) return std::nullopt;
    return std::move(*t);
}

std::optional<GroundTask> groundText(const std::string& domainPath, const std::string& problem) {
    auto d = parseDomainFile(domainPath);
    if (!d) return std::nullopt;
    auto p = parseProblem(problem, "generated", *d);
    if (!p) return std::nullopt;
    auto t = ground(*d, *p, core::Deadline(60.0), GroundOptions{true});
    if (!t) return std::nullopt;
    return std::move(*t);
}

struct NamedTask {
    std::string name;
    GroundTask task;
};

std::vector<NamedTask> tasksToCheck() {
    std::vector<NamedTask> out;
    const std::pair<const char*, const char*> data[] = {
        {"tiago-domain.pddl", "tiago-one-cube.pddl"},
        {"tiago-domain.pddl", "tiago-blocked.pddl"},
        {"trucks-domain.pddl", "trucks-1.pddl"},
        {"when-domain.pddl", "when-problem.pddl"},
        {"or-domain.pddl", "or-problem.pddl"},
        {"imply-domain.pddl", "imply-problem.pddl"},
        {"forall-domain.pddl", "forall-problem.pddl"},
        {"hanoi-domain.pddl", "hanoi-3.pddl"},
        {"costs-domain.pddl", "costs-problem.pddl"},
        {"exists-domain.pddl", "exists-problem.pddl"},
    };
    for (const auto& [d, p] : data)
        for (bool compile : {false, true})
            if (auto t = groundPair(testing::dataPath(d), testing::dataPath(p), compile))
                out.push_back({std::string(p) + (compile ? " (compiled)" : ""), std::move(*t)});
    if (auto t =
            groundText(testing::dataPath("tiago-domain.pddl"), testing::libraryProblem(4, 2, true)))
        out.push_back({"library-4 hampered", std::move(*t)});
    const fs::path root(testing::benchmarksDir());
    const std::pair<const char*, const char*> suite[] = {
        {"driverlog", "p07.pddl"},
        {"storage", "p14.pddl"},
        {"freecell", "p01.pddl"},
        {"miconic-simpleadl", "s9-4.pddl"},
        {"elevators-sat08-strips", "p01.pddl"},
        {"pipesworld-notankage", "p08-net1-b12-g7.pddl"},
        {"caldera-sat18-adl", "p01.pddl"},
        {"tiago-thesis", "library-n11-k11.pddl"},
    };
    if (fs::exists(root))
        for (const auto& [dir, p] : suite) {
            fs::path domain = root / dir / "domain.pddl";
            if (auto t = groundPair(domain.string(), (root / dir / p).string(), true))
                out.push_back({std::string(dir) + "/" + p, std::move(*t)});
        }
    return out;
}

// Applicable actions and successors against brute force on the states of random walks.
TEST(SearchSpace, SuccessorGeneratorMatchesBruteForce) {
    const std::uint64_t seed = 424242;
    std::printf("[ info ] seed %llu\n", static_cast<unsigned long long>(seed));
    core::Rng rng(seed);
    auto tasks = tasksToCheck();
    ASSERT_GE(tasks.size(), 10u);
    std::size_t checkedStates = 0;
    for (const auto& [name, task] : tasks) {
        SCOPED_TRACE(name);
        SearchSpace space(task);
        std::vector<ActionId> got;
        std::vector<std::uint64_t> next(space.words());
        for (int walk = 0; walk < 6; ++walk) {
            testing::State s = testing::initialState(task);
            for (int step = 0; step < 40; ++step) {
                const auto packed = pack(s);
                space.applicable(packed.data(), got);
                std::vector<ActionId> want;
                for (std::size_t a = 0; a < task.actions.size(); ++a)
                    if (testing::applicable(task.actions[a], s)) want.push_back(ActionId(a));
                // The order is fixed by the task: by precondition list, then by id.
                ASSERT_TRUE(std::is_sorted(got.begin(), got.end(), [&](ActionId x, ActionId y) {
                    const auto& px = task.actions[std::size_t(x)].pre;
                    const auto& py = task.actions[std::size_t(y)].pre;
                    return px != py ? px < py : x < y;
                }));
                std::vector<ActionId> sorted = got;
                std::sort(sorted.begin(), sorted.end());
                ASSERT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
                ASSERT_EQ(sorted, want) << "walk " << walk << " step " << step;
                for (ActionId a : want)
                    ASSERT_TRUE(space.isApplicable(packed.data(), a));
                EXPECT_EQ(space.isGoal(packed.data()), testing::isGoal(task, s));
                ++checkedStates;
                if (want.empty()) break;
                const ActionId a = want[rng.below(want.size())];
                space.apply(packed.data(), a, next.data());
                testing::State expected = testing::apply(task.actions[std::size_t(a)], s);
                ASSERT_EQ(unpack(next.data(), task.facts.size()), expected)
                    << task.actions[std::size_t(a)].name;
                s = std::move(expected);
            }
        }
    }
    std::printf("[ info ] %zu tasks, %zu states checked\n", tasks.size(), checkedStates);
}

// Ids are dense in insertion order, equal states share an id, and states survive growth.
TEST(StateRegistry, IdsAreDenseAndUniqueAcrossGrowth) {
    const std::uint64_t seed = 99;
    std::printf("[ info ] seed %llu\n", static_cast<unsigned long long>(seed));
    core::Rng rng(seed);
    for (std::size_t words : {std::size_t(1), std::size_t(3)}) {
        StateRegistry reg(words);
        std::map<std::vector<std::uint64_t>, StateId> seen;
        std::vector<std::vector<std::uint64_t>> byId;
        for (int i = 0; i < 60000; ++i) {
            std::vector<std::uint64_t> s(words);
            for (auto& w : s)
                w = rng.below(5000); // many repeats
            auto [id, fresh] = reg.insert(s.data());
            auto it = seen.find(s);
            if (it == seen.end()) {
                ASSERT_TRUE(fresh);
                ASSERT_EQ(id, StateId(byId.size()));
                seen.emplace(s, id);
                byId.push_back(s);
            } else {
                ASSERT_FALSE(fresh);
                ASSERT_EQ(id, it->second);
            }
        }
        ASSERT_EQ(reg.size(), byId.size());
        for (std::size_t id = 0; id < byId.size(); ++id)
            ASSERT_TRUE(std::equal(byId[id].begin(), byId[id].end(), reg.state(StateId(id))));
        reg.clear();
        EXPECT_EQ(reg.size(), 0u);
        auto [id, fresh] = reg.insert(byId.back().data());
        EXPECT_TRUE(fresh);
        EXPECT_EQ(id, 0u);
    }
    ChunkedArray<std::int64_t, 4> array;
    for (std::int64_t i = 0; i < 1000; ++i)
        array.push_back(i * 3);
    const std::int64_t* first = &array[0];
    for (std::int64_t i = 1000; i < 5000; ++i)
        array.push_back(i * 3);
    EXPECT_EQ(first, &array[0]); // never moved
    for (std::size_t i = 0; i < array.size(); ++i)
        ASSERT_EQ(array[i], std::int64_t(i) * 3);
}

GroundTask withInit(const GroundTask& task, const testing::State& s) {
    GroundTask t = task;
    t.init.clear();
    for (std::size_t f = 0; f < s.size(); ++f)
        if (s[f]) t.init.push_back(FactId(f));
    return t;
}

// LM-cut never exceeds the optimal cost (blind A*) from states along random walks, dominates
// h_max without conditional effects, agrees with h_max on dead ends and is 0 on goal states.
TEST(Heuristics, LmCutIsAdmissibleOnReachedStates) {
    const std::uint64_t seed = 31337;
    std::printf("[ info ] seed %llu\n", static_cast<unsigned long long>(seed));
    core::Rng rng(seed);
    int checked = 0, positive = 0;
    for (int round = 0; round < 120; ++round) {
        GroundTask task = testing::randomTask(rng, 8 + int(rng.below(6)), 6 + int(rng.below(12)));
        if (round % 3 == 0) {
            task.unitCost = false;
            for (auto& a : task.actions)
                a.cost = std::int64_t(rng.below(4)); // zero costs included
        }
        LmCut lm(task);
        RelaxedExploration rx(task, CostType::Actual);
        const bool effects = std::any_of(task.actions.begin(), task.actions.end(),
                                         [](const auto& a) { return !a.effects.empty(); });
        testing::State s = testing::initialState(task);
        for (int step = 0; step < 6; ++step) {
            const auto packed = pack(s);
            const std::int64_t h = lm.evaluate(packed.data());
            const std::int64_t hmax = rx.hMax(packed.data());
            EXPECT_EQ(h >= kInfiniteCost, hmax >= kInfiniteCost) << "round " << round;
            SearchOptions o;
            o.planner = PlannerKind::AStar;
            o.heuristic = HeuristicKind::Blind;
            SearchResult opt = search(withInit(task, s), o);
            if (opt.status == SearchStatus::Solved) {
                ++checked;
                if (h > 0) ++positive;
                ASSERT_LE(h, opt.cost) << "round " << round << " step " << step;
                if (opt.cost == 0) {
                    EXPECT_EQ(h, 0);
                }
                if (!effects) {
                    EXPECT_LE(hmax, h) << "round " << round;
                }
            }
            std::vector<ActionId> app;
            for (std::size_t a = 0; a < task.actions.size(); ++a)
                if (testing::applicable(task.actions[a], s)) app.push_back(ActionId(a));
            if (app.empty()) break;
            s = testing::apply(task.actions[std::size_t(app[rng.below(app.size())])], s);
        }
    }
    EXPECT_GT(checked, 100);
    EXPECT_GT(positive, 50);
}

// Optimal plan lengths of small suite problems (unit costs), as Fast Downward's astar(lmcut())
// reports them in REFERENCE.md; blind A* and h_max agree where they are quick.
TEST(Search, AStarFindsKnownOptimalCostsOnSuiteProblems) {
    const fs::path root(testing::benchmarksDir());
    if (!fs::exists(root)) GTEST_SKIP() << root << " not present";
    struct Known {
        const char* dir;
        const char* problem;
        std::int64_t cost;
        bool blindToo;
    };
    const Known known[] = {
        {"driverlog", "p01.pddl", 7, true},   {"miconic", "s5-2.pddl", 15, false},
        {"zenotravel", "p04.pddl", 8, false}, {"storage", "p05.pddl", 8, true},
        {"movie", "prob01.pddl", 7, true},    {"tpp", "p01.pddl", 5, true},
    };
    for (const auto& k : known) {
        SCOPED_TRACE(std::string(k.dir) + "/" + k.problem);
        auto t = groundPair((root / k.dir / "domain.pddl").string(),
                            (root / k.dir / k.problem).string(), true);
        ASSERT_TRUE(t.has_value());
        SearchOptions o;
        o.planner = PlannerKind::AStar;
        o.timeoutSeconds = 120;
        SearchResult r = search(*t, o);
        ASSERT_EQ(r.status, SearchStatus::Solved);
        EXPECT_TRUE(r.provedOptimal);
        EXPECT_EQ(r.cost, k.cost);
        EXPECT_EQ(testing::simulate(*t, r.plan), "");
        if (!k.blindToo) continue;
        for (HeuristicKind hk : {HeuristicKind::Blind, HeuristicKind::HMax}) {
            o.heuristic = hk;
            SearchResult b = search(*t, o);
            ASSERT_EQ(b.status, SearchStatus::Solved) << toString(hk);
            EXPECT_EQ(b.cost, k.cost) << toString(hk);
        }
    }
}

} // namespace
} // namespace ts::pddl
