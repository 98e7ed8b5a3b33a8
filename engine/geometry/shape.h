// SPDX-License-Identifier: Apache-2.0
#pragma once

// Primitive and mesh shapes, each in its own local frame (centred on the origin; cylinder and
// capsule axes along +z). Sizes in metres.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "core/result.h"
#include "geometry/aabb.h"
#include "geometry/pose.h"

namespace ts::geometry {

/// Full edge lengths along x, y, z (as the thesis's `<size x y z>`).
struct Box {
    Eigen::Vector3d size = Eigen::Vector3d::Constant(0.05);
    [[nodiscard]] Eigen::Vector3d halfExtents() const { return 0.5 * size; }
    friend bool operator==(const Box&, const Box&) = default;
};

/// Axis along z, centred: spans z in [-height/2, height/2].
struct Cylinder {
    double radius = 0.05;
    double height = 0.1;
    friend bool operator==(const Cylinder&, const Cylinder&) = default;
};

struct Sphere {
    double radius = 0.05;
    friend bool operator==(const Sphere&, const Sphere&) = default;
};

/// Axis along z: a cylinder of `length` between two hemispheres of `radius`; total extent
/// along z is length + 2 radius.
struct Capsule {
    double radius = 0.05;
    double length = 0.1;
    friend bool operator==(const Capsule&, const Capsule&) = default;
};

/// Triangle soup in the mesh's own frame, already scaled to metres.
struct TriangleMesh {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    [[nodiscard]] Aabb bounds() const;
};

/// A mesh shape. Collision uses the convex hull of `data->vertices` (no convex decomposition;
/// see docs/world-format.md). `source` and `scale` are kept so a world file can be rewritten.
struct Mesh {
    std::shared_ptr<const TriangleMesh> data;
    std::string source; ///< file path as written in the world file (may be relative)
    double scale = 1.0; ///< file units → metres
    friend bool operator==(const Mesh& a, const Mesh& b) {
        return a.source == b.source && a.scale == b.scale && a.data == b.data;
    }
};

using Shape = std::variant<Box, Cylinder, Sphere, Capsule, Mesh>;

enum class ShapeType : std::uint8_t { Box, Cylinder, Sphere, Capsule, Mesh };

[[nodiscard]] inline ShapeType shapeType(const Shape& s) {
    return static_cast<ShapeType>(s.index());
}
/// "box", "cylinder", "sphere", "capsule", "mesh" (the world file's `<shape shape=...>`).
[[nodiscard]] const char* toString(ShapeType type);

/// Bounds of the shape placed at `world_T_shape` (exact for primitives, from the vertices for
/// meshes).
[[nodiscard]] Aabb shapeAabb(const Shape& shape, const Pose& world_T_shape);

/// Sizes finite and positive, mesh non-empty. The error names the offending field.
[[nodiscard]] core::Status validateShape(const Shape& shape);

/// Support point: the point of the shape (in its own frame) farthest along `direction`.
/// For meshes this is over the vertices, i.e. of the convex hull.
[[nodiscard]] Eigen::Vector3d supportPoint(const Shape& shape, const Eigen::Vector3d& direction);

/// Volume of the primitive; for meshes, of the vertices' bounding box (an upper bound).
[[nodiscard]] double shapeVolume(const Shape& shape);

} // namespace ts::geometry
