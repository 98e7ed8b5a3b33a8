// SPDX-License-Identifier: Apache-2.0
#pragma once

// A fixed hand-built scene that exercises every kind of draw data (furniture, items, a
// selection, a ghost, paths, a fact arrow, a highlighted surface). Used by the renderer's
// tests and snapshot goldens, and by `tamp bench render` when no world module is built.

#include "render/draw_data.h"

namespace ts::render {

/// `overlays` false gives only the shaded geometry.
[[nodiscard]] DrawData demoDrawData(bool overlays = true);

} // namespace ts::render
