// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "collision/collision_world.h"
#include "motion/arm_planner.h"
#include "motion/robot_validity.h"
#include "robot/tiago.h"

namespace ts::motion {
namespace {

namespace tiago = robot::tiago;

class RobotValidityTest : public ::testing::Test {
protected:
    void SetUp() override {
        auto model = tiago::loadTiago(TS_SOURCE_DIR "/assets/tiago/tiago.urdf");
        ASSERT_TRUE(model) << model.error().format();
        model_ = *model;
        auto carry = model_->namedConfiguration("carry_high");
        ASSERT_TRUE(carry) << carry.error().format();
        carry_ = *carry;
        tiago::setBase(carry_, 0.0, 0.0, 0.0);
        auto v = RobotValidity::create(
            model_, world_, carry_,
            std::vector<int>(tiago::kArmTorsoIndices.begin(), tiago::kArmTorsoIndices.end()));
        ASSERT_TRUE(v) << v.error().format();
        validity_ = std::move(*v);
    }

    robot::RobotModelPtr model_;
    collision::CollisionWorld world_;
    Eigen::VectorXd carry_;
    std::unique_ptr<RobotValidity> validity_;
};

TEST_F(RobotValidityTest, NamedConfigurationsAreFreeOfSelfCollision) {
    EXPECT_GT(validity_->robotObjectCount(), 5u);
    for (const char* name : {"carry_high", "carry_tuck", "carry_side", "home", "unfold_arm"}) {
        auto q = model_->namedConfiguration(name);
        ASSERT_TRUE(q);
        const auto planned = validity_->plannedPart(*q);
        EXPECT_TRUE(validity_->valid(planned)) << name << ": " << [&] {
            auto why = validity_->explain(planned);
            return why ? why->first + " / " + why->second : std::string("?");
        }();
    }
}

TEST_F(RobotValidityTest, ReportsTheCollidingPairWithAnObstacle) {
    // A slab around the gripper at the carrying configuration.
    robot::KinematicsData kin(*model_);
    robot::forwardKinematics(*model_, kin, carry_);
    const auto grasp = model_->frame(tiago::kGraspFrame);
    ASSERT_TRUE(grasp);
    const Eigen::Vector3d p = kin.world_T_frame[std::size_t(*grasp)].translation();
    collision::ObjectInfo info;
    info.name = "shelf-board";
    const auto board = world_.add(geometry::Box{Eigen::Vector3d(0.3, 0.3, 0.3)},
                                  geometry::Pose(Eigen::Vector3d(p)), info);
    const auto q = validity_->plannedPart(carry_);
    EXPECT_FALSE(validity_->valid(q));
    const auto why = validity_->explain(q);
    ASSERT_TRUE(why);
    EXPECT_EQ(why->second, "shelf-board");

    // The planner reports it as an invalid start, with the pair.
    ArmPlanner planner(validity_->jointSpace(), *validity_);
    ArmPlanRequest req;
    req.start = q;
    req.goals = {validity_->plannedPart(*model_->namedConfiguration("home"))};
    const ArmPlan plan = planner.plan(req);
    EXPECT_EQ(plan.status, ArmPlanStatus::StartInvalid);
    ASSERT_TRUE(plan.collision);
    EXPECT_EQ(plan.collision->second, "shelf-board");

    // Blacklisted, the board no longer counts.
    validity_->setBlacklist({board});
    EXPECT_TRUE(validity_->valid(q));
}

TEST_F(RobotValidityTest, AttachedObjectCollidesWithTheSceneButNotTheFingers) {
    const auto grasp = model_->frame(tiago::kGraspFrame);
    ASSERT_TRUE(grasp);
    std::vector<robot::FrameId> fingers;
    for (const char* n : {"gripper_left_finger_link", "gripper_right_finger_link"})
        if (auto f = model_->findFrame(n)) fingers.push_back(*f);
    validity_->attach(geometry::Box{Eigen::Vector3d(0.05, 0.05, 0.05)}, *grasp, geometry::Pose(),
                      "cube1", fingers);
    const auto q = validity_->plannedPart(carry_);
    EXPECT_TRUE(validity_->valid(q)) << [&] {
        auto why = validity_->explain(q);
        return why ? why->first + " / " + why->second : std::string("?");
    }();
    // A thin plate that only the held cube reaches: 10 cm past the grasp point... placed where
    // the cube is, it must make the configuration invalid and name the cube.
    robot::KinematicsData kin(*model_);
    robot::forwardKinematics(*model_, kin, carry_);
    const Eigen::Isometry3d world_T_grasp = kin.world_T_frame[std::size_t(*grasp)];
    collision::ObjectInfo info;
    info.name = "vase";
    world_.add(geometry::Sphere{0.012},
               geometry::Pose(Eigen::Vector3d(world_T_grasp.translation())), info);
    EXPECT_FALSE(validity_->valid(q));
    const auto why = validity_->explain(q);
    ASSERT_TRUE(why);
    EXPECT_EQ(why->second, "vase");
    validity_->detach();
}

TEST_F(RobotValidityTest, PlansBetweenCarryingConfigurations) {
    ArmPlanner planner(validity_->jointSpace(), *validity_, 0.02);
    ArmPlanRequest req;
    req.start = validity_->plannedPart(carry_);
    req.goals = {validity_->plannedPart(*model_->namedConfiguration("unfold_arm"))};
    req.seed = 3;
    const ArmPlan plan = planner.plan(req);
    ASSERT_TRUE(plan.solved()) << plan.message;
    MotionChecker dense(planner.space(), *validity_, 0.005);
    EXPECT_TRUE(dense.pathValid(plan.path));
    EXPECT_LE(plan.trajectory.peakVelocityRatio(planner.space().maxVelocity), 1.0 + 1e-6);
}

} // namespace
} // namespace ts::motion
