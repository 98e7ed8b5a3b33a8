// SPDX-License-Identifier: Apache-2.0
#include "core/text_file.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace ts::core {

namespace {

/// What a non-regular file is, as the end of "'x' is ...".
std::string kindOf(mode_t mode) {
    if (S_ISDIR(mode)) return "a directory, not a file";
    if (S_ISFIFO(mode)) return "a FIFO (named pipe), not a regular file";
    if (S_ISCHR(mode)) return "a character device, not a regular file";
    if (S_ISBLK(mode)) return "a block device, not a regular file";
    if (S_ISSOCK(mode)) return "a socket, not a regular file";
    return "not a regular file";
}

/// An errno from stat/open on a path we meant to read, as a predicate.
Error openError(int err) {
    switch (err) {
    case ENOENT: return notFound("no such file");
    case ENOTDIR: return notFound("no such file (a component of the path is not a folder)");
    case ELOOP: return badInput("is a symlink loop (too many levels of symbolic links)");
    case EACCES: return ioError("permission denied");
    case ENAMETOOLONG: return badInput("the path is too long");
    default: return ioError(std::strerror(err));
    }
}

struct Fd {
    int fd = -1;
    Fd() = default;
    explicit Fd(int f) : fd(f) {}
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
    int release() {
        const int f = fd;
        fd = -1;
        return f;
    }
};

std::string quoted(const std::string& path) {
    return "'" + path + "'";
}

Error withPath(Error e, const std::string& path) {
    if (e.code == ErrorCode::NotFound && e.message.starts_with("no such file"))
        e.message = "cannot open " + quoted(path) + ": " + e.message;
    else if (e.message.starts_with("is ") || e.message.starts_with("has "))
        e.message = quoted(path) + " " + e.message;
    else
        e.message = "cannot read " + quoted(path) + ": " + e.message;
    return e;
}

Status writeAll(int fd, const std::string& contents) {
    std::size_t written = 0;
    while (written < contents.size()) {
        const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            return fail(ioError(std::strerror(errno)));
        }
        written += static_cast<std::size_t>(n);
    }
    return {};
}

/// Follows symlinks from `path` to the name that is not a link (it may not exist yet).
Result<std::string> resolveLinks(const std::string& path) {
    std::string current = path;
    for (int hops = 0; hops < 40; ++hops) {
        struct stat st {};
        if (::lstat(current.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return current;
        std::string target(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : 255) + 1, '\0');
        const ssize_t n = ::readlink(current.c_str(), target.data(), target.size());
        if (n < 0)
            return fail(
                ioError("cannot read the symlink '" + current + "': " + std::strerror(errno)));
        target.resize(static_cast<std::size_t>(n));
        if (target.empty() || target.front() != '/') {
            const auto slash = current.rfind('/');
            if (slash != std::string::npos) target = current.substr(0, slash + 1) + target;
        }
        current = target;
    }
    return fail(badInput("'" + path + "' is a symlink loop (too many levels of symbolic links)"));
}

/// A fresh temporary name next to `target`, created exclusively with `mode` (minus umask).
Result<std::pair<std::string, int>> createTemporary(const std::string& target, mode_t mode) {
    static std::atomic<unsigned> counter{0};
    const auto slash = target.rfind('/');
    const std::string dir = slash == std::string::npos ? "" : target.substr(0, slash + 1);
    const std::string base = slash == std::string::npos ? target : target.substr(slash + 1);
    for (int attempt = 0; attempt < 100; ++attempt) {
        char suffix[48];
        std::snprintf(suffix, sizeof suffix, ".%ld.%u.tmp", static_cast<long>(::getpid()),
                      counter.fetch_add(1));
        std::string name = dir + "." + base + suffix;
        const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
        if (fd >= 0) return std::pair{std::move(name), fd};
        if (errno != EEXIST)
            return fail(ioError("cannot create a temporary file next to '" + target +
                                "': " + std::strerror(errno)));
    }
    return fail(ioError("cannot create a temporary file next to '" + target + "'"));
}

/// Writes through an existing non-regular node (a character device or a FIFO).
Status writeThrough(const std::string& path, const struct stat& st, const std::string& contents) {
    // O_NONBLOCK: opening a FIFO nobody reads fails with ENXIO instead of waiting forever.
    Fd fd(::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC | O_NONBLOCK));
    if (fd.fd < 0) {
        if (errno == ENXIO && S_ISFIFO(st.st_mode))
            return fail(ioError("cannot write '" + path + "': no process reads this FIFO"));
        return fail(ioError("cannot write '" + path + "': " + std::strerror(errno)));
    }
    const int flags = ::fcntl(fd.fd, F_GETFL);
    if (flags >= 0) (void)::fcntl(fd.fd, F_SETFL, flags & ~O_NONBLOCK);
    if (auto s = writeAll(fd.fd, contents); !s)
        return fail(ioError("cannot write '" + path + "': " + s.error().message));
    if (::close(fd.release()) != 0)
        return fail(ioError("cannot write '" + path + "': " + std::strerror(errno)));
    return {};
}

