// SPDX-License-Identifier: Apache-2.0
#pragma once

// One fuzz input through the PDDL lexer, parser, writer, grounder and plan reader. Shared by
// the libFuzzer target and the regression test that replays kept crash inputs. An input may
// hold a domain and a problem separated by a line ";%%".

#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "pddl/grounder.h"
#include "pddl/parser.h"
#include "pddl/plan_io.h"
#include "pddl/search.h"
#include "pddl/validator.h"
#include "pddl/writer.h"

namespace ts::pddl {

inline void fuzzPddlOne(const std::uint8_t* data, std::size_t size) {
    const std::string_view all(reinterpret_cast<const char*>(data), size);
    std::string_view domainText = all;
    std::string_view problemText = all;
    if (auto cut = all.find("\n;%%\n"); cut != std::string_view::npos) {
        domainText = all.substr(0, cut);
        problemText = all.substr(cut + 5);
    }
    static const Domain kFixed = [] {
        auto d = parseDomain(
            "(define (domain f) (:requirements :adl :typing :action-costs)"
            " (:types a b - object) (:constants k - a)"
            " (:predicates (p ?x - a) (q ?x ?y - object) (r))"
            " (:functions (total-cost) - number (w ?x - a) - number)"
            " (:action go :parameters (?x - a ?y - b)"
            "  :precondition (and (p ?x) (or (r) (not (q ?x ?y)))"
            "   (forall (?z - b) (imply (q ?x ?z) (exists (?u - a) (p ?u)))))"
            "  :effect (and (q ?x ?y) (when (r) (not (p ?x)))"
            "   (forall (?z - b) (when (q ?z ?x) (r))) (increase (total-cost) (w ?x)))))",
            "fixed");
        return d ? *d : Domain{};
    }();
    auto checkProblem = [](std::string_view text, const Domain& domain) {
        auto p = parseProblemAll(text, "fuzz-problem", domain);
        if (!p.ok()) return;
        auto again = parseProblem(writeProblem(*p.value), "printed", domain);
        if (!again || !(*again == *p.value)) std::abort(); // the writer must round-trip
        auto task = ground(domain, *p.value, core::Deadline(0.5));
        if (task) {
            for (auto f : task->init)
                if (f < 0 || std::size_t(f) >= task->facts.size()) std::abort();
        }
        GroundOptions compiled;
        compiled.compileFreeParameters = true;
        auto small = ground(domain, *p.value, core::Deadline(0.5), compiled);
        if (small) {
            // Free parameters resolve along any applicable prefix; here, the first action.
            for (const auto& a : small->actions)
                for (const auto& fp : a.freeParameters)
                    for (const auto& [fact, object] : fp.choices)
                        if (fact < 0 || std::size_t(fact) >= small->facts.size() || object.empty())
                            std::abort();
            if (!small->actions.empty()) (void)planSteps(*small, {0});
        }
        (void)validatePlan(domain, *p.value, {});
    };
    auto d = parseDomainAll(domainText, "fuzz-domain");
    if (d.ok()) {
        auto again = parseDomain(writeDomain(*d.value), "printed");
        if (!again || !(*again == *d.value)) std::abort();
        checkProblem(problemText, *d.value);
    }
    checkProblem(problemText, kFixed);
    (void)parsePlan(all, "fuzz-plan");
}

} // namespace ts::pddl
