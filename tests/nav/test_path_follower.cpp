// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "grids.h"
#include "nav/path_follower.h"

namespace ts::nav {
namespace {

TEST(PathFollower, DrivesStraightAtTopSpeedAfterTurningToFaceTheSegment) {
    const std::vector<PathPoint> pts{{{0, 0, std::numbers::pi / 2}, Drive::Forward},
                                     {{2, 0, 0}, Drive::Forward},
                                     {{2, 0, std::numbers::pi}, Drive::TurnInPlace}};
    const BaseTrajectory tr = followPath(pts);
    // Quarter turn, 2 m at 1 m/s, half turn.
    const double expected = (std::numbers::pi / 2 + std::numbers::pi) / 2.09 + 2.0;
    EXPECT_NEAR(tr.duration(), expected, 1e-9);
    EXPECT_TRUE(test::limitsRespected(tr, BaseLimits{}));
    EXPECT_NEAR(std::abs(wrapAngle(tr.sample(tr.duration()).pose.theta)), std::numbers::pi, 1e-9);
}

TEST(PathFollower, ReversesAtTheReverseSpeedLimit) {
    const std::vector<PathPoint> pts{{{0, 0, 0}, Drive::Forward}, {{-0.4, 0, 0}, Drive::Backward}};
    const BaseTrajectory tr = followPath(pts);
    EXPECT_NEAR(tr.duration(), 0.4 / 0.2, 1e-9);
    EXPECT_NEAR(tr.knots().front().linear, -0.2, 1e-9);
    EXPECT_NEAR(tr.sample(1.0).pose.x, -0.2, 1e-9);
    EXPECT_NEAR(tr.sample(1.0).pose.theta, 0.0, 1e-12);
}

TEST(PathFollower, SamplesAtAnyRate) {
    const std::vector<PathPoint> pts{{{0, 0, 0}, Drive::Forward}, {{1, 1, 0}, Drive::Forward}};
    const BaseTrajectory tr = followPath(pts);
    const auto s = tr.sampleAtRate(50);
    EXPECT_DOUBLE_EQ(s.back().time, tr.duration());
    EXPECT_NEAR(s.back().pose.x, 1.0, 1e-12);
    EXPECT_EQ(followPath({}).duration(), 0.0);
}

} // namespace
} // namespace ts::nav
