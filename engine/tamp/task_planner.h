// SPDX-License-Identifier: Apache-2.0
#pragma once

// The task planner as the loop sees it: domain + problem text in, a plan out. The real
// one (makePddlPlanner) parses, grounds and searches with engine/pddl; tests may script
// one. Planning from text keeps the exported PDDL exactly what the planner saw.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/cancel.h"
#include "core/error.h"
#include "tamp/symbolic_state.h"

namespace ts::tamp {

enum class PlanStatus { Solved, NoPlan, Timeout, Cancelled, Failed };
[[nodiscard]] const char* toString(PlanStatus status);

struct PlanOptions {
    bool optimal = false;      ///< FF first, then A* for a proved-optimal plan
    double timeoutSeconds = 0; ///< <= 0: none
    core::CancelToken cancel;
    /// After the first plan, look for cheaper ones (pddl anytime search, restarting weighted
    /// A* under the best cost) for at most anytimeSeconds, within timeoutSeconds. Uses the
    /// domain's action costs when it has them.
    bool anytime = false;
    double anytimeSeconds = 0.5;
};

struct PlanOutcome {
    PlanStatus status = PlanStatus::NoPlan;
    std::vector<ActionCall> plan;
    std::string solver;          ///< "FF", "FF+A*", "A*"
    double seconds = 0.0;        ///< parse + ground + search
    std::uint64_t evaluated = 0; ///< evaluated states
    std::uint64_t generated = 0; ///< generated states
    std::size_t groundActions = 0;
    bool provedOptimal = false;
    core::Error error; ///< when Failed (e.g. the problem text does not parse)
};

class TaskPlanner {
public:
    virtual ~TaskPlanner() = default;
    virtual PlanOutcome plan(const std::string& domainText, const std::string& problemText,
                             const PlanOptions& options) = 0;
};

/// The engine/pddl planner (never null).
[[nodiscard]] std::unique_ptr<TaskPlanner> makePddlPlanner();

/// The bundled domain (assets/pddl/tiago.pddl).
[[nodiscard]] core::Result<std::string> loadTiagoDomain();

} // namespace ts::tamp
