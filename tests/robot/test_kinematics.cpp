// SPDX-License-Identifier: Apache-2.0
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "robot/robot_model.h"
#include "robot/tiago.h"

using namespace ts;
using namespace ts::robot;

namespace {

const RobotModelPtr& tiagoModel() {
    static RobotModelPtr model = [] {
        auto m = tiago::loadTiago(std::string(TS_SOURCE_DIR) + "/assets/tiago/tiago.urdf");
        if (!m) {
            std::fprintf(stderr, "%s\n", m.error().format().c_str());
            std::abort();
        }
        return *m;
    }();
    return model;
}

struct Anchor {
    const char* frame;
    double x, y, z;
    double qx, qy, qz, qw;
};

void expectAnchors(const Eigen::VectorXd& q, std::initializer_list<Anchor> anchors) {
    const RobotModel& model = *tiagoModel();
    KinematicsData data(model);
    forwardKinematics(model, data, q);
    for (const Anchor& a : anchors) {
        SCOPED_TRACE(a.frame);
        const FrameId f = *model.frame(a.frame);
        const Eigen::Isometry3d& T = data.world_T_frame[std::size_t(f)];
        EXPECT_NEAR(T.translation().x(), a.x, 1e-4);
        EXPECT_NEAR(T.translation().y(), a.y, 1e-4);
        EXPECT_NEAR(T.translation().z(), a.z, 1e-4);
        Eigen::Quaterniond qt(T.linear());
        if (qt.w() < 0) qt.coeffs() *= -1;
        // Sign ambiguity at w = 0: compare up to sign.
        const Eigen::Vector4d got = qt.coeffs(), want(a.qx, a.qy, a.qz, a.qw);
        const double err = std::min((got - want).norm(), (got + want).norm());
        EXPECT_LT(err, 2e-4) << "quaternion " << got.transpose();
    }
}

Eigen::VectorXd named(const char* name) {
    return *tiagoModel()->namedConfiguration(name);
}

} // namespace

TEST(TiagoModel, Layout) {
    const RobotModel& m = *tiagoModel();
    EXPECT_EQ(m.nq(), tiago::kNq);
    EXPECT_EQ(*m.qIndex("arm_1_joint"), tiago::kArm1);
    EXPECT_EQ(*m.qIndex("head_2_joint"), tiago::kHead2);
    EXPECT_EQ(m.graspFrame(), *m.frame("gripper_grasping_frame"));
    EXPECT_TRUE(std::isinf(m.lowerLimits()[tiago::kBaseX]));
    EXPECT_DOUBLE_EQ(m.upperLimits()[tiago::kTorso], 0.35);
    EXPECT_DOUBLE_EQ(m.velocityLimits()[tiago::kArm1 + 2], 2.35);
    auto missing = m.frame("gripper_grasp_frame");
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.error().message.find("gripper_grasping_frame"), std::string::npos);
    EXPECT_FALSE(m.namedConfiguration("nope"));
    for (auto name : tiago::kCarryConfigurations)
        EXPECT_TRUE(m.namedConfiguration(name));
}

TEST(TiagoFk, AllZero) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(tiago::kNq);
    expectAnchors(q, {
                         {"torso_lift_link", -0.0620, 0.0000, 0.8885, 0, 0, 0, 1},
                         {"arm_1_link", 0.0930, 0.0140, 0.7375, 0, 0, -0.7071, 0.7071},
                         {"arm_2_link", 0.1125, -0.1110, 0.7065, 0.5, -0.5, -0.5, 0.5},
                         {"arm_3_link", 0.1140, -0.2005, 0.7065, -0.5, -0.5, -0.5, 0.5},
                         {"arm_4_link", 0.0871, -0.4225, 0.6865, 0.5, 0.5, 0.5, 0.5},
                         {"arm_5_link", 0.1141, -0.5845, 0.7065, 0.7071, 0, 0, 0.7071},
                         {"arm_6_link", 0.1141, -0.7345, 0.7065, 0, 0, -0.7071, 0.7071},
                         {"arm_7_link", 0.1141, -0.7345, 0.7065, 0.7071, 0, 0, 0.7071},
                         {"arm_tool_link", 0.1141, -0.7805, 0.7065, 0, 0, -0.7071, 0.7071},
                         {"wrist_ft_tool_link", 0.1141, -0.8011, 0.7065, 0, 0, -0.7071, 0.7071},
                         {"gripper_link", 0.1141, -0.8111, 0.7065, -0.5, 0.5, 0.5, 0.5},
                         {"gripper_grasping_frame", 0.1141, -0.9311, 0.7065, 0.5, -0.5, -0.5, 0.5},
                         {"right_fingertip", 0.1141, -1.0299, 0.7065, -0.5, 0.5, 0.5, 0.5},
                         {"left_fingertip", 0.1141, -1.0299, 0.7065, -0.5, 0.5, 0.5, 0.5},
                         {"head_2_link", 0.1250, 0.0000, 0.9865, 0.7071, 0, 0, 0.7071},
                         {"head_front_camera_link", 0.2158, 0.0000, 1.0665, 0, 0, 0, 1},
                     });
}

