// SPDX-License-Identifier: Apache-2.0
// Every bundled world loads cleanly, starts collision-free, has every item resting on a support
// surface at a height the TIAGo reaches, and leaves the robot's start pose free on the grid map.
#include <map>
#include <tuple>

#include <gtest/gtest.h>

#include "collision/scene_collision.h"
#include "world/grid_map.h"
#include "world/support.h"
#include "world/world_file.h"

namespace ts {
namespace {

struct Expect {
    const char* file;
    int items;
    int goals;
};

class BundledWorld : public ::testing::TestWithParam<Expect> {};

TEST_P(BundledWorld, LoadsCleanAndPlausible) {
    const Expect ex = GetParam();
    const std::string path = std::string(TS_SOURCE_DIR) + "/worlds/" + ex.file;
    const world::LoadReport report = world::loadWorldReport(path);
    for (const auto& e : report.errors)
        ADD_FAILURE() << e.format();
    for (const auto& w : report.warnings)
        ADD_FAILURE() << "warning: " << w.format();
    ASSERT_TRUE(report.document);
    const world::WorldDocument& doc = *report.document;
    const world::Scene& scene = doc.scene;

    int items = 0;
    scene.forEach([&](const world::Entity& e) {
        if (e.kind != world::EntityKind::Item) return;
        ++items;
        const auto under = world::surfaceUnder(scene, e.id);
        ASSERT_TRUE(under) << e.name << " rests on no support surface";
        const double h = scene.surfacePose(under->owner, under->surface)->position.z();
        // Within the boards the TIAGo reaches (tests/tamp/test_reach.cpp: 0.40-1.30 m
        // with 0.25 m clear; the warehouse's lowest board is at 0.35 m, its highest 1.31 m).
        EXPECT_GE(h, 0.3) << e.name;
        EXPECT_LE(h, 1.35) << e.name;
        EXPECT_TRUE(e.graspable) << e.name;
    });
    EXPECT_EQ(items, ex.items);
    EXPECT_EQ(static_cast<int>(doc.goals.size()), ex.goals);
    EXPECT_TRUE(world::floatingItems(scene).empty());

    collision::CollisionWorld cw;
    collision::SceneCollision sc(scene, cw);
    for (const auto& c : sc.entityContacts())
        ADD_FAILURE() << scene.find(c.a)->name << " collides with " << scene.find(c.b)->name << " ("
                      << c.depth << " m)";

    // The base fits at its start pose, and next to every piece of furniture.
    world::GridMapOptions opt;
    opt.include = {Eigen::Vector2d(doc.robot.x, doc.robot.y)};
    const world::GridMap map = world::buildGridMap(scene, opt);
    EXPECT_TRUE(world::isFree(map.dilated, doc.robot.x, doc.robot.y));
    scene.forEach([&](const world::Entity& e) {
        if (e.kind != world::EntityKind::Furniture) return;
        const auto c = map.dilated.cellAt(scene.globalPose(e.id).position.x(),
                                          scene.globalPose(e.id).position.y());
        const auto free = world::nearestFreeCell(map.dilated, c, 1.2);
        EXPECT_TRUE(free) << "no free cell within 1.2 m of " << e.name;
    });

    // Canonical round trip.
    const std::string once = world::saveWorldToString(doc);
    auto again = world::loadWorldFromString(once);
    ASSERT_TRUE(again) << again.error().format();
    EXPECT_EQ(world::saveWorldToString(*again), once);
}

INSTANTIATE_TEST_SUITE_P(
    Worlds, BundledWorld,
    ::testing::Values(Expect{"library.xml", 11, 11}, Expect{"hampered.xml", 25, 1},
                      Expect{"close_quarters.xml", 22, 1}, Expect{"tabletop.xml", 3, 1},
                      Expect{"shelf.xml", 4, 4}, Expect{"kitchen.xml", 4, 3},
                      Expect{"warehouse.xml", 60, 20}, Expect{"library-40.xml", 40, 12}));

// The generated worlds have the sizes issue 17 asks for (scripts/gen-worlds).
TEST(BundledWorld, WarehouseAndLibrary40HaveTheirShelves) {
    for (auto [file, shelves, boards, tables] :
         {std::tuple{"warehouse.xml", 6, 4, 3}, std::tuple{"library-40.xml", 4, 3, 1}}) {
        SCOPED_TRACE(file);
        auto doc = world::loadWorld(std::string(TS_SOURCE_DIR) + "/worlds/" + file);
        ASSERT_TRUE(doc) << doc.error().format();
        int s = 0, t = 0;
        doc->scene.forEach([&](const world::Entity& e) {
            if (e.furniture == world::FurnitureType::Shelf) {
                ++s;
                EXPECT_EQ(static_cast<int>(e.surfaces.size()), boards) << e.name;
            }
            if (e.furniture == world::FurnitureType::Table) ++t;
        });
        EXPECT_EQ(s, shelves);
        EXPECT_EQ(t, tables);
    }
}

TEST(BundledWorld, LibraryMatchesTheThesis) {
    auto doc = world::loadWorld(std::string(TS_SOURCE_DIR) + "/worlds/library.xml");
    ASSERT_TRUE(doc) << doc.error().format();
    std::map<std::string, int> perShelf;
    int shelves = 0;
    doc->scene.forEach([&](const world::Entity& e) {
        if (e.furniture == world::FurnitureType::Shelf) ++shelves;
        if (e.kind == world::EntityKind::Item) ++perShelf[doc->scene.find(e.parent)->name];
    });
    EXPECT_EQ(shelves, 12);
    EXPECT_EQ(perShelf["shelf-11"], 2);
    EXPECT_EQ(perShelf["shelf-8"], 2);
    EXPECT_TRUE(doc->scene.find("table-2"));
    for (const auto& g : doc->goals)
        EXPECT_EQ(g.owner(), *doc->scene.idOf("table-2"));
}

TEST(BundledWorld, HamperedDisablesTopGrasps) {
    for (const char* f : {"hampered.xml", "close_quarters.xml"}) {
        auto doc = world::loadWorld(std::string(TS_SOURCE_DIR) + "/worlds/" + f);
        ASSERT_TRUE(doc) << doc.error().format();
        EXPECT_FALSE(doc->planner.topGraspAllowed) << f;
    }
}

} // namespace
} // namespace ts
