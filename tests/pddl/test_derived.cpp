// SPDX-License-Identifier: Apache-2.0
// Derived predicates (PDDL 2.2 :derived, as Fast Downward supports them; issue 16 §1):
// stratified rules evaluated to a fixpoint after every step, used in preconditions, goals
// and effect conditions. Every planner configuration solves the domains below, the lifted
// validator accepts the plans, and the optimal ones cost what blind search finds.

#include <gtest/gtest.h>

#include "pddl/axioms.h"
#include "pddl/heuristics.h"
#include "pddl/search_space.h"
#include "pddl/writer.h"
#include "text_task.h"

namespace ts::pddl {
namespace {

using testing::expectSolvedByAll;
using testing::parseTexts;

// Reachability by transitive closure (recursive, positive), its negation one stratum up, a
// derived precondition and a derived effect condition: the short way to g passes the trap,
// which must stay cut off for (safe).
const char* kRoads = R"((define (domain roads)
  (:requirements :strips :typing :derived-predicates :negative-preconditions
                 :conditional-effects :equality :quantified-preconditions)
  (:types place)
  (:constants home - place)
  (:predicates (road ?a ?b - place) (open ?a ?b - place) (trap ?p - place)
               (goal-place ?p - place) (reachable ?p - place) (cut-off ?p - place)
               (done) (safe))
  (:derived (reachable ?p - place)
    (or (= ?p home) (exists (?q - place) (and (reachable ?q) (open ?q ?p)))))
  (:derived (cut-off ?p) (not (reachable ?p)))
  (:action open-road :parameters (?a ?b - place)
    :precondition (and (road ?a ?b) (reachable ?a) (not (open ?a ?b)))
    :effect (open ?a ?b))
  (:action celebrate :parameters (?p - place)
    :precondition (and (goal-place ?p) (reachable ?p))
    :effect (and (done)
                 (when (forall (?t - place) (imply (trap ?t) (cut-off ?t))) (safe)))))
)";

const char* kRoadsProblem = R"((define (problem two-ways) (:domain roads)
  (:objects a b g trap - place)
  (:init (road home a) (road a b) (road b g) (road home trap) (road trap g)
         (trap trap) (goal-place g))
  (:goal (and (done) (safe))))
)";

TEST(PddlDerived, RecursiveRulesNegationAndEffectConditionsSolvedByEveryPlanner) {
    // open home-a, a-b, b-g, celebrate g; through the trap (cost 3) (safe) never holds.
    EXPECT_EQ(expectSolvedByAll(kRoads, kRoadsProblem), 4);
}

TEST(PddlDerived, TheValidatorEvaluatesDerivedPredicates) {
    auto texts = parseTexts(kRoads, kRoadsProblem);
    ASSERT_TRUE(texts.has_value());
    auto steps = [](std::vector<std::string> lines) {
        std::vector<PlanStep> plan;
        for (const auto& l : lines)
            plan.push_back(*parseStep(l));
        return plan;
    };
    auto early = validatePlan(texts->domain, texts->problem, steps({"(celebrate g)"}));
    EXPECT_FALSE(early.valid);
    EXPECT_EQ(early.reason, "unsatisfied precondition: (reachable g) is false");
    auto trap = validatePlan(texts->domain, texts->problem,
                             steps({"(open-road home trap)", "(open-road trap g)", "(celebrate g)"}));
    EXPECT_FALSE(trap.valid);
    EXPECT_NE(trap.reason.find("goal not satisfied: (safe) is false"), std::string::npos)
        << trap.reason;
    auto good = validatePlan(
        texts->domain, texts->problem,
        steps({"(open-road home a)", "(open-road a b)", "(open-road b g)", "(celebrate g)"}));
    EXPECT_TRUE(good.valid) << good.summary();
}

