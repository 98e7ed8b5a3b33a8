// SPDX-License-Identifier: Apache-2.0
#pragma once

// PDDL tokens and the s-expression tree the parser works on. Names are lower-cased;
// `;` starts a comment to the end of the line. The reader never recurses deeper than
// kMaxNesting lists, so hostile input cannot exhaust the stack.

#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "pddl/ast.h"

namespace ts::pddl {

struct Token {
    enum class Kind : std::uint8_t { LParen, RParen, Name, End };
    Kind kind = Kind::End;
    std::string text; ///< lower-cased, for Name
    Pos pos;
};

/// Splits text into tokens. Fails on a character that cannot occur in PDDL.
[[nodiscard]] core::Result<std::vector<Token>> tokenize(std::string_view text,
                                                        const std::string& fileName);

struct SExpr {
    bool isList = false;
    std::string name; ///< when !isList
    std::vector<SExpr> items;
    Pos pos; ///< of the name or the opening parenthesis
    Pos end; ///< of the closing parenthesis (lists)

    [[nodiscard]] bool isName() const { return !isList; }
    [[nodiscard]] bool isName(std::string_view n) const { return !isList && name == n; }
    /// A list whose first item is the given name: (and ...), (:action ...).
    [[nodiscard]] bool isForm(std::string_view head) const {
        return isList && !items.empty() && items[0].isName(head);
    }
};

inline constexpr int kMaxNesting = 512;

/// Reads exactly one top-level list (a whole domain or problem file).
[[nodiscard]] core::Result<SExpr> readSExpr(std::string_view text, const std::string& fileName);

} // namespace ts::pddl
