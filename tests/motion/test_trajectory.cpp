// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "box_world.h"
#include "core/rng.h"
#include "motion/trajectory.h"

namespace ts::motion {
namespace {

JointPath randomPath(core::Rng& rng, const JointSpace& space, int n) {
    JointPath p;
    for (int i = 0; i < n; ++i) {
        JointVector q(space.dimension());
        for (std::size_t k = 0; k < q.size(); ++k)
            q[k] = rng.uniform(space.lower[k], space.upper[k]);
        p.push_back(q);
    }
    return p;
}

TEST(Trajectory, PassesThroughWaypointsAndRespectsVelocityLimits) {
    const std::uint64_t seed = 42;
    std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
    core::Rng rng(seed);
    const JointSpace space = tiagoArmTorsoSpace();
    for (int trial = 0; trial < 20; ++trial) {
        const JointPath path = randomPath(rng, space, 2 + trial % 7);
        auto tr = timeParametrize(path, space);
        ASSERT_TRUE(tr) << tr.error().format();
        ASSERT_EQ(tr->knotPositions().size(), path.size());
        for (std::size_t i = 0; i < path.size(); ++i) {
            const auto s = tr->sample(tr->knotTimes()[i]);
            for (std::size_t k = 0; k < path[i].size(); ++k)
                EXPECT_NEAR(s.position[k], path[i][k], 1e-9);
        }
        EXPECT_LE(tr->peakVelocityRatio(space.maxVelocity, 200), 1.0 + 1e-6);
        // Starts and ends at rest.
        for (double v : tr->sample(0).velocity)
            EXPECT_NEAR(v, 0.0, 1e-12);
        for (double v : tr->sample(tr->duration()).velocity)
            EXPECT_NEAR(v, 0.0, 1e-12);
    }
}

TEST(Trajectory, VelocityMatchesFiniteDifferences) {
    core::Rng rng(7);
    std::printf("seed 7\n");
    const JointSpace space = test::unitSpace(3);
    const JointPath path = randomPath(rng, space, 6);
    auto tr = timeParametrize(path, space);
    ASSERT_TRUE(tr);
    const double h = 1e-6;
    for (int k = 1; k < 50; ++k) {
        const double t = tr->duration() * k / 50.0;
        const auto a = tr->sample(t - h), b = tr->sample(t + h), m = tr->sample(t);
        for (std::size_t j = 0; j < 3; ++j)
            EXPECT_NEAR((b.position[j] - a.position[j]) / (2 * h), m.velocity[j], 1e-4);
    }
}

TEST(Trajectory, TorsoLimitDominatesItsSegment) {
    // A torso-only move of 0.35 m at 0.07 m/s: the peak speed of a rest-to-rest Hermite is
    // 1.5x its mean, so the segment must last at least 1.5 * 0.35 / 0.07 = 7.5 s.
    const JointSpace space = tiagoArmTorsoSpace();
    JointVector a(8, 0.0), b(8, 0.0);
    a[1] = b[1] = 1.0;
    b[0] = 0.35;
    auto tr = timeParametrize(JointPath{a, b}, space);
    ASSERT_TRUE(tr);
    EXPECT_NEAR(tr->duration(), 7.5, 1e-3);
}

TEST(Trajectory, SampleAtRateCoversTheWholeDuration) {
    const JointSpace space = test::unitSpace(2);
    auto tr = timeParametrize(JointPath{{-0.5, 0}, {0.5, 0.2}, {0.1, 0.9}}, space);
    ASSERT_TRUE(tr);
    const auto samples = tr->sampleAtRate(100.0);
    ASSERT_GE(samples.size(), 2u);
    EXPECT_DOUBLE_EQ(samples.front().time, 0.0);
    EXPECT_DOUBLE_EQ(samples.back().time, tr->duration());
    for (std::size_t i = 1; i + 1 < samples.size(); ++i)
        EXPECT_NEAR(samples[i].time - samples[i - 1].time, 0.01, 1e-9);
}

TEST(Trajectory, SplineIsKeptOutOfObstaclesNearCorners) {
    // A path hugging an obstacle corner: the unconstrained spline would cut into the box.
    const JointSpace space = test::unitSpace(2);
    test::BoxWorld world;
    world.boxes.push_back({"block", {-0.5, -0.5}, {0.5, 0.5}});
    world.padding = 0.005;
    test::BoxWorld exact = world.exact();
    const JointPath path{{-0.9, -0.6}, {0.55, -0.55}, {0.6, 0.9}, {-0.55, 0.55}, {-0.9, 0.9}};
    MotionChecker checker(space, world, 0.005);
    ASSERT_TRUE(checker.pathValid(path));
    auto tr = timeParametrize(path, space, {}, &checker);
    ASSERT_TRUE(tr) << tr.error().format();
    MotionChecker fine(space, exact, 0.001);
    EXPECT_TRUE(trajectoryValid(*tr, fine));
    EXPECT_LE(tr->peakVelocityRatio(space.maxVelocity, 200), 1.0 + 1e-6);
}

TEST(Trajectory, RejectsBadInput) {
    const JointSpace space = test::unitSpace(2);
    EXPECT_FALSE(timeParametrize(JointPath{}, space));
    EXPECT_FALSE(timeParametrize(JointPath{{0.0, 0.0, 0.0}}, space));
    TimingOptions o;
    o.velocityScale = 0;
    EXPECT_FALSE(timeParametrize(JointPath{{0.0, 0.0}}, space, o));
    auto single = timeParametrize(JointPath{{0.1, 0.2}}, space);
    ASSERT_TRUE(single);
    EXPECT_EQ(single->duration(), 0.0);
}

} // namespace
} // namespace ts::motion
