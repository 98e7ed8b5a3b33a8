// SPDX-License-Identifier: Apache-2.0
// CollisionWorld queries: contact lists against brute force on random primitive scenes, the
// allowed-collision matrix, per-query blacklists, groups, margins, in-place pose updates.
#include <algorithm>
#include <cstdio>
#include <set>

#include <gtest/gtest.h>

#include "collision/collision_world.h"
#include "core/rng.h"

namespace ts::collision {
namespace {

using Eigen::Vector3d;
using geometry::Box;
using geometry::Pose;
using geometry::Sphere;

struct Prim {
    bool sphere = true;
    Vector3d centre;
    Vector3d half; // box half extents, or radius in x
};

// Closed-form penetration of axis-aligned boxes and spheres.
double closedForm(const Prim& a, const Prim& b) {
    if (a.sphere && b.sphere) return (a.centre - b.centre).norm() - a.half.x() - b.half.x();
    if (!a.sphere && !b.sphere) {
        const Vector3d gap = (a.centre - b.centre).cwiseAbs() - (a.half + b.half);
        if ((gap.array() <= 0).all()) return gap.maxCoeff();
        return gap.cwiseMax(0.0).norm();
    }
    const Prim& box = a.sphere ? b : a;
    const Prim& s = a.sphere ? a : b;
    const Vector3d q = (s.centre - box.centre).cwiseAbs() - box.half;
    if ((q.array() <= 0).all()) return q.maxCoeff() - s.half.x();
    return q.cwiseMax(0.0).norm() - s.half.x();
}

TEST(CollisionWorld, ContactsMatchBruteForceOnRandomScenes) {
    constexpr std::uint64_t kSeed = 20261212;
    std::printf("seed %llu\n", static_cast<unsigned long long>(kSeed));
    core::Rng rng(kSeed);
    for (int scene = 0; scene < 20; ++scene) {
        CollisionWorld w;
        std::vector<Prim> prims;
        std::vector<ObjectId> ids;
        for (int i = 0; i < 40; ++i) {
            Prim p;
            p.sphere = rng.uniform01() < 0.5;
            p.centre = Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-0.5, 0.5));
            if (p.sphere)
                p.half = Vector3d::Constant(rng.uniform(0.05, 0.25));
            else
                p.half = Vector3d(rng.uniform(0.03, 0.3), rng.uniform(0.03, 0.3),
                                  rng.uniform(0.03, 0.3));
            prims.push_back(p);
            ids.push_back(p.sphere ? w.add(Sphere{p.half.x()}, Pose(p.centre))
                                   : w.add(Box{2 * p.half}, Pose(p.centre)));
        }
        // Move a few objects in place to exercise the broadphase update.
        for (int k = 0; k < 5; ++k) {
            const std::size_t i = rng.below(prims.size());
            prims[i].centre += Vector3d(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), 0.0);
            w.setPose(ids[i], Pose(prims[i].centre));
        }
        QueryFilter filter;
        filter.tolerance = 1e-4;
        std::set<std::pair<std::uint32_t, std::uint32_t>> expected;
        std::vector<double> depth(prims.size() * prims.size(), 0.0);
        for (std::size_t i = 0; i < prims.size(); ++i)
            for (std::size_t j = i + 1; j < prims.size(); ++j) {
                const double d = closedForm(prims[i], prims[j]);
                if (std::abs(d + filter.tolerance) < 1e-6) continue; // too close to call
                if (d < -filter.tolerance)
                    expected.insert({std::uint32_t(ids[i]), std::uint32_t(ids[j])});
                depth[i * prims.size() + j] = -d;
            }
        std::set<std::pair<std::uint32_t, std::uint32_t>> got;
        for (const Contact& c : w.contacts(filter)) {
            got.insert({std::uint32_t(c.a), std::uint32_t(c.b)});
            const auto i = static_cast<std::size_t>(c.a), j = static_cast<std::size_t>(c.b);
            EXPECT_NEAR(c.depth, depth[i * prims.size() + j], 1e-6);
        }
        EXPECT_EQ(got, expected) << "scene " << scene;
        EXPECT_EQ(w.inCollision(filter), !expected.empty());
        // Per-object queries agree with the pair list.
        for (std::size_t i = 0; i < prims.size(); ++i) {
            const bool involved = std::ranges::any_of(expected, [&](const auto& p) {
                return p.first == std::uint32_t(ids[i]) || p.second == std::uint32_t(ids[i]);
            });
            EXPECT_EQ(w.inCollision(ids[i], filter), involved);
        }
    }
}

