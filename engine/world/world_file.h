// SPDX-License-Identifier: Apache-2.0
#pragma once

// World files: XML, root <world version="1">, read and written with tinyxml2 (entities off).
// Accepts the thesis's <object> element (Listing 10) as written there and adds <table>,
// <shelf>, <robot>, <planner> and <goal>. The format is documented in docs/world-format.md.
// Reading and writing only: the model is world_document.h (scene, goals, settings).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/log.h"
#include "core/result.h"
#include "geometry/mesh_import.h"
#include "world/world_document.h"

namespace ts::world {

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
/// Atomic (temporary file in the same folder, then rename). Relative robot description paths
/// (<robot urdf srdf>) are rewritten relative to `path`'s folder when it is another one.
[[nodiscard]] core::Status saveWorld(const WorldDocument& doc, const std::string& path);

} // namespace ts::world
