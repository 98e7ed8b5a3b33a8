// SPDX-License-Identifier: Apache-2.0
// Pinned placements on <goal> elements: reading, validation with file:line, canonical
// round trip, and the pose they denote.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "world/goal.h"
#include "world/support.h"
#include "world/world_file.h"

namespace ts::world {
namespace {

// table-2 is turned a quarter: its surface x runs along the world's y.
constexpr const char* kHead = R"(<world version="1">
<table name="table-1"><size width="0.8" depth="0.6" height="0.72"/><position x="1"/></table>
<table name="table-2"><size width="0.8" depth="0.6" height="0.72"/><position x="0" y="1.5"/><orientation yaw="1.5707963267948966"/></table>
<object><name name="cube1"/><size x="0.05" y="0.05" z="0.05"/><position x="-0.15" y="0.12" z="0.025"/><reference ref="table-1"/><shape shape="box"/><graspable graspable="true"/></object>
<object><name name="long1"/><size x="0.2" y="0.04" z="0.04"/><position x="0.2" y="0.1" z="0.02"/><reference ref="table-1"/><shape shape="box"/><graspable graspable="true"/></object>
<object><name name="cup1"/><size radius="0.04" height="0.1"/><position x="0.1" y="0.1" z="0.05"/><reference ref="table-2"/><shape shape="cylinder"/><graspable graspable="true"/></object>
<object><name name="lamp"/><size x="0.1" y="0.1" z="0.3"/><position x="-0.25" y="-0.15" z="0.15"/><reference ref="table-2"/><shape shape="box"/><graspable graspable="false"/></object>
)";

std::string world(const std::string& goals) {
    return std::string(kHead) + goals + "</world>\n";
}

std::vector<std::string> texts(const WorldDocument& doc) {
    std::vector<std::string> out;
    for (const auto& g : doc.goals)
        out.push_back(goalText(g, doc.scene));
    return out;
}

EntityId id(const WorldDocument& doc, const char* name) {
    return doc.scene.idOf(name).value();
}

TEST(GoalPins, ReadSaveReloadIsAFixedPoint) {
    const std::string xml = world("<goal>(attached_to cup1 table-1)</goal>\n"
                                  "<goal surface=\"top\" x=\"0.1\" y=\"0.05\" "
                                  "yaw=\"0.3\">(attached_to cube1 table-2)</goal>\n"
                                  "<goal x=\"-0.2\" y=\"0\">(attached_to long1 table-2)</goal>\n");
    auto r = loadWorldReportFromString(xml, "pins.xml");
    ASSERT_TRUE(r.document) << r.errors.front().format();
    const WorldDocument& doc = *r.document;
    ASSERT_EQ(doc.goals.size(), 3u);
    EXPECT_FALSE(doc.goals[0].pin);
    EXPECT_EQ(doc.goals[1].pin, (GoalPin{"top", 0.1, 0.05, 0.3}));
    EXPECT_EQ(doc.goals[1].item(), id(doc, "cube1"));
    EXPECT_EQ(doc.goals[1].owner(), id(doc, "table-2"));
    // No surface attribute: the owner's first surface; no yaw: 0.
    EXPECT_EQ(doc.goals[2].pin, (GoalPin{"top", -0.2, 0.0, 0.0}));

    const std::string once = saveWorldToString(doc);
    EXPECT_NE(once.find("surface=\"top\" x=\"0.1\" y=\"0.05\" yaw=\"0.3\""), std::string::npos)
        << once;
    EXPECT_NE(once.find("<goal>(attached_to cup1 table-1)</goal>"), std::string::npos) << once;
    auto again = loadWorldFromString(once, "again.xml");
    ASSERT_TRUE(again) << again.error().format();
    EXPECT_EQ(texts(*again), texts(doc));
    for (std::size_t i = 0; i < doc.goals.size(); ++i)
        EXPECT_EQ(again->goals[i].pin, doc.goals[i].pin);
    EXPECT_EQ(saveWorldToString(*again), once);
}

TEST(GoalPins, OldFilesHaveNoPins) {
    auto doc = loadWorldFromString(world("<goal>(attached_to cube1 table-2)</goal>\n"));
    ASSERT_TRUE(doc);
    ASSERT_EQ(doc->goals.size(), 1u);
    EXPECT_FALSE(doc->goals.front().pin);
    const std::string text = saveWorldToString(*doc);
    EXPECT_NE(text.find("<goal>(attached_to cube1 table-2)</goal>"), std::string::npos) << text;
}

TEST(GoalPins, PoseIsInTheSurfaceFrameRestingOnTheTop) {
    auto doc = loadWorldFromString(world("<goal>(attached_to cube1 table-2)</goal>\n"));
    ASSERT_TRUE(doc);
    const GoalPin pin{"top", 0.1, 0.05, 0.3};
    const EntityId cube1 = id(*doc, "cube1"), table2 = id(*doc, "table-2");
    auto pose = pinnedPose(doc->scene, cube1, table2, pin);
    ASSERT_TRUE(pose) << pose.error().format();
    // Surface x → world +y, surface y → world −x (the table is turned by +90°).
    EXPECT_NEAR(pose->position.x(), -0.05, 1e-12);
    EXPECT_NEAR(pose->position.y(), 1.6, 1e-12);
    EXPECT_NEAR(pose->position.z(), 0.72 + 0.025, 1e-12);
    EXPECT_NEAR(pose->yaw(), 0.3 + std::numbers::pi / 2, 1e-9);
    // Standing there, the cube rests on table-2's top.
    Scene scene = doc->scene;
    ASSERT_TRUE(scene.setGlobalPose(scene.find("cube1")->id, *pose));
    EXPECT_TRUE(restingOn(scene, scene.find("cube1")->id, {scene.find("table-2")->id, "top"}));
    // A graspable item where the pin is, is the planner's to move, not an error.
    EXPECT_TRUE(pinnedPose(doc->scene, cube1, table2, {"top", 0.1, 0.1, 0.0}));
    // Side by side is fine, overlapping is not (0.025 + 0.1 m half extents along x).
    auto pinned = [&](const char* item, double x) {
        Goal g = placementGoal(id(*doc, item), table2);
        g.pin = GoalPin{"top", x, 0.0, 0.0};
        return g;
    };
    EXPECT_FALSE(overlappingPins(doc->scene, {pinned("cube1", 0.0), pinned("long1", 0.13)}));
    EXPECT_TRUE(overlappingPins(doc->scene, {pinned("cube1", 0.0), pinned("long1", 0.12)}));
}

TEST(GoalPins, InvalidPinsAreErrorsWithFileAndLine) {
    // Line 8 is the first line after kHead.
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"<goal x=\"0\" y=\"0\">(holding robot cube1)</goal>", "needs a goal (attached_to"},
        {"<goal x=\"0\" y=\"0\">(attached_to cube1 robot)</goal>", "needs a goal (attached_to"},
        {"<goal x=\"0\" y=\"0\">(not (attached_to cube1 table-2))</goal>",
         "negated goals are not supported"},
        {"<goal x=\"0.1\">(attached_to cube1 table-2)</goal>", "needs attribute 'y'"},
        {"<goal x=\"nan\" y=\"0\">(attached_to cube1 table-2)</goal>", "not a finite number"},
        {"<goal x=\"0\" y=\"inf\">(attached_to cube1 table-2)</goal>", "not a finite number"},
        {"<goal x=\"0\" y=\"0\" yaw=\"abc\">(attached_to cube1 table-2)</goal>",
         "not a finite number"},
        {"<goal x=\"0\" y=\"0\">(attached_to ghost table-2)</goal>", "'ghost' is not an entity"},
        {"<goal x=\"0\" y=\"0\">(attached_to cube1 nowhere)</goal>", "'nowhere' is not an entity"},
        {"<goal surface=\"board-3\" x=\"0\" y=\"0\">(attached_to cube1 table-2)</goal>",
         "no support surface 'board-3' (it has: top)"},
        {"<goal x=\"0.39\" y=\"0\">(attached_to cube1 table-2)</goal>", "overhangs the edge"},
        {"<goal x=\"0\" y=\"0.29\">(attached_to cube1 table-2)</goal>", "overhangs the edge"},
        // 0.2 m long: fits along x at yaw 0 but not turned a quarter at y = 0.25.
        {"<goal x=\"0\" y=\"0.25\" yaw=\"1.5707963\">(attached_to long1 table-2)</goal>",
         "overhangs the edge"},
        {"<goal x=\"-0.25\" y=\"-0.15\">(attached_to cube1 table-2)</goal>",
         "inside lamp, which the robot cannot move"},
        {"<goal x=\"0\" y=\"0\">(attached_to table-1 cube1)</goal>", "cube1 rests on table-1"},
        {"<goal x=\"0\" y=\"0\">(attached_to cube1 table-2)</goal>\n"
         "<goal x=\"0.1\" y=\"0\">(attached_to cube1 table-2)</goal>",
         "already has a pinned placement"},
        // long1 (0.2 m along x) centred 0.1 m from cube1's pin reaches into it.
        {"<goal x=\"0\" y=\"0\">(attached_to cube1 table-2)</goal>\n"
         "<goal x=\"0.1\" y=\"0\">(attached_to long1 table-2)</goal>",
         "pinned placements of cube1 and long1 overlap"},
    };
    for (const auto& [goal, expect] : cases) {
        const std::string xml = world(goal + "\n");
        const LoadReport r = loadWorldReportFromString(xml, "bad.xml");
        ASSERT_FALSE(r.errors.empty()) << goal;
        EXPECT_FALSE(r.document);
        const core::Error& e = r.errors.front();
        ASSERT_TRUE(e.location);
        EXPECT_EQ(e.location->file, "bad.xml");
        const int expectLine = goal.find('\n') == std::string::npos ? 8 : 9;
        EXPECT_EQ(e.location->line, expectLine) << e.format();
        EXPECT_NE(e.message.find(expect), std::string::npos) << goal << "\n" << e.format();
    }
}