/// No write permission for the effective user. Root may write anything, so for root a file
/// with no write bit at all counts as read-only: someone made it so on purpose.
bool readOnlyFor(const std::string& path, const struct stat& st) {
    if (::geteuid() == 0) return (st.st_mode & 0222) == 0;
    return ::faccessat(AT_FDCWD, path.c_str(), W_OK, AT_EACCESS) != 0;
}

Status rewriteInPlace(const std::string& path, const std::string& contents) {
    Fd fd(::open(path.c_str(), O_WRONLY | O_TRUNC | O_NOCTTY | O_CLOEXEC));
    if (fd.fd < 0) return fail(ioError("cannot write '" + path + "': " + std::strerror(errno)));
    if (auto s = writeAll(fd.fd, contents); !s)
        return fail(ioError("cannot write '" + path + "': " + s.error().message));
    if (::fsync(fd.fd) != 0 || ::close(fd.release()) != 0)
        return fail(ioError("cannot write '" + path + "': " + std::strerror(errno)));
    return {};
}

} // namespace

Result<std::string> readRegularFile(const std::string& path, std::size_t maxBytes) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return fail(openError(errno));
    if (!S_ISREG(st.st_mode)) return fail(badInput("is " + kindOf(st.st_mode)));
    auto tooLarge = [&](std::uintmax_t size) {
        return fail(badInput("is " + std::to_string(size) + " bytes, larger than the limit of " +
                             std::to_string(maxBytes)));
    };
    if (static_cast<std::uintmax_t>(st.st_size) > maxBytes) return tooLarge(st.st_size);
    // Non-blocking: if the path was swapped for a FIFO since the stat, open() returns at once
    // and the fstat below refuses it.
    Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
    if (fd.fd < 0) return fail(openError(errno));
    if (::fstat(fd.fd, &st) != 0) return fail(ioError(std::strerror(errno)));
    if (!S_ISREG(st.st_mode)) return fail(badInput("is " + kindOf(st.st_mode)));
    if (static_cast<std::uintmax_t>(st.st_size) > maxBytes) return tooLarge(st.st_size);
    std::string out;
    out.resize(static_cast<std::size_t>(st.st_size) + 1);
    std::size_t used = 0;
    for (;;) {
        if (used == out.size()) {
            // The file grew since the fstat: keep reading, but never past the limit.
            if (out.size() > maxBytes) return tooLarge(out.size());
            out.resize(std::min<std::size_t>(maxBytes + 1, out.size() * 2 + 4096));
        }
        const ssize_t n = ::read(fd.fd, out.data() + used, out.size() - used);
        if (n < 0) {
            if (errno == EINTR) continue;
            return fail(ioError(std::strerror(errno)));
        }
        if (n == 0) break;
        used += static_cast<std::size_t>(n);
    }
    if (used > maxBytes) return tooLarge(used);
    out.resize(used);
    return out;
}

Result<std::string> readTextFile(const std::string& path, std::size_t maxBytes) {
    auto r = readRegularFile(path, maxBytes);
    if (!r) return fail(withPath(r.error(), path));
    return r;
}

