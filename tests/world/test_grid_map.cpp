// SPDX-License-Identifier: Apache-2.0
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "world/furniture.h"
#include "world/grid_map.h"

namespace ts::world {
namespace {

using Eigen::Vector3d;
using geometry::Cell;
using geometry::Grid2D;
using geometry::Pose;

Entity box(std::string name, Vector3d size, Pose pose) {
    Entity e;
    e.name = std::move(name);
    e.kind = EntityKind::Furniture;
    e.local = pose;
    e.shapes.push_back({geometry::Box{size}, {}, {}});
    return e;
}

TEST(GridMap, ProjectsABoxOntoTheCellsItCovers) {
    Scene s;
    ASSERT_TRUE(s.add(box("b", Vector3d(1.02, 0.47, 0.5), Pose::fromXyz(2.003, 1.001, 0.25))));
    GridMapOptions opt;
    opt.resolution = 0.05;
    opt.padding = 0.5;
    const Grid2D g = projectScene(s, opt);
    const double bx0 = 2.003 - 0.51, bx1 = 2.003 + 0.51, by0 = 1.001 - 0.235, by1 = 1.001 + 0.235;
    int mismatches = 0;
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
            const double cx0 = g.originX + x * g.resolution, cy0 = g.originY + y * g.resolution;
            const bool expect =
                cx0 <= bx1 && cx0 + g.resolution >= bx0 && cy0 <= by1 && cy0 + g.resolution >= by0;
            mismatches += (g.occupied[g.index({x, y})] != 0) != expect;
        }
    EXPECT_EQ(mismatches, 0);
    EXPECT_TRUE(g.blocked(g.cellAt(2.0, 1.0)));
    EXPECT_FALSE(g.blocked(g.cellAt(2.0, 1.3)));
    EXPECT_TRUE(g.blocked({-1, 0})); // outside counts as blocked
}

TEST(GridMap, HeightRangeAndIgnoredEntities) {
    Scene s;
    const auto high = *s.add(box("lamp", Vector3d(0.3, 0.3, 0.1), Pose::fromXyz(0, 0, 2.5)));
    const auto low = *s.add(box("crate", Vector3d(0.3, 0.3, 0.3), Pose::fromXyz(1, 0, 0.15)));
    (void)high;
    GridMapOptions opt;
    Grid2D g = projectScene(s, opt);
    EXPECT_FALSE(g.blocked(g.cellAt(0, 0)));
    EXPECT_TRUE(g.blocked(g.cellAt(1, 0)));
    opt.ignore = {low};
    opt.include = {Eigen::Vector2d(1, 0)};
    g = projectScene(s, opt);
    EXPECT_FALSE(g.blocked(g.cellAt(1, 0)));
}

TEST(GridMap, RotatedTableFootprint) {
    Scene s;
    TableParams tp;
    tp.width = 1.0;
    tp.depth = 0.4;
    ASSERT_TRUE(s.add(*makeTable("t", tp, Pose::fromXyzYaw(0, 0, 0, M_PI / 4))));
    GridMapOptions opt;
    opt.resolution = 0.02;
    const Grid2D g = projectScene(s, opt);
    // Along the rotated long axis the table reaches ~0.5 m, across it only ~0.2 m.
    const double d = 0.45 / std::sqrt(2.0);
    EXPECT_TRUE(g.blocked(g.cellAt(d, d)));
    EXPECT_FALSE(g.blocked(g.cellAt(d, -d)));
}

TEST(GridMap, DilationMatchesBruteForceCircularMask) {
    constexpr std::uint64_t kSeed = 99;
    std::printf("seed %llu\n", static_cast<unsigned long long>(kSeed));
    core::Rng rng(kSeed);
    for (int trial = 0; trial < 5; ++trial) {
        Grid2D g;
        g.resolution = 0.05;
        g.width = 37 + trial;
        g.height = 23 + 2 * trial;
        g.occupied.assign(static_cast<std::size_t>(g.width) * g.height, 0);
        for (auto& c : g.occupied)
            c = rng.uniform01() < 0.03 ? 1 : 0;
        const double radius = rng.uniform(0.0, 0.4);
        std::vector<float> dist;
        const Grid2D d = dilate(g, radius, &dist);
        for (int y = 0; y < g.height; ++y)
            for (int x = 0; x < g.width; ++x) {
                double best = std::numeric_limits<double>::infinity();
                for (int v = 0; v < g.height; ++v)
                    for (int u = 0; u < g.width; ++u)
                        if (g.occupied[g.index({u, v})])
                            best = std::min(best, std::hypot(u - x, v - y) * g.resolution);
                ASSERT_EQ(d.occupied[d.index({x, y})] != 0, best <= radius + 1e-9)
                    << x << "," << y << " r=" << radius;
                if (std::isfinite(best))
                    ASSERT_NEAR(dist[d.index({x, y})], best, 1e-5);
                else
                    ASSERT_TRUE(std::isinf(dist[d.index({x, y})]));
            }
    }
}

TEST(GridMap, NearestFreeCellMatchesBruteForce) {
    core::Rng rng(5);
    Grid2D g;
    g.width = 30;
    g.height = 20;
    g.occupied.assign(600, 0);
    for (auto& c : g.occupied)
        c = rng.uniform01() < 0.6 ? 1 : 0;
    for (int k = 0; k < 50; ++k) {
        const Cell from{static_cast<int>(rng.below(30)), static_cast<int>(rng.below(20))};
        const auto got = nearestFreeCell(g, from, 100.0);
        double best = std::numeric_limits<double>::infinity();
        for (int y = 0; y < g.height; ++y)
            for (int x = 0; x < g.width; ++x)
                if (!g.blocked({x, y})) best = std::min(best, std::hypot(x - from.x, y - from.y));
        ASSERT_TRUE(got);
        EXPECT_FALSE(g.blocked(*got));
        EXPECT_DOUBLE_EQ(std::hypot(got->x - from.x, got->y - from.y), best);
    }
    Grid2D full = g;
    std::fill(full.occupied.begin(), full.occupied.end(), 1);
    EXPECT_FALSE(nearestFreeCell(full, {3, 3}, 100.0));
}

TEST(GridMap, BuildDilatesByTheRobotRadius) {
    Scene s;
    ASSERT_TRUE(s.add(box("b", Vector3d(0.2, 0.2, 0.5), Pose::fromXyz(0, 0, 0.25))));
    GridMapOptions opt;
    opt.robotRadius = 0.3;
    opt.include = {Eigen::Vector2d(2, 2)};
    const GridMap m = buildGridMap(s, opt);
    EXPECT_TRUE(isFree(m.occupancy, 0.25, 0.0));
    EXPECT_FALSE(isFree(m.dilated, 0.25, 0.0));
    EXPECT_TRUE(isFree(m.dilated, 0.5, 0.0));
    EXPECT_TRUE(isFree(m.dilated, 2.0, 2.0)); // included in the map area
    EXPECT_EQ(m.clearance.size(), m.dilated.occupied.size());
}

} // namespace
} // namespace ts::world
