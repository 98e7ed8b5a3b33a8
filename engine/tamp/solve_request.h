// SPDX-License-Identifier: Apache-2.0
#pragma once

// One solve request: the world's goals, planner settings and seed as the loop's options.
// The editor, `tamp solve`, `tamp bench tamp` and `tamp export-pddl` all make their options
// here, so the same world, goals, settings and seed give the same run everywhere.

#include <cstdint>
#include <vector>

#include "core/result.h"
#include "tamp/loop.h"
#include "world/goal.h"
#include "world/world_document.h"

namespace ts::tamp {

/// The speed limits the geometric executors time their motions with: the base follower's
/// (nav::BaseLimits, tiago.md: 1.0 m/s forward, 2.09 rad/s) and the arm planner's joint
/// space (motion::tiagoArmTorsoSpace, the URDF's velocity limits of torso and arm). The
/// lower bound of a record's metrics assumes them (execution_metrics.h).
[[nodiscard]] MotionLimits executorLimits();

/// The loop's options for reaching `goals` (over `world`'s entities) with `settings`: goal
/// atoms and pins by the entities' PDDL names (world::PddlNames, as the geometric backend
/// names them), seed, optimal, the time budget, at least one iteration, the give-up limits
/// and the speed limits (executorLimits()). The caller sets `cancel` and `worldName`. Bad
/// input when a goal names an entity that is not in the world or `goals` is empty.
[[nodiscard]] core::Result<SolveOptions> solveOptions(const world::WorldDocument& world,
                                                      const std::vector<world::Goal>& goals,
                                                      const world::PlannerSettings& settings,
                                                      std::uint64_t seed);

/// The same for the world's own goals and settings.
[[nodiscard]] core::Result<SolveOptions> solveOptions(const world::WorldDocument& world);

} // namespace ts::tamp
