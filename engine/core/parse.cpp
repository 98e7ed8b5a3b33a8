// SPDX-License-Identifier: Apache-2.0
#include "core/parse.h"

#include <charconv>
#include <cmath>

namespace ts::core {

Result<double> parseFiniteNumber(std::string_view text, std::string_view what) {
    const std::string shown(text);
    std::string_view t = text;
    if (!t.empty() && t.front() == '+') t.remove_prefix(1);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || end != t.data() + t.size()) {
        if (ec == std::errc::result_out_of_range)
            return fail(badInput(std::string(what) + " is out of range: '" + shown + "'"));
        return fail(badInput(std::string(what) + " expects a number, got '" + shown + "'"));
    }
    if (!std::isfinite(v))
        return fail(badInput(std::string(what) + " expects a finite number, got '" + shown + "'"));
    return v;
}

Result<double> parseSeconds(std::string_view text, std::string_view what) {
    auto v = parseFiniteNumber(text, what);
    if (!v) {
        Error e = v.error();
        e.message += " (a number of seconds >= 0; 0: no limit)";
        return fail(std::move(e));
    }
    if (*v < 0.0)
        return fail(badInput(std::string(what) + " must not be negative, got '" +
                             std::string(text) + "' (a number of seconds >= 0; 0: no limit)"));
    return *v;
}

} // namespace ts::core
