// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cstdio>

#include "box_world.h"
#include "core/rng.h"
#include "motion/path_smoothing.h"

namespace ts::motion {
namespace {

TEST(PathSmoothing, ZigzagInFreeSpaceBecomesStraight) {
    const JointSpace space = test::unitSpace(3);
    test::BoxWorld world;
    MotionChecker checker(space, world, 0.01);
    JointPath path{{-0.9, 0, 0}, {-0.5, 0.8, 0.1}, {0, -0.7, -0.3}, {0.5, 0.6, 0.2}, {0.9, 0, 0}};
    core::Rng rng(1);
    const auto stats = smoothPath(path, checker, rng, {}, core::Deadline());
    ASSERT_EQ(path.size(), 2u);
    EXPECT_EQ(path.front(), (JointVector{-0.9, 0, 0}));
    EXPECT_EQ(path.back(), (JointVector{0.9, 0, 0}));
    EXPECT_NEAR(stats.lengthAfter, 1.8, 1e-9);
    EXPECT_LT(stats.lengthAfter, stats.lengthBefore);
}

TEST(PathSmoothing, StaysValidAndNeverLengthensAroundAnObstacle) {
    const std::uint64_t seed = 99;
    std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
    const JointSpace space = test::unitSpace(2);
    test::BoxWorld world;
    world.boxes.push_back({"block", {-0.3, -0.6}, {0.3, 0.6}});
    world.padding = 0.005;
    test::BoxWorld exact = world.exact();
    MotionChecker checker(space, world, 0.005);
    core::Rng rng(seed);
    for (int trial = 0; trial < 10; ++trial) {
        // A wandering valid path around the block's top side.
        JointPath path{{-0.8, 0.0}};
        for (int i = 1; i < 12; ++i) {
            const double x = -0.8 + 1.6 * i / 12.0;
            path.push_back({x, 0.7 + rng.uniform(0.0, 0.25)});
        }
        path.push_back({0.8, 0.0});
        ASSERT_TRUE(checker.pathValid(path));
        const double before = pathLength(path);
        const double energyBefore = pathEnergy(path);
        const auto stats = smoothPath(path, checker, rng, {}, core::Deadline());
        MotionChecker fine(space, exact, 0.0005);
        EXPECT_TRUE(fine.pathValid(path)) << "trial " << trial;
        EXPECT_LE(pathLength(path), before + 1e-9);
        EXPECT_LE(stats.energyAfter, energyBefore + 1e-9);
        EXPECT_EQ(path.front(), (JointVector{-0.8, 0.0}));
        EXPECT_EQ(path.back(), (JointVector{0.8, 0.0}));
    }
}

TEST(PathSmoothing, EnergyDescentDecreasesEnergyOfSubdividedPath) {
    const JointSpace space = test::unitSpace(2);
    test::BoxWorld world;
    MotionChecker checker(space, world, 0.01);
    JointPath path{{-0.8, -0.8}, {0.8, -0.8}, {0.8, 0.8}};
    SmoothingOptions o;
    o.energyIterations = 50;
    JointPath sub = path;
    subdivide(sub, o.waypointSpacing);
    const double e0 = pathEnergy(sub);
    const int moves = minimiseEnergy(path, checker, o, core::Deadline());
    EXPECT_GT(moves, 0);
    EXPECT_LT(pathEnergy(path), e0);
    EXPECT_LT(pathLength(path), 3.2);
}

TEST(PathSmoothing, SubdivideBoundsSegmentLength) {
    JointPath path{{0, 0}, {1, 0}, {1, 0.05}};
    subdivide(path, 0.3);
    for (std::size_t i = 1; i < path.size(); ++i)
        EXPECT_LE(jointDistance(path[i - 1], path[i]), 0.3 + 1e-12);
    EXPECT_NEAR(pathLength(path), 1.05, 1e-12);
}

} // namespace
} // namespace ts::motion
