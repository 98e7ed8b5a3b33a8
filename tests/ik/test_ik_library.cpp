// SPDX-License-Identifier: Apache-2.0
// Whole-body collision-aware IK on grasp targets on the library world's shelf boards (the
// setting of `tamp bench ik`), checked with the exact collision queries.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "collision/collision_world.h"
#include "collision/scene_collision.h"
#include "common.h"
#include "ik/grasp.h"
#include "ik/ik_solver.h"
#include "ik/robot_collision.h"
#include "world/world_file.h"

using namespace ts;
using namespace ts::ik;

namespace {

constexpr std::uint64_t kCubeKey = 0xC0BEull << 32;
constexpr double kEdge = 0.06;

struct Target {
    IkRequest request;
    geometry::Pose world_T_cube;
};

// A 6 cm cube at a random spot of a random shelf board, grasped from the shelf's open side.
struct Library {
    world::WorldDocument doc;
    collision::CollisionWorld cw;
    std::unique_ptr<collision::SceneCollision> scene;
    std::unique_ptr<RobotCollision> robot;
    std::vector<Target> targets;

    Library(int count, std::uint64_t seed) {
        auto loaded = world::loadWorld(std::string(TS_SOURCE_DIR) + "/worlds/library.xml");
        if (!loaded) {
            ADD_FAILURE() << loaded.error().format();
            return;
        }
        doc = std::move(*loaded);
        scene = std::make_unique<collision::SceneCollision>(doc.scene, cw);
        RobotCollisionOptions rco;
        rco.checkedPairs = robot::tiago::selfCollisionPairs();
        robot = std::make_unique<RobotCollision>(test::tiago(), cw, rco);
        core::Rng rng(seed);
        Eigen::VectorXd start = test::named("home");
        robot::tiago::setBase(start, doc.robot.x, doc.robot.y, doc.robot.yaw);
        struct Surface {
            world::EntityId owner;
            const world::SupportSurface* surface;
        };
        std::vector<Surface> boards;
        for (world::EntityId id : doc.scene.ids()) {
            const world::Entity* e = doc.scene.find(id);
            if (e && e->furniture == world::FurnitureType::Shelf)
                for (const auto& s : e->surfaces)
                    boards.push_back({id, &s});
        }
        if (boards.empty()) {
            ADD_FAILURE() << "library.xml has no shelf boards";
            return;
        }
        while (int(targets.size()) < count) {
            const Surface& s = boards[rng.below(boards.size())];
            const geometry::Pose world_T_surface = *doc.scene.surfacePose(s.owner, s.surface->name);
            const double mx = std::max(0.0, 0.5 * s.surface->sizeX - 0.06);
            const double my = std::max(0.0, 0.5 * s.surface->sizeY - 0.06);
            const Eigen::Vector3d local(rng.uniform(-mx, mx), rng.uniform(-my, my), 0.5 * kEdge);
            geometry::Pose cube(world_T_surface * local, world_T_surface.orientation);
            const Eigen::Vector3d inward =
                doc.scene.globalPose(s.owner).rotate(Eigen::Vector3d::UnitY());
            GraspOptions go;
            go.allowTop = false;
            std::vector<GraspCandidate> usable;
            for (const auto& c :
                 graspCandidates(geometry::Box{Eigen::Vector3d::Constant(kEdge)}, cube, go))
                if (c.world_T_grasp.linear().col(0).dot(inward) > 0.7) usable.push_back(c);
            if (usable.empty()) continue;
            Target t;
            t.world_T_cube = cube;
            t.request.world_T_target = usable[rng.below(usable.size())].world_T_grasp;
            t.request.seed = start;
            t.request.grasped = kCubeKey;
            t.request.reference = world::toIndex(s.owner);
            targets.push_back(t);
        }
    }

    collision::ObjectId addCube(const Target& t) {
        collision::ObjectInfo info;
        info.owner = kCubeKey;
        info.name = "target-cube";
        return cw.add(geometry::Box{Eigen::Vector3d::Constant(kEdge)}, t.world_T_cube, info);
    }
};

// Bounded by attempts, not time, so the outcome does not depend on the machine's speed.
IkOptions wholeBody() {
    IkOptions o;
    o.mode = IkMode::WholeBody;
    o.timeBudget = 0; // no time limit
    o.maxAttempts = 60;
    o.collisionAttempts = 4;
    return o;
}

const char* kFinger = "_finger_"; // TIAGo gripper_{left,right}_finger_link

} // namespace

