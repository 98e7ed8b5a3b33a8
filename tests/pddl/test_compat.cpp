// SPDX-License-Identifier: Apache-2.0
// The PDDL 2.1 level-1 ADL fragment as FF and Fast Downward read it: one test per construct,
// each solved end to end by every planner configuration and validated on the lifted domain
// (issue 16 §1). Constructs outside the fragment are refused with file:line naming them.

#include <gtest/gtest.h>

#include "text_task.h"

namespace ts::pddl {
namespace {

using testing::expectSolvedByAll;
using testing::parseTexts;
using testing::solveTexts;

TEST(PddlCompat, PredicateDeclaredWithARepeatedVariableName) {
    // IPC briefcase style: (in ?obj ?obj) fixes the arity only.
    const char* domain = R"((define (domain carry)
  (:requirements :strips)
  (:predicates (in ?obj ?obj) (at ?obj ?obj) (place ?obj) (thing ?obj) (bag ?obj))
  (:action move :parameters (?b ?from ?to)
    :precondition (and (bag ?b) (place ?from) (place ?to) (at ?b ?from))
    :effect (and (at ?b ?to) (not (at ?b ?from))))
  (:action put-in :parameters (?t ?b ?p)
    :precondition (and (thing ?t) (bag ?b) (at ?t ?p) (at ?b ?p))
    :effect (and (in ?t ?b) (not (at ?t ?p))))
  (:action take-out :parameters (?t ?b ?p)
    :precondition (and (in ?t ?b) (at ?b ?p))
    :effect (and (at ?t ?p) (not (in ?t ?b)))))
)";
    const char* problem = R"((define (problem p) (:domain carry)
  (:objects home office keys case)
  (:init (place home) (place office) (thing keys) (bag case) (at keys home) (at case home))
  (:goal (at keys office)))
)";
    auto texts = parseTexts(domain, problem);
    ASSERT_TRUE(texts.has_value());
    ASSERT_EQ(texts->warnings.size(), 2u);
    EXPECT_EQ(texts->warnings[0].message,
              "parameter name '?obj' repeated (first at 3:20); a declaration only counts its "
              "arguments");
    ASSERT_TRUE(texts->warnings[0].location.has_value());
    EXPECT_EQ(texts->warnings[0].location->line, 3);
    EXPECT_EQ(texts->domain.predicates[0].params.size(), 2u);
    EXPECT_EQ(expectSolvedByAll(domain, problem), 3);
}

TEST(PddlCompat, RepeatedVariableStaysAnErrorWhereItBinds) {
    auto action = parseDomainAll(R"((define (domain d) (:predicates (p ?x ?y))
  (:action a :parameters (?x ?x) :effect (p ?x ?x))))",
                                 "d.pddl");
    ASSERT_EQ(action.diagnostics.size(), 1u) << formatAll(action.diagnostics);
    EXPECT_EQ(action.diagnostics[0].message, "duplicate parameter '?x' (first at 2:27)");
    auto quantifier = parseDomainAll(R"((define (domain d) (:predicates (p ?x ?y))
  (:action a :parameters () :precondition (forall (?x ?x) (p ?x ?x)) :effect (p a a))))",
                                     "d.pddl");
    ASSERT_FALSE(quantifier.diagnostics.empty());
    EXPECT_EQ(quantifier.diagnostics[0].message, "duplicate parameter '?x' (first at 2:52)");
}

TEST(PddlCompat, EitherTypes) {
    const char* domain = R"((define (domain either)
  (:requirements :strips :typing)
  (:types car bike - vehicle person place)
  (:predicates (at ?x - (either vehicle person) ?p - place) (ridden ?v - (either car bike)))
  (:action ride :parameters (?v - (either car bike) ?from ?to - place)
    :precondition (at ?v ?from)
    :effect (and (at ?v ?to) (not (at ?v ?from)) (ridden ?v))))
)";
    const char* problem = R"((define (problem p) (:domain either)
  (:objects c - car b - bike x y z - place)
  (:init (at c x) (at b y))
  (:goal (and (at c z) (at b z) (ridden c))))
)";
    EXPECT_EQ(expectSolvedByAll(domain, problem), 2);
}

const char* kConstantsDomain = R"((define (domain depot)
  (:requirements :strips :typing :equality)
  (:types crate place)
  (:constants depot - place)
  (:predicates (at ?c - crate ?p - place) (road ?a ?b - place))
  (:action carry :parameters (?c - crate ?from ?to - place)
    :precondition (and (at ?c ?from) (road ?from ?to) (not (= ?to ?from)))
    :effect (and (at ?c ?to) (not (at ?c ?from)))))
)";

TEST(PddlCompat, DomainConstantsUsedInTheProblem) {
    const char* problem = R"((define (problem p) (:domain depot)
  (:objects c1 c2 - crate shop - place)
  (:init (at c1 shop) (at c2 depot) (road shop depot) (road depot shop))
  (:goal (and (at c1 depot) (at c2 shop))))
)";
    EXPECT_EQ(expectSolvedByAll(kConstantsDomain, problem), 2);
}

