// SPDX-License-Identifier: Apache-2.0
#pragma once

// Resolution of the file URIs a URDF names (package://PKG/rest, file://path, absolute and
// relative paths), the way ROS 1 (ROS_PACKAGE_PATH) and ROS 2 (AMENT_PREFIX_PATH) find
// packages, plus folders the caller adds (the CLI's --package-path).
//
// A package PKG is found, in this order, under
//   1. each extra folder DIR, then each ROS_PACKAGE_PATH entry DIR (colon-separated):
//      DIR itself when its name is PKG, DIR/PKG, or the first DIR/**/PKG holding a package.xml
//      (breadth first, at most kMaxSearchDepth levels and kMaxSearchDirs folders per DIR; hidden
//      folders and directory symlinks are not entered, nor are packages' own subfolders);
//   2. each AMENT_PREFIX_PATH entry PREFIX: PREFIX/share/PKG;
//   3. the URDF's own folder: an ancestor folder named PKG, else the folder and its parent as
//      if they were the package root (a URDF shipped next to its meshes).
// Not thread-safe (it caches lookups); make one per load.

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"

namespace ts::robot {

inline constexpr int kMaxSearchDepth = 6;
inline constexpr int kMaxSearchDirs = 20000;

struct PackageSearch {
    std::vector<std::string> extra;          ///< caller's folders, searched first
    std::vector<std::string> rosPackagePath; ///< ROS_PACKAGE_PATH entries
    std::vector<std::string> amentPrefixes;  ///< AMENT_PREFIX_PATH entries

    /// `extra` plus the current ROS_PACKAGE_PATH and AMENT_PREFIX_PATH (empty entries dropped).
    [[nodiscard]] static PackageSearch fromEnvironment(std::vector<std::string> extra = {});
};

class PackageResolver {
public:
    explicit PackageResolver(PackageSearch search) : search_(std::move(search)) {}

    /// Folder of package `name`, searched as above without the URDF fallback.
    [[nodiscard]] std::optional<std::string> findPackage(std::string_view name);

    /// The file `uri` names, which must be an existing regular file. `baseFolder` is the URDF's
    /// folder (empty when the URDF has none: relative paths then fail). NotFound names the
    /// URI and every folder searched; BadInput for an unsupported scheme or an empty package.
    [[nodiscard]] core::Result<std::string> resolve(std::string_view uri,
                                                    const std::string& baseFolder);

private:
    std::optional<std::string> searchUnder(const std::string& root, const std::string& name,
                                           std::vector<std::string>* searched);

    PackageSearch search_;
    std::map<std::string, std::optional<std::string>, std::less<>> cache_;
    std::map<std::string, std::vector<std::string>, std::less<>> searchedFor_;
};

} // namespace ts::robot
