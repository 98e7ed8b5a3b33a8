// SPDX-License-Identifier: Apache-2.0
#include <cstdio>

#include <gtest/gtest.h>

#include "world/furniture.h"
#include "world/support.h"

namespace ts::world {
namespace {

using Eigen::Vector3d;
using geometry::Pose;

struct Fixture : ::testing::Test {
    Scene s;
    EntityId table{};
    EntityId cube1{};
    void SetUp() override {
        TableParams tp;
        tp.width = 0.8;
        tp.depth = 0.6;
        tp.height = 0.72;
        table = *s.add(*makeTable("table-1", tp, Pose::fromXyzYaw(1, 0, 0, 0.3)));
        Entity c;
        c.name = "cube1";
        c.graspable = true;
        c.parent = table;
        c.parentSurface = "top";
        c.local = Pose::fromXyz(0.1, 0.1, 0.025);
        c.shapes.push_back({geometry::Box{Vector3d::Constant(0.05)}, {}, {}});
        cube1 = *s.add(std::move(c));
    }
};

TEST_F(Fixture, RestingOn) {
    const SurfaceRef top{table, "top"};
    EXPECT_TRUE(restingOn(s, cube1, top));
    EXPECT_EQ(surfaceUnder(s, cube1), top);
    ASSERT_TRUE(s.setLocalPose(cube1, Pose::fromXyz(0.1, 0.1, 0.05))); // 2.5 cm above
    EXPECT_FALSE(restingOn(s, cube1, top));
    ASSERT_TRUE(s.setLocalPose(cube1, Pose::fromXyz(0.5, 0.1, 0.025))); // beyond the edge
    EXPECT_FALSE(restingOn(s, cube1, top));
    // Lying on a side still rests (rotated 90 degrees about x).
    ASSERT_TRUE(s.setLocalPose(
        cube1, Pose(Vector3d(0, 0, 0.025),
                    Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitX())))));
    EXPECT_TRUE(restingOn(s, cube1, top));
    EXPECT_NEAR(restingOffset(*s.find(cube1)), 0.025, 1e-12);
}

TEST_F(Fixture, SampleFreeSpotIsDeterministicInsideAndFree) {
    constexpr std::uint64_t kSeed = 42;
    std::printf("seed %llu\n", static_cast<unsigned long long>(kSeed));
    const SurfaceRef top{table, "top"};
    const Footprint fp = footprintOf(*s.find(cube1));
    EXPECT_NEAR(fp.sizeX, 0.05, 1e-12);
    EXPECT_NEAR(fp.originHeight, 0.025, 1e-12);
    core::Rng a(kSeed), b(kSeed);
    for (int i = 0; i < 30; ++i) {
        const auto p = sampleFreeSpot(a, s, top, fp);
        const auto q = sampleFreeSpot(b, s, top, fp);
        ASSERT_TRUE(p && q);
        EXPECT_TRUE(*p == *q);
        // Inside the rectangle with the margin, and not overlapping cube1 (at 0.1, 0.1).
        const double r = 0.025 * std::sqrt(2.0);
        EXPECT_LE(std::abs(p->position.x()) + r, 0.4 + 1e-9);
        EXPECT_LE(std::abs(p->position.y()) + r, 0.3 + 1e-9);
        const bool overlapX = std::abs(p->position.x() - 0.1) < 0.05 + 0.01;
        const bool overlapY = std::abs(p->position.y() - 0.1) < 0.05 + 0.01;
        EXPECT_FALSE(overlapX && overlapY) << p->position.transpose();
        EXPECT_NEAR(p->position.z(), 0.025, 1e-12);
        // Placing it there makes a resting item.
        Entity e = *s.find(cube1);
        e.name = "probe" + std::to_string(i);
        e.local = *p;
        const auto id = *s.add(e);
        EXPECT_TRUE(restingOn(s, id, top));
        ASSERT_TRUE(s.remove(id));
    }
    // A footprint wider than the table never fits.
    Footprint wide = fp;
    wide.sizeX = 2.0;
    wide.sizeY = 2.0;
    core::Rng c(kSeed);
    EXPECT_FALSE(sampleFreeSpot(c, s, top, wide));
}

