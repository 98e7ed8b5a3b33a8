// SPDX-License-Identifier: Apache-2.0
// A user's TIAGo description for the planner (issue 18, robot::tiago::loadCompatible): the
// bundled URDF written the way a xacro expansion writes it (head joints before the arm,
// continuous wheels, an extra caster) loads with TIAGo's configuration layout and the same
// kinematics; descriptions without the joints the planner moves are refused, naming them.
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/text_file.h"
#include "robot/tiago.h"
#include "tiago_variants.h"

using namespace ts;
using namespace ts::robot;
namespace fs = std::filesystem;

using namespace ts::testing;

namespace {

fs::path writeUrdf(const std::string& name, const std::string& text) {
    const fs::path dir =
        fs::temp_directory_path() / ("ts-compatible-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const fs::path p = dir / name;
    EXPECT_TRUE(core::writeFileAtomic(p.string(), text));
    return p;
}

TEST(TiagoCompatible, AXacroStyleTiagoGetsTheLayoutAndTheSameKinematics) {
    const fs::path path = writeUrdf("real.urdf", realStyle());
    std::string notes;
    const core::LogSink log(
        [&](core::LogLevel, std::string_view m) { notes += std::string(m) + "\n"; },
        core::LogLevel::Info);
    auto user = tiago::loadCompatible({path.string(), "", {}, ""}, log);
    ASSERT_TRUE(user) << user.error().format();
    auto reference = tiago::loadTiago();
    ASSERT_TRUE(reference);
    const RobotModel& a = **user;
    const RobotModel& b = **reference;
    ASSERT_EQ(a.nq(), tiago::kNq);
    for (const char* held : {"wheel_right_joint", "wheel_left_joint", "suspension_joint"})
        EXPECT_NE(notes.find(held), std::string::npos) << held << " not reported:\n" << notes;
    EXPECT_NE(a.graspFrame(), -1);
    for (int i = 0; i < a.nq(); ++i) {
        EXPECT_EQ(a.jointOfQ(i).name, b.jointOfQ(i).name) << i;
        EXPECT_EQ(a.lowerLimits()[i], b.lowerLimits()[i]);
        EXPECT_EQ(a.upperLimits()[i], b.upperLimits()[i]);
        EXPECT_EQ(a.velocityLimits()[i], b.velocityLimits()[i]);
    }
    EXPECT_TRUE(a.namedConfiguration("carry_high"));
    // Same frames at random configurations (seed printed for a rerun).
    const unsigned seed = 20261217;
    std::mt19937 rng(seed);
    KinematicsData da(a), db(b);
    for (int k = 0; k < 50; ++k) {
        Eigen::VectorXd q = b.neutral();
        for (int i = 0; i < b.nq(); ++i) {
            const double lo = std::isfinite(b.lowerLimits()[i]) ? b.lowerLimits()[i] : -2.0;
            const double hi = std::isfinite(b.upperLimits()[i]) ? b.upperLimits()[i] : 2.0;
            q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
        }
        forwardKinematics(a, da, q);
        forwardKinematics(b, db, q);
        for (int f = 0; f < b.linkCount(); ++f) {
            auto fa = a.findFrame(b.link(f).name);
            ASSERT_TRUE(fa) << b.link(f).name;
            const Eigen::Isometry3d& ta = da.world_T_frame[std::size_t(*fa)];
            const Eigen::Isometry3d& tb = db.world_T_frame[std::size_t(f)];
            EXPECT_LT((ta.matrix() - tb.matrix()).cwiseAbs().maxCoeff(), 1e-12)
                << b.link(f).name << " seed " << seed << " sample " << k;
        }
    }
}

TEST(TiagoCompatible, ARobotWithoutThePlannedJointsIsRefusedNamingThem) {
    struct Case {
        const char* name;
        std::vector<std::pair<std::string, std::string>> edits;
        std::vector<std::string> expect;
    };
    const std::vector<Case> cases = {
        {"hey5 hand",
         {{R"(name="gripper_right_finger_joint")", R"(name="hand_thumb_joint")"},
          {R"(name="gripper_left_finger_joint")", R"(name="hand_index_joint")"}},
         {"gripper_right_finger_joint", "gripper_left_finger_joint", "TIAGo++ and the Hey5"}},
        {"fixed torso",
         {{R"(<joint name="torso_lift_joint" type="prismatic">)",
           R"(<joint name="torso_lift_joint" type="fixed">)"}},
         {"torso_lift_joint (it is fixed)"}},
        {"no grasp frame",
         {{R"(<link name="gripper_grasping_frame"/>)", R"(<link name="tool_frame"/>)"},
          {R"(<child link="gripper_grasping_frame"/>)", R"(<child link="tool_frame"/>)"}},
         {"link gripper_grasping_frame"}},
        {"tiago++",
         {{R"(name="arm_1_joint")", R"(name="arm_right_1_joint")"}},
         {"two-armed robot (arm_right_1_joint)"}},
    };
    for (const Case& c : cases) {
        std::string text = bundled();
        for (const auto& [from, to] : c.edits)
            replace(text, from, to);
        const fs::path path = writeUrdf(std::string(c.name) + ".urdf", text);
        auto m = tiago::loadCompatible({path.string(), "", {}, ""});
        ASSERT_FALSE(m) << c.name;
        EXPECT_EQ(m.error().code, core::ErrorCode::BadInput) << c.name;
        const std::string msg = m.error().format();
        EXPECT_NE(msg.find(path.string()), std::string::npos) << msg;
        for (const auto& e : c.expect)
            EXPECT_NE(msg.find(e), std::string::npos) << c.name << ": " << msg;
    }
    // The arm side: TIAGo's one arm is on the right.
    const fs::path path = writeUrdf("one-arm.urdf", bundled());
    EXPECT_TRUE(tiago::loadCompatible({path.string(), "", {}, "right"}));
    auto left = tiago::loadCompatible({path.string(), "", {}, "left"});
    ASSERT_FALSE(left);
    EXPECT_NE(left.error().message.find("one arm, on the right"), std::string::npos);
    fs::remove_all(path.parent_path());
}

} // namespace
