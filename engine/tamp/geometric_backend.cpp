// SPDX-License-Identifier: Apache-2.0
#include "tamp/geometric_backend.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include "collision/collision_world.h"
#include "collision/scene_collision.h"
#include "core/stopwatch.h"
#include "ik/grasp.h"
#include "ik/ik_solver.h"
#include "ik/robot_collision.h"
#include "motion/arm_planner.h"
#include "motion/joint_space.h"
#include "nav/grid_planner.h"
#include "nav/path_follower.h"
#include "robot/tiago.h"
#include "tamp/reach_limits.h"
#include "world/global_poses.h"
#include "world/goal.h"
#include "world/grid_map.h"
#include "world/pddl_names.h"
#include "world/support.h"

namespace ts::tamp {
namespace {

namespace tiago = robot::tiago;
using Eigen::Isometry3d;
using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;
/// Gap kept between a sampled place position and every other item (m): the fingers and the
/// wrist of a side grasp need it.
constexpr double kPlaceClearance = 0.11;
constexpr double kPlaceEdgeMargin = 0.04; ///< sampled spots stay this far inside the edges
constexpr int kPlaceCandidates = 8;       ///< free spots compared per place-position sample
constexpr double kPlaceEdgeBand = 0.08;   ///< depth of the band along the edges (m)
constexpr double kPlaceSpread = 0.25;     ///< preferred distance between placed items (m)
constexpr double kStandOff = 0.45;        ///< edge to base centre when reaching over it (m)
constexpr int kArmPlanRetries = 2;        ///< RRTConnect queries repeated after a timeout
/// Closing or opening the gripper fully: each finger travels kFingerOpen at its URDF velocity
/// limit, 0.05 m/s (tiago.md rows 39-40).
constexpr double kGripperTime = robot::tiago::kFingerOpen / 0.05;
constexpr double kArmReach = 1.05; ///< base centre to any reachable gripper target, horizontal (m)

/// The turn about the vertical that maps the entity's shape onto itself (ItemInfo::yawPeriod).
double yawPeriodOf(const world::Entity& e) {
    if (e.shapes.size() != 1) return 2 * kPi;
    const auto& s = e.shapes.front();
    const bool upright =
        std::abs((s.entity_T_shape.orientation * Vector3d::UnitZ()).z()) > 1.0 - 1e-9;
    const bool centred = s.entity_T_shape.position.head<2>().norm() < 1e-12;
    if (!centred) return 2 * kPi;
    if (std::holds_alternative<geometry::Sphere>(s.shape)) return 0.0;
    if (!upright) return 2 * kPi;
    if (std::holds_alternative<geometry::Cylinder>(s.shape) ||
        std::holds_alternative<geometry::Capsule>(s.shape))
        return 0.0;
    if (const auto* b = std::get_if<geometry::Box>(&s.shape))
        return std::abs(b->size.x() - b->size.y()) < 1e-9 ? kPi / 2 : kPi;
    return 2 * kPi;
}

} // namespace

struct GeometricBackend::Impl {
    GeometricOptions options;
    world::Scene scene;
    collision::CollisionWorld cw;
    std::unique_ptr<collision::SceneCollision> sc;
    robot::RobotModelPtr model;
    robot::KinematicsData kin;
    std::unique_ptr<ik::RobotCollision> rc;
    Eigen::VectorXd q;
    core::Rng ikRng, rrtRng;
    std::uint64_t rrtCounter = 0;
    world::PddlNames symbols; // the entities' PDDL names, fixed at creation
    std::optional<world::EntityId> held;
    Isometry3d gripper_T_held = Isometry3d::Identity();
    robot::FrameId grasp = -1;
    std::vector<world::EntityId> blacklist;  // ignored by the arm planner (grasped item)
    std::optional<world::GridMap> furniture; // furniture only (never moves), built on demand

    const world::GridMap& furnitureMap() {
        if (!furniture) {
            world::GridMapOptions go;
            go.ignoreItems = true;
            go.include = {Eigen::Vector2d(q[tiago::kBaseX], q[tiago::kBaseY])};
            furniture = world::buildGridMap(scene, go);
        }
        return *furniture;
    }

    struct Reach {
        double edgeGap = std::numeric_limits<double>::infinity(); ///< spot to the edge (m)
        Vector3d stand = Vector3d::Zero(); ///< where the base would stand, world
    };
    /// The nearest edge of `surf` (of `owner`) with free floor in front of it, for a spot
    /// given in the surface frame; nullopt when no edge is open.
    std::optional<Reach> nearestOpenEdge(world::EntityId owner, const world::SupportSurface& surf,
                                         double lx, double ly) {
        auto world_T_surface = scene.surfacePose(owner, surf.name);
        if (!world_T_surface) return std::nullopt;
        const world::GridMap& floor = furnitureMap();
        const double hx = 0.5 * surf.sizeX, hy = 0.5 * surf.sizeY;
        const std::array<std::array<double, 3>, 4> edges = {
            {{hx - lx, 1, 0}, {hx + lx, -1, 0}, {hy - ly, 0, 1}, {hy + ly, 0, -1}}};
        std::optional<Reach> best;
        const world::Entity* e = scene.find(owner);
        for (const auto& [gap, ex, ey] : edges) {
            const double ox = ex != 0 ? ex * (hx + kStandOff) : lx;
            const double oy = ey != 0 ? ey * (hy + kStandOff) : ly;
            Vector3d w = world_T_surface->isometry() * Vector3d(ox, oy, 0.0);
            if (!world::isFree(floor.dilated, w.x(), w.y())) continue;
            // A shelf's sides and back: the hand cannot come in over them.
            if (e && edgeWalled(scene, *e, surf, ex, ey, lx, ly)) continue;
            if (!best || gap < best->edgeGap) best = Reach{gap, w};
        }
        return best;
    }

    Impl(const world::WorldDocument& doc, robot::RobotModelPtr m, std::uint64_t seed,
         const GeometricOptions& opt)
        : options(opt), scene(doc.scene), model(std::move(m)), kin(*model),
          ikRng(core::Rng(seed).fork("tamp.ik")), rrtRng(core::Rng(seed).fork("tamp.rrt")) {}

    // --- names -------------------------------------------------------------------------
    [[nodiscard]] std::string nameOf(world::EntityId id) const {
        return id == world::kRobotArg ? std::string() : symbols.of(id);
    }
    [[nodiscard]] std::optional<world::EntityId> entity(const std::string& pddl) const {
        auto id = symbols.entity(pddl);
        if (!id || *id == world::kRobotArg) return std::nullopt;
        return id;
    }
    std::string obstacleName(ik::ObstacleKey key) const {
        return nameOf(world::EntityId(static_cast<std::uint32_t>(key)));
    }

