// SPDX-License-Identifier: Apache-2.0
#include "robot/tiago.h"

#include <algorithm>
#include <set>

#include "core/paths.h"
#include "robot/srdf.h"

namespace ts::robot::tiago {

namespace {

NamedPose armPose(std::string name, const std::array<double, 8>& torsoArm, std::string description,
                  double fingers = 0.0) {
    NamedPose p;
    p.name = std::move(name);
    p.description = std::move(description);
    for (std::size_t i = 0; i < torsoArm.size(); ++i)
        p.values[kArmTorsoJoints[i]] = torsoArm[i];
    p.values["gripper_right_finger_joint"] = fingers;
    p.values["gripper_left_finger_joint"] = fingers;
    return p;
}

} // namespace

std::vector<NamedPose> namedPoses() {
    // torso, arm_1 .. arm_7 (tiago.md section 4, play_motion final waypoints).
    return {
        armPose("home", {0.15, 0.20, -1.34, -0.20, 1.94, -1.57, 1.37, 0.0},
                "play_motion home: arm tucked (what 'tuck arm' plays)"),
        armPose("tuck", {0.15, 0.20, -1.34, -0.20, 1.94, -1.57, 1.37, 0.0}, "same as home"),
        armPose("unfold_arm", {0.30, 0.21, -0.2, -2.2, 1.15, -1.57, 0.2, 0.0},
                "play_motion unfold_arm: arm out"),
        armPose("reach_max", {0.35, 0.9, 1.0, -3.45, 0.45, 2.05, 1.0, 0.0},
                "play_motion reach_max: arm raised high"),
        armPose("reach_floor", {0.16, 1.6, -0.55, 0.0, 1.03, -1.57, -0.07, 0.0},
                "play_motion reach_floor"),
        armPose("pregrasp_weight", {0.10, 1.6, -1.18, -3.16, 2.0, -1.57, -0.07, 0.0},
                "play_motion pregrasp_weight"),
        armPose("prepare_grasp", {0.34, 0.10, 0.47, -0.20, 1.56, 1.60, 0.25, 1.19},
                "play_motion prepare_grasp"),
        armPose("offer", {0.296, 1.61, -0.93, -3.14, 1.83, -1.577, -0.62, -1.577},
                "play_motion offer, gripper open", 0.044),
        armPose("zero", {0, 0, 0, 0, 0, 0, 0, 0}, "all joints zero: arm stretched to the right"),
        // Carrying set: the arm folded up in front of the body, so a held object stays inside
        // the base footprint while the base moves.
        armPose("carry_high", {0.34, 0.10, 0.47, -0.20, 1.56, 1.60, 0.25, 1.19},
                "carrying: torso up, gripper above the base front (prepare_grasp)"),
        armPose("carry_tuck", {0.30, 0.20, -1.34, -0.20, 1.94, -1.57, 1.37, 0.0},
                "carrying: home arm with the torso raised"),
        armPose("carry_side", {0.25, 0.40, -0.6, -2.6, 2.0, -1.2, 0.6, 0.0},
                "carrying: forearm vertical at the right side of the torso"),
    };
}

ModelOptions modelOptions() {
    ModelOptions o;
    o.planarBase = true;
    o.graspFrame = std::string(kGraspFrame);
    o.namedPoses = namedPoses();
    o.selfCollisionPairs = selfCollisionPairs();
    return o;
}

namespace {

/// The layout check of loadTiago and loadCompatible.
core::Status checkLayout(const RobotModel& m, const std::string& path) {
    if (m.nq() != kNq)
        return core::fail(core::badInput(path + ": expected " + std::to_string(kNq) +
                                         " configuration entries, the file gives " +
                                         std::to_string(m.nq())));
    const std::array<const char*, 3> base{"base_x_joint", "base_y_joint", "base_yaw_joint"};
    for (int index = 0; index < kNq; ++index) {
        const char* name = index < kTorso ? base[std::size_t(index)]
                                          : plannedJoints()[std::size_t(index - kTorso)];
        auto qi = m.qIndex(name);
        if (!qi || *qi != index)
            return core::fail(core::badInput(path + ": joint '" + name +
                                             "' is not at configuration index " +
                                             std::to_string(index)));
    }
    return {};
}

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names)
        s += (s.empty() ? "" : ", ") + n;
    return s.empty() ? "(none)" : s;
}

} // namespace

