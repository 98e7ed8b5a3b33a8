// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "collision/scene_collision.h"
#include "world/furniture.h"

namespace ts::collision {
namespace {

TEST(SceneCollision, MirrorsAndSyncsTheScene) {
    world::Scene scene;
    auto table = world::makeTable("table-1", {}, geometry::Pose::fromXyz(1, 0, 0));
    ASSERT_TRUE(table);
    const auto tid = *scene.add(std::move(*table));
    world::Entity cube;
    cube.name = "cube1";
    cube.graspable = true;
    cube.parent = tid;
    cube.parentSurface = "top";
    cube.local = geometry::Pose::fromXyz(0, 0, 0.025);
    cube.shapes.push_back({geometry::Box{Eigen::Vector3d::Constant(0.05)}, {}, {}});
    const auto cid = *scene.add(std::move(cube));

    CollisionWorld w;
    SceneCollision sc(scene, w);
    EXPECT_EQ(sc.objectsOf(tid).size(), 5u);
    EXPECT_EQ(sc.objectsOf(cid).size(), 1u);
    EXPECT_EQ(sc.entityOf(sc.objectsOf(cid)[0]), cid);
    EXPECT_FALSE(w.inCollision()); // resting contact and table parts

    // Sink the cube into the table top.
    ASSERT_TRUE(scene.setLocalPose(cid, geometry::Pose::fromXyz(0, 0, 0.0)));
    sc.sync(scene);
    const auto contacts = sc.entityContacts();
    ASSERT_EQ(contacts.size(), 1u);
    EXPECT_NEAR(contacts[0].depth, 0.025, 1e-6);
    sc.allowEntityPair(tid, cid);
    EXPECT_FALSE(w.inCollision());

    ASSERT_TRUE(scene.remove(cid));
    sc.sync(scene);
    EXPECT_TRUE(sc.objectsOf(cid).empty());
    EXPECT_EQ(w.size(), 5u);
}

} // namespace
} // namespace ts::collision
