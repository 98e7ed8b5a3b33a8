// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "common.h"
#include "ik/grasp.h"

using namespace ts;
using namespace ts::ik;

namespace {

void checkCandidate(const GraspCandidate& c, const Eigen::Vector3d& centre, double pregrasp) {
    const Eigen::Matrix3d R = c.world_T_grasp.linear();
    EXPECT_TRUE((R.transpose() * R).isIdentity(1e-9));
    EXPECT_NEAR(R.determinant(), 1.0, 1e-9);
    // x points into the object.
    EXPECT_GT(R.col(0).dot(centre - c.world_T_grasp.translation()), 0.0) << c.label;
    // Pre-grasp backed off along -x.
    const Eigen::Vector3d back = c.world_T_grasp.translation() - c.world_T_pregrasp.translation();
    EXPECT_NEAR(back.norm(), pregrasp, 1e-12);
    EXPECT_GT(back.dot(R.col(0)), 0.0);
    // Never from below.
    EXPECT_LT(R.col(0).z(), 0.75) << c.label;
}

} // namespace

TEST(Grasp, BoxFacesExceptBottom) {
    const geometry::Pose pose = geometry::Pose::fromXyzYaw(1, 0.5, 0.8, 0.3);
    GraspOptions o;
    auto all = graspCandidates(geometry::Box{Eigen::Vector3d(0.05, 0.05, 0.05)}, pose, o);
    // 5 faces x 2 finger axes.
    EXPECT_EQ(all.size(), 10u);
    int top = 0;
    for (const auto& c : all) {
        checkCandidate(c, pose.position, o.pregraspDistance);
        top += c.top;
        // On the surface (2.5 cm from the centre along the approach), side grasps raised
        // to the top edge less 5 mm so the palm clears the table.
        const Eigen::Vector3d d = c.world_T_grasp.translation() - pose.position;
        EXPECT_NEAR(std::abs(d.dot(c.world_T_grasp.linear().col(0))), 0.025, 1e-9);
        if (!c.top) {
            EXPECT_NEAR(d.z(), 0.02, 1e-9);
        }
    }
    EXPECT_EQ(top, 2);
    o.allowTop = false;
    EXPECT_EQ(graspCandidates(geometry::Box{Eigen::Vector3d(0.05, 0.05, 0.05)}, pose, o).size(),
              8u);
    // Too wide between the fingers in one direction: a 5 x 20 x 5 cm box.
    o.allowTop = true;
    auto wide = graspCandidates(geometry::Box{Eigen::Vector3d(0.05, 0.20, 0.05)}, pose, o);
    for (const auto& c : wide)
        EXPECT_LE(c.width, o.maxWidth);
    EXPECT_EQ(wide.size(), 7u); // +-x: fingers z only; +-y: x or z; top: fingers x
}

// A tall item is also offered side grasps 1 cm below its top (the forearm then clears the
// front edge of the shelf board it reaches over); a 5 cm cube is not (no higher than the
// raised grasp plus 1 cm).
TEST(Grasp, SideGraspsNearTheTopOfTallItems) {
    const geometry::Pose pose = geometry::Pose::fromXyzYaw(0, 1.4, 1.24, 0.0);
    GraspOptions o;
    auto box = graspCandidates(geometry::Box{Eigen::Vector3d(0.05, 0.05, 0.08)}, pose, o);
    EXPECT_EQ(box.size(), 4u * 2u * 2u + 2u);
    int high = 0;
    for (const auto& c : box) {
        checkCandidate(c, pose.position, o.pregraspDistance);
        if (c.label.ends_with(" high")) {
            ++high;
            EXPECT_FALSE(c.top);
            EXPECT_NEAR(c.world_T_grasp.translation().z(), 1.24 + 0.04 - 0.01, 1e-9) << c.label;
        } else if (!c.top) {
            EXPECT_NEAR(c.world_T_grasp.translation().z(), 1.24 - 0.04 + 0.05, 1e-9) << c.label;
        }
    }
    EXPECT_EQ(high, 8);
    auto cyl = graspCandidates(geometry::Cylinder{0.03, 0.12}, pose, o);
    EXPECT_EQ(cyl.size(), std::size_t(2 * o.cylinderAngles + 4));
    EXPECT_EQ(graspCandidates(geometry::Box{Eigen::Vector3d::Constant(0.05)}, pose, o).size(), 10u);
    o.highGraspBelowTop = 0;
    EXPECT_EQ(graspCandidates(geometry::Box{Eigen::Vector3d(0.05, 0.05, 0.08)}, pose, o).size(),
              10u);
}

