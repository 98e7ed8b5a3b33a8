// SPDX-License-Identifier: Apache-2.0
#include "snapshot_cases.h"

#include "render/demo_scene.h"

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
    return cases;
}

} // namespace ts::render::testing
