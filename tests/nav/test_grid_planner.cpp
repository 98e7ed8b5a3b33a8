// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "grids.h"
#include "nav/grid_planner.h"

namespace ts::nav {
namespace {

double cellPathCost(const std::vector<geometry::Cell>& cells, double res) {
    double c = 0;
    for (std::size_t i = 1; i < cells.size(); ++i) {
        const int dx = std::abs(cells[i].x - cells[i - 1].x),
                  dy = std::abs(cells[i].y - cells[i - 1].y);
        EXPECT_LE(std::max(dx, dy), 1);
        c += (dx + dy == 2 ? std::numbers::sqrt2 : 1.0) * res;
    }
    return c;
}

TEST(GridPlanner, AStarAndDijkstraAreOptimalAndAgreeWithTheNavigationFunction) {
    const geometry::Grid2D g = test::sRoom();
    GridPathRequest req;
    req.start = {-0.7, -0.2, 0.0};
    req.goal = {4.6, 3.2, 1.0};
    const auto astar = planGridPath(g, req);
    req.search = GridSearch::Dijkstra;
    const auto dijkstra = planGridPath(g, req);
    ASSERT_TRUE(astar.solved()) << astar.message;
    ASSERT_TRUE(dijkstra.solved()) << dijkstra.message;
    const double ca = cellPathCost(astar.cells, g.resolution);
    const double cd = cellPathCost(dijkstra.cells, g.resolution);
    EXPECT_NEAR(ca, cd, 1e-9);
    // Cross-check against the full navigation function (brute-force Dijkstra from the goal).
    const auto field = navigationFunction(g, g.cellAt(req.goal.x, req.goal.y));
    EXPECT_NEAR(ca, field[g.index(g.cellAt(req.start.x, req.start.y))], 1e-4);
    EXPECT_LT(astar.expansions, dijkstra.expansions);
}

TEST(GridPlanner, PathsNeverEnterOccupiedCellsAndEndAtTheGoalHeading) {
    const geometry::Grid2D g = test::sRoom();
    GridPathRequest req;
    req.start = {-0.7, -0.2, 2.0};
    req.goal = {4.6, 3.2, -2.5};
    const auto path = planGridPath(g, req);
    ASSERT_TRUE(path.solved());
    for (const auto& c : path.cells)
        EXPECT_FALSE(g.blocked(c));
    for (std::size_t i = 1; i < path.waypoints.size(); ++i)
        EXPECT_TRUE(segmentFree(g, path.waypoints[i - 1].pose.x, path.waypoints[i - 1].pose.y,
                                path.waypoints[i].pose.x, path.waypoints[i].pose.y));
    const BaseTrajectory tr = followPath(path.waypoints);
    EXPECT_TRUE(test::trajectoryFree(g, tr));
    EXPECT_TRUE(test::limitsRespected(tr, BaseLimits{}));
    const auto end = tr.sample(tr.duration());
    EXPECT_NEAR(end.pose.x, req.goal.x, 1e-9);
    EXPECT_NEAR(end.pose.y, req.goal.y, 1e-9);
    EXPECT_NEAR(wrapAngle(end.pose.theta - req.goal.theta), 0.0, 1e-9);
}

TEST(GridPlanner, MovesAStartThatIsTooCloseToAnObstacle) {
    const geometry::Grid2D g = test::sRoom();
    GridPathRequest req;
    req.start = {-1.0 + 0.05 * 40 + 0.02, 0.5, 0.0}; // inside the first wall
    req.goal = {4.6, 3.2, 0.0};
    ASSERT_TRUE(g.blocked(g.cellAt(req.start.x, req.start.y)));
    const auto path = planGridPath(g, req);
    ASSERT_TRUE(path.solved()) << path.message;
    EXPECT_TRUE(path.startMoved);
    EXPECT_NE(path.message.find("nearest free cell"), std::string::npos);
    EXPECT_FALSE(g.blocked(g.cellAt(path.start.x, path.start.y)));
    EXPECT_LE(std::hypot(path.start.x - req.start.x, path.start.y - req.start.y), 0.15);

    req.startRecoveryRadius = 0.0;
    EXPECT_EQ(planGridPath(g, req).status, NavStatus::StartOccupied);
}

TEST(GridPlanner, ReportsOccupiedGoalsAndUnreachableGoals) {
    geometry::Grid2D g = test::sRoom();
    GridPathRequest req;
    req.start = {-0.7, -0.2, 0.0};
    req.goal = {1.0, 0.5, 0.0}; // in the wall
    EXPECT_EQ(planGridPath(g, req).status, NavStatus::GoalOccupied);
    req.goal = {40.0, 0.5, 0.0};
    EXPECT_EQ(planGridPath(g, req).status, NavStatus::GoalOccupied);
    // Close the corridor: the goal side becomes unreachable.
    test::block(g, 38, 55, 42, 79);
    req.goal = {4.6, 3.2, 0.0};
    const auto r = planGridPath(g, req);
    EXPECT_EQ(r.status, NavStatus::NoPath);
    EXPECT_EQ(navError(r.status, r.message).code, core::ErrorCode::Unsolvable);
}

TEST(GridPlanner, DiagonalsDoNotCutCorners) {
    geometry::Grid2D g = test::emptyGrid(3, 3, 1.0);
    g.originX = g.originY = 0;
    test::block(g, 1, 0, 1, 0);
    test::block(g, 0, 1, 0, 1);
    GridPathRequest req;
    req.start = {0.5, 0.5, 0};
    req.goal = {1.5, 1.5, 0};
    EXPECT_EQ(planGridPath(g, req).status, NavStatus::NoPath);
}

TEST(GridPlanner, CancelledAndMalformedRequests) {
    const geometry::Grid2D g = test::sRoom();
    core::CancelSource cancel;
    cancel.cancel();
    GridPathRequest req;
    req.start = {-0.7, -0.2, 0.0};
    req.goal = {4.6, 3.2, 0.0};
    req.cancel = cancel.token();
    EXPECT_EQ(planGridPath(g, req).status, NavStatus::Cancelled);
    geometry::Grid2D bad = g;
    bad.occupied.pop_back();
    EXPECT_EQ(planGridPath(bad, GridPathRequest{}).status, NavStatus::BadRequest);
    GridPathRequest nanReq;
    nanReq.start.x = std::nan("");
    EXPECT_EQ(planGridPath(g, nanReq).status, NavStatus::BadRequest);
}

TEST(GridPlanner, NearestFreeCellIsTheClosestByBruteForce) {
    geometry::Grid2D g = test::emptyGrid(30, 30, 0.1);
    test::block(g, 5, 5, 20, 14);
    const geometry::Cell from{9, 12};
    const auto found = nearestFreeCell(g, from, 10);
    ASSERT_TRUE(found);
    long best = 1L << 40;
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 30; ++x)
            if (!g.blocked({x, y}))
                best = std::min(best, long((x - 9) * (x - 9) + (y - 12) * (y - 12)));
    EXPECT_EQ(long((found->x - 9) * (found->x - 9) + (found->y - 12) * (found->y - 12)), best);
}

} // namespace
} // namespace ts::nav
