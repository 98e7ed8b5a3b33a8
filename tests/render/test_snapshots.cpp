// SPDX-License-Identifier: Apache-2.0
// Golden-image tests: fixed scenes at a fixed camera and size, compared with a tolerance
// (each channel within 8/255, at most 0.5 % of the pixels beyond it).
//
// On a mismatch the actual image and a diff image are written to
// $TS_SNAPSHOT_OUT (default: ./snapshot-output under the test's working folder) and their
// paths printed. Goldens are regenerated only on purpose: scripts/update-snapshots.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <functional>

#include "render/demo_scene.h"
#include "render_fixture.h"
#include "snapshot_cases.h"

namespace ts::render {
namespace {

namespace fs = std::filesystem;
using testing::OffscreenRenderer;

fs::path goldenDir() {
    return fs::path(TS_SOURCE_DIR) / "tests" / "snapshots";
}

fs::path outputDir() {
    const char* env = std::getenv("TS_SNAPSHOT_OUT");
    return env != nullptr && *env != '\0' ? fs::path(env) : fs::current_path() / "snapshot-output";
}

bool updating() {
    const char* env = std::getenv("TS_UPDATE_SNAPSHOTS");
    return env != nullptr && std::string(env) == "1";
}

class Snapshot : public ::testing::TestWithParam<testing::SnapshotCase> {};

TEST_P(Snapshot, MatchesGolden) {
    TS_REQUIRE_GL(gl);
    const testing::SnapshotCase& c = GetParam();
    auto data = c.build();
    // A scene that does not build is a broken builder or fixture, never a reason to pass.
    ASSERT_TRUE(data) << c.name << ": the scene failed to build: " << data.error();
    gl->renderer->setOptions(RenderOptions{}); // the goldens' fixed settings
    const Image actual = gl->render(*data, c.width, c.height);
    const fs::path golden = goldenDir() / (c.name + ".png");
    if (updating()) {
        ASSERT_TRUE(writePng(actual, golden.string()).has_value());
        std::printf("updated %s\n", golden.c_str());
        return;
    }
    auto expected = readPng(golden.string());
    const fs::path out = outputDir();
    std::error_code ec;
    fs::create_directories(out, ec);
    const fs::path actualPath = out / (c.name + ".actual.png");
    if (!expected) {
        (void)writePng(actual, actualPath.string());
        FAIL() << "no golden " << golden << " (" << expected.error().format()
               << "); the render is in " << actualPath
               << "; run scripts/update-snapshots to create it on purpose";
    }
    const ImageComparison cmp = compareImages(*expected, actual);
    if (!cmp.matches) {
        (void)writePng(actual, actualPath.string());
        const fs::path diffPath = out / (c.name + ".diff.png");
        if (cmp.sizeMatches) (void)writePng(diffImage(*expected, actual), diffPath.string());
        FAIL() << c.name << ": " << cmp.summary() << "\n  golden: " << golden
               << "\n  actual: " << actualPath << "\n  diff:   " << diffPath;
    }
}

INSTANTIATE_TEST_SUITE_P(Goldens, Snapshot, ::testing::ValuesIn(testing::snapshotCases()),
                         [](const auto& param) { return param.param.name; });

} // namespace
} // namespace ts::render
