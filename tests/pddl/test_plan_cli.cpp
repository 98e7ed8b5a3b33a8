// SPDX-License-Identifier: Apache-2.0
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/text_file.h"

namespace {

struct Run {
    int code = -1;
    std::string out; ///< stdout and stderr
};

std::string data(const std::string& name) {
    return std::string(TS_SOURCE_DIR) + "/tests/pddl/data/" + name;
}

Run tamp(const std::string& args) {
    Run r;
    const std::string cmd = std::string(TS_TAMP_EXE) + " " + args + " 2>&1";
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) return r;
    std::array<char, 4096> buf{};
    while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe))
        r.out.append(buf.data(), n);
    const int status = pclose(pipe);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

TEST(TampPlanCli, SolvesHanoiOptimallyInIpcFormat) {
    auto r = tamp("plan " + data("hanoi-domain.pddl") + " " + data("hanoi-3.pddl") +
                  " --planner astar --heuristic lmcut");
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("(move d1 "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("; cost = 7 (unit cost)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("; validated: plan valid, cost 7 (unit cost)"), std::string::npos);
}

TEST(TampPlanCli, WritesThePlanFileAndItValidates) {
    const auto dir = std::filesystem::temp_directory_path() / "tamp-plan-cli-test";
    std::filesystem::create_directories(dir);
    const std::string plan = (dir / "trucks.plan").string();
    auto r = tamp("plan " + data("trucks-domain.pddl") + " " + data("trucks-1.pddl") +
                  " --planner ff --out " + plan);
    ASSERT_EQ(r.code, 0) << r.out;
    auto v =
        tamp("validate " + data("trucks-domain.pddl") + " " + data("trucks-1.pddl") + " " + plan);
    EXPECT_EQ(v.code, 0) << v.out;
    EXPECT_NE(v.out.find("plan valid"), std::string::npos);
    std::filesystem::remove_all(dir);
}

TEST(TampPlanCli, JsonOutputHasCostAndGroundingCounts) {
    auto r = tamp("plan " + data("costs-domain.pddl") + " " + data("costs-problem.pddl") +
                  " --planner auto --optimal --json");
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("\"cost\": 7"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"unit_cost\": false"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"grounding\": {\"actions\": "), std::string::npos) << r.out;
}

TEST(TampPlanCli, ParseErrorsAreBadInputWithPosition) {
    const auto dir = std::filesystem::temp_directory_path() / "tamp-plan-cli-bad";
    std::filesystem::create_directories(dir);
    const std::string bad = (dir / "bad-domain.pddl").string();
    ASSERT_TRUE(ts::core::writeFileAtomic(
        bad, "(define (domain hanoi)\n  (:predicates (clear ?x))\n"
             "  (:action a :parameters (?x) :precondition (on ?x) :effect (clear ?x)))\n"));
    auto r = tamp("plan " + bad + " " + data("hanoi-3.pddl"));
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_NE(r.out.find(bad + ":3:46: error: undefined predicate 'on'"), std::string::npos)
        << r.out;
    std::filesystem::remove_all(dir);
}

TEST(TampPlanCli, UnreachableGoalIsExitTwo) {
    const auto dir = std::filesystem::temp_directory_path() / "tamp-plan-cli-unsolvable";
    std::filesystem::create_directories(dir);
    const std::string p = (dir / "p.pddl").string();
    ASSERT_TRUE(ts::core::writeFileAtomic(
        p, "(define (problem x) (:domain keys) (:objects k1 - key d1 - door)"
           " (:init (lying k1)) (:goal (open d1)))"));
    auto r = tamp("plan " + data("exists-domain.pddl") + " " + p);
    EXPECT_EQ(r.code, 2) << r.out;
    std::filesystem::remove_all(dir);
}

TEST(TampPlanCli, InvalidPlanNamesTheStep) {
    const auto dir = std::filesystem::temp_directory_path() / "tamp-plan-cli-invalid";
    std::filesystem::create_directories(dir);
    const std::string plan = (dir / "bad.plan").string();
    ASSERT_TRUE(
        ts::core::writeFileAtomic(plan, "; two steps\n(move d1 d2 peg3)\n(move d2 d3 peg3)\n"));
    auto r =
        tamp("validate " + data("hanoi-domain.pddl") + " " + data("hanoi-3.pddl") + " " + plan);
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_NE(r.out.find(plan + ":3: error: step 2 (move d2 d3 peg3): unsatisfied precondition: "
                                "(clear peg3) is false"),
              std::string::npos)
        << r.out;
    auto usage =
        tamp("plan " + data("hanoi-domain.pddl") + " " + data("hanoi-3.pddl") + " --planner magic");
    EXPECT_EQ(usage.code, 1) << usage.out;
    std::filesystem::remove_all(dir);
}

} // namespace
