// SPDX-License-Identifier: Apache-2.0
// `tamp bench motion`: arm paths (RRTConnect from the carrying configuration to pre-grasp
// configurations on the shelves, smoothing and timing included) and base paths (A*,
// Dijkstra, lattice ARA*) on the library world, with a fixed seed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "cli.h"
#include "collision/collision_world.h"
#include "collision/scene_collision.h"
#include "core/json.h"
#include "core/paths.h"
#include "core/rng.h"
#include "core/stopwatch.h"
#include "motion/arm_planner.h"
#include "motion/robot_validity.h"
#include "nav/grid_planner.h"
#include "nav/lattice_planner.h"
#include "robot/tiago.h"
#include "world/grid_map.h"
#include "world/world_file.h"

namespace ts::cli {
namespace {

namespace tiago = robot::tiago;

// This thread's CPU time: on a shared machine wall-clock figures include time other
// processes held the core.
double threadCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Stats {
    std::size_t count = 0;
    double median = 0, p90 = 0, max = 0, mean = 0;
};

Stats summarise(std::vector<double> v) {
    Stats s;
    s.count = v.size();
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    const auto at = [&](double q) {
        const double pos = q * static_cast<double>(v.size() - 1);
        const auto lo = static_cast<std::size_t>(std::floor(pos));
        const auto hi = std::min(lo + 1, v.size() - 1);
        return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
    };
    s.median = at(0.5);
    s.p90 = at(0.9);
    s.max = v.back();
    double sum = 0;
    for (double x : v)
        sum += x;
    s.mean = sum / static_cast<double>(v.size());
    return s;
}

core::Json statsJson(const Stats& s) {
    return {{"median", s.median}, {"p90", s.p90}, {"max", s.max}, {"mean", s.mean}};
}

// A pre-grasp target in front of a shelf compartment: gripper position and approach axis.
struct Target {
    Eigen::Vector3d position;
    Eigen::Vector3d approach;
};

// Damped least squares on position + approach axis (gripper_grasping_frame +x), moving only
// the torso and arm. Returns the planned joint values when it converges within the limits.
std::optional<motion::JointVector> solvePreGrasp(const robot::RobotModel& model,
                                                 robot::KinematicsData& kin, robot::FrameId frame,
                                                 Eigen::VectorXd q, const Target& t,
                                                 core::Rng& rng) {
    const auto& lo = model.lowerLimits();
    const auto& hi = model.upperLimits();
    for (int i : tiago::kArmTorsoIndices)
        q[i] = rng.uniform(lo[i], hi[i]);
    Eigen::MatrixXd J(6, model.nq());
    Eigen::MatrixXd Jr(6, 8);
    for (int it = 0; it < 150; ++it) {
        robot::forwardKinematics(model, kin, q);
        const Eigen::Isometry3d& T = kin.world_T_frame[std::size_t(frame)];
        const Eigen::Vector3d a = T.linear().col(0);
        Eigen::Matrix<double, 6, 1> e;
        e.head<3>() = t.position - T.translation();
        e.tail<3>() = a.cross(t.approach);
        if (e.head<3>().norm() < 1e-4 && e.tail<3>().norm() < 1e-3 && a.dot(t.approach) > 0) {
            motion::JointVector out;
            for (int i : tiago::kArmTorsoIndices)
                out.push_back(q[i]);
            return out;
        }
        J.setZero();
        robot::frameJacobian(model, kin, frame, J);
        for (int k = 0; k < 8; ++k)
            Jr.col(k) = J.col(tiago::kArmTorsoIndices[std::size_t(k)]);
        const double lambda = 0.05;
        const Eigen::Matrix<double, 6, 6> A =
            Jr * Jr.transpose() + lambda * lambda * Eigen::Matrix<double, 6, 6>::Identity();
        Eigen::VectorXd dq = Jr.transpose() * A.ldlt().solve(e);
        const double n = dq.norm();
        if (n > 0.3) dq *= 0.3 / n;
        for (int k = 0; k < 8; ++k) {
            const int i = tiago::kArmTorsoIndices[std::size_t(k)];
            q[i] = std::clamp(q[i] + dq[k], lo[i], hi[i]);
        }
    }
    return std::nullopt;
}

int run(const ParsedArgs& args) {
    const bool json = args.has("json");
    const auto seedArg = args.integer("seed", 1);
    const auto queriesArg = args.integer("queries", 100);
    const auto baseArg = args.integer("base-queries", 50);
    const auto limitArg = args.seconds("time-limit", 1.0);
    const auto resolutionArg = args.number("resolution", 0.02);
    if (!seedArg || !queriesArg || !baseArg || !limitArg || !resolutionArg) return kExitBadInput;
    const std::string smoothingMode = args.valueOr("smoothing", "full");
    if (smoothingMode != "full" && smoothingMode != "shortcut" && smoothingMode != "none")
        return reportError("bench motion",
                           core::badInput("--smoothing expects full, shortcut or none"));
    const auto seed = static_cast<std::uint64_t>(*seedArg);
    const int queries = static_cast<int>(std::clamp<long long>(*queriesArg, 1, 100000));
    const int baseQueries = static_cast<int>(std::clamp<long long>(*baseArg, 1, 100000));
    auto plannerType = motion::parseArmPlanner(args.valueOr("planner", "RRTConnect"));
    if (!plannerType) return reportError("bench motion", plannerType.error());

    std::string worldPath = args.valueOr("world", "");
    if (worldPath.empty()) worldPath = core::findDataFile("worlds/library.xml");
    if (worldPath.empty()) worldPath = TS_SOURCE_DIR "/worlds/library.xml";
    auto doc = world::loadWorld(worldPath);
    if (!doc) return reportError("bench motion", doc.error());
    std::string urdf = core::findDataFile("assets/tiago/tiago.urdf");
    if (urdf.empty()) urdf = TS_SOURCE_DIR "/assets/tiago/tiago.urdf";
    auto model = tiago::loadTiago(urdf);
    if (!model) return reportError("bench motion", model.error());
    auto carry = (*model)->namedConfiguration("carry_high");
    if (!carry) return reportError("bench motion", carry.error());
    const auto graspFrame = (*model)->frame(tiago::kGraspFrame);
    if (!graspFrame) return reportError("bench motion", graspFrame.error());
    const core::CancelToken cancel = interruptToken();

    // ---- Arm: pre-grasp configurations in front of every compartment of every shelf.
    collision::CollisionWorld cworld;
    collision::SceneCollision sceneCollision(doc->scene, cworld);
    struct Query {
        Eigen::VectorXd base; // full configuration with the base pose and carrying arm
        motion::JointVector goal;
    };
    std::vector<Query> arm;
    std::vector<const world::Entity*> shelves;
    doc->scene.forEach([&](const world::Entity& e) {
        if (e.furniture == world::FurnitureType::Shelf) shelves.push_back(&e);
    });
    if (shelves.empty())
        return reportError("bench motion", core::badInput(worldPath + ": the world has no shelf"));

    core::Stopwatch setupClock;
    core::Rng rng(seed);
    core::Rng ikRng = rng.fork("pregrasp");
    robot::KinematicsData kin(**model);
    std::unique_ptr<motion::RobotValidity> validity;
    int attempts = 0;
    for (std::size_t round = 0; arm.size() < static_cast<std::size_t>(queries) && round < 200;
         ++round) {
        const world::Entity& shelf = *shelves[round % shelves.size()];
        const geometry::Pose world_T_shelf = doc->scene.globalPose(shelf.id);
        const Eigen::Isometry3d W = world_T_shelf.isometry();
        // The open side faces the shelf's -y; the base stands 0.55 m in front, facing it.
        const Eigen::Vector3d basePos =
            W * Eigen::Vector3d(0, -(0.5 * shelf.shelf.depth + 0.55), 0);
        const Eigen::Vector3d inward = W.linear() * Eigen::Vector3d::UnitY();
        const double yaw = std::atan2(inward.y(), inward.x());
        Eigen::VectorXd full = *carry;
        tiago::setBase(full, basePos.x(), basePos.y(), yaw);
        if (!validity) {
            auto v = motion::RobotValidity::create(
                *model, cworld, full,
                std::vector<int>(tiago::kArmTorsoIndices.begin(), tiago::kArmTorsoIndices.end()));
            if (!v) return reportError("bench motion", v.error());
            validity = std::move(*v);
        }
        validity->setFixedConfiguration(full);
        if (!validity->valid(validity->plannedPart(full))) continue; // carrying pose blocked here
        // One target per compartment surface that the arm reaches.
        for (const auto& s : shelf.surfaces) {
            if (arm.size() >= static_cast<std::size_t>(queries)) break;
            const Eigen::Isometry3d S = W * s.entity_T_surface.isometry();
            Target t;
            const double x = ikRng.uniform(-0.5 * s.sizeX + 0.12, 0.5 * s.sizeX - 0.12);
            const double h = ikRng.uniform(0.06, 0.12);
            t.position = S * Eigen::Vector3d(x, -0.5 * s.sizeY - 0.06, h);
            t.approach = inward;
            for (int k = 0; k < 8; ++k) {
                ++attempts;
                auto q = solvePreGrasp(**model, kin, *graspFrame, full, t, ikRng);
                if (q && validity->valid(*q)) {
                    arm.push_back({full, *q});
                    break;
                }
            }
        }
    }
    const double setupTime = setupClock.seconds();

    std::vector<double> planChecks, smoothChecks;
    std::vector<double> total, cpu, checks, planning, smoothing, timing, rawLength, length,
        duration;
    int solved = 0;
    motion::ArmPlanRequest req;
    req.planner = *plannerType;
    req.timeLimit = *limitArg;
    req.cancel = cancel;
    req.smoothing.shortcut = smoothingMode != "none";
    req.smoothing.minimiseEnergy = smoothingMode == "full";
    for (std::size_t i = 0; i < arm.size(); ++i) {
        if (cancel.cancelled()) break;
        validity->setFixedConfiguration(arm[i].base);
        motion::ArmPlanner planner(validity->jointSpace(), *validity, *resolutionArg);
        req.start = validity->plannedPart(arm[i].base);
        req.goals = {arm[i].goal};
        req.seed = core::Rng(seed).fork("query-" + std::to_string(i)).next();
        core::Stopwatch clock;
        const double cpu0 = threadCpuSeconds();
        const motion::ArmPlan plan = planner.plan(req);
        const double t = clock.seconds();
        const double tc = threadCpuSeconds() - cpu0;
        if (plan.status == motion::ArmPlanStatus::Cancelled) break;
        if (!plan.solved()) continue;
        ++solved;
        total.push_back(t * 1e3);
        cpu.push_back(tc * 1e3);
        checks.push_back(static_cast<double>(plan.validityChecks));
        planChecks.push_back(static_cast<double>(plan.planningChecks));
        smoothChecks.push_back(static_cast<double>(plan.smoothingChecks));
        planning.push_back(plan.planningTime * 1e3);
        smoothing.push_back(plan.smoothingTime * 1e3);
        timing.push_back(plan.timingTime * 1e3);
        rawLength.push_back(motion::pathLength(plan.rawPath));
        length.push_back(motion::pathLength(plan.path));
        duration.push_back(plan.trajectory.duration());
    }
    validity.reset();
    if (cancel.cancelled()) return kExitCancelled;

    // ---- Base: random start/goal pairs across the map.
    world::GridMapOptions gopt;
    gopt.include.push_back({doc->robot.x, doc->robot.y});
    const world::GridMap map = world::buildGridMap(doc->scene, gopt);
    const geometry::Grid2D& grid = map.dilated;
    std::vector<geometry::Cell> freeCells;
    for (int y = 0; y < grid.height; ++y)
        for (int x = 0; x < grid.width; ++x)
            if (!grid.blocked({x, y})) freeCells.push_back({x, y});
    const double diag = std::hypot(grid.width, grid.height) * grid.resolution;
    core::Rng baseRng = rng.fork("base");
    std::vector<std::pair<nav::Pose2, nav::Pose2>> pairs;
    for (int tries = 0; !freeCells.empty() &&
                        pairs.size() < static_cast<std::size_t>(baseQueries) && tries < 100000;
         ++tries) {
        const auto a = freeCells[baseRng.below(freeCells.size())];
        const auto b = freeCells[baseRng.below(freeCells.size())];
        const nav::Pose2 pa{grid.centreX(a), grid.centreY(a), baseRng.uniform(-3.14159, 3.14159)};
        const nav::Pose2 pb{grid.centreX(b), grid.centreY(b), baseRng.uniform(-3.14159, 3.14159)};
        if (std::hypot(pa.x - pb.x, pa.y - pb.y) < 0.4 * diag) continue; // "across the world"
        pairs.push_back({pa, pb});
    }
    std::vector<double> astarMs, dijkstraMs, latticeFirstMs, latticeFinalEps, latticeFullMs;
    int astarSolved = 0, latticeSolved = 0;
    for (const auto& [a, b] : pairs) {
        if (cancel.cancelled()) return kExitCancelled;
        nav::GridPathRequest r;
        r.start = a;
        r.goal = b;
        r.cancel = cancel;
        core::Stopwatch c1;
        const auto p = nav::planGridPath(grid, r);
        const double t1 = c1.seconds();
        if (p.solved()) {
            ++astarSolved;
            astarMs.push_back(t1 * 1e3);
        }
        r.search = nav::GridSearch::Dijkstra;
        core::Stopwatch c2;
        const auto d = nav::planGridPath(grid, r);
        if (d.solved()) dijkstraMs.push_back(c2.seconds() * 1e3);
    }
    nav::LatticePlanner lattice(grid);
    for (const auto& [a, b] : pairs) {
        if (cancel.cancelled()) return kExitCancelled;
        nav::LatticeRequest r;
        r.start = a;
        r.goal = b;
        r.timeLimit = 1.0;
        r.cancel = cancel;
        const auto p = lattice.plan(r);
        if (!p.solved()) continue;
        ++latticeSolved;
        latticeFirstMs.push_back(p.firstSolutionTime * 1e3);
        latticeFinalEps.push_back(p.epsilon);
        latticeFullMs.push_back(p.time * 1e3);
    }

    const Stats sCpu = summarise(cpu), sChecks = summarise(checks);
    const Stats sTotal = summarise(total), sPlan = summarise(planning),
                sSmooth = summarise(smoothing), sTiming = summarise(timing),
                sRaw = summarise(rawLength), sLen = summarise(length), sDur = summarise(duration),
                sA = summarise(astarMs), sD = summarise(dijkstraMs),
                sL1 = summarise(latticeFirstMs), sLe = summarise(latticeFinalEps),
                sLf = summarise(latticeFullMs);
    const double solvedPct = arm.empty() ? 0.0 : 100.0 * solved / static_cast<double>(arm.size());
    if (json) {
        const core::Json out{{"world", doc->name},
                             {"seed", seed},
                             {"arm",
                              {{"planner", toString(*plannerType)},
                               {"queries", arm.size()},
                               {"solved", solved},
                               {"solved_pct", solvedPct},
                               {"time_limit_s", *limitArg},
                               {"setup_s", setupTime},
                               {"ik_attempts", attempts},
                               {"total_ms", statsJson(sTotal)},
                               {"total_cpu_ms", statsJson(sCpu)},
                               {"validity_checks", statsJson(sChecks)},
                               {"planning_ms", statsJson(sPlan)},
                               {"smoothing_ms", statsJson(sSmooth)},
                               {"timing_ms", statsJson(sTiming)},
                               {"raw_length_rad", statsJson(sRaw)},
                               {"smoothed_length_rad", statsJson(sLen)},
                               {"duration_s", statsJson(sDur)}}},
                             {"base",
                              {{"grid", {grid.width, grid.height}},
                               {"resolution", grid.resolution},
                               {"queries", pairs.size()},
                               {"astar_solved", astarSolved},
                               {"astar_ms", statsJson(sA)},
                               {"dijkstra_ms", statsJson(sD)},
                               {"lattice_solved", latticeSolved},
                               {"lattice_first_ms", statsJson(sL1)},
                               {"lattice_total_ms", statsJson(sLf)},
                               {"lattice_final_epsilon", statsJson(sLe)}}}};
        std::printf("%s\n", core::dumpJson(out).c_str());
    } else {
        std::printf("tamp bench motion  world %s  seed %llu\n\n", worldPath.c_str(),
                    static_cast<unsigned long long>(seed));
        std::printf("arm (%s, carrying -> pre-grasp, limit %.2f s): %d / %zu solved (%.1f %%)\n",
                    toString(*plannerType), *limitArg, solved, arm.size(), solvedPct);
        std::printf("  %-26s %10s %10s %10s\n", "", "median", "p90", "max");
        const auto row = [](const char* name, const Stats& s) {
            std::printf("  %-26s %10.3f %10.3f %10.3f\n", name, s.median, s.p90, s.max);
        };
        row("total (ms)", sTotal);
        row("total, thread CPU (ms)", sCpu);
        row("validity checks", sChecks);
        row("  of which planning", summarise(planChecks));
        row("  of which smoothing", summarise(smoothChecks));
        row("planning (ms)", sPlan);
        row("shortcut + energy (ms)", sSmooth);
        row("Catmull-Rom timing (ms)", sTiming);
        row("raw length (rad)", sRaw);
        row("smoothed length (rad)", sLen);
        row("trajectory duration (s)", sDur);
        std::printf("\nbase (grid %d x %d at %.2f m, %zu start/goal pairs across the map)\n",
                    grid.width, grid.height, grid.resolution, pairs.size());
        row("A* (ms)", sA);
        row("Dijkstra (ms)", sD);
        row("lattice ARA* first (ms)", sL1);
        row("lattice ARA* total (ms)", sLf);
        row("lattice final epsilon", sLe);
        std::printf("  A* solved %d, lattice solved %d\n", astarSolved, latticeSolved);
    }
    return solved == static_cast<int>(arm.size()) ? kExitOk : kExitUnsolvable;
}

} // namespace

CommandSpec benchMotionCommand() {
    CommandSpec spec;
    spec.name = "motion";
    spec.summary = "arm and base motion planning";
    spec.usage = "tamp bench motion [--world FILE] [--seed N] [--queries N] [--json]";
    spec.description =
        "Arm: from the carrying configuration to pre-grasp configurations in front of every "
        "shelf compartment (base 0.55 m in front of the shelf), planned, smoothed and timed. "
        "Base: A*, Dijkstra and lattice ARA* between random start/goal pairs across the map. "
        "Exits 2 if an arm query is not solved.";
    spec.minPositional = 0;
    spec.maxPositional = 0;
    spec.options = {{"json", "", "print one JSON object with the figures"},
                    {"world", "FILE", "world file (default: worlds/library.xml)"},
                    {"seed", "N", "random seed (default 1)"},
                    {"queries", "N", "arm queries (default 100)"},
                    {"base-queries", "N", "base start/goal pairs (default 50)"},
                    {"planner", "NAME", "RRTConnect (default), RRT or RRTstar"},
                    {"time-limit", "S", "arm planning time limit per query (default 1)"},
                    {"resolution", "RAD", "largest joint step between checked states (0.02)"},
                    {"smoothing", "MODE", "full (shortcut + energy, default), shortcut, none"}};
    spec.run = run;
    return spec;
}

} // namespace ts::cli
