// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <functional>
#include <string>

namespace ts::core {

/// One progress report from long-running work. fraction is in [0, 1], or negative when
/// the total is unknown. Called on the worker's thread: receivers must be thread-safe.
struct Progress {
    std::string phase;  ///< e.g. "grounding", "search", "ik", "arm path"
    std::string detail; ///< free text for a status line
    double fraction = -1.0;
};

using ProgressCallback = std::function<void(const Progress&)>;

} // namespace ts::core