    // --- robot in the collision world (ik::RobotCollision) --------------------------------
    void placeRobot(const Eigen::VectorXd& config) { rc->setConfiguration(config); }

    /// Robot (and held item) in collision with the scene at `config`, ignoring `ignored`, or
    /// with itself.
    bool robotCollides(const Eigen::VectorXd& config, const std::vector<world::EntityId>& ignored) {
        rc->setConfiguration(config);
        std::vector<collision::ObjectId> ignore;
        for (auto e : ignored)
            for (auto o : sc->objectsOf(e))
                ignore.push_back(o);
        return rc->sceneCollision(ignore) || rc->selfCollision();
    }

    // --- trajectories --------------------------------------------------------------------
    void appendArm(JointTrajectory& out, const motion::JointTrajectory& t, double t0) const {
        if (out.jointNames.empty())
            for (const char* n : tiago::kArmTorsoJoints)
                out.jointNames.emplace_back(n);
        for (const auto& s : t.sampleAtRate(options.trajectoryRate)) {
            // A motion starts where the previous one stopped: keep the times strictly
            // increasing (ROS trajectories need it) by not repeating the shared knot.
            if (!out.times.empty() && t0 + s.time <= out.times.back() + 1e-9) continue;
            out.times.push_back(t0 + s.time);
            out.points.push_back(s.position);
        }
    }
    void appendStill(JointTrajectory& out, const Eigen::VectorXd& config, double t) const {
        if (out.jointNames.empty())
            for (const char* n : tiago::kArmTorsoJoints)
                out.jointNames.emplace_back(n);
        if (!out.times.empty() && t <= out.times.back() + 1e-9) return;
        std::vector<double> p(tiago::kArmTorsoIndices.size());
        for (std::size_t i = 0; i < p.size(); ++i)
            p[i] = config[tiago::kArmTorsoIndices[i]];
        out.times.push_back(t);
        out.points.push_back(std::move(p));
    }
    static void gripperKnot(JointTrajectory& g, double t, double opening) {
        if (g.jointNames.empty())
            g.jointNames = {"gripper_right_finger_joint", "gripper_left_finger_joint"};
        if (!g.times.empty() && t <= g.times.back() + 1e-9) { // the same moment: the latest wins
            g.points.back() = {opening, opening};
            return;
        }
        g.times.push_back(t);
        g.points.push_back({opening, opening});
    }

    static std::vector<double> armOf(const Eigen::VectorXd& config) {
        std::vector<double> v;
        for (int i : tiago::kArmTorsoIndices)
            v.push_back(config[i]);
        return v;
    }

    /// RRTConnect from the current arm configuration to any of `goals` (full configs at the
    /// current base). On success q takes the reached goal.
    std::optional<std::string> planArm(const std::vector<Eigen::VectorXd>& goals,
                                       const std::vector<world::EntityId>& ignored,
                                       const core::Deadline& stop, ActionOutcome& out,
                                       double& clock) {
        core::Stopwatch sw;
        Eigen::VectorXd base = q;
        motion::FunctionValidity validity([&](std::span<const double> a) {
            Eigen::VectorXd c = base;
            for (std::size_t i = 0; i < a.size(); ++i)
                c[tiago::kArmTorsoIndices[i]] = a[i];
            return !robotCollides(c, ignored);
        });
        motion::ArmPlanner planner(motion::tiagoArmTorsoSpace(), validity, 0.03);
        motion::ArmPlanRequest r;
        r.start = armOf(q);
        for (const auto& g : goals)
            r.goals.push_back(armOf(g));
        r.timeLimit = options.armPlanTime;
        if (stop.expired()) r.timeLimit = 0.05;
        r.seed = rrtRng.next() + rrtCounter++;
        r.cancel = stop.token();
        r.smoothingTimeLimit = 0.2;
        motion::ArmPlan plan = planner.plan(r);
        // A narrow passage (reaching between close items) can take RRTConnect longer than
        // one query: retry with a fresh seed and twice the time before the thesis's
        // "no RRT solution: unsolvable".
        for (int retry = 0; retry < kArmPlanRetries &&
                            plan.status == motion::ArmPlanStatus::Timeout && !stop.stop();
             ++retry) {
            r.timeLimit *= 2;
            r.seed = rrtRng.next() + rrtCounter++;
            plan = planner.plan(r);
        }
        out.times.armPlanning += sw.seconds();
        placeRobot(q);
        if (!plan.solved()) {
            std::string why = std::string(motion::toString(plan.status)) +
                              (plan.message.empty() ? "" : ": " + plan.message);
            if (plan.collision)
                why += " (" + plan.collision->first + " / " + plan.collision->second + ")";
            return why;
        }
        appendArm(out.trajectory.arm, plan.trajectory, clock);
        clock += plan.trajectory.duration();
        Eigen::VectorXd reached = goals[std::min(plan.goalIndex, goals.size() - 1)];
        for (int i : tiago::kArmTorsoIndices)
            q[i] = reached[i];
        placeRobot(q);
        return std::nullopt;
    }

    /// Drives the base on the grid to `target` (q's base entries change).
    std::optional<ActionFailure> driveBase(const BasePose& target, const core::Deadline& stop,
                                           ActionOutcome& out, double& clock) {
        core::Stopwatch sw;
        world::GridMapOptions go;
        go.include = {Eigen::Vector2d(q[tiago::kBaseX], q[tiago::kBaseY]),
                      Eigen::Vector2d(target.x, target.y)};
        if (held) go.ignore = {*held};
        world::GridMap map = world::buildGridMap(scene, go);
        nav::GridPathRequest r;
        r.start = {q[tiago::kBaseX], q[tiago::kBaseY], q[tiago::kBaseYaw]};
        r.goal = {target.x, target.y, target.theta};
        r.timeLimit = options.basePlanTime;
        r.cancel = stop.token();
        nav::GridPath path = nav::planGridPath(map.dilated, r);
        std::optional<nav::Pose2> creep;
        if (path.status == nav::NavStatus::GoalOccupied) {
            // The whole-body IK may put the base closer to furniture than the dilated grid
            // allows (it checks the real base shape): drive to the nearest free cell, then
            // creep straight to the pose (thesis 6.4.1 moves the robot to the adjacent free
            // cell in the symmetric case of an occupied start).
            geometry::Cell goalCell = map.dilated.cellAt(target.x, target.y);
            if (auto c = nav::nearestFreeCell(map.dilated, goalCell, 12)) {
                nav::GridPathRequest r2 = r;
                r2.goal = {map.dilated.centreX(*c), map.dilated.centreY(*c), target.theta};
                path = nav::planGridPath(map.dilated, r2);
                creep = nav::Pose2{target.x, target.y, target.theta};
            }
        }
        out.times.basePlanning += sw.seconds();
        if (!path.solved())
            return ActionFailure{FailureKind::NoBasePath,
                                 std::string(nav::toString(path.status)) +
                                     (path.message.empty() ? "" : ": " + path.message),
                                 {}};
        std::vector<nav::PathPoint> pts;
        pts.push_back({r.start, nav::Drive::Forward});
        for (const auto& w : path.waypoints)
            pts.push_back(w);
        if (creep) pts.push_back({*creep, nav::Drive::Forward});
        nav::BaseTrajectory traj = nav::followPath(pts);
        for (const auto& s : traj.sampleAtRate(std::max(1.0, options.trajectoryRate / 2))) {
            out.trajectory.base.times.push_back(clock + s.time);
            out.trajectory.base.poses.push_back({s.pose.x, s.pose.y, s.pose.theta});
        }
        clock += traj.duration();
        tiago::setBase(q, target.x, target.y, target.theta);
        placeRobot(q);
        return std::nullopt;
    }

