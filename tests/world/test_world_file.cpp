// SPDX-License-Identifier: Apache-2.0
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/text_file.h"
#include "world/support.h"
#include "world/world_file.h"

namespace ts::world {
namespace {

using Eigen::Vector3d;

// Listing 10 of the thesis, verbatim, on a table written as a plain <object> box.
constexpr const char* kThesis = R"(<world version="1">
<object>
<name name="table-1"/>
<color r="0.5" g="0.3" b="0.2"/>
<size x="0.8" y="0.6" z="0.72"/>
<position x="1.0" y="0" z="0.36"/>
<orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
<shape shape="box"/>
<graspable graspable="false"/>
</object>
<object>
<name name="cylinder_on_table-1"/>
<color r="1.0" g="0.1882" b="0.1882"/>
<size radius="0.05" height="0.2"/>
<position x="0" y="0" z="0.1"/>
<orientation x="0.0" y="0.0" z="0.0" w="1.0"/>
<reference ref="table-1"/>
<shape shape="cylinder"/>
<graspable graspable="true"/>
</object>
</world>
)";

TEST(WorldFile, ReadsTheThesisObjectElement) {
    auto doc = loadWorldFromString(kThesis);
    ASSERT_TRUE(doc) << doc.error().format();
    const Entity* cyl = doc->scene.find("cylinder_on_table-1");
    ASSERT_TRUE(cyl);
    EXPECT_TRUE(cyl->graspable);
    EXPECT_EQ(cyl->kind, EntityKind::Item);
    EXPECT_NEAR(cyl->colour.g, 0.1882, 1e-12);
    const auto* shape = std::get_if<geometry::Cylinder>(&cyl->shapes[0].shape);
    ASSERT_TRUE(shape);
    EXPECT_DOUBLE_EQ(shape->radius, 0.05);
    EXPECT_DOUBLE_EQ(shape->height, 0.2);
    // The plain box offers its top face; the cylinder sits on it.
    const Entity* table = doc->scene.find("table-1");
    EXPECT_EQ(table->kind, EntityKind::Furniture);
    ASSERT_TRUE(table->surface("top"));
    EXPECT_EQ(cyl->parentSurface, "top");
    EXPECT_TRUE(doc->scene.globalPose(cyl->id).position.isApprox(Vector3d(1.0, 0, 0.82), 1e-12));
    EXPECT_TRUE(restingOn(doc->scene, cyl->id, {table->id, "top"}));
    EXPECT_TRUE(floatingItems(doc->scene).empty());
}

constexpr const char* kFull = R"(<?xml version="1.0"?>
<world version="1" name="demo">
  <robot x="0.5" y="-0.25" yaw="0.3" arm="up"/>
  <planner seed="1234" optimal="true" time_budget="42.5" top_grasp="false" max_iterations="9"/>
  <shelf name="bookcase-1">
    <size width="1.0" depth="0.4" height="1.45"/>
    <boards count="3" bottom="0.45" spacing="0.35" thickness="0.02" back="true"/>
    <position x="0" y="1.3" z="0"/>
    <orientation yaw="0.2"/>
  </shelf>
  <object>
    <name name="cube1"/>
    <color r="1" g="0" b="0"/>
    <size x="0.05" y="0.05" z="0.05"/>
    <position x="0.1" y="-0.05" z="0.025"/>
    <orientation x="0" y="0" z="0.3826834323650898" w="0.9238795325112867"/>
    <reference ref="bookcase-1" surface="board-2"/>
    <shape shape="box"/>
    <graspable graspable="true"/>
  </object>
  <table name="table-1">
    <size width="0.8" depth="0.6" height="0.72"/>
    <position x="1.3" y="0" z="0"/>
    <color r="0.1" g="0.2" b="0.3"/>
  </table>
  <object>
    <name name="ball"/>
    <size radius="0.03"/>
    <position x="0.2" y="0" z="0.03"/>
    <reference ref="table-1"/>
    <shape shape="sphere"/>
    <graspable graspable="true"/>
  </object>
  <goal>(attached_to cube1 table-1)</goal>
  <goal>(attached_to ball bookcase-1)</goal>
</world>
)";

