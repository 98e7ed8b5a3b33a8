// SPDX-License-Identifier: Apache-2.0
#pragma once

// Goals of a world: a predicate over entities, e.g. (attached_to cube1 table-2) "cube1 rests
// on table-2", optionally pinned to an exact placement. Goals hold entity ids, so renaming
// an entity renames it in every goal; the text form is made from the current names.
// parseGoal is the one place that reads goal text (world files, --goal, the goals dock).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "geometry/pose.h"
#include "world/goal_pin.h"
#include "world/scene.h"

namespace ts::world {

/// The robot as a goal argument: (attached_to ITEM robot) means ITEM is in the gripper.
inline constexpr EntityId kRobotArg{0xFFFFFFFFu};
/// The goal argument's spelling for the robot.
inline constexpr std::string_view kRobotSymbol = "robot";

struct Goal {
    std::string predicate;      ///< lower case: "attached_to"
    std::vector<EntityId> args; ///< entity ids, or kRobotArg
    std::optional<GoalPin> pin; ///< only for (attached_to ITEM OWNER) with OWNER an entity

    /// (attached_to ITEM OWNER): ITEM is to rest on OWNER (or be held, OWNER = kRobotArg).
    [[nodiscard]] bool isPlacement() const {
        return predicate == "attached_to" && args.size() == 2;
    }
    [[nodiscard]] EntityId item() const { return args.empty() ? kWorld : args.front(); }
    [[nodiscard]] EntityId owner() const { return args.size() < 2 ? kWorld : args[1]; }
    [[nodiscard]] bool names(EntityId id) const;
    friend bool operator==(const Goal&, const Goal&) = default;
};

/// The placement goal (attached_to item owner), unpinned.
[[nodiscard]] Goal placementGoal(EntityId item, EntityId owner);

/// Reads "(pred NAME ...)": a predicate and entity names (the robot as "robot"). A name is
/// an entity's name or, when no entity has that name, its PDDL name (pddl_names.h). Bad input
/// for anything else: a negated goal "(not …)" (a goal says where things must end up, which
/// the geometric check can verify; "somewhere else" it cannot), nesting, text outside the
/// parentheses, an unknown name (the message names it). Pins are added by the caller.
[[nodiscard]] core::Result<Goal> parseGoal(std::string_view text, const Scene& scene);

/// "(attached_to cube1 table-2)" with the entities' current names.
[[nodiscard]] std::string goalText(const Goal& goal, const Scene& scene);
/// The name of a goal argument as goal text spells it: the entity's name, or its PDDL symbol
/// when the name would not read back (spaces, parentheses, an entity named "robot");
/// "robot" for kRobotArg, "?" for an unknown id.
[[nodiscard]] std::string argName(EntityId id, const Scene& scene);

/// Drops the goals naming `id`; returns how many.
std::size_t eraseGoalsNaming(std::vector<Goal>& goals, EntityId id);

/// The item's world pose at the pin of placement goal (attached_to item owner), when valid in
/// `scene`: item and owner exist, the item is not the owner (or one of its supports), the
/// surface exists, the footprint lies on the surface (turned by the yaw) and fits below its
/// clearance, and the item's bounding boxes at that pose stay clear of every entity the robot
/// cannot move (furniture and non-graspable objects; graspable items in the way are the
/// planner's to move). Otherwise bad input saying why.
[[nodiscard]] core::Result<geometry::Pose> pinnedPose(const Scene& scene, EntityId item,
                                                      EntityId owner, const GoalPin& pin);

/// A sentence naming the first two pinned goals whose items would overlap at their pins
/// (bounding boxes), nullopt when they all fit side by side. Invalid pins are ignored here.
[[nodiscard]] std::optional<std::string> overlappingPins(const Scene& scene,
                                                         const std::vector<Goal>& goals);

} // namespace ts::world
