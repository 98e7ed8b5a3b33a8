// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "collision/collision_world.h"
#include "common.h"
#include "ik/ik_solver.h"
#include "ik/robot_collision.h"

using namespace ts;
using namespace ts::ik;
namespace tiago = ts::robot::tiago;

namespace {

RobotCollisionOptions tiagoOptions() {
    RobotCollisionOptions o;
    o.checkedPairs = tiago::selfCollisionPairs();
    return o;
}

// The arm folded into the body: swung to the front, elbow bent fully, so the gripper
// comes down into the base and the fixed torso.
Eigen::VectorXd foldedIntoTorso() {
    Eigen::VectorXd q = test::named("home");
    q[tiago::kTorso] = 0.0;
    q[tiago::kArm1] = 1.5;
    q[tiago::kArm1 + 1] = 0.0;
    q[tiago::kArm1 + 2] = 0.0;
    q[tiago::kArm1 + 3] = 2.3;
    q[tiago::kArm1 + 4] = 0.0;
    q[tiago::kArm1 + 5] = 0.0;
    q[tiago::kArm7] = 0.0;
    return q;
}

} // namespace

TEST(RobotCollision, SelfCollisionAtNamedPoses) {
    collision::CollisionWorld world;
    RobotCollision robot(test::tiago(), world, tiagoOptions());
    EXPECT_GT(world.size(), 20u);
    for (const char* name : {"home", "unfold_arm", "reach_max", "prepare_grasp", "offer",
                             "carry_high", "carry_tuck", "carry_side", "zero"}) {
        SCOPED_TRACE(name);
        robot.setConfiguration(test::named(name));
        const auto contacts = robot.selfContacts();
        for (const auto& [a, b] : contacts)
            ADD_FAILURE() << "self contact " << test::tiago()->link(a).name << " / "
                          << test::tiago()->link(b).name;
    }
    robot.setConfiguration(foldedIntoTorso());
    EXPECT_TRUE(robot.selfCollision());
}

TEST(RobotCollision, DefaultPairsSkipRigidAndAdjacentLinks) {
    collision::CollisionWorld world;
    RobotCollision robot(test::tiago(), world);
    const auto& m = *test::tiago();
    EXPECT_FALSE(robot.pairChecked(*m.frame("base_link"), *m.frame("torso_fixed_link")));
    EXPECT_FALSE(robot.pairChecked(*m.frame("arm_3_link"), *m.frame("arm_4_link")));
    EXPECT_TRUE(robot.pairChecked(*m.frame("arm_5_link"), *m.frame("torso_lift_link")));
}

TEST(RobotCollision, SceneContactsAndDistances) {
    collision::CollisionWorld world;
    RobotCollision robot(test::tiago(), world, tiagoOptions());
    const Eigen::VectorXd home = test::named("home");
    robot.setConfiguration(home);
    EXPECT_FALSE(robot.sceneCollision());
    // A wall 5 cm in front of the base cylinder (r 0.27).
    collision::ObjectInfo info;
    info.name = "wall";
    info.owner = 99;
    world.add(geometry::Box{Eigen::Vector3d(0.1, 2, 1)}, geometry::Pose::fromXyz(0.37, 0, 0.5),
              info);
    robot.setConfiguration(home);
    EXPECT_FALSE(robot.sceneCollision());
    std::vector<LinkContact> contacts;
    robot.distances(robot.kinematics(), 0.1, {}, contacts);
    bool sawBase = false;
    for (const auto& c : contacts) {
        if (c.otherLink >= 0) continue;
        EXPECT_EQ(c.obstacle, 99u);
        if (test::tiago()->link(c.link).name == "base_link") {
            sawBase = true;
            EXPECT_NEAR(c.distance, 0.05, 1e-4);
            EXPECT_NEAR(c.normal.x(), 1.0, 1e-3);
        }
    }
    EXPECT_TRUE(sawBase);
    EXPECT_EQ(robot.obstacleName(99), "wall");
    Eigen::VectorXd q = home;
    tiago::setBase(q, 0.1, 0, 0);
    robot.setConfiguration(q);
    EXPECT_TRUE(robot.sceneCollision());
    EXPECT_EQ(robot.collidingObstacles(), std::vector<ObstacleKey>{99});
}

TEST(RobotCollision, AttachedObjectMovesWithTheGripper) {
    collision::CollisionWorld world;
    RobotCollision robot(test::tiago(), world, tiagoOptions());
    const auto& m = *test::tiago();
    Eigen::VectorXd q = test::named("offer");
    robot.setConfiguration(q);
    // A 4 cm cube held 3 cm inside the grasp frame: it overlaps the fingers, which is allowed.
    Eigen::Isometry3d grasp_T_obj = Eigen::Isometry3d::Identity();
    grasp_T_obj.translation() = Eigen::Vector3d(0.03, 0, 0);
    const auto id = robot.attach(geometry::Box{Eigen::Vector3d::Constant(0.04)}, m.graspFrame(),
                                 grasp_T_obj, 5, "cube");
    EXPECT_FALSE(robot.selfCollision());
    EXPECT_FALSE(robot.sceneCollision());
    q[tiago::kBaseX] = 1.0;
    q[tiago::kArm1] += 0.3;
    robot.setConfiguration(q);
    const Eigen::Isometry3d expected =
        robot.kinematics().world_T_frame[std::size_t(m.graspFrame())] * grasp_T_obj;
    EXPECT_TRUE(world.pose(id).isometry().isApprox(expected, 1e-9));
    // The held cube hits an obstacle placed at it.
    collision::ObjectInfo info;
    info.owner = 3;
    info.name = "post";
    world.add(geometry::Cylinder{0.05, 2.0}, geometry::Pose(expected.translation()), info);
    EXPECT_TRUE(robot.sceneCollision());
    robot.detach();
    EXPECT_FALSE(world.contains(id));
}

TEST(RobotCollision, CollisionAwareIkAroundAPost) {
    const auto& model = test::tiago();
    collision::CollisionWorld world;
    RobotCollision robot(model, world, tiagoOptions());
    core::Rng rng(21);
    std::printf("seed 21\n");
    robot::KinematicsData kin(*model);
    const Eigen::VectorXd goal = test::named("offer");
    robot::forwardKinematics(*model, kin, goal);
    const Eigen::Isometry3d target = kin.world_T_frame[std::size_t(model->graspFrame())];
    IkOptions o;
    o.timeBudget = 0.3;
    IkSolver solver(model, o);
    IkRequest request;
    request.world_T_target = target;
    request.seed = test::named("home");
    const IkResult plain = solver.solve(request, rng);
    ASSERT_TRUE(plain.ok());
    robot::forwardKinematics(*model, kin, plain.q);
    const Eigen::Vector3d elbow =
        kin.world_T_frame[std::size_t(*model->frame("arm_4_link"))].translation();
    collision::ObjectInfo info;
    info.owner = 12;
    info.name = "post";
    world.add(geometry::Cylinder{0.03, 0.1}, geometry::Pose(elbow), info);
    request.seed = plain.q;
    const IkResult r = solver.solve(request, rng, &robot);
    ASSERT_TRUE(r.ok()) << r.describe(&robot);
    robot.setConfiguration(r.q);
    EXPECT_FALSE(robot.sceneCollision());
    EXPECT_FALSE(robot.selfCollision());
}
