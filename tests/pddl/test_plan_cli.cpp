// SPDX-License-Identifier: Apache-2.0
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/json.h"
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

/// The one line of stdout that is the JSON object (stderr is mixed into `out`).
std::string jsonLine(const std::string& out) {
    for (std::size_t at = 0; at < out.size();) {
        const std::size_t end = std::min(out.find('\n', at), out.size());
        if (out[at] == '{') return out.substr(at, end - at);
        at = end + 1;
    }
    return {};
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
    auto j = ts::core::parseJson(jsonLine(r.out));
    ASSERT_TRUE(j) << j.error().format() << "\n" << r.out;
    EXPECT_EQ(j->value("status", ""), "solved") << r.out;
    EXPECT_EQ(j->value("cost", -1), 7) << r.out;
    EXPECT_EQ(j->value("unit_cost", true), false) << r.out;
    EXPECT_EQ(j->value("proved_optimal", false), true) << r.out;
    ASSERT_TRUE(j->contains("plan") && (*j)["plan"].is_array()) << r.out;
    EXPECT_EQ((*j)["plan"].size(), j->value("plan_length", 0u)) << r.out;
    ASSERT_TRUE(j->contains("grounding")) << r.out;
    EXPECT_TRUE((*j)["grounding"]["actions"].is_number_unsigned()) << r.out;
    EXPECT_TRUE((*j)["search"]["expanded"].is_number_unsigned()) << r.out;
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
    // --json: one object that parses and names the failed step and its line.
    r = tamp("validate " + data("hanoi-domain.pddl") + " " + data("hanoi-3.pddl") + " " + plan +
             " --json");
    EXPECT_EQ(r.code, 1) << r.out;
    auto j = ts::core::parseJson(jsonLine(r.out));
    ASSERT_TRUE(j) << j.error().format() << "\n" << r.out;
    EXPECT_EQ(j->value("valid", true), false);
    EXPECT_EQ(j->value("steps", 0), 2);
    EXPECT_EQ(j->value("failed_step", 0), 2);
    EXPECT_EQ(j->value("line", 0), 3);
    EXPECT_EQ(j->value("failed_action", ""), "(move d2 d3 peg3)");
    auto usage =
        tamp("plan " + data("hanoi-domain.pddl") + " " + data("hanoi-3.pddl") + " --planner magic");
    EXPECT_EQ(usage.code, 1) << usage.out;
    std::filesystem::remove_all(dir);
}

// --anytime on the roads problem: FF's first plan takes a direct road or flies (cost 10 or
// 20); the loop finds the cost-7 detour. Every plan goes to roads.plan.K and validates, costs
// fall, and roads.plan holds the last (best) one.
TEST(TampPlanCli, AnytimeWritesNumberedImprovingPlansAndTheBest) {
    const auto dir = std::filesystem::temp_directory_path() / "tamp-plan-cli-anytime";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string out = (dir / "roads.plan").string();
    const std::string files = data("costs-domain.pddl") + " " + data("costs-problem.pddl");
    auto r = tamp("plan " + files + " --anytime --out " + out);
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("; plan 1: cost "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("; plan 1 written to " + out + ".1"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("(no cheaper plan exists)"), std::string::npos) << r.out;
    long long last = -1;
    int k = 1;
    for (; std::filesystem::exists(out + "." + std::to_string(k)); ++k) {
        const std::string plan = out + "." + std::to_string(k);
        auto v = tamp("validate " + files + " " + plan);
        ASSERT_EQ(v.code, 0) << plan << ": " << v.out;
        const auto at = v.out.find("cost ");
        ASSERT_NE(at, std::string::npos) << v.out;
        const long long cost = std::stoll(v.out.substr(at + 5));
        if (last >= 0) {
            EXPECT_LT(cost, last) << plan;
        }
        last = cost;
    }
    EXPECT_GE(k - 1, 2) << "the first plan is not optimal, so at least one improvement";
    EXPECT_EQ(last, 7);
    auto best = ts::core::readTextFile(out, 1 << 20);
    auto lastFile = ts::core::readTextFile(out + "." + std::to_string(k - 1), 1 << 20);
    ASSERT_TRUE(best && lastFile);
    EXPECT_EQ(*best, *lastFile);
    std::filesystem::remove_all(dir);
}

TEST(TampPlanCli, AnytimePrintsEveryPlanAndReportsThemInJson) {
    const std::string files = data("costs-domain.pddl") + " " + data("costs-problem.pddl");
    auto r = tamp("plan " + files + " --anytime");
    ASSERT_EQ(r.code, 0) << r.out;
    const auto first = r.out.find("; plan 1: cost ");
    const auto second = r.out.find("; plan 2: cost ");
    ASSERT_NE(first, std::string::npos) << r.out;
    ASSERT_NE(second, std::string::npos) << r.out;
    EXPECT_LT(first, second);
    EXPECT_NE(r.out.find("; cost = 7 (general cost)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("; validated: plan valid, cost 7"), std::string::npos) << r.out;
    auto run = tamp("plan " + files + " --anytime --json");
    ASSERT_EQ(run.code, 0) << run.out;
    auto j = ts::core::parseJson(jsonLine(run.out));
    ASSERT_TRUE(j) << run.out;
    EXPECT_EQ((*j)["cost"], 7);
    EXPECT_EQ((*j)["proved_optimal"], true);
    const auto& plans = (*j)["anytime"];
    ASSERT_TRUE(plans.is_array()) << run.out;
    ASSERT_GE(plans.size(), 2u) << run.out;
    EXPECT_EQ(plans[0]["weight"], 0);
    EXPECT_EQ(plans[1]["weight"], 5);
    EXPECT_EQ(plans.back()["cost"], 7);
}

} // namespace
