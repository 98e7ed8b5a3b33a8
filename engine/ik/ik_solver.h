// SPDX-License-Identifier: Apache-2.0
#pragma once

// Inverse kinematics of a frame (by default the model's grasp frame) posed as constrained
// optimisation (thesis 5.3 and 6.1.1):
//   minimise   pose error of the frame to the target (position + orientation)
//   subject to joint limits (bounds),
//              sd(link_i, obstacle_j) >= d_safe for every link/obstacle pair within a margin,
//              linearised with the contact normal and the link Jacobian (thesis eq. 17-18).
// Constraint violations go into the objective as weighted hinge terms on slack variables,
// the weights grow x10 per round (penalty continuation, thesis 5.3) so the solver climbs out
// of infeasible local minima; seeded random restarts cover the rest.
//
// Solver: a damped least-squares (Levenberg-Marquardt, Sugihara 2011) pre-solve reaches the
// pose without obstacles; NLopt SLSQP polishes it and is the solver of the collision-aware
// rounds. Modes: Arm, ArmTorso (base fixed) and WholeBody (planar base as two prismatic and
// one unbounded revolute joint, seeded near the target).
//
// Thread safety: an IkSolver holds scratch space; use one per thread (the model is shared).

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/cancel.h"
#include "core/rng.h"
#include "robot/robot_model.h"

