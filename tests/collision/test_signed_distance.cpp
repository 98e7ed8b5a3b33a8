// SPDX-License-Identifier: Apache-2.0
// Signed distance against closed-form answers.
#include <cmath>

#include <gtest/gtest.h>

#include "collision/collision_world.h"
#include "core/rng.h"

namespace ts::collision {
namespace {

using Eigen::Vector3d;
using geometry::Box;
using geometry::Pose;

constexpr double kTol = 1e-6;

void expectConsistent(const DistanceResult& r) {
    EXPECT_NEAR(r.normal.norm(), 1.0, 1e-9);
    // Witness points are `distance` apart along the normal.
    EXPECT_NEAR((r.pointOnB - r.pointOnA).dot(r.normal), r.distance, 1e-6);
    EXPECT_NEAR((r.pointOnB - r.pointOnA).norm(), std::abs(r.distance), 1e-6);
}

TEST(SignedDistance, SphereSphereSeparated) {
    CollisionWorld w;
    const auto a = w.add(geometry::Sphere{0.1}, Pose::fromXyz(0, 0, 0));
    const auto b = w.add(geometry::Sphere{0.2}, Pose::fromXyz(1, 0.5, -0.2));
    const auto r = w.distance(a, b);
    const Vector3d d(1, 0.5, -0.2);
    EXPECT_NEAR(r.distance, d.norm() - 0.3, kTol);
    EXPECT_TRUE(r.normal.isApprox(d.normalized(), 1e-9));
    EXPECT_TRUE(r.pointOnA.isApprox(0.1 * d.normalized(), 1e-9));
    expectConsistent(r);
}

TEST(SignedDistance, SphereSpherePenetrating) {
    CollisionWorld w;
    const auto a = w.add(geometry::Sphere{0.3}, Pose::fromXyz(0, 0, 0));
    const auto b = w.add(geometry::Sphere{0.2}, Pose::fromXyz(0, 0.4, 0));
    const auto r = w.distance(a, b);
    EXPECT_NEAR(r.distance, -0.1, kTol);
    EXPECT_TRUE(r.normal.isApprox(Vector3d::UnitY(), 1e-9));
    expectConsistent(r);
}

// Closed form for a sphere against an axis-aligned box centred at the origin.
double sphereBox(const Vector3d& h, const Vector3d& c, double radius) {
    const Vector3d q = c.cwiseAbs() - h;
    if ((q.array() <= 0.0).all()) return q.maxCoeff() - radius; // centre inside
    return q.cwiseMax(0.0).norm() - radius;
}

TEST(SignedDistance, BoxSphere) {
    CollisionWorld w;
    const Vector3d size(0.4, 0.6, 0.2);
    const auto box = w.add(Box{size}, Pose());
    const auto sphere = w.add(geometry::Sphere{0.05}, Pose());
    const Vector3d centres[] = {{0.5, 0, 0},      {0.3, 0.4, 0.2},   {0.0, 0.0, 0.12},
                                {0.19, 0.1, 0.0}, {0.05, 0.0, 0.02}, {-0.3, -0.35, -0.15}};
    for (const Vector3d& c : centres) {
        w.setPose(sphere, Pose(c));
        const auto r = w.distance(box, sphere);
        EXPECT_NEAR(r.distance, sphereBox(size / 2, c, 0.05), kTol) << c.transpose();
        expectConsistent(r);
        // Reversed order gives the same distance and the opposite normal.
        const auto s = w.distance(sphere, box);
        EXPECT_NEAR(s.distance, r.distance, kTol);
        EXPECT_TRUE(s.normal.isApprox(-r.normal, 1e-6)) << c.transpose();
    }
}

TEST(SignedDistance, BoxBoxSeparatedAndPenetrating) {
    CollisionWorld w;
    const auto a = w.add(Box{Vector3d(0.2, 0.2, 0.2)}, Pose());
    const auto b = w.add(Box{Vector3d(0.1, 0.4, 0.1)}, Pose());
    // Face-face separation along x.
    w.setPose(b, Pose::fromXyz(0.3, 0.05, 0.0));
    EXPECT_NEAR(w.distance(a, b).distance, 0.15, kTol);
    EXPECT_TRUE(w.distance(a, b).normal.isApprox(Vector3d::UnitX(), 1e-6));
    // Edge-edge separation along the diagonal.
    w.setPose(b, Pose::fromXyz(0.3, 0.4, 0.0));
    EXPECT_NEAR(w.distance(a, b).distance, std::hypot(0.15, 0.1), kTol);
    // Penetration: depth is the smallest overlap along an axis (axis-aligned boxes).
    w.setPose(b, Pose::fromXyz(0.12, 0.0, 0.02));
    const auto r = w.distance(a, b);
    EXPECT_NEAR(r.distance, -(0.1 + 0.05 - 0.12), kTol);
    EXPECT_TRUE(r.normal.isApprox(Vector3d::UnitX(), 1e-6)) << r.normal.transpose();
    expectConsistent(r);
    // A cube turned 45 degrees about z points a vertical edge at A's face.
    const auto c = w.add(Box{Vector3d(0.1, 0.1, 0.1)}, Pose::fromXyzYaw(0.5, 0.0, 0.0, M_PI / 4));
    w.setEnabled(b, false);
    EXPECT_NEAR(w.distance(a, c).distance, 0.5 - 0.1 - 0.05 * std::sqrt(2.0), kTol);
}

TEST(SignedDistance, CapsuleCapsuleAndCylinder) {
    CollisionWorld w;
    const auto a = w.add(geometry::Capsule{0.05, 0.4}, Pose()); // along z
    const auto b = w.add(geometry::Capsule{0.03, 0.2},
                         Pose(Vector3d(0.3, 0, 0.1),
                              Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitY()))));
    // B's axis lies along x at z = 0.1, from x = 0.2 to 0.4: nearest point (0.2, 0, 0.1).
    EXPECT_NEAR(w.distance(a, b).distance, 0.2 - 0.08, kTol);
    expectConsistent(w.distance(a, b));
    // A cylinder against a box below it.
    const auto cyl = w.add(geometry::Cylinder{0.1, 0.3}, Pose::fromXyz(2, 0, 0.5));
    const auto slab = w.add(Box{Vector3d(1, 1, 0.1)}, Pose::fromXyz(2, 0, 0.2));
    EXPECT_NEAR(w.distance(cyl, slab).distance, 0.5 - 0.15 - 0.25, kTol);
    w.setPose(cyl, Pose::fromXyz(2, 0, 0.38));
    EXPECT_NEAR(w.distance(cyl, slab).distance, -0.02, kTol);
    EXPECT_TRUE(w.distance(slab, cyl).normal.isApprox(Vector3d::UnitZ(), 1e-6));
}

