// SPDX-License-Identifier: Apache-2.0
// Landmarks (landmarks.h): every landmark found is a true landmark (removing all its achievers
// makes the task unsolvable, checked by exhaustive blind search), orderings hold along real
// plans, and the landmark-count heuristic is 0 exactly at goal states.

#include <gtest/gtest.h>

#include <cstdio>
#include <deque>
#include <map>

#include "core/rng.h"
#include "ground_search.h"
#include "pddl/heuristics.h"
#include "pddl/landmarks.h"
#include "search_test_tasks.h"

namespace ts::pddl {
namespace {

bool initiallyTrue(const GroundTask& t, const Landmark& l) {
    return std::any_of(l.facts.begin(), l.facts.end(), [&](FactId f) {
        return std::binary_search(t.init.begin(), t.init.end(), f);
    });
}

// The task without every action that has an effect adding one of `facts`.
GroundTask withoutAchievers(const GroundTask& t, const std::vector<FactId>& facts) {
    GroundTask out = t;
    auto adds = [&](const std::vector<FactId>& v) {
        return std::any_of(v.begin(), v.end(), [&](FactId f) {
            return std::find(facts.begin(), facts.end(), f) != facts.end();
        });
    };
    std::erase_if(out.actions, [&](const GroundAction& a) {
        if (adds(a.add)) return true;
        return std::any_of(a.effects.begin(), a.effects.end(),
                           [&](const ConditionalEffect& e) { return adds(e.add); });
    });
    out.stats.actions = out.actions.size();
    return out;
}

// Every landmark not true initially: without its achievers no plan exists.
void expectTrueLandmarks(const GroundTask& t, const LandmarkGraph& g) {
    for (const Landmark& l : g.landmarks) {
        if (initiallyTrue(t, l)) {
            EXPECT_TRUE(l.initial);
            continue;
        }
        EXPECT_FALSE(l.initial);
        GroundTask cut = withoutAchievers(t, l.facts);
        testing::UcsResult r = testing::uniformCost(cut, false, 200000);
        EXPECT_FALSE(r.solved) << "not a landmark: " << t.facts[std::size_t(l.facts[0])];
    }
}

// Along a plan: a natural ordering q -> p means q held at or before the first time p held; a
// greedy-necessary one that q held in the state right before p first became true.
void expectOrderingsOnPlan(const GroundTask& t, const LandmarkGraph& g,
                           const std::vector<ActionId>& plan) {
    std::vector<testing::State> states{testing::initialState(t)};
    for (ActionId a : plan)
        states.push_back(testing::apply(t.actions[std::size_t(a)], states.back()));
    auto holds = [&](std::int32_t l, const testing::State& s) {
        const auto& facts = g.landmarks[std::size_t(l)].facts;
        return std::any_of(facts.begin(), facts.end(), [&](FactId f) { return s[std::size_t(f)]; });
    };
    auto first = [&](std::int32_t l) {
        for (std::size_t i = 0; i < states.size(); ++i)
            if (holds(l, states[i])) return std::ptrdiff_t(i);
        return std::ptrdiff_t(-1);
    };
    for (std::size_t l = 0; l < g.landmarks.size(); ++l)
        EXPECT_GE(first(std::int32_t(l)), 0) << "landmark never true on a plan";
    for (const auto& [q, p] : g.natural) {
        const auto fp = first(p), fq = first(q);
        EXPECT_TRUE(fq >= 0 && fq <= fp);
    }
    for (const auto& [q, p] : g.greedyNecessary) {
        const auto fp = first(p);
        ASSERT_GT(fp, 0);
        EXPECT_TRUE(holds(q, states[std::size_t(fp - 1)]));
    }
}

// Every reachable state (breadth first, statuses progressed along the search tree):
// h_LM is 0 exactly at the goal states.
std::size_t expectZeroExactlyAtGoals(const GroundTask& t, LandmarkCount& lm) {
    const std::size_t words = wordsFor(t.facts.size());
    std::map<std::vector<std::uint64_t>, std::vector<std::uint64_t>> seen; // state -> status
    std::deque<std::vector<std::uint64_t>> open;
    std::vector<std::uint64_t> init = packState(t.init, t.facts.size());
    std::vector<std::uint64_t> st(lm.statusWords());
    lm.initialStatus(init.data(), st.data());
    seen[init] = st;
    open.push_back(init);
    while (!open.empty() && seen.size() < 20000) {
        std::vector<std::uint64_t> s = open.front();
        open.pop_front();
        const std::vector<std::uint64_t> status = seen[s];
        testing::State plain(t.facts.size(), 0);
        for (std::size_t f = 0; f < t.facts.size(); ++f)
            plain[f] = char((s[f >> 6] >> (f & 63)) & 1u);
        const std::int64_t h = lm.evaluate(s.data(), status.data());
        EXPECT_EQ(h == 0, testing::isGoal(t, plain)) << "h_LM = " << h;
        for (const GroundAction& a : t.actions) {
            if (!testing::applicable(a, plain)) continue;
            testing::State next = testing::apply(a, plain);
            std::vector<std::uint64_t> packed(words, 0);
            for (std::size_t f = 0; f < t.facts.size(); ++f)
                if (next[f]) packed[f >> 6] |= 1ull << (f & 63);
            if (seen.contains(packed)) continue;
            std::vector<std::uint64_t> ns(lm.statusWords());
            lm.progress(status.data(), packed.data(), ns.data());
            seen[packed] = ns;
            open.push_back(packed);
        }
    }
    return seen.size();
}

TEST(Landmarks, ChainHasEveryStepAsLandmarkInOrder) {
    testing::TaskBuilder b;
    std::vector<FactId> p;
    for (int i = 0; i < 5; ++i)
        p.push_back(b.fact("(p" + std::to_string(i) + ")"));
    FactId side = b.fact("(side)");
    for (int i = 0; i + 1 < 5; ++i)
        b.action("(step" + std::to_string(i) + ")", {p[std::size_t(i)]}, {p[std::size_t(i) + 1]},
                 {p[std::size_t(i)]});
    b.action("(detour)", {p[1]}, {side}, {});
    b.init(p[0]);
    b.goal(p[4]);
    GroundTask t = b.build();
    LandmarkGraph g = findLandmarks(t, core::Deadline());
    EXPECT_TRUE(g.complete);
    EXPECT_FALSE(g.unreachableGoal);
    // p0 .. p4 are landmarks, (side) is not.
    ASSERT_EQ(g.landmarks.size(), 5u);
    for (std::size_t i = 0; i < 5; ++i) {
        EXPECT_EQ(g.landmarks[i].facts, std::vector<FactId>{p[i]});
        EXPECT_EQ(g.landmarks[i].goal, i == 4);
        EXPECT_EQ(g.landmarks[i].initial, i == 0);
    }
    // Natural: every earlier step before every later one; greedy-necessary: the predecessor.
    EXPECT_EQ(g.natural.size(), 10u);
    for (std::int32_t i = 0; i + 1 < 5; ++i)
        EXPECT_TRUE(std::binary_search(g.greedyNecessary.begin(), g.greedyNecessary.end(),
                                       std::pair<std::int32_t, std::int32_t>{i, i + 1}));
    expectTrueLandmarks(t, g);
    LandmarkCount lm(t, g, CostType::Unit);
    std::vector<std::uint64_t> s = packState(t.init, t.facts.size()), st(lm.statusWords());
    lm.initialStatus(s.data(), st.data());
    EXPECT_EQ(lm.evaluate(s.data(), st.data()), 4);
}

TEST(Landmarks, GripperLandmarksAreTrueLandmarks) {
    GroundTask t = testing::gripper(2);
    LandmarkGraph g = findLandmarks(t, core::Deadline());
    ASSERT_TRUE(g.complete);
    // The goals and (at-robby b) at least.
    bool robbyB = false;
    std::size_t goals = 0;
    for (const Landmark& l : g.landmarks) {
        if (l.facts.size() == 1 && t.facts[std::size_t(l.facts[0])] == "(at-robby b)")
            robbyB = true;
        if (l.goal) ++goals;
    }
    EXPECT_TRUE(robbyB);
    EXPECT_EQ(goals, 2u);
    expectTrueLandmarks(t, g);
    testing::UcsResult plan = testing::uniformCost(t);
    ASSERT_TRUE(plan.solved);
    expectOrderingsOnPlan(t, g, plan.plan);
    LandmarkCount lm(t, g, CostType::Unit);
    EXPECT_GT(expectZeroExactlyAtGoals(t, lm), 10u);
}

TEST(Landmarks, HanoiLandmarksAreTrueLandmarks) {
    GroundTask t = testing::hanoi(3);
    LandmarkGraph g = findLandmarks(t, core::Deadline());
    ASSERT_TRUE(g.complete);
    expectTrueLandmarks(t, g);
    testing::UcsResult plan = testing::uniformCost(t);
    ASSERT_TRUE(plan.solved);
    expectOrderingsOnPlan(t, g, plan.plan);
    LandmarkCount lm(t, g, CostType::PlusOne);
    EXPECT_EQ(expectZeroExactlyAtGoals(t, lm), 27u);
}

TEST(Landmarks, RandomTasksCrossCheck) {
    const std::uint64_t seed = 20261212;
    std::printf("[ info ] seed %llu\n", static_cast<unsigned long long>(seed));
    core::Rng rng(seed);
    int solvable = 0, nontrivial = 0;
    for (int round = 0; round < 150; ++round) {
        SCOPED_TRACE("round " + std::to_string(round));
        GroundTask t = testing::randomTask(rng, 9, 14);
        LandmarkGraph g = findLandmarks(t, core::Deadline());
        testing::UcsResult plan = testing::uniformCost(t);
        if (g.unreachableGoal) {
            EXPECT_FALSE(plan.solved); // relaxed-unreachable: unsolvable
            continue;
        }
        EXPECT_TRUE(g.complete);
        expectTrueLandmarks(t, g);
        for (const Landmark& l : g.landmarks)
            if (!l.goal && !l.initial) ++nontrivial;
        LandmarkCount lm(t, g, CostType::Actual);
        expectZeroExactlyAtGoals(t, lm);
        if (!plan.solved) continue;
        ++solvable;
        expectOrderingsOnPlan(t, g, plan.plan);
    }
    std::printf("[ info ] %d solvable tasks, %d landmarks beyond goals and initial facts\n",
                solvable, nontrivial);
    EXPECT_GT(solvable, 20);
    EXPECT_GT(nontrivial, 10);
}

TEST(Landmarks, ConditionalEffectsAndClausesAreRespected) {
    // (go) reaches (there); (fetch) needs (there) or (shortcut) and conditionally adds (key)
    // when (lamp) holds; (lamp) is only reachable by (light). Goal: (key).
    testing::TaskBuilder b;
    FactId home = b.fact("(home)"), there = b.fact("(there)"), shortcut = b.fact("(shortcut)"),
           lamp = b.fact("(lamp)"), key = b.fact("(key)"), match = b.fact("(match)");
    b.action("(go)", {home}, {there}, {home});
    b.action("(dig)", {home}, {shortcut}, {});
    b.action("(light)", {match}, {lamp}, {match});
    GroundAction& fetch = b.action("(fetch)", {}, {}, {});
    fetch.clauses.push_back({there, shortcut});
    fetch.effects.push_back({{lamp}, {key}, {}});
    b.init(home);
    b.init(match);
    b.goal(key);
    GroundTask t = b.build();
    LandmarkGraph g = findLandmarks(t, core::Deadline());
    ASSERT_TRUE(g.complete);
    std::vector<std::string> names;
    for (const Landmark& l : g.landmarks)
        names.push_back(t.facts[std::size_t(l.facts[0])]);
    // (lamp) is a landmark (effect condition); neither (there) nor (shortcut) alone is.
    EXPECT_NE(std::find(names.begin(), names.end(), "(lamp)"), names.end());
    EXPECT_EQ(std::find(names.begin(), names.end(), "(there)"), names.end());
    EXPECT_EQ(std::find(names.begin(), names.end(), "(shortcut)"), names.end());
    expectTrueLandmarks(t, g);
}

TEST(Landmarks, GoalClauseIsADisjunctiveLandmark) {
    testing::TaskBuilder b;
    FactId s = b.fact("(s)"), x = b.fact("(x)"), y = b.fact("(y)");
    b.action("(make-x)", {s}, {x}, {});
    b.action("(make-y)", {s}, {y}, {});
    b.init(s);
    b.goalClause({x, y});
    GroundTask t = b.build();
    LandmarkGraph g = findLandmarks(t, core::Deadline());
    ASSERT_TRUE(g.complete);
    ASSERT_FALSE(g.landmarks.empty());
    EXPECT_EQ(g.landmarks.back().facts, (std::vector<FactId>{x, y}));
    EXPECT_TRUE(g.landmarks.back().goal);
    EXPECT_EQ(g.landmarks.back().achievers.size(), 2u);
    expectTrueLandmarks(t, g);
    LandmarkCount lm(t, g, CostType::Unit);
    expectZeroExactlyAtGoals(t, lm);
}

TEST(Landmarks, UnreachableGoalIsReported) {
    testing::TaskBuilder b;
    FactId p = b.fact("(p)"), q = b.fact("(q)"), r = b.fact("(r)");
    b.action("(make-q)", {p}, {q}, {});
    b.init(p);
    b.goal(r);
    GroundTask t = b.build();
    LandmarkGraph g = findLandmarks(t, core::Deadline());
    EXPECT_TRUE(g.unreachableGoal);
    EXPECT_FALSE(g.complete);
    LandmarkCount lm(t, g, CostType::Unit);
    std::vector<std::uint64_t> s = packState(t.init, t.facts.size()), st(lm.statusWords());
    lm.initialStatus(s.data(), st.data());
    EXPECT_GE(lm.evaluate(s.data(), st.data()), kInfiniteCost);
}

TEST(Landmarks, ExpiredDeadlineKeepsTheGoalLandmarks) {
    GroundTask t = testing::gripper(4);
    core::CancelSource source;
    source.cancel();
    LandmarkGraph g = findLandmarks(t, core::Deadline(0.0, source.token()));
    EXPECT_FALSE(g.complete);
    EXPECT_FALSE(g.unreachableGoal);
    ASSERT_EQ(g.landmarks.size(), 4u);
    for (const Landmark& l : g.landmarks)
        EXPECT_TRUE(l.goal);
    EXPECT_TRUE(g.natural.empty());
    expectTrueLandmarks(t, g);
}

} // namespace
} // namespace ts::pddl