TEST(PddlCompat, ObjectsRedeclaredInProblemAndDomain) {
    // FF reads a domain constant listed again in :objects (with its type or a wider one).
    const char* problem = R"((define (problem p) (:domain depot)
  (:objects c1 - crate depot shop - place)
  (:init (at c1 shop) (road shop depot))
  (:goal (at c1 depot)))
)";
    auto texts = parseTexts(kConstantsDomain, problem);
    ASSERT_TRUE(texts.has_value());
    ASSERT_EQ(texts->warnings.size(), 1u);
    EXPECT_EQ(texts->warnings[0].message,
              "object 'depot' is also a constant of the domain, the repetition is ignored");
    EXPECT_EQ(texts->problem.objects.size(), 2u); // c1 and shop
    EXPECT_EQ(expectSolvedByAll(kConstantsDomain, problem), 1);
    // Another, unrelated type is still an error.
    const char* clash = R"((define (problem p) (:domain depot)
  (:objects depot - crate) (:init) (:goal (and))))";
    auto d = parseDomain(kConstantsDomain, "d.pddl");
    ASSERT_TRUE(d.has_value());
    auto bad = parseProblemAll(clash, "p.pddl", *d);
    ASSERT_EQ(bad.diagnostics.size(), 1u) << formatAll(bad.diagnostics);
    EXPECT_EQ(bad.diagnostics[0].message,
              "duplicate object 'depot' (a constant of the domain of type 'place')");
}

const char* kToggleProblem = R"((define (problem p) (:domain toggle)
  (:objects a b)
  (:init (off a) (off b))
  (:goal (and (on a) (on b) (not (off a)))))
)";

std::string toggleDomain(const std::string& requirements) {
    return "(define (domain toggle)\n" + requirements + R"(
  (:predicates (on ?x) (off ?x))
  (:action switch :parameters (?x)
    :precondition (and (off ?x) (not (on ?x)))
    :effect (and (on ?x) (not (off ?x)))))
)";
}

TEST(PddlCompat, RequirementsOmitted) {
    // Negative preconditions and goals without any :requirements (FF and FD do not check).
    EXPECT_EQ(expectSolvedByAll(toggleDomain(""), kToggleProblem), 2);
}

TEST(PddlCompat, RequirementsListedRedundantly) {
    auto texts = parseTexts(toggleDomain("(:requirements :strips :adl :typing :strips "
                                         ":negative-preconditions :adl :equality)"),
                            kToggleProblem);
    ASSERT_TRUE(texts.has_value());
    EXPECT_EQ(texts->domain.requirements,
              (std::vector<std::string>{"strips", "adl", "typing", "negative-preconditions",
                                        "equality"}));
    EXPECT_EQ(expectSolvedByAll(toggleDomain("(:requirements :strips :adl :strips :adl)"),
                                kToggleProblem),
              2);
}

TEST(PddlCompat, EqualityWithConstants) {
    const char* domain = R"((define (domain eq)
  (:requirements :strips :equality)
  (:constants home)
  (:predicates (at ?x) (visited ?x) (loc ?x))
  (:action go :parameters (?from ?to)
    :precondition (and (at ?from) (loc ?to) (not (= ?from ?to)))
    :effect (and (at ?to) (not (at ?from))
                 (when (not (= ?to home)) (visited ?to)))))
)";
    const char* problem = R"((define (problem p) (:domain eq)
  (:objects a b)
  (:init (at home) (loc home) (loc a) (loc b))
  (:goal (and (visited a) (visited b) (at home) (not (visited home)))))
)";
    EXPECT_EQ(expectSolvedByAll(domain, problem), 3);
}

TEST(PddlCompat, NestedImplyAndForallInEffectConditions) {
    // A lamp lights when every switch wired to it is on; flipping the master switch lights
    // every lamp whose switches are all on (nested forall / when / imply).
    const char* domain = R"((define (domain lamps)
  (:requirements :adl)
  (:predicates (switch ?s) (lamp ?l) (wired ?s ?l) (on ?s) (lit ?l) (ready))
  (:action flip :parameters (?s) :precondition (and (switch ?s) (not (on ?s)))
    :effect (on ?s))
  (:action master :parameters ()
    :effect (and (ready)
      (forall (?l) (when (and (lamp ?l)
                              (forall (?s) (imply (wired ?s ?l) (on ?s))))
                         (and (lit ?l)
                              (forall (?s) (when (and (wired ?s ?l) (imply (lamp ?l) (on ?s)))
                                                 (not (on ?s))))))))))
)";
    const char* problem = R"((define (problem p) (:domain lamps)
  (:objects s1 s2 s3 l1 l2)
  (:init (switch s1) (switch s2) (switch s3) (lamp l1) (lamp l2)
         (wired s1 l1) (wired s2 l1) (wired s3 l2))
  (:goal (and (lit l1) (not (lit l2)) (not (on s1)) (ready))))
)";
    // flip s1, flip s2, master (which turns s1 and s2 off again).
    EXPECT_EQ(expectSolvedByAll(domain, problem), 3);
}

