// SPDX-License-Identifier: Apache-2.0
#include "nav/grid_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>

#include "core/stopwatch.h"

namespace ts::nav {
namespace {

using geometry::Cell;
using geometry::Grid2D;

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
constexpr double kSqrt2 = std::numbers::sqrt2;

// Octile distance in cells: exact 8-connected cost on an empty grid.
double octile(Cell a, Cell b) {
    const int dx = std::abs(a.x - b.x), dy = std::abs(a.y - b.y);
    return (kSqrt2 - 1.0) * std::min(dx, dy) + std::max(dx, dy);
}

bool stepAllowed(const Grid2D& grid, Cell c, int k) {
    const Cell n{c.x + kDx[k], c.y + kDy[k]};
    if (grid.blocked(n)) return false;
    if (k >= 4) // diagonal: both orthogonal neighbours must be free (no corner cutting)
        return !grid.blocked({c.x + kDx[k], c.y}) && !grid.blocked({c.x, c.y + kDy[k]});
    return true;
}

struct Node {
    double f;
    std::int32_t index;
    bool operator>(const Node& o) const { return f > o.f || (f == o.f && index > o.index); }
};

} // namespace

const char* toString(NavStatus status) {
    switch (status) {
    case NavStatus::Solved: return "solved";
    case NavStatus::StartOccupied: return "start occupied";
    case NavStatus::GoalOccupied: return "goal occupied";
    case NavStatus::NoPath: return "no path";
    case NavStatus::Timeout: return "timeout";
    case NavStatus::Cancelled: return "cancelled";
    case NavStatus::BadRequest: return "bad request";
    }
    return "?";
}

core::Error navError(NavStatus status, const std::string& message) {
    core::ErrorCode code = core::ErrorCode::Internal;
    switch (status) {
    case NavStatus::Solved: code = core::ErrorCode::Internal; break;
    case NavStatus::StartOccupied:
    case NavStatus::GoalOccupied:
    case NavStatus::NoPath: code = core::ErrorCode::Unsolvable; break;
    case NavStatus::Timeout: code = core::ErrorCode::Limit; break;
    case NavStatus::Cancelled: code = core::ErrorCode::Cancelled; break;
    case NavStatus::BadRequest: code = core::ErrorCode::BadInput; break;
    }
    return core::Error(code, "base path: " + message);
}

double wrapAngle(double a) {
    a = std::remainder(a, 2 * std::numbers::pi);
    if (a <= -std::numbers::pi) a += 2 * std::numbers::pi;
    return a;
}

core::Status validateGrid(const Grid2D& grid) {
    if (!(grid.resolution > 0) || !std::isfinite(grid.resolution))
        return core::fail(core::badInput("grid resolution must be positive"));
    if (grid.width <= 0 || grid.height <= 0) return core::fail(core::badInput("grid has no cells"));
    if (static_cast<long long>(grid.width) * grid.height > (1LL << 28))
        return core::fail(core::badInput("grid is too large"));
    if (grid.occupied.size() != static_cast<std::size_t>(grid.width) * grid.height)
        return core::fail(core::badInput("grid occupancy has " +
                                         std::to_string(grid.occupied.size()) +
                                         " cells, expected width * height"));
    if (!std::isfinite(grid.originX) || !std::isfinite(grid.originY))
        return core::fail(core::badInput("grid origin is not finite"));
    return {};
}

std::optional<Cell> nearestFreeCell(const Grid2D& grid, Cell from, int radiusCells) {
    std::optional<Cell> best;
    long long bestD = std::numeric_limits<long long>::max();
    for (int r = 0; r <= radiusCells; ++r) {
        // Ring r: every candidate at Chebyshev distance r; the nearest by Euclidean distance
        // may sit on ring r+1 only if its squared distance beats ours, checked by bestD.
        if (best && static_cast<long long>(r) * r > bestD) break;
        for (int dy = -r; dy <= r; ++dy)
            for (int dx = -r; dx <= r; ++dx) {
                if (std::max(std::abs(dx), std::abs(dy)) != r) continue;
                const Cell c{from.x + dx, from.y + dy};
                if (grid.blocked(c)) continue;
                const long long d =
                    static_cast<long long>(dx) * dx + static_cast<long long>(dy) * dy;
                if (d < bestD) {
                    bestD = d;
                    best = c;
                }
            }
    }
    return best;
}

bool segmentFree(const Grid2D& grid, double x0, double y0, double x1, double y1) {
    // Amanatides & Woo voxel traversal in cell units.
    const double fx0 = (x0 - grid.originX) / grid.resolution;
    const double fy0 = (y0 - grid.originY) / grid.resolution;
    const double fx1 = (x1 - grid.originX) / grid.resolution;
    const double fy1 = (y1 - grid.originY) / grid.resolution;
    Cell c{static_cast<int>(std::floor(fx0)), static_cast<int>(std::floor(fy0))};
    const Cell end{static_cast<int>(std::floor(fx1)), static_cast<int>(std::floor(fy1))};
    const double dx = fx1 - fx0, dy = fy1 - fy0;
    const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
    const double inf = std::numeric_limits<double>::infinity();
    const double tdx = dx != 0 ? std::abs(1.0 / dx) : inf;
    const double tdy = dy != 0 ? std::abs(1.0 / dy) : inf;
    double tmx = dx != 0 ? (dx > 0 ? (c.x + 1 - fx0) : (fx0 - c.x)) * tdx : inf;
    double tmy = dy != 0 ? (dy > 0 ? (c.y + 1 - fy0) : (fy0 - c.y)) * tdy : inf;
    const int maxSteps = std::abs(end.x - c.x) + std::abs(end.y - c.y) + 2;
    for (int i = 0; i <= maxSteps; ++i) {
        if (grid.blocked(c)) return false;
        if (c == end) return true;
        if (std::abs(tmx - tmy) < 1e-12) {
            // Through a corner exactly: both side cells must be free as well.
            if (grid.blocked({c.x + sx, c.y}) || grid.blocked({c.x, c.y + sy})) return false;
            c.x += sx;
            c.y += sy;
            tmx += tdx;
            tmy += tdy;
        } else if (tmx < tmy) {
            c.x += sx;
            tmx += tdx;
        } else {
            c.y += sy;
            tmy += tdy;
        }
    }
    return !grid.blocked(end);
}

std::vector<float> navigationFunction(const Grid2D& grid, Cell goal) {
    const std::size_t n =
        static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height);
    std::vector<float> pot(n, std::numeric_limits<float>::infinity());
    if (!validateGrid(grid) || grid.blocked(goal)) return pot;
    std::vector<double> g(n, std::numeric_limits<double>::infinity());
    std::priority_queue<Node, std::vector<Node>, std::greater<>> open;
    g[grid.index(goal)] = 0;
    open.push({0, static_cast<std::int32_t>(grid.index(goal))});
    while (!open.empty()) {
        const Node top = open.top();
        open.pop();
        const auto idx = static_cast<std::size_t>(top.index);
        if (top.f > g[idx]) continue;
        const Cell c{static_cast<int>(idx % grid.width), static_cast<int>(idx / grid.width)};
        for (int k = 0; k < 8; ++k) {
            // Moves are symmetric (corner rule included), so cost-from equals cost-to.
            if (!stepAllowed(grid, c, k)) continue;
            const Cell nb{c.x + kDx[k], c.y + kDy[k]};
            const std::size_t ni = grid.index(nb);
            const double ng = g[idx] + (k >= 4 ? kSqrt2 : 1.0);
            if (ng < g[ni]) {
                g[ni] = ng;
                open.push({ng, static_cast<std::int32_t>(ni)});
            }
        }
    }
    for (std::size_t i = 0; i < n; ++i)
        if (std::isfinite(g[i])) pot[i] = static_cast<float>(g[i] * grid.resolution);
    return pot;
}

