// SPDX-License-Identifier: Apache-2.0
// The loop with the real engine/pddl planner over the bundled domain, and mock executors.
#include <gtest/gtest.h>

#include "core/text_file.h"
#include "mock_backend.h"
#include "tamp/loop.h"

namespace ts::tamp {
namespace {

class PddlLoop : public ::testing::Test {
protected:
    void SetUp() override {
        planner_ = makePddlPlanner();
        ASSERT_NE(planner_, nullptr);
        auto d = loadTiagoDomain();
        ASSERT_TRUE(d) << d.error().format();
        domain_ = *d;
    }
    std::unique_ptr<TaskPlanner> planner_;
    std::string domain_;
};

TEST_F(PddlLoop, HamperedItemIsFreedAfterLearningBlocks) {
    test::MockBackend b;
    b.addFurniture("table-1", {0, 0, 0.375});
    b.addFurniture("table-2", {3, 0, 0.375});
    b.addItem("c", "table-1", {0, 0, 0.8});
    b.addItem("b1", "table-1", {0.1, 0, 0.8});
    b.addItem("b2", "table-1", {-0.1, 0, 0.8});
    b.script.push_back({"pick", "c", {FailureKind::IkCollidesWithItems, "", {"b1", "b2"}}});
    SolveOptions o;
    o.goal = {{"attached_to", {"c", "table-2"}}};
    o.seed = 5;
    auto r = solve(b, *planner_, domain_, o);
    ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
    EXPECT_EQ(b.supportOf["c"], "table-2");
    ASSERT_GE(r.record.iterations.size(), 3u);
    EXPECT_EQ(r.record.iterations[0].planStatus, PlanStatus::NoPlan);
    EXPECT_EQ(r.record.iterations.back().plan.size(), 6u); // move b1, b2, then c
    EXPECT_GT(r.record.iterations.back().generated, 0u);
}

TEST_F(PddlLoop, LibraryOfElevenCubesNeedsOneRoundOfSampling) {
    test::MockBackend b;
    std::vector<Atom> goal;
    for (int s = 0; s < 12; ++s)
        b.addFurniture("shelf-" + std::to_string(s),
                       {double(s % 4) * 2.0, s < 6 ? 3.0 : -3.0, 1.0});
    b.addFurniture("table-2", {3, 0, 0.375});
    for (int i = 0; i < 11; ++i) {
        std::string shelf = "shelf-" + std::to_string((i * 5) % 12);
        b.addItem("cube" + std::to_string(i), shelf, {double(i), 3.0, 1.1});
        goal.push_back({"attached_to", {"cube" + std::to_string(i), "table-2"}});
    }
    SolveOptions o;
    o.goal = goal;
    o.seed = 1;
    auto r = solve(b, *planner_, domain_, o);
    ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
    EXPECT_EQ(r.record.iterations.size(), 2u); // the thesis needed 11
    EXPECT_EQ(r.record.iterations.back().plan.size(), 22u);
}

// PlanOptions::anytime (the loop's SolveOptions::anytime): the planner improves FF's first
// plan with the domain's action costs. Roads: FF flies or takes the direct road (cost 20 or
// 10), the cheapest plan is the cost-7 detour.
TEST_F(PddlLoop, AnytimePlanningUsesTheActionCosts) {
    const std::string dir = std::string(TS_SOURCE_DIR) + "/tests/pddl/data/";
    auto domain = core::readTextFile(dir + "costs-domain.pddl", 1 << 20);
    auto problem = core::readTextFile(dir + "costs-problem.pddl", 1 << 20);
    ASSERT_TRUE(domain && problem);
    PlanOptions po;
    po.timeoutSeconds = 30;
    const PlanOutcome first = planner_->plan(*domain, *problem, po);
    ASSERT_EQ(first.status, PlanStatus::Solved);
    ASSERT_EQ(first.plan.size(), 1u) << "the premise: FF's plan is one expensive step";
    po.anytime = true;
    const PlanOutcome better = planner_->plan(*domain, *problem, po);
    ASSERT_EQ(better.status, PlanStatus::Solved);
    ASSERT_EQ(better.plan.size(), 2u);
    EXPECT_EQ(better.plan[0].name, "drive");
    EXPECT_EQ(better.plan[1].name, "drive");
    EXPECT_EQ(better.solver, "FF+anytime");
    EXPECT_TRUE(better.provedOptimal);
    EXPECT_FALSE(SolveOptions{}.anytime) << "off by default";
}

} // namespace
} // namespace ts::tamp
