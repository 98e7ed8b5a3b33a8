// SPDX-License-Identifier: Apache-2.0
#include "core/paths.h"

#include <cstdlib>
#include <filesystem>

namespace ts::core {

std::vector<std::string> dataDirs() {
    namespace fs = std::filesystem;
    std::vector<std::string> dirs;
    if (const char* env = std::getenv("TS_DATA_DIR"); env && *env) dirs.emplace_back(env);
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        dirs.push_back((exe.parent_path().parent_path() / "share" / "tamp-studio").string());
        // tamp-engine in ${prefix}/libexec/tamp-studio (app/cli/CMakeLists.txt).
        if (exe.parent_path().filename() == "tamp-studio")
            dirs.push_back(
                (exe.parent_path().parent_path().parent_path() / "share" / "tamp-studio").string());
    }
#ifdef TS_SOURCE_DIR
    dirs.emplace_back(TS_SOURCE_DIR);
#endif
    return dirs;
}

std::string findDataFile(const std::string& relative) {
    std::error_code ec;
    for (const auto& dir : dataDirs()) {
        const auto p = std::filesystem::path(dir) / relative;
        if (std::filesystem::exists(p, ec)) return p.string();
    }
    return {};
}

} // namespace ts::core
