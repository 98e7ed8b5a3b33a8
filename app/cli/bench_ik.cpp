// SPDX-License-Identifier: Apache-2.0
// `tamp bench ik`: IK success and speed (issue 5 benchmarks) and the cost of whole-robot FK.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "cli.h"
#include "collision/collision_world.h"
#include "collision/scene_collision.h"
#include "core/json.h"
#include "core/paths.h"
#include "core/rng.h"
#include "ik/grasp.h"
#include "ik/ik_solver.h"
#include "ik/robot_collision.h"
#include "robot/robot_model.h"
#include "robot/tiago.h"
#include "world/world_file.h"

namespace ts::cli {

namespace {

// Per-thread CPU time: the figures stay meaningful on a loaded machine (the IK's time
// budget counts the same clock).
double cpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

struct Timing {
    std::vector<double> seconds;
    int successes = 0;
    int total = 0;
    double attempts = 0;
    double iterations = 0;
    [[nodiscard]] double mean() const {
        double s = 0;
        for (double x : seconds)
            s += x;
        return seconds.empty() ? 0 : s / double(seconds.size());
    }
    [[nodiscard]] double percentile(double p) const {
        if (seconds.empty()) return 0;
        std::vector<double> v = seconds;
        std::sort(v.begin(), v.end());
        const std::size_t i = std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5));
        return v[i];
    }
    [[nodiscard]] double rate() const { return total ? double(successes) / total : 0; }
};

Eigen::VectorXd randomArmTorso(const robot::RobotModel& model, const Eigen::VectorXd& base,
                               core::Rng& rng) {
    Eigen::VectorXd q = base;
    for (int i : robot::tiago::kArmTorsoIndices)
        q[i] = rng.uniform(model.lowerLimits()[i], model.upperLimits()[i]);
    return q;
}

Timing benchArmTorso(const robot::RobotModelPtr& model, int count, std::uint64_t seed) {
    ik::IkOptions options;
    options.mode = ik::IkMode::ArmTorso;
    options.timeBudget = 0.005;
    ik::IkSolver solver(model, options);
    core::Rng targets(seed), restarts = core::Rng(seed).fork("ik");
    robot::KinematicsData kin(*model);
    const Eigen::VectorXd home = *model->namedConfiguration("home");
    Timing t;
    for (int k = 0; k < count; ++k) {
        const Eigen::VectorXd goal = randomArmTorso(*model, home, targets);
        robot::forwardKinematics(*model, kin, goal);
        ik::IkRequest request;
        request.world_T_target = kin.world_T_frame[std::size_t(model->graspFrame())];
        request.seed = home;
        const double start = cpuSeconds();
        const ik::IkResult r = solver.solve(request, restarts);
        t.seconds.push_back(cpuSeconds() - start);
        ++t.total;
        t.attempts += r.attempts;
        t.iterations += r.iterations;
        if (r.ok())
            ++t.successes;
        else if (std::getenv("TS_BENCH_VERBOSE"))
            std::fprintf(stderr, "fail %d: %s attempts %d iterations %d\n", k, r.describe().c_str(),
                         r.attempts, r.iterations);
    }
    return t;
}

double benchFk(const robot::RobotModelPtr& model, std::uint64_t seed) {
    core::Rng rng(seed);
    robot::KinematicsData kin(*model);
    std::vector<Eigen::VectorXd> qs;
    const Eigen::VectorXd home = *model->namedConfiguration("home");
    for (int i = 0; i < 256; ++i)
        qs.push_back(randomArmTorso(*model, home, rng));
    const int reps = 200000;
    double sink = 0;
    const double start = cpuSeconds();
    for (int i = 0; i < reps; ++i) {
        robot::forwardKinematics(*model, kin, qs[std::size_t(i & 255)]);
        sink += kin.world_T_frame.back().translation().x();
    }
    const double s = cpuSeconds() - start;
    if (sink == 12345.678) std::printf(" ");
    return s / reps;
}

constexpr int kWholeBodyAttempts = 40; // collision-aware attempts of the timed solve
constexpr double kWholeBodyCap = 0.25; // s of CPU time, a safety cap
constexpr int kReferenceAttempts = 60; // the reference pass that decides feasibility

struct WholeBodyFigures {
    Timing timed;         // all targets, standard budget
    Timing feasibleTimed; // the targets with a collision-free solution
    int feasible = 0;     // targets the reference pass solved collision-free
    int solvedOfFeasible = 0;
    int targets = 0;
};

