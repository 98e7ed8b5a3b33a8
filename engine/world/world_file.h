// SPDX-License-Identifier: Apache-2.0
#pragma once

// World files: XML, root <world version="1">, read and written with tinyxml2 (entities off).
// Accepts the thesis's <object> element (Listing 10) as written there and adds <table>,
// <shelf>, <robot>, <planner> and <goal>. The format is documented in docs/world-format.md.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/log.h"
#include "core/result.h"
#include "geometry/mesh_import.h"
#include "world/scene.h"

namespace ts::world {

/// The robot's base pose on the floor at the start.
struct RobotStart {
    double x = 0.0;
    double y = 0.0;
    double yaw = 0.0; ///< rad
    /// Optional named arm pose ("up", "tucked"); empty = the robot's default.
    std::string armPose;
    friend bool operator==(const RobotStart&, const RobotStart&) = default;
};

struct PlannerSettings {
    std::uint64_t seed = 1;
    bool optimal = false;        ///< run A* after FF for a cost-optimal plan
    double timeBudget = 300.0;   ///< s, whole TAMP loop
    bool topGraspAllowed = true; ///< thesis 7.2 disables top grasps
    bool sideGraspAllowed = true;
    int maxIterations = 50; ///< TAMP replanning rounds
    friend bool operator==(const PlannerSettings&, const PlannerSettings&) = default;
};

/// An exact placement for the goal (attached_to ITEM OWNER): the item's pose in the frame of
/// one of OWNER's support surfaces (origin at the centre of the top face, z up), upright and
/// resting on it. Written as attributes of that goal's <goal> element.
struct GoalPin {
    std::string item;    ///< entity name
    std::string owner;   ///< entity name
    std::string surface; ///< one of owner's support surfaces
    double x = 0.0;      ///< m, surface frame
    double y = 0.0;      ///< m, surface frame
    double yaw = 0.0;    ///< rad about the surface normal
    friend bool operator==(const GoalPin&, const GoalPin&) = default;
};

struct WorldDocument {
    std::string name; ///< <world name="...">, optional
    Scene scene;
    RobotStart robot;
    std::vector<std::string> goals; ///< PDDL atoms, e.g. "(attached_to cube1 table-2)"
    /// Pinned placements, at most one per item, each for an (attached_to item owner) atom of
    /// `goals` (a pin without its goal is not saved).
    std::vector<GoalPin> pins;
    PlannerSettings planner;
    /// Non-fatal findings of the loader (unnormalised quaternion, overlapping furniture).
    std::vector<core::Error> warnings;
};

struct LoadOptions {
    bool loadMeshes = true; ///< false: mesh objects are rejected (the fuzzer's setting)
    /// Folder mesh paths are relative to; empty: the world file's folder (or cwd for strings).
    std::string baseDir;
    geometry::MeshLimits meshLimits;
    std::size_t maxFileBytes = 8u << 20; ///< world files larger than this are refused
    std::size_t maxEntities = 100'000;
};

/// Everything the loader found: all errors (not just the first) and warnings.
struct LoadReport {
    std::optional<WorldDocument> document; ///< set when there are no errors
    std::vector<core::Error> errors;
    std::vector<core::Error> warnings;
};

[[nodiscard]] LoadReport loadWorldReport(const std::string& path, const LoadOptions& options = {});
[[nodiscard]] LoadReport loadWorldReportFromString(std::string_view xml,
                                                   const std::string& fileName = "<string>",
                                                   const LoadOptions& options = {});

/// The first error of the report (its message says how many more there are).
[[nodiscard]] core::Result<WorldDocument> loadWorld(const std::string& path,
                                                    const LoadOptions& options = {});
[[nodiscard]] core::Result<WorldDocument>
loadWorldFromString(std::string_view xml, const std::string& fileName = "<string>",
                    const LoadOptions& options = {});

/// Canonical XML: fixed element order, shortest round-trip numbers, entities in scene order
/// (parents before children). load → save → load gives an identical document.
[[nodiscard]] std::string saveWorldToString(const WorldDocument& doc);
/// Atomic (temporary file in the same folder, then rename).
[[nodiscard]] core::Status saveWorld(const WorldDocument& doc, const std::string& path);

/// The (ITEM OWNER) of a positive "(attached_to ITEM OWNER)" atom, names as written.
[[nodiscard]] std::optional<std::pair<std::string, std::string>>
attachedToArgs(std::string_view atom);

/// The item's world pose at a pin, when the pin is valid in `scene`: item and owner exist,
/// the item is not the owner (or one of its supports), the surface exists, the footprint
/// lies on the surface (turned by the yaw) and fits below its clearance, and the item's
/// bounding boxes at that pose stay clear of every entity the robot cannot move (furniture
/// and non-graspable objects; graspable items in the way are the planner's to move).
/// Otherwise bad input saying why.
[[nodiscard]] core::Result<geometry::Pose> pinnedPose(const Scene& scene, const GoalPin& pin);

/// A sentence naming the first two pins whose items would overlap at their pins (bounding
/// boxes), nullopt when they all fit side by side. Invalid pins are ignored here.
[[nodiscard]] std::optional<std::string> overlappingPins(const Scene& scene,
                                                         const std::vector<GoalPin>& pins);

/// Semantic checks on a loaded world that are not load errors: items in collision with
/// each other or furniture (rough, AABB-free exact tests live in collision/), floating items,
/// overlapping furniture. Used by `tamp check`; collision-based checks are in the CLI.
struct FloatingItem {
    EntityId id{};
    std::string name;
    double gap = 0.0; ///< distance from the item's bottom down to the closest surface (m)
};
/// Items above the floor that rest neither on a support surface nor on the top of another
/// entity (a lid on the walls of a box is held up; bounding boxes decide the latter).
[[nodiscard]] std::vector<FloatingItem> floatingItems(const Scene& scene, double tolerance = 0.005);

} // namespace ts::world