TEST(CollisionWorld, AllowedCollisionMatrixAndBlacklist) {
    CollisionWorld w;
    const auto a = w.add(Sphere{0.1}, Pose::fromXyz(0, 0, 0));
    const auto b = w.add(Sphere{0.1}, Pose::fromXyz(0.15, 0, 0));
    const auto c = w.add(Sphere{0.1}, Pose::fromXyz(3, 0, 0));
    EXPECT_TRUE(w.inCollision());
    EXPECT_EQ(w.contacts().size(), 1u);
    w.allowCollision(a, b);
    EXPECT_TRUE(w.collisionAllowed(a, b));
    EXPECT_FALSE(w.inCollision());
    w.allowCollision(a, b, false);
    EXPECT_TRUE(w.inCollision());
    const ObjectId ignore[] = {b};
    QueryFilter f;
    f.ignore = ignore;
    EXPECT_FALSE(w.inCollision(f));
    const std::pair<ObjectId, ObjectId> pairs[] = {{b, a}};
    QueryFilter g;
    g.allowPairs = pairs;
    EXPECT_FALSE(w.inCollision(g));
    // Moving c into a makes a new contact that the blacklist does not hide.
    w.setPose(c, Pose::fromXyz(-0.1, 0, 0));
    EXPECT_TRUE(w.inCollision(f));
    w.setEnabled(c, false);
    EXPECT_FALSE(w.inCollision(f));
}

TEST(CollisionWorld, GroupsAndOwners) {
    CollisionWorld w;
    const auto link1 = w.add(Sphere{0.1}, Pose::fromXyz(0, 0, 0), {kRobotGroup, 1, "link1"});
    const auto link2 = w.add(Sphere{0.1}, Pose::fromXyz(0.1, 0, 0), {kRobotGroup, 2, "link2"});
    const auto table =
        w.add(Box{Vector3d(1, 1, 0.1)}, Pose::fromXyz(0, 0, -1), {kSceneGroup, 7, "top"});
    const auto leg =
        w.add(Box{Vector3d(0.1, 0.1, 1)}, Pose::fromXyz(0, 0, -1.5), {kSceneGroup, 7, "leg"});
    // Parts of one body (same owner and group) never collide with each other.
    EXPECT_TRUE(w.collisionAllowed(table, leg));
    QueryFilter robot;
    robot.group = kRobotGroup;
    EXPECT_TRUE(w.inCollision(robot)); // link1 vs link2
    w.allowGroupCollision(kRobotGroup, kRobotGroup);
    EXPECT_FALSE(w.inCollision(robot));
    EXPECT_FALSE(w.inCollision());
    w.setPose(link2, Pose::fromXyz(0, 0, -0.9));
    EXPECT_TRUE(w.inCollision(robot));
    const auto contacts = w.contacts(robot);
    ASSERT_EQ(contacts.size(), 1u);
    EXPECT_EQ(contacts[0].a, link2);
    EXPECT_EQ(contacts[0].b, table);
    EXPECT_NEAR(contacts[0].depth, 0.05, 1e-6);
    EXPECT_EQ(w.info(link1).name, "link1");
}

TEST(CollisionWorld, DistanceToAllWithinMargin) {
    CollisionWorld w;
    const auto probe = w.add(Sphere{0.05}, Pose());
    const auto near = w.add(Box{Vector3d(0.1, 0.1, 0.1)}, Pose::fromXyz(0.2, 0, 0));
    const auto mid = w.add(Sphere{0.1}, Pose::fromXyz(0, 0.4, 0));
    w.add(Sphere{0.1}, Pose::fromXyz(0, 0, 3)); // far away
    const auto all = w.distanceToAll(probe, 0.3);
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(all[0].b, near);
    EXPECT_NEAR(all[0].distance, 0.2 - 0.05 - 0.05, 1e-6);
    EXPECT_EQ(all[1].b, mid);
    EXPECT_NEAR(all[1].distance, 0.25, 1e-6);
    EXPECT_TRUE(all[0].pointOnA.isApprox(Vector3d(0.05, 0, 0), 1e-6));
    EXPECT_TRUE(all[0].pointOnB.isApprox(Vector3d(0.15, 0, 0), 1e-6));
    const auto n = w.nearest(probe, 0.3);
    ASSERT_TRUE(n);
    EXPECT_EQ(n->b, near);
    EXPECT_TRUE(w.distanceToAll(probe, 0.05).empty());
    const ObjectId ignore[] = {near};
    QueryFilter f;
    f.ignore = ignore;
    ASSERT_EQ(w.distanceToAll(probe, 0.3, f).size(), 1u);
}

