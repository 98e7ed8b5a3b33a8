// SPDX-License-Identifier: Apache-2.0
#pragma once

// Navigation function on the dilated occupancy grid, as ROS navfn does (thesis 6.1.4): a
// cost-to-goal potential over the 8-connected grid from Dijkstra (the whole field) or A*
// (only what the query needs), and the path read back from the start. Diagonal steps never
// cut a blocked corner. The grid is expected to be dilated by the robot radius already
// (world/grid_map.h), so a free cell is a collision-free position for the base centre.

#include <expected>
#include <optional>
#include <string>
#include <vector>

#include "core/cancel.h"
#include "core/result.h"
#include "geometry/grid2d.h"
#include "nav/nav_types.h"

namespace ts::nav {

enum class GridSearch : std::uint8_t { Dijkstra, AStar };

struct GridPathRequest {
    Pose2 start;
    Pose2 goal; ///< goal.theta is the final heading
    GridSearch search = GridSearch::AStar;
    /// Thesis case "start cell invalid because too close to an obstacle": search the
    /// nearest free cell within this radius (m) and start there (GridPath::startMoved).
    double startRecoveryRadius = 0.5;
    double timeLimit = 1.0; ///< s; <= 0: none
    core::CancelToken cancel;
};

struct GridPath {
    NavStatus status = NavStatus::NoPath;
    std::string message;
    std::vector<geometry::Cell> cells; ///< start cell to goal cell, 8-connected
    /// Simplified by line of sight on the grid: start, corners, goal (with goal.theta);
    /// each point's heading faces the next point. Drive::Forward throughout except a final
    /// TurnInPlace to the goal heading.
    std::vector<PathPoint> waypoints;
    bool startMoved = false; ///< the start was moved to the nearest free cell
    Pose2 start;             ///< the start actually used
    double length = 0;       ///< m, along the waypoints
    std::size_t expansions = 0;
    double time = 0; ///< s

    [[nodiscard]] bool solved() const { return status == NavStatus::Solved; }
};

[[nodiscard]] GridPath planGridPath(const geometry::Grid2D& grid, const GridPathRequest& request);

/// The navigation function: cost to reach `goal` (m) from every cell, +inf where blocked or
/// unreachable (8-connected, no corner cutting). Row-major like the grid.
[[nodiscard]] std::vector<float> navigationFunction(const geometry::Grid2D& grid,
                                                    geometry::Cell goal);

/// Nearest free cell to `from` by Euclidean cell distance within radiusCells, or nullopt.
[[nodiscard]] std::optional<geometry::Cell> nearestFreeCell(const geometry::Grid2D& grid,
                                                            geometry::Cell from, int radiusCells);

/// Every cell the segment between two world points passes through is free.
[[nodiscard]] bool segmentFree(const geometry::Grid2D& grid, double x0, double y0, double x1,
                               double y1);

/// Checks a grid is consistent (positive resolution and sizes, occupied.size()).
[[nodiscard]] core::Status validateGrid(const geometry::Grid2D& grid);

/// The start and goal cells of a base query, after the checks every base planner makes.
struct Endpoints {
    geometry::Cell start;
    geometry::Cell goal;
    Pose2 startPose;         ///< the start actually used
    bool startMoved = false; ///< the start was moved to the nearest free cell
    std::string note;        ///< says how far, when it was moved
};

struct EndpointError {
    NavStatus status = NavStatus::BadRequest;
    std::string message;
};

/// Validates the grid and the poses, refuses an occupied goal, and moves an occupied start
/// (too close to an obstacle, thesis 6.1.4) to the nearest free cell within recoveryRadius m.
[[nodiscard]] std::expected<Endpoints, EndpointError> resolveEndpoints(const geometry::Grid2D& grid,
                                                                       const Pose2& start,
                                                                       const Pose2& goal,
                                                                       double recoveryRadius);

} // namespace ts::nav
