// SPDX-License-Identifier: Apache-2.0
#pragma once

// Timed joint trajectories: a Catmull-Rom spline through the waypoints of a smoothed path
// (thesis section 6.1.1, Fig. 13; Catmull & Rom 1974), written as a cubic Hermite spline
// with tangents (q[i+1] - q[i-1]) / (t[i+1] - t[i-1]) and zero velocity at both ends. Knot
// times are chosen so no joint exceeds its velocity limit anywhere on the curve.

#include <span>
#include <vector>

#include "core/cancel.h"
#include "core/result.h"
#include "motion/joint_space.h"
#include "motion/state_validity.h"

namespace ts::motion {

struct TrajectorySample {
    double time = 0; ///< s from the trajectory start
    JointVector position;
    JointVector velocity;
};

class JointTrajectory {
public:
    JointTrajectory() = default;
    /// Knots: strictly increasing times starting at 0, one position and velocity per knot.
    JointTrajectory(std::vector<double> times, std::vector<JointVector> positions,
                    std::vector<JointVector> velocities);

    [[nodiscard]] bool empty() const { return times_.empty(); }
    [[nodiscard]] double duration() const { return times_.empty() ? 0.0 : times_.back(); }
    [[nodiscard]] std::size_t dimension() const {
        return positions_.empty() ? 0 : positions_.front().size();
    }
    [[nodiscard]] const std::vector<double>& knotTimes() const { return times_; }
    [[nodiscard]] const std::vector<JointVector>& knotPositions() const { return positions_; }
    [[nodiscard]] const std::vector<JointVector>& knotVelocities() const { return velocities_; }

    /// Position and velocity at t, clamped to [0, duration()].
    [[nodiscard]] TrajectorySample sample(double t) const;
    /// Samples at 0, 1/rate, 2/rate, ... and always the final time. rate in Hz, > 0.
    [[nodiscard]] std::vector<TrajectorySample> sampleAtRate(double rate) const;
    /// Largest |velocity| / limit over the knots and `perSegment` samples per segment.
    [[nodiscard]] double peakVelocityRatio(std::span<const double> maxVelocity,
                                           int perSegment = 32) const;

private:
    std::vector<double> times_;
    std::vector<JointVector> positions_;
    std::vector<JointVector> velocities_;
};

struct TimingOptions {
    double velocityScale = 1.0; ///< fraction of each joint's velocity limit to use, (0, 1]
    /// When a checker is given: the timed curve is sampled at the checker's resolution and
    /// segments where the spline bulges into invalid space are subdivided (pulling the curve
    /// onto the checked straight segment) up to this many times.
    int maxRefinements = 6;
};

/// Catmull-Rom interpolation and time parametrisation of a path (>= 1 waypoint).
/// With a checker the returned curve is verified valid at the checker's resolution; if it
/// cannot be made valid the error says so. Fails on mismatched dimensions.
[[nodiscard]] core::Result<JointTrajectory> timeParametrize(std::span<const JointVector> path,
                                                            const JointSpace& space,
                                                            const TimingOptions& options = {},
                                                            MotionChecker* checker = nullptr);

/// Dense validity check of a timed curve: samples spaced so no joint moves more than the
/// checker's resolution between two of them.
[[nodiscard]] bool trajectoryValid(const JointTrajectory& trajectory, MotionChecker& checker);

} // namespace ts::motion
