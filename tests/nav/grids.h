// SPDX-License-Identifier: Apache-2.0
#pragma once

// Small occupancy grids for base-navigation tests.

#include <cmath>

#include "geometry/grid2d.h"
#include "nav/path_follower.h"

namespace ts::nav::test {

inline geometry::Grid2D emptyGrid(int w, int h, double res = 0.05) {
    geometry::Grid2D g;
    g.resolution = res;
    g.width = w;
    g.height = h;
    g.originX = -1.0;
    g.originY = -0.5;
    g.occupied.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
    return g;
}

inline void block(geometry::Grid2D& g, int x0, int y0, int x1, int y1) {
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
            if (g.inBounds({x, y})) g.occupied[g.index({x, y})] = 1;
}

/// 6 m x 4 m room with two walls forming an S-shaped corridor.
inline geometry::Grid2D sRoom() {
    geometry::Grid2D g = emptyGrid(120, 80);
    block(g, 0, 0, 119, 1);
    block(g, 0, 78, 119, 79);
    block(g, 0, 0, 1, 79);
    block(g, 118, 0, 119, 79);
    block(g, 38, 0, 42, 55);  // wall from the bottom
    block(g, 78, 24, 82, 79); // wall from the top
    return g;
}

/// Every point of the trajectory, sampled at 200 Hz, lies in a free cell.
inline bool trajectoryFree(const geometry::Grid2D& g, const BaseTrajectory& tr) {
    for (const auto& s : tr.sampleAtRate(200.0))
        if (g.blocked(g.cellAt(s.pose.x, s.pose.y))) return false;
    return true;
}

inline bool limitsRespected(const BaseTrajectory& tr, const BaseLimits& l) {
    for (const auto& k : tr.knots()) {
        if (k.linear > l.maxForward + 1e-9 || k.linear < -l.maxReverse - 1e-9) return false;
        if (std::abs(k.angular) > l.maxYawRate + 1e-9) return false;
    }
    return true;
}

} // namespace ts::nav::test
