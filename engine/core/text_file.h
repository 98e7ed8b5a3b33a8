// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "core/result.h"

namespace ts::core {

/// Reads a whole regular file of at most maxBytes (a loader's documented limit). Anything
/// else is refused before a byte is read, with a message saying what it is: a directory, a
/// FIFO, a device, a socket, a symlink loop, a missing file. The file is opened without
/// blocking (a FIFO swapped in between the check and the open cannot hang the caller) and
/// the read stops at maxBytes + 1 whatever the size the file claims.
/// Errors: NotFound (no such file), BadInput (not a regular file, too large), Io.
[[nodiscard]] Result<std::string> readTextFile(const std::string& path,
                                               std::size_t maxBytes = 256u << 20);

/// Like readTextFile, but the error message is only the predicate ("is a FIFO (named pipe),
/// not a regular file", "no such file"), for callers that name the file themselves.
[[nodiscard]] Result<std::string> readRegularFile(const std::string& path, std::size_t maxBytes);

struct WriteOptions {
    /// Replace a file that has no write permission for us (by default it is refused).
    bool overwriteReadOnly = false;
};

/// Saves `contents` to `path` so that a crash mid-save never loses the old file: written to
/// a temporary file in the target's folder, flushed, then renamed over the target.
///  - A symlink is followed: the file it points to is replaced, the link stays.
///  - An existing file keeps its mode and owner; a new one gets 0666 minus the umask.
///  - A file without write permission is refused (options.overwriteReadOnly overrides).
///  - A character device or FIFO (/dev/null, /dev/stdout, a pipe) is written through, never
///    replaced; a FIFO without a reader is an error, not a hang. Directories, block devices
///    and sockets are refused.
///  - When the owner of an existing file cannot be kept (the file is someone else's), the
///    file is rewritten in place instead (keeps owner and mode, but is not atomic).
[[nodiscard]] Status writeFileAtomic(const std::string& path, const std::string& contents,
                                     const WriteOptions& options = {});

/// The byte offset of the first byte that does not start a well-formed UTF-8 sequence, or
/// nullopt when all of `text` is well-formed.
[[nodiscard]] std::optional<std::size_t> firstInvalidUtf8(std::string_view text);

/// True when `text` is well-formed UTF-8 (no overlong forms, surrogates or code points
/// above U+10FFFF).
[[nodiscard]] bool isValidUtf8(std::string_view text);

} // namespace ts::core
