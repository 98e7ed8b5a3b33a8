// SPDX-License-Identifier: Apache-2.0
#pragma once

// Domain and problem given as text, solved end to end (parse, ground, search, validate on
// the lifted domain) by one planner configuration or by several, for the compatibility and
// derived-predicate tests.

#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pddl/diagnostics.h"
#include "pddl/grounder.h"
#include "pddl/parser.h"
#include "pddl/plan_io.h"
#include "pddl/search.h"
#include "pddl/validator.h"

namespace ts::pddl::testing {

struct Solved {
    SearchStatus status = SearchStatus::Unsolvable;
    bool groundedUnsolvable = false; ///< the grounder proved it (relaxed reachability)
    std::int64_t cost = -1;
    std::vector<std::string> steps;
    bool valid = false; ///< the lifted validator accepts the plan
    std::string validation;
    std::vector<core::Error> warnings; ///< domain's, then problem's
};

struct Texts {
    Domain domain;
    Problem problem;
    std::vector<core::Error> warnings;
};

/// Parses both texts (failing the test on a diagnostic).
inline std::optional<Texts> parseTexts(const std::string& domainText,
                                       const std::string& problemText) {
    auto d = parseDomainAll(domainText, "domain.pddl");
    EXPECT_TRUE(d.ok()) << formatAll(d.diagnostics);
    if (!d.ok()) return std::nullopt;
    auto p = parseProblemAll(problemText, "problem.pddl", *d.value);
    EXPECT_TRUE(p.ok()) << formatAll(p.diagnostics);
    if (!p.ok()) return std::nullopt;
    Texts t{*d.value, *p.value, d.value->warnings};
    t.warnings.insert(t.warnings.end(), p.value->warnings.begin(), p.value->warnings.end());
    return t;
}

inline Solved solveTexts(const std::string& domainText, const std::string& problemText,
                         const SearchOptions& options = {}) {
    Solved out;
    auto texts = parseTexts(domainText, problemText);
    if (!texts) return out;
    out.warnings = texts->warnings;
    GroundOptions g;
    g.compileFreeParameters = true;
    auto task = ground(texts->domain, texts->problem, core::Deadline{}, g);
    if (!task) {
        EXPECT_EQ(task.error().code, core::ErrorCode::Unsolvable) << task.error().format();
        out.groundedUnsolvable = true;
        return out;
    }
    SearchOptions o = options;
    if (o.timeoutSeconds <= 0) o.timeoutSeconds = 60.0; // a hang guard only
    SearchResult r = search(*task, o);
    out.status = r.status;
    if (r.status != SearchStatus::Solved) return out;
    out.cost = r.cost;
    out.steps = r.steps;
    std::vector<PlanStep> plan;
    for (const auto& s : r.steps) {
        auto step = parseStep(s);
        EXPECT_TRUE(step.has_value()) << s;
        if (step) plan.push_back(*step);
    }
    ValidationReport report = validatePlan(texts->domain, texts->problem, plan);
    out.valid = report.valid;
    out.validation = report.summary();
    return out;
}

struct PlannerConfig {
    const char* name;
    PlannerKind planner;
    HeuristicKind heuristic;
    bool optimal;
};

inline const std::vector<PlannerConfig>& plannerConfigs() {
    static const std::vector<PlannerConfig> configs = {
        {"ff", PlannerKind::FF, HeuristicKind::LmCut, false},
        {"lama", PlannerKind::Lama, HeuristicKind::LmCut, false},
        {"astar-blind", PlannerKind::AStar, HeuristicKind::Blind, true},
        {"astar-hmax", PlannerKind::AStar, HeuristicKind::HMax, true},
        {"astar-lmcut", PlannerKind::AStar, HeuristicKind::LmCut, true},
        {"auto-optimal", PlannerKind::Auto, HeuristicKind::LmCut, true},
    };
    return configs;
}

/// Solves with every configuration: each plan valid on the lifted domain, the optimal ones
/// costing what blind A* finds (the cross-check), the others no less. Returns the optimal
/// cost (-1 when blind search finds no plan; then none may).
inline std::int64_t expectSolvedByAll(const std::string& domainText,
                                      const std::string& problemText) {
    SearchOptions blind;
    blind.planner = PlannerKind::AStar;
    blind.heuristic = HeuristicKind::Blind;
    const Solved reference = solveTexts(domainText, problemText, blind);
    const bool solvable = reference.status == SearchStatus::Solved;
    for (const auto& c : plannerConfigs()) {
        SearchOptions o;
        o.planner = c.planner;
        o.heuristic = c.heuristic;
        o.optimal = c.optimal;
        const Solved s = solveTexts(domainText, problemText, o);
        if (!solvable) {
            EXPECT_NE(s.status, SearchStatus::Solved) << c.name;
            continue;
        }
        EXPECT_EQ(s.status, SearchStatus::Solved) << c.name;
        EXPECT_TRUE(s.valid) << c.name << ": " << s.validation;
        if (c.optimal) {
            EXPECT_EQ(s.cost, reference.cost) << c.name;
        } else {
            EXPECT_GE(s.cost, reference.cost) << c.name;
        }
    }
    if (solvable) {
        EXPECT_TRUE(reference.valid) << reference.validation;
    }
    return solvable ? reference.cost : -1;
}

} // namespace ts::pddl::testing
