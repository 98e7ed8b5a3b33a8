// SPDX-License-Identifier: Apache-2.0
#include "core/text_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace ts::core {

Result<std::string> readTextFile(const std::string& path, std::size_t maxBytes) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        return fail(notFound("cannot open '" + path + "': no such file"));
    if (std::filesystem::is_directory(path, ec))
        return fail(badInput("'" + path + "' is a directory, not a file"));
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > maxBytes)
        return fail(badInput("'" + path + "' is " + std::to_string(size) +
                             " bytes, larger than the limit of " + std::to_string(maxBytes)));
    std::ifstream in(path, std::ios::binary);
    if (!in) return fail(ioError("cannot open '" + path + "': " + std::strerror(errno)));
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

Status writeFileAtomic(const std::string& path, const std::string& contents) {
    namespace fs = std::filesystem;
    const fs::path target(path);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::string tmpl = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
    const int fd = ::mkstemp(tmpl.data());
    if (fd < 0)
        return fail(ioError("cannot create a temporary file next to '" + path +
                            "': " + std::strerror(errno)));
    std::size_t written = 0;
    while (written < contents.size()) {
        const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            const std::string why = std::strerror(errno);
            ::close(fd);
            ::unlink(tmpl.c_str());
            return fail(ioError("cannot write '" + path + "': " + why));
        }
        written += static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        const std::string why = std::strerror(errno);
        ::unlink(tmpl.c_str());
        return fail(ioError("cannot write '" + path + "': " + why));
    }
    ::chmod(tmpl.c_str(), 0644);
    if (std::rename(tmpl.c_str(), path.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        ::unlink(tmpl.c_str());
        return fail(ioError("cannot replace '" + path + "': " + why));
    }
    return {};
}

} // namespace ts::core