TEST(WorldFile, FullDocumentAndCanonicalRoundTrip) {
    auto doc = loadWorldFromString(kFull);
    ASSERT_TRUE(doc) << doc.error().format();
    EXPECT_EQ(doc->name, "demo");
    EXPECT_DOUBLE_EQ(doc->robot.x, 0.5);
    EXPECT_EQ(doc->robot.armPose, "up");
    EXPECT_EQ(doc->planner.seed, 1234u);
    EXPECT_TRUE(doc->planner.optimal);
    EXPECT_FALSE(doc->planner.topGraspAllowed);
    EXPECT_EQ(doc->planner.maxIterations, 9);
    EXPECT_EQ(doc->goals.size(), 2u);
    const Entity* cube = doc->scene.find("cube1");
    ASSERT_TRUE(cube);
    EXPECT_EQ(cube->parentSurface, "board-2");
    const auto board = doc->scene.surfacePose(doc->scene.idOf("bookcase-1").value(), "board-2");
    EXPECT_NEAR(doc->scene.globalPose(cube->id).position.z(), 0.8 + 0.025, 1e-12);
    EXPECT_NEAR(board->position.z(), 0.8, 1e-12);
    EXPECT_TRUE(
        restingOn(doc->scene, cube->id, {doc->scene.idOf("bookcase-1").value(), "board-2"}));

    const std::string once = saveWorldToString(*doc);
    auto again = loadWorldFromString(once);
    ASSERT_TRUE(again) << again.error().format() << "\n" << once;
    const std::string twice = saveWorldToString(*again);
    EXPECT_EQ(once, twice);
    // Same entities, exact same poses.
    ASSERT_EQ(again->scene.size(), doc->scene.size());
    doc->scene.forEach([&](const Entity& e) {
        const Entity* f = again->scene.find(e.name);
        ASSERT_TRUE(f) << e.name;
        EXPECT_EQ(f->local, e.local) << e.name;
        EXPECT_EQ(f->parentSurface, e.parentSurface);
        EXPECT_EQ(f->colour, e.colour);
        EXPECT_EQ(f->surfaces, e.surfaces);
    });
    EXPECT_EQ(again->planner, doc->planner);
    EXPECT_EQ(again->robot, doc->robot);
    ASSERT_EQ(again->goals.size(), doc->goals.size());
    for (std::size_t i = 0; i < doc->goals.size(); ++i)
        EXPECT_EQ(goalText(again->goals[i], again->scene), goalText(doc->goals[i], doc->scene));
}

TEST(WorldFile, SaveIsAtomicAndReloads) {
    const auto dir = std::filesystem::temp_directory_path() / "ts_world_file_test";
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "w.xml").string();
    auto doc = loadWorldFromString(kFull);
    ASSERT_TRUE(doc);
    ASSERT_TRUE(saveWorld(*doc, path));
    ASSERT_TRUE(saveWorld(*doc, path)); // overwrite
    auto back = loadWorld(path);
    ASSERT_TRUE(back) << back.error().format();
    EXPECT_EQ(saveWorldToString(*back), saveWorldToString(*doc));
    // No temporary files left behind.
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        (void)e;
        ++files;
    }
    EXPECT_EQ(files, 1);
    std::filesystem::remove_all(dir);
}

struct BadCase {
    const char* what;
    const char* body;   // inside <world version="1">
    int line;           // expected line of the first error (1-based, body starts on line 2)
    const char* needle; // expected in the message
};

std::string object(const char* name, const char* extra, const char* ref = nullptr,
                   const char* size = R"(<size x="0.05" y="0.05" z="0.05"/>)") {
    std::string s = std::string("<object><name name=\"") + name + "\"/>" + size + extra;
    if (ref) s += std::string("<reference ref=\"") + ref + "\"/>";
    return s + "<shape shape=\"box\"/></object>\n";
}

