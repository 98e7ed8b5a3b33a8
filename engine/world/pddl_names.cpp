// SPDX-License-Identifier: Apache-2.0
#include "world/pddl_names.h"

#include <array>
#include <cctype>
#include <vector>

#include "world/goal.h"

namespace ts::world {

bool isReservedPddlName(std::string_view name) {
    // The arm and the TIAGo domain's constants and start base (tamp/symbolic_state.h), and the
    // PDDL words a parser may read as syntax where an object is expected.
    static constexpr std::array<std::string_view, 16> kReserved = {
        kRobotSymbol, "up_pos", "ik_base", "initial_base_pos", "and",    "or",
        "not",        "imply",  "exists",  "forall",           "when",   "either",
        "object",     "define", "domain",  "problem"};
    for (auto r : kReserved)
        if (r == name) return true;
    return false;
}

PddlNames::PddlNames(const Scene& scene) {
    // Names that are already symbols keep them; the others follow in scene order.
    std::vector<const Entity*> rest;
    scene.forEach([&](const Entity& e) {
        if (e.kind == EntityKind::Frame) return;
        if (pddlSafeName(e.name) == e.name && !isReservedPddlName(e.name)) {
            byName_[e.name] = e.id;
            byId_[toIndex(e.id)] = e.name;
        } else {
            rest.push_back(&e);
        }
    });
    for (const Entity* e : rest) {
        const std::string base = pddlSafeName(e->name);
        std::string n = base;
        for (int k = 2; byName_.contains(n) || isReservedPddlName(n); ++k)
            n = base + "_" + std::to_string(k);
        byName_[n] = e->id;
        byId_[toIndex(e->id)] = n;
    }
}

std::string PddlNames::of(EntityId id) const {
    if (id == kRobotArg) return std::string(kRobotSymbol);
    auto it = byId_.find(toIndex(id));
    return it == byId_.end() ? std::string() : it->second;
}

std::optional<EntityId> PddlNames::entity(std::string_view symbol) const {
    if (symbol == kRobotSymbol) return kRobotArg;
    auto it = byName_.find(symbol);
    if (it == byName_.end()) return std::nullopt;
    return it->second;
}

} // namespace ts::world
