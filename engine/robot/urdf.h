// SPDX-License-Identifier: Apache-2.0
#pragma once

// URDF (http://wiki.ros.org/urdf/XML) read by urdfdom (Debian liburdfdom 3.0) and turned into
// the plain structs below, which RobotModel::build takes. urdfdom stays private to this module.
//
// What urdfdom accepts loads: fixed, revolute, continuous, prismatic and planar joints,
// mimic joints, any number of visuals/collisions per link, materials. Transmissions, gazebo
// and ros2_control tags, inertials, dynamics, calibration and safety controllers are not used.
// Floating joints are refused (the planner cannot move a 6-DoF joint; see the message).
// Extension: <capsule radius length/> (a capsule along local z, as in SDF); any other geometry
// urdfdom does not know (<cone/> ...) is left out with a warning instead of truncating the link.
//
// On top of urdfdom, with file:line where there is one: the XML is well-formed (tinyxml2,
// which also bounds the nesting depth TinyXML 1 would recurse into), one root, no cycles, no
// link with two parent joints, known parent/child links, lower <= upper, non-zero axes,
// finite numbers below kMaxUrdfMagnitude, and no geometry element that urdfdom dropped
// (urdfdom logs an error and keeps the link without it). urdfdom's console_bridge messages are
// captured and become the error text (when it refuses the file) or warnings.
//
// Meshes: package://PKG/..., file://..., absolute and relative (to the URDF's folder) paths are
// resolved through PackageResolver (robot/package_path.h) and loaded within the mesh limits of
// geometry/mesh_import.h; a mesh that cannot be found or loaded is an error naming the link,
// the URI and the folders searched.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <Eigen/Geometry>

#include "core/log.h"
#include "core/result.h"
#include "geometry/mesh_import.h"
#include "geometry/shape.h"

namespace ts::robot {

/// Largest magnitude accepted for any number in a URDF (m, rad, scale factors, mimic factors).
inline constexpr double kMaxUrdfMagnitude = 1e4;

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
    std::string filename; ///< as written (may be package://, file:// or relative)
    std::string path;     ///< the resolved file; empty when meshes were not resolved
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    /// The imported triangles in file units (scale not applied), when loaded (MeshCheck::Load).
    std::shared_ptr<const geometry::TriangleMesh> data;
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

/// Planar: translation in the plane normal to `axis` plus rotation about it (RobotModel
/// expands it into three joints named NAME/x, NAME/y, NAME/theta, as MoveIt names them).
enum class JointType { Fixed, Revolute, Continuous, Prismatic, Planar };
[[nodiscard]] const char* toString(JointType type);

/// value = multiplier * value(joint) + offset.
struct Mimic {
    std::string joint;
    double multiplier = 1;
    double offset = 0;
};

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
    std::optional<Mimic> mimic;
    int line = 0;
};

struct UrdfRobot {
    std::string name;
    std::vector<UrdfLink> links;       ///< in document order
    std::vector<UrdfJoint> joints;     ///< in document order
    std::vector<std::string> warnings; ///< "file:line: message"
    std::string sourceFile;
};

enum class MeshCheck {
    Load,    ///< resolve every mesh and import it within the limits (missing/bad: an error)
    Resolve, ///< resolve every mesh file (missing: an error), do not import
    Skip,    ///< leave Mesh::path empty (e.g. the fuzzer, or text without a folder)
};

struct UrdfOptions {
    /// Folders searched first for package://PKG (the CLI's --package-path): DIR itself when
    /// named PKG, DIR/PKG, or a DIR/**/PKG holding a package.xml.
    std::vector<std::string> packagePath;
    /// Then ROS_PACKAGE_PATH (same rule) and AMENT_PREFIX_PATH (PREFIX/share/PKG).
    bool useEnvironment = true;
    MeshCheck meshes = MeshCheck::Load;
    geometry::MeshLimits meshLimits{};
};

/// Parses URDF text. Malformed input returns BadInput with file:line where known (the message
/// counts any further problems). Warnings also go to `log`. Mesh paths relative to the URDF
/// resolve against fileName's folder.
[[nodiscard]] core::Result<UrdfRobot> parseUrdf(std::string_view text,
                                                const std::string& fileName = "<urdf>",
                                                const UrdfOptions& options = {},
                                                const core::LogSink& log = {});
[[nodiscard]] core::Result<UrdfRobot> parseUrdf(std::string_view text, const std::string& fileName,
                                                const core::LogSink& log);

/// Reads and parses a URDF file (limit 16 MiB).
[[nodiscard]] core::Result<UrdfRobot>
loadUrdf(const std::string& path, const UrdfOptions& options = {}, const core::LogSink& log = {});
[[nodiscard]] core::Result<UrdfRobot> loadUrdf(const std::string& path, const core::LogSink& log);

/// Pose from URDF's xyz + fixed-axis rpy: Trans(xyz) * Rz(y) * Ry(p) * Rx(r).
[[nodiscard]] Eigen::Isometry3d poseFromXyzRpy(const Eigen::Vector3d& xyz,
                                               const Eigen::Vector3d& rpy);

} // namespace ts::robot
