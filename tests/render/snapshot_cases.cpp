// SPDX-License-Identifier: Apache-2.0
#include "snapshot_cases.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "render/demo_scene.h"

#include "render/scene_draw.h"
#include "robot/tiago.h"
#include "world/world_file.h"

namespace ts::render::testing {

std::vector<SnapshotCase> snapshotCases() {
    std::vector<SnapshotCase> cases;
    cases.push_back({"demo_iso", 480, 270,
                     [] { return std::expected<DrawData, std::string>(demoDrawData(true)); }});
    cases.push_back({"demo_top_plain", 480, 270, [] {
                         DrawData d = demoDrawData(false);
                         setView(d.camera, NamedView::Top, framingPoints(d), 480.0 / 270.0);
                         return std::expected<DrawData, std::string>(d);
                     }});
    // Every bundled world with the robot at its start pose, iso view.
    const std::filesystem::path worlds = std::filesystem::path(TS_SOURCE_DIR) / "worlds";
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(worlds, ec))
        if (entry.path().extension() == ".xml") names.push_back(entry.path().stem().string());
    std::sort(names.begin(), names.end());
    for (const auto& name : names) {
        const std::string path = (worlds / (name + ".xml")).string();
        std::string caseName = "world_" + name;
        for (char& c : caseName)
            if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
        cases.push_back({caseName, 480, 270, [path]() -> std::expected<DrawData, std::string> {
                             auto doc = world::loadWorld(path);
                             if (!doc) return std::unexpected(doc.error().format());
                             auto robot = robot::tiago::loadTiago();
                             if (!robot) return std::unexpected(robot.error().format());
                             return fromWorld(*doc, robot->get(), NamedView::Iso, 480.0 / 270.0);
                         }});
    }
    return cases;
}

} // namespace ts::render::testing