// Every configuration the solver calls a success reaches the pose and has no pair below
// distance 0 in the exact query (only the fingers may touch the grasped cube), and the
// collision world's own contact test agrees.
TEST(IkLibrary, SuccessIsCollisionFreeWithTheExactChecker) {
    const std::uint64_t seed = 21;
    std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
    Library lib(10, seed);
    ASSERT_EQ(lib.targets.size(), 10u);
    IkSolver solver(test::tiago(), wholeBody());
    core::Rng rng = core::Rng(seed).fork("ik");
    const auto& model = *test::tiago();
    robot::KinematicsData kin(model);
    int solved = 0;
    for (std::size_t k = 0; k < lib.targets.size(); ++k) {
        const Target& t = lib.targets[k];
        const collision::ObjectId cube = lib.addCube(t);
        const IkResult r = solver.solve(t.request, rng, lib.robot.get());
        if (r.ok()) {
            ++solved;
            EXPECT_LE(r.positionError, 1e-5) << "target " << k;
            EXPECT_LE(r.orientationError, 1e-4) << "target " << k;
            robot::forwardKinematics(model, kin, r.q);
            std::vector<LinkContact> contacts;
            lib.robot->distances(kin, 0.0, {}, contacts);
            for (const auto& c : contacts) {
                const bool fingerOnCube = c.otherLink < 0 && c.obstacle == kCubeKey &&
                                          model.link(c.link).name.contains(kFinger);
                if (fingerOnCube) continue;
                EXPECT_GE(c.distance, 0.0)
                    << "target " << k << ": " << model.link(c.link).name << " vs "
                    << (c.otherLink >= 0 ? model.link(c.otherLink).name
                                         : lib.robot->obstacleName(c.obstacle));
            }
            lib.robot->setConfiguration(r.q);
            EXPECT_FALSE(lib.robot->selfCollision()) << "target " << k;
            for (ObstacleKey key : lib.robot->collidingObstacles())
                EXPECT_EQ(key, kCubeKey)
                    << "target " << k << " touches " << lib.robot->obstacleName(key);
        } else {
            // A failure names what is in the way, with the best configuration on the pose.
            EXPECT_NE(r.status, IkStatus::Cancelled);
            if (r.status != IkStatus::NoSolution) {
                EXPECT_FALSE(r.collidingObstacles.empty());
            }
        }
        lib.cw.remove(cube);
    }
    std::printf("solved %d of %zu\n", solved, lib.targets.size());
    EXPECT_GE(solved, 2); // the check above is not vacuous
}

// The clearance phase alone (no penalty rounds) turns kinematic solutions that graze a
// shelf board into collision-free ones: with it more targets are solved than from the
// kinematic restarts only, on the same targets and the same number of attempts.
TEST(IkLibrary, ClearancePhaseClearsShelfBoards) {
    const std::uint64_t seed = 5;
    std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
    Library lib(10, seed);
    ASSERT_EQ(lib.targets.size(), 10u);
    auto solvedWith = [&](int clearanceSteps) {
        IkOptions o = wholeBody();
        o.penaltyRounds = 0;
        o.clearanceSteps = clearanceSteps;
        IkSolver solver(test::tiago(), o);
        core::Rng rng = core::Rng(seed).fork("ik");
        int solved = 0;
        for (const Target& t : lib.targets) {
            const collision::ObjectId cube = lib.addCube(t);
            solved += solver.solve(t.request, rng, lib.robot.get()).ok() ? 1 : 0;
            lib.cw.remove(cube);
        }
        return solved;
    };
    const int kinematicOnly = solvedWith(0);
    const int withClearance = solvedWith(12);
    std::printf("solved %d without, %d with the clearance phase\n", kinematicOnly, withClearance);
    EXPECT_GT(withClearance, kinematicOnly);
}