// Grasp targets on the library world's shelf boards and table: a 6 cm cube at a random spot
// of a random support surface, one of its side (or, on the table, top) grasp candidates
// facing the open side. Targets a long reference pass (60 attempts against the timed 40)
// cannot solve collision-free are counted separately: the figure of merit is the success on
// the others.
core::Result<WholeBodyFigures> benchWholeBody(const robot::RobotModelPtr& model, int count,
                                              std::uint64_t seed) {
    const std::string path = core::findDataFile("worlds/library.xml");
    if (path.empty()) return core::fail(core::notFound("worlds/library.xml not found"));
    auto doc = world::loadWorld(path);
    if (!doc) return core::fail(std::move(doc.error()));
    const world::Scene& scene = doc->scene;
    collision::CollisionWorld cw;
    collision::SceneCollision sceneCollision(scene, cw);
    ik::RobotCollisionOptions rco;
    rco.checkedPairs = robot::tiago::selfCollisionPairs();
    ik::RobotCollision robotCollision(model, cw, rco);

    struct Surface {
        world::EntityId owner;
        const world::SupportSurface* surface;
        bool shelf;
    };
    std::vector<Surface> surfaces;
    for (world::EntityId id : scene.ids()) {
        const world::Entity* e = scene.find(id);
        if (!e || e->furniture == world::FurnitureType::None) continue;
        for (const auto& s : e->surfaces)
            surfaces.push_back({id, &s, e->furniture == world::FurnitureType::Shelf});
    }
    if (surfaces.empty()) return core::fail(core::badInput(path + ": no support surfaces"));

    // Bounded by collision-aware attempts, not time, so the figures do not depend on the
    // machine's load; the time budgets are only safety caps.
    ik::IkOptions fast;
    fast.mode = ik::IkMode::WholeBody;
    fast.timeBudget = kWholeBodyCap;
    fast.collisionAttempts = kWholeBodyAttempts;
    ik::IkOptions slow = fast;
    slow.timeBudget = 2.0;
    slow.collisionAttempts = kReferenceAttempts;
    ik::IkSolver solverFast(model, fast), solverSlow(model, slow);
    core::Rng rng(seed);
    core::Rng ikRng = rng.fork("ik");
    Eigen::VectorXd start = *model->namedConfiguration("home");
    robot::tiago::setBase(start, doc->robot.x, doc->robot.y, doc->robot.yaw);
    const double edge = 0.06;
    const std::uint64_t cubeKey = 0xC0BEull << 32;

    WholeBodyFigures out;
    for (int k = 0; k < count; ++k) {
        const Surface& s = surfaces[rng.below(surfaces.size())];
        const geometry::Pose world_T_surface = *scene.surfacePose(s.owner, s.surface->name);
        const double mx = std::max(0.0, 0.5 * s.surface->sizeX - 0.06);
        const double my = std::max(0.0, 0.5 * s.surface->sizeY - 0.06);
        const Eigen::Vector3d local(rng.uniform(-mx, mx), rng.uniform(-my, my), 0.5 * edge);
        geometry::Pose world_T_cube(world_T_surface * local, world_T_surface.orientation);
        world_T_cube.orientation =
            world_T_surface.orientation *
            Eigen::Quaterniond(Eigen::AngleAxisd(rng.uniform(-0.4, 0.4), Eigen::Vector3d::UnitZ()));
        collision::ObjectInfo info;
        info.owner = cubeKey;
        info.name = "target-cube";
        const collision::ObjectId cube =
            cw.add(geometry::Box{Eigen::Vector3d::Constant(edge)}, world_T_cube, info);
        ik::GraspOptions go;
        go.allowTop = !s.shelf;
        auto candidates =
            ik::graspCandidates(geometry::Box{Eigen::Vector3d::Constant(edge)}, world_T_cube, go);
        // Shelves open towards their -y: approach along the shelf's +y.
        const Eigen::Vector3d inward = scene.globalPose(s.owner).rotate(Eigen::Vector3d::UnitY());
        std::vector<ik::GraspCandidate> usable;
        for (const auto& c : candidates)
            if (!s.shelf || c.world_T_grasp.linear().col(0).dot(inward) > 0.7) usable.push_back(c);
        if (usable.empty()) {
            cw.remove(cube);
            continue;
        }
        const ik::GraspCandidate& target = usable[rng.below(usable.size())];
        ik::IkRequest request;
        request.world_T_target = target.world_T_grasp;
        request.seed = start;
        request.grasped = cubeKey;
        request.reference = world::toIndex(s.owner);

        const double t0 = cpuSeconds();
        const ik::IkResult r = solverFast.solve(request, ikRng, &robotCollision);
        const double dt = cpuSeconds() - t0;
        bool feasible = r.ok();
        if (!feasible) feasible = solverSlow.solve(request, ikRng, &robotCollision).ok();
        ++out.targets;
        out.timed.seconds.push_back(dt);
        ++out.timed.total;
        out.timed.attempts += r.attempts;
        out.timed.iterations += r.iterations;
        if (r.ok()) ++out.timed.successes;
        if (feasible) {
            out.feasibleTimed.seconds.push_back(dt);
            ++out.feasible;
            if (r.ok()) ++out.solvedOfFeasible;
        }
        if (!r.ok() && feasible && std::getenv("TS_BENCH_VERBOSE")) {
            std::fprintf(stderr, "whole-body miss %d (%s %s): %s, %d attempts, %.1f ms\n", k,
                         scene.find(s.owner)->name.c_str(), s.surface->name.c_str(),
                         r.describe(&robotCollision).c_str(), r.attempts, dt * 1e3);
            robot::KinematicsData kin(*model);
            robot::forwardKinematics(*model, kin, r.q);
            std::vector<ik::LinkContact> contacts;
            robotCollision.distances(kin, 0.0, {}, contacts);
            for (const auto& c : contacts)
                std::fprintf(stderr, "    %s vs %s: %.4f\n", model->link(c.link).name.c_str(),
                             c.otherLink >= 0 ? model->link(c.otherLink).name.c_str()
                                              : robotCollision.obstacleName(c.obstacle).c_str(),
                             c.distance);
        }
        cw.remove(cube);
    }
    return out;
}

} // namespace