const std::array<const char*, 12>& plannedJoints() {
    static const std::array<const char*, 12> names{"torso_lift_joint",
                                                   "arm_1_joint",
                                                   "arm_2_joint",
                                                   "arm_3_joint",
                                                   "arm_4_joint",
                                                   "arm_5_joint",
                                                   "arm_6_joint",
                                                   "arm_7_joint",
                                                   "gripper_right_finger_joint",
                                                   "gripper_left_finger_joint",
                                                   "head_1_joint",
                                                   "head_2_joint"};
    return names;
}

core::Result<RobotModelPtr> loadTiago(const std::string& urdfPath, const core::LogSink& log) {
    std::string path = urdfPath.empty() ? core::findDataFile("assets/tiago/tiago.urdf") : urdfPath;
    if (path.empty())
        return core::fail(core::notFound("assets/tiago/tiago.urdf not found in the data folders"));
    auto urdf = loadUrdf(path, log);
    if (!urdf) return core::fail(std::move(urdf.error()));
    auto model = RobotModel::build(*urdf, modelOptions());
    if (!model) return core::fail(std::move(model.error().within("in " + path)));
    if (auto ok = checkLayout(**model, path); !ok) return core::fail(ok.error());
    return model;
}

core::Result<RobotModelPtr> loadCompatible(const RobotFiles& files, const core::LogSink& log) {
    if (files.urdf.empty()) return core::fail(core::badInput("no URDF file given"));
    UrdfOptions uo;
    uo.packagePath = files.packagePath;
    auto urdf = loadUrdf(files.urdf, uo, log);
    if (!urdf) return core::fail(std::move(urdf.error()));
    ModelOptions options = modelOptions();
    std::string groupsText;
    if (!files.srdf.empty()) {
        auto srdf = loadSrdf(files.srdf, log);
        if (!srdf) return core::fail(std::move(srdf.error()));
        if (auto ok = applySrdf(*srdf, *urdf, options, log); !ok)
            return core::fail(std::move(ok.error().within("with SRDF " + files.srdf)));
        // The SRDF may name a tool frame of its own; the planner grasps at TIAGo's.
        options.graspFrame = std::string(kGraspFrame);
        if (options.groups)
            groupsText = "; the SRDF's groups: arm " + joined(options.groups->arm) + ", torso " +
                         joined(options.groups->torso) + ", gripper " +
                         joined(options.groups->gripper);
        options.planarBase = true;
    }
    const auto hasJoint = [&](const std::string& n) {
        return std::ranges::find(urdf->joints, n, &UrdfJoint::name) != urdf->joints.end();
    };
    // TIAGo++ names its arms arm_right_* and arm_left_*: the planner's constants name one arm.
    for (const char* side : {"right", "left"})
        if (hasJoint(std::string("arm_") + side + "_1_joint"))
            return core::fail(core::badInput(
                files.urdf + ": a two-armed robot (arm_" + side +
                "_1_joint): the planner moves one arm named arm_1..7_joint and cannot plan for "
                "TIAGo++ yet" +
                (files.armSide.empty() ? "" : " (side=\"" + files.armSide + "\" was asked for)")));
    if (files.armSide == "left" && hasJoint("arm_1_joint"))
        return core::fail(core::badInput(
            files.urdf + ": side=\"left\", but this TIAGo has one arm, on the right"));
    if (!files.armSide.empty() && files.armSide != "right" && files.armSide != "left")
        return core::fail(
            core::badInput("arm side must be right or left, not '" + files.armSide + "'"));
    const std::set<std::string> planned(plannedJoints().begin(), plannedJoints().end());
    std::vector<std::string> missing;
    for (const char* name : plannedJoints()) {
        auto j = std::ranges::find(urdf->joints, std::string(name), &UrdfJoint::name);
        if (j == urdf->joints.end())
            missing.push_back(name);
        else if (j->type == JointType::Fixed || j->type == JointType::Planar || j->mimic)
            missing.push_back(std::string(name) + " (it is " +
                              (j->mimic ? std::string("a mimic joint") : toString(j->type)) + ")");
    }
    const bool hasGrasp =
        std::ranges::any_of(urdf->links, [](const UrdfLink& l) { return l.name == kGraspFrame; });
    if (!hasGrasp) missing.push_back("link " + std::string(kGraspFrame));
    if (!missing.empty())
        return core::fail(core::badInput(
            files.urdf + ": not a TIAGo the planner can move: missing " + joined(missing) +
            groupsText +
            " (the planner moves TIAGo's torso_lift_joint, arm_1..7_joint, "
            "gripper_{right,left}_finger_joint and head_1/2_joint and grasps at "
            "gripper_grasping_frame; TIAGo++ and the Hey5 hand name theirs otherwise)"));
    // Everything else movable is held at zero, and the planned joints take the layout's order
    // (the configuration follows the joints' order in the URDF).
    std::vector<std::string> held;
    for (auto& j : urdf->joints) {
        if (planned.contains(j.name) || j.type == JointType::Fixed) continue;
        if (j.mimic && planned.contains(j.mimic->joint)) continue;
        held.push_back(j.name);
        j.type = JointType::Fixed;
        j.mimic.reset();
    }
    if (!held.empty()) log.info(files.urdf + ": held at zero (not planned): " + joined(held));
    std::ranges::stable_sort(urdf->joints, [](const UrdfJoint& a, const UrdfJoint& b) {
        auto rank = [](const std::string& n) {
            auto it = std::ranges::find(plannedJoints(), n);
            return it == plannedJoints().end() ? int(plannedJoints().size())
                                               : int(it - plannedJoints().begin());
        };
        return rank(a.name) < rank(b.name);
    });
    auto model = RobotModel::build(*urdf, options);
    if (!model) return core::fail(std::move(model.error().within("in " + files.urdf)));
    if (auto ok = checkLayout(**model, files.urdf); !ok) return core::fail(ok.error());
    return model;
}

} // namespace ts::robot::tiago