    // --- grasps and IK -------------------------------------------------------------------
    [[nodiscard]] ik::GraspOptions graspOptions() const {
        ik::GraspOptions go;
        go.allowTop = options.topGrasp;
        go.allowSide = options.sideGrasp;
        return go;
    }

    /// Grasp candidates for an entity (its first shape), those facing the robot first.
    std::vector<Isometry3d> graspCandidates(world::EntityId item) {
        const world::Entity* e = scene.find(item);
        if (!e || e->shapes.empty()) return {};
        geometry::Pose world_T_shape = scene.globalPose(item) * e->shapes.front().entity_T_shape;
        auto cands = ik::graspCandidates(e->shapes.front().shape, world_T_shape, graspOptions());
        // Approaching from the nearest open edge of the support first: the reach over the
        // furniture is shortest there (and the whole-body IK puts the base behind the
        // approach); otherwise from where the robot stands.
        Vector3d viewpoint(q[tiago::kBaseX], q[tiago::kBaseY], 0.0);
        if (auto under = world::surfaceUnder(scene, item, {0.02, -1.0})) {
            const world::Entity* owner = scene.find(under->owner);
            const world::SupportSurface* surf = owner ? owner->surface(under->surface) : nullptr;
            auto world_T_surface = scene.surfacePose(under->owner, under->surface);
            if (surf && world_T_surface) {
                Vector3d l = world_T_surface->isometry().inverse() * world_T_shape.position;
                if (auto open = nearestOpenEdge(under->owner, *surf, l.x(), l.y()))
                    viewpoint = open->stand;
            }
        }
        ik::sortByApproach(cands, viewpoint);
        std::vector<Isometry3d> out;
        for (const auto& c : cands)
            out.push_back(c.world_T_grasp);
        if (int(out.size()) > options.maxGraspCandidates)
            out.resize(std::size_t(options.maxGraspCandidates));
        return out;
    }

    /// Whether a target can be reached without moving the base (a generous bound on the
    /// TIAGo's arm reach from the base centre); arm-only IK is not tried beyond it.
    bool withinArmReach(const Isometry3d& target) const {
        const double d = std::hypot(target.translation().x() - q[tiago::kBaseX],
                                    target.translation().y() - q[tiago::kBaseY]);
        return d < kArmReach;
    }

    struct IkOutcome {
        bool ok = false;
        Eigen::VectorXd q;
        std::size_t candidate = 0;
        bool wholeBody = false;
        ActionFailure failure;
    };

    /// Seconds the robot needs from q to `goal` at its limits: the base's drive and turn,
    /// then the slowest arm or torso joint (a lower bound on the motion, used to rank IK
    /// solutions).
    double motionCost(const Eigen::VectorXd& goal) const {
        static const motion::JointSpace arm = motion::tiagoArmTorsoSpace();
        static const nav::BaseLimits base;
        const double d = std::hypot(goal[tiago::kBaseX] - q[tiago::kBaseX],
                                    goal[tiago::kBaseY] - q[tiago::kBaseY]);
        const double yaw =
            std::abs(std::remainder(goal[tiago::kBaseYaw] - q[tiago::kBaseYaw], 2 * kPi));
        double t = d > 1e-6 ? d / base.maxForward + yaw / base.maxYawRate : 0.0;
        double slowest = 0;
        for (std::size_t k = 0; k < arm.dimension(); ++k) {
            const int i = tiago::kArmTorsoIndices[k];
            slowest = std::max(slowest, std::abs(goal[i] - q[i]) / arm.maxVelocity[k]);
        }
        return t + slowest;
    }

