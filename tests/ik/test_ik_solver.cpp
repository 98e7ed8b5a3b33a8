// SPDX-License-Identifier: Apache-2.0
#include <cmath>

#include <gtest/gtest.h>

#include "common.h"
#include "ik/ik_solver.h"

using namespace ts;
using namespace ts::ik;
using robot::tiago::kArmTorsoIndices;

namespace {

Eigen::Isometry3d graspPose(const Eigen::VectorXd& q) {
    const auto& m = *test::tiago();
    robot::KinematicsData kin(m);
    robot::forwardKinematics(m, kin, q);
    return kin.world_T_frame[std::size_t(m.graspFrame())];
}

void checkPose(const Eigen::VectorXd& q, const Eigen::Isometry3d& target, double pos, double rot) {
    const Eigen::Isometry3d T = graspPose(q);
    EXPECT_LE((T.translation() - target.translation()).norm(), pos);
    EXPECT_LE(Eigen::AngleAxisd(T.linear().transpose() * target.linear()).angle(), rot);
}

// One box obstacle as a DistanceQuery: exact signed distance of each robot link's origin
// sphere would be too crude, so this uses the grasp-frame point and the wrist (arm_6 sphere).
class BoxObstacle : public DistanceQuery {
public:
    BoxObstacle(Eigen::Vector3d centre, Eigen::Vector3d half, ObstacleKey key)
        : c_(std::move(centre)), h_(std::move(half)), key_(key) {}
    void distances(const robot::KinematicsData& kin, double margin, std::span<const char>,
                   std::vector<LinkContact>& out) override {
        const auto& m = *test::tiago();
        for (const char* name : {"arm_6_link", "gripper_link", "arm_4_link"}) {
            const robot::FrameId f = *m.frame(name);
            const Eigen::Vector3d p = kin.world_T_frame[std::size_t(f)].translation();
            const double r = 0.05;
            // Signed distance from a point to the box, minus the sphere radius.
            const Eigen::Vector3d d = (p - c_).cwiseAbs() - h_;
            const double outside = d.cwiseMax(0.0).norm();
            const double inside = std::min(d.maxCoeff(), 0.0);
            const double sd = outside + inside - r;
            if (sd >= margin) continue;
            // Normal from the link towards the box: minus the gradient of the distance field.
            Eigen::Vector3d grad;
            const double h = 1e-6;
            for (int i = 0; i < 3; ++i) {
                Eigen::Vector3d pp = p, pm = p;
                pp[i] += h;
                pm[i] -= h;
                grad[i] = (field(pp) - field(pm)) / (2 * h);
            }
            LinkContact c;
            c.link = f;
            c.obstacle = key_;
            c.distance = sd;
            c.normal = -grad.normalized();
            c.pointOnLink = p + r * c.normal;
            c.pointOnOther = p + (sd + r) * c.normal;
            out.push_back(c);
        }
    }
    double field(const Eigen::Vector3d& p) const {
        const Eigen::Vector3d d = (p - c_).cwiseAbs() - h_;
        return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
    }

private:
    Eigen::Vector3d c_, h_;
    ObstacleKey key_;
};

} // namespace

TEST(IkSolver, ArmTorsoReachesRandomTargets) {
    const auto& model = test::tiago();
    const std::uint64_t seed = 11;
    std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
    core::Rng rng(seed), targets(seed + 1);
    // A generous budget: this test checks correctness, not speed (the bench measures that),
    // and sanitizer builds run several times slower.
    IkOptions options;
    options.timeBudget = 0.1;
    IkSolver solver(model, options);
    ASSERT_EQ(solver.activeJoints().size(), 8u);
    EXPECT_EQ(solver.activeJoints().front(), robot::tiago::kTorso);
    const Eigen::VectorXd home = test::named("home");
    int ok = 0;
    for (int k = 0; k < 60; ++k) {
        Eigen::VectorXd goal = home;
        for (int i : kArmTorsoIndices)
            goal[i] = targets.uniform(model->lowerLimits()[i], model->upperLimits()[i]);
        IkRequest request;
        request.world_T_target = graspPose(goal);
        request.seed = home;
        const IkResult r = solver.solve(request, rng);
        if (!r.ok()) continue;
        ++ok;
        checkPose(r.q, request.world_T_target, 1e-5, 1e-4);
        EXPECT_TRUE(model->withinLimits(r.q));
        // Joints outside the mode keep the seed's values.
        EXPECT_EQ(r.q[robot::tiago::kBaseX], home[robot::tiago::kBaseX]);
        EXPECT_EQ(r.q[robot::tiago::kHead1], home[robot::tiago::kHead1]);
    }
    EXPECT_GE(ok, 59);
}

// A later first attempt skips the caller's seed and the first restarts: the same target
// then gives other solutions (the executors compare a few and keep the nearest).
TEST(IkSolver, ALaterFirstAttemptFindsAnotherSolution) {
    const auto& model = test::tiago();
    core::Rng targets(21);
    std::printf("seed 21\n");
    IkOptions options;
    options.timeBudget = 0.1;
    IkSolver solver(model, options);
    const Eigen::VectorXd home = test::named("home");
    int compared = 0, different = 0;
    for (int k = 0; k < 20; ++k) {
        Eigen::VectorXd goal = home;
        for (int i : kArmTorsoIndices)
            goal[i] = targets.uniform(model->lowerLimits()[i], model->upperLimits()[i]);
        IkRequest request;
        request.world_T_target = graspPose(goal);
        request.seed = home;
        core::Rng rng(5);
        const IkResult first = solver.solve(request, rng);
        if (!first.ok()) continue;
        request.firstAttempt = first.attempts + 3;
        const IkResult later = solver.solve(request, rng);
        if (!later.ok()) continue;
        checkPose(later.q, request.world_T_target, 1e-5, 1e-4);
        EXPECT_TRUE(model->withinLimits(later.q));
        EXPECT_LE(later.attempts, options.maxAttempts);
        ++compared;
        if ((later.q - first.q).cwiseAbs().maxCoeff() > 1e-3) ++different;
    }
    EXPECT_GE(compared, 5);
    EXPECT_GT(different, compared / 2);
}

