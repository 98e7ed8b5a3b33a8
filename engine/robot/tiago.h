// SPDX-License-Identifier: Apache-2.0
#pragma once

// The bundled TIAGo model (assets/tiago/tiago.urdf, from shared/reference/tiago.md) with the
// planar base, its configuration layout and named configurations.
//
// Configuration layout (loadTiago() checks it):
//   0 base_x  1 base_y  2 base_yaw            (virtual planar base, unbounded)
//   3 torso_lift_joint                        (prismatic 0 .. 0.35 m)
//   4..10 arm_1_joint .. arm_7_joint
//   11 gripper_right_finger_joint  12 gripper_left_finger_joint   (0 .. 0.045 m each)
//   13 head_1_joint  14 head_2_joint

#include <array>
#include <string>
#include <string_view>

#include "core/result.h"
#include "robot/robot_files.h"
#include "robot/robot_model.h"

namespace ts::robot::tiago {

inline constexpr int kBaseX = 0;
inline constexpr int kBaseY = 1;
inline constexpr int kBaseYaw = 2;
inline constexpr int kTorso = 3;
inline constexpr int kArm1 = 4; ///< arm_k_joint is kArm1 + k - 1
inline constexpr int kArm7 = 10;
inline constexpr int kFingerRight = 11;
inline constexpr int kFingerLeft = 12;
inline constexpr int kHead1 = 13;
inline constexpr int kHead2 = 14;
inline constexpr int kNq = 15;

/// The arm_torso group (torso + arm_1..7): configuration indices 3..10, contiguous.
inline constexpr int kArmTorsoFirst = kTorso;
inline constexpr int kArmTorsoCount = 8;
inline constexpr std::array<int, 8> kArmTorsoIndices{3, 4, 5, 6, 7, 8, 9, 10};
inline constexpr std::array<const char*, 8> kArmTorsoJoints{
    "torso_lift_joint", "arm_1_joint", "arm_2_joint", "arm_3_joint",
    "arm_4_joint",      "arm_5_joint", "arm_6_joint", "arm_7_joint"};

inline constexpr std::string_view kGraspFrame = "gripper_grasping_frame";
inline constexpr std::string_view kBaseFrame = "base_footprint";
inline constexpr std::string_view kToolFrame = "arm_tool_link";
inline constexpr double kFingerOpen = 0.044; ///< play_motion "open", per finger

/// The "arm up" configurations for carrying an object while the base moves (thesis 6.1.1:
/// a fixed carrying configuration, with alternatives when it is not reachable).
inline constexpr std::array<std::string_view, 3> kCarryConfigurations{"carry_high", "carry_tuck",
                                                                      "carry_side"};

/// Named poses (play_motion, tiago.md section 4) plus the carrying set.
[[nodiscard]] std::vector<NamedPose> namedPoses();
[[nodiscard]] ModelOptions modelOptions();

/// Loads assets/tiago/tiago.urdf (found with core::findDataFile unless `urdfPath` is given)
/// with the planar base, grasp frame and named configurations, and checks the layout above.
[[nodiscard]] core::Result<RobotModelPtr> loadTiago(const std::string& urdfPath = {},
                                                    const core::LogSink& log = {});

/// The joints the planner moves, in the layout's order from kTorso on (the base's three virtual
/// joints come first): torso, arm_1..7, the two fingers, head_1, head_2.
[[nodiscard]] const std::array<const char*, 12>& plannedJoints();

/// A user's description of a TIAGo (issue 18: a xacro-expanded URDF with its meshes, optionally
/// a MoveIt SRDF) as a model with the layout above, which the geometric backend's TIAGo
/// constants assume. Every joint of plannedJoints() must be a movable joint of the URDF and
/// the grasp frame (kGraspFrame) a link; a missing one is an error naming all that are missing
/// (and, with an SRDF, its groups). Movable joints the planner does not move (wheels, casters,
/// a second arm, hand joints) are held at zero (made fixed, listed on `log`); the planned ones
/// are put in the layout's order. The model options are modelOptions() with the SRDF applied
/// over them (its named poses and collision pairs). TIAGo++ and the Hey5 hand are refused:
/// their joints have other names.
[[nodiscard]] core::Result<RobotModelPtr> loadCompatible(const RobotFiles& files,
                                                         const core::LogSink& log = {});

/// Sets the base pose entries of q.
inline void setBase(Eigen::VectorXd& q, double x, double y, double yaw) {
    q[kBaseX] = x;
    q[kBaseY] = y;
    q[kBaseYaw] = yaw;
}

} // namespace ts::robot::tiago

namespace ts::robot::tiago {

/// Link pairs the self-collision check tests (tiago.md section 5, "for our own checker"):
/// the forearm, wrist and gripper links against the base, torso and head, and against the
/// upper arm (arm_1, arm_2). Every other pair is disabled (adjacent, always touching, or
/// never colliding). arm_3 is not checked against torso_lift_link and head_2_link: its
/// bounding capsule overlaps them in poses the real robot reaches (home, reach_max).
[[nodiscard]] std::vector<std::pair<std::string, std::string>> selfCollisionPairs();

} // namespace ts::robot::tiago
