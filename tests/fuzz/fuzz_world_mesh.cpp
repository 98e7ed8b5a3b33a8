// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: mesh import through assimp for every accepted format. The first byte
// selects the format, the rest is the file.
#include <array>
#include <cstdint>
#include <string_view>

#include "geometry/mesh_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static constexpr std::array<std::string_view, 6> kFormats = {"stl", "obj",  "ply",
                                                                 "dae", "gltf", "glb"};
    if (size < 1) return 0;
    const std::string_view ext = kFormats[data[0] % kFormats.size()];
    const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
    ts::geometry::MeshLimits limits;
    limits.maxFileBytes = 1u << 20;
    auto r = ts::geometry::importMeshFromMemory(bytes, ext, 1.0, limits);
    if (r && !ts::geometry::validateMesh(**r, limits)) __builtin_trap();
    return 0;
}
