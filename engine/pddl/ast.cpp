// SPDX-License-Identifier: Apache-2.0
#include "pddl/ast.h"

#include <algorithm>

namespace ts::pddl {

const PredicateDecl* Domain::findPredicate(const std::string& n) const {
    for (const auto& p : predicates)
        if (p.name == n) return &p;
    return nullptr;
}

const FunctionDecl* Domain::findFunction(const std::string& n) const {
    for (const auto& f : functions)
        if (f.name == n) return &f;
    return nullptr;
}

const Action* Domain::findAction(const std::string& n) const {
    for (const auto& a : actions)
        if (a.name == n) return &a;
    return nullptr;
}

bool Domain::hasRequirement(const std::string& n) const {
    return std::find(requirements.begin(), requirements.end(), n) != requirements.end();
}

bool operator==(const Domain& a, const Domain& b) {
    return a.name == b.name && a.requirements == b.requirements && a.types == b.types &&
           a.constants == b.constants && a.predicates == b.predicates &&
           a.functions == b.functions && a.actions == b.actions;
}

bool operator==(const Problem& a, const Problem& b) {
    return a.name == b.name && a.domainName == b.domainName && a.requirements == b.requirements &&
           a.objects == b.objects && a.init == b.init && a.numericInit == b.numericInit &&
           a.hasGoal == b.hasGoal && a.goal == b.goal && a.minimizeTotalCost == b.minimizeTotalCost;
}

bool isSubtype(const Domain& domain, const std::string& type, const std::string& ancestor) {
    if (type == ancestor || ancestor == "object") return true;
    // Breadth-first over parents; the parser rejects cycles, the visited bound guards anyway.
    std::vector<std::string> frontier{type};
    std::size_t steps = 0;
    while (!frontier.empty() && steps++ < domain.types.size() + 1) {
        std::vector<std::string> next;
        for (const auto& t : frontier) {
            for (const auto& decl : domain.types) {
                if (decl.name != t) continue;
                for (const auto& p : decl.parents) {
                    if (p == ancestor) return true;
                    next.push_back(p);
                }
            }
        }
        frontier = std::move(next);
    }
    return false;
}

} // namespace ts::pddl
