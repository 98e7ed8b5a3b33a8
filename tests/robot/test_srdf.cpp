// SPDX-License-Identifier: Apache-2.0
// SRDF (issue 18): groups, group states, end effectors, the collision matrix, and how the
// robot model takes its joint groups and named poses from them.
#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "core/text_file.h"
#include "robot/robot_files.h"
#include "robot/robot_model.h"
#include "robot/srdf.h"
#include "robot/tiago.h"
#include "robot/urdf.h"

using namespace ts;
using namespace ts::robot;
namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(TS_SOURCE_DIR) / "tests/robot/data";

const UrdfRobot& miniUrdf() {
    static const UrdfRobot urdf = [] {
        UrdfOptions o;
        o.meshes = MeshCheck::Skip;
        return loadUrdf((kData / "mini_tiago.urdf").string(), o).value();
    }();
    return urdf;
}

const Srdf& miniSrdf() {
    static const Srdf srdf = loadSrdf((kData / "mini_tiago.srdf").string()).value();
    return srdf;
}

std::string srdfWith(const std::string& body) {
    return "<?xml version=\"1.0\"?>\n<robot name=\"mini_tiago\">\n" + body + "\n</robot>\n";
}

core::Error srdfError(const std::string& text) {
    auto r = parseSrdf(text, "bad.srdf");
    EXPECT_FALSE(r) << "expected an error for:\n" << text;
    return r ? core::Error{} : r.error();
}

// applySrdf's error for an SRDF that parses.
core::Error applyError(const std::string& text) {
    auto s = parseSrdf(text, "bad.srdf");
    EXPECT_TRUE(s) << s.error().format();
    if (!s) return {};
    ModelOptions o;
    auto r = applySrdf(*s, miniUrdf(), o);
    EXPECT_FALSE(r) << "expected an error for:\n" << text;
    return r ? core::Error{} : r.error();
}

bool hasPair(const std::vector<std::pair<std::string, std::string>>& pairs, std::string a,
             std::string b) {
    if (b < a) std::swap(a, b);
    return std::find(pairs.begin(), pairs.end(), std::pair{a, b}) != pairs.end();
}

} // namespace

TEST(Srdf, ParsesTheMoveItStyleFile) {
    const Srdf& s = miniSrdf();
    EXPECT_EQ(s.robotName, "mini_tiago");
    ASSERT_EQ(s.groups.size(), 5u);
    ASSERT_NE(s.group("arm"), nullptr);
    ASSERT_EQ(s.group("arm")->chains.size(), 1u);
    EXPECT_EQ(s.group("arm")->chains[0].baseLink, "torso_lift_link");
    EXPECT_EQ(s.group("both")->subgroups, (std::vector<std::string>{"arm_torso", "head"}));
    ASSERT_EQ(s.groupStates.size(), 4u);
    EXPECT_EQ(s.groupStates[1].name, "up_pos");
    EXPECT_EQ(s.groupStates[1].values.size(), 8u);
    ASSERT_EQ(s.endEffectors.size(), 1u);
    EXPECT_EQ(s.endEffectors[0].parentGroup, "arm");
    ASSERT_EQ(s.virtualJoints.size(), 1u);
    EXPECT_EQ(s.virtualJoints[0].type, "planar");
    EXPECT_EQ(s.passiveJoints.size(), 2u);
    EXPECT_EQ(s.disabledCollisions.size(), 20u);
    EXPECT_EQ(s.disabledCollisions[4].reason, "Never");
    EXPECT_GT(s.disabledCollisions[0].line, 0);
    EXPECT_EQ(s.enabledCollisions.size(), 1u);
    EXPECT_EQ(s.defaultDisabledLinks, std::vector<std::string>{"caster_front_right_2_link"});
    EXPECT_TRUE(s.warnings.empty()) << s.warnings.front(); // sphere approximations: skipped
}

