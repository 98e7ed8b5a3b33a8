// SPDX-License-Identifier: Apache-2.0
// Pinned placements in the loop and in inference, with the scripted backend.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mock_backend.h"
#include "tamp/inference.h"
#include "tamp/loop.h"

namespace ts::tamp {
namespace {

using test::BruteForcePlanner;
using test::MockBackend;

MockBackend twoTables() {
    MockBackend b;
    b.addFurniture("table-1", {0, 0, 0.375});
    b.addFurniture("table-2", {3, 0, 0.375});
    b.addItem("c", "table-1", {0, 0, 0.8});
    return b;
}

const world::GoalPin kPin{"top", 0.1, -0.05, 0.4};
const Vec3 kPinAt{3.1, -0.05, 0.825}; // the mock's resolvePin: support centre + (x, y, 0.45)

SolveOptions pinnedC() {
    SolveOptions o;
    o.goal = {{"attached_to", {"c", "table-2"}}};
    o.pins = {{"c", kPin}};
    o.seed = 3;
    return o;
}

SolveResult run(MockBackend& b, TaskPlanner& p, const SolveOptions& o) {
    return solve(b, p, "(define (domain tiago))", o);
}

bool near(const Vec3& a, const Vec3& b) {
    return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z) < 1e-12;
}

TEST(Pins, APinIsAPositionObjectAndTheItemIsPlacedExactlyThere) {
    auto b = twoTables();
    BruteForcePlanner p;
    auto r = run(b, p, pinnedC());
    ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
    ASSERT_FALSE(p.problems.empty());
    const std::string& problem = p.problems.front();
    EXPECT_NE(problem.find("pinned_c_pos"), std::string::npos) << problem;
    EXPECT_NE(problem.find("(free_pos table-2 pinned_c_pos)"), std::string::npos) << problem;
    EXPECT_NE(problem.find("(obj_at c pinned_c_pos)"), std::string::npos) << problem;
    // Solved at once: the pin is the free position the goal needs (no sampling round).
    EXPECT_EQ(r.record.iterations.size(), 1u);
    EXPECT_EQ(b.calls, (std::vector<std::string>{"pick c", "place c"}));
    ASSERT_EQ(b.placeRequests.size(), 1u);
    EXPECT_TRUE(b.placeRequests[0].pinned);
    EXPECT_TRUE(near(b.placeRequests[0].position, kPinAt));
    EXPECT_DOUBLE_EQ(b.placeRequests[0].yaw, 0.4);
    EXPECT_NE(std::ranges::find(r.record.goal, "(obj_at c pinned_c_pos)"), r.record.goal.end());
    EXPECT_TRUE(r.finalState.holds({"obj_at", {"c", "pinned_c_pos"}}));
    EXPECT_EQ(r.finalState.armPos("pinned_c_pos")->pinnedFor, "c");
}

TEST(Pins, AnItemInTheWayIsMovedFirst) {
    auto b = twoTables();
    b.addItem("d", "table-2", kPinAt); // stands on the pin
    b.script.push_back({"place", "c", {FailureKind::IkCollidesWithItems, "hits d", {"d"}}});
    BruteForcePlanner p;
    auto r = run(b, p, pinnedC());
    ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
    EXPECT_TRUE(near(b.positionOf["c"], kPinAt));
    EXPECT_FALSE(near(b.positionOf["d"], kPinAt));
    // d was picked after the refused place and before the last place of c.
    auto failedPlace = std::ranges::find(b.calls, "place c");
    ASSERT_NE(failedPlace, b.calls.end());
    auto pickD = std::find(failedPlace, b.calls.end(), "pick d");
    EXPECT_NE(pickD, b.calls.end());
    EXPECT_EQ(b.calls.back(), "place c");
    // The block was learned and the pin was never retired nor swapped.
    bool blockLearned = false;
    for (const auto& it : r.record.iterations)
        for (const auto& l : it.learned) {
            blockLearned |= l == "(block d c d_pos pinned_c_pos)";
            EXPECT_EQ(l.find("free_pos table-2 pinned_c_pos"), std::string::npos) << l;
        }
    EXPECT_TRUE(blockLearned);
    for (const auto& req : b.placeRequests) {
        if (req.item == "c" && req.reference == "table-2") {
            EXPECT_TRUE(near(req.position, kPinAt));
        }
    }
}

// Reaching the pin from kMaxNoIkBases base poses and failing proves nothing: a give-up.
TEST(Pins, AnUnreachablePinGivesUpWithTheReason) {
    auto b = twoTables();
    b.script.push_back({"place", "c", {FailureKind::NoIk, "out of reach", {}}, 1000});
    BruteForcePlanner p;
    auto r = run(b, p, pinnedC());
    EXPECT_EQ(r.status, SolveStatus::GaveUp);
    EXPECT_NE(r.message.find("at its pinned placement"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find(std::to_string(kMaxNoIkBases) + " base poses"), std::string::npos)
        << r.message;
    // Every attempt went to the pin (no swapped spot), one per base pose.
    int toPin = 0;
    for (const auto& req : b.placeRequests) {
        if (req.reference != "table-2") continue;
        EXPECT_TRUE(near(req.position, kPinAt));
        ++toPin;
    }
    EXPECT_EQ(toPin, kMaxNoIkBases);
}

TEST(Pins, ARefusedPinIsBadInput) {
    auto b = twoTables();
    b.refusedPins["c"] = "c there would be inside lamp";
    BruteForcePlanner p;
    auto r = run(b, p, pinnedC());
    EXPECT_EQ(r.status, SolveStatus::Failed);
    EXPECT_EQ(r.errorCode, core::ErrorCode::BadInput);
    EXPECT_NE(r.message.find("is refused: c there would be inside lamp"), std::string::npos)
        << r.message;
    EXPECT_TRUE(b.calls.empty());
    EXPECT_TRUE(p.problems.empty());
}

TEST(Pins, APinNeedsItsAttachedToGoal) {
    auto b = twoTables();
    BruteForcePlanner p;
    auto o = pinnedC();
    o.pins = {{"d", kPin}};
    auto r = run(b, p, o);
    EXPECT_EQ(r.status, SolveStatus::Failed);
    EXPECT_EQ(r.errorCode, core::ErrorCode::BadInput);
    EXPECT_NE(r.message.find("has no goal (attached_to d ...)"), std::string::npos)
        << r.message;
}

TEST(Pins, AnItemAlreadyAtItsPinNeedsNoAction) {
    MockBackend b;
    b.addFurniture("table-1", {0, 0, 0.375});
    b.addFurniture("table-2", {3, 0, 0.375});
    b.addItem("c", "table-2", {kPinAt.x + 0.004, kPinAt.y, kPinAt.z}); // within 1 cm
    b.world.items.back().yaw = 0.4 + std::numbers::pi / 2;             // a quarter turn: same look
    BruteForcePlanner p;
    auto r = run(b, p, pinnedC());
    ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
    EXPECT_TRUE(b.calls.empty());
    EXPECT_TRUE(p.problems.empty());
}

TEST(Pins, LandingOffThePinFailsTheGeometricCheck) {
    auto b = twoTables();
    b.placeSlip["c"] = 0.03;
    BruteForcePlanner p;
    auto r = run(b, p, pinnedC());
    EXPECT_EQ(r.status, SolveStatus::Failed);
    EXPECT_NE(r.message.find("c ended 0.030 m from its pinned placement"), std::string::npos)
        << r.message;
    // A turn beyond 5 degrees fails too, modulo the item's symmetry.
    auto b2 = twoTables();
    b2.world.items.back().yawPeriod = 2 * std::numbers::pi;
    b2.yawSlip["c"] = 0.2;
    BruteForcePlanner p2;
    r = run(b2, p2, pinnedC());
    EXPECT_EQ(r.status, SolveStatus::Failed);
    EXPECT_NE(r.message.find("c ended turned 11.5 deg from its pinned heading"), std::string::npos)
        << r.message;
    auto b3 = twoTables(); // yawPeriod pi/2: a quarter turn looks the same
    b3.yawSlip["c"] = std::numbers::pi / 2 + 0.05;
    BruteForcePlanner p3;
    r = run(b3, p3, pinnedC());
    EXPECT_EQ(r.status, SolveStatus::Solved) << r.message;
}

/// Plans first a step that puts another item onto c's pin, then plans by breadth-first search.
class PinGrabbingPlanner : public TaskPlanner {
public:
    BruteForcePlanner bfs;
    int calls = 0;
    PlanOutcome plan(const std::string& domain, const std::string& problem,
                     const PlanOptions& options) override {
        if (calls++ > 0) return bfs.plan(domain, problem, options);
        PlanOutcome out;
        out.status = PlanStatus::Solved;
        out.solver = "scripted";
        out.plan = {
            {"pick", {"d", "table-1", "robot", "d_pos", "up_pos", "initial_base_pos"}},
            {"place", {"d", "table-2", "robot", "pinned_c_pos", "up_pos", "ik_base"}},
            {"pick", {"c", "table-1", "robot", "c_pos", "up_pos", "ik_base"}},
        };
        return out;
    }
};

TEST(Pins, AnotherItemHeadedForThePinGoesElsewhereAndTheLoopReplans) {
    auto b = twoTables();
    b.addItem("d", "table-1", {0.2, 0, 0.8});
    PinGrabbingPlanner p;
    auto r = run(b, p, pinnedC());
    ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
    ASSERT_GE(b.placeRequests.size(), 2u);
    EXPECT_EQ(b.placeRequests[0].item, "d");
    EXPECT_FALSE(b.placeRequests[0].pinned);
    EXPECT_FALSE(near(b.placeRequests[0].position, kPinAt));
    EXPECT_TRUE(near(b.positionOf["c"], kPinAt));
    // The scripted plan's third step was not run: the loop replanned after the reroute.
    EXPECT_EQ(r.record.iterations[0].executedActions, 2);
    EXPECT_GE(p.calls, 2);
}

TEST(Pins, InferenceNeverSwapsNorRetiresAPin) {
    auto b = twoTables();
    b.addItem("c2", "table-2", kPinAt);
    auto s = buildSymbolicState(b.snapshot()).value();
    ArmPosInfo pin{"table-2", kPinAt, 0.0, false, "c2"};
    ASSERT_TRUE(s.addArmPos("pinned_c2_pos", pin));
    // Inference on a pinned place: no retry at another spot, no retired pin.
    const ActionCall place{"place",
                           {"c", "table-2", "robot", "pinned_c2_pos", "up_pos", "ik_base"}};
    auto inf = inferFromFailure(place, {FailureKind::NoIk, "", {}}, s, {});
    EXPECT_EQ(inf.verdict, Verdict::Replan);
    ASSERT_FALSE(inf.learned.empty());
    EXPECT_EQ(inf.learned.front().toString(), "(not (base_close_to table-2 ik_base))");
    inf = inferFromFailure(place, {FailureKind::IkCollidesWithReference, "", {}}, s, {});
    EXPECT_EQ(inf.verdict, Verdict::Replan);
    inf = inferFromFailure(place, {FailureKind::IkCollidesWithItems, "", {"c2"}}, s, {});
    EXPECT_EQ(inf.verdict, Verdict::Replan);
    for (const auto& a : inf.learned)
        EXPECT_NE(a.predicate, "free_pos") << a.toString();
    // The same failures at an ordinary spot retry elsewhere / retire it.
    ASSERT_TRUE(s.addArmPos("p0", {"table-2", {3.2, 0, 0.825}, 0.0, true, ""}));
    const ActionCall plain{"place", {"c", "table-2", "robot", "p0", "up_pos", "ik_base"}};
    EXPECT_EQ(inferFromFailure(plain, {FailureKind::NoIk, "", {}}, s, {}).verdict,
              Verdict::RetryPlace);
}

} // namespace
} // namespace ts::tamp