    /// Arm first, then whole body, over the targets; the best failure when none works.
    IkOutcome solveIk(const std::vector<Isometry3d>& targets, std::optional<world::EntityId> ref,
                      std::optional<world::EntityId> grasped, const core::Deadline& stop,
                      ActionOutcome& out) {
        core::Stopwatch sw;
        IkOutcome best;
        best.failure = {FailureKind::NoIk, "no grasp candidate is reachable", {}};
        std::size_t fewest = std::numeric_limits<std::size_t>::max();
        bool sawReference = false;
        bool carryBlocked = false; // a whole-body solution no carrying configuration reaches
        for (ik::IkMode mode : {ik::IkMode::ArmTorso, ik::IkMode::WholeBody}) {
            ik::IkOptions io;
            io.mode = mode;
            // Bounded by attempts, not time, so a seed gives the same answer on a loaded
            // machine; the time budget is only a safety cap.
            io.timeBudget = options.ikTimeBudget;
            io.maxAttempts =
                mode == ik::IkMode::WholeBody ? options.ikAttempts * 2 : options.ikAttempts;
            io.positionTolerance = 2e-3;
            io.orientationTolerance = 2e-2;
            ik::IkSolver solver(model, io);
            for (std::size_t i = 0; i < targets.size(); ++i) {
                if (mode == ik::IkMode::ArmTorso && !withinArmReach(targets[i])) continue;
                if (stop.stop()) {
                    best.failure = {FailureKind::Cancelled, "stopped", {}};
                    out.times.ik += sw.seconds();
                    return best;
                }
                ik::IkRequest r;
                r.world_T_target = targets[i];
                r.seed = q;
                if (ref) r.reference = world::toIndex(*ref);
                if (grasped) r.grasped = world::toIndex(*grasped);
                ik::IkResult res = solver.solve(r, ikRng, rc.get(), stop.token());
                placeRobot(q);
                if (res.ok() && mode == ik::IkMode::WholeBody && !carryFreeAt(res.q, grasped)) {
                    // The base would stand too close to the furniture to arrive with the arm
                    // in any carrying configuration (reach() could not drive there): try the
                    // next candidate instead of failing the action on this one.
                    placeRobot(q);
                    carryBlocked = true;
                    continue;
                }
                if (res.ok()) {
                    // More solutions for the same target, and the one the robot reaches
                    // soonest wins: the first one found is often a wide reconfiguration.
                    Eigen::VectorXd bestQ = res.q;
                    double bestCost = motionCost(res.q);
                    for (int extra = 0; extra < options.ikAlternatives && !stop.stop(); ++extra) {
                        ik::IkRequest ra = r;
                        ra.firstAttempt = res.attempts + extra * 4;
                        ik::IkResult alt = solver.solve(ra, ikRng, rc.get(), stop.token());
                        placeRobot(q);
                        if (!alt.ok()) continue;
                        if (mode == ik::IkMode::WholeBody && !carryFreeAt(alt.q, grasped)) continue;
                        if (const double c = motionCost(alt.q); c < bestCost) {
                            bestCost = c;
                            bestQ = alt.q;
                        }
                    }
                    out.times.ik += sw.seconds();
                    return {true, bestQ, i, mode == ik::IkMode::WholeBody, {}};
                }
                // A solution that touches the reference and items: the items are what
                // inference can act on (move them), so report them.
                bool itemsToo = false;
                if (res.status == ik::IkStatus::CollidesWithReference)
                    for (auto k : res.collidingObstacles)
                        itemsToo = itemsToo || !ref || k != world::toIndex(*ref);
                if (res.status == ik::IkStatus::CollidesWithObjects || itemsToo) {
                    std::vector<std::string> names;
                    for (auto k : res.collidingObstacles) {
                        if (ref && k == world::toIndex(*ref)) continue;
                        std::string n = obstacleName(k);
                        if (!n.empty() && std::find(names.begin(), names.end(), n) == names.end())
                            names.push_back(n);
                    }
                    if (!names.empty() && names.size() < fewest) {
                        fewest = names.size();
                        best.failure = {FailureKind::IkCollidesWithItems, res.describe(rc.get()),
                                        names};
                    }
                } else if (res.status == ik::IkStatus::CollidesWithReference) {
                    sawReference = true;
                }
            }
        }
        if (fewest == std::numeric_limits<std::size_t>::max() && sawReference)
            best.failure = {FailureKind::IkCollidesWithReference,
                            "every IK solution collides with the reference",
                            {}};
        else if (fewest == std::numeric_limits<std::size_t>::max() && carryBlocked)
            best.failure = {FailureKind::IkCollidesWithReference,
                            "no carrying configuration is free at the base poses the "
                            "whole-body IK chose",
                            {}};
        out.times.ik += sw.seconds();
        return best;
    }

    /// The carrying configurations (thesis 6.1.1's "up_pos") at the current base. With
    /// keepTorso, each keeps the torso where it is: the arm posture is what carrying needs,
    /// and the torso is by far the slowest joint (0.07 m/s, 5 s over its range), so going
    /// back to the named height after every pick and place would dominate the execution time.
    std::vector<Eigen::VectorXd> carryConfigs(bool keepTorso = false) const {
        std::vector<Eigen::VectorXd> out;
        for (auto name : tiago::kCarryConfigurations) {
            auto c = model->namedConfiguration(name);
            if (!c) continue;
            Eigen::VectorXd full = q;
            for (int i : tiago::kArmTorsoIndices)
                if (!(keepTorso && i == tiago::kTorso)) full[i] = (*c)[i];
            out.push_back(full);
        }
        return out;
    }

    /// Moves the torso towards `height` while the base follows the samples `out` received
    /// since index `firstSample` (the drive that just ended at `clock`), at the torso's
    /// velocity limit and only where every sampled pose of the drive is collision-free with
    /// the torso where it is then. Tried in turn: the whole way at the end of the drive
    /// (the robot has left the furniture it stood at, where a held item may be just above
    /// the board), at its start, then half the way at the end. The arm joints stay in their
    /// carrying posture; the arm planner continues from the torso reached.
    void torsoDuringDrive(double height, std::size_t firstSample,
                          const std::vector<world::EntityId>& ignored, ActionOutcome& out,
                          double clock) {
        const auto& base = out.trajectory.base;
        if (firstSample >= base.times.size()) return;
        const double t0 = base.times[firstSample];
        const double from = q[tiago::kTorso];
        const double speed = motion::tiagoArmTorsoSpace().maxVelocity[0];
        const double dz = height - from;
        const double sign = dz > 0 ? 1.0 : -1.0;
        const double full = std::min(std::abs(dz) / speed, clock - t0);
        struct Schedule {
            double start, duration;
        };
        // Latest first, then shorter: near furniture a lower carrying posture may put the
        // held item into the board, so on arrival the torso may only get part of the way.
        std::vector<Schedule> schedules;
        for (double part : {1.0, 0.75, 0.5, 0.25}) {
            schedules.push_back({clock - part * full, part * full});
            if (part == 1.0) schedules.push_back({t0, full});
        }
        for (const Schedule& plan : schedules) {
            if (plan.duration < 0.05) continue;
            auto torsoAt = [&](double t) {
                return from + sign * speed * std::clamp(t - plan.start, 0.0, plan.duration);
            };
            Eigen::VectorXd c = q;
            bool free = true;
            for (std::size_t k = firstSample; k < base.times.size() && free; ++k) {
                if (base.times[k] <= plan.start) continue; // still at the old height
                const BasePose& p = base.poses[k];
                tiago::setBase(c, p.x, p.y, p.theta);
                c[tiago::kTorso] = torsoAt(base.times[k]);
                free = !robotCollides(c, ignored);
            }
            placeRobot(q);
            if (!free) continue;
            appendStill(out.trajectory.arm, q, plan.start);
            q[tiago::kTorso] = torsoAt(clock);
            appendStill(out.trajectory.arm, q, plan.start + plan.duration);
            placeRobot(q);
            return;
        }
    }

    /// Whether the robot can arrive at the base pose of `goal` with its current arm
    /// configuration or one of the carrying ones (the check reach() makes before driving).
    bool carryFreeAt(const Eigen::VectorXd& goal, std::optional<world::EntityId> grasped) {
        std::vector<world::EntityId> ignored;
        if (grasped) ignored.push_back(*grasped);
        auto atGoal = [&](Eigen::VectorXd c) {
            tiago::setBase(c, goal[tiago::kBaseX], goal[tiago::kBaseY], goal[tiago::kBaseYaw]);
            return c;
        };
        bool free = !robotCollides(atGoal(q), ignored);
        for (bool keepTorso : {true, false})
            for (const auto& c : carryConfigs(keepTorso))
                free = free || !robotCollides(atGoal(c), ignored);
        placeRobot(q);
        return free;
    }