TEST(Srdf, GroupJointsFollowChainsLinksAndSubgroups) {
    const auto arm = groupJoints(miniSrdf(), miniUrdf(), "arm");
    ASSERT_TRUE(arm) << arm.error().format();
    EXPECT_EQ(*arm,
              (std::vector<std::string>{"arm_1_joint", "arm_2_joint", "arm_3_joint", "arm_4_joint",
                                        "arm_5_joint", "arm_6_joint", "arm_7_joint"}));
    const auto gripper = groupJoints(miniSrdf(), miniUrdf(), "gripper");
    ASSERT_TRUE(gripper);
    // The right finger mimics the left: no joint of its own to move.
    EXPECT_EQ(*gripper, std::vector<std::string>{"gripper_left_finger_joint"});
    const auto both = groupJoints(miniSrdf(), miniUrdf(), "both");
    ASSERT_TRUE(both);
    ASSERT_EQ(both->size(), 10u);
    EXPECT_EQ(both->front(), "torso_lift_joint"); // URDF document order
    EXPECT_EQ(both->back(), "head_2_joint");
    const auto none = groupJoints(miniSrdf(), miniUrdf(), "legs");
    ASSERT_FALSE(none);
    EXPECT_EQ(none.error().code, core::ErrorCode::NotFound);
}

TEST(Srdf, FillsTheModelOptionsAndTheModelUsesThem) {
    std::vector<std::string> logged;
    core::LogSink log([&](core::LogLevel, std::string_view m) { logged.emplace_back(m); });
    ModelOptions o;
    ASSERT_TRUE(applySrdf(miniSrdf(), miniUrdf(), o, log));
    // The stale pair (wrist_ft_link is in the full TIAGo, not here) is a warning with its line.
    ASSERT_EQ(logged.size(), 1u);
    EXPECT_NE(logged[0].find("mini_tiago.srdf:"), std::string::npos) << logged[0];
    EXPECT_NE(logged[0].find("wrist_ft_link"), std::string::npos) << logged[0];

    ASSERT_TRUE(o.groups);
    EXPECT_EQ(o.groups->arm.size(), 7u);
    EXPECT_EQ(o.groups->torso, std::vector<std::string>{"torso_lift_joint"});
    EXPECT_EQ(o.groups->gripper, std::vector<std::string>{"gripper_left_finger_joint"});
    EXPECT_EQ(o.groups->head, (std::vector<std::string>{"head_1_joint", "head_2_joint"}));
    EXPECT_EQ(o.groups->toolLink, "arm_tool_link");
    EXPECT_TRUE(o.planarBase); // the planar virtual joint on base_footprint

    std::vector<std::string> poses;
    for (const auto& p : o.namedPoses)
        poses.push_back(p.name);
    for (const char* name : {"arm_torso/home", "home", "arm_torso/up_pos", "up_pos", "gripper/open",
                             "open", "head/home"})
        EXPECT_NE(std::find(poses.begin(), poses.end(), name), poses.end()) << name;
    EXPECT_EQ(std::count(poses.begin(), poses.end(), "home"), 1); // the first group's

    // Pairs: the disabled ones are gone, the rest of the links with collision shapes stay.
    EXPECT_FALSE(hasPair(o.selfCollisionPairs, "arm_1_link", "torso_lift_link"));
    EXPECT_FALSE(
        hasPair(o.selfCollisionPairs, "gripper_left_finger_link", "gripper_right_finger_link"));
    EXPECT_TRUE(hasPair(o.selfCollisionPairs, "arm_5_link", "base_link"));
    EXPECT_TRUE(hasPair(o.selfCollisionPairs, "gripper_link", "head_2_link"));
    // disable_default_collisions, then enable_collisions for one partner.
    EXPECT_FALSE(hasPair(o.selfCollisionPairs, "caster_front_right_2_link", "arm_3_link"));
    EXPECT_TRUE(hasPair(o.selfCollisionPairs, "caster_front_right_2_link", "gripper_link"));
    // Links without collision shapes (arm_7_link, sensor frames) are in no pair.
    for (const auto& [a, b] : o.selfCollisionPairs) {
        EXPECT_NE(a, "arm_7_link");
        EXPECT_NE(b, "xtion_link");
    }

    auto model = RobotModel::build(miniUrdf(), o);
    ASSERT_TRUE(model) << model.error().format();
    const RobotModel& m = **model;
    EXPECT_EQ(m.nq(), 18); // planar base + 15
    EXPECT_EQ(m.groups().arm.front(), *m.qIndex("arm_1_joint"));
    EXPECT_EQ(m.groups().torso, std::vector<int>{*m.qIndex("torso_lift_joint")});
    EXPECT_EQ(m.groups().tool, *m.frame("arm_tool_link"));
    auto up = m.namedConfiguration("up_pos");
    ASSERT_TRUE(up) << up.error().format();
    EXPECT_DOUBLE_EQ((*up)[*m.qIndex("torso_lift_joint")], 0.34);
    EXPECT_DOUBLE_EQ((*up)[*m.qIndex("arm_3_joint")], -3.13);
    auto open = m.namedConfiguration("open");
    ASSERT_TRUE(open);
    EXPECT_DOUBLE_EQ((*open)[*m.qIndex("gripper_left_finger_joint")], 0.044);
    EXPECT_FALSE(m.selfCollisionPairs().empty());
}

