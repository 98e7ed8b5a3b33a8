// SPDX-License-Identifier: Apache-2.0
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include "ground_search.h"
#include "library_problem.h"
#include "pddl/grounder.h"
#include "pddl/plan_io.h"
#include "pddl/search.h"
#include "pddl/validator.h"
#include "test_support.h"

namespace ts::pddl {
namespace {

using testing::load;
using testing::uniformCost;

struct Case {
    std::string domain;
    std::string problem;
    std::int64_t optimalCost;
};

const std::vector<Case> kCases = {
    {"hanoi-domain.pddl", "hanoi-3.pddl", 7},
    {"forall-domain.pddl", "forall-problem.pddl", 3},
    {"exists-domain.pddl", "exists-problem.pddl", 2},
    {"imply-domain.pddl", "imply-problem.pddl", 3},
    {"when-domain.pddl", "when-problem.pddl", 6},
    {"or-domain.pddl", "or-problem.pddl", 3},
    {"equality-domain.pddl", "equality-problem.pddl", 2},
    {"negative-domain.pddl", "negative-problem.pddl", 3},
    {"costs-domain.pddl", "costs-problem.pddl", 7},
    {"either-domain.pddl", "either-problem.pddl", 2},
    {"tiago-domain.pddl", "tiago-one-cube.pddl", 4},
    {"tiago-domain.pddl", "tiago-blocked.pddl", 5},
};

TEST(PddlGrounder, OptimalCostOfEveryConstructAndValidatedPlan) {
    for (const auto& c : kCases) {
        SCOPED_TRACE(c.problem);
        auto l = load(c.domain, c.problem);
        auto task = ground(l.domain, l.problem);
        ASSERT_TRUE(task.has_value()) << task.error().format();
        EXPECT_EQ(task->stats.actions, task->actions.size());
        EXPECT_EQ(task->stats.facts, task->facts.size());
        auto r = uniformCost(*task);
        ASSERT_TRUE(r.solved);
        EXPECT_EQ(r.cost, c.optimalCost);
        // The lifted validator agrees with the ground task on every plan it yields.
        auto report = validatePlan(l.domain, l.problem, testing::toSteps(*task, r.plan));
        EXPECT_TRUE(report.valid) << report.summary();
        EXPECT_EQ(report.cost, c.optimalCost);
    }
}

TEST(PddlGrounder, ReachableStatesMatchLiftedSimulation) {
    // Exhaustive: the ground task must have exactly the lifted state space.
    for (const auto& c : kCases) {
        if (c.domain == "tiago-domain.pddl" && c.problem == "tiago-blocked.pddl") continue;
        SCOPED_TRACE(c.problem);
        auto l = load(c.domain, c.problem);
        auto task = ground(l.domain, l.problem);
        ASSERT_TRUE(task.has_value()) << task.error().format();
        const auto ground = uniformCost(*task, true).states;
        const auto lifted = countReachableStates(l.domain, l.problem, 100000);
        EXPECT_EQ(ground, lifted);
    }
}

TEST(PddlGrounder, StaticPredicatesArePrunedAndNegationsCompiled) {
    auto l = load("hanoi-domain.pddl", "hanoi-3.pddl");
    auto task = ground(l.domain, l.problem);
    ASSERT_TRUE(task.has_value());
    for (const auto& f : task->facts)
        EXPECT_EQ(f.find("smaller"), std::string::npos) << f;
    // Discs can only go onto larger discs or pegs: 3 discs x legal targets x sources.
    EXPECT_TRUE(task->unitCost);
    for (const auto& a : task->actions)
        EXPECT_TRUE(a.clauses.empty());

    auto n = load("negative-domain.pddl", "negative-problem.pddl");
    auto neg = ground(n.domain, n.problem);
    ASSERT_TRUE(neg.has_value());
    EXPECT_NE(std::find(neg->facts.begin(), neg->facts.end(), "(not (wet))"), neg->facts.end());
    EXPECT_NE(std::find(neg->facts.begin(), neg->facts.end(), "(not (painted a))"),
              neg->facts.end());
    // The complement is true initially and maintained: dry adds (not (wet)).
    for (const auto& a : neg->actions) {
        if (a.name != "(dry)") continue;
        const auto notWet = FactId(std::find(neg->facts.begin(), neg->facts.end(), "(not (wet))") -
                                   neg->facts.begin());
        EXPECT_NE(std::find(a.add.begin(), a.add.end(), notWet), a.add.end());
    }
}

TEST(PddlGrounder, EqualityPrunesSelfLoops) {
    auto l = load("equality-domain.pddl", "equality-problem.pddl");
    auto task = ground(l.domain, l.problem);
    ASSERT_TRUE(task.has_value());
    EXPECT_EQ(task->actions.size(), 6u);
}

TEST(PddlGrounder, ActionCostsFromFunctionTables) {
    auto l = load("costs-domain.pddl", "costs-problem.pddl");
    auto task = ground(l.domain, l.problem);
    ASSERT_TRUE(task.has_value());
    EXPECT_FALSE(task->unitCost);
    for (const auto& a : task->actions) {
        if (a.name == "(drive a b)") {
            EXPECT_EQ(a.cost, 10);
        } else if (a.name == "(drive a c)") {
            EXPECT_EQ(a.cost, 3);
        } else if (a.name.rfind("(fly", 0) == 0) {
            EXPECT_EQ(a.cost, 20);
        }
    }
}

TEST(PddlGrounder, UnreachableGoalIsUnsolvable) {
    auto d = parseDomain(testing::readData("exists-domain.pddl"), "d");
    ASSERT_TRUE(d.has_value());
    auto p = parseProblem("(define (problem x) (:domain keys) (:objects k1 - key d1 - door)"
                          " (:init (lying k1)) (:goal (open d1)))",
                          "p", *d);
    ASSERT_TRUE(p.has_value());
    auto task = ground(*d, *p);
    ASSERT_FALSE(task.has_value());
    EXPECT_EQ(task.error().code, core::ErrorCode::Unsolvable);
}

TEST(PddlGrounder, MissingCostValueIsBadInput) {
    auto d = parseDomain(testing::readData("costs-domain.pddl"), "d");
    ASSERT_TRUE(d.has_value());
    auto p =
        parseProblem("(define (problem x) (:domain roads) (:objects a b - city)"
                     " (:init (at a) (road a b)) (:goal (at b)) (:metric minimize (total-cost)))",
                     "p", *d);
    ASSERT_TRUE(p.has_value());
    auto task = ground(*d, *p);
    ASSERT_FALSE(task.has_value());
    EXPECT_EQ(task.error().code, core::ErrorCode::BadInput);
    EXPECT_NE(task.error().message.find("(distance a b)"), std::string::npos)
        << task.error().message;
}

TEST(PddlGrounder, ConditionalEffectsKeepComplementsConsistent) {
    // In every reachable state of the counter, p and (not p) are never both true or false.
    auto l = load("when-domain.pddl", "when-problem.pddl");
    auto task = ground(l.domain, l.problem);
    ASSERT_TRUE(task.has_value());
    std::vector<std::pair<FactId, FactId>> pairs;
    for (std::size_t i = 0; i < task->facts.size(); ++i)
        for (std::size_t j = 0; j < task->facts.size(); ++j)
            if (task->facts[j] == "(not " + task->facts[i] + ")")
                pairs.emplace_back(FactId(i), FactId(j));
    ASSERT_FALSE(pairs.empty());
    testing::State s = testing::initialState(*task);
    for (int step = 0; step < 20; ++step) {
        for (auto [p, np] : pairs)
            EXPECT_NE(s[std::size_t(p)], s[std::size_t(np)]) << step;
        for (const auto& a : task->actions)
            if (a.name == "(increment)") s = testing::apply(a, s);
    }
}

TEST(PddlGrounder, ThesisPickHasNoForallWhenNothingBlocks) {
    auto l = load("tiago-domain.pddl", "tiago-one-cube.pddl");
    auto task = ground(l.domain, l.problem);
    ASSERT_TRUE(task.has_value());
    for (const auto& a : task->actions)
        EXPECT_TRUE(a.clauses.empty()) << a.name;
}

TEST(PddlGrounder, LearnedBlockFactsBecomeClausesNotSplitActions) {
    auto d = parseDomain(testing::readData("tiago-domain.pddl"), "tiago");
    ASSERT_TRUE(d.has_value());
    auto free = parseProblem(testing::libraryProblem(12, 6, false), "free", *d);
    auto hampered = parseProblem(testing::libraryProblem(12, 6, true), "hampered", *d);
    ASSERT_TRUE(free && hampered) << (free ? hampered.error().format() : free.error().format());
    auto a = ground(*d, *free);
    auto b = ground(*d, *hampered);
    ASSERT_TRUE(a && b);
    // The same instantiations; the blocked picks carry one clause per learned fact.
    EXPECT_EQ(a->actions.size(), b->actions.size());
    std::size_t withClauses = 0;
    for (const auto& act : b->actions) {
        if (act.clauses.empty()) continue;
        ++withClauses;
        for (const auto& c : act.clauses)
            EXPECT_EQ(c.size(), 2u) << act.name;
    }
    EXPECT_GT(withClauses, 0u);
    std::size_t picks = 0;
    for (const auto& act : a->actions)
        picks += act.name.rfind("(pick", 0) == 0;
    // Relaxed reachability: each cube from its shelf or the table (2 references), at its
    // own pose or any of the 12 table places (13), with the arm at any of 25 poses.
    EXPECT_EQ(picks, 12u * 2u * 13u * 25u);
}

TEST(PddlGrounder, ThesisBenchmarkDomainsGround) {
    const std::string dir = testing::benchmarksDir() + "/tiago-thesis";
    if (!std::filesystem::exists(dir)) GTEST_SKIP() << dir << " not present";
    for (const char* domainFile : {"domain.pddl", "domain-thesis-literal.pddl"}) {
        auto d = parseDomainFile(dir + "/" + domainFile);
        ASSERT_TRUE(d.has_value()) << d.error().format();
        if (std::string(domainFile) == "domain.pddl") {
            auto p = parseProblemFile(dir + "/library-n11-k11.pddl", *d);
            ASSERT_TRUE(p.has_value()) << p.error().format();
            auto t = ground(*d, *p);
            ASSERT_TRUE(t.has_value()) << t.error().format();
            EXPECT_GT(t->actions.size(), 0u);
        }
    }
}

TEST(PddlGrounder, DeadlineStopsGrounding) {
    auto d = parseDomain(testing::readData("tiago-domain.pddl"), "tiago");
    ASSERT_TRUE(d.has_value());
    auto p = parseProblem(testing::libraryProblem(10, 4, true), "p", *d);
    ASSERT_TRUE(p.has_value());
    core::CancelSource cancel;
    cancel.cancel();
    auto t = ground(*d, *p, core::Deadline(0, cancel.token()));
    ASSERT_FALSE(t.has_value());
    EXPECT_EQ(t.error().code, core::ErrorCode::Cancelled);
}

// One action with eight parameters and no precondition: objects^8 instantiations (issue 19
// item 9: it grew to 2.7 GB in 45 s, past --memory and past a cancel).
std::pair<Domain, Problem> crossProduct(int objects) {
    auto d = parseDomain(R"((define (domain cross) (:predicates (done ?x))
  (:action big :parameters (?a ?b ?c ?d ?e ?f ?g ?h) :effect (done ?a))))",
                         "cross.pddl");
    EXPECT_TRUE(d.has_value());
    std::string text = "(define (problem p) (:domain cross) (:objects";
    for (int i = 0; i < objects; ++i)
        text += " o" + std::to_string(i);
    text += ") (:init) (:goal (done o0)))";
    auto p = parseProblem(text, "p.pddl", *d);
    EXPECT_TRUE(p.has_value());
    return {d ? *d : Domain{}, p ? *p : Problem{}};
}

