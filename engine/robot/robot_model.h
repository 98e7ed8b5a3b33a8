// SPDX-License-Identifier: Apache-2.0
#pragma once

// Robot model in the style of Pinocchio: an immutable RobotModel shared between threads
// (std::shared_ptr<const RobotModel>) and a mutable KinematicsData per thread. Algorithms are
// free functions: forwardKinematics(model, data, q), frameJacobian(model, data, frame, J).
//
// Frames are links (every URDF link, including sensor and tool frames that only hang on a
// fixed joint). FrameId is the link index; look it up once by name, never in a loop.
//
// Configuration vector q: one entry per movable joint. With ModelOptions::planarBase the
// virtual joints base_x_joint (prismatic, world x), base_y_joint (prismatic, world y) and
// base_yaw_joint (revolute about z, unbounded) come first, then the URDF's movable joints in
// document order. For TIAGo the indices are in robot/tiago.h.
//
// Mimic joints have no entry: they move with the joint they mimic (value = multiplier * q +
// offset, chains of mimics composed), in FK and in the Jacobians; their own limits are not
// enforced. A planar URDF joint NAME becomes three virtual joints NAME/x, NAME/y (prismatic in
// the plane) and NAME/theta (about its axis), with frames NAME/x and NAME/y between them.

#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/result.h"
#include "robot/urdf.h"

namespace ts::robot {

using FrameId = int;

struct Joint {
    std::string name;
    JointType type = JointType::Fixed;
    int parentLink = -1;
    int childLink = -1;
    int qIndex = -1; ///< -1 for fixed joints
    Eigen::Isometry3d parent_T_joint = Eigen::Isometry3d::Identity();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ(); ///< unit, in the child link frame
    double lower = 0;       ///< -inf when unbounded (continuous, base x/y/yaw)
    double upper = 0;       ///< +inf when unbounded
    double velocity = 0;    ///< 0 when the URDF gives none
    bool isVirtual = false; ///< the planar base's joints, and the joints of a planar URDF joint
    int mimicOf = -1;       ///< joint index of the (non-mimic) joint this one follows, or -1
    double multiplier = 1;  ///< joint value = multiplier * q[qIndex] + offset
    double offset = 0;
};

struct Link {
    std::string name;
    int parent = -1; ///< parent link index, -1 for the root
    int joint = -1;  ///< joint from the parent, -1 for the root
    std::vector<GeometryElement> visuals;
    std::vector<GeometryElement> collisions;
};

struct NamedConfiguration {
    std::string name;
    Eigen::VectorXd q;
    std::string description;
};

/// A named pose by joint name; joints it does not mention take the neutral value.
struct NamedPose {
    std::string name;
    std::map<std::string, double> values;
    std::string description;
};

/// Joint names per role (an SRDF's groups through applySrdf in robot/srdf.h, or by hand).
/// Fixed and mimic joints named here are skipped; a planar joint stands for its three.
struct JointGroupNames {
    std::vector<std::string> arm, torso, gripper, head;
    std::string toolLink; ///< the end effector's parent link; empty if none
};

/// Configuration indices per role, in configuration order.
struct JointGroups {
    std::vector<int> arm, torso, gripper, head;
    FrameId tool = -1; ///< -1 if none
};

/// TIAGo's names (arm_1..7_joint, torso_lift_joint, the gripper or hand joints, head_1/2_joint,
/// arm_tool_link): the groups of a model built without an SRDF, where it has those joints.
[[nodiscard]] JointGroupNames tiagoJointGroupNames();

struct ModelOptions {
    bool planarBase = false; ///< prepend base_x/base_y/base_yaw virtual joints
    std::string graspFrame;  ///< optional tool frame name (must exist)
    std::vector<NamedPose> namedPoses;
    /// Link pairs a self-collision check tests (as an SRDF's disabled-collision list leaves
    /// them); every other pair of links is disabled. Empty: the checker's own rule.
    std::vector<std::pair<std::string, std::string>> selfCollisionPairs;
    /// Joint groups; unset: tiagoJointGroupNames(), keeping the names the model has. Set: every
    /// name must exist (NotFound names the group).
    std::optional<JointGroupNames> groups;
};

class RobotModel {
public:
    [[nodiscard]] static core::Result<std::shared_ptr<const RobotModel>>
    build(const UrdfRobot& urdf, const ModelOptions& options = {});

    [[nodiscard]] const std::string& name() const { return name_; }
    [[nodiscard]] int nq() const { return nq_; }
    [[nodiscard]] int linkCount() const { return int(links_.size()); }
    [[nodiscard]] const std::vector<Link>& links() const { return links_; }
    [[nodiscard]] const std::vector<Joint>& joints() const { return joints_; }
    [[nodiscard]] const Link& link(FrameId f) const { return links_[std::size_t(f)]; }
    [[nodiscard]] const Joint& joint(int j) const { return joints_[std::size_t(j)]; }
    /// The joint driving configuration entry qIndex.
    [[nodiscard]] const Joint& jointOfQ(int qIndex) const {
        return joints_[std::size_t(qJoint_[std::size_t(qIndex)])];
    }
    [[nodiscard]] const std::string& root() const { return links_.front().name; }

    /// Frame lookup by link name. NotFound lists the closest names.
    [[nodiscard]] core::Result<FrameId> frame(std::string_view name) const;
    [[nodiscard]] std::optional<FrameId> findFrame(std::string_view name) const;
    /// Configuration index of a movable joint by name.
    [[nodiscard]] core::Result<int> qIndex(std::string_view jointName) const;
    /// The grasp/tool frame from ModelOptions, -1 if none.
    [[nodiscard]] FrameId graspFrame() const { return graspFrame_; }
    /// Arm, torso, gripper and head joints (ModelOptions::groups).
    [[nodiscard]] const JointGroups& groups() const { return groups_; }

