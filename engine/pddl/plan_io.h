// SPDX-License-Identifier: Apache-2.0
#pragma once

// IPC plan files: one `(action arg ...)` per line, `;` comments. Also accepted: a leading
// step label `12:` and a trailing duration `[1]`, as some planners print them.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"

namespace ts::pddl {

struct PlanStep {
    std::string action;                         ///< lower-case
    std::vector<std::string> args;              ///< lower-case
    int line = 0;                               ///< in the plan file, 0 when not read from one
    [[nodiscard]] std::string toString() const; ///< "(pick c1 shelf1)"
    friend bool operator==(const PlanStep& a, const PlanStep& b) {
        return a.action == b.action && a.args == b.args;
    }
};

[[nodiscard]] core::Result<std::vector<PlanStep>> parsePlan(std::string_view text,
                                                            const std::string& fileName);
[[nodiscard]] core::Result<std::vector<PlanStep>> readPlanFile(const std::string& path);

/// A ground action name as the grounder writes it, "(pick c1 shelf1)", as a step.
[[nodiscard]] core::Result<PlanStep> parseStep(std::string_view text);

/// The plan in IPC format, then "; cost = N (unit cost)" or "; cost = N (general cost)".
[[nodiscard]] std::string writePlan(const std::vector<PlanStep>& plan, std::int64_t cost,
                                    bool unitCost);

} // namespace ts::pddl
