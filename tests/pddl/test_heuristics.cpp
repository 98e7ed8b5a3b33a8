// SPDX-License-Identifier: Apache-2.0
// Relaxed heuristics and LM-cut on tasks with known values, and admissibility / dominance
// cross-checks against optimal costs from blind search on random tasks.

#include <gtest/gtest.h>

#include "pddl/heuristics.h"
#include "pddl/search.h"
#include "search_test_tasks.h"

namespace ts::pddl {
namespace {

std::vector<std::uint64_t> initOf(const GroundTask& t) {
    return packState(t.init, t.facts.size());
}

// A diamond: a -> b (1), a -> c (2), b -> d (5), c -> d (1); goal d and b.
GroundTask diamond() {
    testing::TaskBuilder b;
    FactId a = b.fact("(a)"), fb = b.fact("(b)"), c = b.fact("(c)"), d = b.fact("(d)");
    b.action("(ab)", {a}, {fb}, {}, 1);
    b.action("(ac)", {a}, {c}, {}, 2);
    b.action("(bd)", {fb}, {d}, {}, 5);
    b.action("(cd)", {c}, {d}, {}, 1);
    b.init(a);
    b.goal(fb);
    b.goal(d);
    b.costs(true);
    return b.build();
}

TEST(Heuristics, RelaxedValuesOnDiamond) {
    GroundTask t = diamond();
    RelaxedExploration rx(t, CostType::Actual);
    auto s = initOf(t);
    EXPECT_EQ(rx.hMax(s.data()), 3);     // max(h(b)=1, h(d)=3)
    EXPECT_EQ(rx.hAdd(s.data()), 1 + 3); // h(b) + h(d)
    std::vector<ActionId> plan;
    EXPECT_EQ(rx.hFF(s.data(), plan), 1 + 2 + 1); // ab, ac, cd
    std::sort(plan.begin(), plan.end());
    EXPECT_EQ(plan, (std::vector<ActionId>{0, 1, 3}));
    LmCut lm(t);
    EXPECT_EQ(lm.evaluate(s.data()), 4); // the optimal cost here
}

TEST(Heuristics, UnitAndPlusOneCosts) {
    GroundTask t = diamond();
    auto s = initOf(t);
    std::vector<ActionId> plan;
    RelaxedExploration unit(t, CostType::Unit);
    EXPECT_EQ(unit.hFF(s.data(), plan), 2); // ab, bd
    RelaxedExploration plusOne(t, CostType::PlusOne);
    EXPECT_EQ(plusOne.hMax(s.data()), 5); // ac(3), cd(2)
}

TEST(Heuristics, DeadEndIsInfinite) {
    testing::TaskBuilder b;
    FactId p = b.fact("(p)"), q = b.fact("(q)");
    b.action("(qq)", {q}, {q}, {});
    b.init(p);
    b.goal(q);
    GroundTask t = b.build();
    auto s = initOf(t);
    RelaxedExploration rx(t, CostType::Unit);
    std::vector<ActionId> plan;
    EXPECT_EQ(rx.hFF(s.data(), plan), kInfiniteCost);
    EXPECT_EQ(rx.hMax(s.data()), kInfiniteCost);
    LmCut lm(t);
    EXPECT_EQ(lm.evaluate(s.data()), kInfiniteCost);
}

TEST(Heuristics, ClauseIsReachedByItsCheapestFact) {
    testing::TaskBuilder b;
    FactId i = b.fact("(i)"), x = b.fact("(x)"), y = b.fact("(y)"), g = b.fact("(g)");
    b.action("(x)", {i}, {x}, {}, 5);
    b.action("(y)", {i}, {y}, {}, 2);
    b.action("(g)", {}, {g}, {}, 1).clauses.push_back({x, y});
    b.init(i);
    b.goal(g);
    b.costs(true);
    GroundTask t = b.build();
    auto s = initOf(t);
    RelaxedExploration rx(t, CostType::Actual);
    EXPECT_EQ(rx.hAdd(s.data()), 3);
    std::vector<ActionId> plan;
    EXPECT_EQ(rx.hFF(s.data(), plan), 3);
    LmCut lm(t);
    EXPECT_EQ(lm.evaluate(s.data()), 3);
}

TEST(Heuristics, ConditionalEffectsShareTheActionCostInLmCut) {
    // One action with two conditional effects achieves both goals at cost 4; counting it
    // per effect would give 8 and be inadmissible.
    testing::TaskBuilder b;
    FactId c = b.fact("(c)"), g1 = b.fact("(g1)"), g2 = b.fact("(g2)");
    GroundAction& a = b.action("(both)", {}, {}, {}, 4);
    a.effects.push_back({{c}, {g1}, {}});
    a.effects.push_back({{c}, {g2}, {}});
    b.init(c);
    b.goal(g1);
    b.goal(g2);
    b.costs(true);
    GroundTask t = b.build();
    auto s = initOf(t);
    LmCut lm(t);
    EXPECT_EQ(lm.evaluate(s.data()), 4);
    RelaxedExploration rx(t, CostType::Actual);
    std::vector<ActionId> plan;
    EXPECT_EQ(rx.hFF(s.data(), plan), 4);
    EXPECT_EQ(plan.size(), 1u);
}

TEST(Heuristics, SplitDisjunctions) {
    testing::TaskBuilder b;
    FactId p = b.fact("(p)"), q = b.fact("(q)"), r = b.fact("(r)"), g = b.fact("(g)");
    GroundAction& a = b.action("(a)", {p}, {g}, {});
    a.clauses.push_back({q, r});
    a.clauses.push_back({p, r});    // satisfied by the precondition: dropped
    a.clauses.push_back({q, r, g}); // implied by {q, r}: dropped
    b.init(p);
    b.goal(g);
    b.goalClause({q, g});
    GroundTask t = b.build();
    GroundTask s = splitDisjunctions(t);
    int copies = 0;
    for (const auto& act : s.actions) {
        EXPECT_TRUE(act.clauses.empty());
        if (act.name == "(a)") {
            ++copies;
            EXPECT_TRUE(act.pre == (std::vector<FactId>{p, q}) ||
                        act.pre == (std::vector<FactId>{p, r}));
        }
    }
    EXPECT_EQ(copies, 2);
    EXPECT_TRUE(s.goalClauses.empty());
    EXPECT_EQ(s.facts.size(), t.facts.size() + 1);
    EXPECT_EQ(s.goal.size(), 2u);
    EXPECT_FALSE(s.unitCost); // the goal-clause actions cost 0
}

TEST(Heuristics, GripperValues) {
    GroundTask t = testing::gripper(4);
    auto s = initOf(t);
    LmCut lm(t);
    std::int64_t h = lm.evaluate(s.data());
    EXPECT_GE(h, 8);  // at least pick + drop per ball... each pick/drop is a landmark
    EXPECT_LE(h, 11); // admissible: the optimum is 11
    RelaxedExploration rx(t, CostType::Unit);
    EXPECT_EQ(rx.hMax(s.data()), 2); // max(pick, move) + drop
}

// LM-cut is admissible and (without conditional effects) dominates h_max; h_max <= h_add; all are 0
// at goal states.
TEST(Heuristics, RandomTasksAdmissibilityAndDominance) {
    const std::uint64_t seed = 7;
    std::printf("[ info ] seed %llu\n", static_cast<unsigned long long>(seed));
    core::Rng rng(seed);
    int checked = 0;
    for (int round = 0; round < 200; ++round) {
        GroundTask t = testing::randomTask(rng, 8 + int(rng.below(6)), 6 + int(rng.below(12)));
        auto s = initOf(t);
        RelaxedExploration rx(t, CostType::Actual);
        LmCut lm(t);
        std::int64_t hmax = rx.hMax(s.data()), hadd = rx.hAdd(s.data());
        std::int64_t hlm = lm.evaluate(s.data());
        SearchOptions o;
        o.planner = PlannerKind::AStar;
        o.heuristic = HeuristicKind::Blind;
        SearchResult opt = search(t, o);
        if (opt.status != SearchStatus::Solved) {
            EXPECT_EQ(opt.status, SearchStatus::Unsolvable);
            continue;
        }
        ++checked;
        ASSERT_LE(hlm, opt.cost) << "round " << round;
        // LM-cut charges an action once for all its conditional effects, so it dominates
        // h_max only without them (h_max pays per effect and may use an action twice).
        bool effects = std::any_of(t.actions.begin(), t.actions.end(),
                                   [](const auto& a) { return !a.effects.empty(); });
        if (!effects) {
            ASSERT_LE(hmax, hlm) << "round " << round;
        }
        ASSERT_LE(hmax, hadd) << "round " << round;
    }
    EXPECT_GT(checked, 20);
}

} // namespace
} // namespace ts::pddl