TEST(WorldFile, ErrorsCarryLineAndEntity) {
    const std::string ok = object("a", "");
    const std::vector<std::pair<std::string, std::pair<int, std::string>>> cases = {
        {object("b", "", "nowhere"), {2, "unknown reference 'nowhere'"}},
        {ok + object("a", ""), {3, "duplicate name"}},
        {object("x", "", "y") + object("y", "", "x"), {2, "reference cycle"}},
        {object("x", "", "x"), {2, "references itself"}},
        {"<object><name name=\"m\"/><shape shape=\"box\"/></object>\n", {2, "needs a <size"}},
        {object("n", "", nullptr, R"(<size x="-0.05" y="0.05" z="0.05"/>)"),
         {2, "must be positive"}},
        {object("q", R"(<orientation x="0" y="0" z="0" w="0"/>)"), {2, "zero quaternion"}},
        {"<object><name name=\"s\"/><size x=\"1\" y=\"1\" z=\"1\"/><shape "
         "shape=\"cone\"/></object>\n",
         {2, "unknown shape 'cone'"}},
        {object("n", "", nullptr, R"(<size x="abc" y="0.05" z="0.05"/>)"),
         {2, "not a finite number"}},
        {object("n", "", nullptr, R"(<size x="nan" y="0.05" z="0.05"/>)"),
         {2, "not a finite number"}},
        {"<object><name name=\"m\"/><shape shape=\"mesh\"/><mesh file=\"missing.stl\"/></object>\n",
         {2, "unreadable mesh"}},
        {"<goal>(attached_to a</goal>\n", {2, "unbalanced"}},
        {"<table name=\"t\"><size width=\"1\" depth=\"1\"/></table>\n",
         {2, "needs attribute 'height'"}},
        {"<shelf name=\"s\"><size width=\"1\" depth=\"0.4\" height=\"1\"/><boards "
         "count=\"9\"/></shelf>\n",
         {2, "boards do not fit"}},
    };
    for (const auto& [body, expect] : cases) {
        const std::string xml = "<world version=\"1\">\n" + body + "</world>\n";
        LoadOptions opt;
        opt.baseDir = "/nonexistent";
        const LoadReport r = loadWorldReportFromString(xml, "bad.xml", opt);
        ASSERT_FALSE(r.errors.empty()) << body;
        EXPECT_FALSE(r.document);
        const core::Error& e = r.errors.front();
        ASSERT_TRUE(e.location) << body;
        EXPECT_EQ(e.location->file, "bad.xml");
        EXPECT_EQ(e.location->line, expect.first) << e.format();
        EXPECT_NE(e.message.find(expect.second), std::string::npos) << e.format();
        // loadWorld reports the same first error.
        EXPECT_FALSE(loadWorldFromString(xml, "bad.xml", opt));
    }
}

// Issue 18: the user's robot description. Paths stay as written (relative to the world file)
// and round-trip; path() resolves them; bad values are errors with file:line.
TEST(WorldFile, RobotDescriptionRoundTripsWithPathsAsWritten) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("ts_world_robot_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir / "tiago");
    ASSERT_TRUE(core::writeFileAtomic((dir / "tiago" / "robot.urdf").string(), "<robot/>"));
    ASSERT_TRUE(core::writeFileAtomic((dir / "tiago" / "robot.srdf").string(), "<robot/>"));
    const std::string xml = "<world version=\"1\">\n"
                            "  <robot x=\"0.5\" y=\"0\" yaw=\"0\" arm=\"home\" "
                            "urdf=\"tiago/robot.urdf\" srdf=\"tiago/robot.srdf\" side=\"right\"/>\n"
                            "</world>\n";
    const std::string path = (dir / "w.xml").string();
    ASSERT_TRUE(core::writeFileAtomic(path, xml));
    auto doc = loadWorld(path);
    ASSERT_TRUE(doc) << doc.error().format();
    const RobotDescription& d = doc->robotDescription;
    EXPECT_EQ(d.urdf, "tiago/robot.urdf");
    EXPECT_EQ(d.srdf, "tiago/robot.srdf");
    EXPECT_EQ(d.side, "right");
    EXPECT_EQ(doc->robot.armPose, "home"); // arm= stays the named arm pose
    EXPECT_EQ(std::filesystem::path(d.path(d.urdf)),
              (dir / "tiago" / "robot.urdf").lexically_normal());
    const std::string saved = saveWorldToString(*doc);
    EXPECT_NE(saved.find("urdf=\"tiago/robot.urdf\""), std::string::npos) << saved;
    EXPECT_NE(saved.find("srdf=\"tiago/robot.srdf\""), std::string::npos) << saved;
    EXPECT_NE(saved.find("side=\"right\""), std::string::npos) << saved;
    ASSERT_TRUE(saveWorld(*doc, path));
    auto back = loadWorld(path);
    ASSERT_TRUE(back) << back.error().format();
    EXPECT_EQ(back->robotDescription, d);
    EXPECT_EQ(saveWorldToString(*back), saved);
    // Saved into another folder, the relative paths are rewritten to name the same files.
    std::filesystem::create_directories(dir / "elsewhere");
    const std::string moved = (dir / "elsewhere" / "w.xml").string();
    ASSERT_TRUE(saveWorld(*doc, moved));
    auto there = loadWorld(moved);
    ASSERT_TRUE(there) << there.error().format();
    EXPECT_EQ(there->robotDescription.urdf, "../tiago/robot.urdf");
    EXPECT_EQ(there->robotDescription.srdf, "../tiago/robot.srdf");
    EXPECT_EQ(std::filesystem::path(there->robotDescription.path(there->robotDescription.srdf)),
              (dir / "tiago" / "robot.srdf").lexically_normal());
    // Without the attributes: the bundled TIAGo, and nothing written.
    auto plain = loadWorldFromString("<world version=\"1\"><robot x=\"1\"/></world>");
    ASSERT_TRUE(plain);
    EXPECT_TRUE(plain->robotDescription.empty());
    EXPECT_EQ(saveWorldToString(*plain).find("urdf"), std::string::npos);

    // Bad values, each with the <robot> element's line.
    const std::vector<std::pair<std::string, std::string>> bad = {
        {R"(urdf="")", "urdf is empty"},
        {R"(urdf="tiago/none.urdf")", "urdf file 'tiago/none.urdf' not found"},
        {R"(srdf="tiago/robot.srdf")", "srdf needs a urdf"},
        {R"(urdf="tiago/robot.urdf" side="middle")", "side must be 'right' or 'left'"},
        {R"(side="left")", "side needs a urdf"},
        {R"(urdf="tiago")", "not found"}, // a folder
    };
    for (const auto& [attrs, needle] : bad) {
        const std::string text = "<world version=\"1\">\n\n  <robot " + attrs + "/>\n</world>\n";
        ASSERT_TRUE(core::writeFileAtomic(path, text));
        const LoadReport r = loadWorldReport(path);
        ASSERT_FALSE(r.errors.empty()) << attrs;
        EXPECT_FALSE(r.document) << attrs;
        const core::Error& e = r.errors.front();
        EXPECT_NE(e.format().find("w.xml:3"), std::string::npos) << e.format();
        EXPECT_NE(e.message.find(needle), std::string::npos) << e.format();
    }
    std::filesystem::remove_all(dir);
}