Status writeFileAtomic(const std::string& path, const std::string& contents,
                       const WriteOptions& options) {
    // stat() follows links the kernel's way, including /proc's magic links (/dev/stdout ->
    // /proc/self/fd/1 -> pipe:[…]), so a device or pipe behind a link is found as such.
    struct stat st {};
    std::string target = path;
    const bool exists = ::stat(path.c_str(), &st) == 0;
    if (exists) {
        if (!S_ISREG(st.st_mode)) {
            if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))
                return writeThrough(path, st, contents);
            return fail(badInput("cannot write " + quoted(path) + ": it is " + kindOf(st.st_mode)));
        }
        // The file behind any symlinks: it is replaced, the links stay.
        if (char* real = ::realpath(path.c_str(), nullptr)) {
            target = real;
            std::free(real);
        }
    } else if (errno == ENOENT) {
        // A new file, or a dangling symlink: create the file the link names.
        auto resolved = resolveLinks(path);
        if (!resolved) return fail(resolved.error());
        target = *resolved;
    } else {
        Error e = openError(errno);
        return fail(ioError("cannot write " + quoted(path) + ": " + e.message));
    }
    const std::string shown =
        target == path ? quoted(path) : quoted(path) + " (-> " + quoted(target) + ")";
    if (exists && !options.overwriteReadOnly && readOnlyFor(target, st))
        return fail(ioError("cannot write " + shown +
                            ": the file is read-only (not replaced; make it writable first)"));

    const mode_t mode = exists ? (st.st_mode & 07777) : 0666;
    auto tmp = createTemporary(target, exists ? 0600 : mode);
    if (!tmp) return fail(tmp.error());
    const std::string tmpName = tmp->first;
    Fd fd(tmp->second);
    auto abandon = [&](const std::string& why) {
        ::unlink(tmpName.c_str());
        return fail(ioError("cannot write " + shown + ": " + why));
    };
    if (exists) {
        if (::fchown(fd.fd, st.st_uid, st.st_gid) != 0) {
            // The owner cannot be kept (someone else's file, or a group we are not in): keep
            // the file itself, with its owner, mode and links, and rewrite it in place.
            ::close(fd.release());
            ::unlink(tmpName.c_str());
            return rewriteInPlace(target, contents);
        }
        if (::fchmod(fd.fd, mode) != 0) return abandon(std::strerror(errno));
    }
    if (auto s = writeAll(fd.fd, contents); !s) return abandon(s.error().message);
    if (::fsync(fd.fd) != 0) return abandon(std::strerror(errno));
    if (::close(fd.release()) != 0) return abandon(std::strerror(errno));
    if (std::rename(tmpName.c_str(), target.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        ::unlink(tmpName.c_str());
        return fail(ioError("cannot replace " + shown + ": " + why));
    }
    return {};
}

std::optional<std::size_t> firstInvalidUtf8(std::string_view text) {
    const auto* begin = reinterpret_cast<const unsigned char*>(text.data());
    const auto* end = begin + text.size();
    const auto* p = begin;
    while (p < end) {
        const unsigned char c = *p;
        if (c < 0x80) {
            ++p;
            continue;
        }
        int extra = 0;
        std::uint32_t cp = 0, min = 0;
        if ((c & 0xE0) == 0xC0) {
            extra = 1;
            cp = c & 0x1F;
            min = 0x80;
        } else if ((c & 0xF0) == 0xE0) {
            extra = 2;
            cp = c & 0x0F;
            min = 0x800;
        } else if ((c & 0xF8) == 0xF0) {
            extra = 3;
            cp = c & 0x07;
            min = 0x10000;
        } else {
            return static_cast<std::size_t>(p - begin);
        }
        if (end - p <= extra) return static_cast<std::size_t>(p - begin);
        for (int k = 1; k <= extra; ++k) {
            if ((p[k] & 0xC0) != 0x80) return static_cast<std::size_t>(p - begin);
            cp = (cp << 6) | (p[k] & 0x3Fu);
        }
        if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
            return static_cast<std::size_t>(p - begin);
        p += extra + 1;
    }
    return std::nullopt;
}

bool isValidUtf8(std::string_view text) {
    return !firstInvalidUtf8(text).has_value();
}

} // namespace ts::core
