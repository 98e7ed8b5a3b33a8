// SPDX-License-Identifier: Apache-2.0
// The user's robot on the command line and in the world file (issue 18): a TIAGo URDF laid
// out as a xacro expansion lays it out (tests/robot/tiago_variants.h) plans through
// `--robot` and through <robot urdf=...> exactly as the bundled model does (same seed, same
// trajectories); a description without the planner's joints, and option misuse, are bad input.
#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "../support/tamp_cli.h"
#include "core/json.h"
#include "core/text_file.h"
#include "tiago_variants.h"

namespace {

namespace fs = std::filesystem;
using namespace ts;

using ts::test::CliRun;

CliRun tamp(const std::string& args) {
    return ts::test::runTamp(TS_TAMP_EXE, args);
}

// Sanitizer builds run IK and RRT several times slower, so a CPU-time cap may end one run's
// search and not another's (as in tests/cli/test_cli_bench.cpp): there two runs of one seed
// may differ, and only their success is compared.
using ts::test::kMotionReproducible;

void expectSameRun(const core::Json& run, const core::Json& bundled) {
    EXPECT_FALSE(run.empty());
    if (kMotionReproducible) {
        EXPECT_EQ(run, bundled);
    }
}

core::Json trajectoriesOf(const fs::path& record) {
    auto text = core::readTextFile(record.string());
    EXPECT_TRUE(text) << record;
    if (!text) return {};
    auto j = core::parseJson(*text, record.string());
    EXPECT_TRUE(j) << record;
    return j ? (*j)["trajectories"] : core::Json{};
}

TEST(UserRobot, AXacroStyleTiagoPlansLikeTheBundledOneFromTheOptionAndTheWorldFile) {
    const fs::path dir =
        fs::temp_directory_path() / ("ts-user-robot-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "robot");
    const fs::path urdf = dir / "robot" / "tiago.urdf";
    ASSERT_TRUE(core::writeFileAtomic(urdf.string(), ts::testing::realStyle()));
    const std::string tabletop = std::string(TS_SOURCE_DIR) + "/worlds/tabletop.xml";

    CliRun r = tamp("solve " + tabletop + " --quiet --record " + (dir / "bundled.json").string());
    ASSERT_EQ(r.code, 0) << r.out;
    r = tamp("solve " + tabletop + " --quiet --robot " + urdf.string() + " --record " +
             (dir / "option.json").string());
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("solved"), std::string::npos) << r.out;
    const core::Json bundled = trajectoriesOf(dir / "bundled.json");
    ASSERT_FALSE(bundled.empty());
    expectSameRun(trajectoriesOf(dir / "option.json"), bundled);

    // The same robot named by the world file, relative to it.
    auto world = core::readTextFile(tabletop);
    ASSERT_TRUE(world);
    std::string text = *world;
    const auto at = text.find("<robot ");
    ASSERT_NE(at, std::string::npos);
    text.insert(at + 7, "urdf=\"robot/tiago.urdf\" ");
    const fs::path w = dir / "tabletop-user.xml";
    ASSERT_TRUE(core::writeFileAtomic(w.string(), text));
    r = tamp("check " + w.string());
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("robot: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(urdf.lexically_normal().string()), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("wheel_right_joint"), std::string::npos) << r.out; // held at zero
    r = tamp("solve " + w.string() + " --quiet --record " + (dir / "world.json").string());
    ASSERT_EQ(r.code, 0) << r.out;
    expectSameRun(trajectoriesOf(dir / "world.json"), bundled);
    // And its record exports for it.
    r = tamp("export-ros " + (dir / "world.json").string() + " --robot " + urdf.string() +
             " --out " + (dir / "ros").string());
    EXPECT_EQ(r.code, 0) << r.out;
    EXPECT_TRUE(fs::is_regular_file(dir / "ros" / "plan.yaml"));
    // Without --robot the record's world names the robot.
    r = tamp("export-ros " + (dir / "world.json").string() + " --out " + (dir / "ros2").string());
    EXPECT_EQ(r.code, 0) << r.out;
    auto plan = core::readTextFile((dir / "ros2" / "plan.yaml").string());
    ASSERT_TRUE(plan);
    EXPECT_NE(plan->find("robot: \"" + urdf.lexically_normal().string() + "\""), std::string::npos)
        << *plan;
    // export-pddl takes the option too.
    r = tamp("export-pddl " + w.string() + " --robot " + urdf.string() + " --out " +
             (dir / "pddl").string());
    EXPECT_EQ(r.code, 0) << r.out;

    // A robot the planner cannot move: exit 1 naming what is missing, from every command.
    std::string hand = ts::testing::realStyle();
    ts::testing::replace(hand, R"(name="gripper_right_finger_joint")",
                         R"(name="hand_thumb_joint")");
    const fs::path hey5 = dir / "robot" / "hey5.urdf";
    ASSERT_TRUE(core::writeFileAtomic(hey5.string(), hand));
    for (const std::string& cmd : {"solve " + tabletop, "check " + tabletop,
                                   "export-pddl " + tabletop + " --out " + (dir / "x").string(),
                                   "render " + tabletop + " --out " + (dir / "x.png").string(),
                                   "bench tamp --seeds 1 --world " + tabletop}) {
        r = tamp(cmd + " --robot " + hey5.string());
        EXPECT_EQ(r.code, 1) << cmd << "\n" << r.out;
        EXPECT_NE(r.out.find("gripper_right_finger_joint"), std::string::npos) << cmd << "\n"
                                                                               << r.out;
    }
    // An SRDF needs a URDF; a missing URDF is named.
    r = tamp("solve " + tabletop + " --srdf " + (dir / "robot" / "x.srdf").string());
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_NE(r.out.find("--srdf needs --robot"), std::string::npos) << r.out;
    r = tamp("solve " + tabletop + " --robot " + (dir / "nowhere.urdf").string());
    EXPECT_EQ(r.code, 1) << r.out;
    EXPECT_NE(r.out.find("nowhere.urdf"), std::string::npos) << r.out;
    fs::remove_all(dir);
}

} // namespace
