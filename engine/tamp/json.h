// SPDX-License-Identifier: Apache-2.0
#pragma once

// A small JSON document model with a writer and a strict reader (RFC 8259), enough for
// execution records and benchmark output. Objects keep their keys in insertion order so
// written files are stable and diffable. Numbers are doubles; integers up to 2^53 survive
// a round trip exactly, and doubles are written with 17 significant digits.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "core/result.h"

namespace ts::tamp {

class Json {
public:
    using Array = std::vector<Json>;
    using Object = std::vector<std::pair<std::string, Json>>;

    Json() = default; ///< null
    Json(std::nullptr_t) {}
    Json(bool b) : value_(b) {}
    Json(double d) : value_(d) {}
    Json(int i) : value_(static_cast<double>(i)) {}
    Json(std::int64_t i) : value_(static_cast<double>(i)) {}
    Json(std::uint64_t i) : value_(static_cast<double>(i)) {}
    Json(const char* s) : value_(std::string(s)) {}
    Json(std::string s) : value_(std::move(s)) {}
    Json(Array a) : value_(std::move(a)) {}
    Json(Object o) : value_(std::move(o)) {}

    [[nodiscard]] static Json array() { return Json(Array{}); }
    [[nodiscard]] static Json object() { return Json(Object{}); }

    [[nodiscard]] bool isNull() const { return std::holds_alternative<std::monostate>(value_); }
    [[nodiscard]] bool isBool() const { return std::holds_alternative<bool>(value_); }
    [[nodiscard]] bool isNumber() const { return std::holds_alternative<double>(value_); }
    [[nodiscard]] bool isString() const { return std::holds_alternative<std::string>(value_); }
    [[nodiscard]] bool isArray() const { return std::holds_alternative<Array>(value_); }
    [[nodiscard]] bool isObject() const { return std::holds_alternative<Object>(value_); }

    /// Typed access with a fallback when the value has another type.
    [[nodiscard]] bool asBool(bool fallback = false) const;
    [[nodiscard]] double asNumber(double fallback = 0.0) const;
    [[nodiscard]] std::int64_t asInt(std::int64_t fallback = 0) const;
    [[nodiscard]] std::string asString(const std::string& fallback = {}) const;
    [[nodiscard]] const Array& items() const;    ///< empty unless an array
    [[nodiscard]] const Object& members() const; ///< empty unless an object

    /// Object member lookup; a shared null when absent or not an object.
    [[nodiscard]] const Json& operator[](std::string_view key) const;
    [[nodiscard]] bool contains(std::string_view key) const;

    /// Appends to an array (turning null into an array) or sets an object member (turning
    /// null into an object; replaces an existing key).
    Json& push(Json v);
    Json& set(std::string key, Json v);

    /// indent < 0: compact on one line; otherwise pretty with that many spaces.
    [[nodiscard]] std::string dump(int indent = -1) const;

    /// Parses one JSON text; errors carry line:column in `fileName`.
    [[nodiscard]] static core::Result<Json> parse(std::string_view text,
                                                  const std::string& fileName = "<json>");

    friend bool operator==(const Json&, const Json&) = default;

private:
    std::variant<std::monostate, bool, double, std::string, Array, Object> value_;
    void dumpTo(std::string& out, int indent, int depth) const;
};

/// Appends `s` as a quoted JSON string with escapes.
void appendJsonString(std::string& out, std::string_view s);

} // namespace ts::tamp
