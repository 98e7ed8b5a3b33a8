// SPDX-License-Identifier: Apache-2.0
// Execution metrics (issue 17, "Measure it") on hand-built records whose travel, rotation,
// arm path and lower bound are worked out by hand below.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mock_backend.h"
#include "tamp/execution_metrics.h"
#include "tamp/execution_record.h"
#include "tamp/loop.h"

namespace ts::tamp {
namespace {

constexpr double kPi = std::numbers::pi;

const std::vector<std::string> kArmJoints = {"torso_lift_joint", "arm_1_joint", "arm_2_joint",
                                             "arm_3_joint",      "arm_4_joint", "arm_5_joint",
                                             "arm_6_joint",      "arm_7_joint"};

/// The TIAGo's figures (tiago.md): base 1.0 m/s and 2.09 rad/s, torso 0.07 m/s, arm joints
/// 1.95 / 2.35 / 1.76 rad/s.
MotionLimits tiagoLimits() {
    MotionLimits l;
    l.baseSpeed = 1.0;
    l.baseYawRate = 2.09;
    const double v[] = {0.07, 1.95, 1.95, 2.35, 2.35, 1.95, 1.76, 1.76};
    for (std::size_t i = 0; i < kArmJoints.size(); ++i)
        l.jointVelocity[kArmJoints[i]] = v[i];
    return l;
}

std::vector<double> arm(double torso, double arm1, double arm7) {
    return {torso, arm1, 0, 0, 0, 0, 0, arm7};
}

void addArm(ActionTrajectory& a, double t, std::vector<double> q) {
    a.arm.jointNames = kArmJoints;
    a.arm.times.push_back(t);
    a.arm.points.push_back(std::move(q));
}

void addBase(ActionTrajectory& a, double t, BasePose p) {
    a.base.times.push_back(t);
    a.base.poses.push_back(p);
}

// 1. move_base, 0..4 s: turn a quarter left, drive 2 m, turn back (travel 2 m, rotation pi).
// 2. pick, 4..7.5 s: the arm from q0 over q1 to q2, grasp at 6.5, back to q0.
// 3. place, 7.5..10 s: the whole-body base move 1 m ahead, the arm q0 -> q3, release at 10.
ExecutionRecord handBuilt() {
    const auto q0 = arm(0.1, 0.0, 0.0);
    const auto q1 = arm(0.1, 0.5, 0.0);
    const auto q2 = arm(0.2, 1.0, 0.0);
    const auto q3 = arm(0.1, 0.0, 2.0);
    ExecutionRecord r;
    r.initialBase = {0, 0, 0};
    ActionTrajectory move;
    move.action = "(move_base robot b0 b1)";
    move.startTime = 0;
    move.endTime = 4;
    addBase(move, 0, {0, 0, 0});
    addBase(move, 1, {0, 0, kPi / 2});
    addBase(move, 3, {0, 2, kPi / 2});
    addBase(move, 4, {0, 2, 0});
    r.trajectories.push_back(move);

    ActionTrajectory pick;
    pick.action = "(pick c table-1 robot c_pos up b1)";
    pick.startTime = 4;
    pick.endTime = 7.5;
    addArm(pick, 4, q0);
    addArm(pick, 5, q1);
    addArm(pick, 6, q2);
    addArm(pick, 6.5, q2); // the retreat starts where the reach ended
    addArm(pick, 7.5, q0);
    pick.attachments.push_back({6.5, "c", "robot", {}, 0});
    r.trajectories.push_back(pick);

    ActionTrajectory place;
    place.action = "(place c table-2 robot p up b1)";
    place.startTime = 7.5;
    place.endTime = 10;
    addBase(place, 7.5, {0, 2, 0});
    addBase(place, 8.5, {1, 2, 0});
    addArm(place, 8.5, q0);
    addArm(place, 9.5, q3);
    place.attachments.push_back({10, "c", "table-2", {1.5, 2, 0.8}, 0});
    r.trajectories.push_back(place);
    return r;
}

TEST(ExecutionMetrics, HandBuiltRecordHasTheWorkedOutFigures) {
    const ExecutionMetrics m = computeMetrics(handBuilt(), tiagoLimits());
    EXPECT_DOUBLE_EQ(m.duration, 10.0);
    EXPECT_NEAR(m.baseTravel, 3.0, 1e-12);   // 2 m + 1 m
    EXPECT_NEAR(m.baseRotation, kPi, 1e-12); // a quarter turn there and back
    EXPECT_EQ(m.baseMoves, 2);
    EXPECT_EQ(m.gripperEvents, 2);
    // q0->q1 0.5, q1->q2 sqrt(0.1^2 + 0.5^2), q2->q0 sqrt(0.1^2 + 1^2), q0->q3 2.
    EXPECT_NEAR(m.armPathLength, 0.5 + std::sqrt(0.26) + std::sqrt(1.01) + 2.0, 1e-12);
    // Base: max(2 m / 1 m/s, 0 rad) for the first move (its start and end headings agree),
    // 1 m / 1 m/s for the second.
    EXPECT_NEAR(m.boundBase, 3.0, 1e-12);
    // Arm: q0 -> q2 (grasp): torso 0.1 m at 0.07 m/s is the slowest (arm_1: 1 rad / 1.95);
    // q2 -> q3 (release): torso 0.1 / 0.07 again (arm_7: 2 rad / 1.76 = 1.14 s).
    EXPECT_NEAR(m.boundArm, 2 * 0.1 / 0.07, 1e-12);
    EXPECT_NEAR(m.bound, m.boundBase + m.boundArm, 1e-12);
    EXPECT_LE(m.bound, m.duration);
    EXPECT_NEAR(m.ratio(), 10.0 / m.bound, 1e-12);
}

TEST(ExecutionMetrics, YawWrapsAndATurnInPlaceIsBoundedByTheYawRate) {
    ExecutionRecord r;
    ActionTrajectory a;
    a.endTime = 2;
    addBase(a, 0, {1, 1, 3.1});
    addBase(a, 1, {1, 1, -3.1}); // 0.083 rad across +-pi, not 6.2
    addBase(a, 2, {1, 1, -1.5});
    r.trajectories.push_back(a);
    const ExecutionMetrics m = computeMetrics(r, tiagoLimits());
    const double across = 2 * kPi - 6.2;
    EXPECT_NEAR(m.baseRotation, across + 1.6, 1e-12);
    EXPECT_NEAR(m.baseTravel, 0.0, 1e-12);
    EXPECT_EQ(m.baseMoves, 1);
    // From 3.1 to -1.5 the short way round: 2 pi - 4.6 rad at 2.09 rad/s.
    EXPECT_NEAR(m.boundBase, (2 * kPi - 4.6) / 2.09, 1e-12);
    EXPECT_LE(m.bound, m.duration);
}

// A torso that may move while the base drives: base and arm in turn count the arm joints
// only; every arm move with the torso is the other bound, and the larger one holds.
TEST(ExecutionMetrics, AJointThatMovesWhileDrivingMayOverlapTheBase) {
    MotionLimits limits = tiagoLimits();
    limits.whileDriving = {"torso_lift_joint"};
    const ExecutionMetrics m = computeMetrics(handBuilt(), limits);
    EXPECT_NEAR(m.boundBase, 3.0, 1e-12);
    // q0 -> q2: arm_1 1 rad at 1.95; q2 -> q3: arm_7 2 rad at 1.76.
    EXPECT_NEAR(m.boundArm, 1.0 / 1.95 + 2.0 / 1.76, 1e-12);
    EXPECT_NEAR(m.boundArmAll, 2 * 0.1 / 0.07, 1e-12);
    EXPECT_NEAR(m.bound, std::max(m.boundBase + m.boundArm, m.boundArmAll), 1e-12);
    EXPECT_LE(m.bound, computeMetrics(handBuilt(), tiagoLimits()).bound);
    const ExecutionMetrics back = ExecutionMetrics::fromJson(m.toJson());
    EXPECT_DOUBLE_EQ(back.boundArmAll, m.boundArmAll);
}

TEST(ExecutionMetrics, UnknownLimitsLeaveTheirPartOut) {
    MotionLimits noArm = tiagoLimits();
    noArm.jointVelocity.clear();
    const ExecutionMetrics m = computeMetrics(handBuilt(), noArm);
    EXPECT_NEAR(m.boundBase, 3.0, 1e-12);
    EXPECT_EQ(m.boundArm, 0.0);
    // Without the torso's limit the slowest joint is arm_7 going 0 -> 2 rad to the release.
    MotionLimits noTorso = tiagoLimits();
    noTorso.jointVelocity.erase("torso_lift_joint");
    EXPECT_NEAR(computeMetrics(handBuilt(), noTorso).boundArm, 1.0 / 1.95 + 2.0 / 1.76, 1e-12);
    const ExecutionMetrics none = computeMetrics(handBuilt(), {});
    EXPECT_EQ(none.bound, 0.0);
    EXPECT_EQ(none.ratio(), 0.0);
    EXPECT_NEAR(none.baseTravel, 3.0, 1e-12); // the measures do not need limits
    EXPECT_TRUE(computeMetrics(ExecutionRecord{}, tiagoLimits()) == ExecutionMetrics{});
}

TEST(ExecutionMetrics, TravelIsTheDrivenPathNotTheStraightLine) {
    // Around two sides of a 1 m square: 2 m driven, the bound takes the 1.41 m diagonal.
    ExecutionRecord r;
    ActionTrajectory a;
    a.endTime = 4;
    addBase(a, 0, {0, 0, 0});
    addBase(a, 1, {1, 0, 0});
    addBase(a, 2, {1, 0, kPi / 2});
    addBase(a, 3, {1, 1, kPi / 2});
    r.trajectories.push_back(a);
    const ExecutionMetrics m = computeMetrics(r, tiagoLimits());
    EXPECT_NEAR(m.baseTravel, 2.0, 1e-12);
    EXPECT_NEAR(m.boundBase, std::sqrt(2.0), 1e-12); // > (pi / 2) / 2.09
}

TEST(ExecutionMetrics, RecordJsonKeepsThem) {
    ExecutionRecord r = handBuilt();
    r.metrics = computeMetrics(r, tiagoLimits());
    const Json j = r.toJson();
    ASSERT_TRUE(j.contains("metrics"));
    for (const char* key :
         {"duration", "baseTravel", "baseRotation", "armPathLength", "baseMoves", "gripperEvents",
          "lowerBound", "lowerBoundBase", "lowerBoundArm", "durationOverBound"})
        EXPECT_TRUE(j["metrics"].contains(key)) << key;
    EXPECT_NEAR(j["metrics"]["durationOverBound"].get<double>(), r.metrics->ratio(), 1e-12);
    auto back = ExecutionRecord::fromJson(j);
    ASSERT_TRUE(back) << back.error().format();
    ASSERT_TRUE(back->metrics);
    EXPECT_TRUE(*back->metrics == *r.metrics);
    // A record written before the metrics has none.
    Json old = j;
    old.erase("metrics");
    auto older = ExecutionRecord::fromJson(old);
    ASSERT_TRUE(older);
    EXPECT_FALSE(older->metrics);
}

TEST(ExecutionMetrics, SolveFillsThemWithTheOptionsLimits) {
    test::MockBackend b;
    b.addFurniture("table-1", {0, 0, 0.375});
    b.addFurniture("table-2", {3, 0, 0.375});
    b.addItem("c", "table-1", {0, 0, 0.8});
    test::BruteForcePlanner p;
    SolveOptions o;
    o.goal = {{"attached_to", {"c", "table-2"}}};
    o.limits = tiagoLimits();
    auto r = solve(b, p, "(define (domain tiago))", o);
    ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
    ASSERT_TRUE(r.record.metrics);
    EXPECT_TRUE(*r.record.metrics == computeMetrics(r.record, o.limits));
    EXPECT_DOUBLE_EQ(r.record.metrics->duration, r.record.totals.trajectoryDuration);
    EXPECT_LE(r.record.metrics->bound, r.record.metrics->duration);
}

} // namespace
} // namespace ts::tamp
