// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "pddl/diagnostics.h"
#include "pddl/lexer.h"
#include "pddl/parser.h"
#include "test_support.h"

namespace ts::pddl {
namespace {

using testing::readData;

const char* kMini = R"((define (domain mini)
  (:requirements :strips :typing)
  (:types block table - object)
  (:constants t1 - table)
  (:predicates (on ?x - block ?y - object) (clear ?x - object))
  (:action put
    :parameters (?b - block ?to - object)
    :precondition (and (clear ?b) (clear ?to))
    :effect (and (on ?b ?to) (not (clear ?to)))))
)";

Domain mini() {
    auto d = parseDomain(kMini, "mini.pddl");
    EXPECT_TRUE(d.has_value()) << (d ? "" : d.error().format());
    return d ? *d : Domain{};
}

/// The single diagnostic of a domain text (fails the test if there is not exactly one).
core::Error domainError(const std::string& text) {
    auto out = parseDomainAll(text, "d.pddl");
    EXPECT_EQ(out.diagnostics.size(), 1u) << formatAll(out.diagnostics);
    return out.diagnostics.empty() ? core::Error{} : out.diagnostics.front();
}

core::Error problemError(const std::string& text) {
    const Domain d = mini();
    auto out = parseProblemAll(text, "p.pddl", d);
    EXPECT_EQ(out.diagnostics.size(), 1u) << formatAll(out.diagnostics);
    return out.diagnostics.empty() ? core::Error{} : out.diagnostics.front();
}

std::string withAction(const std::string& action) {
    return std::string(R"((define (domain mini)
  (:requirements :strips :typing)
  (:types block table - object)
  (:constants t1 - table)
  (:predicates (on ?x - block ?y - object) (clear ?x - object))
)") + action +
           ")";
}

void expectAt(const core::Error& e, int line, int column) {
    ASSERT_TRUE(e.location.has_value()) << e.format();
    EXPECT_EQ(e.location->line, line) << e.format();
    EXPECT_EQ(e.location->column, column) << e.format();
}

TEST(PddlLexer, TokensAreLowerCasedWithPositionsAndCommentsSkipped) {
    auto toks = tokenize("(Define ; comment\n  (DOMAIN x))", "f");
    ASSERT_TRUE(toks.has_value());
    ASSERT_EQ(toks->size(), 8u);
    EXPECT_EQ((*toks)[1].text, "define");
    EXPECT_EQ((*toks)[3].text, "domain");
    EXPECT_EQ((*toks)[3].pos.line, 2);
    EXPECT_EQ((*toks)[3].pos.column, 4);
}

TEST(PddlLexer, RejectsStrayCharactersWithPosition) {
    auto toks = tokenize("(a\n  \"b\")", "f.pddl");
    ASSERT_FALSE(toks.has_value());
    EXPECT_EQ(toks.error().location->toString(), "f.pddl:2:3");
    EXPECT_NE(toks.error().message.find("unexpected character '\"'"), std::string::npos);
}

TEST(PddlLexer, UnbalancedParenthesesReportTheOpeningList) {
    auto e = readSExpr("(define (domain x)\n  (:predicates (p)", "f.pddl");
    ASSERT_FALSE(e.has_value());
    EXPECT_NE(e.error().message.find("missing ')' for the list '(:predicates' opened at 2:3"),
              std::string::npos)
        << e.error().message;
    expectAt(e.error(), 2, 3);
    auto extra = readSExpr("(a))", "f.pddl");
    ASSERT_FALSE(extra.has_value());
    expectAt(extra.error(), 1, 4);
}

TEST(PddlLexer, UnclosedListClosedByALaterParenthesisIsNamed) {
    // Issue 19 item 10: "(and" on line 6 lacks its ')'; the ')' meant for the action closes
    // it, and only "(define" is open at the end. The message names the "(and".
    const char* text = "(define (domain d)\n"
                       "  (:requirements :strips)\n"
                       "  (:predicates (p) (q))\n"
                       "  (:action a\n"
                       "    :parameters ()\n"
                       "    :precondition (and (p)\n"
                       "    :effect (q)))\n";
    auto e = readSExpr(text, "f.pddl");
    ASSERT_FALSE(e.has_value());
    EXPECT_EQ(e.error().message,
              "unexpected end of file at 8:1: missing ')' for the list '(and' opened at 6:19 (it "
              "goes on at 7:5 with ':effect', indented no deeper than the line that opened it)");
    expectAt(e.error(), 6, 19);
    // Lists that span lines in the usual styles are not suspected: a flat file without
    // indentation, and children indented under their opening line.
    const char* flat = "(define (domain d)\n(:predicates (p))\n(:action a\n:parameters ()\n"
                       ":precondition (and\n  (p))\n:effect (p))\n";
    auto f = readSExpr(flat, "f.pddl");
    ASSERT_FALSE(f.has_value());
    EXPECT_NE(f.error().message.find("'(define' opened at 1:1"), std::string::npos)
        << f.error().message;
}