TEST(PddlGrounder, MemoryLimitCoversGrounding) {
    auto [d, p] = crossProduct(12);
    GroundOptions o;
    o.memoryLimitMB = 16;
    auto t = ground(d, p, core::Deadline(300.0), o); // the deadline is a hang guard only
    ASSERT_FALSE(t.has_value());
    EXPECT_EQ(t.error().code, core::ErrorCode::Limit);
    EXPECT_NE(t.error().message.find("memory limit of 16 MB reached while grounding"),
              std::string::npos)
        << t.error().message;
}

TEST(PddlGrounder, CancelFromAnotherThreadStopsGrounding) {
    auto [d, p] = crossProduct(12);
    core::CancelSource cancel;
    std::thread canceller([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        cancel.cancel();
    });
    auto t = ground(d, p, core::Deadline(300.0, cancel.token()));
    canceller.join();
    ASSERT_FALSE(t.has_value());
    EXPECT_EQ(t.error().code, core::ErrorCode::Cancelled);
}

// ---- free parameters: compiled into deletes of every instance ---------------------------

std::vector<PlanStep> resolvedSteps(const GroundTask& t, const std::vector<ActionId>& plan) {
    std::vector<PlanStep> steps;
    for (const auto& name : planSteps(t, plan)) {
        auto step = parseStep(name);
        EXPECT_TRUE(step.has_value()) << name;
        if (step) steps.push_back(*step);
    }
    return steps;
}

