// SPDX-License-Identifier: Apache-2.0
#include "robot/package_path.h"

#include <cstdlib>
#include <deque>
#include <filesystem>
#include <system_error>

namespace ts::robot {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> splitPathList(const char* value) {
    std::vector<std::string> out;
    if (value == nullptr) return out;
    std::string_view rest(value);
    while (!rest.empty()) {
        const auto colon = rest.find(':');
        const std::string_view item = rest.substr(0, colon);
        if (!item.empty()) out.emplace_back(item);
        if (colon == std::string_view::npos) break;
        rest.remove_prefix(colon + 1);
    }
    return out;
}

bool isDirectory(const fs::path& p) {
    std::error_code ec;
    return fs::is_directory(p, ec);
}

bool isRegularFile(const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
}

std::string joinList(const std::vector<std::string>& items) {
    std::string out;
    for (const auto& s : items)
        out += (out.empty() ? "" : ", ") + s;
    return out.empty() ? "(none)" : out;
}

} // namespace

PackageSearch PackageSearch::fromEnvironment(std::vector<std::string> extra) {
    PackageSearch s;
    s.extra = std::move(extra);
    std::erase_if(s.extra, [](const std::string& e) { return e.empty(); });
    s.rosPackagePath = splitPathList(std::getenv("ROS_PACKAGE_PATH"));
    s.amentPrefixes = splitPathList(std::getenv("AMENT_PREFIX_PATH"));
    return s;
}

std::optional<std::string> PackageResolver::searchUnder(const std::string& root,
                                                        const std::string& name,
                                                        std::vector<std::string>* searched) {
    const fs::path base(root);
    if (searched) searched->push_back(root);
    if (!isDirectory(base)) return std::nullopt;
    if (base.filename() == name ||
        (base.filename().empty() && base.parent_path().filename() == name))
        return base.lexically_normal().string();
    if (isDirectory(base / name)) return (base / name).lexically_normal().string();
    // Breadth first, bounded: the nearest DIR/**/PKG with a package.xml.
    std::deque<std::pair<fs::path, int>> queue{{base, 0}};
    int visited = 0;
    while (!queue.empty() && visited < kMaxSearchDirs) {
        auto [dir, depth] = queue.front();
        queue.pop_front();
        ++visited;
        std::error_code ec;
        fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec);
        if (ec) continue;
        for (; it != fs::directory_iterator(); it.increment(ec)) {
            if (ec) break;
            const fs::directory_entry& e = *it;
            std::error_code ec2;
            if (e.is_symlink(ec2) || !e.is_directory(ec2)) continue;
            const std::string leaf = e.path().filename().string();
            if (leaf.empty() || leaf.front() == '.') continue;
            const bool isPackage = isRegularFile(e.path() / "package.xml");
            if (isPackage && leaf == name) return e.path().lexically_normal().string();
            // Packages do not nest: their own folders (meshes, urdf, ...) are not searched.
            if (!isPackage && depth + 1 < kMaxSearchDepth) queue.emplace_back(e.path(), depth + 1);
        }
    }
    return std::nullopt;
}

std::optional<std::string> PackageResolver::findPackage(std::string_view name) {
    if (auto it = cache_.find(name); it != cache_.end()) return it->second;
    const std::string pkg(name);
    std::vector<std::string> searched;
    std::optional<std::string> found;
    for (const auto* list : {&search_.extra, &search_.rosPackagePath}) {
        for (const auto& root : *list) {
            found = searchUnder(root, pkg, &searched);
            if (found) break;
        }
        if (found) break;
    }
    if (!found) {
        for (const auto& prefix : search_.amentPrefixes) {
            const fs::path share = fs::path(prefix) / "share";
            searched.push_back(share.string());
            if (isDirectory(share / pkg)) {
                found = (share / pkg).lexically_normal().string();
                break;
            }
        }
    }
    cache_.emplace(pkg, found);
    searchedFor_.emplace(pkg, std::move(searched));
    return found;
}

core::Result<std::string> PackageResolver::resolve(std::string_view uri,
                                                   const std::string& baseFolder) {
    const std::string text(uri);
    auto found = [](const fs::path& p) -> core::Result<std::string> {
        return p.lexically_normal().string();
    };
    if (uri.starts_with("package://")) {
        std::string_view rest = uri.substr(10);
        const auto slash = rest.find('/');
        const std::string pkg(rest.substr(0, slash));
        const std::string file(slash == std::string_view::npos ? "" : rest.substr(slash + 1));
        if (pkg.empty() || file.empty())
            return core::fail(core::badInput("'" + text + "' names no package or no file"));
        std::vector<std::string> searched;
        if (auto dir = findPackage(pkg)) {
            const fs::path p = fs::path(*dir) / file;
            if (isRegularFile(p)) return found(p);
            return core::fail(core::notFound("'" + text + "': package '" + pkg + "' is " + *dir +
                                             ", which has no file " + file));
        }
        searched = searchedFor_[pkg];
        // The URDF's own folder: an ancestor named after the package, else the folder and its
        // parent as the package root.
        if (!baseFolder.empty()) {
            fs::path dir = fs::path(baseFolder).lexically_normal();
            for (int up = 0; up < 4 && !dir.empty(); ++up) {
                if (dir.filename() == pkg) {
                    searched.push_back(dir.string());
                    if (isRegularFile(dir / file)) return found(dir / file);
                }
                if (dir == dir.parent_path()) break;
                dir = dir.parent_path();
            }
            const fs::path folder = fs::path(baseFolder).lexically_normal();
            for (const fs::path& root : {folder, folder.parent_path()}) {
                if (root.empty()) continue;
                searched.push_back(root.string() + " (URDF folder)");
                if (isRegularFile(root / file)) return found(root / file);
            }
        }
        return core::fail(core::notFound("'" + text + "': package '" + pkg +
                                         "' not found; searched " + joinList(searched)));
    }
    std::string_view path = uri;
    if (uri.starts_with("file://")) {
        path = uri.substr(7);
    } else if (const auto scheme = uri.find("://"); scheme != std::string_view::npos) {
        return core::fail(core::badInput("'" + text +
                                         "': unsupported URI scheme (expected package://, "
                                         "file:// or a path)"));
    }
    if (path.empty()) return core::fail(core::badInput("empty mesh file name"));
    const fs::path p{std::string(path)};
    if (p.is_absolute()) {
        if (isRegularFile(p)) return found(p);
        return core::fail(core::notFound("'" + text + "': no such file"));
    }
    if (baseFolder.empty())
        return core::fail(
            core::notFound("'" + text + "': a relative path, and the URDF has no folder"));
    if (isRegularFile(fs::path(baseFolder) / p)) return found(fs::path(baseFolder) / p);
    return core::fail(core::notFound("'" + text + "': not found in " + baseFolder));
}

} // namespace ts::robot
