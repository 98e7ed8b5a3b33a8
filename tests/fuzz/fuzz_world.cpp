// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: the world-file loader must never crash or hang, and whatever it accepts
// must save and reload to the same canonical text.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "world/world_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view xml(reinterpret_cast<const char*>(data), size);
    ts::world::LoadOptions opt;
    opt.loadMeshes = false; // mesh import has its own target (fuzz_world_mesh)
    opt.maxEntities = 2000;
    const ts::world::LoadReport r = ts::world::loadWorldReportFromString(xml, "fuzz.xml", opt);
    if (!r.document) return 0;
    const std::string once = ts::world::saveWorldToString(*r.document);
    auto again = ts::world::loadWorldFromString(once, "again.xml", opt);
    if (!again) std::abort();
    if (ts::world::saveWorldToString(*again) != once) std::abort();
    return 0;
}
