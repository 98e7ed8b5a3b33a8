// SPDX-License-Identifier: Apache-2.0
#pragma once

// SRDF (MoveIt's semantic robot description, http://wiki.ros.org/srdf) read with tinyxml2:
// groups (joints, links, chains, subgroups), group states (named poses such as "up_pos"), end
// effectors, virtual and passive joints, and the collision matrix entries
// (disable_collisions, enable_collisions, disable_default_collisions). Sphere approximations
// are skipped.
//
// parseSrdf checks the file on its own (required attributes, numbers, references between
// groups, subgroup cycles); applySrdf checks it against a URDF and fills ModelOptions.

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/log.h"
#include "core/result.h"
#include "robot/robot_model.h"
#include "robot/urdf.h"

namespace ts::robot {

struct SrdfChain {
    std::string baseLink;
    std::string tipLink;
    int line = 0;
};

struct SrdfGroup {
    std::string name;
    std::vector<std::string> joints;
    std::vector<std::string> links;
    std::vector<SrdfChain> chains;
    std::vector<std::string> subgroups;
    int line = 0;
};

struct SrdfGroupState {
    std::string name;
    std::string group;
    /// Joint name → values (one for a one-DoF joint; planar/floating joints may give more).
    std::vector<std::pair<std::string, std::vector<double>>> values;
    int line = 0;
};

struct SrdfEndEffector {
    std::string name;
    std::string parentLink;
    std::string group;
    std::string parentGroup; ///< may be empty
    int line = 0;
};

struct SrdfVirtualJoint {
    std::string name;
    std::string type; ///< fixed, planar or floating
    std::string parentFrame;
    std::string childLink;
    int line = 0;
};

struct SrdfLinkPair {
    std::string link1;
    std::string link2;
    std::string reason;
    int line = 0;
};

struct Srdf {
    std::string robotName;
    std::vector<SrdfGroup> groups;
    std::vector<SrdfGroupState> groupStates;
    std::vector<SrdfEndEffector> endEffectors;
    std::vector<SrdfVirtualJoint> virtualJoints;
    std::vector<std::string> passiveJoints;
    std::vector<SrdfLinkPair> disabledCollisions;
    std::vector<SrdfLinkPair> enabledCollisions;   ///< re-enable pairs a default disabled
    std::vector<std::string> defaultDisabledLinks; ///< disable_default_collisions
    std::vector<std::string> warnings;             ///< "file:line: message"
    std::string sourceFile;

    [[nodiscard]] const SrdfGroup* group(std::string_view name) const;
};

/// Parses SRDF text. BadInput with file:line for the first problem (the message counts the
/// others): malformed XML, a root other than <robot>, missing attributes, a group state or end
/// effector naming an unknown group, a subgroup cycle, a value that is not a finite number.
[[nodiscard]] core::Result<Srdf> parseSrdf(std::string_view text,
                                           const std::string& fileName = "<srdf>",
                                           const core::LogSink& log = {});
/// Reads and parses an SRDF file (limit 16 MiB).
[[nodiscard]] core::Result<Srdf> loadSrdf(const std::string& path, const core::LogSink& log = {});

/// The movable joints of group `name` (its joints, the parent joints of its links, the joints
/// along its chains, its subgroups' joints) in URDF document order. NotFound for an unknown
/// group; BadInput (SRDF file:line) for a joint, link or chain the URDF does not have.
[[nodiscard]] core::Result<std::vector<std::string>>
groupJoints(const Srdf& srdf, const UrdfRobot& urdf, std::string_view name);

/// The groups the planner uses, by role: arm = group "arm"; torso = group "torso", else the
/// joints of "arm_torso" that are not in "arm"; gripper = the group of the end effector on the
/// arm (or arm_torso), else group "gripper" or "hand"; head = group "head"; toolLink = that end
/// effector's parent link. Arm and gripper are required; the error lists the groups there are.
[[nodiscard]] core::Result<JointGroupNames> jointGroupNames(const Srdf& srdf,
                                                            const UrdfRobot& urdf);

/// Checks `srdf` against `urdf` and fills `options`: groups (jointGroupNames), named poses
/// from the group states (each as "<group>/<state>", and as "<state>" unless that name is
/// taken already), the self-collision pairs (every pair of links with collision geometry the
/// SRDF does not disable), and planarBase from a planar or floating virtual joint on the root.
/// Pairs naming links the URDF lacks are warnings (SRDFs outlive URDF variants); everything
/// else it names must exist.
[[nodiscard]] core::Status applySrdf(const Srdf& srdf, const UrdfRobot& urdf, ModelOptions& options,
                                     const core::LogSink& log = {});

} // namespace ts::robot
