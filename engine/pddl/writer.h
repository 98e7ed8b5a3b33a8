// SPDX-License-Identifier: Apache-2.0
#pragma once

// Prints a domain or problem as PDDL that this parser, FF, Fast Downward and VAL accept.
// parse(print(x)) == x for every x the parser produces.

#include <string>

#include "pddl/ast.h"

namespace ts::pddl {

[[nodiscard]] std::string writeDomain(const Domain& domain);
[[nodiscard]] std::string writeProblem(const Problem& problem);

[[nodiscard]] std::string writeCondition(const Condition& condition);
[[nodiscard]] std::string writeEffect(const Effect& effect);
[[nodiscard]] std::string writeAtom(const Atom& atom);

} // namespace ts::pddl
