// SPDX-License-Identifier: Apache-2.0
#include "core/json.h"

#include <algorithm>

namespace ts::core {

Result<Json> parseJson(std::string_view text, const std::string& fileName) {
    try {
        return Json::parse(text);
    } catch (const Json::parse_error& e) {
        // e.byte is the 1-based offset of the byte the parser stopped at.
        const std::size_t end = std::min(text.size(), e.byte > 0 ? e.byte - 1 : 0);
        int line = 1, column = 1;
        for (std::size_t i = 0; i < end; ++i) {
            if (text[i] == '\n') {
                ++line;
                column = 1;
            } else {
                ++column;
            }
        }
        // what(): "[json.exception.parse_error.101] parse error at line 3, column 8: syntax
        // error while parsing value - unexpected ']'; ...": keep the sentence after the place.
        std::string what = e.what();
        if (auto at = what.find(": "); at != std::string::npos) what = what.substr(at + 2);
        return fail(badInput("malformed JSON: " + what, SourceLocation{fileName, line, column}));
    }
}

std::string dumpJson(const Json& json, int indent) {
    return json.dump(indent, ' ', false, Json::error_handler_t::replace);
}

} // namespace ts::core
