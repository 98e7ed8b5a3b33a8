// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "world/furniture.h"
#include "world/scene.h"

namespace ts::world {
namespace {

using Eigen::Vector3d;
using geometry::Pose;

Entity cube(std::string name, EntityId parent, std::string surface, Pose local) {
    Entity e;
    e.name = std::move(name);
    e.parent = parent;
    e.parentSurface = std::move(surface);
    e.local = local;
    e.graspable = true;
    e.shapes.push_back({geometry::Box{Vector3d::Constant(0.05)}, {}, {}});
    return e;
}

TEST(Scene, GlobalPoseComposesUpTheTree) {
    Scene s;
    const auto table = *s.add(*makeTable("table-1", {}, Pose::fromXyzYaw(2, 1, 0, M_PI / 2)));
    const auto c = *s.add(cube("cube1", table, "top", Pose::fromXyz(0.1, 0, 0.025)));
    // The table's top is at 0.75; +x of the table points along world +y.
    const Pose g = s.globalPose(c);
    EXPECT_TRUE(g.position.isApprox(Vector3d(2, 1.1, 0.775), 1e-12)) << g.position.transpose();
    EXPECT_NEAR(g.yaw(), M_PI / 2, 1e-12);
    EXPECT_TRUE(s.surfacePose(table, "top")->position.isApprox(Vector3d(2, 1, 0.75), 1e-12));
    // A child of the cube (entity frame).
    const auto d = *s.add(cube("cube2", c, "", Pose::fromXyz(0, 0, 0.05)));
    EXPECT_TRUE(s.globalPose(d).position.isApprox(Vector3d(2, 1.1, 0.825), 1e-12));
    EXPECT_EQ(s.descendants(table), (std::vector<EntityId>{c, d}));
    EXPECT_TRUE(s.isAncestor(table, d));
    EXPECT_FALSE(s.isAncestor(d, table));
}

TEST(Scene, ReparentKeepsGlobalPose) {
    Scene s;
    const auto t1 = *s.add(*makeTable("table-1", {}, Pose::fromXyz(1, 0, 0)));
    const auto t2 = *s.add(*makeTable("table-2", {}, Pose::fromXyzYaw(-1, 2, 0, 0.7)));
    Entity gripper;
    gripper.name = "gripper";
    gripper.kind = EntityKind::Frame;
    gripper.local =
        Pose(Vector3d(0.3, 0.2, 1.0),
             Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Vector3d(1, 1, 0).normalized())));
    const auto g = *s.add(std::move(gripper));
    const auto c = *s.add(cube("cube1", t1, "top", Pose::fromXyz(0, 0, 0.025)));
    const Pose before = s.globalPose(c);
    ASSERT_TRUE(s.reparent(c, g)); // attach to the gripper
    EXPECT_TRUE(s.globalPose(c).isApprox(before, 1e-12));
    // Moving the gripper carries the cube.
    ASSERT_TRUE(s.setLocalPose(g, Pose::fromXyz(0, 0, 1)));
    EXPECT_FALSE(s.globalPose(c).isApprox(before, 1e-6));
    const Pose carried = s.globalPose(c);
    ASSERT_TRUE(s.reparent(c, t2, "top")); // place
    EXPECT_TRUE(s.globalPose(c).isApprox(carried, 1e-12));
    EXPECT_EQ(s.find(c)->parentSurface, "top");
    // Global pose setter.
    ASSERT_TRUE(s.setGlobalPose(c, Pose::fromXyz(-1, 2, 0.775)));
    EXPECT_TRUE(s.find(c)->local.position.isApprox(Vector3d(0, 0, 0.025), 1e-12));
}

TEST(Scene, RejectsCyclesDuplicatesAndUnknowns) {
    Scene s;
    const auto a = *s.add(cube("a", kWorld, "", Pose()));
    const auto b = *s.add(cube("b", a, "", Pose()));
    EXPECT_FALSE(s.reparent(a, b)); // cycle
    EXPECT_FALSE(s.reparent(a, a));
    EXPECT_FALSE(s.add(cube("a", kWorld, "", Pose())));
    EXPECT_FALSE(s.add(cube("world", kWorld, "", Pose())));
    EXPECT_FALSE(s.add(cube("c", EntityId{99}, "", Pose())));
    EXPECT_FALSE(s.add(cube("c", a, "nope", Pose())));
    Entity bad = cube("bad", kWorld, "", Pose());
    bad.shapes[0].shape = geometry::Box{Vector3d(0.1, -1, 0.1)};
    EXPECT_FALSE(s.add(bad));
    EXPECT_FALSE(s.rename(b, "a"));
    ASSERT_TRUE(s.rename(b, "bee"));
    EXPECT_EQ(s.idOf("bee"), b);
    EXPECT_FALSE(s.idOf("b"));
}

TEST(Scene, RemoveReparentsChildrenToTheWorld) {
    Scene s;
    const auto t = *s.add(*makeTable("t", {}, Pose::fromXyz(1, 1, 0)));
    const auto c = *s.add(cube("c", t, "top", Pose::fromXyz(0, 0, 0.025)));
    const Pose before = s.globalPose(c);
    const auto rev = s.revision();
    ASSERT_TRUE(s.remove(t));
    EXPECT_GT(s.revision(), rev);
    EXPECT_EQ(s.find(c)->parent, kWorld);
    EXPECT_TRUE(s.globalPose(c).isApprox(before, 1e-12));
    EXPECT_EQ(s.size(), 1u);
    // Ids are never reused.
    const auto d = *s.add(cube("d", kWorld, "", Pose()));
    EXPECT_NE(d, t);
}

TEST(Furniture, TableAndShelfGeometry) {
    TableParams tp;
    tp.width = 1.2;
    tp.depth = 0.8;
    tp.height = 0.74;
    const Entity t = *makeTable("t", tp);
    ASSERT_EQ(t.shapes.size(), 5u);
    ASSERT_EQ(t.surfaces.size(), 1u);
    EXPECT_NEAR(t.surfaces[0].entity_T_surface.position.z(), 0.74, 1e-12);
    EXPECT_DOUBLE_EQ(t.surfaces[0].sizeX, 1.2);
    geometry::Aabb box;
    for (const auto& s : t.shapes)
        box.extend(geometry::shapeAabb(s.shape, s.entity_T_shape));
    EXPECT_TRUE(box.min.isApprox(Vector3d(-0.6, -0.4, 0), 1e-12));
    EXPECT_TRUE(box.max.isApprox(Vector3d(0.6, 0.4, 0.74), 1e-12));

    ShelfParams sp;
    sp.boards = 3;
    sp.bottom = 0.4;
    sp.spacing = 0.4;
    sp.height = 1.5;
    const Entity sh = *makeShelf("s", sp);
    ASSERT_EQ(sh.surfaces.size(), 3u);
    EXPECT_EQ(sh.surfaces[2].name, "board-3");
    EXPECT_NEAR(sh.surfaces[2].entity_T_surface.position.z(), 1.2, 1e-12);
    EXPECT_NEAR(sh.surfaces[0].clearance, 0.4 - sp.thickness, 1e-12);
    EXPECT_NEAR(sh.surfaces[2].clearance, 1.5 - sp.thickness - 1.2, 1e-12);
    sp.boards = 5; // 0.4 + 4 * 0.4 = 2.0 > 1.5
    EXPECT_FALSE(makeShelf("s", sp));
    tp.height = -1;
    EXPECT_FALSE(makeTable("t", tp));
}

} // namespace
} // namespace ts::world