// A mesh's hull keeps the mesh's own points: Bullet's hull computer returns quantised
// coordinates (0.39998 for a corner at 0.4), so the points it picks are taken from the input.
TEST(CollisionWorld, MeshHullKeepsTheExactCorners) {
    auto data = std::make_shared<geometry::TriangleMesh>();
    for (double x : {0.2, 0.4})
        for (double y : {-0.05, 0.05})
            for (double z : {-0.05, 0.05})
                data->vertices.emplace_back(x, y, z);
    data->vertices.emplace_back(0.3, 0.0, 0.0); // inside: not a hull point
    data->triangles = {{0, 1, 2}};
    geometry::Mesh mesh;
    mesh.data = data;
    CollisionWorld world;
    const ObjectId id = world.add(mesh, Pose(Vector3d(1.0, 0.0, 0.0)), {});
    const geometry::Aabb box = world.aabb(id);
    EXPECT_NEAR(box.min.x(), 1.2, 1e-12);
    EXPECT_NEAR(box.max.x(), 1.4, 1e-12);
    EXPECT_NEAR(box.max.y(), 0.05, 1e-12);
    EXPECT_NEAR(box.min.z(), -0.05, 1e-12);
}

// Many objects added in spatial order (a stack) keep the broadphase balanced: every object is
// still found by its own box and the neighbours it touches are its only contacts.
TEST(CollisionWorld, ATallStackAddedInOrderIsQueriedCorrectly) {
    CollisionWorld world;
    std::vector<ObjectId> ids;
    for (int i = 0; i < 3000; ++i) {
        ObjectInfo info;
        info.owner = static_cast<std::uint32_t>(i + 1);
        ids.push_back(world.add(Box{Vector3d(0.04, 0.04, 0.0199)},
                                Pose(Vector3d(0.0, 0.0, 0.01 + 0.02 * i)), info));
    }
    EXPECT_EQ(world.size(), 3000u);
    EXPECT_TRUE(world.contacts().empty()) << "0.1 mm gaps: nothing touches";
    world.setPose(ids[1500], Pose(Vector3d(0.0, 0.0, 0.01 + 0.02 * 1499 + 0.01)));
    const auto c = world.contacts();
    EXPECT_FALSE(c.empty());
    for (const auto& k : c) {
        EXPECT_TRUE(k.a == ids[1500] || k.b == ids[1500]);
    }
}

TEST(CollisionWorld, RemoveAndQueryAabb) {
    CollisionWorld w;
    const auto a = w.add(Sphere{0.1}, Pose());
    const auto b = w.add(Sphere{0.1}, Pose::fromXyz(0.1, 0, 0));
    EXPECT_EQ(w.size(), 2u);
    EXPECT_EQ(
        w.queryAabb(geometry::Aabb(Vector3d::Constant(-0.05), Vector3d::Constant(0.05))).size(),
        2u);
    w.remove(b);
    EXPECT_FALSE(w.contains(b));
    EXPECT_EQ(w.size(), 1u);
    EXPECT_FALSE(w.inCollision());
    const auto c = w.add(Sphere{0.1}, Pose::fromXyz(0.1, 0, 0));
    EXPECT_NE(c, b); // ids are not reused
    EXPECT_TRUE(w.inCollision(a));
    EXPECT_TRUE(w.aabb(c).contains(Vector3d(0.19, 0, 0)));
}

TEST(CollisionWorld, RestingContactIsNotCollision) {
    CollisionWorld w;
    w.add(Box{Vector3d(1, 1, 0.04)}, Pose::fromXyz(0, 0, 0.73));
    w.add(Box{Vector3d(0.05, 0.05, 0.05)}, Pose::fromXyz(0.1, 0.2, 0.775));
    w.add(geometry::Cylinder{0.03, 0.1}, Pose::fromXyz(-0.2, 0.1, 0.8));
    EXPECT_FALSE(w.inCollision());
    EXPECT_TRUE(w.contacts().empty());
}

} // namespace
} // namespace ts::collision
