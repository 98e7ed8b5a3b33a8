// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ts::core {

/// What kind of failure an Error reports. The CLI maps these onto its exit codes
/// (see exitCodeFor in app/cli): BadInput → 1, Unsolvable → 2, Limit → 3, Cancelled → 4,
/// everything else → 70.
enum class ErrorCode : std::uint8_t {
    BadInput,   ///< malformed or inconsistent input (file, argument, goal)
    NotFound,   ///< a named file, entity, or symbol does not exist
    Unsolvable, ///< the problem is proved to have no solution
    Limit,      ///< a time or memory limit was reached
    Cancelled,  ///< the caller cancelled the work
    Io,         ///< reading or writing a file failed
    Internal,   ///< a bug or an unexpected third-party failure
};

[[nodiscard]] const char* toString(ErrorCode code);

/// A position in a text input. Lines and columns are 1-based; 0 means unknown.
struct SourceLocation {
    std::string file;
    int line = 0;
    int column = 0;

    [[nodiscard]] std::string toString() const; ///< "file:line:col", omitting unknown parts
    friend bool operator==(const SourceLocation&, const SourceLocation&) = default;
};

/// A structured failure: one sentence, an optional source position, and a context trail
/// from outermost to innermost ("in domain tiago", "in action pick", "in precondition").
struct Error {
    ErrorCode code = ErrorCode::Internal;
    std::string message;
    std::vector<std::string> context;
    std::optional<SourceLocation> location;

    Error() = default;
    Error(ErrorCode c, std::string msg) : code(c), message(std::move(msg)) {}
    Error(ErrorCode c, std::string msg, SourceLocation loc)
        : code(c), message(std::move(msg)), location(std::move(loc)) {}

    /// Appends an outer context frame: errors are built inside-out as they propagate,
    /// so the frame is inserted at the front.
    Error& within(std::string frame);

    /// "file:line:col: error: message (in a, in b)" on one line.
    [[nodiscard]] std::string format() const;
};

[[nodiscard]] Error badInput(std::string message);
[[nodiscard]] Error badInput(std::string message, SourceLocation location);
[[nodiscard]] Error notFound(std::string message);
[[nodiscard]] Error ioError(std::string message);
[[nodiscard]] Error internalError(std::string message);

} // namespace ts::core