TEST(SignedDistance, MeshUsesConvexHull) {
    // A cube mesh with an extra interior vertex: the hull is the cube.
    auto mesh = std::make_shared<geometry::TriangleMesh>();
    for (int i = 0; i < 8; ++i)
        mesh->vertices.emplace_back((i & 1) ? 0.1 : -0.1, (i & 2) ? 0.1 : -0.1,
                                    (i & 4) ? 0.1 : -0.1);
    mesh->vertices.emplace_back(0.0, 0.0, 0.0);
    mesh->triangles = {{0, 1, 2}, {1, 3, 2}, {4, 6, 5}, {5, 6, 7}};
    CollisionWorld w;
    const auto m = w.add(geometry::Mesh{mesh, "cube.stl", 1.0}, Pose());
    const auto s = w.add(geometry::Sphere{0.05}, Pose::fromXyz(0.3, 0.0, 0.0));
    EXPECT_NEAR(w.distance(m, s).distance, 0.15, kTol);
    w.setPose(s, Pose::fromXyz(0.12, 0.0, 0.0));
    EXPECT_NEAR(w.distance(m, s).distance, -0.03, kTol);
}

TEST(SignedDistance, GradientMatchesFiniteDifference) {
    // d(distance)/d(move B along normal) = 1, and the normal is the gradient direction.
    CollisionWorld w;
    const auto a = w.add(Box{Vector3d(0.3, 0.2, 0.5)}, Pose::fromXyzYaw(0, 0, 0, 0.3));
    const auto b = w.add(geometry::Capsule{0.04, 0.2}, Pose::fromXyz(0.35, 0.2, 0.1));
    for (const Vector3d& p : {Vector3d(0.35, 0.2, 0.1), Vector3d(0.1, 0.05, 0.0)}) {
        w.setPose(b, Pose(p));
        const auto r = w.distance(a, b);
        const double h = 1e-5;
        Vector3d grad;
        for (int k = 0; k < 3; ++k) {
            Vector3d dp = Vector3d::Zero();
            dp[k] = h;
            w.setPose(b, Pose(Vector3d(p + dp)));
            const double up = w.distance(a, b).distance;
            w.setPose(b, Pose(Vector3d(p - dp)));
            const double down = w.distance(a, b).distance;
            grad[k] = (up - down) / (2 * h);
        }
        EXPECT_TRUE(grad.isApprox(r.normal, 1e-3))
            << grad.transpose() << " vs " << r.normal.transpose();
    }
}

} // namespace
} // namespace ts::collision