    [[nodiscard]] const Eigen::VectorXd& lowerLimits() const { return lower_; }
    [[nodiscard]] const Eigen::VectorXd& upperLimits() const { return upper_; }
    [[nodiscard]] const Eigen::VectorXd& velocityLimits() const { return velocity_; }
    /// Zero, moved into the limits where zero is outside them.
    [[nodiscard]] Eigen::VectorXd neutral() const;
    [[nodiscard]] bool withinLimits(const Eigen::VectorXd& q, double tolerance = 1e-9) const;
    [[nodiscard]] Eigen::VectorXd clamped(const Eigen::VectorXd& q) const;

    [[nodiscard]] const std::vector<NamedConfiguration>& namedConfigurations() const {
        return named_;
    }
    [[nodiscard]] core::Result<Eigen::VectorXd> namedConfiguration(std::string_view name) const;
    /// ModelOptions::selfCollisionPairs as sorted (lower, higher) frame pairs; empty if none.
    [[nodiscard]] const std::vector<std::pair<FrameId, FrameId>>& selfCollisionPairs() const {
        return selfPairs_;
    }

    /// Link indices from the root to `f` inclusive (topological order).
    [[nodiscard]] std::span<const int> chain(FrameId f) const { return chains_[std::size_t(f)]; }
    /// Movable joints (joint indices) between the root and `f`, root first.
    [[nodiscard]] std::span<const int> supportingJoints(FrameId f) const {
        return supports_[std::size_t(f)];
    }
    /// True if configuration entry qIndex moves frame f.
    [[nodiscard]] bool moves(int qIndex, FrameId f) const;

    /// Flattened kinematic tree for the hot loops (one entry per link, topological order).
    struct Step {
        Eigen::Matrix3d parent_R_joint;
        Eigen::Vector3d parent_p_joint;
        Eigen::Vector3d axis;
        int parent = -1;
        int q = -1;
        int motion = 0;   // 0 fixed, 1 revolute z, 2 revolute other, 3 prismatic
        double scale = 1; // joint value = scale * q[q] + offset (mimic joints)
        double offset = 0;
    };
    [[nodiscard]] const std::vector<Step>& steps() const { return steps_; }

private:
    RobotModel() = default;
    core::Status resolveGroups(const ModelOptions& options);

    std::vector<Step> steps_;

    std::string name_;
    int nq_ = 0;
    std::vector<Link> links_;   // topological order, root first
    std::vector<Joint> joints_; // joints_[i] has childLink == i + 1 for i < linkCount-1
    std::vector<int> qJoint_;   // qIndex -> joint index
    std::vector<std::vector<int>> chains_;
    std::vector<std::vector<int>> supports_;
    std::vector<std::vector<char>> movedBy_; // [link][qIndex]
    std::map<std::string, int, std::less<>> frameByName_;
    FrameId graspFrame_ = -1;
    JointGroups groups_;
    Eigen::VectorXd lower_, upper_, velocity_;
    std::vector<NamedConfiguration> named_;
    std::vector<std::pair<FrameId, FrameId>> selfPairs_;
};

using RobotModelPtr = std::shared_ptr<const RobotModel>;

/// A start configuration: the named pose `armPose` (or "home" when empty or unknown, else
/// neutral) with the planar base's virtual joints, when the model has them, at (x, y, yaw).
[[nodiscard]] Eigen::VectorXd startConfiguration(const RobotModel& model, double x, double y,
                                                 double yaw, std::string_view armPose = {});

/// Per-thread results of the kinematics algorithms. Construct once per thread and reuse: the
/// algorithms do not allocate.
struct KinematicsData {
    explicit KinematicsData(const RobotModel& model);
    /// Pose of every link frame in the world (the model's root frame).
    std::vector<Eigen::Isometry3d> world_T_frame;
};

/// Updates world_T_frame for every frame. q has model.nq() entries.
void forwardKinematics(const RobotModel& model, KinematicsData& data,
                       const Eigen::Ref<const Eigen::VectorXd>& q);
/// Updates only the frames from the root to `frame` (cheaper inside solvers).
void forwardKinematics(const RobotModel& model, KinematicsData& data,
                       const Eigen::Ref<const Eigen::VectorXd>& q, FrameId frame);

/// Geometric Jacobian (6 x nq) of `frame`'s origin, world-aligned: rows 0-2 the linear
/// velocity of the origin, rows 3-5 the angular velocity, both in world coordinates.
/// Needs forwardKinematics of the same q first (at least up to `frame`).
void frameJacobian(const RobotModel& model, const KinematicsData& data, FrameId frame,
                   Eigen::Ref<Eigen::MatrixXd> J);

/// Updates only the frames f with frames[f] != 0 (linkCount() entries); the others keep
/// their values from an earlier call, so the set must contain every frame below one it
/// contains that a changed joint moves (e.g. all frames moved by the planned joints).
void forwardKinematics(const RobotModel& model, KinematicsData& data,
                       const Eigen::Ref<const Eigen::VectorXd>& q, std::span<const char> frames);

/// Linear velocity Jacobian (3 x nq) of a point rigidly attached to `frame`, given in world
/// coordinates at the current configuration.
void pointJacobian(const RobotModel& model, const KinematicsData& data, FrameId frame,
                   const Eigen::Vector3d& world_p, Eigen::Ref<Eigen::MatrixXd> J);

} // namespace ts::robot
