// SPDX-License-Identifier: Apache-2.0
// `tamp bench collision`: collision queries on the library world with the robot's bounding
// shapes (a base cylinder, torso box, head sphere, arm capsules, gripper sphere), and the
// grid-map build. Figures are medians over batches.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli.h"
#include "collision/scene_collision.h"
#include "core/json.h"
#include "core/paths.h"
#include "core/rng.h"
#include "world/grid_map.h"
#include "world/world_file.h"

namespace ts::cli {
namespace {

using Clock = std::chrono::steady_clock;
using Eigen::Vector3d;
using geometry::Pose;

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::ranges::sort(v);
    return v[v.size() / 2];
}

// Stand-in bounding shapes of the TIAGo, in the base frame (sizes from the published numbers:
// base radius 0.27 m, shoulder ~0.74 m + torso lift, arm reach ~0.85 m).
struct RobotShapes {
    std::vector<collision::ObjectId> ids;
    std::vector<geometry::Shape> shapes;
    collision::ObjectId gripper = collision::kNoObject;

    void add(collision::CollisionWorld& w, const geometry::Shape& s, const char* name) {
        collision::ObjectInfo info{collision::kRobotGroup, ids.size() + 1, name};
        ids.push_back(w.add(s, Pose(), info));
        shapes.push_back(s);
    }
    // Places the robot at base pose (x, y, yaw) with the arm reaching forward at `elevation`
    // and `lift` of the torso.
    void place(collision::CollisionWorld& w, double x, double y, double yaw, double elevation,
               double lift, double swing) const {
        const Pose base = Pose::fromXyzYaw(x, y, 0.0, yaw);
        std::vector<Pose> poses = {Pose::fromXyz(0, 0, 0.15),
                                   Pose::fromXyz(-0.05, 0, 0.6 + lift / 2),
                                   Pose::fromXyz(-0.05, 0, 1.1 + lift)};
        Vector3d p(0.05, 0.0, 0.74 + lift);
        const Vector3d dir(std::cos(elevation) * std::cos(swing),
                           std::cos(elevation) * std::sin(swing), std::sin(elevation));
        const Eigen::Quaterniond q = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), dir);
        for (int i = 0; i < 4; ++i) {
            poses.emplace_back(p + 0.11 * dir, q);
            p += 0.22 * dir;
        }
        poses.emplace_back(p + 0.04 * dir, q);
        for (std::size_t i = 0; i < ids.size(); ++i)
            w.setPose(ids[i], base * poses[i]);
    }
};

