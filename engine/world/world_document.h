// SPDX-License-Identifier: Apache-2.0
#pragma once

// The world model as a document: the scene, the robot's start, the goals and the planner
// settings. Reading and writing it is world_file.h's job; this header knows no file format.

#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "world/goal.h"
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

/// The robot the world is planned for (issue 18): <robot urdf="..." srdf="..." side="...">.
/// Paths are kept as written (relative to the world file's folder, or absolute) and written
/// back the same way; path() resolves them. Empty urdf: the bundled TIAGo.
struct RobotDescription {
    std::string urdf;
    std::string srdf; ///< optional; only with urdf
    /// "right" or "left": the arm of a two-armed robot (TIAGo++); empty: its only arm.
    std::string side;
    /// The folder relative paths start from (the world file's); set by the loader, not written.
    std::string baseDir;

    [[nodiscard]] bool empty() const { return urdf.empty(); }
    /// `written` (urdf or srdf) as a path to open: relative ones against baseDir.
    [[nodiscard]] std::string path(const std::string& written) const;
    friend bool operator==(const RobotDescription&, const RobotDescription&) = default;
};

struct PlannerSettings {
    std::uint64_t seed = 1;
    bool optimal = false;        ///< run A* after FF for a cost-optimal plan
    double timeBudget = 300.0;   ///< s, whole TAMP loop
    bool topGraspAllowed = true; ///< thesis 7.2 disables top grasps
    bool sideGraspAllowed = true;
    int maxIterations = 50; ///< TAMP replanning rounds
    /// Consecutive "no plan" rounds (each sampling new poses) before giving up.
    int maxNoPlanRounds = 6;
    /// > 0: base poses tried per item before giving up (0: the inference's own limits).
    /// Neither of these two is in the world file: they come from the command line.
    int maxBasePoses = 0;
    friend bool operator==(const PlannerSettings&, const PlannerSettings&) = default;
};

struct WorldDocument {
    std::string name; ///< <world name="...">, optional
    Scene scene;
    RobotStart robot;
    RobotDescription robotDescription;
    /// Goals over the scene's entity ids (a pin at most once per item). Entities a goal
    /// names are never missing: the loader refuses such a goal, and the editor drops the
    /// goals of an entity it deletes.
    std::vector<Goal> goals;
    PlannerSettings planner;
    /// Non-fatal findings of the loader (unnormalised quaternion, overlapping furniture).
    std::vector<core::Error> warnings;
};

} // namespace ts::world