GroundOptions compiled() {
    GroundOptions o;
    o.compileFreeParameters = true;
    return o;
}

TEST(PddlGrounder, FreeParametersCompileAndPlansStayValidAndOptimal) {
    auto d = parseDomain(testing::readData("tiago-domain.pddl"), "tiago");
    ASSERT_TRUE(d.has_value());
    std::vector<std::pair<std::string, Problem>> problems;
    for (const char* file : {"tiago-one-cube.pddl", "tiago-blocked.pddl"}) {
        auto p = parseProblemFile(testing::dataPath(file), *d);
        ASSERT_TRUE(p.has_value()) << p.error().format();
        problems.emplace_back(file, *p);
    }
    for (bool hampered : {false, true}) {
        auto p = parseProblem(testing::libraryProblem(3, 2, hampered), "library", *d);
        ASSERT_TRUE(p.has_value()) << p.error().format();
        problems.emplace_back(hampered ? "library-3-hampered" : "library-3", *p);
    }
    for (const auto& [label, problem] : problems) {
        SCOPED_TRACE(label);
        auto plain = ground(*d, problem);
        auto small = ground(*d, problem, core::Deadline{}, compiled());
        ASSERT_TRUE(plain && small);
        EXPECT_LT(small->actions.size(), plain->actions.size());
        std::size_t withFree = 0;
        for (const auto& a : small->actions) {
            if (a.freeParameters.empty()) continue;
            ++withFree;
            // The ?variable slot stays in the name; the choices are the arm pose facts.
            EXPECT_NE(a.name.find(" ?"), std::string::npos) << a.name;
            for (const auto& fp : a.freeParameters)
                for (const auto& [fact, object] : fp.choices)
                    EXPECT_EQ(small->facts[std::size_t(fact)], "(arm_at " + object + ")");
        }
        EXPECT_GT(withFree, 0u);
        // Same optimal cost, and the compiled plan is valid once its steps are resolved.
        auto a = uniformCost(*plain);
        auto b = uniformCost(*small);
        ASSERT_TRUE(a.solved && b.solved);
        EXPECT_EQ(a.cost, b.cost);
        auto report = validatePlan(*d, problem, resolvedSteps(*small, b.plan));
        EXPECT_TRUE(report.valid) << report.summary();
        // The FF-style search's resolved steps validate too.
        SearchOptions o;
        auto r = search(*small, o);
        ASSERT_EQ(r.status, SearchStatus::Solved);
        ASSERT_EQ(r.steps.size(), r.plan.size());
        std::vector<PlanStep> steps;
        for (const auto& name : r.steps)
            steps.push_back(*parseStep(name));
        EXPECT_TRUE(validatePlan(*d, problem, steps).valid);
        // Exactly the same reachable state space.
        EXPECT_EQ(uniformCost(*plain, true).states, uniformCost(*small, true).states);
    }
}