TEST(WorldFile, ErrorNamesTheEntity) {
    const std::string xml = "<world version=\"1\">\n" + object("cube7", "", "table-9") + "</world>";
    auto r = loadWorldFromString(xml, "w.xml");
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().format().find("cube7"), std::string::npos);
    EXPECT_NE(r.error().format().find("w.xml:2"), std::string::npos) << r.error().format();
}

TEST(WorldFile, WarningsDoNotFail) {
    const std::string xml =
        "<world version=\"1\">\n" + object("a", R"(<orientation x="0" y="0" z="0" w="2"/>)") +
        "<table name=\"t1\"><size width=\"1\" depth=\"1\" height=\"0.7\"/></table>\n"
        "<table name=\"t2\"><size width=\"1\" depth=\"1\" height=\"0.7\"/>"
        "<position x=\"0.5\"/></table>\n<mystery/>\n</world>";
    auto r = loadWorldReportFromString(xml);
    ASSERT_TRUE(r.document) << (r.errors.empty() ? "" : r.errors[0].format());
    ASSERT_GE(r.warnings.size(), 3u);
    bool normalised = false, overlap = false, unknown = false;
    for (const auto& w : r.warnings) {
        normalised |= w.message.find("normalised") != std::string::npos;
        overlap |= w.message.find("overlaps furniture") != std::string::npos;
        unknown |= w.message.find("unknown element <mystery>") != std::string::npos;
    }
    EXPECT_TRUE(normalised && overlap && unknown);
    EXPECT_NEAR(r.document->scene.find("a")->local.orientation.norm(), 1.0, 1e-15);
}

TEST(WorldFile, MalformedXmlAndRoot) {
    EXPECT_FALSE(loadWorldFromString("<world version=\"1\"><object></world>"));
    EXPECT_FALSE(loadWorldFromString("<scene version=\"1\"/>"));
    EXPECT_FALSE(loadWorldFromString("<world version=\"2\"/>"));
    EXPECT_FALSE(loadWorldFromString(""));
    // Entities are not expanded (no DTD processing).
    auto r = loadWorldFromString(
        "<!DOCTYPE w [<!ENTITY x \"y\">]><world version=\"1\"><goal>(on &x; a)</goal></world>");
    (void)r; // any outcome but a crash is fine
    EXPECT_TRUE(loadWorldFromString("<world version=\"1\"/>"));
}

TEST(WorldFile, CollectsAllErrors) {
    const std::string xml = "<world version=\"1\">\n" + object("a", "", "nope1") +
                            object("b", "", "nope2") + "</world>";
    auto r = loadWorldReportFromString(xml);
    EXPECT_EQ(r.errors.size(), 2u);
    auto e = loadWorldFromString(xml);
    ASSERT_FALSE(e);
    EXPECT_NE(e.error().message.find("1 more error"), std::string::npos);
}

} // namespace
} // namespace ts::world
