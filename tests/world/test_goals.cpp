// SPDX-License-Identifier: Apache-2.0
// Goals as a model (issue 15): parsed once into entity ids, written from the current names,
// refused at load with file:line when they name a missing entity or are negated (issue 19
// item 7); PDDL names derived once, unique and reversible; items with a flat top offer "top".
#include <gtest/gtest.h>

#include "world/furniture.h"
#include "world/goal.h"
#include "world/pddl_names.h"
#include "world/world_file.h"

namespace ts::world {
namespace {

constexpr const char* kTwoTables = R"(<world version="1">
<table name="table-1"><size width="0.8" depth="0.6" height="0.72"/><position x="1"/></table>
<table name="table-2"><size width="0.8" depth="0.6" height="0.72"/><position x="-1"/></table>
<object><name name="cube1"/><size x="0.05" y="0.05" z="0.05"/><position x="0" y="0" z="0.025"/><reference ref="table-1"/><shape shape="box"/><graspable graspable="true"/></object>
)";

std::string world(const std::string& rest) {
    return std::string(kTwoTables) + rest + "</world>\n";
}

Entity box(const std::string& name, double x, double y, double z) {
    Entity e;
    e.name = name;
    e.shapes.push_back({geometry::Box{Eigen::Vector3d(x, y, z)}, {}, ""});
    return e;
}

TEST(Goals, HoldEntityIdsAndAreWrittenWithTheCurrentNames) {
    auto doc = loadWorldFromString(world("<goal>(attached_to cube1 table-2)</goal>\n"));
    ASSERT_TRUE(doc) << doc.error().format();
    ASSERT_EQ(doc->goals.size(), 1u);
    const Goal& g = doc->goals.front();
    EXPECT_EQ(g.predicate, "attached_to");
    EXPECT_EQ(g.item(), doc->scene.idOf("cube1"));
    EXPECT_EQ(g.owner(), doc->scene.idOf("table-2"));
    ASSERT_TRUE(doc->scene.rename(g.item(), "Würfel"));
    EXPECT_EQ(goalText(g, doc->scene), "(attached_to Würfel table-2)");
    // A name that is not one token is written as its symbol and reads back as the same entity.
    ASSERT_TRUE(doc->scene.rename(g.item(), "Würfel 1"));
    EXPECT_EQ(goalText(g, doc->scene), "(attached_to w__rfel_1 table-2)");
    auto back = loadWorldFromString(saveWorldToString(*doc));
    ASSERT_TRUE(back) << back.error().format();
    ASSERT_EQ(back->goals.size(), 1u);
    EXPECT_EQ(back->scene.find(back->goals.front().item())->name, "Würfel 1");
}

TEST(Goals, AGoalNamingAMissingEntityIsALoadErrorWithFileAndLine) {
    const LoadReport r =
        loadWorldReportFromString(world("<goal>(attached_to ghost table-2)</goal>\n"), "w.xml");
    ASSERT_FALSE(r.document);
    ASSERT_EQ(r.errors.size(), 1u);
    ASSERT_TRUE(r.errors.front().location);
    EXPECT_EQ(r.errors.front().location->file, "w.xml");
    EXPECT_EQ(r.errors.front().location->line, 5);
    EXPECT_NE(r.errors.front().message.find("'ghost' is not an entity"), std::string::npos)
        << r.errors.front().format();
}

TEST(Goals, NegatedGoalsAreRefusedAsBadInput) {
    auto doc = loadWorldFromString(world(""));
    ASSERT_TRUE(doc);
    auto g = parseGoal("(not (attached_to cube1 table-1))", doc->scene);
    ASSERT_FALSE(g);
    EXPECT_EQ(g.error().code, core::ErrorCode::BadInput);
    EXPECT_NE(g.error().message.find("negated goals are not supported"), std::string::npos);
    const LoadReport r = loadWorldReportFromString(
        world("<goal>(not (attached_to cube1 table-1))</goal>\n"), "n.xml");
    ASSERT_FALSE(r.document);
    EXPECT_EQ(r.errors.front().location->line, 5);
}

TEST(Goals, TheParserReadsEntityNamesPddlNamesAndTheRobot) {
    auto doc = loadWorldFromString(world(""));
    ASSERT_TRUE(doc);
    ASSERT_TRUE(doc->scene.rename(*doc->scene.idOf("cube1"), "Cube 1"));
    auto byPddl = parseGoal("( ATTACHED_TO  cube_1\ttable-2 )", doc->scene);
    ASSERT_TRUE(byPddl) << byPddl.error().format();
    EXPECT_EQ(byPddl->item(), doc->scene.idOf("Cube 1"));
    auto held = parseGoal("(attached_to cube_1 robot)", doc->scene);
    ASSERT_TRUE(held);
    EXPECT_EQ(held->owner(), kRobotArg);
    EXPECT_EQ(goalText(*held, doc->scene), "(attached_to cube_1 robot)"); // one token
    for (const char* bad : {"attached_to cube_1 table-2", "(attached_to cube_1", "(a) b",
                            "(attached_to (cube_1) table-2)", "()", "(attached_to nothing t)"})
        EXPECT_FALSE(parseGoal(bad, doc->scene)) << bad;
}

TEST(Goals, EraseGoalsNamingAnEntity) {
    auto doc = loadWorldFromString(world("<goal>(attached_to cube1 table-2)</goal>\n"));
    ASSERT_TRUE(doc);
    std::vector<Goal> goals = doc->goals;
    EXPECT_EQ(eraseGoalsNaming(goals, *doc->scene.idOf("table-1")), 0u);
    EXPECT_EQ(eraseGoalsNaming(goals, *doc->scene.idOf("table-2")), 1u);
    EXPECT_TRUE(goals.empty());
}

// The repro of issue 15: every name a world accepts gets its own symbol, names that are
// symbols already keep theirs, and the map goes both ways.
TEST(PddlNames, UniqueReversibleAndOwnNamesFirst) {
    const std::vector<std::vector<std::pair<std::string, std::string>>> cases = {
        {{"Cylinder", "cylinder_2"}, {"cylinder", "cylinder"}},
        {{"cyl.1", "cyl_1_2"}, {"cyl_1", "cyl_1"}},
        {{"Cube", "cube_3"}, {"cube", "cube"}, {"cube_2", "cube_2"}},
        {{"würfel", "w__rfel"}},
        {{"robot", "robot_2"}, {"up_pos", "up_pos_2"}, {"3d", "o3d"}, {"and", "and_2"}},
    };
    for (const auto& names : cases) {
        Scene scene;
        for (const auto& [name, symbol] : names)
            ASSERT_TRUE(scene.add(box(name, 0.1, 0.1, 0.1)));
        const PddlNames symbols(scene);
        for (const auto& [name, symbol] : names) {
            const EntityId id = *scene.idOf(name);
            EXPECT_EQ(symbols.of(id), symbol) << name;
            EXPECT_EQ(symbols.entity(symbol), id) << name;
            EXPECT_EQ(pddlSafeName(symbols.of(id)), symbols.of(id));
        }
        EXPECT_EQ(symbols.bySymbol().size(), names.size());
    }
}

TEST(PddlNames, GoalsOverCollidingNamesNameTheRightEntity) {
    Scene scene;
    ASSERT_TRUE(scene.add(box("Cylinder", 0.1, 0.1, 0.1)));
    ASSERT_TRUE(scene.add(box("cylinder", 0.1, 0.1, 0.1)));
    ASSERT_TRUE(scene.add(box("t", 1, 1, 0.1)));
    auto g = parseGoal("(attached_to cylinder t)", scene);
    ASSERT_TRUE(g);
    EXPECT_EQ(g->item(), scene.idOf("cylinder"));
    auto h = parseGoal("(attached_to Cylinder t)", scene);
    ASSERT_TRUE(h);
    EXPECT_EQ(h->item(), scene.idOf("Cylinder"));
    EXPECT_EQ(PddlNames(scene).of(h->item()), "cylinder_2");
}

// Issue 15 "items can be destinations": a flat top is a surface, a round or slanted one not.
TEST(FlatTop, BoxesUprightCylindersAndFlatMeshesOfferTop) {
    auto top = [](const Entity& e) { return flatTopSurfaceOf(e); };
    const Entity tray = box("tray", 0.3, 0.2, 0.02);
    ASSERT_TRUE(top(tray));
    EXPECT_EQ(top(tray)->name, "top");
    EXPECT_NEAR(top(tray)->sizeX, 0.3, 1e-12);
    EXPECT_NEAR(top(tray)->entity_T_surface.position.z(), 0.01, 1e-12);

    Entity can;
    can.shapes.push_back({geometry::Cylinder{0.05, 0.2}, {}, ""});
    ASSERT_TRUE(top(can));
    Entity lying = can;
    lying.shapes.front().entity_T_shape = geometry::Pose(
        Eigen::Vector3d::Zero(),
        Eigen::Quaterniond(Eigen::AngleAxisd(1.5707963, Eigen::Vector3d::UnitX())));
    EXPECT_FALSE(top(lying));
    Entity ball;
    ball.shapes.push_back({geometry::Sphere{0.05}, {}, ""});
    EXPECT_FALSE(top(ball));

    // A mesh: a unit-ish block (flat top) and a pyramid (pointed top).
    auto mesh = [](std::vector<Eigen::Vector3d> v, std::vector<std::array<std::uint32_t, 3>> t) {
        auto data = std::make_shared<geometry::TriangleMesh>();
        data->vertices = std::move(v);
        data->triangles = std::move(t);
        Entity e;
        e.shapes.push_back({geometry::Mesh{data, "m.stl", 1.0}, {}, ""});
        return e;
    };
    const Entity slab = mesh({{0, 0, 0}, {0.2, 0, 0}, {0.2, 0.1, 0}, {0, 0.1, 0}, {0, 0, 0.05},
                              {0.2, 0, 0.05}, {0.2, 0.1, 0.05}, {0, 0.1, 0.05}},
                             {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4}});
    ASSERT_TRUE(top(slab));
    EXPECT_NEAR(top(slab)->sizeX, 0.2, 1e-12);
    EXPECT_NEAR(top(slab)->sizeY, 0.1, 1e-12);
    const Entity pyramid = mesh({{0, 0, 0}, {0.2, 0, 0}, {0.2, 0.2, 0}, {0, 0.2, 0}, {0.1, 0.1, 0.1}},
                                {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}, {0, 1, 2}});
    EXPECT_FALSE(top(pyramid));
}

TEST(FlatTop, AnEmptyTrayInAWorldFileHasATop) {
    auto doc = loadWorldFromString(world(
        R"(<object><name name="tray"/><size x="0.3" y="0.2" z="0.02"/><position x="0.2" y="0" z="0.01"/><reference ref="table-2"/><shape shape="box"/><graspable graspable="true"/></object>
<goal>(attached_to cube1 tray)</goal>
)"));
    ASSERT_TRUE(doc) << doc.error().format();
    const Entity* tray = doc->scene.find("tray");
    ASSERT_TRUE(tray);
    ASSERT_NE(tray->surface("top"), nullptr);
    EXPECT_NEAR(tray->surface("top")->sizeX, 0.3, 1e-12);
}

} // namespace
} // namespace ts::world