TEST(PddlLexer, DeepNestingIsRejectedNotOverflowed) {
    std::string deep(100000, '(');
    auto e = readSExpr(deep, "f");
    ASSERT_FALSE(e.has_value());
    EXPECT_NE(e.error().message.find("nested too deeply"), std::string::npos);
}

TEST(PddlParser, ParsesTheMiniDomain) {
    const Domain d = mini();
    EXPECT_EQ(d.name, "mini");
    ASSERT_EQ(d.types.size(), 2u);
    EXPECT_EQ(d.constants.at(0).types, std::vector<std::string>{"table"});
    ASSERT_EQ(d.actions.size(), 1u);
    EXPECT_EQ(d.actions[0].params.size(), 2u);
    EXPECT_EQ(d.actions[0].precondition.kind, Condition::Kind::And);
    EXPECT_EQ(d.actions[0].pos.line, 6);
}

TEST(PddlParser, ParsesEveryTestFile) {
    for (const char* name : {"hanoi-domain.pddl", "trucks-domain.pddl", "tiago-domain.pddl",
                             "forall-domain.pddl", "exists-domain.pddl", "imply-domain.pddl",
                             "when-domain.pddl", "or-domain.pddl", "equality-domain.pddl",
                             "negative-domain.pddl", "costs-domain.pddl", "either-domain.pddl"}) {
        auto d = parseDomain(readData(name), name);
        EXPECT_TRUE(d.has_value()) << name << ": " << (d ? "" : d.error().format());
    }
}

TEST(PddlParser, UndefinedPredicate) {
    auto e = domainError(withAction(R"(  (:action a :parameters (?b - block)
    :precondition (holding ?b) :effect (clear ?b)))"));
    EXPECT_EQ(e.message, "undefined predicate 'holding'");
    expectAt(e, 7, 20);
    EXPECT_EQ(e.format(), "d.pddl:7:20: error: undefined predicate 'holding' (in domain mini, "
                          "in action a, in precondition)");
}

TEST(PddlParser, UndefinedType) {
    auto e = domainError(withAction(R"(  (:action a :parameters (?b - blok)
    :effect (clear ?b)))"));
    EXPECT_EQ(e.message, "undefined type 'blok'");
    expectAt(e, 6, 32);
    EXPECT_EQ(e.context,
              (std::vector<std::string>{"in domain mini", "in action a", "in :parameters"}));
}

TEST(PddlParser, UndefinedConstantAndVariable) {
    auto e = domainError(withAction(R"(  (:action a :parameters (?b - block)
    :effect (on ?b t2)))"));
    EXPECT_EQ(e.message, "undefined object or constant 't2'");
    expectAt(e, 7, 20);
    auto v = domainError(withAction(R"(  (:action a :parameters (?b - block)
    :effect (on ?b ?c)))"));
    EXPECT_EQ(v.message, "undefined variable '?c'");
}

TEST(PddlParser, WrongArity) {
    auto e = domainError(withAction(R"(  (:action a :parameters (?b - block)
    :precondition (on ?b) :effect (clear ?b)))"));
    EXPECT_EQ(e.message, "wrong arity: predicate 'on' takes 2 arguments, got 1");
    expectAt(e, 7, 19);
}

TEST(PddlParser, TypeMismatchForConstantsAndVariables) {
    // t1 is a table, but on's first argument is a block.
    auto e = domainError(withAction(R"(  (:action a :parameters (?b - block)
    :effect (on t1 ?b)))"));
    EXPECT_EQ(e.message, "type mismatch: 't1' is of type 'table', but argument 1 of 'on' must be "
                         "of type 'block'");
    expectAt(e, 7, 17);
    auto v = domainError(withAction(R"(  (:action a :parameters (?t - table)
    :effect (on ?t t1)))"));
    EXPECT_NE(v.message.find("type mismatch: '?t'"), std::string::npos) << v.message;
    // A wider variable is accepted: it may hold a block.
    auto ok = parseDomainAll(withAction(R"(  (:action a :parameters (?x - object)
    :effect (on ?x t1)))"),
                             "d.pddl");
    EXPECT_TRUE(ok.ok()) << formatAll(ok.diagnostics);
}

