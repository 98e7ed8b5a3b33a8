// SPDX-License-Identifier: Apache-2.0
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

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

// The default options (the model's checked pairs, tiago.md section 5) as the TAMP backend
// uses them: every named and carrying configuration is free, also with the base elsewhere,
// and the folded arm is not.
TEST(RobotCollision, DefaultPairsAcceptEveryNamedAndCarryingConfiguration) {
    collision::CollisionWorld world;
    RobotCollision robot(test::tiago(), world);
    const auto& m = *test::tiago();
    ASSERT_FALSE(m.selfCollisionPairs().empty());
    for (const auto& named : m.namedConfigurations())
        for (const double yaw : {0.0, 2.0}) {
            SCOPED_TRACE(named.name);
            Eigen::VectorXd q = named.q;
            tiago::setBase(q, 1.5, -0.5, yaw);
            robot.setConfiguration(q);
            for (const auto& [a, b] : robot.selfContacts())
                ADD_FAILURE() << "self contact " << m.link(a).name << " / " << m.link(b).name;
        }
    for (auto name : tiago::kCarryConfigurations) {
        SCOPED_TRACE(std::string(name));
        auto q = m.namedConfiguration(name);
        ASSERT_TRUE(q);
        robot.setConfiguration(*q);
        EXPECT_FALSE(robot.selfCollision());
        // The IK's view agrees: no robot-robot pair below zero distance.
        std::vector<LinkContact> contacts;
        robot.distances(robot.kinematics(), 0.0, {}, contacts);
        for (const auto& c : contacts)
            EXPECT_LT(c.otherLink, 0) << m.link(c.link).name << " / " << m.link(c.otherLink).name;
    }
    robot.setConfiguration(foldedIntoTorso());
    EXPECT_TRUE(robot.selfCollision());
    const auto folded = robot.selfContacts();
    EXPECT_FALSE(folded.empty());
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

namespace {

// A robot in the standard URDF vocabulary (no <capsule>): box, cylinder, sphere and a mesh
// link, plus elements other robots' descriptions carry that we do not support.
const char* kMeshRobot = R"(<?xml version="1.0"?>
<robot name="meshbot">
  <link name="base"><collision><geometry><box size="0.4 0.4 0.1"/></geometry></collision></link>
  <link name="mast">
    <collision><origin xyz="0 0 0.3"/><geometry><cylinder radius="0.05" length="0.6"/></geometry></collision>
  </link>
  <link name="head"><collision><geometry><sphere radius="0.08"/></geometry></collision></link>
  <link name="paddle">
    <visual><geometry><mesh filename="package://meshbot/meshes/paddle.obj"/></geometry></visual>
    <collision><geometry><mesh filename="package://meshbot/meshes/paddle.obj" scale="1 1 2"/></geometry></collision>
    <collision><geometry><cone radius="0.1" length="0.2"/></geometry></collision>
  </link>
  <joint name="lift" type="prismatic"><parent link="base"/><child link="mast"/>
    <origin xyz="0 0 0.05"/><axis xyz="0 0 1"/><limit lower="0" upper="0.3" velocity="0.1" effort="1"/></joint>
  <joint name="neck" type="fixed"><parent link="mast"/><child link="head"/><origin xyz="0 0 0.7"/></joint>
  <joint name="swing" type="revolute"><parent link="mast"/><child link="paddle"/>
    <origin xyz="0 0 0.4"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <gazebo reference="base"><material>Gazebo/Grey</material></gazebo>
  <transmission name="t"/>
</robot>
)";

} // namespace

TEST(RobotCollision, StandardUrdfWithMeshLoads) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("ts_meshbot_" + std::to_string(::getpid()));
    fs::create_directories(dir / "meshes");
    {
        // A 0.2 x 0.1 x 0.05 slab centred 0.3 m out along x (the paddle's blade).
        std::ofstream obj(dir / "meshes" / "paddle.obj");
        for (double x : {0.2, 0.4})
            for (double y : {-0.05, 0.05})
                for (double z : {-0.025, 0.025})
                    obj << "v " << x << " " << y << " " << z << "\n";
        obj << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
        std::ofstream urdf(dir / "meshbot.urdf");
        urdf << kMeshRobot;
    }
    std::vector<std::string> logged;
    core::LogSink log([&](core::LogLevel, std::string_view m) { logged.emplace_back(m); });
    auto urdf = robot::loadUrdf((dir / "meshbot.urdf").string(), log);
    ASSERT_TRUE(urdf) << urdf.error().format();
    // <cone> is reported and left out; <gazebo>/<transmission> are skipped quietly.
    ASSERT_EQ(urdf->warnings.size(), 1u);
    EXPECT_NE(urdf->warnings[0].find("cone"), std::string::npos) << urdf->warnings[0];
    EXPECT_NE(urdf->warnings[0].find("meshbot.urdf:11"), std::string::npos) << urdf->warnings[0];
    auto model = robot::RobotModel::build(*urdf);
    ASSERT_TRUE(model) << model.error().format();
    const auto paddle = (*model)->frame("paddle");
    ASSERT_TRUE(paddle);
    ASSERT_EQ((*model)->link(*paddle).collisions.size(), 1u);
    const auto* mesh = std::get_if<robot::Mesh>(&(*model)->link(*paddle).collisions[0].geometry);
    ASSERT_NE(mesh, nullptr);
    EXPECT_FALSE(mesh->path.empty());

    collision::CollisionWorld world;
    RobotCollision robot(*model, world, {}, log);
    ASSERT_EQ(robot.objectsOf(*paddle).size(), 1u);
    EXPECT_EQ(world.size(), 4u);
    // The blade (scaled x2 in z: 0.2 .. 0.4 m out, 0.1 m tall) at swing 0 and at swing pi/2.
    Eigen::VectorXd q = (*model)->neutral();
    robot.setConfiguration(q);
    const collision::ObjectId blade = robot.objectsOf(*paddle).front();
    const geometry::Aabb box = world.aabb(blade);
    EXPECT_NEAR(box.min.x(), 0.2, 1e-6);
    EXPECT_NEAR(box.max.x(), 0.4, 1e-6);
    EXPECT_NEAR(box.max.z() - box.min.z(), 0.1, 1e-6);
    EXPECT_NEAR(box.max.z(), 0.45 + 0.05, 1e-6);
    collision::ObjectInfo info;
    info.owner = 77;
    info.name = "post";
    const auto post = world.add(geometry::Box{Eigen::Vector3d(0.05, 0.05, 1.0)},
                                geometry::Pose(Eigen::Vector3d(0.3, 0.0, 0.5)), info);
    EXPECT_TRUE(robot.sceneCollision());
    EXPECT_EQ(robot.collidingObstacles(), std::vector<ObstacleKey>{77});
    q[*(*model)->qIndex("swing")] = M_PI / 2;
    robot.setConfiguration(q);
    EXPECT_FALSE(robot.sceneCollision());
    // Distance from the swung blade (y 0.2 .. 0.4, x +-0.05) to the post (x 0.275 .. 0.325).
    std::vector<LinkContact> contacts;
    robot.distances(robot.kinematics(), 1.0, {}, contacts);
    bool found = false;
    for (const auto& c : contacts)
        if (c.link == *paddle && c.obstacle == 77) {
            found = true;
            EXPECT_NEAR(c.distance, std::hypot(0.275 - 0.05, 0.2 - 0.025), 1e-5);
        }
    EXPECT_TRUE(found);
    world.remove(post);
    std::error_code ec;
    fs::remove_all(dir, ec);
}