namespace ts::ik {

/// Caller's key for an obstacle (e.g. a world::EntityId value). Identical for all shapes of
/// one entity, so failures name entities, not shapes.
using ObstacleKey = std::uint64_t;

/// One pair within the query margin: a robot link against an obstacle, or against another
/// robot link (self-collision, otherLink >= 0).
struct LinkContact {
    robot::FrameId link = -1;
    robot::FrameId otherLink = -1;                          ///< >= 0 for a robot-robot pair
    ObstacleKey obstacle = 0;                               ///< valid when otherLink < 0
    double distance = 0;                                    ///< signed (m), < 0 penetration
    Eigen::Vector3d pointOnLink = Eigen::Vector3d::Zero();  ///< world witness on `link`
    Eigen::Vector3d pointOnOther = Eigen::Vector3d::Zero(); ///< world witness on the other
    /// Unit, world: from the link towards the other body. Moving the link along -normal (or
    /// the other along +normal) increases the distance at rate 1.
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

/// Signed distances between the robot at a configuration and its surroundings. Implemented
/// over the CollisionWorld by RobotCollision (ik/robot_collision.h); tests use primitives.
class DistanceQuery {
public:
    virtual ~DistanceQuery() = default;
    /// Places the robot at the configuration whose full forward kinematics is in `kin` and
    /// appends every pair closer than `margin` to `out` (which the caller cleared).
    /// `movingLinks` (indexed by link; empty = all) lists the links the solver can move:
    /// pairs between two links outside it may be left out.
    virtual void distances(const robot::KinematicsData& kin, double margin,
                           std::span<const char> movingLinks, std::vector<LinkContact>& out) = 0;
    /// For messages.
    [[nodiscard]] virtual std::string obstacleName(ObstacleKey key) const {
        return "#" + std::to_string(key);
    }
};

enum class IkMode {
    Arm,       ///< the arm joints supporting the frame (TIAGo: arm_1..7)
    ArmTorso,  ///< plus prismatic torso (TIAGo: torso_lift_joint + arm_1..7)
    WholeBody, ///< plus the planar base (needs ModelOptions::planarBase)
};
[[nodiscard]] const char* toString(IkMode mode);

enum class IkStatus {
    Success,
    NoSolution,            ///< the pose is not reachable (even ignoring obstacles)
    CollidesWithReference, ///< every pose-reaching configuration hits the reference furniture
    CollidesWithObjects,   ///< reachable, but only through the objects in `collidingObstacles`
    Cancelled,
};
[[nodiscard]] const char* toString(IkStatus status);

struct IkOptions {
    IkMode mode = IkMode::ArmTorso;
    double positionTolerance = 1e-5;    ///< m
    double orientationTolerance = 1e-4; ///< rad
    double timeBudget = 0.005;          ///< s of this thread's CPU time per solve() (restarts stop)
    int maxAttempts = 100000;           ///< kinematic restarts
    double safetyDistance = 0.01;       ///< d_safe (m)
    double contactMargin = 0.04;        ///< pairs with sd < d_safe + margin enter the QP
    int penaltyRounds = 6;              ///< SQP rounds per collision-aware attempt
    double penaltyInitial = 10.0;       ///< weight of the slack (hinge) terms, first round
    double penaltyGrowth = 10.0;        ///< x per round while violations remain
    int collisionAttempts = 12;         ///< kinematic solutions tried against obstacles
    /// Trust-region steps per collision-aware attempt that keep the pose and descend the
    /// violation (after the penalty rounds; 0 = off).
    int clearanceSteps = 12;
    /// Whole-body seeding: base placed this far (m) behind the target along the approach.
    double baseDistanceMin = 0.45;
    double baseDistanceMax = 0.80;
    /// Robot links whose contacts with IkRequest::grasped are ignored (fingers). Empty: the
    /// links moved by prismatic joints below the frame's parent (the fingers of a gripper).
    std::vector<robot::FrameId> fingerLinks;
};

struct IkRequest {
    Eigen::Isometry3d world_T_target = Eigen::Isometry3d::Identity();
    /// Full configuration: the start of the first attempt; joints outside the mode keep
    /// these values (base, head, fingers).
    Eigen::VectorXd seed;
    robot::FrameId frame = -1; ///< -1: the model's grasp frame
    /// The furniture the object stands on (CollidesWithReference) and the object to grasp
    /// (blacklisted against the fingers; a solution touching it with other links fails).
    std::optional<ObstacleKey> reference;
    std::optional<ObstacleKey> grasped;
    /// Obstacles that already block something (for the "new objects in contact" count).
    std::vector<ObstacleKey> alreadyBlocking;
    /// Start the restart sequence this many attempts in (the caller's seed and the first
    /// postures skipped): a second solve of the same target then finds another solution.
    int firstAttempt = 0;
};

struct IkResult {
    IkStatus status = IkStatus::NoSolution;
    Eigen::VectorXd q;           ///< the solution, or the best configuration found
    double positionError = 0;    ///< m, of q
    double orientationError = 0; ///< rad, of q
    /// Obstacles in contact (sd < 0) at q when status is a collision; sorted, unique.
    std::vector<ObstacleKey> collidingObstacles;
    bool selfCollision = false; ///< q collides with itself
    int attempts = 0;
    int iterations = 0;
    double seconds = 0;
    [[nodiscard]] bool ok() const { return status == IkStatus::Success; }
    /// One sentence for reports ("IK collides with cup-2, bowl-1").
    [[nodiscard]] std::string describe(const DistanceQuery* query = nullptr) const;
};

class IkSolver {
public:
    explicit IkSolver(robot::RobotModelPtr model, IkOptions options = {});
    ~IkSolver();
    IkSolver(IkSolver&&) noexcept;
    IkSolver& operator=(IkSolver&&) noexcept;

    [[nodiscard]] const IkOptions& options() const { return options_; }
    void setOptions(const IkOptions& options);
    /// Configuration indices the current mode moves.
    [[nodiscard]] const std::vector<int>& activeJoints() const { return active_; }

    /// Solves one request. Without `query` obstacles are ignored. Random restarts draw from
    /// `rng`. Stops at the option's time budget or when `token` is cancelled.
    [[nodiscard]] IkResult solve(const IkRequest& request, core::Rng& rng,
                                 DistanceQuery* query = nullptr,
                                 const core::CancelToken& token = {});

    /// Pose error of frame at q: (position m, orientation rad).
    [[nodiscard]] std::pair<double, double> poseError(const Eigen::VectorXd& q,
                                                      const Eigen::Isometry3d& world_T_target,
                                                      robot::FrameId frame = -1);

private:
    struct Impl;
    void configure();

    robot::RobotModelPtr model_;
    IkOptions options_;
    std::vector<int> active_;
    std::unique_ptr<Impl> impl_;
};

} // namespace ts::ik