TEST(PddlGrounder, FreeParameterNeedsTheCountInvariant) {
    const char* domain = R"((define (domain walk)
  (:predicates (at ?x) (seen ?x))
  (:action go :parameters (?from ?to) :precondition (at ?from)
    :effect (and (not (at ?from)) (at ?to) (seen ?to)))
  (:action leave :parameters (?x) :precondition (at ?x) :effect (and (not (at ?x)) (seen ?x)))))";
    auto d = parseDomain(domain, "walk");
    ASSERT_TRUE(d.has_value()) << d.error().format();
    // `leave` deletes without adding: the number of (at ?x) facts changes, so ?from of `go`
    // is not determined by the state and stays a parameter.
    auto p = parseProblem("(define (problem w) (:domain walk) (:objects a b c)"
                          " (:init (at a) (at b)) (:goal (and (seen c) (seen a))))",
                          "p", *d);
    ASSERT_TRUE(p.has_value());
    auto t = ground(*d, *p, core::Deadline{}, compiled());
    ASSERT_TRUE(t.has_value());
    for (const auto& a : t->actions)
        EXPECT_TRUE(a.freeParameters.empty()) << a.name;

    // Without `leave`, one (at ?x) always holds: go is grounded per ?to only.
    const char* balanced = R"((define (domain walk)
  (:predicates (at ?x) (seen ?x))
  (:action go :parameters (?from ?to) :precondition (at ?from)
    :effect (and (not (at ?from)) (at ?to) (seen ?to)))))";
    auto d2 = parseDomain(balanced, "walk");
    ASSERT_TRUE(d2.has_value());
    auto p2 = parseProblem("(define (problem w) (:domain walk) (:objects a b c)"
                           " (:init (at a)) (:goal (and (seen c) (seen b) (at a))))",
                           "p", *d2);
    ASSERT_TRUE(p2.has_value());
    auto plain = ground(*d2, *p2);
    auto small = ground(*d2, *p2, core::Deadline{}, compiled());
    ASSERT_TRUE(plain && small);
    EXPECT_EQ(plain->actions.size(), 9u);
    EXPECT_EQ(small->actions.size(), 3u);
    auto r = uniformCost(*small);
    ASSERT_TRUE(r.solved);
    EXPECT_EQ(r.cost, uniformCost(*plain).cost);
    auto report = validatePlan(*d2, *p2, resolvedSteps(*small, r.plan));
    EXPECT_TRUE(report.valid) << report.summary();
    EXPECT_EQ(planSteps(*small, r.plan).front().rfind("(go a ", 0), 0u);

    // Two (at ...) facts initially: the invariant fails, nothing is compiled.
    auto p3 = parseProblem("(define (problem w) (:domain walk) (:objects a b c)"
                           " (:init (at a) (at b)) (:goal (seen c)))",
                           "p", *d2);
    ASSERT_TRUE(p3.has_value());
    auto t3 = ground(*d2, *p3, core::Deadline{}, compiled());
    ASSERT_TRUE(t3.has_value());
    EXPECT_EQ(t3->actions.size(), 9u);

    // ?from typed narrower than the values (at ?x) takes: the type would exclude the
    // instance that holds, so ?from stays a parameter.
    auto d4 = parseDomain(R"((define (domain typed) (:requirements :typing)
  (:types room hall)
  (:predicates (at ?x - object) (seen ?x - object))
  (:action go :parameters (?from - room ?to - object) :precondition (at ?from)
    :effect (and (not (at ?from)) (at ?to) (seen ?to)))))",
                          "typed");
    ASSERT_TRUE(d4.has_value()) << d4.error().format();
    auto p4 = parseProblem("(define (problem t) (:domain typed) (:objects r - room h - hall)"
                           " (:init (at h)) (:goal (seen r)))",
                           "p", *d4);
    ASSERT_TRUE(p4.has_value()) << p4.error().format();
    auto t4 = ground(*d4, *p4, core::Deadline{}, compiled());
    ASSERT_FALSE(t4.has_value()); // from the hall, nothing moves: unsolvable either way
    EXPECT_EQ(t4.error().code, core::ErrorCode::Unsolvable);
}

