// SPDX-License-Identifier: Apache-2.0
#pragma once

// Strict readers for the geometry of the two simplest formats, Wavefront OBJ and STL. They
// replace assimp's importers for them: in Debian's assimp 5.2 the OBJ parser crashes on
// malformed files a fuzzer finds in seconds (e.g. "mtllib 9\n normal") and the STL parser
// leaks on a bad vertex line. Both formats take a page to read; malformed lines are errors
// with their line number, and the limits are checked before anything is allocated for them.

#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "core/result.h"
#include "geometry/mesh_import.h"
#include "geometry/shape.h"

namespace ts::geometry {

/// Called once for every `mtllib` file name; an error stops the read with that error (the
/// mesh loader checks the name against its folder tree and size limits).
using ObjReferenceCheck = std::function<core::Status(const std::string& name)>;

/// The triangles of the OBJ text, coordinates multiplied by `scale`. Errors carry the line
/// in `location` (file left empty for the caller to fill in).
[[nodiscard]] core::Result<std::shared_ptr<const TriangleMesh>>
readObj(std::string_view text, double scale, const MeshLimits& limits,
        const ObjReferenceCheck& checkReference);

/// The triangles of an STL file, binary or ASCII, coordinates multiplied by `scale`;
/// identical vertices are joined. A file is binary when its size is exactly 84 + 50 × the
/// triangle count in its header (binary files may begin with "solid" too), ASCII when it
/// begins with "solid", and refused otherwise. ASCII errors carry the line in `location`.
[[nodiscard]] core::Result<std::shared_ptr<const TriangleMesh>>
readStl(std::string_view bytes, double scale, const MeshLimits& limits);

} // namespace ts::geometry