TEST(Srdf, WithoutAnSrdfTheBundledTiagoUsesItsJointNames) {
    auto model = tiago::loadTiago(TS_SOURCE_DIR "/assets/tiago/tiago.urdf");
    ASSERT_TRUE(model) << model.error().format();
    const JointGroups& g = (*model)->groups();
    EXPECT_EQ(g.arm, (std::vector<int>{4, 5, 6, 7, 8, 9, 10}));
    EXPECT_EQ(g.torso, std::vector<int>{tiago::kTorso});
    EXPECT_EQ(g.gripper, (std::vector<int>{tiago::kFingerRight, tiago::kFingerLeft}));
    EXPECT_EQ(g.head, (std::vector<int>{tiago::kHead1, tiago::kHead2}));
    EXPECT_EQ(g.tool, *(*model)->frame(tiago::kToolFrame));
}

TEST(Srdf, ParseErrorsCarryLines) {
    auto e = srdfError("<robot name=\"r\">\n<group name=\"arm\">\n</robot>");
    EXPECT_NE(e.message.find("malformed XML"), std::string::npos) << e.message;
    e = srdfError("<srdf/>");
    EXPECT_NE(e.message.find("<robot>"), std::string::npos) << e.message;
    e = srdfError(srdfWith("<group name=\"arm\"/>\n<group_state name=\"up\" group=\"legs\">"
                           "<joint name=\"a\" value=\"0\"/></group_state>"));
    EXPECT_NE(e.message.find("unknown group 'legs'"), std::string::npos) << e.message;
    ASSERT_TRUE(e.location);
    EXPECT_EQ(e.location->file, "bad.srdf");
    EXPECT_EQ(e.location->line, 4);
    e = srdfError(srdfWith("<group name=\"a\"><group name=\"b\"/></group>\n"
                           "<group name=\"b\"><group name=\"a\"/></group>"));
    EXPECT_NE(e.message.find("cycle"), std::string::npos) << e.message;
    e = srdfError(srdfWith("<end_effector name=\"hand\" group=\"arm\"/>"));
    EXPECT_NE(e.message.find("parent_link"), std::string::npos) << e.message;
    e = srdfError(srdfWith("<group name=\"arm\"/>\n<group_state name=\"up\" group=\"arm\">"
                           "<joint name=\"a\" value=\"nan\"/></group_state>"));
    EXPECT_NE(e.message.find("finite"), std::string::npos) << e.message;
    e = srdfError(srdfWith("<virtual_joint name=\"v\" type=\"spherical\" parent_frame=\"odom\" "
                           "child_link=\"base_footprint\"/>"));
    EXPECT_NE(e.message.find("spherical"), std::string::npos) << e.message;
}

