// SPDX-License-Identifier: Apache-2.0
#pragma once

// The symbols the task planner knows the entities by, derived once from the scene: lower
// case, every character other than a-z, 0-9, '-' and '_' becomes '_', a name that does not
// start with a letter gets an 'o' in front. A name that is already such a symbol keeps it;
// the others, in scene order, take the first of base, base_2, base_3, ... that is free
// (not an entity's own name, not taken before, not a symbol of the domain such as "robot").
// So the map is unique and reversible, and any two worlds with the same names agree.

#include <cctype>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "world/scene.h"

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

/// Symbols the domain or the loop use for themselves: the arm, its constants and keywords.
[[nodiscard]] bool isReservedPddlName(std::string_view name);

class PddlNames {
public:
    PddlNames() = default;
    /// Names every entity of `scene` except frames.
    explicit PddlNames(const Scene& scene);

    /// The entity's symbol; empty for an unknown id or a frame. kRobotArg gives "robot".
    [[nodiscard]] std::string of(EntityId id) const;
    /// The entity a symbol stands for ("robot" → kRobotArg).
    [[nodiscard]] std::optional<EntityId> entity(std::string_view symbol) const;
    [[nodiscard]] const std::map<std::string, EntityId, std::less<>>& bySymbol() const {
        return byName_;
    }

private:
    std::map<std::string, EntityId, std::less<>> byName_;
    std::map<std::uint32_t, std::string> byId_;
};

} // namespace ts::world