namespace ts::collision {
namespace {

// The fast paths (bounding-box rejection, closed forms, GJK without EPA) against the full
// signed distance on random pairs of every shape kind: the boolean query says "collision"
// exactly when the distance is below -tolerance, and distanceToAll returns a pair exactly
// when its distance is below the margin, with the same value.
TEST(SignedDistance, BooleanAndMarginQueriesAgreeWithSignedDistance) {
    const std::uint64_t seed = 20261212;
    SCOPED_TRACE("seed " + std::to_string(seed));
    core::Rng rng(seed);
    const auto randomShape = [&](int kind) -> geometry::Shape {
        switch (kind) {
        case 0:
            return Box{
                Vector3d(rng.uniform(0.02, 0.4), rng.uniform(0.02, 0.4), rng.uniform(0.02, 0.4))};
        case 1: return geometry::Sphere{rng.uniform(0.02, 0.2)};
        case 2: return geometry::Capsule{rng.uniform(0.02, 0.15), rng.uniform(0.01, 0.4)};
        default: return geometry::Cylinder{rng.uniform(0.02, 0.15), rng.uniform(0.02, 0.4)};
        }
    };
    const auto randomPose = [&](double spread) {
        Eigen::Quaterniond q(rng.normal(0, 1), rng.normal(0, 1), rng.normal(0, 1),
                             rng.normal(0, 1));
        q.normalize();
        Pose p;
        p.position = Vector3d(rng.uniform(-spread, spread), rng.uniform(-spread, spread),
                              rng.uniform(-spread, spread));
        p.orientation = q;
        return p;
    };
    const double tol = 1e-5, margin = 0.05;
    int hits = 0, near = 0, compared = 0;
    for (int k = 0; k < 2000; ++k) {
        CollisionWorld w;
        const auto a = w.add(randomShape(k % 4), randomPose(0.0));
        const auto b = w.add(randomShape((k / 4) % 4), randomPose(0.35));
        const double sd = w.distance(a, b).distance;
        if (std::abs(sd + tol) < 1e-6 || std::abs(sd - margin) < 1e-6) continue; // at the edge
        ++compared;
        QueryFilter f;
        f.tolerance = tol;
        const bool hit = w.inCollision(a, f);
        EXPECT_EQ(hit, sd < -tol) << "pair " << k << " sd " << sd;
        EXPECT_EQ(w.inCollision(f), hit) << "pair " << k;
        hits += hit;
        const auto within = w.distanceToAll(a, margin);
        ASSERT_EQ(within.size(), sd < margin ? 1u : 0u) << "pair " << k << " sd " << sd;
        if (!within.empty()) {
            ++near;
            EXPECT_NEAR(within[0].distance, sd, 1e-6) << "pair " << k;
            expectConsistent(within[0]);
        }
    }
    // The sample covers both outcomes plenty.
    EXPECT_GT(hits, 200);
    EXPECT_GT(compared - hits, 200);
    EXPECT_GT(near - hits, 60);
}

} // namespace
} // namespace ts::collision
