// SPDX-License-Identifier: Apache-2.0
#pragma once

// The PDDL-safe spelling of a name, on its own so that the loop's library (ts_tamp_core, which
// links no world module) can use it: header only, no dependencies.

#include <cctype>
#include <string>
#include <string_view>

namespace ts::world {

/// The PDDL-safe spelling of `name` (before collisions are resolved). Inline: the loop's
/// library (ts_tamp_core) uses it without linking the world module.
[[nodiscard]] inline std::string pddlSafeName(std::string_view name) {
    std::string out;
    for (char c : name) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x80 && (std::isalnum(u) || c == '-' || c == '_'))
            out += static_cast<char>(std::tolower(u));
        else
            out += '_';
    }
    if (out.empty() || !std::isalpha(static_cast<unsigned char>(out[0]))) out = "o" + out;
    return out;
}

} // namespace ts::world
