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

bool Domain::isDerived(const std::string& n) const {
    return std::any_of(axioms.begin(), axioms.end(),
                       [&](const DerivedAxiom& a) { return a.predicate == n; });
}

bool operator==(const Domain& a, const Domain& b) {
    return a.name == b.name && a.requirements == b.requirements && a.types == b.types &&
           a.constants == b.constants && a.predicates == b.predicates &&
           a.functions == b.functions && a.actions == b.actions && a.axioms == b.axioms;
}

namespace {

/// Calls fn(predicate, positive) for every atom of c, with its polarity in negation normal
/// form.
template <class F> void forEachLiteral(const Condition& c, bool positive, F&& fn) {
    switch (c.kind) {
    case Condition::Kind::Atom: fn(c.atom.predicate, positive); return;
    case Condition::Kind::Not: forEachLiteral(c.children.at(0), !positive, fn); return;
    case Condition::Kind::Imply:
        forEachLiteral(c.children.at(0), !positive, fn);
        forEachLiteral(c.children.at(1), positive, fn);
        return;
    default:
        for (const auto& ch : c.children)
            forEachLiteral(ch, positive, fn);
    }
}

} // namespace

core::Result<std::map<std::string, int>> stratify(const Domain& domain,
                                                  const std::string& fileName) {
    std::map<std::string, int> layer;
    for (const auto& a : domain.axioms)
        layer[a.predicate] = 0;
    // Bellman-Ford style: a stratification needs at most one stratum per derived predicate,
    // so a layer beyond that count means a cycle through a negative dependency.
    const int limit = int(layer.size());
    for (bool changed = true; changed;) {
        changed = false;
        for (const auto& a : domain.axioms) {
            int& head = layer[a.predicate];
            const DerivedAxiom* culprit = nullptr;
            std::string other;
            forEachLiteral(a.body, true, [&](const std::string& p, bool positive) {
                auto it = layer.find(p);
                if (it == layer.end()) return;
                const int need = it->second + (positive ? 0 : 1);
                if (need <= head) return;
                head = need;
                changed = true;
                if (head > limit && !culprit) {
                    culprit = &a;
                    other = p;
                }
            });
            if (culprit)
                return core::fail(
                    core::badInput("derived predicate '" + a.predicate +
                                       "' depends negatively on itself "
                                       "(through '" +
                                       other + "'): the rules are not stratifiable",
                                   core::SourceLocation{fileName, a.pos.line, a.pos.column}));
        }
    }
    return layer;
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