TEST(TiagoFk, Home) {
    expectAnchors(
        named("home"),
        {
            {"torso_lift_link", -0.0620, 0.0000, 1.0385, 0, 0, 0, 1},
            {"arm_1_link", 0.0930, 0.0140, 0.8875, 0, 0, -0.6330, 0.7742},
            {"arm_2_link", 0.1370, -0.1046, 0.8565, 0.7070, -0.0109, -0.6908, 0.1511},
            {"arm_3_link", 0.1425, -0.1244, 0.7694, -0.0636, -0.0960, -0.7024, 0.7024},
            {"arm_4_link", 0.1258, -0.1548, 0.5475, -0.4537, 0.5210, -0.4720, 0.5476},
            {"arm_5_link", 0.1517, 0.0085, 0.5520, -0.4497, -0.4761, -0.5432, 0.5254},
            {"arm_6_link", 0.1500, 0.1570, 0.5734, 0.6908, 0.0218, 0.7225, 0.0190},
            {"arm_7_link", 0.1500, 0.1570, 0.5734, -0.0046, -0.0363, -0.7052, 0.7080},
            {"arm_tool_link", 0.1479, 0.1596, 0.6192, 0.6908, 0.0218, 0.7225, 0.0190},
            {"wrist_ft_tool_link", 0.1470, 0.1608, 0.6398, 0.6908, 0.0218, 0.7225, 0.0190},
            {"gripper_link", 0.1466, 0.1614, 0.6497, -0.0020, 0.9993, -0.0289, 0.0224},
            {"gripper_grasping_frame", 0.1412, 0.1683, 0.7694, -0.5019, -0.5263, -0.4954, 0.4750},
            {"right_fingertip", 0.1367, 0.1740, 0.8680, -0.0020, 0.9993, -0.0289, 0.0224},
            {"head_2_link", 0.1250, 0.0000, 1.1365, 0.7071, 0, 0, 0.7071},
            {"head_front_camera_link", 0.2158, 0.0000, 1.2165, 0, 0, 0, 1},
        });
}

TEST(TiagoFk, OtherAnchors) {
    expectAnchors(
        named("unfold_arm"),
        {{"arm_tool_link", 0.5135, -0.5333, 1.1106, 0.1589, -0.2806, -0.0359, 0.9459},
         {"gripper_grasping_frame", 0.6399, -0.5569, 1.1888, 0.7812, -0.2238, 0.1730, 0.5565}});
    expectAnchors(
        named("reach_max"),
        {{"arm_tool_link", 0.3852, -0.2149, 1.6572, -0.6042, -0.1992, -0.1842, 0.7492},
         {"gripper_grasping_frame", 0.5136, -0.2202, 1.7357, 0.1025, -0.2712, 0.0106, 0.9570}});
    expectAnchors(
        named("offer"),
        {{"arm_tool_link", 0.6728, 0.0582, 1.0094, -0.0030, -0.1396, 0.0175, 0.9900},
         {"gripper_grasping_frame", 0.8174, 0.0635, 1.0510, 0.6980, -0.0863, 0.1111, 0.7022}});
    Eigen::VectorXd q = named("home");
    q[tiago::kTorso] = 0.35;
    q[tiago::kHead1] = 0.5;
    q[tiago::kHead2] = -0.5;
    expectAnchors(
        q, {{"arm_tool_link", 0.1479, 0.1596, 0.8192, 0.6908, 0.0218, 0.7225, 0.0190},
            {"head_2_link", 0.1244, 0.0024, 1.3365, 0.6205, 0.3390, 0.0000, 0.7071},
            {"head_front_camera_link", 0.2280, 0.0590, 1.3632, -0.0612, 0.2397, 0.2397, 0.9388}});
    Eigen::VectorXd open = Eigen::VectorXd::Zero(tiago::kNq);
    open[tiago::kFingerRight] = open[tiago::kFingerLeft] = 0.045;
    expectAnchors(open, {{"right_fingertip", 0.1141, -1.0299, 0.6615, -0.5, 0.5, 0.5, 0.5},
                         {"left_fingertip", 0.1141, -1.0299, 0.7515, -0.5, 0.5, 0.5, 0.5}});
    Eigen::VectorXd based = named("home");
    tiago::setBase(based, 1.0, 2.0, M_PI / 2);
    expectAnchors(based,
                  {{"base_link", 1.0, 2.0, 0.0985, 0, 0, 0.7071, 0.7071},
                   {"arm_tool_link", 0.8404, 2.1479, 0.6192, -0.4730, -0.5039, -0.5243, 0.4974}});
}

