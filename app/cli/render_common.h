// SPDX-License-Identifier: Apache-2.0
#pragma once

// Shared by `tamp render` and `tamp bench render`: size parsing and world → draw data.

#include <optional>
#include <string>
#include <utility>

namespace ts::cli {

/// "1280x720" → (1280, 720); nullopt (after printing why) when malformed or out of range.
[[nodiscard]] std::optional<std::pair<int, int>> parseImageSize(const std::string& command,
                                                                const std::string& text);

} // namespace ts::cli
