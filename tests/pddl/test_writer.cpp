// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "pddl/writer.h"
#include "test_support.h"

namespace ts::pddl {
namespace {

using testing::readData;

const std::vector<std::pair<std::string, std::vector<std::string>>> kFiles = {
    {"hanoi-domain.pddl", {"hanoi-3.pddl"}},
    {"trucks-domain.pddl", {"trucks-1.pddl"}},
    {"tiago-domain.pddl", {"tiago-one-cube.pddl", "tiago-blocked.pddl"}},
    {"forall-domain.pddl", {"forall-problem.pddl"}},
    {"exists-domain.pddl", {"exists-problem.pddl"}},
    {"imply-domain.pddl", {"imply-problem.pddl"}},
    {"when-domain.pddl", {"when-problem.pddl"}},
    {"or-domain.pddl", {"or-problem.pddl"}},
    {"equality-domain.pddl", {"equality-problem.pddl"}},
    {"negative-domain.pddl", {"negative-problem.pddl"}},
    {"costs-domain.pddl", {"costs-problem.pddl"}},
    {"either-domain.pddl", {"either-problem.pddl"}},
};

TEST(PddlWriter, RoundTripsEveryTestFile) {
    for (const auto& [domainFile, problems] : kFiles) {
        SCOPED_TRACE(domainFile);
        auto d = parseDomain(readData(domainFile), domainFile);
        ASSERT_TRUE(d.has_value()) << d.error().format();
        const std::string printed = writeDomain(*d);
        auto again = parseDomain(printed, "printed");
        ASSERT_TRUE(again.has_value()) << again.error().format() << "\n" << printed;
        EXPECT_TRUE(*again == *d) << printed;
        EXPECT_EQ(writeDomain(*again), printed); // printing is a fixed point
        for (const auto& problemFile : problems) {
            SCOPED_TRACE(problemFile);
            auto p = parseProblem(readData(problemFile), problemFile, *d);
            ASSERT_TRUE(p.has_value()) << p.error().format();
            const std::string pp = writeProblem(*p);
            auto p2 = parseProblem(pp, "printed", *again);
            ASSERT_TRUE(p2.has_value()) << p2.error().format() << "\n" << pp;
            EXPECT_TRUE(*p2 == *p) << pp;
        }
    }
}

TEST(PddlWriter, EqualityIgnoresPositionsButNotContent) {
    auto a = parseDomain(readData("hanoi-domain.pddl"), "a");
    auto b = parseDomain("(define (domain hanoi) (:requirements :strips)\n\n"
                         "(:predicates (clear ?x) (on ?x ?y) (smaller ?x ?y))"
                         "(:action move :parameters (?disc ?from ?to)"
                         ":precondition (and (smaller ?to ?disc) (on ?disc ?from) (clear ?disc)"
                         " (clear ?to)) :effect (and (clear ?from) (on ?disc ?to) "
                         "(not (on ?disc ?from)) (not (clear ?to)))))",
                         "b");
    ASSERT_TRUE(a && b);
    EXPECT_TRUE(*a == *b);
    b->actions[0].effect.children.pop_back();
    EXPECT_FALSE(*a == *b);
}

TEST(PddlWriter, PrintsTypedListsAndCosts) {
    auto d = parseDomain(readData("costs-domain.pddl"), "costs");
    ASSERT_TRUE(d.has_value());
    const std::string s = writeDomain(*d);
    EXPECT_NE(
        s.find("(:functions\n    (total-cost) - number\n    (distance ?a ?b - city) - number)"),
        std::string::npos)
        << s;
    EXPECT_NE(s.find("(increase (total-cost) (distance ?a ?b))"), std::string::npos) << s;
    auto e = parseDomain(readData("either-domain.pddl"), "either");
    ASSERT_TRUE(e.has_value());
    EXPECT_NE(writeDomain(*e).find("?v - (either car bike)"), std::string::npos);
}

} // namespace
} // namespace ts::pddl
