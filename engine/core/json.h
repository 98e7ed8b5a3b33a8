// SPDX-License-Identifier: Apache-2.0
#pragma once

// JSON for execution records, benchmark figures and `--json` output: nlohmann::ordered_json
// (objects keep their keys in insertion order, so written files are stable and diffable;
// integers, unsigned 64-bit included, stay exact; doubles are written in their shortest
// round-trip form; inf and nan become null). Two wrappers give it the engine's conventions:
// a parse error is a core::Error at file:line:column, and writing never throws on invalid
// UTF-8 (each bad byte becomes U+FFFD, so the output is always valid JSON).

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/result.h"

namespace ts::core {

using Json = nlohmann::ordered_json;

/// Parses one JSON text (RFC 8259, strict: no comments, no trailing commas, valid UTF-8).
[[nodiscard]] Result<Json> parseJson(std::string_view text, const std::string& fileName = "<json>");

/// indent < 0: compact on one line; otherwise pretty with that many spaces.
[[nodiscard]] std::string dumpJson(const Json& json, int indent = -1);

} // namespace ts::core
