// SPDX-License-Identifier: Apache-2.0
#pragma once

// Numbers typed by a user (command-line options, dialog fields), validated in one place so
// every command accepts and refuses the same spellings.

#include <string>
#include <string_view>

#include "core/result.h"

namespace ts::core {

/// A finite decimal number ("2", "-0.5", "1e3"); refuses "inf", "nan", hex floats, empty
/// text and trailing junk. `what` names the value in the message, e.g. "--time".
[[nodiscard]] Result<double> parseFiniteNumber(std::string_view text, std::string_view what);

/// A time limit in seconds: a finite number >= 0, where 0 means "no limit". Negative, NaN
/// and infinite values are refused (BadInput) rather than read as "no limit"; very large
/// values are fine (core::Deadline saturates them).
[[nodiscard]] Result<double> parseSeconds(std::string_view text, std::string_view what);

} // namespace ts::core