// Dining philosophers (the IPC 2004 promela style, much simplified): find a deadlock, a state
// in which no philosopher can move. (can-move) is recursive through an exists; (deadlock)
// negates it one stratum up and is the goal.
const char* kDining = R"((define (domain dining)
  (:requirements :typing :derived-predicates :negative-preconditions :universal-preconditions
                 :existential-preconditions)
  (:types phil fork)
  (:predicates (left ?p - phil ?f - fork) (right ?p - phil ?f - fork) (free ?f - fork)
               (holds ?p - phil ?f - fork) (eating ?p - phil) (can-move ?p - phil) (deadlock))
  (:derived (can-move ?p - phil)
    (or (eating ?p)
        (exists (?f - fork) (and (left ?p ?f) (free ?f)))
        (exists (?f ?g - fork) (and (right ?p ?f) (free ?f) (left ?p ?g) (holds ?p ?g)))))
  (:derived (deadlock) (forall (?p - phil) (not (can-move ?p))))
  (:action take-left :parameters (?p - phil ?f - fork)
    :precondition (and (left ?p ?f) (free ?f))
    :effect (and (holds ?p ?f) (not (free ?f))))
  (:action take-right :parameters (?p - phil ?f ?g - fork)
    :precondition (and (right ?p ?f) (free ?f) (left ?p ?g) (holds ?p ?g))
    :effect (and (holds ?p ?f) (not (free ?f)) (eating ?p)))
  (:action release :parameters (?p - phil ?f ?g - fork)
    :precondition (and (eating ?p) (left ?p ?f) (right ?p ?g))
    :effect (and (not (eating ?p)) (not (holds ?p ?f)) (not (holds ?p ?g)) (free ?f) (free ?g))))
)";

TEST(PddlDerived, PhilosophersDeadlockAsADerivedGoal) {
    const char* problem = R"((define (problem three) (:domain dining)
  (:objects p1 p2 p3 - phil f1 f2 f3 - fork)
  (:init (left p1 f1) (right p1 f2) (left p2 f2) (right p2 f3) (left p3 f3) (right p3 f1)
         (free f1) (free f2) (free f3))
  (:goal (deadlock)))
)";
    EXPECT_EQ(expectSolvedByAll(kDining, problem), 3); // everyone takes the left fork
}

// Power supply restoration (IPC 2004 PSR style, much simplified): a line is fed from a closed
// breaker or through a closed switch from a fed line; feeding a faulty line is unsafe. The
// goal has a negated derived predicate.
const char* kPsr = R"((define (domain psr)
  (:requirements :typing :derived-predicates :negative-preconditions
                 :existential-preconditions)
  (:types device line)
  (:predicates (closed ?d - device) (feeds ?d - device ?l - line)
               (connects ?d - device ?from ?to - line) (faulty ?l - line)
               (fed ?l - line) (unsafe))
  (:derived (fed ?l - line)
    (or (exists (?b - device) (and (feeds ?b ?l) (closed ?b)))
        (exists (?s - device ?m - line) (and (connects ?s ?m ?l) (closed ?s) (fed ?m)))))
  (:derived (unsafe) (exists (?l - line) (and (faulty ?l) (fed ?l))))
  (:action close :parameters (?d - device) :precondition (not (closed ?d)) :effect (closed ?d))
  (:action open :parameters (?d - device) :precondition (closed ?d) :effect (not (closed ?d))))
)";

TEST(PddlDerived, PsrNegatedDerivedGoal) {
    const char* problem = R"((define (problem psr1) (:domain psr)
  (:objects b s12 s23 s14 s43 - device l1 l2 l3 l4 - line)
  (:init (closed b) (feeds b l1) (closed s12) (connects s12 l1 l2) (connects s23 l2 l3)
         (connects s14 l1 l4) (connects s43 l4 l3) (faulty l2))
  (:goal (and (fed l3) (not (unsafe)))))
)";
    EXPECT_EQ(expectSolvedByAll(kPsr, problem), 3); // open s12, close s14, close s43
}

TEST(PddlDerived, UnreachableDerivedGoalIsProvedUnsolvable) {
    const char* problem = R"((define (problem psr0) (:domain psr)
  (:objects b s - device l1 l2 - line)
  (:init (feeds b l1))
  (:goal (fed l2)))
)";
    for (const auto& c : testing::plannerConfigs()) {
        SearchOptions o;
        o.planner = c.planner;
        o.heuristic = c.heuristic;
        auto s = testing::solveTexts(kPsr, problem, o);
        EXPECT_TRUE(s.groundedUnsolvable || s.status == SearchStatus::Unsolvable) << c.name;
    }
}

