// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "pddl/plan_io.h"
#include "pddl/validator.h"
#include "test_support.h"

namespace ts::pddl {
namespace {

using testing::load;

std::vector<PlanStep> plan(const std::string& text) {
    auto p = parsePlan(text, "plan");
    EXPECT_TRUE(p.has_value()) << (p ? "" : p.error().format());
    return p ? *p : std::vector<PlanStep>{};
}

const char* kHanoiOptimal = R"(
(move d1 d2 peg3)
(move d2 d3 peg2)
(move d1 peg3 d2)
(move d3 peg1 peg3)
(move d1 d2 peg1)
(move d2 peg2 d3)
(move d1 peg1 d2)
)";

TEST(PddlValidator, AcceptsTheOptimalHanoiPlan) {
    auto l = load("hanoi-domain.pddl", "hanoi-3.pddl");
    auto r = validatePlan(l.domain, l.problem, plan(kHanoiOptimal));
    EXPECT_TRUE(r.valid) << r.summary();
    EXPECT_EQ(r.cost, 7);
    EXPECT_EQ(r.summary(), "plan valid, cost 7 (unit cost)");
}

TEST(PddlValidator, AcceptsTheThesisTrucksPlan) {
    auto l = load("trucks-domain.pddl", "trucks-1.pddl");
    auto p = readPlanFile(testing::dataPath("trucks-1.plan"));
    ASSERT_TRUE(p.has_value()) << p.error().format();
    EXPECT_EQ(p->size(), 14u);
    auto r = validatePlan(l.domain, l.problem, *p);
    EXPECT_TRUE(r.valid) << r.summary();
    EXPECT_EQ(r.cost, 14);
}

TEST(PddlValidator, ReportsFirstFailingStepAndPrecondition) {
    auto l = load("hanoi-domain.pddl", "hanoi-3.pddl");
    auto r = validatePlan(l.domain, l.problem, plan("(move d1 d2 peg3)\n(move d2 d3 peg3)\n"));
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(r.failedStep, 1);
    EXPECT_EQ(r.failedAction, "(move d2 d3 peg3)");
    EXPECT_EQ(r.reason, "unsatisfied precondition: (clear peg3) is false");
    EXPECT_EQ(r.stepsApplied, 1u);
    EXPECT_EQ(r.summary(),
              "step 2 (move d2 d3 peg3): unsatisfied precondition: (clear peg3) is false");
}

TEST(PddlValidator, ReportsAFailingForallInstance) {
    // Loading into area a2 while a1 (closer to the door) is taken... a2 is "closer" to a1:
    // (closer a1 a2) means a1 must be free to load into a2.
    auto l = load("trucks-domain.pddl", "trucks-1.pddl");
    auto r = validatePlan(l.domain, l.problem,
                          plan("(drive truck1 l3 l2 t0 t1)\n(load package1 truck1 a1 l2)\n"
                               "(load package2 truck1 a2 l2)\n"));
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(r.failedStep, 2);
    EXPECT_EQ(r.reason, "unsatisfied precondition: forall fails for ?a2=a1: the implication's "
                        "condition holds but its consequence does not: (free a1 truck1) is "
                        "false");
}

TEST(PddlValidator, UnknownActionsObjectsArityAndTypes) {
    auto l = load("trucks-domain.pddl", "trucks-1.pddl");
    EXPECT_EQ(validatePlan(l.domain, l.problem, plan("(fly truck1)")).reason,
              "no action 'fly' in domain trucks");
    EXPECT_EQ(validatePlan(l.domain, l.problem, plan("(drive truck1 l3)")).reason,
              "action 'drive' takes 5 arguments, got 2");
    EXPECT_EQ(validatePlan(l.domain, l.problem, plan("(drive truck9 l3 l2 t0 t1)")).reason,
              "unknown object 'truck9'");
    EXPECT_EQ(validatePlan(l.domain, l.problem, plan("(drive l1 l3 l2 t0 t1)")).reason,
              "object 'l1' does not have the type of parameter ?t");
}

TEST(PddlValidator, GoalNotReached) {
    auto l = load("hanoi-domain.pddl", "hanoi-3.pddl");
    auto r = validatePlan(l.domain, l.problem, plan("(move d1 d2 peg3)"));
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(r.failedStep, -1);
    EXPECT_EQ(r.reason, "goal not satisfied: (on d3 peg3) is false");
}

TEST(PddlValidator, ConditionalEffectsAndCosts) {
    auto c = load("when-domain.pddl", "when-problem.pddl");
    auto r = validatePlan(c.domain, c.problem,
                          plan("(increment)\n(increment)\n(increment)\n(increment)\n"
                               "(increment)\n(increment)\n"));
    EXPECT_TRUE(r.valid) << r.summary();
    auto k = load("costs-domain.pddl", "costs-problem.pddl");
    auto rc = validatePlan(k.domain, k.problem, plan("(drive a c)\n(drive c b)\n"));
    EXPECT_TRUE(rc.valid) << rc.summary();
    EXPECT_FALSE(rc.unitCost);
    EXPECT_EQ(rc.cost, 7);
    EXPECT_EQ(rc.summary(), "plan valid, cost 7 (general cost)");
}

TEST(PddlPlanIo, ParsesIpcPlansWithCommentsLabelsAndDurations) {
    auto p = parsePlan("; header\n0: (Pick C1 shelf1) [1]\n\n(place c1 table) ; done\n"
                       "; cost = 2 (unit cost)\n",
                       "x.plan");
    ASSERT_TRUE(p.has_value()) << p.error().format();
    ASSERT_EQ(p->size(), 2u);
    EXPECT_EQ((*p)[0].toString(), "(pick c1 shelf1)");
    EXPECT_EQ((*p)[0].line, 2);
    EXPECT_EQ((*p)[1].args, (std::vector<std::string>{"c1", "table"}));
    auto bad = parsePlan("(pick c1\n", "x.plan");
    ASSERT_FALSE(bad.has_value());
    EXPECT_EQ(bad.error().location->toString(), "x.plan:1:9");
    auto junk = parsePlan("pick c1\n", "x.plan");
    ASSERT_FALSE(junk.has_value());
    EXPECT_NE(junk.error().message.find("expected '('"), std::string::npos);
}

TEST(PddlPlanIo, WritesCostLine) {
    std::vector<PlanStep> steps{{"move", {"a", "b"}, 0}};
    EXPECT_EQ(writePlan(steps, 1, true), "(move a b)\n; cost = 1 (unit cost)\n");
    EXPECT_EQ(writePlan({}, 0, false), "; cost = 0 (general cost)\n");
    auto again = parsePlan(writePlan(steps, 1, true), "p");
    ASSERT_TRUE(again.has_value());
    EXPECT_EQ(*again, steps);
}

} // namespace
} // namespace ts::pddl
