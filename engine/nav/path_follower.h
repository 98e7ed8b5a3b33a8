// SPDX-License-Identifier: Apache-2.0
#pragma once

// Turns a base path into a timed trajectory at the TIAGo's limits (tiago.md): turn in place
// to face each straight segment, drive it, and finally turn to the goal heading (the
// thesis's orientation controller, 6.1.4). Curved lattice motions are followed with speed
// min(v_max, omega_max / |curvature|). Segments shorter than kCrabTolerance are crept along
// without turning first (a sub-2 cm correction, within the grid's discretisation).

#include <span>
#include <vector>

#include "nav/nav_types.h"

namespace ts::nav {

struct BaseLimits {
    double maxForward = 1.0;  ///< m/s
    double maxReverse = 0.2;  ///< m/s
    double maxYawRate = 2.09; ///< rad/s
};

inline constexpr double kCrabTolerance = 0.02; ///< m

struct BaseSample {
    double time = 0;
    Pose2 pose;
    double linear = 0;  ///< m/s along the heading (negative: reversing)
    double angular = 0; ///< rad/s
};

class BaseTrajectory {
public:
    BaseTrajectory() = default;
    explicit BaseTrajectory(std::vector<BaseSample> knots) : knots_(std::move(knots)) {}

    [[nodiscard]] bool empty() const { return knots_.empty(); }
    [[nodiscard]] double duration() const { return knots_.empty() ? 0 : knots_.back().time; }
    [[nodiscard]] const std::vector<BaseSample>& knots() const { return knots_; }
    /// Piecewise-constant velocities between knots; pose interpolated, clamped in time.
    [[nodiscard]] BaseSample sample(double t) const;
    [[nodiscard]] std::vector<BaseSample> sampleAtRate(double rate) const;

private:
    std::vector<BaseSample> knots_;
};

/// points[0] is the current pose. Each later point is reached with its Drive mode; a
/// TurnInPlace point only changes the heading.
[[nodiscard]] BaseTrajectory followPath(std::span<const PathPoint> points,
                                        const BaseLimits& limits = {});

} // namespace ts::nav