TEST(PddlCompat, EmptyOrMissingParameters) {
    const char* domain = R"((define (domain empty)
  (:predicates (a) (b) (c))
  (:action one :parameters () :precondition () :effect (a))
  (:action two :precondition (a) :effect (b))
  (:action three :parameters ( ) :precondition (and) :effect (and (c) (not (a)))))
)";
    const char* problem = R"((define (problem p) (:domain empty) (:init) (:goal (and (b) (c)))))";
    EXPECT_EQ(expectSolvedByAll(domain, problem), 3);
}

TEST(PddlCompat, CommentsAndOddWhitespaceAnywhere) {
    const std::string domain = "; leading comment\r\n(define;x\r\n(domain\tws);y\r\n"
                               "(:requirements\f:strips)\r\n(:predicates(p ?x)(q ?x))\r\n"
                               "(:action\t go\v:parameters(?x);params\r\n"
                               ":precondition(p ?x)\r\n;between\r\n:effect(and(q ?x)(not(p ?x))))"
                               ";last\r\n)";
    const std::string problem = "(define(problem x)(:domain ws);c\n(:objects\n\n o1 ;c\n o2)"
                                "(:init(p o1)(p o2));c\n(:goal(and(q o1)(q o2))));end";
    EXPECT_EQ(expectSolvedByAll(domain, problem), 2);
}

TEST(PddlCompat, UpperCaseKeywordsAndNames) {
    const char* domain = R"((DEFINE (DOMAIN Shout)
  (:REQUIREMENTS :STRIPS :TYPING :NEGATIVE-PRECONDITIONS)
  (:TYPES Box)
  (:PREDICATES (Open ?B - BOX) (Full ?b - box))
  (:ACTION Fill :PARAMETERS (?B - Box)
    :PRECONDITION (AND (OPEN ?b) (NOT (FULL ?B)))
    :EFFECT (AND (Full ?B) (NOT (Open ?B)))))
)";
    const char* problem = R"((DEFINE (PROBLEM P1) (:DOMAIN SHOUT)
  (:OBJECTS Box1 BOX2 - BOX)
  (:INIT (OPEN box1) (Open Box2))
  (:GOAL (AND (FULL BOX1) (full box2))))
)";
    EXPECT_EQ(expectSolvedByAll(domain, problem), 2);
}

TEST(PddlCompat, TypesAndPredicatesMayShareNames) {
    // IPC domains often name a predicate after a type ("(block ?x)" next to "- block").
    const char* domain = R"((define (domain names)
  (:requirements :strips :typing)
  (:types block place)
  (:predicates (block ?b - block) (place ?p - place) (at ?b - block ?p - place))
  (:action push :parameters (?b - block ?from ?to - place)
    :precondition (and (block ?b) (place ?to) (at ?b ?from))
    :effect (and (at ?b ?to) (not (at ?b ?from)))))
)";
    const char* problem = R"((define (problem p) (:domain names)
  (:objects block - block place at - place)
  (:init (block block) (place place) (at block at))
  (:goal (at block place)))
)";
    EXPECT_EQ(expectSolvedByAll(domain, problem), 1);
}

TEST(PddlCompat, OutsideTheFragmentTheMessageNamesConstructFileAndLine) {
    struct Case {
        const char* text;
        const char* message;
        int line;
    };
    const Case cases[] = {
        {"(define (domain d)\n  (:predicates (p))\n  (:functions (fuel) - number)\n"
         "  (:action a :parameters ()\n    :precondition (>= (fuel) 1) :effect (p)))",
         "numeric comparison '>=' (:numeric-fluents) is not supported", 5},
        {"(define (domain d)\n  (:predicates (p))\n  (:functions (fuel) - number)\n"
         "  (:action a :parameters ()\n    :effect (assign (fuel) 1)))",
         "numeric effect 'assign' (:numeric-fluents) is not supported", 5},
        {"(define (domain d)\n  (:requirements :strips\n   :numeric-fluents))",
         "requirement ':numeric-fluents' is not supported", 3},
        {"(define (domain d)\n  (:predicates (p))\n\n  (:durative-action a\n"
         "    :parameters () :duration (= ?duration 1)))",
         "durative actions (:durative-actions) are not supported", 4},
    };
    for (const auto& c : cases) {
        auto out = parseDomainAll(c.text, "dir/domain.pddl");
        ASSERT_EQ(out.diagnostics.size(), 1u) << formatAll(out.diagnostics);
        const core::Error& e = out.diagnostics[0];
        EXPECT_EQ(e.message, c.message);
        ASSERT_TRUE(e.location.has_value());
        EXPECT_EQ(e.location->file, "dir/domain.pddl");
        EXPECT_EQ(e.location->line, c.line) << c.message;
        EXPECT_NE(e.format().find("dir/domain.pddl:" + std::to_string(c.line) + ":"),
                  std::string::npos)
            << e.format();
    }
}

} // namespace
} // namespace ts::pddl
