// SPDX-License-Identifier: Apache-2.0
// Replays every input the world fuzzers ever found a crash with (tests/fuzz/regressions/).
#include <filesystem>

#include <gtest/gtest.h>

#include "core/text_file.h"
#include "geometry/mesh_import.h"
#include "world/world_file.h"

namespace ts::world {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputs(const char* target) {
    std::vector<fs::path> out;
    const fs::path dir = fs::path(TS_SOURCE_DIR) / "tests/fuzz/regressions" / target;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.is_regular_file()) out.push_back(e.path());
    std::ranges::sort(out);
    return out;
}

TEST(FuzzRegressions, WorldLoader) {
    for (const auto& p : inputs("fuzz_world")) {
        auto text = core::readTextFile(p.string());
        ASSERT_TRUE(text);
        LoadOptions opt;
        opt.loadMeshes = false;
        const LoadReport r = loadWorldReportFromString(*text, p.filename().string(), opt);
        if (r.document) {
            // A loadable input must round-trip canonically.
            const std::string once = saveWorldToString(*r.document);
            auto again = loadWorldFromString(once, "again", opt);
            ASSERT_TRUE(again) << p << ": " << again.error().format();
            EXPECT_EQ(saveWorldToString(*again), once) << p;
        } else {
            EXPECT_FALSE(r.errors.empty()) << p;
        }
    }
}

TEST(FuzzRegressions, MeshImport) {
    for (const auto& p : inputs("fuzz_world_mesh")) {
        auto bytes = core::readTextFile(p.string());
        ASSERT_TRUE(bytes);
        // File names end in the format they were found with: crash-xyz.stl, ... .
        const std::string ext = p.extension().string();
        auto r = geometry::importMeshFromMemory(*bytes, ext.empty() ? "stl" : ext);
        if (r) {
            EXPECT_TRUE(geometry::validateMesh(**r));
        } else {
            // Refusals say why; running out of memory on a lying header is not a reason.
            EXPECT_EQ(r.error().message.find("bad_alloc"), std::string::npos)
                << p << ": " << r.error().message;
        }
        // Inputs named after an escape (a glTF buffer or mtllib outside the folder) must not
        // load from memory at all: no file is opened for them.
        const std::string name = p.filename().string();
        if (name.find("outside") != std::string::npos ||
            name.find("escape") != std::string::npos) {
            EXPECT_FALSE(r) << p << " loaded: an external reference was resolved";
        }
    }
}

} // namespace
} // namespace ts::world
