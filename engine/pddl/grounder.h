// SPDX-License-Identifier: Apache-2.0
#pragma once

// Grounds a lifted domain + problem into a GroundTask (task.h).
//
// Pipeline: normalise (normalise.h: NNF, flattened effects) → relaxed reachability
// (Fast Downward's translator / Helmert 2009 idea: instantiate an action only when the
// positive atoms of its precondition are reachable, found by joining them against the
// reached facts, never by enumerating the cross product of parameter domains) → per
// instantiation, simplification against static facts and unreachable fluents, universal
// preconditions expanded through their negative literals (only the instantiations that
// can make the body false are visited; the rest are true by the closed world), disjunctions
// kept as clauses → negative conditions compiled into complementary facts ("(not (p a))"),
// maintained by every action that changes p, with add-after-delete respected under
// conditional effects.
//
// Failures: BadInput (a cost function without a value), Unsolvable (the goal is false by
// relaxed reachability), Limit (deadline, memory limit, or a precondition whose clause form
// explodes), Cancelled. The deadline, cancel token and memory estimate are polled in the inner
// loops of every phase (every join step, enumeration step, instantiation and built action),
// so grounding stops within milliseconds of either.

#include <string>

#include "core/cancel.h"
#include "core/result.h"
#include "pddl/ast.h"
#include "pddl/task.h"

namespace ts::pddl {

struct GroundOptions {
    /// See NormaliseOptions::compileFreeParameters (normalise.h). Plans must then be turned
    /// into PDDL steps with planSteps() / SearchResult::steps instead of the action names.
    bool compileFreeParameters = false;
    /// Stops grounding (ErrorCode::Limit) when the grounder's own data (atoms, action
    /// instantiations, ground actions; an estimate) exceeds this many MB; 0: no limit.
    std::size_t memoryLimitMB = 0;
};

[[nodiscard]] core::Result<GroundTask> ground(const Domain& domain, const Problem& problem,
                                              const core::Deadline& deadline = core::Deadline{});
[[nodiscard]] core::Result<GroundTask> ground(const Domain& domain, const Problem& problem,
                                              const core::Deadline& deadline,
                                              const GroundOptions& options);

/// Reads, parses and grounds two files.
[[nodiscard]] core::Result<GroundTask> groundFiles(const std::string& domainPath,
                                                   const std::string& problemPath);

/// The ground task as text (facts, init, goal, actions), for debugging and golden tests.
[[nodiscard]] std::string describe(const GroundTask& task);

} // namespace ts::pddl
