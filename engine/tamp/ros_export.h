// SPDX-License-Identifier: Apache-2.0
#pragma once

// An execution record as ROS 2 messages for replay on a robot (issue 18, docs/ros-replay.md):
// every executed action becomes a sequence of steps in time order, each moving one part of
// the robot while the others stand still:
//  - arm: a trajectory_msgs/msg/JointTrajectory per controller (the arm joints for
//    arm_controller, the torso's for torso_controller; same times), positions and velocities
//    (central finite differences, zero at both ends: every step starts and ends at rest);
//  - gripper: a JointTrajectory of the finger joints for gripper_controller (PAL's ROS 2
//    gripper controller is a joint_trajectory_controller), from the last commanded opening to
//    the new one;
//  - base: a nav_msgs/msg/Path in `frameId` (poses with yaw quaternions, stamps = the record's
//    times in seconds from the start of the run).
// plus plan.yaml, the steps in order (action, files, record start/end, exported duration).
//
// Joint names, position limits and velocity limits come from the robot model (its URDF). A
// record that leaves a position limit, or jumps (two positions at one time), is refused; one
// that moves faster than a velocity limit is retimed — that step's time axis stretched until
// the fastest joint is at its limit — and the step carries a note saying so. Nothing is
// clamped silently.
//
// The text is YAML that yaml-cpp, PyYAML (`ros2 topic pub`, `ros2 action send_goal`) and
// rclpy's message conversion read: floats always have a '.', exponents a sign.

#include <string>
#include <vector>

#include "core/result.h"
#include "robot/robot_model.h"
#include "tamp/execution_record.h"

namespace ts::tamp {

struct RosExportOptions {
    std::string frameId = "map"; ///< frame of the base paths: the world file's frame
    std::string armController = "arm_controller";
    std::string torsoController = "torso_controller";
    std::string gripperController = "gripper_controller";
    std::string followPathAction = "/follow_path"; ///< nav2's FollowPath, for plan.yaml
    std::string recordName;                        ///< for plan.yaml (the record's path)
    std::string robotName;                         ///< for plan.yaml (the URDF's path)
};

enum class RosStepKind { Arm, Gripper, Base };
[[nodiscard]] const char* toString(RosStepKind kind);

/// One file of a step: a message as YAML and where it goes.
struct RosFile {
    std::string name;   ///< "002-pick-arm.yaml"
    std::string type;   ///< "trajectory_msgs/msg/JointTrajectory", "nav_msgs/msg/Path"
    std::string target; ///< "/arm_controller/follow_joint_trajectory", "/follow_path"
    std::string text;   ///< the message
    int points = 0;     ///< trajectory points or path poses
};

struct RosStep {
    int index = 0;  ///< 1-based, the order of execution
    int action = 0; ///< 1-based index of the action in the record's trajectories
    std::string actionText;
    RosStepKind kind = RosStepKind::Arm;
    double start = 0.0;    ///< record time (s from the start of the run)
    double end = 0.0;      ///< record time
    double duration = 0.0; ///< of the exported files; > end - start when retimed
    std::vector<RosFile> files;
    std::vector<std::string> notes; ///< retiming, overlaps: what differs from the record
};

struct RosExport {
    std::vector<RosStep> steps;
    std::vector<std::string> warnings; ///< every note of every step, prefixed with the step
    std::string planYaml;
};

/// The steps of `record` for `model` (the robot the record was planned for: its joint names
/// must be movable joints of the model). Errors (BadInput): no executed action, a joint the
/// model lacks, a non-finite value, a position outside the model's limits, a jump in time.
[[nodiscard]] core::Result<RosExport> rosExport(const ExecutionRecord& record,
                                                const robot::RobotModel& model,
                                                const RosExportOptions& options = {});

/// Writes the files and plan.yaml into `dir` as a whole: they are written into a new folder
/// next to it which then replaces `dir`, so a failure leaves `dir` as it was. `dir` may be
/// absent (its parents are created), empty, or an earlier export (plan.yaml and NNN-*.yaml
/// only); a folder holding anything else, or a path that is not a folder, is refused.
[[nodiscard]] core::Status writeRosExport(const RosExport& out, const std::string& dir);

} // namespace ts::tamp
