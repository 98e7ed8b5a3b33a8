// SPDX-License-Identifier: Apache-2.0
#pragma once

// URDF reader (http://wiki.ros.org/urdf/XML): links with visual/collision primitives and
// meshes, fixed/revolute/continuous/prismatic joints with origins, axes and limits.
// Extension: <capsule radius length/> (a capsule along local z, as in SDF).
// Elements the kinematic model does not use (inertial, dynamics, transmission, gazebo, ...)
// are skipped; elements that change the kinematics but are not supported (mimic, planar and
// floating joints) produce a warning with their line.

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <Eigen/Geometry>

#include "core/log.h"
#include "core/result.h"

namespace ts::robot {

struct Box {
    Eigen::Vector3d size = Eigen::Vector3d::Zero(); ///< full extents (m)
};
struct Cylinder {
    double radius = 0;
    double length = 0; ///< along the local z axis, centred
};
struct Sphere {
    double radius = 0;
};
struct Capsule {
    double radius = 0;
    double length = 0; ///< distance between the hemisphere centres, along local z, centred
};
struct Mesh {
    std::string filename; ///< as written (may be package:// or relative)
    std::string path;     ///< resolved against the URDF's folder; empty if not found
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
};
using Geometry = std::variant<Box, Cylinder, Sphere, Capsule, Mesh>;

struct GeometryElement {
    std::string name;
    Eigen::Isometry3d link_T_geometry = Eigen::Isometry3d::Identity();
    Geometry geometry;
    std::optional<Eigen::Vector4d> rgba; ///< visuals only, from the material
};

struct UrdfLink {
    std::string name;
    std::vector<GeometryElement> visuals;
    std::vector<GeometryElement> collisions;
    int line = 0;
};

enum class JointType { Fixed, Revolute, Continuous, Prismatic };
[[nodiscard]] const char* toString(JointType type);

struct UrdfJoint {
    std::string name;
    JointType type = JointType::Fixed;
    std::string parent;
    std::string child;
    Eigen::Isometry3d parent_T_joint = Eigen::Isometry3d::Identity();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX(); ///< unit length, in the joint frame
    double lower = 0;
    double upper = 0;
    double velocity = 0; ///< m/s or rad/s; 0 when not given
    double effort = 0;
    int line = 0;
};

struct UrdfRobot {
    std::string name;
    std::vector<UrdfLink> links;
    std::vector<UrdfJoint> joints;     ///< in document order
    std::vector<std::string> warnings; ///< "file:line: message"
    std::string sourceFile;
};

/// Parses URDF text. Malformed input returns BadInput with file:line of the first problem
/// (the message counts any further problems). Warnings also go to `log`.
[[nodiscard]] core::Result<UrdfRobot> parseUrdf(std::string_view text,
                                                const std::string& fileName = "<urdf>",
                                                const core::LogSink& log = {});

/// Reads and parses a URDF file (limit 16 MiB). Mesh paths are resolved against its folder
/// (package://pkg/rest tries <folder>/rest and <folder>/../rest).
[[nodiscard]] core::Result<UrdfRobot> loadUrdf(const std::string& path,
                                               const core::LogSink& log = {});

/// Pose from URDF's xyz + fixed-axis rpy: Trans(xyz) * Rz(y) * Ry(p) * Rx(r).
[[nodiscard]] Eigen::Isometry3d poseFromXyzRpy(const Eigen::Vector3d& xyz,
                                               const Eigen::Vector3d& rpy);

} // namespace ts::robot