TEST(PddlParser, DuplicateDefinitions) {
    auto e = domainError(R"((define (domain d)
  (:predicates (p) (q) (p ?x)))
)");
    EXPECT_EQ(e.message, "duplicate predicate 'p' (first declared at 2:16)");
    expectAt(e, 2, 24);
    auto a = domainError(R"((define (domain d)
  (:predicates (p))
  (:action go :parameters () :effect (p))
  (:action go :parameters () :effect (p)))
)");
    EXPECT_EQ(a.message, "duplicate action 'go' (first defined at 3:3)");
    // A type declared twice is accepted with a warning (FF and Fast Downward accept it).
    auto t = parseDomainAll("(define (domain d) (:types a b a))", "d.pddl");
    ASSERT_TRUE(t.ok()) << formatAll(t.diagnostics);
    ASSERT_EQ(t.value->types.size(), 2u);
    ASSERT_EQ(t.value->warnings.size(), 1u);
    EXPECT_EQ(t.value->warnings[0].message,
              "duplicate type 'a' (first declared at 1:28), the repetition is ignored");
    ASSERT_TRUE(t.value->warnings[0].location.has_value());
    EXPECT_EQ(t.value->warnings[0].location->column, 32);
    // Declared again under another parent: multiple inheritance, no warning.
    auto m = parseDomainAll("(define (domain d) (:types a b - object a - b))", "d.pddl");
    ASSERT_TRUE(m.ok()) << formatAll(m.diagnostics);
    EXPECT_TRUE(m.value->warnings.empty());
    auto c = domainError("(define (domain d) (:constants k k))");
    EXPECT_EQ(c.message, "duplicate constant 'k' (first declared at 1:32)");
    // A repeated variable in a declaration only counts arguments: a warning (test_compat).
    auto p = parseDomainAll("(define (domain d) (:predicates (p ?x ?x)))", "d.pddl");
    ASSERT_TRUE(p.ok()) << formatAll(p.diagnostics);
    ASSERT_EQ(p.value->warnings.size(), 1u);
    EXPECT_EQ(p.value->warnings[0].location->column, 39);
}

TEST(PddlParser, CyclicTypes) {
    auto e = parseDomainAll("(define (domain d) (:types a - b b - a))", "d.pddl");
    ASSERT_FALSE(e.diagnostics.empty());
    EXPECT_NE(e.diagnostics[0].message.find("inherits from itself"), std::string::npos);
}

TEST(PddlParser, UnsupportedRequirementsAndConstructsAreNamed) {
    auto r = domainError("(define (domain d)\n  (:requirements :strips :durative-actions))");
    EXPECT_EQ(r.message, "requirement ':durative-actions' is not supported");
    expectAt(r, 2, 26);
    auto u = domainError("(define (domain d) (:requirements :magic))");
    EXPECT_EQ(u.message, "unknown requirement ':magic'");
    auto da = domainError("(define (domain d) (:durative-action a))");
    EXPECT_EQ(da.message, "durative actions (:durative-actions) are not supported");
    auto nf = domainError(R"((define (domain d) (:predicates (p)) (:functions (fuel) - number)
  (:action a :parameters () :precondition (> (fuel) 1) :effect (p))))");
    EXPECT_EQ(nf.message, "numeric comparison '>' (:numeric-fluents) is not supported");
    expectAt(nf, 2, 43);
    auto ne = domainError(R"((define (domain d) (:predicates (p)) (:functions (fuel) - number)
  (:action a :parameters () :effect (decrease (fuel) 1))))");
    EXPECT_EQ(ne.message, "numeric effect 'decrease' (:numeric-fluents) is not supported");
    auto inc = domainError(R"((define (domain d) (:predicates (p)) (:functions (fuel) - number)
  (:action a :parameters () :effect (increase (fuel) 1))))");
    EXPECT_NE(inc.message.find("only '(increase (total-cost) VALUE)' is supported"),
              std::string::npos);
    auto pref = domainError(R"((define (domain d) (:predicates (p))
  (:action a :parameters () :precondition (preference x (p)) :effect (p))))");
    EXPECT_EQ(pref.message, "preferences (:preferences) are not supported");
}