TEST(GoalPins, TooTallForTheBoardAndOntoItsOwnLoad) {
    const std::string xml = R"(<world version="1">
<shelf name="shelf-1"><size width="0.8" depth="0.4" height="1.6"/><boards count="4" bottom="0.4" spacing="0.3"/><position x="2"/></shelf>
<object><name name="tall"/><size x="0.05" y="0.05" z="0.35"/><position x="0" y="0" z="0.175"/><reference ref="shelf-1" surface="board-1"/><shape shape="box"/><graspable graspable="true"/></object>
<object><name name="tray"/><size x="0.3" y="0.2" z="0.02"/><position x="0.1" y="0" z="0.01"/><reference ref="shelf-1" surface="board-4"/><shape shape="box"/><graspable graspable="true"/></object>
<object><name name="cup"/><size radius="0.03" height="0.05"/><position x="0" y="0" z="0.025"/><reference ref="tray"/><shape shape="cylinder"/><graspable graspable="true"/></object>
<goal surface="board-2" x="0" y="0">(attached_to tall shelf-1)</goal>
<goal x="0" y="0">(attached_to tray cup)</goal>
</world>
)";
    const LoadReport r = loadWorldReportFromString(xml, "shelf.xml");
    ASSERT_EQ(r.errors.size(), 2u);
    EXPECT_EQ(r.errors[0].location->line, 6);
    EXPECT_NE(r.errors[0].message.find("does not fit below"), std::string::npos)
        << r.errors[0].format();
    EXPECT_EQ(r.errors[1].location->line, 7);
    EXPECT_NE(r.errors[1].message.find("cup rests on tray"), std::string::npos)
        << r.errors[1].format();
}

TEST(GoalPins, UnknownGoalAttributesWarn) {
    auto r = loadWorldReportFromString(
        world("<goal colour=\"red\">(attached_to cube1 table-2)</goal>\n"));
    ASSERT_TRUE(r.document);
    ASSERT_EQ(r.document->goals.size(), 1u);
    EXPECT_FALSE(r.document->goals.front().pin);
    bool warned = false;
    for (const auto& w : r.warnings)
        warned |= w.message.find("attribute 'colour' ignored") != std::string::npos;
    EXPECT_TRUE(warned);
}

} // namespace
} // namespace ts::world