    /// Moves the base when the IK solution needs it, then plans the arm to `goal`.
    std::optional<ActionFailure> reach(const IkOutcome& ik,
                                       const std::vector<world::EntityId>& ignored,
                                       const core::Deadline& stop, ActionOutcome& out,
                                       double& clock) {
        Eigen::VectorXd goal = ik.q;
        if (ik.wholeBody) {
            // Drive in a carrying configuration that is still free at the new base (the arm
            // must not hit the furniture when the base arrives), then the arm from there.
            BasePose target{goal[tiago::kBaseX], goal[tiago::kBaseY], goal[tiago::kBaseYaw]};
            auto atTarget = [&](Eigen::VectorXd c) {
                tiago::setBase(c, target.x, target.y, target.theta);
                return c;
            };
            if (robotCollides(atTarget(q), ignored)) {
                bool switched = false;
                // The torso where it is first (it is slow), then the named heights.
                std::vector<Eigen::VectorXd> carry = carryConfigs(true);
                for (auto& c : carryConfigs())
                    carry.push_back(std::move(c));
                for (const auto& c : carry) {
                    if (robotCollides(atTarget(c), ignored)) continue;
                    if (planArm({c}, ignored, stop, out, clock)) continue;
                    switched = true;
                    break;
                }
                if (!switched)
                    return ActionFailure{FailureKind::IkCollidesWithReference,
                                         "no carrying configuration is free at the base pose "
                                         "the whole-body IK chose",
                                         {}};
            }
            const std::size_t firstSample = out.trajectory.base.times.size();
            if (auto f = driveBase(target, stop, out, clock)) return f;
            torsoDuringDrive(goal[tiago::kTorso], firstSample, ignored, out, clock);
        }
        if (auto why = planArm({goal}, ignored, stop, out, clock))
            return ActionFailure{FailureKind::NoArmPath, "arm path to the target: " + *why, {}};
        q = goal;
        placeRobot(q);
        return std::nullopt;
    }