// ---- caldera-style disjunctions ----------------------------------------------------------

TEST(PddlGrounder, DisjunctionOfConjunctionsIsSplitNotExpandedIntoClauses) {
    // (or (and (a1) (b1)) ... (and (a24) (b24))) has 2^24 clauses; split, it is 24 actions.
    std::string domain = "(define (domain wide) (:requirements :adl)\n (:predicates";
    for (int i = 1; i <= 24; ++i)
        domain += " (a" + std::to_string(i) + ") (b" + std::to_string(i) + ")";
    domain += " (done))\n (:action finish :parameters ()\n  :precondition (or";
    for (int i = 1; i <= 24; ++i)
        domain += " (and (a" + std::to_string(i) + ") (b" + std::to_string(i) + "))";
    domain += ")\n  :effect (done))\n (:action make :parameters () :precondition (a7)\n"
              "  :effect (b7)))";
    auto d = parseDomain(domain, "wide");
    ASSERT_TRUE(d.has_value()) << d.error().format();
    auto p = parseProblem("(define (problem w) (:domain wide) (:init (a7) (b3)) (:goal (done)))",
                          "p", *d);
    ASSERT_TRUE(p.has_value()) << p.error().format();
    auto t = ground(*d, *p, core::Deadline(30.0));
    ASSERT_TRUE(t.has_value()) << t.error().format();
    // Relaxed reachability keeps only the copy whose disjunct can hold.
    std::size_t finishes = 0;
    for (const auto& a : t->actions)
        if (a.name == "(finish)") {
            ++finishes;
            EXPECT_TRUE(a.clauses.empty());
        }
    EXPECT_EQ(finishes, 1u);
    auto r = uniformCost(*t);
    ASSERT_TRUE(r.solved);
    EXPECT_EQ(r.cost, 2);
    auto report = validatePlan(*d, *p, testing::toSteps(*t, r.plan));
    EXPECT_TRUE(report.valid) << report.summary();
}