namespace ts::robot::tiago {

std::vector<std::pair<std::string, std::string>> selfCollisionPairs() {
    const std::vector<std::string> body{"base_link",
                                        "base_antenna_left_link",
                                        "base_antenna_right_link",
                                        "wheel_left_link",
                                        "wheel_right_link",
                                        "caster_front_right_2_link",
                                        "caster_front_left_2_link",
                                        "caster_back_right_2_link",
                                        "caster_back_left_2_link",
                                        "torso_fixed_link",
                                        "torso_fixed_column_link",
                                        "torso_lift_link",
                                        "head_1_link",
                                        "head_2_link"};
    const std::vector<std::string> distal{"arm_3_link",
                                          "arm_4_link",
                                          "arm_5_link",
                                          "arm_6_link",
                                          "arm_tool_link",
                                          "wrist_ft_link",
                                          "wrist_ft_tool_link",
                                          "gripper_link",
                                          "gripper_right_finger_link",
                                          "gripper_left_finger_link"};
    const std::vector<std::string> upperArm{"arm_1_link", "arm_2_link"};
    const std::vector<std::string> hand{"arm_5_link",
                                        "arm_6_link",
                                        "wrist_ft_link",
                                        "wrist_ft_tool_link",
                                        "gripper_link",
                                        "gripper_right_finger_link",
                                        "gripper_left_finger_link"};
    std::vector<std::pair<std::string, std::string>> pairs;
    for (const auto& a : distal)
        for (const auto& b : body) {
            // The conservative arm_3 capsule overlaps the torso core at home and the head box
            // at reach_max, where the real meshes do not touch: the upper arm is checked
            // against the base and the fixed torso only.
            if (a == "arm_3_link" && (b == "torso_lift_link" || b == "head_2_link")) continue;
            pairs.emplace_back(a, b);
        }
    for (const auto& a : hand)
        for (const auto& b : upperArm)
            pairs.emplace_back(a, b);
    return pairs;
}

} // namespace ts::robot::tiago