int run(const ParsedArgs& args) {
    const bool json = args.has("json");
    std::string path = args.valueOr("world", "");
    if (path.empty()) path = core::findDataFile("worlds/library.xml");
    if (path.empty()) {
        std::fprintf(stderr, "tamp bench collision: worlds/library.xml not found (use --world)\n");
        return kExitBadInput;
    }
    auto doc = world::loadWorld(path);
    if (!doc) return reportError("bench collision", doc.error());
    const auto iterations = args.integer("iterations", 20000);
    if (!iterations) return kExitBadInput;
    if (*iterations < 100)
        return reportError("bench collision", core::badInput("--iterations expects at least 100"));

    collision::CollisionWorld cw;
    collision::SceneCollision sc(doc->scene, cw);
    const std::size_t sceneObjects = cw.size();
    RobotShapes robot;
    robot.add(cw, geometry::Cylinder{0.27, 0.3}, "base");
    robot.add(cw, geometry::Box{Vector3d(0.3, 0.3, 0.6)}, "torso");
    robot.add(cw, geometry::Sphere{0.12}, "head");
    for (const char* n : {"arm_1", "arm_2", "arm_3", "arm_4"})
        robot.add(cw, geometry::Capsule{0.05, 0.12}, n);
    robot.add(cw, geometry::Sphere{0.06}, "gripper");
    robot.gripper = robot.ids.back();
    cw.allowGroupCollision(collision::kRobotGroup, collision::kRobotGroup); // self: elsewhere

    // Robot configurations in front of the shelves and the table, as the planner visits them.
    core::Rng rng(doc->planner.seed);
    struct Config {
        double x, y, yaw, elevation, lift, swing;
    };
    std::vector<Config> configs;
    for (int i = 0; i < 256; ++i) {
        const double a = rng.uniform(-M_PI, M_PI);
        const double r = rng.uniform(0.9, 1.6);
        configs.push_back({r * std::cos(a), r * std::sin(a), a + rng.uniform(-0.5, 0.5),
                           rng.uniform(-0.6, 0.6), rng.uniform(0.0, 0.35), rng.uniform(-1.0, 1.0)});
    }
    collision::QueryFilter robotOnly;
    robotOnly.group = collision::kRobotGroup;

    const int batch = 100;
    const long long batches = *iterations / batch;
    std::vector<double> tRobot, tFull, tDist, tPose;
    std::size_t hits = 0, nearCount = 0, k = 0;
    for (long long b = 0; b < batches; ++b) {
        // Pose updates alone.
        auto t0 = Clock::now();
        for (int i = 0; i < batch; ++i) {
            const Config& c = configs[(k + i) % configs.size()];
            robot.place(cw, c.x, c.y, c.yaw, c.elevation, c.lift, c.swing);
        }
        auto t1 = Clock::now();
        tPose.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / batch);
        // Robot vs scene in-collision after each move (the move is not timed).
        double robotUs = 0.0, fullUs = 0.0, distUs = 0.0;
        for (int i = 0; i < batch; ++i, ++k) {
            const Config& c = configs[k % configs.size()];
            robot.place(cw, c.x, c.y, c.yaw, c.elevation, c.lift, c.swing);
            auto a = Clock::now();
            hits += cw.inCollision(robotOnly) ? 1 : 0;
            auto m = Clock::now();
            hits += cw.inCollision() ? 1 : 0;
            auto n = Clock::now();
            nearCount += cw.distanceToAll(robot.gripper, 0.1).size();
            auto z = Clock::now();
            robotUs += std::chrono::duration<double, std::micro>(m - a).count();
            fullUs += std::chrono::duration<double, std::micro>(n - m).count();
            distUs += std::chrono::duration<double, std::micro>(z - n).count();
        }
        tRobot.push_back(robotUs / batch);
        tFull.push_back(fullUs / batch);
        tDist.push_back(distUs / batch);
    }

    std::vector<double> tGrid;
    world::GridMapOptions gopt;
    for (int i = 0; i < 30; ++i) {
        auto a = Clock::now();
        const world::GridMap map = world::buildGridMap(doc->scene, gopt);
        auto z = Clock::now();
        if (map.dilated.width == 0) return kExitInternal;
        tGrid.push_back(std::chrono::duration<double, std::milli>(z - a).count());
    }
    const world::GridMap map = world::buildGridMap(doc->scene, gopt);

    const double robotMed = median(tRobot), fullMed = median(tFull), distMed = median(tDist);
    const double poseMed = median(tPose), gridMed = median(tGrid);
    if (json) {
        const core::Json out{{"bench", "collision"},
                             {"world", doc->name},
                             {"scene_objects", sceneObjects},
                             {"robot_objects", robot.ids.size()},
                             {"queries", batches * batch},
                             {"in_collision_robot_median_us", robotMed},
                             {"in_collision_full_median_us", fullMed},
                             {"distance_link_median_us", distMed},
                             {"pose_update_robot_median_us", poseMed},
                             {"grid_map_median_ms", gridMed},
                             {"grid_cells", map.dilated.width * map.dilated.height},
                             {"colliding_fraction", double(hits) / double(2 * batches * batch)}};
        std::printf("%s\n", core::dumpJson(out).c_str());
    } else {
        std::printf("collision benchmark on %s (%zu scene objects, %zu robot shapes, %lld "
                    "queries)\n",
                    path.c_str(), sceneObjects, robot.ids.size(), batches * batch);
        std::printf("  %-46s %10.3f us   (target < 5)\n", "in collision, robot vs scene (median)",
                    robotMed);
        std::printf("  %-46s %10.3f us\n", "in collision, all pairs (median)", fullMed);
        std::printf("  %-46s %10.3f us   (target < 10)\n",
                    "signed distance, gripper vs scene, 0.1 m (median)", distMed);
        std::printf("  %-46s %10.3f us\n", "pose update, 8 robot shapes (median)", poseMed);
        std::printf("  %-46s %10.3f ms   (target < 20; %d x %d cells)\n", "grid map build (median)",
                    gridMed, map.dilated.width, map.dilated.height);
        std::printf("  (%.1f%% of the sampled configurations collide; %zu near pairs seen)\n",
                    100.0 * double(hits) / double(2 * batches * batch), nearCount);
    }
    return kExitOk;
}

} // namespace

CommandSpec benchCollisionCommand() {
    CommandSpec spec;
    spec.name = "collision";
    spec.summary = "collision queries and grid-map build";
    spec.usage = "tamp bench collision [--world FILE] [--iterations N] [--json]";
    spec.description =
        "Times, on the library world with the robot's bounding shapes: the robot-vs-scene and "
        "all-pairs in-collision queries, the signed distance from the gripper to everything within "
        "0.1 m, the pose update of the robot shapes, and the grid-map build. Medians over batches "
        "of 100 queries.";
    spec.minPositional = 0;
    spec.maxPositional = 0;
    spec.options = {{"json", "", "print one JSON object with the figures"},
                    {"world", "FILE", "world file (default: the bundled library.xml)"},
                    {"iterations", "N", "number of queries of each kind (default 20000)"}};
    spec.run = run;
    return spec;
}

} // namespace ts::cli
