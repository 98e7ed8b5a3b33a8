// SPDX-License-Identifier: Apache-2.0
#pragma once

// Shared vocabulary of base navigation: planar poses, path points with a driving direction,
// and the typed outcome every base planner reports.

#include <cstdint>
#include <string>

#include "core/error.h"

namespace ts::nav {

/// A base pose on the floor plane: position (m) and heading (rad) in the world frame.
struct Pose2 {
    double x = 0;
    double y = 0;
    double theta = 0;
};

/// How the base moves from the previous path point to this one.
enum class Drive : std::uint8_t { Forward, Backward, TurnInPlace };

struct PathPoint {
    Pose2 pose;
    Drive drive = Drive::Forward;
};

enum class NavStatus : std::uint8_t {
    Solved,
    StartOccupied, ///< start off the map or blocked and no free cell near it
    GoalOccupied,  ///< goal off the map or blocked
    NoPath,        ///< the search space was exhausted
    Timeout,
    Cancelled,
    BadRequest, ///< malformed grid or options
};

[[nodiscard]] const char* toString(NavStatus status);
/// The failure as an engine Error (Unsolvable, Limit, Cancelled, BadInput).
[[nodiscard]] core::Error navError(NavStatus status, const std::string& message);

/// Angle wrapped to (-pi, pi].
[[nodiscard]] double wrapAngle(double a);

} // namespace ts::nav