TEST(PddlParser, ProblemErrors) {
    auto m = problemError("(define (problem p) (:domain other) (:goal (and)))");
    EXPECT_EQ(m.message, "problem is for domain 'other', but the domain file defines 'mini'");
    expectAt(m, 1, 30);
    EXPECT_EQ(m.context, std::vector<std::string>{"in problem p"});

    auto o = problemError("(define (problem p) (:domain mini) (:objects b1 - block)\n"
                          "  (:init (on b1 b2)) (:goal (and)))");
    EXPECT_EQ(o.message, "undefined object or constant 'b2'");
    expectAt(o, 2, 17);
    EXPECT_EQ(o.context, (std::vector<std::string>{"in problem p", "in :init"}));

    auto t = problemError("(define (problem p) (:domain mini) (:objects b1 - block)\n"
                          "  (:init) (:goal (on t1 b1)))");
    EXPECT_NE(t.message.find("type mismatch: 't1'"), std::string::npos);

    auto d =
        problemError("(define (problem p) (:domain mini) (:objects b1 b1 - block) (:goal (and)))");
    EXPECT_EQ(d.message, "duplicate object 'b1' (first declared at 1:46)");
    // With the constant's type it is accepted with a warning (test_compat); not with another.
    auto c =
        problemError("(define (problem p) (:domain mini) (:objects t1 - block) (:goal (and)))");
    EXPECT_EQ(c.message, "duplicate object 't1' (a constant of the domain of type 'table')");

    auto til = problemError("(define (problem p) (:domain mini) (:objects b1 - block)\n"
                            "  (:init (at 10 (clear b1))) (:goal (and)))");
    EXPECT_EQ(til.message, "timed initial literals (:timed-initial-literals) are not supported");
    auto metric = problemError(
        "(define (problem p) (:domain mini) (:goal (and)) (:metric maximize (total-cost)))");
    EXPECT_NE(metric.message.find("only '(:metric minimize (total-cost))' is supported"),
              std::string::npos);
    auto goal = problemError("(define (problem p) (:domain mini) (:init))");
    EXPECT_EQ(goal.message, "missing '(:goal ...)'");
    auto ty =
        problemError("(define (problem p) (:domain mini) (:objects x - ghost) (:goal (and)))");
    EXPECT_EQ(ty.message, "undefined type 'ghost'");
}

TEST(PddlParser, CollectsAllErrorsAndSummarises) {
    const std::string text = withAction(R"(  (:action a :parameters (?b - block)
    :precondition (and (holding ?b) (on ?b) (clear ?zz))
    :effect (clear t9)))");
    auto all = parseDomainAll(text, "d.pddl");
    ASSERT_EQ(all.diagnostics.size(), 4u) << formatAll(all.diagnostics);
    EXPECT_EQ(all.diagnostics[0].message, "undefined predicate 'holding'");
    EXPECT_EQ(all.diagnostics[1].message, "wrong arity: predicate 'on' takes 2 arguments, got 1");
    EXPECT_EQ(all.diagnostics[2].message, "undefined variable '?zz'");
    EXPECT_EQ(all.diagnostics[3].message, "undefined object or constant 't9'");
    EXPECT_EQ(all.diagnostics[3].context.back(), "in effect");
    auto first = parseDomain(text, "d.pddl");
    ASSERT_FALSE(first.has_value());
    EXPECT_EQ(first.error().message, "undefined predicate 'holding' (and 3 more errors)");
}

TEST(PddlParser, ProblemFileGivenAsDomainIsExplained) {
    auto e = domainError("(define (problem p) (:domain mini))");
    EXPECT_EQ(e.message, "expected a domain file, but this is a problem file");
}

TEST(PddlParser, ImplicitParentTypesAndEither) {
    auto d = parseDomain(R"((define (domain d) (:requirements :typing)
  (:types truck - vehicle car - (either vehicle toy))
  (:predicates (p ?x - (either truck car))))
)",
                         "d.pddl");
    ASSERT_TRUE(d.has_value()) << d.error().format();
    EXPECT_TRUE(isSubtype(*d, "car", "toy"));
    EXPECT_TRUE(isSubtype(*d, "truck", "vehicle"));
    EXPECT_FALSE(isSubtype(*d, "truck", "toy"));
    EXPECT_EQ(d->predicates[0].params[0].types, (std::vector<std::string>{"truck", "car"}));
}

TEST(PddlParser, CostsNeedDeclaredFunctionsAndIntegers) {
    auto e = domainError(R"((define (domain d) (:requirements :action-costs) (:predicates (p))
  (:functions (total-cost) - number)
  (:action a :parameters () :effect (and (p) (increase (total-cost) 1.5)))))");
    EXPECT_EQ(e.message, "action costs must be non-negative integers, got '1.5'");
    auto w = domainError(R"((define (domain d) (:requirements :action-costs) (:predicates (p))
  (:functions (total-cost) - number)
  (:action a :parameters () :effect (forall (?x) (increase (total-cost) 1)))))");
    EXPECT_NE(w.message.find("inside 'when' or 'forall' is not supported"), std::string::npos);
}

} // namespace
} // namespace ts::pddl