std::expected<Endpoints, EndpointError> resolveEndpoints(const Grid2D& grid, const Pose2& start,
                                                         const Pose2& goal, double recoveryRadius) {
    const auto fail = [](NavStatus s, std::string msg) {
        return std::unexpected(EndpointError{s, std::move(msg)});
    };
    if (auto ok = validateGrid(grid); !ok) return fail(NavStatus::BadRequest, ok.error().message);
    for (double v : {start.x, start.y, start.theta, goal.x, goal.y, goal.theta})
        if (!std::isfinite(v)) return fail(NavStatus::BadRequest, "pose is not finite");
    Endpoints out;
    out.start = grid.cellAt(start.x, start.y);
    out.goal = grid.cellAt(goal.x, goal.y);
    out.startPose = start;
    if (grid.blocked(out.goal))
        return fail(NavStatus::GoalOccupied,
                    grid.inBounds(out.goal) ? "goal cell is occupied" : "goal is off the map");
    if (grid.blocked(out.start)) {
        const double radius = std::max(0.0, recoveryRadius);
        const auto free =
            nearestFreeCell(grid, out.start, static_cast<int>(std::ceil(radius / grid.resolution)));
        if (!free)
            return fail(NavStatus::StartOccupied,
                        "start cell is occupied (too close to an obstacle) and no free cell lies "
                        "within " +
                            std::to_string(radius) + " m");
        out.startMoved = true;
        out.startPose = {grid.centreX(*free), grid.centreY(*free), start.theta};
        out.note =
            "start was too close to an obstacle; moved " +
            std::to_string(std::hypot(out.startPose.x - start.x, out.startPose.y - start.y)) +
            " m to the nearest free cell";
        out.start = *free;
    }
    return out;
}