TEST(Grasp, BoxLyingOnItsSideUsesWorldUp) {
    // Rotated 90 deg about x: the object's y axis points down.
    geometry::Pose pose(Eigen::Vector3d(0, 0, 1),
                        Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX())));
    for (const auto& c : graspCandidates(geometry::Box{Eigen::Vector3d::Constant(0.06)}, pose))
        checkCandidate(c, pose.position, 0.10);
}

TEST(Grasp, CylinderAroundTheAxis) {
    const geometry::Pose pose = geometry::Pose::fromXyz(0.5, 0, 0.9);
    GraspOptions o;
    o.cylinderAngles = 12;
    o.cylinderHeights = 3;
    o.highGraspBelowTop = 0; // counted in SideGraspsNearTheTopOfTallItems
    auto c = graspCandidates(geometry::Cylinder{0.03, 0.12}, pose, o);
    EXPECT_EQ(c.size(), 12u * 3u + 4u);
    for (const auto& g : c) {
        checkCandidate(g, pose.position, o.pregraspDistance);
        if (g.top) continue;
        // Radial approach, horizontal, from the lateral surface (eq. 19).
        const Eigen::Vector3d p = g.world_T_grasp.translation() - pose.position;
        EXPECT_NEAR(std::hypot(p.x(), p.y()), 0.03, 1e-9);
        EXPECT_NEAR(g.world_T_grasp.linear().col(0).z(), 0.0, 1e-9);
        EXPECT_LE(std::abs(p.z()), 0.06);
        EXPECT_GE(p.z(), -0.06 + o.palmClearance - 1e-9);
    }
    o.allowTop = false;
    EXPECT_EQ(graspCandidates(geometry::Cylinder{0.03, 0.12}, pose, o).size(), 36u);
    // Too thick for the gripper.
    EXPECT_TRUE(graspCandidates(geometry::Cylinder{0.06, 0.12}, pose, o).empty());
}

TEST(Grasp, SphereUpperHemisphere) {
    const geometry::Pose pose = geometry::Pose::fromXyz(0, 1, 0.7);
    GraspOptions o;
    auto c = graspCandidates(geometry::Sphere{0.035}, pose, o);
    EXPECT_EQ(c.size(), std::size_t(o.sphereAzimuths * o.spherePolar + 4));
    for (const auto& g : c) {
        checkCandidate(g, pose.position, o.pregraspDistance);
        EXPECT_NEAR((g.world_T_grasp.translation() - pose.position).norm(), 0.035, 1e-9);
        EXPECT_GE(g.world_T_grasp.translation().z(), pose.position.z() - 1e-9);
    }
}

TEST(Grasp, SortByApproachPutsFarSideApproachesFirst) {
    const geometry::Pose pose = geometry::Pose::fromXyz(1, 0, 0.8);
    auto c = graspCandidates(geometry::Box{Eigen::Vector3d::Constant(0.05)}, pose);
    sortByApproach(c, Eigen::Vector3d::Zero());
    // Robot at the origin: the first candidate approaches along +x (the -x face).
    EXPECT_NEAR(c.front().world_T_grasp.linear().col(0).x(), 1.0, 1e-9);
}

