// SPDX-License-Identifier: Apache-2.0
#pragma once

// Which limit of the TIAGo's reach stops a grasp on a support surface: height (the torso and
// arm cannot lift the wrist that high), depth (the grasp lies too far behind every edge the
// robot can reach over) or clearance (the board above leaves no room for the hand). Two
// grades: `provable` bounds come from the kinematic chain alone (tiago.md section 1; the
// numbers are derived in reach_limits.cpp) and justify "unsolvable"; `practical` bounds are
// what the collision-aware IK achieves on shelves (measured, issue 17) and only explain a
// give-up.

#include <optional>
#include <string>

#include "ik/grasp.h"
#include "world/scene.h"

namespace ts::tamp {

enum class ReachLimit { Height, Depth, Clearance };
[[nodiscard]] const char* toString(ReachLimit limit);

struct ReachVerdict {
    ReachLimit limit = ReachLimit::Height;
    std::string message; ///< one clause: "its side grasps are at 1.87 m, above ..."
};

enum class ReachGrade { Provable, Practical };

/// Whether the owner's own shapes close the edge (ex, ey) of `surface` (ex, ey in {-1, 0, 1},
/// one of them 0) just above the surface at the surface-frame abscissa (lx, ly): a shelf's
/// sides and back panel. A hand cannot come in over such an edge.
[[nodiscard]] bool edgeWalled(const world::Scene& scene, const world::Entity& owner,
                              const world::SupportSurface& surface, double ex, double ey, double lx,
                              double ly);

/// The limit that stops every grasp candidate of `item` (as ik::graspCandidates makes them
/// with `options`) on the surface it rests on, or nullopt when some candidate is within all
/// bounds of `grade` (or the item rests on no surface).
[[nodiscard]] std::optional<ReachVerdict> reachLimit(const world::Scene& scene,
                                                     world::EntityId item,
                                                     const ik::GraspOptions& options,
                                                     ReachGrade grade);

} // namespace ts::tamp
