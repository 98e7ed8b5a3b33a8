// SPDX-License-Identifier: Apache-2.0
#pragma once

// Triangle meshes for the primitive shapes, with outward normals, counter-clockwise seen
// from outside. The renderer tessellates each once and scales it per draw.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "render/draw_data.h"

namespace ts::render {

struct TriMesh {
    std::vector<float> vertices; ///< interleaved position (3) and normal (3)
    std::vector<std::uint32_t> indices;

    [[nodiscard]] std::size_t vertexCount() const { return vertices.size() / 6; }
    [[nodiscard]] Eigen::Vector3f position(std::size_t i) const {
        return {vertices[i * 6], vertices[i * 6 + 1], vertices[i * 6 + 2]};
    }
    [[nodiscard]] Eigen::Vector3f normal(std::size_t i) const {
        return {vertices[i * 6 + 3], vertices[i * 6 + 4], vertices[i * 6 + 5]};
    }
};

/// Cube with corners at +-0.5, flat faces.
[[nodiscard]] TriMesh unitBox();
/// Sphere of radius 1.
[[nodiscard]] TriMesh unitSphere(int slices = 32, int stacks = 16);
/// Cylinder of radius 1 along z from -0.5 to 0.5, with caps.
[[nodiscard]] TriMesh unitCylinder(int slices = 32);
/// Cone of base radius 1 at z = 0 and apex at z = 1, with its base cap.
[[nodiscard]] TriMesh unitCone(int slices = 32);
/// Capsule: cylinder of `radius` and straight `length` along z, centred, with hemispheres.
[[nodiscard]] TriMesh capsule(double radius, double length, int slices = 32, int stacks = 8);
/// A mesh as given, with normals computed (area-weighted, smooth) when it has none.
/// Out-of-range indices and degenerate input yield an empty mesh rather than a crash.
[[nodiscard]] TriMesh fromMeshData(const MeshData& mesh);

} // namespace ts::render
