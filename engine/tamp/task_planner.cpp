// SPDX-License-Identifier: Apache-2.0
#include "tamp/task_planner.h"

#include "core/paths.h"
#include "core/text_file.h"

namespace ts::tamp {

core::Result<std::string> loadTiagoDomain() {
    std::string path = core::findDataFile("assets/pddl/tiago.pddl");
    if (path.empty())
        return core::fail(core::notFound(
            "the bundled PDDL domain assets/pddl/tiago.pddl was not found (set TS_DATA_DIR)"));
    return core::readTextFile(path, 1u << 20);
}

} // namespace ts::tamp