    std::optional<ActionFailure> retreat(const std::vector<world::EntityId>& ignored,
                                         const core::Deadline& stop, ActionOutcome& out,
                                         double& clock) {
        // The torso stays where it is when a carrying posture is free there; otherwise the
        // named configurations, torso included.
        std::vector<Eigen::VectorXd> keep;
        for (const auto& c : carryConfigs(true))
            if (!robotCollides(c, ignored)) keep.push_back(c);
        placeRobot(q);
        if (!keep.empty() && !planArm(keep, ignored, stop, out, clock)) return std::nullopt;
        auto why = planArm(carryConfigs(), ignored, stop, out, clock);
        if (why)
            return ActionFailure{FailureKind::NoArmPath,
                                 "no carrying configuration is reachable: " + *why,
                                 {},
                                 true};
        return std::nullopt;
    }
};

GeometricBackend::GeometricBackend(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GeometricBackend::~GeometricBackend() = default;

core::Result<std::unique_ptr<GeometricBackend>>
GeometricBackend::create(const world::WorldDocument& document, robot::RobotModelPtr model,
                         std::uint64_t seed, const GeometricOptions& options) {
    if (!model) return core::fail(core::internalError("no robot model"));
    if (model->nq() != tiago::kNq)
        return core::fail(core::badInput("the geometric executors need the TIAGo model"));
    auto impl = std::make_unique<Impl>(document, model, seed, options);
    impl->grasp = model->graspFrame();
    if (impl->grasp < 0) {
        auto f = model->frame(tiago::kGraspFrame);
        if (!f) return core::fail(f.error());
        impl->grasp = *f;
    }
    impl->symbols = world::PddlNames(document.scene);
    impl->sc = std::make_unique<collision::SceneCollision>(impl->scene, impl->cw);
    // Self-collision on, with the model's checked link pairs (robot module).
    ik::RobotCollisionOptions rco;
    rco.selfCollision = true;
    impl->rc = std::make_unique<ik::RobotCollision>(model, impl->cw, rco);
    Eigen::VectorXd q = model->neutral();
    std::string armPose = document.robot.armPose.empty()
                              ? std::string(tiago::kCarryConfigurations[0])
                              : document.robot.armPose;
    if (auto c = model->namedConfiguration(armPose)) q = *c;
    tiago::setBase(q, document.robot.x, document.robot.y, document.robot.yaw);
    impl->q = q;
    impl->placeRobot(q);
    impl->options.topGrasp = impl->options.topGrasp && document.planner.topGraspAllowed;
    impl->options.sideGrasp = impl->options.sideGrasp && document.planner.sideGraspAllowed;
    return std::unique_ptr<GeometricBackend>(new GeometricBackend(std::move(impl)));
}

const world::Scene& GeometricBackend::scene() const {
    return impl_->scene;
}

WorldSnapshot GeometricBackend::snapshot() const {
    const Impl& m = *impl_;
    WorldSnapshot w;
    w.arm = "robot";
    w.base = {m.q[tiago::kBaseX], m.q[tiago::kBaseY], m.q[tiago::kBaseYaw]};
    const world::GlobalPoses poses(m.scene); // one pass: deep support chains stay linear
    m.scene.forEach([&](const world::Entity& e) {
        if (e.kind == world::EntityKind::Frame) return;
        ItemInfo it;
        it.name = m.nameOf(e.id);
        if (e.parent != world::kWorld) {
            const world::Entity* p = m.scene.find(e.parent);
            if (p && p->kind != world::EntityKind::Frame) it.reference = m.nameOf(e.parent);
        }
        it.graspable = e.graspable && e.kind == world::EntityKind::Item;
        it.support = !e.surfaces.empty() && e.kind != world::EntityKind::Item;
        it.surface = !e.surfaces.empty();
        const geometry::Pose& pose = poses(e.id);
        it.position = {pose.position.x(), pose.position.y(), pose.position.z()};
        it.yaw = pose.yaw();
        Vector3d size = poses.worldAabb(e.id).size();
        it.size = {size.x(), size.y(), size.z()};
        it.yawPeriod = yawPeriodOf(e);
        w.items.push_back(std::move(it));
    });
    return w;
}

ActionOutcome GeometricBackend::pick(const PickRequest& r, const core::Deadline& stop) {
    Impl& m = *impl_;
    ActionOutcome out;
    auto item = m.entity(r.item);
    auto ref = m.entity(r.reference);
    if (!item || !ref) {
        out.failure = {FailureKind::InvalidRequest, "unknown item or reference", {}};
        return out;
    }
    if (m.held) {
        out.failure = {FailureKind::InvalidRequest, "the gripper is not empty", {}};
        return out;
    }
    double clock = r.startTime;
    out.trajectory.startTime = clock;
    Eigen::VectorXd q0 = m.q;
    auto targets = m.graspCandidates(*item);
    if (targets.empty()) {
        out.failure = {FailureKind::NoIk, r.item + " is too wide for the gripper", {}};
        return out;
    }
    auto ik = m.solveIk(targets, ref, item, stop, out);
    if (!ik.ok) {
        out.failure = ik.failure;
        if (out.failure.kind == FailureKind::NoIk ||
            out.failure.kind == FailureKind::IkCollidesWithReference)
            if (auto v = reachLimit(m.scene, *item, m.graspOptions(), ReachGrade::Practical))
                out.failure.limit = std::string(toString(v->limit)) + ": " + v->message;
        return out;
    }
    Impl::gripperKnot(out.trajectory.gripper, clock, tiago::kFingerOpen);
    if (auto f = m.reach(ik, {*item}, stop, out, clock)) {
        m.q = q0;
        m.placeRobot(m.q);
        out.failure = *f;
        return out;
    }
    // Close the gripper, attach the item (blacklisted against the robot from now on). The
    // fingers stay open until the arm is there, then close at their velocity limit.
    Impl::gripperKnot(out.trajectory.gripper, clock, tiago::kFingerOpen);
    clock += kGripperTime;
    Impl::gripperKnot(out.trajectory.gripper, clock, 0.0);
    robot::forwardKinematics(*m.model, m.kin, m.q);
    Isometry3d world_T_gripper = m.kin.world_T_frame[std::size_t(m.grasp)];
    m.gripper_T_held = world_T_gripper.inverse() * m.scene.globalPose(*item).isometry();
    {
        const world::Entity* ie = m.scene.find(*item);
        m.rc->attach(ie->shapes.front().shape, m.grasp,
                     m.gripper_T_held * ie->shapes.front().entity_T_shape.isometry(),
                     world::toIndex(*item), r.item);
        for (auto o : m.sc->objectsOf(*item))
            m.cw.setEnabled(o, false);
    }
    (void)m.scene.reparent(*item, world::kWorld);
    m.held = item;
    out.trajectory.attachments.push_back({clock, r.item, r.arm, {}, 0.0});
    if (auto f = m.retreat({*ref}, stop, out, clock)) {
        out.failure = *f;
        out.ok = false;
        // The item stays in the gripper geometrically; the loop ends on NoArmPath.
        return out;
    }
    out.ok = true;
    out.finalBase = {m.q[tiago::kBaseX], m.q[tiago::kBaseY], m.q[tiago::kBaseYaw]};
    out.trajectory.endTime = clock;
    return out;
}

ActionOutcome GeometricBackend::place(const PlaceRequest& r, const core::Deadline& stop) {
    Impl& m = *impl_;
    ActionOutcome out;
    auto item = m.entity(r.item);
    auto ref = m.entity(r.reference);
    if (!item || !ref || !m.held || *m.held != *item) {
        out.failure = {FailureKind::InvalidRequest, r.item + " is not in the gripper", {}};
        return out;
    }
    double clock = r.startTime;
    out.trajectory.startTime = clock;
    // The yaw that brings the gripper in from the nearest open edge of the surface (the
    // whole-body IK seeds the base behind the target along the approach), then its quarter
    // turns (boxes and cylinders look the same). The sampled spot kept a clearance that
    // holds for any yaw of the item.
    double yaw0 = r.yaw;
    Vec3 spot = r.position;
    // Quarter turns of yaw0 tried, in order. A pinned placement keeps its yaw up to the
    // item's symmetry (one that looks the same turned any way keeps the approach's yaw).
    std::vector<int> turns = {0, 1, 3, 2};
    bool exactYaw = false;
    if (r.pinned) {
        const world::Entity* ie = m.scene.find(*item);
        const double period = ie ? yawPeriodOf(*ie) : 2 * kPi;
        if (period > 0) {
            exactYaw = true;
            std::erase_if(
                turns, [&](int k) { return std::abs(std::remainder(k * kPi / 2, period)) > 1e-9; });
        }
    }
    {
        Isometry3d held_T_gripper = m.gripper_T_held.inverse();
        Vector3d a0 = held_T_gripper.linear().col(0);
        const world::Entity* se = m.scene.find(*ref);
        std::optional<Impl::Reach> best;
        if (se) {
            // The surface the position lies on: the highest one below it (shelf boards).
            const world::SupportSurface* on = nullptr;
            Vector3d onLocal = Vector3d::Zero();
            for (const auto& surf : se->surfaces) {
                auto world_T_surface = m.scene.surfacePose(*ref, surf.name);
                if (!world_T_surface) continue;
                Vector3d l = world_T_surface->isometry().inverse() *
                             Vector3d(r.position.x, r.position.y, r.position.z);
                if (l.z() < -0.01 || l.z() > 0.6 || std::abs(l.x()) > 0.5 * surf.sizeX + 0.01 ||
                    std::abs(l.y()) > 0.5 * surf.sizeY + 0.01)
                    continue;
                if (on && l.z() >= onLocal.z()) continue;
                on = &surf;
                onLocal = l;
            }
            if (on) {
                best = m.nearestOpenEdge(*ref, *on, onLocal.x(), onLocal.y());
                // The position may have been sampled for an item of another height: rest
                // this one's footprint on the surface.
                auto world_T_surface = m.scene.surfacePose(*ref, on->name);
                if (const world::Entity* ie = m.scene.find(*item); ie && world_T_surface) {
                    Vector3d w =
                        world_T_surface->isometry() *
                        Vector3d(onLocal.x(), onLocal.y(), world::footprintOf(*ie).originHeight);
                    spot.z = w.z();
                }
            }
        }
        if (best && std::hypot(a0.x(), a0.y()) > 0.3 && !exactYaw) {
            const double want =
                std::atan2(r.position.y - best->stand.y(), r.position.x - best->stand.x());
            yaw0 = want - std::atan2(a0.y(), a0.x());
        }
    }
    std::vector<Isometry3d> targets;
    for (int k : turns) {
        Isometry3d world_T_item = Isometry3d::Identity();
        world_T_item.linear() =
            Eigen::AngleAxisd(yaw0 + k * kPi / 2, Vector3d::UnitZ()).toRotationMatrix();
        world_T_item.translation() = Vector3d(spot.x, spot.y, spot.z + 0.005);
        targets.push_back(world_T_item * m.gripper_T_held.inverse());
    }
    Eigen::VectorXd q0 = m.q;
    auto ik = m.solveIk(targets, ref, std::nullopt, stop, out);
    if (!ik.ok) {
        out.failure = ik.failure;
        return out;
    }
    if (auto f = m.reach(ik, {}, stop, out, clock)) {
        m.q = q0;
        m.placeRobot(m.q);
        out.failure = *f;
        return out;
    }
    // Release onto the surface: the item's frame rests at the sampled position. The fingers
    // open at their velocity limit once the arm is there.
    Impl::gripperKnot(out.trajectory.gripper, clock, 0.0);
    clock += kGripperTime;
    Impl::gripperKnot(out.trajectory.gripper, clock, tiago::kFingerOpen);
    double yaw = yaw0 + double(turns[std::min(ik.candidate, turns.size() - 1)]) * kPi / 2;
    geometry::Pose rest = geometry::Pose::fromXyzYaw(spot.x, spot.y, spot.z, yaw);
    m.held.reset();
    m.rc->detach();
    for (auto o : m.sc->objectsOf(*item))
        m.cw.setEnabled(o, true);
    (void)m.scene.setGlobalPose(*item, rest);
    auto under = world::surfaceUnder(m.scene, *item, {0.02, -1.0});
    if (under && under->owner == *ref)
        (void)m.scene.reparent(*item, under->owner, under->surface);
    else
        (void)m.scene.reparent(*item, *ref);
    m.sc->sync(m.scene);
    out.trajectory.attachments.push_back({clock, r.item, r.reference, spot, yaw});
    out.itemPosition = spot;
    out.itemYaw = yaw;
    if (auto f = m.retreat({*item}, stop, out, clock)) {
        out.failure = *f;
        return out;
    }
    out.ok = true;
    out.finalBase = {m.q[tiago::kBaseX], m.q[tiago::kBaseY], m.q[tiago::kBaseYaw]};
    out.trajectory.endTime = clock;
    return out;
}

ActionOutcome GeometricBackend::moveBase(const MoveBaseRequest& r, const core::Deadline& stop) {
    Impl& m = *impl_;
    ActionOutcome out;
    double clock = r.startTime;
    out.trajectory.startTime = clock;
    if (auto f = m.driveBase(r.target, stop, out, clock)) {
        out.failure = *f;
        return out;
    }
    out.ok = true;
    out.finalBase = r.target;
    out.trajectory.endTime = clock;
    return out;
}

ActionOutcome GeometricBackend::moveArm(const MoveArmRequest& r, const core::Deadline& stop) {
    Impl& m = *impl_;
    ActionOutcome out;
    double clock = r.startTime;
    out.trajectory.startTime = clock;
    std::vector<world::EntityId> none;
    if (auto f = m.retreat(none, stop, out, clock)) {
        out.failure = *f;
        return out;
    }
    out.ok = true;
    out.finalBase = {m.q[tiago::kBaseX], m.q[tiago::kBaseY], m.q[tiago::kBaseYaw]};
    out.trajectory.endTime = clock;
    return out;
}

std::optional<BasePose> GeometricBackend::sampleBasePose(const std::string& furniture,
                                                         core::Rng& rng) {
    Impl& m = *impl_;
    auto id = m.entity(furniture);
    if (!id) return std::nullopt;
    geometry::Aabb box = m.scene.worldAabb(*id);
    Vector3d c = box.centre();
    Vector3d half = 0.5 * box.size();
    world::GridMapOptions go;
    if (m.held) go.ignore = {*m.held};
    go.include = {Eigen::Vector2d(m.q[tiago::kBaseX], m.q[tiago::kBaseY])};
    world::GridMap map = world::buildGridMap(m.scene, go);
    for (int attempt = 0; attempt < 400; ++attempt) {
        double x = rng.normal(c.x(), half.x() + 0.5);
        double y = rng.normal(c.y(), half.y() + 0.5);
        // Distance from the furniture's footprint: close enough to reach over it.
        double dx = std::max(0.0, std::abs(x - c.x()) - half.x());
        double dy = std::max(0.0, std::abs(y - c.y()) - half.y());
        double gap = std::hypot(dx, dy);
        if (gap < 0.25 || gap > 0.75) continue;
        if (!world::isFree(map.dilated, x, y)) continue;
        // Face the nearest point of the furniture.
        double nx = std::clamp(x, c.x() - half.x(), c.x() + half.x());
        double ny = std::clamp(y, c.y() - half.y(), c.y() + half.y());
        return BasePose{x, y, std::atan2(ny - y, nx - x)};
    }
    return std::nullopt;
}

std::optional<ArmPosInfo> GeometricBackend::samplePlacePosition(const std::string& item,
                                                                const std::string& support,
                                                                const std::vector<Vec3>& reserved,
                                                                core::Rng& rng) {
    Impl& m = *impl_;
    auto sid = m.entity(support);
    if (!sid) return std::nullopt;
    const world::Entity* s = m.scene.find(*sid);
    if (!s || s->surfaces.empty()) return std::nullopt;
    world::Footprint fp;
    world::SampleOptions so;
    so.attempts = 40;
    so.edgeMargin = kPlaceEdgeMargin;
    if (auto iid = m.entity(item)) {
        if (const world::Entity* ie = m.scene.find(*iid)) fp = world::footprintOf(*ie);
        so.ignore = *iid;
    }
    // Room for the fingers and the wrist around the placed item, so placing it and picking
    // it (or its neighbours) again does not sweep through other items.
    fp.clearance = std::max(fp.clearance, kPlaceClearance);
    const double extent = std::max(fp.sizeX, std::max(fp.sizeY, 2 * fp.radius));
    const double keep = extent + kPlaceClearance;
    // Candidates on the surfaces; the one nearest to an edge the robot can stand at wins
    // (a comfortable reach: the whole-body IK then finds a base pose that clears the
    // furniture), with a little noise so repeated requests spread along the edge.
    std::optional<ArmPosInfo> best;
    double bestScore = std::numeric_limits<double>::infinity();
    int found = 0;
    for (int attempt = 0; attempt < 30 && found < kPlaceCandidates; ++attempt) {
        const world::SupportSurface& surf = s->surfaces[std::size_t(rng.below(s->surfaces.size()))];
        world::SurfaceRef ref{*sid, surf.name};
        // Every other candidate comes from the band along the edges: on a crowded surface
        // uniform samples rarely land in the gaps between the items already lining the
        // edges, and a spot deeper inside is reached over them.
        world::SampleOptions band = so;
        band.edgeBand = attempt % 2 == 0 ? kPlaceEdgeBand : 0.0;
        auto local = world::sampleFreeSpot(rng, m.scene, ref, fp, band);
        if (!local) continue;
        auto world_T_surface = m.scene.surfacePose(*sid, surf.name);
        if (!world_T_surface) continue;
        geometry::Pose p = *world_T_surface * *local;
        bool clash = std::any_of(reserved.begin(), reserved.end(), [&](const Vec3& v) {
            return std::abs(v.x - p.position.x()) < keep && std::abs(v.y - p.position.y()) < keep &&
                   std::abs(v.z - p.position.z()) < 0.1;
        });
        if (clash) continue;
        ++found;
        auto open = m.nearestOpenEdge(*sid, surf, local->position.x(), local->position.y());
        const double reach =
            open ? open->edgeGap : 1.0 + std::hypot(local->position.x(), local->position.y());
        // Spread out: a neighbour closer than kPlaceSpread lies where the forearm passes
        // when this spot (or the neighbour) is reached from the same edge.
        double nearest = std::numeric_limits<double>::infinity();
        for (const auto& v : reserved)
            if (std::abs(v.z - p.position.z()) < 0.1)
                nearest = std::min(nearest, std::hypot(v.x - p.position.x(), v.y - p.position.y()));
        const double crowding = std::max(0.0, kPlaceSpread - nearest);
        const double score = reach + crowding + rng.uniform(0.0, 0.04);
        if (score < bestScore) {
            bestScore = score;
            best = ArmPosInfo{
                support, {p.position.x(), p.position.y(), p.position.z()}, p.yaw(), true, ""};
        }
    }
    return best;
}

std::optional<std::string> GeometricBackend::provablyUnreachable(const std::string& item,
                                                                 const std::string& support) const {
    const Impl& m = *impl_;
    auto iid = m.entity(item);
    auto sid = m.entity(support);
    if (!iid || !sid) return std::nullopt;
    const world::Entity* ie = m.scene.find(*iid);
    const world::Entity* se = m.scene.find(*sid);
    if (!ie || !se) return std::nullopt;
    if (ie->graspable && m.held != iid)
        if (auto v = reachLimit(m.scene, *iid, m.graspOptions(), ReachGrade::Provable))
            return item + " is out of the TIAGo's reach (" + toString(v->limit) +
                   "): " + v->message;
    world::Footprint fp = world::footprintOf(*ie);
    double w = fp.radius > 0 ? 2 * fp.radius : std::min(fp.sizeX, fp.sizeY);
    double l = fp.radius > 0 ? 2 * fp.radius : std::max(fp.sizeX, fp.sizeY);
    bool fits = false;
    for (const auto& s : se->surfaces) {
        double a = std::min(s.sizeX, s.sizeY), b = std::max(s.sizeX, s.sizeY);
        bool tallOk = s.clearance <= 0 || s.clearance > fp.height;
        if (a >= w && b >= l && tallOk) fits = true;
    }
    if (!se->surfaces.empty() && !fits)
        return "the surfaces of " + support + " are too small for " + item;
    // Enclosed: every direction out of the item's centre (±x, ±y, +z) runs into another
    // entity's shape (a closed box or container around it).
    const world::GlobalPoses poses(m.scene);
    Vector3d c = poses.worldAabb(*iid).centre();
    std::string encloser;
    m.scene.forEach([&](const world::Entity& e) {
        if (!encloser.empty() || e.id == *iid || e.kind == world::EntityKind::Frame) return;
        if (!poses.worldAabb(e.id).contains(c)) return;
        const geometry::Pose& world_T_e = poses(e.id);
        const Vector3d dirs[5] = {Vector3d::UnitX(), -Vector3d::UnitX(), Vector3d::UnitY(),
                                  -Vector3d::UnitY(), Vector3d::UnitZ()};
        for (const auto& d : dirs) {
            bool hit = false;
            for (const auto& sh : e.shapes) {
                geometry::Aabb b = geometry::shapeAabb(sh.shape, world_T_e * sh.entity_T_shape);
                // Ray c + t d, t in (0, 3] against the box (slab test).
                double t0 = 1e-6, t1 = 3.0;
                for (int k = 0; k < 3 && t0 <= t1; ++k) {
                    if (std::abs(d[k]) < 1e-12) {
                        if (c[k] < b.min[k] || c[k] > b.max[k]) t0 = 2 * t1 + 1;
                        continue;
                    }
                    double a0 = (b.min[k] - c[k]) / d[k], a1 = (b.max[k] - c[k]) / d[k];
                    if (a0 > a1) std::swap(a0, a1);
                    t0 = std::max(t0, a0);
                    t1 = std::min(t1, a1);
                }
                if (t0 <= t1) {
                    hit = true;
                    break;
                }
            }
            if (!hit) return;
        }
        encloser = m.nameOf(e.id);
    });
    if (!encloser.empty()) return item + " is enclosed by " + encloser;
    return std::nullopt;
}

core::Result<ArmPosInfo> GeometricBackend::resolvePin(const std::string& item,
                                                      const std::string& support,
                                                      const world::GoalPin& pin) const {
    const Impl& m = *impl_;
    auto iid = m.entity(item);
    auto sid = m.entity(support);
    if (!iid) return core::fail(core::badInput("'" + item + "' is not in the world"));
    if (!sid) return core::fail(core::badInput("'" + support + "' is not in the world"));
    const world::Entity* se = m.scene.find(*sid);
    if (!se) return core::fail(core::badInput("unknown support"));
    world::GoalPin gp = pin;
    if (gp.surface.empty() && !se->surfaces.empty()) gp.surface = se->surfaces.front().name;
    auto pose = world::pinnedPose(m.scene, *iid, *sid, gp);
    if (!pose) return std::unexpected(pose.error());
    return ArmPosInfo{support,
                      {pose->position.x(), pose->position.y(), pose->position.z()},
                      pose->yaw(),
                      false,
                      item};
}

GoalCheck GeometricBackend::checkGoal(const std::vector<Atom>& goal) const {
    const Impl& m = *impl_;
    for (const auto& g : goal) {
        if (g.predicate != "attached_to" || g.args.size() != 2) continue;
        auto iid = m.entity(g.args[0]);
        if (g.args[1] == "robot") {
            if (!m.held || !iid || *m.held != *iid)
                return {false, g.args[0] + " is not in the gripper"};
            continue;
        }
        auto sid = m.entity(g.args[1]);
        if (!iid || !sid) return {false, "unknown object in " + g.toString()};
        const world::Entity* se = m.scene.find(*sid);
        bool on = false;
        for (const auto& s : se->surfaces)
            on = on || world::restingOn(m.scene, *iid, {*sid, s.name}, {0.01, -1.0});
        if (on != g.positive)
            return {false, g.args[0] + (g.positive ? " does not rest on " : " still rests on ") +
                               g.args[1]};
    }
    collision::QueryFilter f;
    f.tolerance = 1e-3;
    auto contacts = m.sc->entityContacts(f);
    if (!contacts.empty()) {
        const auto& c = contacts.front();
        return {false, m.nameOf(c.a) + " collides with " + m.nameOf(c.b)};
    }
    return {true, {}};
}

} // namespace ts::tamp
