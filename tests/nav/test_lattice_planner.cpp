// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>

#include "grids.h"
#include "nav/lattice_planner.h"

namespace ts::nav {
namespace {

TEST(LatticePlanner, PrimitivesEndOnTheirCellAndHeading) {
    const geometry::Grid2D g = test::emptyGrid(10, 10);
    const LatticePlanner planner(g);
    for (int h = 0; h < kLatticeHeadings; ++h) {
        const auto& prims = planner.primitives(h);
        ASSERT_EQ(prims.size(), 9u);
        for (const auto& p : prims) {
            EXPECT_EQ(p.startHeading, h);
            ASSERT_FALSE(p.poses.empty());
            EXPECT_NEAR(p.poses.back().x, p.dx * g.resolution, 1e-9);
            EXPECT_NEAR(p.poses.back().y, p.dy * g.resolution, 1e-9);
            EXPECT_NEAR(
                wrapAngle(p.poses.back().theta - LatticePlanner::headingAngle(p.endHeading)), 0.0,
                1e-9);
            EXPECT_GT(p.cost, 0.0);
            const auto has = [&](int x, int y) {
                for (const auto& c : p.swept)
                    if (c.x == x && c.y == y) return true;
                return false;
            };
            EXPECT_TRUE(has(0, 0));
            EXPECT_TRUE(has(p.dx, p.dy));
        }
        // Straight forward is the cheapest way to make progress per metre.
        const double fwdPerM = prims[0].cost / std::hypot(prims[0].dx, prims[0].dy);
        const double backPerM = prims[2].cost / std::hypot(prims[2].dx, prims[2].dy);
        const double arcPerM = prims[5].cost / std::hypot(prims[5].dx, prims[5].dy);
        EXPECT_LT(fwdPerM, arcPerM);
        EXPECT_LT(fwdPerM, backPerM);
        // The two backward arcs: reversing turns the heading one step, and the base moves
        // against the way it faces.
        for (std::size_t i : {7u, 8u}) {
            const MotionPrimitive& b = prims[i];
            EXPECT_EQ(b.drive, Drive::Backward);
            EXPECT_NE(b.endHeading, h);
            const double th = LatticePlanner::headingAngle(h);
            EXPECT_LT(b.dx * std::cos(th) + b.dy * std::sin(th), 0.0);
        }
    }
    EXPECT_EQ(LatticePlanner::nearestHeading(0.05), 0);
    EXPECT_EQ(LatticePlanner::nearestHeading(3.1), 8);
}

TEST(LatticePlanner, AnytimeSolutionsImproveAndEndOptimal) {
    const geometry::Grid2D g = test::sRoom();
    LatticePlanner planner(g);
    LatticeRequest req;
    req.start = {-0.7, -0.2, 0.0};
    req.goal = {4.6, 3.2, 1.57};
    req.timeLimit = 30.0;
    const auto result = planner.plan(req);
    ASSERT_TRUE(result.solved()) << result.message;
    ASSERT_FALSE(result.iterations.empty());
    EXPECT_DOUBLE_EQ(result.iterations.front().epsilon, 3.0);
    EXPECT_DOUBLE_EQ(result.iterations.back().epsilon, 1.0);
    for (std::size_t i = 1; i < result.iterations.size(); ++i) {
        EXPECT_LT(result.iterations[i].epsilon, result.iterations[i - 1].epsilon);
        EXPECT_LE(result.iterations[i].cost, result.iterations[i - 1].cost + 1e-9);
    }
    // Cross-check: the final ARA* iteration is optimal, as plain A* (epsilon 1) is.
    LatticeOptions astar;
    astar.initialEpsilon = 1.0;
    LatticePlanner optimal(g, astar);
    const auto best = optimal.plan(req);
    ASSERT_TRUE(best.solved());
    EXPECT_NEAR(result.cost, best.cost, 1e-9);
    // Each ARA* solution is within its epsilon of the optimum.
    for (const auto& it : result.iterations)
        EXPECT_LE(it.cost, it.epsilon * best.cost + 1e-9);
}

TEST(LatticePlanner, PathsStayFreeAndEndAtTheGoalHeading) {
    const geometry::Grid2D g = test::sRoom();
    LatticePlanner planner(g);
    LatticeRequest req;
    req.start = {-0.7, -0.2, 2.5};
    req.goal = {4.6, 3.2, -0.3};
    req.timeLimit = 30.0;
    const auto result = planner.plan(req);
    ASSERT_TRUE(result.solved()) << result.message;
    for (const auto& p : result.path)
        EXPECT_FALSE(g.blocked(g.cellAt(p.pose.x, p.pose.y)));
    const BaseTrajectory tr = followPath(result.path);
    EXPECT_TRUE(test::trajectoryFree(g, tr));
    EXPECT_TRUE(test::limitsRespected(tr, BaseLimits{}));
    const auto end = tr.sample(tr.duration());
    EXPECT_NEAR(end.pose.x, req.goal.x, 1e-9);
    EXPECT_NEAR(end.pose.y, req.goal.y, 1e-9);
    EXPECT_NEAR(wrapAngle(end.pose.theta - req.goal.theta), 0.0, 1e-9);
}

TEST(LatticePlanner, FirstSolutionOnlyStopsAfterOneIteration) {
    const geometry::Grid2D g = test::sRoom();
    LatticePlanner planner(g);
    LatticeRequest req;
    req.start = {-0.7, -0.2, 0.0};
    req.goal = {4.6, 3.2, 0.0};
    req.firstSolutionOnly = true;
    const auto result = planner.plan(req);
    ASSERT_TRUE(result.solved());
    EXPECT_EQ(result.iterations.size(), 1u);
    EXPECT_GT(result.firstSolutionTime, 0.0);
}

TEST(LatticePlanner, MovesAStartNextToAWallAndReportsFailures) {
    geometry::Grid2D g = test::sRoom();
    LatticePlanner planner(g);
    LatticeRequest req;
    req.start = {-1.0 + 0.05 * 40 + 0.02, 0.5, 0.0};
    req.goal = {4.6, 3.2, 0.0};
    const auto moved = planner.plan(req);
    ASSERT_TRUE(moved.solved()) << moved.message;
    EXPECT_TRUE(moved.startMoved);
    EXPECT_NE(moved.message.find("nearest free cell"), std::string::npos);

    req.start = {-0.7, -0.2, 0.0};
    req.goal = {1.0, 0.5, 0.0};
    EXPECT_EQ(planner.plan(req).status, NavStatus::GoalOccupied);

    core::CancelSource cancel;
    cancel.cancel();
    req.goal = {4.6, 3.2, 0.0};
    req.cancel = cancel.token();
    EXPECT_EQ(planner.plan(req).status, NavStatus::Cancelled);

    test::block(g, 38, 55, 42, 79); // the grid is held by reference
    req.cancel = {};
    EXPECT_EQ(planner.plan(req).status, NavStatus::NoPath);
}

TEST(LatticePlanner, NarrowPassageNeedsTheRightHeading) {
    // A one-cell-wide horizontal slot: only straight motion along x passes through.
    geometry::Grid2D g = test::emptyGrid(60, 21);
    test::block(g, 25, 0, 35, 9);
    test::block(g, 25, 11, 35, 20);
    LatticePlanner planner(g);
    LatticeRequest req;
    req.start = {g.centreX({5, 10}), g.centreY({5, 10}), 1.57};
    req.goal = {g.centreX({55, 10}), g.centreY({55, 10}), 3.14};
    req.timeLimit = 30.0;
    const auto result = planner.plan(req);
    ASSERT_TRUE(result.solved()) << result.message;
    EXPECT_TRUE(test::trajectoryFree(g, followPath(result.path)));
}

TEST(LatticePlanner, BacksOutOfADeadEndOnAnArcWhenTurningInPlaceIsCostly) {
    // The base faces the end of a pocket; with turning in place made very expensive the
    // cheapest way out reverses along an arc.
    geometry::Grid2D g = test::emptyGrid(60, 60);
    test::block(g, 30, 0, 59, 25);
    test::block(g, 30, 35, 59, 59);
    test::block(g, 58, 25, 59, 35);
    LatticeOptions options;
    options.turnWeight = 1000.0;
    LatticePlanner planner(g, options);
    LatticeRequest req;
    req.start = {g.centreX({50, 30}), g.centreY({50, 30}), 0.0};
    req.goal = {g.centreX({10, 50}), g.centreY({10, 50}), 0.0};
    req.timeLimit = 30.0;
    const auto result = planner.plan(req);
    ASSERT_TRUE(result.solved()) << result.message;
    bool reversedOnArc = false;
    for (std::size_t i = 1; i < result.path.size(); ++i)
        if (result.path[i].drive == Drive::Backward &&
            std::abs(wrapAngle(result.path[i].pose.theta - result.path[i - 1].pose.theta)) > 1e-6)
            reversedOnArc = true;
    EXPECT_TRUE(reversedOnArc);
    const BaseTrajectory tr = followPath(result.path);
    EXPECT_TRUE(test::trajectoryFree(g, tr));
    EXPECT_TRUE(test::limitsRespected(tr, BaseLimits{}));
}

} // namespace
} // namespace ts::nav
