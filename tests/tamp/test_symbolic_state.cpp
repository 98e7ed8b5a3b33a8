// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <algorithm>

#include "mock_backend.h"
#include "tamp/loop.h"
#include "tamp/symbolic_state.h"

#include "pddl/grounder.h"
#include "pddl/parser.h"

namespace ts::tamp {
namespace {

WorldSnapshot twoTables() {
    test::MockBackend b;
    b.addFurniture("table-1", {0, 0, 0.375});
    b.addFurniture("table-2", {3, 0, 0.375});
    b.addItem("c1", "table-1", {0.1, 0, 0.8});
    b.addItem("c2", "table-1", {-0.1, 0, 0.8});
    return b.snapshot();
}

bool contains(const std::string& text, const std::string& what) {
    return text.find(what) != std::string::npos;
}

TEST(Atom, ParsesAndPrints) {
    auto a = parseAtom("(attached_to C1 table-2)");
    ASSERT_TRUE(a);
    EXPECT_EQ(a->toString(), "(attached_to c1 table-2)");
    auto n = parseAtom("(not (block a b p q))");
    ASSERT_TRUE(n);
    EXPECT_FALSE(n->positive);
    EXPECT_EQ(n->args.size(), 4u);
    auto bare = parseAtom("attached_to c1 table-2");
    ASSERT_TRUE(bare);
    EXPECT_EQ(*bare, *a);
    for (const char* bad : {"", "()", "(a (b))", "(not a b)", "(a b"})
        EXPECT_FALSE(parseAtom(bad)) << bad;
}

TEST(PddlName, SanitisesNames) {
    EXPECT_EQ(pddlName("Cube 1"), "cube_1");
    EXPECT_EQ(pddlName("table-2"), "table-2");
    EXPECT_EQ(pddlName("3d"), "o3d");
    EXPECT_EQ(pddlName(""), "o");
}

TEST(SymbolicState, BuildsTheThesisInitialState) {
    auto s = buildSymbolicState(twoTables());
    ASSERT_TRUE(s) << s.error().format();
    auto text = s->problemText({{"attached_to", {"c1", "table-2"}}}, "p");
    for (const char* fact :
         {"(attached_to c1 table-1)", "(obj_at c1 c1_pos)", "(graspable c2)", "(free robot)",
          "(arm_at up_pos)", "(base_at initial_base_pos)",
          "(base_close_to table-2 initial_base_pos)", "(base_path initial_base_pos ik_base)",
          "(base_close_to table-1 ik_base)", "(:goal (and\n    (attached_to c1 table-2)"})
        EXPECT_TRUE(contains(text, fact)) << fact << "\n" << text;
    EXPECT_FALSE(contains(text, "(graspable table-1)"));
    EXPECT_FALSE(contains(text, "block"));
    EXPECT_FALSE(contains(text, " up_pos - ")); // a domain constant, not redeclared
    EXPECT_TRUE(contains(text, "c1 c2 table-1 table-2 - item") ||
                contains(text, "table-1 table-2 c1 c2 - item"));
}

TEST(SymbolicState, DefaultTrueFactsCanBeLearnedFalse) {
    auto s = buildSymbolicState(twoTables()).value();
    Atom close{"base_close_to", {"table-1", "initial_base_pos"}};
    EXPECT_TRUE(s.holds(close));
    s.set(close, false);
    EXPECT_FALSE(s.holds(close));
    EXPECT_FALSE(contains(s.problemText({}, "p"), close.toString()));
    auto learned = s.learnedFacts();
    ASSERT_EQ(learned.size(), 1u);
    EXPECT_EQ(learned[0].toString(), "(not (base_close_to table-1 initial_base_pos))");
    // Unknown objects are never "true by default".
    EXPECT_FALSE(s.holds({"base_close_to", {"c1", "initial_base_pos"}}));
}

TEST(SymbolicState, ApplyChecksPreconditionsLikeTheDomain) {
    auto s = buildSymbolicState(twoTables()).value();
    ASSERT_TRUE(s.addArmPos("p0", {"table-2", {3, 0, 0.8}, 0, true, ""}));
    s.set({"free_pos", {"table-2", "p0"}}, true);
    // Blocked pick is refused.
    s.set({"block", {"c2", "c1", "c2_pos", "c1_pos"}}, true);
    EXPECT_FALSE(
        s.apply({"pick", {"c1", "table-1", "robot", "c1_pos", "up_pos", "initial_base_pos"}}));
    s.clearBlocks();
    ASSERT_TRUE(
        s.apply({"pick", {"c1", "table-1", "robot", "c1_pos", "up_pos", "initial_base_pos"}}));
    EXPECT_EQ(s.supportOf("c1"), "robot");
    EXPECT_EQ(s.currentBase(), "ik_base");
    EXPECT_FALSE(s.holds({"free", {"robot"}}));
    // Cannot pick a second item with a full gripper.
    EXPECT_FALSE(s.apply({"pick", {"c2", "table-1", "robot", "c2_pos", "up_pos", "ik_base"}}));
    ASSERT_TRUE(s.apply({"place", {"c1", "table-2", "robot", "p0", "up_pos", "ik_base"}}));
    EXPECT_TRUE(s.goalHolds({{"attached_to", {"c1", "table-2"}}}));
    EXPECT_FALSE(s.holds({"free_pos", {"table-2", "p0"}})); // a used position stays used
    EXPECT_FALSE(s.apply({"move_base", {"initial_base_pos", "ik_base"}})); // not there
    EXPECT_TRUE(s.apply({"move_base", {"ik_base", "initial_base_pos"}}));
    EXPECT_FALSE(s.apply({"fly", {}}));
}

TEST(SymbolicState, ValidatesGoals) {
    auto s = buildSymbolicState(twoTables()).value();
    EXPECT_TRUE(s.validateGoal({{"attached_to", {"c1", "table-2"}}}));
    EXPECT_TRUE(s.validateGoal({{"attached_to", {"c1", "robot"}}}));
    EXPECT_FALSE(s.validateGoal({}));
    EXPECT_FALSE(s.validateGoal({{"attached_to", {"c9", "table-2"}}}));
    EXPECT_FALSE(s.validateGoal({{"attached_to", {"c1"}}}));
    EXPECT_FALSE(s.validateGoal({{"on", {"c1", "table-2"}}}));
    EXPECT_FALSE(s.validateGoal({{"obj_at", {"c1", "table-2"}}}));
}

TEST(SymbolicState, ProblemTextReadsBackToTheSameFacts) {
    auto s = buildSymbolicState(twoTables()).value();
    ASSERT_TRUE(s.addBasePos("b0", {{1, 1, 0}, "table-2"}));
    s.set({"base_path", {"initial_base_pos", "b0"}}, false);
    s.set({"block", {"c2", "c1", "c2_pos", "c1_pos"}}, true);
    std::vector<Atom> goal{{"attached_to", {"c1", "table-2"}}};
    SymbolicState back;
    std::vector<Atom> goalBack;
    ASSERT_TRUE(test::readProblem(s.problemText(goal, "p"), back, goalBack));
    EXPECT_EQ(back.trueFacts(), s.trueFacts());
    EXPECT_EQ(goalBack, goal);
}

TEST(SymbolicState, ProblemTextParsesAndGroundsWithTheBundledDomain) {
    auto domainText = loadTiagoDomain();
    ASSERT_TRUE(domainText) << domainText.error().format();
    auto domain = pddl::parseDomain(*domainText, "tiago.pddl");
    ASSERT_TRUE(domain) << domain.error().format();
    auto s = buildSymbolicState(twoTables()).value();
    ASSERT_TRUE(s.addArmPos("random_table-2_pos0", {"table-2", {3, 0, 0.8}, 0, true, ""}));
    s.set({"free_pos", {"table-2", "random_table-2_pos0"}}, true);
    s.set({"block", {"c2", "c1", "c2_pos", "c1_pos"}}, true);
    // A pinned placement of c2: its own position object and an obj_at goal.
    ASSERT_TRUE(s.addArmPos("pinned_c2_pos", {"table-2", {3.1, 0, 0.8}, 0.3, false, "c2"}));
    s.set({"free_pos", {"table-2", "pinned_c2_pos"}}, true);
    const std::vector<Atom> goal{{"attached_to", {"c1", "table-2"}},
                                 {"attached_to", {"c2", "table-2"}},
                                 {"obj_at", {"c2", "pinned_c2_pos"}}};
    const std::string text = s.problemText(goal, "p");
    EXPECT_NE(text.find("(free_pos table-2 pinned_c2_pos)"), std::string::npos) << text;
    auto problem = pddl::parseProblem(text, "p.pddl", *domain);
    ASSERT_TRUE(problem) << problem.error().format();
    auto task = pddl::ground(*domain, *problem);
    ASSERT_TRUE(task) << task.error().format();
    EXPECT_GT(task->actions.size(), 0u);
    // Placing c2 at the pin is one of the ground actions.
    bool placeAtPin = false;
    for (const auto& a : task->actions)
        placeAtPin |= a.name.find("place c2 table-2 robot pinned_c2_pos") != std::string::npos;
    EXPECT_TRUE(placeAtPin);
}

// The loop's problem leaves out the items no plan can need yet: c3 (not in the goal, in no
// block fact) with its position; c2 stays once it blocks c1, and c4 because it rests on c1.
TEST(SymbolicState, RelevantProblemLeavesOutItemsOutOfPlay) {
    test::MockBackend b;
    b.addFurniture("table-1", {0, 0, 0.375});
    b.addFurniture("table-2", {3, 0, 0.375});
    b.addItem("c1", "table-1", {0.1, 0, 0.8});
    b.addItem("c2", "table-1", {-0.1, 0, 0.8});
    b.addItem("c3", "table-1", {0.3, 0, 0.8});
    b.addItem("c4", "c1", {0.1, 0, 0.85});
    auto s = buildSymbolicState(b.snapshot()).value();
    ASSERT_TRUE(s.addArmPos("random_table-2_pos0", {"table-2", {3, 0, 0.8}, 0, true, ""}));
    s.set({"free_pos", {"table-2", "random_table-2_pos0"}}, true);
    const std::vector<Atom> goal{{"attached_to", {"c1", "table-2"}}};
    const std::string full = s.problemText(goal, "p");
    std::string text = s.problemText(goal, "p", true);
    EXPECT_TRUE(contains(full, "(obj_at c3 c3_pos)")) << full;
    EXPECT_FALSE(contains(text, " c3 ")) << text;
    EXPECT_FALSE(contains(text, "c3_pos")) << text;
    EXPECT_FALSE(contains(text, "(attached_to c2 table-1)")) << text;
    EXPECT_TRUE(contains(text, "(attached_to c1 table-1)")) << text;
    EXPECT_TRUE(contains(text, "(attached_to c4 c1)")) << text;
    s.set({"block", {"c2", "c1", "c2_pos", "c1_pos"}}, true);
    text = s.problemText(goal, "p", true);
    EXPECT_TRUE(contains(text, "(obj_at c2 c2_pos)")) << text;
    EXPECT_FALSE(contains(text, "c3_pos")) << text;
    // Still a problem of the bundled domain, and its plan applies to the full state.
    auto domainText = loadTiagoDomain();
    ASSERT_TRUE(domainText);
    auto domain = pddl::parseDomain(*domainText, "tiago.pddl");
    ASSERT_TRUE(domain) << domain.error().format();
    auto problem = pddl::parseProblem(text, "p.pddl", *domain);
    ASSERT_TRUE(problem) << problem.error().format();
    auto task = pddl::ground(*domain, *problem);
    ASSERT_TRUE(task) << task.error().format();
    for (const auto& a : task->actions)
        EXPECT_EQ(a.name.find("c3"), std::string::npos) << a.name;
}

} // namespace
} // namespace ts::tamp
