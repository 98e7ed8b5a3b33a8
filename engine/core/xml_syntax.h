// SPDX-License-Identifier: Apache-2.0
#pragma once

// Where and why a text is not well-formed XML, in words a user can act on. The XML parser
// (tinyxml2) only says "XML_ERROR_PARSING_ATTRIBUTE" and a line; callers run this scan after
// the parser has refused a text to report the line, the column and what is wrong there.

#include <optional>
#include <string>
#include <string_view>

namespace ts::core {

struct XmlSyntaxIssue {
    int line = 0;   ///< 1-based
    int column = 0; ///< 1-based, in characters (UTF-8 code points)
    std::string
        message; ///< one sentence, e.g. "the value of attribute 'x' of <size> is not in quotes"
};

/// The first well-formedness error of `text` (tags, attributes, quotes, comments, CDATA,
/// processing instructions, nesting), or nothing when this scan finds none. Linear in the
/// size of the text; entities and character data are not checked.
[[nodiscard]] std::optional<XmlSyntaxIssue> findXmlSyntaxIssue(std::string_view text);

} // namespace ts::core
