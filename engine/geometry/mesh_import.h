// SPDX-License-Identifier: Apache-2.0
#pragma once

// Mesh import of STL, OBJ, DAE (Collada), glTF/GLB and PLY: OBJ by our own strict reader
// (mesh_readers.h), the others through assimp. The Debian assimp (5.2.x) has known heap
// overflows and crashes reachable from crafted files, so the file size is checked before
// assimp sees a byte, only the listed extensions are accepted, only the importer for the
// file's extension may read it (no fall-back to the other parsers), and the result is
// validated (non-empty, finite, within the extent limit).

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include "core/result.h"
#include "geometry/shape.h"

namespace ts::geometry {

struct MeshLimits {
    std::size_t maxFileBytes = 16u << 20;  ///< 16 MiB, for the mesh and each file it references
    std::size_t maxTotalBytes = 64u << 20; ///< the mesh and all its references together
    std::size_t maxVertices = 500'000;
    std::size_t maxTriangles = 1'000'000;
    double maxExtent = 10.0; ///< largest bounding-box edge after scaling (m)
};

inline constexpr MeshLimits kDefaultMeshLimits{};

/// True for the accepted extensions (case-insensitive, with or without the dot):
/// stl, obj, dae, gltf, glb, ply.
[[nodiscard]] bool isSupportedMeshExtension(std::string_view extension);

/// Loads every mesh of the file, applies the node transforms, merges them into one triangle
/// mesh and multiplies coordinates by `scale` (file units → metres, e.g. 0.001 for mm).
/// The file must be a regular file within the limits (a directory, FIFO, device or symlink
/// loop is refused by name, never opened for reading). Every other file the mesh makes
/// assimp open (glTF buffers and images, OBJ mtllib, DAE references) must also be a regular
/// file within the limits and resolve, symlinks and ".." included, inside `referenceRoot`
/// (empty: the mesh file's own folder); glTF data: URIs need no file. A PLY header whose
/// element counts exceed the limits or the file size is refused before assimp allocates.
[[nodiscard]] core::Result<std::shared_ptr<const TriangleMesh>>
importMesh(const std::string& path, double scale = 1.0, const MeshLimits& limits = {},
           const std::string& referenceRoot = {});

/// Same from a memory buffer; `extension` selects the importer (one of the accepted ones).
/// External references (OBJ materials, glTF buffers) are refused: no file is opened. Used by
/// the fuzzer.
[[nodiscard]] core::Result<std::shared_ptr<const TriangleMesh>>
importMeshFromMemory(std::string_view bytes, std::string_view extension, double scale = 1.0,
                     const MeshLimits& limits = {});

/// Checks a mesh against the limits: non-empty, finite, indices in range, extent.
[[nodiscard]] core::Status validateMesh(const TriangleMesh& mesh, const MeshLimits& limits = {});

} // namespace ts::geometry
