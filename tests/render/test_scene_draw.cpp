// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "render/scene_draw.h"
#include "render_fixture.h"
#include "robot/tiago.h"
#include "world/world_file.h"

namespace ts::render {
namespace {

constexpr const char* kWorld = R"(<?xml version="1.0"?>
<world version="1" name="mini">
  <robot x="-0.8" y="0.1" yaw="0.3"/>
  <table name="table-1">
    <size width="1" depth="0.6" height="0.75"/>
    <position x="0" y="0" z="0"/>
  </table>
  <object>
    <name name="c1"/>
    <color r="1" g="0" b="0"/>
    <size x="0.05" y="0.05" z="0.05"/>
    <position x="0.1" y="0" z="0.025"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <object>
    <name name="c2"/>
    <color r="0" g="0" b="1"/>
    <size x="0.05" y="0.05" z="0.05"/>
    <position x="-0.1" y="0.05" z="0.025"/>
    <orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
    <reference ref="table-1"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
</world>)";

world::WorldDocument mini() {
    auto doc = world::loadWorldFromString(kWorld);
    EXPECT_TRUE(doc.has_value()) << (doc ? "" : doc.error().format());
    return doc ? std::move(*doc) : world::WorldDocument{};
}

std::size_t shapeCount(const world::Scene& scene) {
    std::size_t n = 0;
    scene.forEach([&](const world::Entity& e) { n += e.shapes.size(); });
    return n;
}

TEST(SceneDraw, EveryShapeBecomesAnItemWithItsEntityPickIdAndColour) {
    const auto doc = mini();
    const auto c1 = doc.scene.idOf("c1");
    ASSERT_TRUE(c1.has_value());
    SceneDrawOptions opt;
    opt.selected = {*c1};
    const DrawData d = fromScene(doc.scene, opt);
    EXPECT_EQ(d.items.size(), shapeCount(doc.scene));
    int selected = 0;
    for (const auto& item : d.items) {
        EXPECT_NE(item.entityId, 0u);
        const world::Entity* e = doc.scene.find(entityOfPick(item.entityId));
        ASSERT_NE(e, nullptr);
        EXPECT_EQ(item.color, toRgba(e->colour));
        if (item.flags & kSelected) {
            ++selected;
            EXPECT_EQ(e->name, "c1");
            // On the table top: its centre is at the table's height plus half its size.
            EXPECT_NEAR(item.world_T_shape.translation().z(), 0.75 + 0.025, 1e-9);
        }
    }
    EXPECT_EQ(selected, 1);
    opt.hidden = {*c1};
    EXPECT_EQ(fromScene(doc.scene, opt).items.size(), shapeCount(doc.scene) - 1);
}

TEST(SceneDraw, EditorStateUnpickableSurfaceTintsAndGhosts) {
    // What the GUI's viewport asks of the one builder: the dragged entity drawn but not
    // pickable, every support surface tinted (the hovered owner's brighter), goal ghosts.
    const auto doc = mini();
    const auto c1 = *doc.scene.idOf("c1");
    const auto table = *doc.scene.idOf("table-1");
    SceneDrawOptions opt;
    opt.unpickable = {c1};
    opt.hovered = {table};
    opt.highlightSurfaces = true;
    const geometry::Pose ghostPose = geometry::Pose::fromXyzYaw(2, 0, 0.5, 0);
    opt.ghosts = {{c1, ghostPose}};
    DrawData d;
    addScene(d, doc.scene, opt);
    ASSERT_EQ(d.items.size(), shapeCount(doc.scene) + 1);
    int ghosts = 0, unpickable = 0;
    for (const auto& item : d.items) {
        if (item.flags & kGhost) {
            ++ghosts;
            EXPECT_TRUE(item.flags & kNoPick);
            EXPECT_TRUE(item.world_T_shape.translation().isApprox(ghostPose.position));
        } else if (item.flags & kNoPick) {
            ++unpickable;
            EXPECT_EQ(entityOfPick(item.entityId), c1);
        }
    }
    EXPECT_EQ(ghosts, 1);
    EXPECT_EQ(unpickable, 1);
    // Every support surface is lit, the table's and the flat tops of items (which can be
    // destinations too); only the hovered owner's get the brighter tint.
    std::size_t allSurfaces = 0, tableSurfaces = 0;
    for (const auto id : doc.scene.ids()) allSurfaces += doc.scene.find(id)->surfaces.size();
    ASSERT_EQ(d.surfaces.size(), allSurfaces);
    for (const auto& s : d.surfaces) {
        const bool onTable = entityOfPick(s.entityId) == table;
        tableSurfaces += onTable ? 1 : 0;
        EXPECT_EQ(s.color, onTable ? kSurfaceHoverTint : kSurfaceTint);
    }
    EXPECT_EQ(tableSurfaces, doc.scene.find(table)->surfaces.size());
    opt.hovered.clear();
    DrawData plain;
    addScene(plain, doc.scene, opt);
    ASSERT_FALSE(plain.surfaces.empty());
    EXPECT_EQ(plain.surfaces.front().color, kSurfaceTint);
}

TEST(SceneDraw, TheSilhouetteStandsAtTheBasePoseWithThePickId) {
    DrawData d;
    addRobotSilhouette(d, 1.0, -2.0, 0.5, kSelected, 77u);
    ASSERT_FALSE(d.items.empty());
    for (const auto& item : d.items) {
        EXPECT_EQ(item.entityId, 77u);
        EXPECT_TRUE(item.flags & kSelected);
        EXPECT_LT((item.world_T_shape.translation().head<2>() - Eigen::Vector2d(1, -2)).norm(),
                  0.4);
    }
}

TEST(SceneDraw, RobotVisualsAtTheStartPoseAndAnAttachedItemFollowsTheGripper) {
    auto model = robot::tiago::loadTiago();
    ASSERT_TRUE(model) << model.error().format();
    const auto doc = mini();
    const auto& m = **model;
    std::size_t visuals = 0;
    for (const auto& link : m.links())
        visuals += link.visuals.size();
    const Eigen::VectorXd q = startConfiguration(m, doc.robot);
    EXPECT_DOUBLE_EQ(q[robot::tiago::kBaseX], -0.8);
    EXPECT_DOUBLE_EQ(q[robot::tiago::kBaseYaw], 0.3);
    DrawData d;
    RobotDrawOptions opt;
    const auto c1 = *doc.scene.idOf("c1");
    geometry::Pose grasp_T_item = geometry::Pose::fromXyz(0, 0, 0.01);
    opt.attached.push_back({c1, -1, grasp_T_item});
    addRobot(d, m, q, opt, &doc.scene);
    ASSERT_EQ(d.items.size(), visuals + 1);
    for (std::size_t i = 0; i < visuals; ++i)
        EXPECT_EQ(d.items[i].entityId, kRobotPickId);
    const auto poses = robotFramePoses(m, q);
    const Eigen::Vector3d expected = poses[std::size_t(m.graspFrame())] * grasp_T_item.position;
    EXPECT_LT((d.items.back().world_T_shape.translation() - expected).norm(), 1e-9);
    EXPECT_EQ(d.items.back().entityId, pickId(c1));
    // The base footprint is where the world file puts the robot.
    const auto base = m.findFrame(robot::tiago::kBaseFrame);
    ASSERT_TRUE(base.has_value());
    EXPECT_NEAR(poses[std::size_t(*base)].translation().x(), -0.8, 1e-9);
    EXPECT_NEAR(poses[std::size_t(*base)].translation().y(), 0.1, 1e-9);
}

TEST(SceneDraw, ArrowsSurfacesAndPathsAttachToTheScene) {
    const auto doc = mini();
    const auto c1 = *doc.scene.idOf("c1");
    const auto c2 = *doc.scene.idOf("c2");
    DrawData d;
    addBlockArrow(d, doc.scene, c2, c1);
    ASSERT_EQ(d.arrows.size(), 1u);
    EXPECT_EQ(d.arrows[0].label, "block c2 c1");
    EXPECT_NEAR(d.arrows[0].from.z(), 0.75 + 0.05 + 0.01, 1e-9);
    const auto surfaces = world::allSurfaces(doc.scene);
    ASSERT_FALSE(surfaces.empty());
    addSurfaceHighlight(d, doc.scene, surfaces.front());
    ASSERT_EQ(d.surfaces.size(), 1u);
    EXPECT_NEAR(d.surfaces[0].world_T_surface.translation().z(), 0.75, 1e-9);
    addBasePath(d, {{0, 0, 0}, {1, 0, 0.2}});
    EXPECT_EQ(d.polylines.size(), 1u);
    addBlockArrow(d, doc.scene, world::EntityId{999}, c1); // unknown: nothing added
    EXPECT_EQ(d.arrows.size(), 1u);
}

TEST(SceneDraw, PickingTheRenderedWorldFindsTheItemUnderItsCentre) {
    TS_REQUIRE_GL(gl);
    const auto doc = mini();
    DrawData d = fromScene(doc.scene, {}, NamedView::Top, 1.0);
    const auto c1 = *doc.scene.idOf("c1");
    const Eigen::Vector3d centre = doc.scene.globalPose(c1).position;
    const Eigen::Vector4d clip = d.camera.projection(1.0) * d.camera.view() * centre.homogeneous();
    const int px = int((clip.x() / clip.w() * 0.5 + 0.5) * 200);
    const int py = int((0.5 - clip.y() / clip.w() * 0.5) * 200);
    const auto hit = gl->renderer->pick(d, 200, 200, px, py);
    ASSERT_TRUE(hit.has_value());
    EXPECT_EQ(entityOfPick(hit->entityId), c1);
    EXPECT_NEAR(hit->point.z(), 0.8, 2e-3);
}

} // namespace
} // namespace ts::render
