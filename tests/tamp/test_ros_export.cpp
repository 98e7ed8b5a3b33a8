// SPDX-License-Identifier: Apache-2.0
// `tamp export-ros` (issue 18): a fixed-seed solve of worlds/tabletop.xml exported as ROS 2
// messages, every file read back with a real YAML parser (yaml-cpp) and checked against the
// URDF (joint names, position and velocity limits) and against the record (times, first and
// last positions, path poses, step order); hand-made records for the limits the export must
// enforce or report; the output folder's rules; the command's exit codes.

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "../support/tamp_cli.h"
#include "core/text_file.h"
#include "robot/tiago.h"
#include "tamp/geometric_backend.h"
#include "tamp/loop.h"
#include "tamp/ros_export.h"
#include "tamp/solve_request.h"
#include "world/world_file.h"

namespace ts::tamp {
namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kSeed = 1;

struct Solved {
    robot::RobotModelPtr model;
    ExecutionRecord record;
    std::string why;
};

const Solved& solved() {
    static const Solved s = [] {
        Solved out;
        auto doc = world::loadWorld(std::string(TS_SOURCE_DIR) + "/worlds/tabletop.xml");
        auto model = robot::tiago::loadTiago();
        if (!doc || !model) {
            out.why = !doc ? doc.error().format() : model.error().format();
            return out;
        }
        out.model = *model;
        auto backend = GeometricBackend::create(*doc, out.model, kSeed);
        auto planner = makePddlPlanner();
        auto domain = loadTiagoDomain();
        auto made = solveOptions(*doc, doc->goals, doc->planner, kSeed);
        if (!backend || !planner || !domain || !made) {
            out.why = "cannot set up the solve";
            return out;
        }
        SolveOptions options = std::move(*made);
        options.timeoutSeconds = 120;
        options.worldName = "tabletop";
        SolveResult r = solve(**backend, *planner, *domain, options);
        if (r.status != SolveStatus::Solved) out.why = "tabletop not solved: " + r.message;
        out.record = std::move(r.record);
        return out;
    }();
    return s;
}

fs::path freshDir(const std::string& name) {
    const fs::path d =
        fs::temp_directory_path() / ("ts-ros-export-" + std::to_string(::getpid())) / name;
    fs::remove_all(d);
    fs::create_directories(d.parent_path());
    return d;
}

YAML::Node load(const fs::path& file) {
    try {
        return YAML::LoadFile(file.string());
    } catch (const YAML::Exception& e) {
        ADD_FAILURE() << file << ": " << e.what();
        return {};
    }
}

double seconds(const YAML::Node& t) {
    const auto ns = t["nanosec"].as<long long>();
    EXPECT_GE(ns, 0);
    EXPECT_LT(ns, 1'000'000'000);
    return double(t["sec"].as<long long>()) + 1e-9 * double(ns);
}

std::vector<double> numbers(const YAML::Node& n) {
    std::vector<double> v;
    for (const auto& x : n)
        v.push_back(x.as<double>());
    return v;
}

/// The record's arm sample at time t of an action (exact time match, or fails).
std::vector<double> armAt(const JointTrajectory& t, double time,
                          const std::vector<std::string>& names) {
    for (std::size_t i = 0; i < t.times.size(); ++i) {
        if (std::abs(t.times[i] - time) > 1e-12) continue;
        std::vector<double> v;
        for (const auto& n : names) {
            auto it = std::ranges::find(t.jointNames, n);
            v.push_back(t.points[i][std::size_t(it - t.jointNames.begin())]);
        }
        return v;
    }
    ADD_FAILURE() << "no record sample at t = " << time;
    return {};
}

/// Checks one JointTrajectory file against the model's limits; returns its points.
struct ReadTrajectory {
    std::vector<std::string> names;
    std::vector<double> times;
    std::vector<std::vector<double>> positions, velocities;
};
ReadTrajectory checkTrajectory(const fs::path& file, const robot::RobotModel& model) {
    ReadTrajectory r;
    const YAML::Node y = load(file);
    if (!y) return r;
    EXPECT_EQ(seconds(y["header"]["stamp"]), 0.0) << file; // 0: start on receipt
    for (const auto& n : y["joint_names"])
        r.names.push_back(n.as<std::string>());
    EXPECT_FALSE(r.names.empty()) << file;
    std::vector<int> q;
    for (const auto& n : r.names) {
        auto qi = model.qIndex(n);
        EXPECT_TRUE(qi) << file << ": " << n << " is no joint of the URDF";
        q.push_back(qi ? *qi : 0);
    }
    EXPECT_GE(y["points"].size(), 1u) << file;
    for (const auto& p : y["points"]) {
        r.times.push_back(seconds(p["time_from_start"]));
        r.positions.push_back(numbers(p["positions"]));
        r.velocities.push_back(numbers(p["velocities"]));
        EXPECT_EQ(r.positions.back().size(), r.names.size()) << file;
        EXPECT_EQ(r.velocities.back().size(), r.names.size()) << file;
    }
    for (std::size_t i = 1; i < r.times.size(); ++i)
        EXPECT_GT(r.times[i], r.times[i - 1]) << file << " point " << i;
    for (std::size_t i = 0; i < r.positions.size(); ++i)
        for (std::size_t j = 0; j < r.names.size() && j < r.positions[i].size(); ++j) {
            const int k = q[j];
            EXPECT_GE(r.positions[i][j], model.lowerLimits()[k] - 1e-9)
                << file << " " << r.names[j];
            EXPECT_LE(r.positions[i][j], model.upperLimits()[k] + 1e-9)
                << file << " " << r.names[j];
            EXPECT_LE(std::abs(r.velocities[i][j]), model.velocityLimits()[k] * (1 + 1e-9))
                << file << " " << r.names[j] << " point " << i;
            // Between points too: the mean speed of each interval (with the file's rounded
            // nanoseconds: 1e-6 slack).
            if (i > 0) {
                EXPECT_LE(std::abs(r.positions[i][j] - r.positions[i - 1][j]) /
                              (r.times[i] - r.times[i - 1]),
                          model.velocityLimits()[k] * (1 + 1e-6))
                    << file << " " << r.names[j] << " interval " << i;
            }
        }
    return r;
}

TEST(RosExport, TabletopRunAsFilesThatMatchTheUrdfAndTheRecord) {
    const Solved& s = solved();
    ASSERT_TRUE(s.why.empty()) << s.why;
    const ExecutionRecord& rec = s.record;
    ASSERT_GE(rec.trajectories.size(), 2u);
    RosExportOptions options;
    options.recordName = "tabletop.json";
    auto out = rosExport(rec, *s.model, options);
    ASSERT_TRUE(out) << out.error().format();
    const fs::path dir = freshDir("tabletop");
    ASSERT_TRUE(writeRosExport(*out, dir.string()));

    const YAML::Node plan = load(dir / "plan.yaml");
    ASSERT_TRUE(plan);
    EXPECT_EQ(plan["format"].as<std::string>(), "tamp-studio.ros-export");
    EXPECT_EQ(plan["frame_id"].as<std::string>(), "map");
    // The actions in the record's order, each with its steps.
    ASSERT_EQ(plan["actions"].size(), rec.trajectories.size());
    for (std::size_t k = 0; k < rec.trajectories.size(); ++k) {
        EXPECT_EQ(plan["actions"][k]["action"].as<std::string>(), rec.trajectories[k].action);
        EXPECT_EQ(plan["actions"][k]["action"].as<std::string>(), rec.executedPlan[k]);
        EXPECT_GE(plan["actions"][k]["steps"].size(), 1u) << rec.trajectories[k].action;
    }
    const YAML::Node steps = plan["steps"];
    ASSERT_EQ(steps.size(), out->steps.size());
    std::set<std::string> kinds;
    std::set<std::string> armNames;
    double previousStart = -1;
    int previousAction = 0;
    std::size_t files = 0;
    std::vector<double> lastArm; // the arm+torso as the exported steps leave it
    for (std::size_t i = 0; i < steps.size(); ++i) {
        const YAML::Node st = steps[i];
        SCOPED_TRACE("step " + std::to_string(i + 1));
        EXPECT_EQ(st["index"].as<int>(), int(i + 1));
        const double start = st["start"].as<double>(), end = st["end"].as<double>();
        EXPECT_GE(start, previousStart);                         // in the record's time order
        EXPECT_GE(st["action_index"].as<int>(), previousAction); // and the actions' order
        previousStart = start;
        previousAction = st["action_index"].as<int>();
        const ActionTrajectory& a = rec.trajectories[std::size_t(previousAction - 1)];
        EXPECT_EQ(st["action"].as<std::string>(), a.action);
        EXPECT_GE(start, a.startTime - 1e-9);
        EXPECT_LE(end, a.endTime + 1e-9);
        const std::string kind = st["kind"].as<std::string>();
        kinds.insert(kind);
        const double duration = st["duration"].as<double>();
        EXPECT_GE(duration, end - start - 1e-9);
        std::vector<std::string> stepNames;
        std::vector<double> stepFirst, stepLast;
        for (const auto& f : st["files"]) {
            ++files;
            const fs::path file = dir / f["file"].as<std::string>();
            ASSERT_TRUE(fs::is_regular_file(file)) << file;
            const std::string type = f["type"].as<std::string>();
            if (kind == "base") {
                EXPECT_EQ(type, "nav_msgs/msg/Path");
                const YAML::Node path = load(file);
                EXPECT_EQ(path["header"]["frame_id"].as<std::string>(), "map");
                const YAML::Node poses = path["poses"];
                ASSERT_GE(poses.size(), 2u);
                EXPECT_EQ(f["points"].as<std::size_t>(), poses.size());
                double t0 = -1;
                for (const auto& p : poses) {
                    EXPECT_EQ(p["header"]["frame_id"].as<std::string>(), "map");
                    const double t = seconds(p["header"]["stamp"]);
                    EXPECT_GT(t, t0);
                    t0 = t;
                    EXPECT_EQ(p["pose"]["position"]["z"].as<double>(), 0.0);
                    const YAML::Node o = p["pose"]["orientation"];
                    const double qz = o["z"].as<double>(), qw = o["w"].as<double>();
                    EXPECT_EQ(o["x"].as<double>(), 0.0);
                    EXPECT_NEAR(qz * qz + qw * qw, 1.0, 1e-12);
                    // The record's pose at that stamp (stamps are the record's times, 1 ns).
                    bool found = false;
                    for (std::size_t k = 0; k < a.base.times.size() && !found; ++k) {
                        if (std::abs(a.base.times[k] - t) > 1e-9) continue;
                        found = true;
                        EXPECT_NEAR(p["pose"]["position"]["x"].as<double>(), a.base.poses[k].x,
                                    1e-12);
                        EXPECT_NEAR(p["pose"]["position"]["y"].as<double>(), a.base.poses[k].y,
                                    1e-12);
                        EXPECT_NEAR(std::remainder(2 * std::atan2(qz, qw) - a.base.poses[k].theta,
                                                   2 * M_PI),
                                    0.0, 1e-9);
                    }
                    EXPECT_TRUE(found) << "no record base sample at " << t;
                }
                EXPECT_NEAR(seconds(poses[0]["header"]["stamp"]), start, 1e-9);
                EXPECT_NEAR(seconds(poses[poses.size() - 1]["header"]["stamp"]), end, 1e-9);
                continue;
            }
            EXPECT_EQ(type, "trajectory_msgs/msg/JointTrajectory");
            const ReadTrajectory t = checkTrajectory(file, *s.model);
            ASSERT_FALSE(t.times.empty());
            EXPECT_EQ(f["points"].as<std::size_t>(), t.times.size());
            EXPECT_NEAR(t.times.back(), duration, 1e-9);
            // At rest at both ends.
            for (double v : t.velocities.front())
                EXPECT_EQ(v, 0.0);
            for (double v : t.velocities.back())
                EXPECT_EQ(v, 0.0);
            if (kind == "gripper") {
                EXPECT_EQ(f["target"].as<std::string>(),
                          "/gripper_controller/follow_joint_trajectory");
                EXPECT_EQ(t.names, a.gripper.jointNames);
                // Its last point is the record's knot at the step's end.
                std::size_t knot = 0;
                while (knot < a.gripper.times.size() &&
                       std::abs(a.gripper.times[knot] - end) > 1e-12)
                    ++knot;
                ASSERT_LT(knot, a.gripper.times.size());
                EXPECT_EQ(t.positions.back(), a.gripper.points[knot]);
                continue;
            }
            EXPECT_EQ(kind, "arm");
            const std::string target = f["target"].as<std::string>();
            for (const auto& n : t.names) {
                armNames.insert(n);
                EXPECT_EQ(target, n == "torso_lift_joint"
                                      ? "/torso_controller/follow_joint_trajectory"
                                      : "/arm_controller/follow_joint_trajectory")
                    << n;
            }
            // First and last positions are the record's at the step's start and end; the
            // times are the record's (the tabletop run keeps every arm limit: no retiming).
            EXPECT_EQ(t.positions.front(), armAt(a.arm, start, t.names));
            EXPECT_EQ(t.positions.back(), armAt(a.arm, end, t.names));
            EXPECT_NEAR(t.times.back(), end - start, 1e-9);
            stepNames.insert(stepNames.end(), t.names.begin(), t.names.end());
            stepLast.insert(stepLast.end(), t.positions.back().begin(), t.positions.back().end());
        }
        if (kind == "arm") {
            // No arm motion needs retiming; the only note allowed says that a torso motion
            // overlapping the drive (the executors lift it while the base moves) is replayed
            // after the base step, in order.
            for (const auto& note : st["notes"])
                EXPECT_NE(note.as<std::string>().find("replayed after it"), std::string::npos)
                    << st["notes"];
            // Reordered as the record's joints to compare with its last sample.
            std::vector<double> v;
            for (const char* n : robot::tiago::kArmTorsoJoints) {
                auto it = std::ranges::find(stepNames, n);
                ASSERT_NE(it, stepNames.end()) << n;
                v.push_back(stepLast[std::size_t(it - stepNames.begin())]);
            }
            lastArm = v;
        }
    }
    EXPECT_EQ(kinds, (std::set<std::string>{"arm", "base", "gripper"}));
    EXPECT_EQ(armNames.size(), robot::tiago::kArmTorsoJoints.size());
    // The steps leave the arm where the record does.
    const ActionTrajectory* lastWithArm = nullptr;
    for (const auto& a : rec.trajectories)
        if (!a.arm.empty()) lastWithArm = &a;
    ASSERT_NE(lastWithArm, nullptr);
    EXPECT_EQ(lastArm, lastWithArm->arm.points.back());
    // Every file written is listed; nothing else is in the folder.
    std::size_t onDisk = 0;
    for (const auto& e : fs::directory_iterator(dir))
        onDisk += e.path().filename() != "plan.yaml";
    EXPECT_EQ(onDisk, files);
    fs::remove_all(dir.parent_path());
}

// --- hand-made records --------------------------------------------------------------------

ExecutionRecord oneAction() {
    ExecutionRecord r;
    r.status = SolveStatus::Solved;
    ActionTrajectory a;
    a.action = "(move_arm robot up_pos)";
    a.startTime = 0;
    a.endTime = 2;
    for (const char* n : robot::tiago::kArmTorsoJoints)
        a.arm.jointNames.emplace_back(n);
    const std::vector<double> q0{0.15, 0.2, -1.34, -0.2, 1.94, -1.57, 1.37, 0.0};
    for (int i = 0; i <= 10; ++i) {
        std::vector<double> q = q0;
        q[1] += 0.05 * i; // arm_1_joint at 0.5 rad/s
        a.arm.times.push_back(0.1 * i);
        a.arm.points.push_back(q);
    }
    r.trajectories.push_back(a);
    r.executedPlan.push_back(a.action);
    return r;
}

robot::RobotModelPtr tiago() {
    auto m = robot::tiago::loadTiago();
    EXPECT_TRUE(m) << m.error().format();
    return m ? *m : nullptr;
}

TEST(RosExport, WithinTheLimitsTheRecordsTimesAreKept) {
    auto model = tiago();
    ASSERT_TRUE(model);
    auto out = rosExport(oneAction(), *model);
    ASSERT_TRUE(out) << out.error().format();
    ASSERT_EQ(out->steps.size(), 1u);
    EXPECT_TRUE(out->warnings.empty());
    EXPECT_DOUBLE_EQ(out->steps[0].duration, 1.0);
    ASSERT_EQ(out->steps[0].files.size(), 2u); // arm_controller and torso_controller
    const YAML::Node arm = YAML::Load(out->steps[0].files[0].text);
    EXPECT_EQ(arm["joint_names"].size(), 7u);
    EXPECT_EQ(arm["points"].size(), 11u);
    // Central differences inside: arm_1_joint's 0.5 rad/s.
    EXPECT_NEAR(arm["points"][5]["velocities"][0].as<double>(), 0.5, 1e-12);
    const YAML::Node torso = YAML::Load(out->steps[0].files[1].text);
    EXPECT_EQ(torso["joint_names"][0].as<std::string>(), "torso_lift_joint");
}

TEST(RosExport, FasterThanAVelocityLimitIsRetimedAndSaid) {
    auto model = tiago();
    ASSERT_TRUE(model);
    ExecutionRecord r = oneAction();
    for (auto& t : r.trajectories[0].arm.times)
        t /= 10; // 5 rad/s on arm_1_joint, whose limit is 1.95
    auto out = rosExport(r, *model);
    ASSERT_TRUE(out) << out.error().format();
    ASSERT_EQ(out->steps.size(), 1u);
    const RosStep& s = out->steps[0];
    EXPECT_NEAR(s.end - s.start, 0.1, 1e-12);
    EXPECT_NEAR(s.duration, 0.5 / 1.95, 1e-9);
    ASSERT_EQ(s.notes.size(), 1u);
    EXPECT_NE(s.notes[0].find("arm_1_joint"), std::string::npos) << s.notes[0];
    EXPECT_NE(s.notes[0].find("retimed"), std::string::npos) << s.notes[0];
    ASSERT_EQ(out->warnings.size(), 1u);
    EXPECT_NE(out->planYaml.find("retimed"), std::string::npos);
    const YAML::Node arm = YAML::Load(s.files[0].text);
    for (const auto& p : arm["points"])
        EXPECT_LE(std::abs(p["velocities"][0].as<double>()), 1.95 * (1 + 1e-9));
}

TEST(RosExport, AGripperFasterThanItsLimitIsRetimedAndSaid) {
    auto model = tiago();
    ASSERT_TRUE(model);
    ExecutionRecord r = oneAction();
    ActionTrajectory& a = r.trajectories[0];
    a.gripper.jointNames = {"gripper_right_finger_joint", "gripper_left_finger_joint"};
    a.gripper.times = {0.0, 1.5};
    a.gripper.points = {{0.044, 0.044}, {0.0, 0.0}};
    a.endTime = 1.5;
    auto out = rosExport(r, *model);
    ASSERT_TRUE(out) << out.error().format();
    // The first command (opening unknown before it), the arm, the close after the arm.
    ASSERT_EQ(out->steps.size(), 3u);
    EXPECT_EQ(out->steps[0].kind, RosStepKind::Gripper);
    EXPECT_EQ(out->steps[1].kind, RosStepKind::Arm);
    const RosStep& close = out->steps[2];
    EXPECT_EQ(close.kind, RosStepKind::Gripper);
    EXPECT_DOUBLE_EQ(close.start, 1.0); // after the arm stopped
    EXPECT_DOUBLE_EQ(close.end, 1.5);
    // 0.044 m from rest to rest at 0.05 m/s peak: 1.5 * 0.044 / 0.05 = 1.32 s, not 0.5 s.
    EXPECT_NEAR(close.duration, 1.32, 1e-9);
    ASSERT_EQ(close.notes.size(), 1u);
    EXPECT_NE(close.notes[0].find("retimed"), std::string::npos);
    const YAML::Node g = YAML::Load(close.files[0].text);
    ASSERT_EQ(g["points"].size(), 2u);
    EXPECT_EQ(g["points"][0]["positions"][0].as<double>(), 0.044);
    EXPECT_EQ(g["points"][1]["positions"][0].as<double>(), 0.0);
}

TEST(RosExport, RecordsTheRobotCannotFollowAreRefusedWithTheReason) {
    auto model = tiago();
    ASSERT_TRUE(model);
    struct Case {
        const char* name;
        void (*edit)(ExecutionRecord&);
        const char* expect;
    };
    const std::array<Case, 6> cases{{
        {"joint twice",
         [](ExecutionRecord& r) { r.trajectories[0].arm.jointNames[2] = "arm_1_joint"; },
         "named twice"},
        {"position limit",
         [](ExecutionRecord& r) { r.trajectories[0].arm.points[3][2] = 1.2; }, // arm_2 > 1.09
         "arm_2_joint is 1.2"},
        {"unknown joint",
         [](ExecutionRecord& r) { r.trajectories[0].arm.jointNames[7] = "arm_8_joint"; },
         "arm_8_joint"},
        {"jump",
         [](ExecutionRecord& r) {
             r.trajectories[0].arm.times[4] = r.trajectories[0].arm.times[3];
         },
         "jumps"},
        {"time goes back", [](ExecutionRecord& r) { r.trajectories[0].arm.times[4] = 0.05; },
         "time goes back"},
        {"nothing executed", [](ExecutionRecord& r) { r.trajectories.clear(); },
         "no executed action"},
    }};
    for (const Case& c : cases) {
        ExecutionRecord r = oneAction();
        c.edit(r);
        auto out = rosExport(r, *model);
        ASSERT_FALSE(out) << c.name;
        EXPECT_EQ(out.error().code, core::ErrorCode::BadInput) << c.name;
        EXPECT_NE(out.error().format().find(c.expect), std::string::npos)
            << c.name << ": " << out.error().format();
    }
}

// --- the output folder --------------------------------------------------------------------

TEST(RosExport, TheFolderIsReplacedAsAWholeAndForeignFilesAreNeverTouched) {
    auto model = tiago();
    ASSERT_TRUE(model);
    auto out = rosExport(oneAction(), *model);
    ASSERT_TRUE(out);
    const fs::path dir = freshDir("folder");
    const fs::path parent = dir.parent_path();
    // New (with a missing parent), then again over the earlier export: a stale step file of
    // the earlier one is gone.
    ASSERT_TRUE(writeRosExport(*out, (dir / "a" / "b").string()));
    ASSERT_TRUE(core::writeFileAtomic((dir / "a" / "b" / "099-old-arm.yaml").string(), "x: 1\n"));
    ASSERT_TRUE(writeRosExport(*out, (dir / "a" / "b").string()));
    EXPECT_FALSE(fs::exists(dir / "a" / "b" / "099-old-arm.yaml"));
    EXPECT_TRUE(fs::exists(dir / "a" / "b" / "plan.yaml"));
    // A folder with something else in it.
    fs::create_directories(dir / "mine");
    ASSERT_TRUE(core::writeFileAtomic((dir / "mine" / "notes.txt").string(), "keep\n"));
    auto st = writeRosExport(*out, (dir / "mine").string());
    ASSERT_FALSE(st);
    EXPECT_NE(st.error().message.find("notes.txt"), std::string::npos) << st.error().message;
    EXPECT_EQ(*core::readTextFile((dir / "mine" / "notes.txt").string()), "keep\n");
    EXPECT_FALSE(fs::exists(dir / "mine" / "plan.yaml"));
    // A file, and a path under a file.
    ASSERT_TRUE(core::writeFileAtomic((dir / "file").string(), "x"));
    st = writeRosExport(*out, (dir / "file").string());
    ASSERT_FALSE(st);
    EXPECT_NE(st.error().message.find("not a folder"), std::string::npos) << st.error().message;
    st = writeRosExport(*out, (dir / "file" / "sub").string());
    ASSERT_FALSE(st);
    EXPECT_EQ(*core::readTextFile((dir / "file").string()), "x");
    // No temporary folder is left behind.
    for (const auto& d : {dir, dir / "a"})
        for (const auto& e : fs::directory_iterator(d))
            EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
    fs::remove_all(parent);
}

// --- the command --------------------------------------------------------------------------

using ts::test::CliRun;

CliRun tamp(const std::string& args) {
    return ts::test::runTamp(TS_TAMP_EXE, args);
}

TEST(RosExportCli, WritesWhatTheEngineWritesAndRefusesBadInputWithExitOne) {
    const Solved& s = solved();
    ASSERT_TRUE(s.why.empty()) << s.why;
    const fs::path dir = freshDir("cli");
    fs::create_directories(dir);
    const fs::path record = dir / "run.json";
    ASSERT_TRUE(s.record.write(record.string()));
    CliRun r = tamp("export-ros " + record.string() + " --out " + (dir / "ros").string());
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("plan.yaml"), std::string::npos) << r.out;
    RosExportOptions options;
    options.recordName = record.string();
    options.robotName = "bundled TIAGo (assets/tiago/tiago.urdf)";
    auto out = rosExport(s.record, *s.model, options);
    ASSERT_TRUE(out);
    EXPECT_EQ(*core::readTextFile((dir / "ros" / "plan.yaml").string()), out->planYaml);
    for (const auto& w : out->warnings)
        EXPECT_NE(r.out.find(w), std::string::npos) << w; // every note is said

    // Bad input: exit 1 and one message naming the problem.
    ASSERT_TRUE(core::writeFileAtomic((dir / "bad.json").string(), "{\n  \"format\": [\n"));
    ASSERT_TRUE(core::writeFileAtomic((dir / "file").string(), "x"));
    const std::array<std::pair<std::string, std::string>, 6> bad{{
        {"export-ros " + (dir / "missing.json").string() + " --out " + (dir / "o").string(),
         "missing.json"},
        {"export-ros " + (dir / "bad.json").string() + " --out " + (dir / "o").string(),
         "bad.json:"},
        {"export-ros " + (dir / "file").string() + " --out " + (dir / "o").string(), "file"},
        {"export-ros " + record.string(), "--out DIR is required"},
        {"export-ros " + record.string() + " --out " + (dir / "file").string(), "not a folder"},
        {"export-ros " + record.string() + " --out " + (dir / "o").string() + " --robot " +
             (dir / "none.urdf").string(),
         "none.urdf"},
    }};
    for (const auto& [args, word] : bad) {
        r = tamp(args);
        EXPECT_EQ(r.code, 1) << args << "\n" << r.out;
        EXPECT_NE(r.out.find(word), std::string::npos) << args << "\n" << r.out;
    }
    EXPECT_FALSE(fs::exists(dir / "o"));
    r = tamp("export-ros --help");
    EXPECT_EQ(r.code, 0);
    EXPECT_NE(r.out.find("Usage: tamp export-ros RECORD --out DIR"), std::string::npos) << r.out;
    r = tamp("--help");
    EXPECT_NE(r.out.find("export-ros"), std::string::npos) << r.out;
    fs::remove_all(dir.parent_path());
}

} // namespace
} // namespace ts::tamp