GridPath planGridPath(const Grid2D& grid, const GridPathRequest& request) {
    core::Stopwatch clock;
    GridPath out;
    out.start = request.start;
    const auto done = [&](NavStatus s, std::string msg) {
        out.status = s;
        out.message = std::move(msg);
        out.time = clock.seconds();
        return out;
    };
    const auto ends =
        resolveEndpoints(grid, request.start, request.goal, request.startRecoveryRadius);
    if (!ends) return done(ends.error().status, ends.error().message);
    const Cell start = ends->start;
    const Cell goal = ends->goal;
    out.start = ends->startPose;
    out.startMoved = ends->startMoved;
    out.message = ends->note;

    const core::Deadline deadline(request.timeLimit, request.cancel);
    const std::size_t n =
        static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height);
    std::vector<double> g(n, std::numeric_limits<double>::infinity());
    std::vector<std::int32_t> parent(n, -1);
    std::priority_queue<Node, std::vector<Node>, std::greater<>> open;
    const bool astar = request.search == GridSearch::AStar;
    const auto h = [&](Cell c) { return astar ? octile(c, goal) : 0.0; };
    const std::size_t si = grid.index(start), gi = grid.index(goal);
    g[si] = 0;
    open.push({h(start), static_cast<std::int32_t>(si)});
    bool found = false;
    while (!open.empty()) {
        if ((out.expansions & 1023) == 0 && deadline.stop()) {
            const bool cancelled = deadline.cancelled();
            return done(cancelled ? NavStatus::Cancelled : NavStatus::Timeout,
                        cancelled ? "cancelled" : "no path within the time limit");
        }
        const Node top = open.top();
        open.pop();
        const auto idx = static_cast<std::size_t>(top.index);
        const Cell c{static_cast<int>(idx % grid.width), static_cast<int>(idx / grid.width)};
        if (top.f > g[idx] + h(c) + 1e-9) continue;
        ++out.expansions;
        if (idx == gi) {
            found = true;
            break;
        }
        for (int k = 0; k < 8; ++k) {
            if (!stepAllowed(grid, c, k)) continue;
            const Cell nb{c.x + kDx[k], c.y + kDy[k]};
            const std::size_t ni = grid.index(nb);
            const double ng = g[idx] + (k >= 4 ? kSqrt2 : 1.0);
            if (ng < g[ni]) {
                g[ni] = ng;
                parent[ni] = static_cast<std::int32_t>(idx);
                open.push({ng + h(nb), static_cast<std::int32_t>(ni)});
            }
        }
    }
    if (!found) return done(NavStatus::NoPath, "no collision-free path from start to goal");

    for (auto i = static_cast<std::int32_t>(gi); i >= 0; i = parent[static_cast<std::size_t>(i)])
        out.cells.push_back({static_cast<int>(i % grid.width), static_cast<int>(i / grid.width)});
    std::reverse(out.cells.begin(), out.cells.end());

    // Candidate points: the exact start and goal, cell centres between; then greedy line of
    // sight keeps only the corners.
    std::vector<std::pair<double, double>> pts;
    pts.emplace_back(out.start.x, out.start.y);
    for (std::size_t i = 1; i + 1 < out.cells.size(); ++i)
        pts.emplace_back(grid.centreX(out.cells[i]), grid.centreY(out.cells[i]));
    if (out.cells.size() > 1) pts.emplace_back(request.goal.x, request.goal.y);
    std::vector<std::pair<double, double>> kept{pts.front()};
    std::size_t anchor = 0;
    for (std::size_t j = 1; j < pts.size(); ++j) {
        const bool last = j + 1 == pts.size();
        if (!last && segmentFree(grid, pts[anchor].first, pts[anchor].second, pts[j + 1].first,
                                 pts[j + 1].second))
            continue;
        kept.push_back(pts[j]);
        anchor = j;
    }
    out.waypoints.push_back({out.start, Drive::Forward});
    for (std::size_t i = 1; i < kept.size(); ++i) {
        const double heading =
            std::atan2(kept[i].second - kept[i - 1].second, kept[i].first - kept[i - 1].first);
        out.waypoints.push_back({{kept[i].first, kept[i].second, heading}, Drive::Forward});
        out.length +=
            std::hypot(kept[i].first - kept[i - 1].first, kept[i].second - kept[i - 1].second);
    }
    out.waypoints.push_back(
        {{request.goal.x, request.goal.y, request.goal.theta}, Drive::TurnInPlace});
    out.status = NavStatus::Solved;
    if (out.message.empty()) out.message = "solved";
    out.time = clock.seconds();
    return out;
}

} // namespace ts::nav
