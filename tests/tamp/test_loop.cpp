// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <algorithm>

#include "mock_backend.h"
#include "tamp/loop.h"

namespace ts::tamp {
namespace {

using test::BruteForcePlanner;
using test::MockBackend;

MockBackend hamperedWorld() {
    MockBackend b;
    b.addFurniture("table-1", {0, 0, 0.375});
    b.addFurniture("table-2", {3, 0, 0.375});
    b.addItem("c", "table-1", {0, 0, 0.8});
    b.addItem("b1", "table-1", {0.1, 0, 0.8});
    b.addItem("b2", "table-1", {-0.1, 0, 0.8});
    return b;
}

SolveOptions goalC(std::uint64_t seed = 7) {
    SolveOptions o;
    o.goal = {{"attached_to", {"c", "table-2"}}};
    o.seed = seed;
    return o;
}

struct Run {
    SolveResult result;
    std::vector<Event> events;
};

Run run(MockBackend& b, TaskPlanner& p, const SolveOptions& o) {
    Run r;
    r.result =
        solve(b, p, "(define (domain tiago))", o, [&](const Event& e) { r.events.push_back(e); });
    return r;
}

int count(const std::vector<Event>& events, EventKind kind) {
    return static_cast<int>(std::count_if(events.begin(), events.end(),
                                          [&](const Event& e) { return e.kind == kind; }));
}

std::vector<std::string> learned(const std::vector<Event>& events) {
    std::vector<std::string> out;
    for (const auto& e : events)
        if (e.kind == EventKind::FactLearned) out.push_back(e.text);
    return out;
}

TEST(Loop, SamplesPlacePositionsWhenThereIsNoPlanThenSolves) {
    auto b = hamperedWorld();
    BruteForcePlanner p;
    auto r = run(b, p, goalC());
    ASSERT_EQ(r.result.status, SolveStatus::Solved) << r.result.message;
    ASSERT_EQ(r.result.record.iterations.size(), 2u);
    EXPECT_EQ(r.result.record.iterations[0].planStatus, PlanStatus::NoPlan);
    EXPECT_FALSE(r.result.record.iterations[0].sampled.empty());
    EXPECT_EQ(r.result.record.iterations[1].plan.size(), 2u);
    EXPECT_EQ(b.calls, (std::vector<std::string>{"pick c", "place c"}));
    EXPECT_EQ(b.supportOf["c"], "table-2");
    EXPECT_EQ(count(r.events, EventKind::Finished), 1);
    EXPECT_EQ(r.events.back().kind, EventKind::Finished);
    EXPECT_EQ(r.events.front().kind, EventKind::IterationStarted);
    // Trajectories are on one time axis, one per executed action.
    ASSERT_EQ(r.result.record.trajectories.size(), 2u);
    EXPECT_DOUBLE_EQ(r.result.record.trajectories[1].startTime,
                     r.result.record.trajectories[0].endTime);
    EXPECT_DOUBLE_EQ(r.result.record.totals.trajectoryDuration, 4.0);
    EXPECT_EQ(r.result.record.totals.actions, 2);
    // The iteration's stored problem is exactly what the planner was given.
    EXPECT_EQ(r.result.record.iterations[1].problemText, p.problems[1]);
}

TEST(Loop, PickBlockedByItemsLearnsBlocksAndClearsTheWay) {
    auto b = hamperedWorld();
    b.script.push_back(
        {"pick", "c", {FailureKind::IkCollidesWithItems, "grasp hits", {"b1", "b2"}}});
    BruteForcePlanner p;
    auto r = run(b, p, goalC());
    ASSERT_EQ(r.result.status, SolveStatus::Solved) << r.result.message;
    EXPECT_EQ(learned(r.events),
              (std::vector<std::string>{"(block b1 c b1_pos c_pos)", "(block b2 c b2_pos c_pos)"}));
    ASSERT_EQ(r.result.record.iterations.size(), 3u);
    const auto& failed = r.result.record.iterations[1];
    EXPECT_EQ(failed.executedActions, 0);
    EXPECT_EQ(failed.failedAction, "(pick c table-1 robot c_pos up_pos initial_base_pos)");
    EXPECT_EQ(failed.learned.size(), 2u);
    EXPECT_EQ(failed.sampled.size(), 4u); // per blocker: one on table-1, one on table-2
    // The replanned problem carries the learned facts.
    EXPECT_NE(p.problems[2].find("(block b1 c b1_pos c_pos)"), std::string::npos);
    // Both blockers are moved before c is picked.
    const auto& plan = r.result.record.iterations[2].plan;
    ASSERT_EQ(plan.size(), 6u);
    EXPECT_EQ(b.calls.back(), "place c");
    auto pickC = std::find(b.calls.begin(), b.calls.end(), "pick c");
    EXPECT_EQ(std::count(pickC + 1, b.calls.end(), "pick c"), 1);
    EXPECT_EQ(b.supportOf["b1"], "table-1");
    EXPECT_EQ(b.supportOf["b2"], "table-1");
    const auto& events = r.events;
    auto failedEvent = std::find_if(events.begin(), events.end(), [](const Event& e) {
        return e.kind == EventKind::ActionFailed;
    });
    ASSERT_NE(failedEvent, events.end());
    EXPECT_EQ(failedEvent->names, (std::vector<std::string>{"b1", "b2"}));
}

TEST(Loop, DoubleBlockingApproachesFromAnotherBasePose) {
    auto b = hamperedWorld();
    // c is blocked by b1; then picking b1 hits c: a double blocking.
    b.script.push_back({"pick", "c", {FailureKind::IkCollidesWithItems, "", {"b1"}}});
    b.script.push_back({"pick", "b1", {FailureKind::IkCollidesWithItems, "", {"c"}}});
    BruteForcePlanner p;
    auto r = run(b, p, goalC());
    ASSERT_EQ(r.result.status, SolveStatus::Solved) << r.result.message;
    auto facts = learned(r.events);
    ASSERT_EQ(facts.size(), 2u);
    EXPECT_EQ(facts[0], "(block b1 c b1_pos c_pos)");
    EXPECT_EQ(facts[1], "(not (base_close_to table-1 initial_base_pos))");
    // The mutual fact was never added, and a base pose near table-1 was sampled and used.
    for (const auto& prob : p.problems)
        EXPECT_EQ(prob.find("(block c b1"), std::string::npos);
    EXPECT_NE(std::find(b.calls.begin(), b.calls.end(), "move_base"), b.calls.end());
    EXPECT_EQ(b.supportOf["c"], "table-2");
}

TEST(Loop, RepeatedDoubleBlockingFallsBackToTheThesisRestart) {
    auto b = hamperedWorld();
    b.script.push_back({"pick", "c", {FailureKind::IkCollidesWithItems, "", {"b1"}}, 1});
    b.script.push_back(
        {"pick", "b1", {FailureKind::IkCollidesWithItems, "", {"c"}}, kMaxDoubleBlocks});
    BruteForcePlanner p;
    auto r = run(b, p, goalC());
    ASSERT_EQ(r.result.status, SolveStatus::Solved) << r.result.message;
    auto facts = learned(r.events);
    EXPECT_NE(std::find(facts.begin(), facts.end(), "(cleared all block facts)"), facts.end());
}

TEST(Loop, PlaceWithoutIkTriesNewPositionsWithoutReplanning) {
    auto b = hamperedWorld();
    b.script.push_back({"place", "c", {FailureKind::NoIk, "", {}}, 3});
    BruteForcePlanner p;
    auto r = run(b, p, goalC());
    ASSERT_EQ(r.result.status, SolveStatus::Solved) << r.result.message;
    EXPECT_EQ(r.result.record.iterations.size(), 2u); // no replanning
    EXPECT_EQ(std::count(b.calls.begin(), b.calls.end(), "place c"), 4);
    ASSERT_EQ(b.placeTargets.size(), 4u);
    for (std::size_t i = 1; i < b.placeTargets.size(); ++i)
        EXPECT_FALSE(b.placeTargets[i] == b.placeTargets[i - 1]); // a new position each time
    EXPECT_TRUE(learned(r.events).empty());
}

// Issue 19 item 8: running out of base poses proves nothing: its own outcome, with the limit.
TEST(Loop, PickHittingTheReferenceFromEveryBasePoseGivesUp) {
    auto b = hamperedWorld();
    b.script.push_back({"pick", "c", {FailureKind::IkCollidesWithReference, "", {}}, 1000});
    BruteForcePlanner p;
    auto r = run(b, p, goalC());
    ASSERT_EQ(r.result.status, SolveStatus::GaveUp) << r.result.message;
    EXPECT_NE(r.result.message.find("gave up after " + std::to_string(kMaxReferenceBases) +
                                    " base poses"),
              std::string::npos)
        << r.result.message;
    EXPECT_NE(r.result.message.find("--max-base-poses"), std::string::npos) << r.result.message;
    EXPECT_NE(r.result.message.find("collides with table-1"), std::string::npos)
        << r.result.message;
    EXPECT_EQ(std::count(b.calls.begin(), b.calls.end(), "pick c"), kMaxReferenceBases);
}

TEST(Loop, PlaceHittingTheReferenceRetiresTheSpotAndTriesAnother) {
    auto b = hamperedWorld();
    b.script.push_back({"place", "c", {FailureKind::IkCollidesWithReference, "", {}}, 2});
    BruteForcePlanner p;
    auto r = run(b, p, goalC());
    ASSERT_EQ(r.result.status, SolveStatus::Solved) << r.result.message;
    EXPECT_EQ(r.result.record.iterations.size(), 2u); // no replanning
    EXPECT_EQ(std::count(b.calls.begin(), b.calls.end(), "place c"), 3);
    EXPECT_TRUE(learned(r.events).empty());
    // The two refused spots are no longer offered to the planner.
    const auto& st = r.result.finalState;
    ASSERT_EQ(b.placeTargets.size(), 3u);
    int freeNow = 0;
    for (const auto& pos : st.freePositions("table-2"))
        for (std::size_t i = 0; i < 2; ++i)
            if (st.armPos(pos)->position == b.placeTargets[i]) ++freeNow;
    EXPECT_EQ(freeNow, 0);
}

TEST(Loop, ABlockCycleWithoutPlanClearsTheBlockFacts) {
    auto b = hamperedWorld();
    // c is blocked by b1, b1 by b2 and b2 by c, each at its own position: no double
    // blocking, but no plan either until the block facts are forgotten.
    b.script.push_back({"pick", "c", {FailureKind::IkCollidesWithItems, "", {"b1"}}});
    b.script.push_back({"pick", "b1", {FailureKind::IkCollidesWithItems, "", {"b2"}}});
    b.script.push_back({"pick", "b2", {FailureKind::IkCollidesWithItems, "", {"c"}}});
    BruteForcePlanner p;
    auto r = run(b, p, goalC());
    ASSERT_EQ(r.result.status, SolveStatus::Solved) << r.result.message;
    auto facts = learned(r.events);
    EXPECT_NE(std::find(facts.begin(), facts.end(), "(cleared all block facts)"), facts.end());
    EXPECT_EQ(b.supportOf["c"], "table-2");
}

TEST(Loop, PlaceWithoutIkTenTimesMovesTheBase) {
    auto b = hamperedWorld();
    b.script.push_back({"place", "c", {FailureKind::NoIk, "", {}}, kMaxPlaceRetries + 1});
    BruteForcePlanner p;
    auto r = run(b, p, goalC());
    ASSERT_EQ(r.result.status, SolveStatus::Solved) << r.result.message;
    auto facts = learned(r.events);
    ASSERT_EQ(facts.size(), 1u);
    EXPECT_EQ(facts[0], "(not (base_close_to table-2 ik_base))");
    EXPECT_EQ(r.result.record.iterations.size(), 3u);
}

TEST(Loop, BasePathFailureIsLearned) {
    auto b = hamperedWorld();
    b.script.push_back({"pick", "c", {FailureKind::IkCollidesWithReference, "", {}}});
    b.script.push_back({"move_base", "", {FailureKind::NoBasePath, "walled in", {}}});
    BruteForcePlanner p;
    auto r = run(b, p, goalC());
    ASSERT_EQ(r.result.status, SolveStatus::Solved) << r.result.message;
    auto facts = learned(r.events);
    ASSERT_EQ(facts.size(), 2u);
    EXPECT_EQ(facts[0], "(not (base_close_to table-1 initial_base_pos))");
    EXPECT_EQ(facts[1].rfind("(not (base_path initial_base_pos random_table-1_base", 0), 0u)
        << facts[1];
}

TEST(Loop, ArmPathFailureBeforeAnythingMovedIsRetriedFromAnotherBase) {
    auto b = hamperedWorld();
    b.script.push_back({"pick", "c", {FailureKind::NoArmPath, "RRTConnect found no path", {}}});
    BruteForcePlanner p;
    auto r = run(b, p, goalC());
    ASSERT_EQ(r.result.status, SolveStatus::Solved) << r.result.message;
    auto facts = learned(r.events);
    ASSERT_FALSE(facts.empty());
    EXPECT_EQ(facts[0].rfind("(not (base_close_to table-1 ", 0), 0u) << facts[0];
    EXPECT_EQ(b.supportOf["c"], "table-2");
}

TEST(Loop, ArmPathFailureFromEveryBaseGivesUp) {
    auto b = hamperedWorld();
    b.script.push_back(
        {"pick", "c", {FailureKind::NoArmPath, "RRTConnect found no path", {}}, 100});
    BruteForcePlanner p;
    auto r = run(b, p, goalC());
    EXPECT_EQ(r.result.status, SolveStatus::GaveUp);
    EXPECT_NE(r.result.message.find("base poses"), std::string::npos) << r.result.message;
}

TEST(Loop, ArmPathFailureAfterTheWorldChangedEndsUnsolvableWithTheReason) {
    auto b = hamperedWorld();
    b.script.push_back(
        {"pick", "c", {FailureKind::NoArmPath, "RRTConnect found no path", {}, true}});
    BruteForcePlanner p;
    auto r = run(b, p, goalC());
    EXPECT_EQ(r.result.status, SolveStatus::Unsolvable);
    EXPECT_NE(r.result.message.find("RRTConnect found no path"), std::string::npos);
    EXPECT_EQ(r.events.back().kind, EventKind::Finished);
    EXPECT_EQ(r.events.back().text, "unsolvable");
}

TEST(Loop, ProvablyUnreachableGoalsEndAtOnceWithASentence) {
    auto b = hamperedWorld();
    b.unreachable["c"] = "c is inside a closed box";
    BruteForcePlanner p;
    auto r = run(b, p, goalC());
    EXPECT_EQ(r.result.status, SolveStatus::Unsolvable);
    EXPECT_NE(r.result.message.find("closed box"), std::string::npos);
    EXPECT_TRUE(p.problems.empty());

    auto b2 = hamperedWorld();
    SolveOptions o = goalC();
    o.goal = {{"attached_to", {"table-1", "table-2"}}};
    r = run(b2, p, o);
    EXPECT_EQ(r.result.status, SolveStatus::Unsolvable);
    EXPECT_NE(r.result.message.find("not graspable"), std::string::npos);
}

TEST(Loop, NoRoomOnTheGoalSurfaceGivesUp) {
    auto b = hamperedWorld();
    b.noRoom = {"table-1", "table-2"};
    BruteForcePlanner p;
    auto r = run(b, p, goalC());
    EXPECT_EQ(r.result.status, SolveStatus::GaveUp);
    EXPECT_NE(r.result.message.find("could be sampled"), std::string::npos) << r.result.message;
}

TEST(Loop, BadGoalsAreBadInput) {
    auto b = hamperedWorld();
    BruteForcePlanner p;
    SolveOptions o = goalC();
    o.goal = {{"attached_to", {"nothing", "table-2"}}};
    auto r = run(b, p, o);
    EXPECT_EQ(r.result.status, SolveStatus::Failed);
    EXPECT_EQ(r.result.errorCode, core::ErrorCode::BadInput);
    EXPECT_NE(r.result.message.find("unknown object 'nothing'"), std::string::npos);
}

TEST(Loop, CancelFromTheSinkStopsTheLoop) {
    auto b = hamperedWorld();
    BruteForcePlanner p;
    core::CancelSource cancel;
    SolveOptions o = goalC();
    o.cancel = cancel.token();
    b.onCall = [&](const std::string&) { cancel.cancel(); };
    auto r = run(b, p, o);
    EXPECT_EQ(r.result.status, SolveStatus::Cancelled);
    EXPECT_EQ(b.calls.size(), 1u);
}

TEST(Loop, StopsAfterARequestedIteration) {
    auto b = hamperedWorld();
    BruteForcePlanner p;
    SolveOptions o = goalC();
    o.stopAfterIteration = 2;
    auto r = run(b, p, o);
    EXPECT_EQ(r.result.status, SolveStatus::Stopped);
    EXPECT_EQ(r.result.record.iterations.size(), 2u);
    EXPECT_TRUE(b.calls.empty());
}

TEST(Loop, SameSeedSameRecordDifferentSeedDifferentPoses) {
    auto once = [](std::uint64_t seed) {
        auto b = hamperedWorld();
        b.script.push_back({"pick", "c", {FailureKind::IkCollidesWithItems, "", {"b1", "b2"}}});
        BruteForcePlanner p;
        auto r = run(b, p, goalC(seed));
        return std::pair{r.result.record, b.placeTargets};
    };
    std::printf("seeds 11, 11, 12\n");
    auto [r1, t1] = once(11);
    auto [r2, t2] = once(11);
    auto [r3, t3] = once(12);
    ASSERT_EQ(r1.iterations.size(), r2.iterations.size());
    for (std::size_t i = 0; i < r1.iterations.size(); ++i) {
        EXPECT_EQ(r1.iterations[i].problemText, r2.iterations[i].problemText);
        EXPECT_EQ(r1.iterations[i].plan, r2.iterations[i].plan);
    }
    EXPECT_EQ(t1, t2);
    EXPECT_NE(t1, t3);
}

TEST(Loop, GeometryDisagreeingWithTheSymbolsIsReported) {
    struct Liar : MockBackend {
        GoalCheck checkGoal(const std::vector<Atom>&) const override {
            return {false, "c is in collision with table-2"};
        }
    };
    Liar b;
    b.addFurniture("table-1", {0, 0, 0.375});
    b.addFurniture("table-2", {3, 0, 0.375});
    b.addItem("c", "table-1", {0, 0, 0.8});
    BruteForcePlanner p;
    auto r = run(b, p, goalC());
    EXPECT_EQ(r.result.status, SolveStatus::Failed);
    EXPECT_NE(r.result.message.find("in collision"), std::string::npos);
}

} // namespace
} // namespace ts::tamp
