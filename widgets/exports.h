// SPDX-License-Identifier: Apache-2.0
#pragma once

// File ▸ Export: PDDL (domain + problem) of the current state or of a timeline iteration,
// the plan in IPC format, the execution record as JSON. The problem text of an iteration
// is the record's copy of exactly what the task planner was given.

#include <string>

#include "core/result.h"
#include "tamp/execution_record.h"
#include "world/world_file.h"

namespace ts::widgets {

struct PddlPair {
    std::string domain;
    std::string problem;
};

/// The symbolic view of a world as the loop builds it before its first iteration.
[[nodiscard]] core::Result<PddlPair> currentStatePddl(const world::WorldDocument& world,
                                                      const std::string& problemName);
/// Iteration `index` (0-based) of a record.
[[nodiscard]] core::Result<PddlPair> iterationPddl(const tamp::ExecutionRecord& record, int index);
/// Writes `problemPath` and, next to it, `<stem>-domain.pddl` (returned).
[[nodiscard]] core::Result<std::string> writePddl(const PddlPair& pddl,
                                                  const std::string& problemPath);
[[nodiscard]] core::Status writePlan(const tamp::ExecutionRecord& record, const std::string& path);

} // namespace ts::widgets
