// SPDX-License-Identifier: Apache-2.0
#pragma once

// Post-processing of joint-space paths from a sampling planner: shortcutting (greedy vertex
// reduction, then random partial shortcuts, Geraerts & Overmars 2007) and the thesis's
// energy minimisation (section 6.1.1, Fig. 12): the discrete path energy sum |q[i+1] - q[i]|^2
// is decreased by moving waypoints towards their neighbours' mean. Every change is re-checked
// with the MotionChecker, so the path never leaves the valid space.

#include <span>
#include <vector>

#include "core/cancel.h"
#include "core/rng.h"
#include "motion/state_validity.h"

namespace ts::motion {

struct SmoothingOptions {
    bool shortcut = true;
    int shortcutAttempts = 60; ///< random partial-shortcut attempts after the greedy pass
    bool minimiseEnergy = true;
    int energyIterations = 8;     ///< sweeps over all waypoints
    double energyStep = 0.5;      ///< fraction of the move towards the neighbours' mean
    double waypointSpacing = 0.2; ///< max joint-space distance between waypoints for the
                                  ///< energy pass (rad)
};

struct SmoothingStats {
    double lengthBefore = 0;
    double lengthAfter = 0;
    double energyBefore = 0;
    double energyAfter = 0;
    int shortcutsApplied = 0;
    int energyMovesAccepted = 0;
};

[[nodiscard]] double pathLength(std::span<const JointVector> path);
/// sum over segments of |q[i+1] - q[i]|^2 (rad^2).
[[nodiscard]] double pathEnergy(std::span<const JointVector> path);

/// Removes waypoints the straight motion between their neighbours makes unnecessary.
int reduceVertices(JointPath& path, MotionChecker& checker, const core::Deadline& deadline);
/// Random partial shortcuts between points anywhere on the path (not only waypoints).
int randomShortcuts(JointPath& path, MotionChecker& checker, core::Rng& rng, int attempts,
                    const core::Deadline& deadline);
/// Inserts waypoints so no segment is longer than spacing (joint-space distance).
void subdivide(JointPath& path, double spacing);
/// Laplacian energy descent with validity re-checks; endpoints stay fixed. Returns the
/// number of accepted moves.
int minimiseEnergy(JointPath& path, MotionChecker& checker, const SmoothingOptions& options,
                   const core::Deadline& deadline);
/// Drops waypoints that lie (within tolerance, joint-space distance) on the segment between
/// their neighbours. Never changes the traced curve by more than tolerance, so no re-check.
void removeCollinear(JointPath& path, double tolerance = 1e-6);

/// The whole pipeline. Stops early (leaving a valid path) when the deadline stops.
SmoothingStats smoothPath(JointPath& path, MotionChecker& checker, core::Rng& rng,
                          const SmoothingOptions& options, const core::Deadline& deadline);

} // namespace ts::motion
