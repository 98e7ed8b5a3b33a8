// SPDX-License-Identifier: Apache-2.0
#pragma once

// The pin of a placement goal, on its own so that the loop (ts_tamp_core, which links no
// world module) can carry it: plain values, header only.

#include <string>

namespace ts::world {

/// An exact placement for the goal (attached_to ITEM OWNER): the item's pose in the frame of
/// one of OWNER's support surfaces (origin at the centre of the top face, z up), upright and
/// resting on it. Written as attributes of that goal's <goal> element.
struct GoalPin {
    std::string surface; ///< one of the owner's support surfaces
    double x = 0.0;      ///< m, surface frame
    double y = 0.0;      ///< m, surface frame
    double yaw = 0.0;    ///< rad about the surface normal
    friend bool operator==(const GoalPin&, const GoalPin&) = default;
};

} // namespace ts::world
