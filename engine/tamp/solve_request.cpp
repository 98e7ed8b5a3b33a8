// SPDX-License-Identifier: Apache-2.0
#include "tamp/solve_request.h"

#include <algorithm>

#include "motion/joint_space.h"
#include "nav/path_follower.h"
#include "robot/tiago.h"
#include "world/pddl_names.h"

namespace ts::tamp {

MotionLimits executorLimits() {
    MotionLimits limits;
    const nav::BaseLimits base;
    limits.baseSpeed = base.maxForward;
    limits.baseYawRate = base.maxYawRate;
    const motion::JointSpace arm = motion::tiagoArmTorsoSpace();
    for (std::size_t i = 0; i < arm.names.size(); ++i)
        limits.jointVelocity[arm.names[i]] = arm.maxVelocity[i];
    // GeometricBackend lifts the torso while the base drives to a pick or place.
    limits.whileDriving = {std::string(robot::tiago::kArmTorsoJoints[0])};
    return limits;
}

core::Result<SolveOptions> solveOptions(const world::WorldDocument& world,
                                        const std::vector<world::Goal>& goals,
                                        const world::PlannerSettings& settings,
                                        std::uint64_t seed) {
    if (goals.empty()) return core::fail(core::badInput("there is no goal to solve"));
    const world::PddlNames names(world.scene);
    SolveOptions o;
    for (const world::Goal& g : goals) {
        Atom atom{g.predicate, {}, true};
        for (world::EntityId id : g.args) {
            std::string symbol = names.of(id);
            if (symbol.empty())
                return core::fail(
                    core::badInput("the goal " + world::goalText(g, world.scene) +
                                   " names an entity that is not in the world (or a frame)"));
            atom.args.push_back(std::move(symbol));
        }
        if (g.pin && g.isPlacement()) {
            world::GoalPin pin = *g.pin;
            const world::Entity* owner = world.scene.find(g.owner());
            if (pin.surface.empty() && owner && !owner->surfaces.empty())
                pin.surface = owner->surfaces.front().name;
            o.pins[atom.args[0]] = std::move(pin);
        }
        o.goal.push_back(std::move(atom));
    }
    o.seed = seed;
    o.limits = executorLimits();
    o.optimal = settings.optimal;
    o.timeoutSeconds = settings.timeBudget;
    o.maxIterations = std::max(1, settings.maxIterations);
    o.maxNoPlanRounds = std::max(0, settings.maxNoPlanRounds);
    o.maxBasePoses = std::max(0, settings.maxBasePoses);
    return o;
}

core::Result<SolveOptions> solveOptions(const world::WorldDocument& world) {
    return solveOptions(world, world.goals, world.planner, world.planner.seed);
}

} // namespace ts::tamp
