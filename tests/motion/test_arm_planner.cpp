// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <future>
#include <thread>

#include "box_world.h"
#include "motion/arm_planner.h"

namespace ts::motion {
namespace {

// The contract every arm planner honours (OMPL style: one test body, every planner).
class ArmPlannerContract : public ::testing::TestWithParam<ArmPlannerType> {
protected:
    ArmPlanRequest request(JointVector start, JointVector goal, std::uint64_t seed = 5) {
        ArmPlanRequest r;
        r.start = std::move(start);
        r.goals = {std::move(goal)};
        r.planner = GetParam();
        r.seed = seed;
        r.timeLimit = 5.0;
        r.optimizationIterations = 300;
        r.optimizationTime = 10.0; // the iteration bound ends refinement: repeatable
        return r;
    }

    // Re-checks a solution ten times more densely than the planner did, against the boxes
    // without the planner's padding.
    static void expectValidSolution(const ArmPlan& plan, const ArmPlanRequest& req,
                                    const JointSpace& space, const test::BoxWorld& padded,
                                    double resolution) {
        test::BoxWorld world = padded.exact();
        ASSERT_TRUE(plan.solved()) << plan.message;
        ASSERT_GE(plan.path.size(), 2u);
        EXPECT_EQ(plan.path.front(), req.start);
        EXPECT_EQ(plan.path.back(), req.goals[plan.goalIndex]);
        MotionChecker dense(space, world, resolution / 10);
        EXPECT_TRUE(dense.pathValid(plan.rawPath));
        EXPECT_TRUE(dense.pathValid(plan.path));
        ASSERT_FALSE(plan.trajectory.empty());
        EXPECT_TRUE(trajectoryValid(plan.trajectory, dense));
        EXPECT_LE(plan.trajectory.peakVelocityRatio(space.maxVelocity, 100), 1.0 + 1e-6);
        const auto end = plan.trajectory.sample(plan.trajectory.duration());
        for (std::size_t k = 0; k < end.position.size(); ++k)
            EXPECT_NEAR(end.position[k], req.goals[plan.goalIndex][k], 1e-9);
    }
};

TEST_P(ArmPlannerContract, SolvesATrivialQuery) {
    const JointSpace space = test::unitSpace(2);
    test::BoxWorld world;
    ArmPlanner planner(space, world, 0.01);
    const auto req = request({-0.5, -0.5}, {0.5, 0.4});
    const ArmPlan plan = planner.plan(req);
    expectValidSolution(plan, req, space, world, 0.01);
    EXPECT_EQ(plan.path.size(), 2u);
}

TEST_P(ArmPlannerContract, GoesThroughTheGapIn2D) {
    const JointSpace space = test::unitSpace(2);
    test::BoxWorld world;
    world.boxes = {test::wallBelow(2, 0.5), test::wallAbove(2, 0.7)};
    world.padding = 0.01;
    ArmPlanner planner(space, world, 0.01);
    const auto req = request({-0.8, -0.8}, {0.8, -0.8});
    const ArmPlan plan = planner.plan(req);
    expectValidSolution(plan, req, space, world, 0.01);
}

TEST_P(ArmPlannerContract, SolvesAn8DQueryAroundBoxes) {
    const JointSpace space = tiagoArmTorsoSpace();
    test::BoxWorld world;
    // A slab across arm_1 with a window in arm_2; the start and goal lie on either side.
    test::JointBox low{"slab_low", JointVector(8, -10.0), JointVector(8, 10.0)};
    low.lo[1] = 1.2;
    low.hi[1] = 1.5;
    low.hi[2] = 0.2;
    test::JointBox high = low;
    high.name = "slab_high";
    high.lo[2] = 0.6;
    high.hi[2] = 10.0;
    world.boxes = {low, high};
    world.padding = 0.02;
    ArmPlanner planner(space, world, 0.02);
    const auto req = request({0.1, 0.3, -1.0, -1.0, 1.0, 0.0, 0.0, 0.0},
                             {0.2, 2.4, -1.0, 0.5, 1.5, 1.0, -0.5, 0.5});
    const ArmPlan plan = planner.plan(req);
    expectValidSolution(plan, req, space, world, 0.02);
}

TEST_P(ArmPlannerContract, ReportsAnInvalidStartWithTheCollidingPair) {
    const JointSpace space = test::unitSpace(2);
    test::BoxWorld world;
    world.boxes.push_back({"shelf", {-0.2, -0.2}, {0.2, 0.2}});
    ArmPlanner planner(space, world);
    const ArmPlan plan = planner.plan(request({0.0, 0.0}, {0.8, 0.8}));
    EXPECT_EQ(plan.status, ArmPlanStatus::StartInvalid);
    ASSERT_TRUE(plan.collision.has_value());
    EXPECT_EQ(plan.collision->second, "shelf");
    EXPECT_NE(plan.message.find("shelf"), std::string::npos);
    EXPECT_EQ(plan.error().code, core::ErrorCode::Unsolvable);

    const ArmPlan outside = planner.plan(request({1.5, 0.0}, {0.8, 0.8}));
    EXPECT_EQ(outside.status, ArmPlanStatus::StartInvalid);
    EXPECT_NE(outside.message.find("j0"), std::string::npos);
}

TEST_P(ArmPlannerContract, ReportsAnInvalidGoal) {
    const JointSpace space = test::unitSpace(2);
    test::BoxWorld world;
    world.boxes.push_back({"table", {0.5, 0.5}, {1.0, 1.0}});
    ArmPlanner planner(space, world);
    const ArmPlan plan = planner.plan(request({0.0, 0.0}, {0.8, 0.8}));
    EXPECT_EQ(plan.status, ArmPlanStatus::GoalInvalid);
    ASSERT_TRUE(plan.collision.has_value());
    EXPECT_EQ(plan.collision->second, "table");
}

TEST_P(ArmPlannerContract, PicksAReachableGoalAmongSeveral) {
    const JointSpace space = test::unitSpace(2);
    test::BoxWorld world;
    world.boxes.push_back({"table", {0.5, 0.5}, {1.0, 1.0}});
    world.padding = 0.01;
    ArmPlanner planner(space, world, 0.01);
    auto req = request({0.0, 0.0}, {0.8, 0.8});
    req.goals.push_back({-0.7, 0.6});
    const ArmPlan plan = planner.plan(req);
    ASSERT_TRUE(plan.solved()) << plan.message;
    EXPECT_EQ(plan.goalIndex, 1u);
    expectValidSolution(plan, req, space, world, 0.01);
}

// A goal enclosed by four walls: no planner can ever succeed, so only a stop ends it.
test::BoxWorld enclosedGoalWorld() {
    test::BoxWorld world;
    world.boxes = {{"w1", {0.3, 0.3}, {0.9, 0.4}},
                   {"w2", {0.3, 0.8}, {0.9, 0.9}},
                   {"w3", {0.3, 0.3}, {0.4, 0.9}},
                   {"w4", {0.8, 0.3}, {0.9, 0.9}}};
    return world;
}

TEST_P(ArmPlannerContract, StopsWhenCancelledFromAnotherThread) {
    const JointSpace space = test::unitSpace(2);
    test::BoxWorld world = enclosedGoalWorld();
    ArmPlanner planner(space, world, 0.01);
    core::CancelSource cancel;
    auto req = request({-0.8, -0.8}, {0.6, 0.6});
    req.timeLimit = 60.0;
    req.cancel = cancel.token();
    auto future = std::async(std::launch::async, [&] { return planner.plan(req); });
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    cancel.cancel();
    // Hang guard only: the planner polls the token every iteration.
    ASSERT_EQ(future.wait_for(std::chrono::seconds(20)), std::future_status::ready);
    const ArmPlan plan = future.get();
    EXPECT_EQ(plan.status, ArmPlanStatus::Cancelled);
    EXPECT_EQ(plan.error().code, core::ErrorCode::Cancelled);
}

TEST_P(ArmPlannerContract, TimesOutOnAnImpossibleQuery) {
    const JointSpace space = test::unitSpace(2);
    test::BoxWorld world = enclosedGoalWorld();
    ArmPlanner planner(space, world, 0.01);
    auto req = request({-0.8, -0.8}, {0.6, 0.6});
    req.timeLimit = 0.05;
    const ArmPlan plan = planner.plan(req);
    EXPECT_EQ(plan.status, ArmPlanStatus::Timeout);
    EXPECT_EQ(plan.error().code, core::ErrorCode::Limit);
}

TEST_P(ArmPlannerContract, SameSeedGivesTheIdenticalTrajectory) {
    const JointSpace space = tiagoArmTorsoSpace();
    test::BoxWorld world;
    test::JointBox slab{"slab", JointVector(8, -10.0), JointVector(8, 10.0)};
    slab.lo[1] = 1.2;
    slab.hi[1] = 1.5;
    slab.hi[2] = 0.3;
    world.boxes = {slab};
    ArmPlanner planner(space, world, 0.02);
    const auto req = request({0.1, 0.3, -1.0, -1.0, 1.0, 0.0, 0.0, 0.0},
                             {0.2, 2.4, -1.0, 0.5, 1.5, 1.0, -0.5, 0.5}, 1234);
    std::printf("seed 1234\n");
    const ArmPlan a = planner.plan(req);
    // Something else in between must not disturb the second run.
    (void)planner.plan(request({0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
                               {0.3, 2.0, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5}, 77));
    const ArmPlan b = planner.plan(req);
    ASSERT_TRUE(a.solved() && b.solved());
    EXPECT_EQ(a.rawPath, b.rawPath);
    EXPECT_EQ(a.path, b.path);
    EXPECT_EQ(a.trajectory.knotTimes(), b.trajectory.knotTimes());
    EXPECT_EQ(a.trajectory.knotPositions(), b.trajectory.knotPositions());
}

TEST_P(ArmPlannerContract, RejectsMalformedRequests) {
    const JointSpace space = test::unitSpace(2);
    test::BoxWorld world;
    ArmPlanner planner(space, world);
    EXPECT_EQ(planner.plan(request({0.0}, {0.5, 0.5})).status, ArmPlanStatus::BadRequest);
    auto noGoal = request({0.0, 0.0}, {0.5, 0.5});
    noGoal.goals.clear();
    EXPECT_EQ(planner.plan(noGoal).status, ArmPlanStatus::BadRequest);
    EXPECT_EQ(planner.plan(request({0.0, std::nan("")}, {0.5, 0.5})).status,
              ArmPlanStatus::BadRequest);
}

INSTANTIATE_TEST_SUITE_P(AllPlanners, ArmPlannerContract,
                         ::testing::ValuesIn(allArmPlanners().begin(), allArmPlanners().end()),
                         [](const auto& p) { return std::string(toString(p.param)); });

// One slow joint (a torso) and a box to go around: post-processing in time coordinates
// keeps the search (same seeds, same raw paths) and returns valid paths within the limits
// in joint units, ending exactly at the goal.
TEST(ArmPlannerTimeMetric, SmoothingInTimeCoordinatesKeepsTheSearchAndTheLimits) {
    JointSpace space = test::unitSpace(3);
    space.maxVelocity = {0.1, 2.0, 2.0};
    test::BoxWorld world;
    world.boxes = {{"box", {-0.3, -0.2, -0.3}, {0.3, 0.2, 0.3}}};
    world.padding = 0.01;
    ArmPlanner planner(space, world, 0.01);
    double timed = 0, euclidean = 0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
        ArmPlanRequest r;
        r.start = {0.0, -0.8, 0.0};
        r.goals = {{0.0, 0.8, 0.0}};
        r.seed = seed;
        r.timeLimit = 5.0;
        r.timeMetric = true;
        const ArmPlan a = planner.plan(r);
        r.timeMetric = false;
        const ArmPlan b = planner.plan(r);
        ASSERT_TRUE(a.solved() && b.solved()) << a.message << " / " << b.message;
        EXPECT_EQ(a.rawPath, b.rawPath) << "seed " << seed; // the same search
        // Valid and within the limits in joint units, ending exactly at the goal.
        test::BoxWorld exact = world.exact();
        MotionChecker dense(space, exact, 0.001);
        EXPECT_TRUE(dense.pathValid(a.path)) << "seed " << seed;
        EXPECT_TRUE(trajectoryValid(a.trajectory, dense)) << "seed " << seed;
        EXPECT_LE(a.trajectory.peakVelocityRatio(space.maxVelocity, 100), 1.0 + 1e-6);
        EXPECT_EQ(a.path.front(), r.start);
        EXPECT_EQ(a.path.back(), r.goals[0]);
        const auto end = a.trajectory.sample(a.trajectory.duration());
        for (std::size_t k = 0; k < 3; ++k)
            EXPECT_NEAR(end.position[k], r.goals[0][k], 1e-9);
        std::printf("seed %llu: %.2f s in time coordinates, %.2f s in joint units\n",
                    static_cast<unsigned long long>(seed), a.trajectory.duration(),
                    b.trajectory.duration());
        timed += a.trajectory.duration();
        euclidean += b.trajectory.duration();
    }
    // Measured here (8 seeds): 38.6 s against 40.1 s in joint units; not asserted, the
    // shortcuts' random points differ between the two metrics.
    EXPECT_GT(timed, 0.0);
    EXPECT_GT(euclidean, 0.0);
}

TEST(MotionChecker, StepScaleSetsTheResolutionPerJoint) {
    JointSpace space = test::unitSpace(2);
    test::BoxWorld world;
    MotionChecker plain(space, world, 0.1);
    ASSERT_TRUE(plain.motionValid(JointVector{0.0, 0.0}, JointVector{1.0, 0.0}));
    EXPECT_EQ(plain.checks(), 10u); // 9 interior states and the end
    space.stepScale = {10.0, 1.0};  // joint 0 in units ten times finer
    MotionChecker scaled(space, world, 0.1);
    ASSERT_TRUE(scaled.motionValid(JointVector{0.0, 0.0}, JointVector{1.0, 0.0}));
    EXPECT_EQ(scaled.checks(), 1u);
    ASSERT_TRUE(scaled.motionValid(JointVector{0.0, 0.0}, JointVector{0.0, 1.0}));
    EXPECT_EQ(scaled.checks(), 11u);
    space.stepScale = {1.0};
    EXPECT_FALSE(space.validate());
    space.stepScale = {1.0, 0.0};
    EXPECT_FALSE(space.validate());
}

TEST(ArmPlannerNames, ParseAndPrint) {
    for (ArmPlannerType t : allArmPlanners()) {
        auto parsed = parseArmPlanner(toString(t));
        ASSERT_TRUE(parsed);
        EXPECT_EQ(*parsed, t);
    }
    EXPECT_EQ(*parseArmPlanner("rrt*"), ArmPlannerType::RRTstar);
    EXPECT_FALSE(parseArmPlanner("prm"));
}

} // namespace
} // namespace ts::motion
