// SPDX-License-Identifier: Apache-2.0
#include <cstdio>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "geometry/pose.h"
#include "geometry/shape.h"

namespace ts::geometry {
namespace {

using Eigen::Vector3d;

Pose randomPose(core::Rng& rng) {
    Eigen::Quaterniond q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
    q.normalize();
    return {Vector3d(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2)), q};
}

TEST(Pose, CompositionAndInverse) {
    core::Rng rng(3);
    for (int i = 0; i < 100; ++i) {
        const Pose a = randomPose(rng), b = randomPose(rng);
        const Vector3d p(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
        EXPECT_TRUE(((a * b) * p).isApprox(a * (b * p), 1e-12));
        EXPECT_TRUE((a * a.inverse()).isApprox(Pose(), 1e-12));
        EXPECT_TRUE((a.isometry() * p).isApprox(a * p, 1e-12));
        EXPECT_TRUE(Pose(a.isometry()).isApprox(a, 1e-12));
    }
    EXPECT_NEAR(Pose::fromXyzYaw(0, 0, 0, 2.5).yaw(), 2.5, 1e-12);
}

// The AABB must contain every support point and be tight along each axis.
TEST(Shape, AabbIsTightAgainstSupportPoints) {
    constexpr std::uint64_t kSeed = 17;
    std::printf("seed %llu\n", static_cast<unsigned long long>(kSeed));
    core::Rng rng(kSeed);
    auto cube = std::make_shared<TriangleMesh>();
    for (int i = 0; i < 8; ++i)
        cube->vertices.emplace_back((i & 1) ? 0.2 : -0.1, (i & 2) ? 0.3 : -0.1,
                                    (i & 4) ? 0.1 : -0.4);
    cube->triangles = {{0, 1, 2}};
    const std::vector<Shape> shapes = {Box{Vector3d(0.3, 0.5, 0.2)}, Cylinder{0.1, 0.6},
                                       Sphere{0.25}, Capsule{0.05, 0.4}, Mesh{cube, "c", 1.0}};
    for (const Shape& s : shapes) {
        ASSERT_TRUE(validateShape(s));
        for (int i = 0; i < 20; ++i) {
            const Pose pose = randomPose(rng);
            const Aabb box = shapeAabb(s, pose);
            for (int axis = 0; axis < 3; ++axis)
                for (double sign : {-1.0, 1.0}) {
                    Vector3d dir = Vector3d::Zero();
                    dir[axis] = sign;
                    const Vector3d local = pose.orientation.conjugate() * dir;
                    const Vector3d p = pose * supportPoint(s, local);
                    const double bound = sign > 0 ? box.max[axis] : box.min[axis];
                    EXPECT_NEAR(p[axis], bound, 1e-9) << toString(shapeType(s));
                }
        }
    }
}

TEST(Shape, ValidationNamesTheProblem) {
    EXPECT_FALSE(validateShape(Box{Vector3d(0.1, 0.0, 0.1)}));
    EXPECT_FALSE(validateShape(Cylinder{-1, 1}));
    EXPECT_FALSE(validateShape(Sphere{std::nan("")}));
    EXPECT_FALSE(validateShape(Capsule{0.1, -0.1}));
    EXPECT_FALSE(validateShape(Mesh{}));
    EXPECT_NE(validateShape(Box{Vector3d(0.1, -2, 0.1)}).error().message.find("size y"),
              std::string::npos);
    EXPECT_NEAR(shapeVolume(Sphere{1.0}), 4.0 / 3.0 * M_PI, 1e-12);
}

} // namespace
} // namespace ts::geometry
