// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <vector>

namespace ts::core {

/// Folders searched for bundled data (assets/, worlds/), first match wins:
///   1. $TS_DATA_DIR, 2. <exe>/../share/tamp-studio (installed), 3. the source tree the
///   binary was built from (developer builds).
[[nodiscard]] std::vector<std::string> dataDirs();

/// Absolute path of a bundled file such as "assets/tiago/tiago.urdf" or
/// "worlds/tabletop.xml"; empty when no data folder holds it.
[[nodiscard]] std::string findDataFile(const std::string& relative);

} // namespace ts::core