TEST(PddlGrounder, NumericCostFunctionsWithTotalCostInInit) {
    // elevators/citycar style: (= (f a b) N) facts in :init, (increase (total-cost) (f ?x ?y))
    // and an explicit (= (total-cost) 0).
    auto d = parseDomain(R"((define (domain lifts) (:requirements :typing :action-costs)
  (:types floor)
  (:predicates (at ?f - floor) (above ?a ?b - floor))
  (:functions (total-cost) - number (travel ?a ?b - floor) - number)
  (:action up :parameters (?a ?b - floor) :precondition (and (at ?a) (above ?b ?a))
    :effect (and (at ?b) (not (at ?a)) (increase (total-cost) (travel ?a ?b))))
  (:action down :parameters (?a ?b - floor) :precondition (and (at ?a) (above ?a ?b))
    :effect (and (at ?b) (not (at ?a)) (increase (total-cost) (travel ?a ?b))))))",
                         "lifts");
    ASSERT_TRUE(d.has_value()) << d.error().format();
    auto p = parseProblem(R"((define (problem l) (:domain lifts) (:objects f0 f1 f2 - floor)
  (:init (at f0) (above f1 f0) (above f2 f0) (above f2 f1) (= (total-cost) 0)
    (= (travel f0 f1) 2) (= (travel f1 f2) 2) (= (travel f0 f2) 7) (= (travel f1 f0) 1)
    (= (travel f2 f1) 1) (= (travel f2 f0) 3))
  (:goal (at f2)) (:metric minimize (total-cost))))",
                          "l", *d);
    ASSERT_TRUE(p.has_value()) << p.error().format();
    auto t = ground(*d, *p);
    ASSERT_TRUE(t.has_value()) << t.error().format();
    EXPECT_FALSE(t->unitCost);
    for (const auto& a : t->actions)
        if (a.name == "(up f0 f2)") {
            EXPECT_EQ(a.cost, 7);
        }
    auto r = uniformCost(*t);
    ASSERT_TRUE(r.solved);
    EXPECT_EQ(r.cost, 4); // f0 -> f1 -> f2 beats the direct 7
    auto report = validatePlan(*d, *p, testing::toSteps(*t, r.plan));
    EXPECT_TRUE(report.valid) << report.summary();
    EXPECT_EQ(report.cost, 4);
    for (PlannerKind planner : {PlannerKind::FF, PlannerKind::AStar}) {
        SearchOptions o;
        o.planner = planner;
        auto s = search(*t, o);
        ASSERT_EQ(s.status, SearchStatus::Solved);
        if (planner == PlannerKind::AStar) {
            EXPECT_EQ(s.cost, 4);
        }
    }
}

} // namespace
} // namespace ts::pddl
