// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <expected>

#include "core/error.h"

namespace ts::core {

/// The engine's value-or-error type. Expected failures are values, never exceptions.
template <typename T> using Result = std::expected<T, Error>;

/// Result<void> with a name that reads well at call sites.
using Status = std::expected<void, Error>;

[[nodiscard]] inline std::unexpected<Error> fail(Error e) {
    return std::unexpected(std::move(e));
}

} // namespace ts::core