TEST(Srdf, ReferencesTheUrdfLacksAreClearErrors) {
    const std::string gripper =
        "<group name=\"gripper\"><joint name=\"gripper_left_finger_joint\"/>"
        "</group>\n";
    auto e = applyError(srdfWith(gripper + "<group name=\"arm\"><joint name=\"arm_8_joint\"/>"
                                           "</group>"));
    EXPECT_NE(e.message.find("'arm_8_joint'"), std::string::npos) << e.message;
    EXPECT_NE(e.message.find("closest"), std::string::npos) << e.message;
    EXPECT_EQ(e.format().find("bad.srdf:4"), 0u) << e.format();
    EXPECT_NE(e.format().find("in group 'arm'"), std::string::npos) << e.format();

    e = applyError(srdfWith(gripper + "<group name=\"arm\"><chain base_link=\"arm_tool_link\" "
                                      "tip_link=\"torso_lift_link\"/></group>"));
    EXPECT_NE(e.message.find("is not below"), std::string::npos) << e.message;

    e = applyError(srdfWith(gripper));
    EXPECT_EQ(e.code, core::ErrorCode::NotFound);
    EXPECT_NE(e.message.find("no group 'arm'"), std::string::npos) << e.message;
    EXPECT_NE(e.message.find("'gripper'"), std::string::npos) << e.message; // lists the groups

    e = applyError(srdfWith("<group name=\"arm\"><joint name=\"arm_1_joint\"/></group>"));
    EXPECT_NE(e.message.find("'gripper'"), std::string::npos) << e.message;

    e = applyError(srdfWith(gripper + "<group name=\"arm\"><joint name=\"arm_1_joint\"/></group>\n"
                                      "<group_state name=\"up\" group=\"arm\">"
                                      "<joint name=\"arm_9_joint\" value=\"0\"/></group_state>"));
    EXPECT_NE(e.message.find("'arm_9_joint'"), std::string::npos) << e.message;
    ASSERT_TRUE(e.location);
    EXPECT_EQ(e.location->line, 5);

    e = applyError(srdfWith(gripper + "<group name=\"arm\"><joint name=\"arm_1_joint\"/></group>\n"
                                      "<end_effector name=\"hand\" parent_link=\"palm\" "
                                      "group=\"gripper\" parent_group=\"arm\"/>"));
    EXPECT_NE(e.message.find("'palm'"), std::string::npos) << e.message;
}

// Inputs that once crashed the SRDF fuzzer: each must parse or fail cleanly.
TEST(Srdf, FuzzRegressions) {
    const fs::path dir = fs::path(TS_SOURCE_DIR) / "tests/fuzz/regressions/fuzz_srdf";
    std::error_code ec;
    ASSERT_TRUE(fs::is_directory(dir, ec)) << dir;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (!entry.is_regular_file()) continue;
        auto text = core::readTextFile(entry.path().string());
        ASSERT_TRUE(text);
        if (auto s = parseSrdf(*text, entry.path().string())) {
            ModelOptions o;
            if (applySrdf(*s, miniUrdf(), o)) (void)RobotModel::build(miniUrdf(), o);
        }
    }
}

TEST(RobotFiles, LoadsUrdfMeshesAndSrdfInOneCall) {
    RobotFiles files;
    files.urdf = (kData / "mini_tiago.urdf").string();
    files.srdf = (kData / "mini_tiago.srdf").string();
    files.packagePath = {(kData / "ws/src").string(), (kData / "ament/share").string()};
    UrdfOptions hermetic;
    hermetic.useEnvironment = false;
    auto model = loadRobot(files, {}, hermetic);
    ASSERT_TRUE(model) << model.error().format();
    EXPECT_EQ((*model)->nq(), 18);
    EXPECT_TRUE((*model)->namedConfiguration("up_pos"));

    files.srdf = (kData / "none.srdf").string();
    auto missing = loadRobot(files, {}, hermetic);
    ASSERT_FALSE(missing);
    EXPECT_NE(missing.error().format().find("none.srdf"), std::string::npos)
        << missing.error().format();
    files.srdf.clear();
    files.packagePath.clear();
    auto noMeshes = loadRobot(files, {}, hermetic);
    ASSERT_FALSE(noMeshes);
    EXPECT_NE(noMeshes.error().message.find("package 'mini_tiago_description' not found"),
              std::string::npos)
        << noMeshes.error().message;
}