TEST(IkSolver, WholeBodyMovesTheBase) {
    const auto& model = test::tiago();
    core::Rng rng(3);
    std::printf("seed 3\n");
    Eigen::VectorXd goal = test::named("unfold_arm");
    robot::tiago::setBase(goal, 2.0, -1.0, 0.8);
    const Eigen::Isometry3d target = graspPose(goal);
    IkRequest request;
    request.world_T_target = target;
    request.seed = test::named("home"); // base at the origin, ~2 m away

    IkOptions armOnly;
    armOnly.timeBudget = 0.002;
    IkSolver arm(model, armOnly);
    const IkResult r0 = arm.solve(request, rng);
    EXPECT_EQ(r0.status, IkStatus::NoSolution);
    EXPECT_GT(r0.positionError, 0.5);

    IkOptions wb;
    wb.mode = IkMode::WholeBody;
    wb.timeBudget = 0.05;
    IkSolver whole(model, wb);
    EXPECT_EQ(whole.activeJoints().size(), 11u);
    const IkResult r = whole.solve(request, rng);
    ASSERT_TRUE(r.ok()) << r.describe();
    checkPose(r.q, target, 1e-5, 1e-4);
}

TEST(IkSolver, AvoidsAnObstacleInTheWay) {
    const auto& model = test::tiago();
    core::Rng rng(5);
    std::printf("seed 5\n");
    // Target in front of the robot; a box sits where the elbow of many solutions goes.
    Eigen::VectorXd goal = test::named("offer");
    const Eigen::Isometry3d target = graspPose(goal);
    IkOptions o;
    o.timeBudget = 0.2;
    IkSolver solver(model, o);
    IkRequest request;
    request.world_T_target = target;
    request.seed = test::named("home");
    const IkResult free = solver.solve(request, rng);
    ASSERT_TRUE(free.ok());
    // Put a box around the free solution's elbow (arm_4 origin).
    robot::KinematicsData kin(*model);
    robot::forwardKinematics(*model, kin, free.q);
    const Eigen::Vector3d elbow =
        kin.world_T_frame[std::size_t(*model->frame("arm_4_link"))].translation();
    BoxObstacle box(elbow, Eigen::Vector3d(0.04, 0.04, 0.04), 42);
    request.seed = free.q;
    const IkResult r = solver.solve(request, rng, &box);
    ASSERT_TRUE(r.ok()) << r.describe(&box);
    checkPose(r.q, target, 1e-5, 1e-4);
    std::vector<LinkContact> contacts;
    robot::forwardKinematics(*model, kin, r.q);
    box.distances(kin, 0.0, {}, contacts);
    EXPECT_TRUE(contacts.empty()) << "link still within d_safe: " << contacts.front().distance;
}

TEST(IkSolver, ReportsTheObjectInTheWay) {
    const auto& model = test::tiago();
    core::Rng rng(9);
    std::printf("seed 9\n");
    const Eigen::Isometry3d target = graspPose(test::named("offer"));
    // The target (and so the gripper) is inside the box: every solution collides with it.
    BoxObstacle box(target.translation(), Eigen::Vector3d(0.1, 0.1, 0.1), 7);
    IkOptions o;
    o.timeBudget = 0.05;
    o.collisionAttempts = 3;
    IkSolver solver(model, o);
    IkRequest request;
    request.world_T_target = target;
    request.seed = test::named("home");
    IkResult r = solver.solve(request, rng, &box);
    EXPECT_EQ(r.status, IkStatus::CollidesWithObjects) << r.describe(&box);
    ASSERT_EQ(r.collidingObstacles.size(), 1u);
    EXPECT_EQ(r.collidingObstacles[0], 7u);
    checkPose(r.q, target, 1e-5, 1e-4); // the best configuration still reaches the pose

    request.reference = 7;
    r = solver.solve(request, rng, &box);
    EXPECT_EQ(r.status, IkStatus::CollidesWithReference);

    // Unreachable pose: NoSolution whatever the obstacles.
    request.reference.reset();
    request.world_T_target.translation() += Eigen::Vector3d(3, 0, 0);
    r = solver.solve(request, rng, &box);
    EXPECT_EQ(r.status, IkStatus::NoSolution);
}

TEST(IkSolver, CancelledTokenStops) {
    const auto& model = test::tiago();
    core::Rng rng(1);
    core::CancelSource cancel;
    cancel.cancel();
    IkOptions o;
    o.timeBudget = 10;
    IkSolver solver(model, o);
    IkRequest request;
    request.world_T_target = Eigen::Isometry3d::Identity();
    request.world_T_target.translation() = Eigen::Vector3d(5, 5, 5);
    request.seed = test::named("home");
    const IkResult r = solver.solve(request, rng, nullptr, cancel.token());
    EXPECT_EQ(r.status, IkStatus::Cancelled);
    EXPECT_LE(r.attempts, 1);
}