TEST(PddlDerived, RulesThatAreNotStratifiableAreRefused) {
    auto out = parseDomainAll(R"((define (domain d) (:requirements :derived-predicates)
  (:predicates (p) (q) (r))
  (:derived (p) (r))
  (:derived (p) (not (q)))
  (:derived (q) (p)))
)",
                              "d.pddl");
    ASSERT_EQ(out.diagnostics.size(), 1u) << formatAll(out.diagnostics);
    EXPECT_NE(out.diagnostics[0].message.find("not stratifiable"), std::string::npos)
        << out.diagnostics[0].message;
    ASSERT_TRUE(out.diagnostics[0].location.has_value());
    EXPECT_EQ(out.diagnostics[0].location->file, "d.pddl");
    EXPECT_GE(out.diagnostics[0].location->line, 4);
}

TEST(PddlDerived, DerivedPredicatesAreNotEffectsNorInitialFacts) {
    auto effect = parseDomainAll(R"((define (domain d)
  (:predicates (p) (q))
  (:derived (p) (q))
  (:action a :parameters () :effect (p))))",
                                 "d.pddl");
    ASSERT_EQ(effect.diagnostics.size(), 1u) << formatAll(effect.diagnostics);
    EXPECT_NE(effect.diagnostics[0].message.find("'p' is a derived predicate"), std::string::npos);
    EXPECT_EQ(effect.diagnostics[0].location->line, 4);

    auto d = parseDomain("(define (domain d) (:predicates (p) (q)) (:derived (p) (q)))", "d");
    ASSERT_TRUE(d.has_value()) << d.error().format();
    auto init = parseProblemAll("(define (problem x) (:domain d) (:init (p)) (:goal (p)))",
                                "p.pddl", *d);
    ASSERT_EQ(init.diagnostics.size(), 1u) << formatAll(init.diagnostics);
    EXPECT_NE(init.diagnostics[0].message.find("cannot be given in :init"), std::string::npos);
}

TEST(PddlDerived, UndeclaredHeadDeclaresThePredicateAndRoundTrips) {
    auto d = parseDomain(R"((define (domain d) (:requirements :derived-predicates :typing)
  (:types t)
  (:predicates (base ?x - t))
  (:derived (above ?x - t) (base ?x))
  (:action a :parameters (?x - t) :precondition (above ?x) :effect (base ?x))))",
                         "d.pddl");
    ASSERT_TRUE(d.has_value()) << d.error().format();
    ASSERT_NE(d->findPredicate("above"), nullptr);
    EXPECT_TRUE(d->isDerived("above"));
    EXPECT_FALSE(d->isDerived("base"));
    auto again = parseDomain(writeDomain(*d), "again.pddl");
    ASSERT_TRUE(again.has_value()) << again.error().format() << "\n" << writeDomain(*d);
    EXPECT_EQ(*again, *d);
}

TEST(PddlDerived, AxiomEvaluatorComputesLayersToAFixpoint) {
    // Layer 0: r :- p; s :- r, q; r :- s (a cycle). Layer 1: (not s) from s; t :- (not s).
    GroundTask task;
    task.facts = {"(p)", "(q)", "(r)", "(s)", "(not (s))", "(t)", "(u)"};
    task.axioms = {{{0}, 2, 0}, {{1, 2}, 3, 0}, {{3}, 2, 0}, {{4}, 5, 1}};
    task.derivedFacts = {2, 3, 5};
    task.negatedDerived = {{4, 3, 0}};
    AxiomEvaluator eval(task);
    auto run = [&](std::vector<FactId> facts) {
        std::vector<std::uint64_t> s = packState(facts, task.facts.size());
        eval.evaluate(s.data());
        std::vector<FactId> out;
        for (FactId f = 0; f < FactId(task.facts.size()); ++f)
            if (SearchSpace::test(s.data(), f)) out.push_back(f);
        return out;
    };
    EXPECT_EQ(run({0, 1, 6}), (std::vector<FactId>{0, 1, 2, 3, 6}));
    EXPECT_EQ(run({0}), (std::vector<FactId>{0, 2, 4, 5}));
    // Stale derived facts are cleared: s and t cannot both hold.
    EXPECT_EQ(run({1, 3, 5}), (std::vector<FactId>{1, 4, 5}));
}

} // namespace
} // namespace ts::pddl
