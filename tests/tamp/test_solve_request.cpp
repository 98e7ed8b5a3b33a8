// SPDX-License-Identifier: Apache-2.0
// One solve request (issue 15): the world's goals, settings and seed as the loop's options,
// by the entities' PDDL names; every name a world accepts plans the right object; items with
// a flat top are destinations; a boxed-in item names its culprits (issue 19 item 10).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "core/paths.h"
#include "core/text_file.h"
#include "robot/tiago.h"
#include "tamp/geometric_backend.h"
#include "tamp/loop.h"
#include "tamp/solve_request.h"
#include "world/pddl_names.h"
#include "world/support.h"
#include "world/world_file.h"

namespace ts::tamp {
namespace {

std::string tabletopXml() {
    auto text = core::readTextFile(std::string(TS_SOURCE_DIR) + "/worlds/tabletop.xml");
    EXPECT_TRUE(text) << text.error().format();
    return text ? *text : std::string();
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
        s.replace(at, from.size(), to);
    return s;
}

/// tabletop.xml with cube1, cylinder1 and sphere1 renamed (in objects and goal alike).
world::WorldDocument renamed(const std::string& cube, const std::string& cylinder,
                             const std::string& sphere = "sphere1") {
    std::string xml = tabletopXml();
    xml = replaced(xml, "\"cube1\"", "\"" + cube + "\"");
    xml = replaced(xml, "\"cylinder1\"", "\"" + cylinder + "\"");
    xml = replaced(xml, "\"sphere1\"", "\"" + sphere + "\"");
    xml = replaced(xml, "(attached_to cylinder1 ", "(attached_to " + cylinder + " ");
    auto doc = world::loadWorldFromString(xml, std::string(TS_SOURCE_DIR) + "/worlds/x.xml");
    EXPECT_TRUE(doc) << doc.error().format();
    return doc ? std::move(*doc) : world::WorldDocument{};
}

// The lower bound of a record's metrics assumes the executors' speed limits: the URDF's for
// torso and arm, the planar base's for the base (tiago.md: 1.0 m/s, 2.09 rad/s).
TEST(SolveRequest, CarriesTheRobotModelsSpeedLimits) {
    auto model = robot::tiago::loadTiago();
    ASSERT_TRUE(model) << model.error().format();
    const MotionLimits limits = executorLimits();
    ASSERT_EQ(limits.jointVelocity.size(), robot::tiago::kArmTorsoJoints.size());
    for (const robot::Joint& j : (*model)->joints()) {
        if (j.name == "base_x_joint") {
            EXPECT_DOUBLE_EQ(limits.baseSpeed, j.velocity);
            continue;
        }
        if (j.name == "base_yaw_joint") {
            EXPECT_DOUBLE_EQ(limits.baseYawRate, j.velocity);
            continue;
        }
        auto it = limits.jointVelocity.find(j.name);
        if (it != limits.jointVelocity.end()) {
            EXPECT_GT(j.velocity, 0.0) << j.name;
            EXPECT_DOUBLE_EQ(it->second, j.velocity) << j.name;
        }
    }
    for (const char* name : robot::tiago::kArmTorsoJoints)
        EXPECT_TRUE(limits.jointVelocity.contains(name)) << name;
    EXPECT_DOUBLE_EQ(limits.baseSpeed, 1.0);
    EXPECT_DOUBLE_EQ(limits.baseYawRate, 2.09);
    auto doc = world::loadWorldFromString(tabletopXml(), "tabletop.xml");
    ASSERT_TRUE(doc) << doc.error().format();
    auto o = solveOptions(*doc);
    ASSERT_TRUE(o) << o.error().format();
    EXPECT_EQ(o->limits.jointVelocity, limits.jointVelocity);
    EXPECT_EQ(o->limits.baseSpeed, limits.baseSpeed);
}

TEST(SolveRequest, MadeFromTheWorldsGoalsSettingsAndSeed) {
    world::WorldDocument doc = renamed("Cylinder", "cylinder");
    doc.planner.maxIterations = 0; // clamped to one iteration, whoever asks
    doc.planner.timeBudget = 12;
    auto o = solveOptions(doc, doc.goals, doc.planner, 77);
    ASSERT_TRUE(o) << o.error().format();
    ASSERT_EQ(o->goal.size(), 1u);
    EXPECT_EQ(o->goal.front().toString(), "(attached_to cylinder table-2)");
    EXPECT_EQ(o->seed, 77u);
    EXPECT_EQ(o->maxIterations, 1);
    EXPECT_EQ(o->timeoutSeconds, 12);
    EXPECT_TRUE(o->pins.empty());
    EXPECT_FALSE(solveOptions(doc, {}, doc.planner, 1));
    // A goal over an entity the world does not have is refused, not planned.
    world::Goal ghost = world::placementGoal(world::EntityId{999}, *doc.scene.idOf("table-2"));
    EXPECT_FALSE(solveOptions(doc, {ghost}, doc.planner, 1));
}

TEST(SolveRequest, PinsGoByTheItemsSymbol) {
    auto doc = world::loadWorld(std::string(TS_SOURCE_DIR) + "/worlds/tabletop-pinned.xml");
    ASSERT_TRUE(doc) << doc.error().format();
    auto o = solveOptions(*doc);
    ASSERT_TRUE(o) << o.error().format();
    ASSERT_EQ(o->pins.size(), 1u);
    EXPECT_TRUE(o->pins.contains("cube1"));
    EXPECT_EQ(o->pins.at("cube1").surface, "top");
}

struct NamedRun {
    SolveResult result;
    world::Scene scene; ///< the backend's scene at the end
};

NamedRun solveWorld(const world::WorldDocument& doc, std::uint64_t seed = 1) {
    NamedRun run;
    auto model = robot::tiago::loadTiago();
    EXPECT_TRUE(model);
    auto domain = loadTiagoDomain();
    EXPECT_TRUE(domain);
    auto o = solveOptions(doc, doc.goals, doc.planner, seed);
    EXPECT_TRUE(o) << (o ? "" : o.error().format());
    if (!model || !domain || !o) return run;
    o->timeoutSeconds = 120;
    auto backend = GeometricBackend::create(doc, *model, seed);
    EXPECT_TRUE(backend);
    if (!backend) return run;
    auto planner = makePddlPlanner();
    run.result = solve(**backend, *planner, *domain, *o);
    run.scene = (*backend)->scene();
    return run;
}

// Issue 15's repro: names that collide after lower-casing or sanitising, and a non-ASCII
// name. Today the box is carried and "solved" is reported, or the planner refuses with a
// duplicate or unknown object. Each must move the named cylinder onto table-2.
TEST(SolveRequest, EveryNameTheWorldAcceptsPlansTheRightObject) {
    struct Case {
        const char *cube, *cylinder, *sphere;
    };
    for (const Case& c : {Case{"Cylinder", "cylinder", "sphere1"}, Case{"cyl.1", "cyl_1", "s"},
                          Case{"cyl_1", "cyl.1", "s"}, Case{"cube", "cube_2", "Cube"},
                          Case{"cube1", "würfel", "sphere1"}}) {
        SCOPED_TRACE(std::string(c.cube) + " / " + c.cylinder + " / " + c.sphere);
        const world::WorldDocument doc = renamed(c.cube, c.cylinder, c.sphere);
        const world::Entity* cubeBefore = doc.scene.find(c.cube);
        ASSERT_TRUE(cubeBefore);
        const Eigen::Vector3d cubeAt = doc.scene.globalPose(cubeBefore->id).position;
        const NamedRun run = solveWorld(doc);
        ASSERT_EQ(run.result.status, SolveStatus::Solved) << run.result.message;
        const std::string cylSymbol = world::PddlNames(doc.scene).of(*doc.scene.idOf(c.cylinder));
        bool pickedCylinder = false, pickedCube = false;
        const std::string cubeSymbol = world::PddlNames(doc.scene).of(cubeBefore->id);
        for (const auto& a : run.result.record.executedPlan) {
            pickedCylinder |= a.starts_with("(pick " + cylSymbol + " ");
            pickedCube |= a.starts_with("(pick " + cubeSymbol + " ");
        }
        EXPECT_TRUE(pickedCylinder);
        EXPECT_FALSE(pickedCube);
        const auto cyl = run.scene.idOf(c.cylinder);
        const auto t2 = run.scene.idOf("table-2");
        ASSERT_TRUE(cyl && t2);
        EXPECT_TRUE(world::restingOn(run.scene, *cyl, {*t2, "top"}, {0.01, -1.0}));
        EXPECT_LT((run.scene.globalPose(*run.scene.idOf(c.cube)).position - cubeAt).norm(), 1e-9);
    }
}

// Issue 15 "items can be destinations": an empty tray (a box on table-2) carries the cylinder.
TEST(SolveRequest, AnEmptyTrayIsADestination) {
    std::string xml = tabletopXml();
    xml = replaced(xml, "  <goal>(attached_to cylinder1 table-2)</goal>\n",
                   R"(  <object>
    <name name="tray"/>
    <size x="0.3" y="0.25" z="0.02"/>
    <position x="0" y="0" z="0.01"/>
    <reference ref="table-2"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <goal>(attached_to cylinder1 tray)</goal>
)");
    auto doc = world::loadWorldFromString(xml, std::string(TS_SOURCE_DIR) + "/worlds/tray.xml");
    ASSERT_TRUE(doc) << doc.error().format();
    const NamedRun run = solveWorld(*doc);
    ASSERT_EQ(run.result.status, SolveStatus::Solved) << run.result.message;
    const auto cyl = run.scene.idOf("cylinder1");
    const auto tray = run.scene.idOf("tray");
    ASSERT_TRUE(cyl && tray);
    EXPECT_TRUE(world::restingOn(run.scene, *cyl, {*tray, "top"}, {0.01, -1.0}));
}

// Issue 19 item 10: cube1 stands between four walls on table-1 and top grasps are off; the
// run gives up (exit 3, nothing proved) and its final sentence names what is in the way.
TEST(SolveRequest, ABoxedInItemGivesUpNamingTheCulprits) {
    std::string xml = tabletopXml();
    xml = replaced(xml, R"(top_grasp="true")", R"(top_grasp="false")");
    std::string walls;
    for (const auto& [name, x, y, sx, sy] : {std::tuple{"wall_w", -0.23, 0.12, 0.02, 0.2},
                                             std::tuple{"wall_e", -0.07, 0.12, 0.02, 0.2},
                                             std::tuple{"wall_n", -0.15, 0.21, 0.14, 0.02},
                                             std::tuple{"wall_s", -0.15, 0.03, 0.14, 0.02}}) {
        char buf[512];
        std::snprintf(buf, sizeof buf,
                      "  <object><name name=\"%s\"/><size x=\"%g\" y=\"%g\" z=\"0.12\"/>"
                      "<position x=\"%g\" y=\"%g\" z=\"0.06\"/><reference ref=\"table-1\"/>"
                      "<shape shape=\"box\"/><graspable graspable=\"false\"/></object>\n",
                      name, sx, sy, x, y);
        walls += buf;
    }
    xml = replaced(xml, "  <goal>(attached_to cylinder1 table-2)</goal>\n",
                   walls + "  <goal>(attached_to cube1 table-2)</goal>\n");
    auto doc = world::loadWorldFromString(xml, std::string(TS_SOURCE_DIR) + "/worlds/boxed.xml");
    ASSERT_TRUE(doc) << doc.error().format();
    doc->planner.maxIterations = 12;
    const NamedRun run = solveWorld(*doc);
    std::printf("%s: %s\n", toString(run.result.status), run.result.message.c_str());
    EXPECT_EQ(run.result.status, SolveStatus::GaveUp) << run.result.message;
    EXPECT_NE(run.result.message.find("gave up"), std::string::npos);
    EXPECT_NE(run.result.message.find("collides with wall_"), std::string::npos)
        << run.result.message;
}

} // namespace
} // namespace ts::tamp