CommandSpec benchIkCommand() {
    CommandSpec spec;
    spec.name = "ik";
    spec.summary = "inverse kinematics success and speed";
    spec.usage = "tamp bench ik [--targets N] [--wb-targets N] [--seed S] [--json]";
    spec.description =
        "Arm+torso IK on N random reachable targets (FK of random configurations, seed 'home', "
        "5 ms budget, 1e-5 m / 1e-4 rad); whole-body collision-aware IK on grasp targets on the "
        "library world's shelves and table (40 collision-aware attempts, 250 ms cap; feasible = a "
        "60-attempt reference pass finds a collision-free solution); and whole-robot forward "
        "kinematics. "
        "Times are this thread's CPU time.";
    spec.minPositional = 0;
    spec.maxPositional = 0;
    spec.options = {{"json", "", "print one JSON object with the figures"},
                    {"targets", "N", "number of arm+torso targets (default 10000)"},
                    {"wb-targets", "N", "number of whole-body grasp targets (default 1000)"},
                    {"seed", "S", "random seed (default 1)"}};
    spec.run = [](const ParsedArgs& args) {
        const auto targets = args.integer("targets", 10000);
        const auto seed = args.integer("seed", 1);
        if (!targets || !seed) return int(kExitBadInput);
        if (*targets < 1) {
            std::fprintf(stderr, "tamp bench ik: --targets must be positive\n");
            return int(kExitBadInput);
        }
        auto model = robot::tiago::loadTiago();
        if (!model) return reportError("bench ik", model.error());
        const double fk = benchFk(*model, std::uint64_t(*seed));
        const Timing arm = benchArmTorso(*model, int(*targets), std::uint64_t(*seed));
        const auto wbTargets = args.integer("wb-targets", 1000);
        if (!wbTargets) return int(kExitBadInput);
        auto wb = benchWholeBody(*model, int(*wbTargets), std::uint64_t(*seed));
        if (!wb) return reportError("bench ik", wb.error());
        const double wbRate = wb->feasible ? double(wb->solvedOfFeasible) / wb->feasible : 0.0;
        if (args.has("json")) {
            const core::Json out{{"fk_us", fk * 1e6},
                                 {"arm_torso",
                                  {{"targets", arm.total},
                                   {"success", arm.rate()},
                                   {"mean_ms", arm.mean() * 1e3},
                                   {"median_ms", arm.percentile(0.5) * 1e3},
                                   {"p95_ms", arm.percentile(0.95) * 1e3},
                                   {"max_ms", arm.percentile(1.0) * 1e3}}},
                                 {"whole_body",
                                  {{"targets", wb->targets},
                                   {"feasible", wb->feasible},
                                   {"success_of_feasible", wbRate},
                                   {"median_ms", wb->feasibleTimed.percentile(0.5) * 1e3},
                                   {"p95_ms", wb->feasibleTimed.percentile(0.95) * 1e3},
                                   {"mean_ms", wb->feasibleTimed.mean() * 1e3},
                                   {"median_ms_all_targets", wb->timed.percentile(0.5) * 1e3}}}};
            std::printf("%s\n", core::dumpJson(out).c_str());
        } else {
            std::printf("forward kinematics, whole robot : %.3f us\n", fk * 1e6);
            std::printf("arm+torso IK, %d targets        : success %.3f %%, mean %.3f ms, "
                        "median %.3f ms, p95 %.3f ms, max %.3f ms\n",
                        arm.total, 100 * arm.rate(), arm.mean() * 1e3, arm.percentile(0.5) * 1e3,
                        arm.percentile(0.95) * 1e3, arm.percentile(1.0) * 1e3);
            std::printf("  mean restarts %.2f, mean solver iterations %.1f\n",
                        arm.attempts / arm.total, arm.iterations / arm.total);
            std::printf("whole-body IK, library world   : %d targets, %d with a collision-free "
                        "solution, success on those %.2f %%, median %.3f ms, p95 %.3f ms, "
                        "mean %.3f ms (on those); median over all targets %.3f ms\n",
                        wb->targets, wb->feasible, 100 * wbRate,
                        wb->feasibleTimed.percentile(0.5) * 1e3,
                        wb->feasibleTimed.percentile(0.95) * 1e3, wb->feasibleTimed.mean() * 1e3,
                        wb->timed.percentile(0.5) * 1e3);
        }
        return int(kExitOk);
    };
    return spec;
}

} // namespace ts::cli