TEST_F(Fixture, SampleFillsThenFails) {
    // Fill the table with 10 cm discs until sampling fails; no two may overlap.
    core::Rng rng(7);
    const SurfaceRef top{table, "top"};
    Footprint disc;
    disc.radius = 0.05;
    disc.height = 0.1;
    disc.originHeight = 0.05;
    SampleOptions opt;
    opt.attempts = 200;
    std::vector<Vector3d> placed;
    for (int i = 0; i < 200; ++i) {
        const auto p = sampleFreeSpot(rng, s, top, disc, opt);
        if (!p) break;
        Entity e;
        e.name = "disc" + std::to_string(i);
        e.parent = table;
        e.parentSurface = "top";
        e.local = *p;
        e.shapes.push_back({geometry::Cylinder{0.05, 0.1}, {}, {}});
        ASSERT_TRUE(s.add(std::move(e)));
        placed.push_back(p->position);
    }
    EXPECT_GT(placed.size(), 5u);
    EXPECT_LT(placed.size(), 200u);
    for (std::size_t i = 0; i < placed.size(); ++i)
        for (std::size_t j = i + 1; j < placed.size(); ++j)
            EXPECT_GT((placed[i] - placed[j]).head<2>().norm(), 0.1 - 1e-9);
}

TEST_F(Fixture, EdgeBandSpotsLieAlongEveryEdgeAndStayFree) {
    // Table top 0.8 x 0.6, margin 0.02, 5 cm discs (no yaw dependence): a spot's centre lies
    // within 0.06 m of the line 0.02 + 0.025 inside an edge, and edges are hit by length.
    core::Rng rng(11);
    const SurfaceRef top{table, "top"};
    Footprint disc;
    disc.radius = 0.025;
    SampleOptions opt;
    opt.edgeBand = 0.06;
    const double ax = 0.4 - 0.02 - 0.025, ay = 0.3 - 0.02 - 0.025;
    int nearXEdge = 0, nearYEdge = 0, n = 0;
    for (int i = 0; i < 400; ++i) {
        const auto p = sampleFreeSpot(rng, s, top, disc, opt);
        ASSERT_TRUE(p);
        const double x = p->position.x(), y = p->position.y();
        EXPECT_LE(std::abs(x), ax + 1e-9);
        EXPECT_LE(std::abs(y), ay + 1e-9);
        const double depth = std::min(ax - std::abs(x), ay - std::abs(y));
        EXPECT_LE(depth, 0.06 + 1e-9) << x << " " << y;
        // cube1 at (0.1, 0.1) is 5 cm wide; clearance 0.01.
        const bool overlap =
            std::abs(x - 0.1) < 0.025 + 0.025 + 0.01 && std::abs(y - 0.1) < 0.05 + 0.01;
        EXPECT_FALSE(overlap);
        nearXEdge += ax - std::abs(x) <= 0.06 + 1e-9;
        nearYEdge += ay - std::abs(y) <= 0.06 + 1e-9;
        ++n;
    }
    // The +-y edges are 2 * 0.355 long, the +-x edges 2 * 0.255: about 58 % and 42 %.
    EXPECT_GT(nearYEdge, n * 45 / 100);
    EXPECT_GT(nearXEdge, n * 30 / 100);
}

TEST(Support, ShelfBoardClearance) {
    Scene s;
    ShelfParams sp;
    const auto shelf = *s.add(*makeShelf("shelf-1", sp));
    core::Rng rng(1);
    Footprint tall;
    tall.height = 0.5; // taller than the 0.33 m between boards
    EXPECT_FALSE(sampleFreeSpot(rng, s, {shelf, "board-1"}, tall));
    Footprint cube;
    EXPECT_TRUE(sampleFreeSpot(rng, s, {shelf, "board-1"}, cube));
    EXPECT_EQ(allSurfaces(s).size(), static_cast<std::size_t>(sp.boards));
}

} // namespace
} // namespace ts::world