TEST(TiagoFk, PartialChainMatchesFull) {
    const RobotModel& m = *tiagoModel();
    core::Rng rng(7);
    std::printf("seed 7\n");
    KinematicsData full(m), part(m);
    for (int trial = 0; trial < 50; ++trial) {
        Eigen::VectorXd q(m.nq());
        for (int i = 0; i < m.nq(); ++i) {
            const double lo = std::isfinite(m.lowerLimits()[i]) ? m.lowerLimits()[i] : -3;
            const double hi = std::isfinite(m.upperLimits()[i]) ? m.upperLimits()[i] : 3;
            q[i] = rng.uniform(lo, hi);
        }
        forwardKinematics(m, full, q);
        forwardKinematics(m, part, q, m.graspFrame());
        EXPECT_TRUE(full.world_T_frame[std::size_t(m.graspFrame())].isApprox(
            part.world_T_frame[std::size_t(m.graspFrame())], 1e-12));
    }
}

TEST(TiagoJacobian, MatchesFiniteDifferences) {
    const RobotModel& m = *tiagoModel();
    const std::uint64_t seed = 20261212;
    std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
    core::Rng rng(seed);
    KinematicsData data(m), plus(m), minus(m);
    const char* frames[] = {"gripper_grasping_frame", "arm_4_link", "head_front_camera_link",
                            "left_fingertip", "torso_lift_link"};
    Eigen::MatrixXd J(6, m.nq()), Jp(3, m.nq());
    for (int trial = 0; trial < 40; ++trial) {
        Eigen::VectorXd q(m.nq());
        for (int i = 0; i < m.nq(); ++i) {
            const double lo = std::isfinite(m.lowerLimits()[i]) ? m.lowerLimits()[i] : -3;
            const double hi = std::isfinite(m.upperLimits()[i]) ? m.upperLimits()[i] : 3;
            q[i] = rng.uniform(lo, hi);
        }
        forwardKinematics(m, data, q);
        for (const char* name : frames) {
            SCOPED_TRACE(name);
            const FrameId f = *m.frame(name);
            frameJacobian(m, data, f, J);
            const Eigen::Isometry3d T = data.world_T_frame[std::size_t(f)];
            const Eigen::Vector3d offset(0.03, -0.02, 0.05);
            const Eigen::Vector3d wp = T * offset;
            pointJacobian(m, data, f, wp, Jp);
            const double h = 1e-6;
            for (int i = 0; i < m.nq(); ++i) {
                Eigen::VectorXd qp = q, qm = q;
                qp[i] += h;
                qm[i] -= h;
                forwardKinematics(m, plus, qp);
                forwardKinematics(m, minus, qm);
                const auto& Tp = plus.world_T_frame[std::size_t(f)];
                const auto& Tm = minus.world_T_frame[std::size_t(f)];
                const Eigen::Vector3d v = (Tp.translation() - Tm.translation()) / (2 * h);
                const Eigen::Matrix3d dR = (Tp.linear() - Tm.linear()) / (2 * h);
                const Eigen::Matrix3d W = dR * T.linear().transpose(); // skew(omega)
                const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
                EXPECT_LT((J.col(i).head<3>() - v).norm(), 1e-6) << "column " << i;
                EXPECT_LT((J.col(i).tail<3>() - w).norm(), 1e-6) << "column " << i;
                const Eigen::Vector3d vp = (Tp * offset - Tm * offset) / (2 * h);
                EXPECT_LT((Jp.col(i) - vp).norm(), 1e-6) << "column " << i;
            }
        }
    }
}