namespace {

// Candidates in a row; candidate k's target is at x = k. The query reports a per-x obstacle
// set for the wrist, chosen by the test.
class ScriptedQuery : public DistanceQuery {
public:
    std::map<int, std::vector<ObstacleKey>> blockers; // by rounded target x
    double targetX = 0;
    void distances(const robot::KinematicsData&, double, std::span<const char>,
                   std::vector<LinkContact>& out) override {
        const auto it = blockers.find(int(std::lround(targetX)));
        if (it == blockers.end()) return;
        for (ObstacleKey k : it->second) {
            LinkContact c;
            c.link = *test::tiago()->frame("arm_4_link");
            c.obstacle = k;
            c.distance = -0.02; // cannot be pushed out: the gradient below is zero
            c.normal = Eigen::Vector3d::UnitZ();
            out.push_back(c);
        }
    }
};

} // namespace

TEST(Grasp, ChooseGraspFollowsTheThesisRule) {
    // Use whole-body IK so every candidate is reachable; obstacles are scripted.
    IkOptions o;
    o.mode = IkMode::WholeBody;
    o.timeBudget = 0.01;
    o.collisionAttempts = 1;
    o.penaltyRounds = 1;
    IkSolver solver(test::tiago(), o);
    core::Rng rng(4);
    std::printf("seed 4\n");
    const Eigen::VectorXd home = test::named("home");
    robot::KinematicsData kin(*test::tiago());
    robot::forwardKinematics(*test::tiago(), kin, test::named("offer"));
    const Eigen::Isometry3d base = kin.world_T_frame[std::size_t(test::tiago()->graspFrame())];
    std::vector<GraspCandidate> candidates;
    for (int k = 0; k < 4; ++k) {
        GraspCandidate c;
        c.world_T_grasp = base;
        c.world_T_grasp.translation().x() = double(k);
        c.world_T_pregrasp = c.world_T_grasp;
        c.label = std::to_string(k);
        candidates.push_back(c);
    }
    // Scripted per candidate: 0 hits the grasped object (1), 1 hits two new objects,
    // 2 hits the furniture (2), 3 hits one new object.
    struct Query : ScriptedQuery {
        IkSolver* solver = nullptr;
    } query;
    query.blockers = {{0, {1}}, {1, {10, 11}}, {2, {2}}, {3, {12}}};
    IkRequest request;
    request.seed = home;
    request.grasped = 1;
    request.reference = 2;
    // The scripted query keys on the target, so solve candidates one by one.
    GraspChoice overall;
    std::vector<GraspAttempt> attempts;
    for (const auto& c : candidates) {
        query.targetX = c.world_T_grasp.translation().x();
        auto one = chooseGrasp(solver, {c}, request, rng, &query);
        attempts.push_back(one.attempts.front());
    }
    EXPECT_EQ(attempts[0].ik.status, IkStatus::CollidesWithObjects);
    EXPECT_EQ(attempts[2].ik.status, IkStatus::CollidesWithReference);
    EXPECT_EQ(attempts[3].ik.collidingObstacles, std::vector<ObstacleKey>{12});
    // Now the rule over all four with a query that knows the current target.
    struct Live : DistanceQuery {
        ScriptedQuery* inner;
        void distances(const robot::KinematicsData& k, double m, std::span<const char> s,
                       std::vector<LinkContact>& out) override {
            const auto& model = *test::tiago();
            inner->targetX = k.world_T_frame[std::size_t(model.graspFrame())].translation().x();
            inner->distances(k, m, s, out);
        }
    } live;
    live.inner = &query;
    const GraspChoice choice = chooseGrasp(solver, candidates, request, rng, &live);
    ASSERT_TRUE(choice.chosen);
    EXPECT_EQ(choice.best()->candidate.label, "3");
    EXPECT_EQ(choice.status, IkStatus::CollidesWithObjects);
    // One collision-free candidate wins at once.
    query.blockers.erase(1);
    const GraspChoice free = chooseGrasp(solver, candidates, request, rng, &live);
    ASSERT_TRUE(free.chosen);
    EXPECT_EQ(free.status, IkStatus::Success);
    EXPECT_EQ(free.best()->candidate.label, "1");
    EXPECT_EQ(free.attempts.size(), 2u);
}
