// SPDX-License-Identifier: Apache-2.0
#pragma once

// The snapshot cases: a name (the golden's file name), a size and how to build the scene.

#include <expected>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "render/draw_data.h"

namespace ts::render::testing {

struct SnapshotCase {
    std::string name;
    int width = 480;
    int height = 270;
    /// The scene, or why it cannot be built here (the case is then skipped).
    std::function<std::expected<DrawData, std::string>()> build;
};

[[nodiscard]] std::vector<SnapshotCase> snapshotCases();

/// GoogleTest prints a case by its name.
inline void PrintTo(const SnapshotCase& c, std::ostream* os) {
    *os << c.name;
}

} // namespace ts::render::testing
