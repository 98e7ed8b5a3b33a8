// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <string>

#include "core/result.h"

namespace ts::core {

/// Reads a whole file. Refuses files larger than maxBytes (a loader's documented limit).
[[nodiscard]] Result<std::string> readTextFile(const std::string& path,
                                               std::size_t maxBytes = 256u << 20);

/// Writes atomically: to a temporary file in the same folder, flushed, then renamed over
/// the target, so a crash mid-save never loses the old file.
[[nodiscard]] Status writeFileAtomic(const std::string& path, const std::string& contents);

} // namespace ts::core
