// SPDX-License-Identifier: Apache-2.0
// The replay of an execution record over worlds/tabletop.xml with the TIAGo model: a
// hand-written record (drive, pick cube1, drive, place it on table-2) checked at the start,
// in the middle of actions, while carrying and at the end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "robot/tiago.h"
#include "tamp/replay.h"
#include "world/world_file.h"

namespace ts::tamp {
namespace {

constexpr double kPi = std::numbers::pi;

struct Fixture {
    world::WorldDocument doc;
    robot::RobotModelPtr model;
    world::EntityId cube{}, table1{}, table2{};
};

Fixture load() {
    Fixture f;
    auto doc = world::loadWorld(std::string(TS_SOURCE_DIR) + "/worlds/tabletop.xml");
    EXPECT_TRUE(doc) << doc.error().format();
    auto model = robot::tiago::loadTiago();
    EXPECT_TRUE(model) << model.error().format();
    if (!doc || !model) return f;
    f.doc = std::move(*doc);
    f.model = *model;
    f.cube = *f.doc.scene.idOf("cube1");
    f.table1 = *f.doc.scene.idOf("table-1");
    f.table2 = *f.doc.scene.idOf("table-2");
    return f;
}

ActionTrajectory driveFrom(double t0, double t1, BasePose from, BasePose to) {
    ActionTrajectory a;
    a.action = "(move_base robot a b)";
    a.startTime = t0;
    a.endTime = t1;
    a.base.times = {t0, t1};
    a.base.poses = {from, to};
    return a;
}

JointTrajectory armFrom(double t0, double t1, double arm1From, double arm1To) {
    JointTrajectory arm;
    arm.jointNames = {"arm_1_joint", "arm_4_joint"};
    arm.times = {t0, t1};
    arm.points = {{arm1From, 1.0}, {arm1To, 1.2}};
    return arm;
}

/// Drive 0-2 s to (0.4, 0, 0); pick 2-4 s (arm_1 0.2 → 0.6, grasp at 3 s); drive 4-6 s to
/// (0, 0.9, pi/2) with arm_1 turning 0.6 → 1.0; place 6-8 s, released on table-2 at 7 s.
ExecutionRecord record() {
    ExecutionRecord r;
    r.initialBase = {0, 0, 0};
    r.trajectories.push_back(driveFrom(0, 2, {0, 0, 0}, {0.4, 0, 0}));
    ActionTrajectory pick;
    pick.action = "(pick cube1 table-1 robot p0 b1)";
    pick.startTime = 2;
    pick.endTime = 4;
    pick.arm = armFrom(2, 4, 0.2, 0.6);
    pick.attachments.push_back({3.0, "cube1", "robot", {}, 0.0});
    r.trajectories.push_back(pick);
    ActionTrajectory carry = driveFrom(4, 6, {0.4, 0, 0}, {0, 0.9, kPi / 2});
    carry.arm = armFrom(4, 6, 0.6, 1.0);
    r.trajectories.push_back(carry);
    ActionTrajectory place;
    place.action = "(place cube1 table-2 robot p1 b2)";
    place.startTime = 6;
    place.endTime = 8;
    place.attachments.push_back({7.0, "cube1", "table-2", {0.05, 1.6, 0.745}, 0.3});
    r.trajectories.push_back(place);
    r.iterations.push_back({});
    r.iterations.back().index = 1;
    r.iterations.back().learned = {"(block sphere1 cube1)"};
    for (auto& a : r.trajectories)
        a.iteration = 1;
    return r;
}

Eigen::Isometry3d graspAt(const robot::RobotModel& model, const Eigen::VectorXd& q) {
    robot::KinematicsData kin(model);
    robot::forwardKinematics(model, kin, q);
    return kin.world_T_frame[std::size_t(model.graspFrame())];
}

bool contains(const std::vector<world::EntityId>& v, world::EntityId id) {
    return std::ranges::find(v, id) != v.end();
}

TEST(Replay, StartIsTheWorldAndTheRecordsInitialBase) {
    const Fixture f = load();
    ASSERT_TRUE(f.model);
    const ExecutionRecord r = record();
    const ReplayState s = replayAt(r, f.doc.scene, f.doc.robot, f.model.get(), 0.0);
    ASSERT_EQ(s.q.size(), f.model->nq());
    EXPECT_TRUE(s.q.isApprox(robot::startConfiguration(*f.model, 0, 0, 0, f.doc.robot.armPose)));
    EXPECT_EQ(s.action, 0);
    EXPECT_TRUE(s.moved.empty());
    EXPECT_TRUE(s.held.empty());
    EXPECT_TRUE(s.blocks.empty()); // learned in iteration 1, known once its motions end (8 s)
    const world::Entity* cube = s.scene.find(f.cube);
    ASSERT_NE(cube, nullptr);
    EXPECT_EQ(cube->parent, f.table1);
    EXPECT_TRUE(s.scene.globalPose(f.cube).isApprox(f.doc.scene.globalPose(f.cube)));
}

TEST(Replay, MidActionInterpolatesBaseAndArm) {
    const Fixture f = load();
    ASSERT_TRUE(f.model);
    const Replay replay(std::make_shared<const ExecutionRecord>(record()), f.doc.scene, f.doc.robot,
                        f.model);
    EXPECT_DOUBLE_EQ(replay.duration(), 8.0);
    EXPECT_EQ(replay.actionStarts(), (std::vector<double>{0, 2, 4, 6}));
    const ReplayState drive = replay.at(1.0);
    EXPECT_EQ(drive.action, 0);
    EXPECT_NEAR(drive.q[robot::tiago::kBaseX], 0.2, 1e-12);
    EXPECT_NEAR(drive.q[robot::tiago::kBaseY], 0.0, 1e-12);
    const ReplayState pick = replay.at(2.5);
    EXPECT_EQ(pick.action, 1);
    EXPECT_NEAR(pick.q[robot::tiago::kBaseX], 0.4, 1e-12); // the drive holds its last sample
    EXPECT_NEAR(pick.q[robot::tiago::kArm1], 0.3, 1e-12);
    EXPECT_NEAR(pick.q[robot::tiago::kArm1 + 3], 1.05, 1e-12);
    EXPECT_TRUE(pick.moved.empty()); // the grasp is at 3 s
    const ReplayState turning = replay.at(5.0);
    EXPECT_NEAR(turning.q[robot::tiago::kBaseYaw], kPi / 4, 1e-12);
    EXPECT_NEAR(turning.q[robot::tiago::kArm1], 0.8, 1e-12);
}

TEST(Replay, AHeldItemFollowsTheGripper) {
    const Fixture f = load();
    ASSERT_TRUE(f.model);
    const Replay replay(std::make_shared<const ExecutionRecord>(record()), f.doc.scene, f.doc.robot,
                        f.model);
    // At the grasp the item is where it stood; from then on it keeps its pose in the grasp
    // frame while base and arm move.
    const ReplayState grasped = replay.at(3.0);
    EXPECT_TRUE(grasped.scene.globalPose(f.cube).isApprox(f.doc.scene.globalPose(f.cube), 1e-9));
    const Eigen::Isometry3d grasp_T_item =
        graspAt(*f.model, grasped.q).inverse() * grasped.scene.globalPose(f.cube).isometry();
    for (double t : {3.5, 4.0, 5.0, 6.5}) {
        SCOPED_TRACE(t);
        const ReplayState s = replay.at(t);
        EXPECT_TRUE(contains(s.held, f.cube));
        EXPECT_TRUE(contains(s.moved, f.cube));
        EXPECT_EQ(s.scene.find(f.cube)->parent, world::kWorld);
        const Eigen::Isometry3d now =
            graspAt(*f.model, s.q).inverse() * s.scene.globalPose(f.cube).isometry();
        EXPECT_TRUE(now.isApprox(grasp_T_item, 1e-9));
    }
    const Eigen::Vector3d start = f.doc.scene.globalPose(f.cube).position;
    const Eigen::Vector3d carried = replay.at(5.0).scene.globalPose(f.cube).position;
    EXPECT_GT((carried - start).norm(), 0.2) << "the base moved: so does the item";
}

TEST(Replay, EndRestsTheItemOnTheRecordedSupport) {
    const Fixture f = load();
    ASSERT_TRUE(f.model);
    const ExecutionRecord r = record();
    const ReplayState end = replayAt(r, f.doc.scene, f.doc.robot, f.model.get(), recordEnd(r));
    EXPECT_EQ(end.action, 3);
    EXPECT_TRUE(end.held.empty());
    EXPECT_EQ(end.moved, std::vector<world::EntityId>{f.cube});
    const world::Entity* cube = end.scene.find(f.cube);
    ASSERT_NE(cube, nullptr);
    EXPECT_EQ(cube->parent, f.table2);
    EXPECT_EQ(cube->parentSurface, "top");
    const geometry::Pose pose = end.scene.globalPose(f.cube);
    EXPECT_TRUE(pose.isApprox(geometry::Pose::fromXyzYaw(0.05, 1.6, 0.745, 0.3), 1e-9));
    // The other items did not move; the block fact is known once iteration 1's motions ended.
    const auto sphere = *f.doc.scene.idOf("sphere1");
    EXPECT_TRUE(end.scene.globalPose(sphere).isApprox(f.doc.scene.globalPose(sphere)));
    EXPECT_EQ(end.blocks,
              (std::vector<std::pair<world::EntityId, world::EntityId>>{{sphere, f.cube}}));
    // Past the end nothing changes.
    const ReplayState later = replayAt(r, f.doc.scene, f.doc.robot, f.model.get(), 100.0);
    EXPECT_TRUE(later.q.isApprox(end.q));
    EXPECT_TRUE(later.scene.globalPose(f.cube).isApprox(pose));
}

TEST(Replay, ItemsAreFoundByTheirPddlNameAndUnknownOnesAreCounted) {
    Fixture f = load();
    ASSERT_TRUE(f.model);
    // The loop calls "Cube 1" cube_1; the record names it so.
    ASSERT_TRUE(f.doc.scene.rename(f.cube, "Cube 1").has_value());
    ExecutionRecord r = record();
    for (auto& a : r.trajectories)
        for (auto& ev : a.attachments)
            ev.item = "cube_1";
    r.trajectories[3].attachments.push_back({7.5, "ghost", "table-2", {0, 0, 0}, 0.0});
    const Replay replay(std::make_shared<const ExecutionRecord>(r), f.doc.scene, f.doc.robot,
                        f.model);
    EXPECT_EQ(replay.entityOf("cube_1"), f.cube);
    EXPECT_EQ(replay.entityOf("Cube 1"), f.cube);
    EXPECT_EQ(replay.unknownItems(), 1);
    EXPECT_EQ(replay.at(8.0).scene.find(f.cube)->parent, f.table2);
}

TEST(Replay, WithoutARobotModelTheBaseMovesAndHeldItemsWait) {
    const Fixture f = load();
    const ExecutionRecord r = record();
    const ReplayState s = replayAt(r, f.doc.scene, f.doc.robot, nullptr, 5.0);
    ASSERT_EQ(s.q.size(), 3);
    EXPECT_NEAR(s.q[0], 0.2, 1e-12);
    EXPECT_NEAR(s.q[1], 0.45, 1e-12);
    EXPECT_TRUE(contains(s.held, f.cube));
    EXPECT_TRUE(s.scene.globalPose(f.cube).isApprox(f.doc.scene.globalPose(f.cube), 1e-9));
    const ReplayState end = replayAt(r, f.doc.scene, f.doc.robot, nullptr, 8.0);
    EXPECT_EQ(end.scene.find(f.cube)->parent, f.table2);
}

} // namespace
} // namespace ts::tamp
