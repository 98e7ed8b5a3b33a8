// SPDX-License-Identifier: Apache-2.0
// End to end: the loop with the real planner and the geometric executors on bundled worlds.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/paths.h"
#include "robot/tiago.h"
#include "tamp/geometric_backend.h"
#include "tamp/loop.h"
#include "tamp/replay.h"
#include "tamp/solve_request.h"
#include "world/support.h"
#include "world/world_file.h"

namespace ts::tamp {
namespace {

struct Fixture {
    world::WorldDocument doc;
    robot::RobotModelPtr model;
    std::string domain;
};

std::optional<Fixture> load(const std::string& name) {
    std::string path = core::findDataFile("worlds/" + name);
    if (path.empty()) return std::nullopt;
    auto doc = world::loadWorld(path);
    EXPECT_TRUE(doc) << doc.error().format();
    auto model = robot::tiago::loadTiago();
    EXPECT_TRUE(model) << model.error().format();
    auto domain = loadTiagoDomain();
    EXPECT_TRUE(domain);
    if (!doc || !model || !domain) return std::nullopt;
    return Fixture{std::move(*doc), *model, *domain};
}

TEST(Geometric, TabletopSolvesWithItsStoredGoal) {
    auto f = load("tabletop.xml");
    ASSERT_TRUE(f);
    const std::uint64_t seed = 1;
    std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
    auto backend = GeometricBackend::create(f->doc, f->model, seed);
    ASSERT_TRUE(backend) << backend.error().format();
    auto planner = makePddlPlanner();
    SolveOptions o = solveOptions(f->doc).value();
    o.seed = seed;
    o.timeoutSeconds = 120;
    auto r = solve(**backend, *planner, f->domain, o,
                   [](const Event& e) { std::printf("%s\n", describe(e).c_str()); });
    ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
    // In geometry: the cylinder rests on table-2.
    const world::Scene& scene = (*backend)->scene();
    auto cyl = scene.idOf("cylinder1");
    auto t2 = scene.idOf("table-2");
    ASSERT_TRUE(cyl && t2);
    EXPECT_TRUE(world::restingOn(scene, *cyl, {*t2, "top"}, {0.01, -1.0}));
    EXPECT_TRUE((*backend)->checkGoal(o.goal).ok);
    EXPECT_FALSE(r.record.trajectories.empty());
    EXPECT_GT(r.record.totals.trajectoryDuration, 0.0);
    // The replay of the record ends in the backend's world: every entity's parent, surface
    // and pose.
    const ReplayState end =
        replayAt(r.record, f->doc.scene, f->doc.robot, f->model.get(), recordEnd(r.record));
    EXPECT_EQ(end.unknownItems, 0);
    EXPECT_FALSE(end.moved.empty());
    EXPECT_TRUE(end.held.empty());
    ASSERT_EQ(end.scene.size(), scene.size());
    scene.forEach([&](const world::Entity& e) {
        SCOPED_TRACE(e.name);
        const world::Entity* replayed = end.scene.find(e.id);
        ASSERT_NE(replayed, nullptr);
        EXPECT_EQ(replayed->parent, e.parent);
        EXPECT_EQ(replayed->parentSurface, e.parentSurface);
        EXPECT_TRUE(end.scene.globalPose(e.id).isApprox(scene.globalPose(e.id), 1e-6));
    });
}

/// The torso (first arm joint) at time t, linearly between the samples.
double torsoAt(const JointTrajectory& arm, double t) {
    if (arm.times.empty()) return std::nan("");
    if (t <= arm.times.front()) return arm.points.front()[0];
    for (std::size_t i = 1; i < arm.times.size(); ++i)
        if (t <= arm.times[i]) {
            const double s = (t - arm.times[i - 1]) / (arm.times[i] - arm.times[i - 1]);
            return arm.points[i - 1][0] + s * (arm.points[i][0] - arm.points[i - 1][0]);
        }
    return arm.points.back()[0];
}

// The torso is the slow joint (0.07 m/s): the executors keep its height in the carrying
// posture instead of going back to the named one, and move it towards the next grasp while
// the base drives.
TEST(Geometric, TheTorsoKeepsItsHeightWhileCarryingAndMovesWhileTheBaseDrives) {
    auto f = load("tabletop.xml");
    ASSERT_TRUE(f);
    auto backend = GeometricBackend::create(f->doc, f->model, 1);
    ASSERT_TRUE(backend) << backend.error().format();
    auto planner = makePddlPlanner();
    SolveOptions o = solveOptions(f->doc).value();
    o.seed = 1;
    o.timeoutSeconds = 120;
    const auto r = solve(**backend, *planner, f->domain, o, {});
    ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
    const double named = f->model->namedConfiguration("carry_high").value()[robot::tiago::kTorso];
    int movedWhileDriving = 0, keptAfterPick = 0, picks = 0;
    for (const ActionTrajectory& a : r.record.trajectories) {
        SCOPED_TRACE(a.action);
        for (std::size_t i = 1; i < a.arm.times.size(); ++i)
            EXPECT_GT(a.arm.times[i], a.arm.times[i - 1]);
        if (a.base.times.size() >= 2 && !a.arm.empty()) {
            const double t0 = a.base.times.front(), t1 = a.base.times.back();
            if (std::abs(torsoAt(a.arm, t1) - torsoAt(a.arm, t0)) > 0.01) ++movedWhileDriving;
        }
        if (a.action.starts_with("(pick") && !a.attachments.empty() && !a.arm.empty()) {
            ++picks;
            const double atGrasp = torsoAt(a.arm, a.attachments.front().time);
            const double carried = a.arm.points.back()[0];
            if (std::abs(atGrasp - named) > 0.005 && std::abs(carried - atGrasp) < 1e-9)
                ++keptAfterPick;
        }
    }
    EXPECT_GT(picks, 0);
    EXPECT_GT(keptAfterPick, 0);
    EXPECT_GT(movedWhileDriving, 0);
    ASSERT_TRUE(r.record.metrics);
    EXPECT_LE(r.record.metrics->bound, r.record.metrics->duration + 1e-9);
}

TEST(Geometric, SnapshotNamesEveryItemAndFurniturePiece) {
    auto f = load("tabletop.xml");
    ASSERT_TRUE(f);
    auto backend = GeometricBackend::create(f->doc, f->model, 1);
    ASSERT_TRUE(backend);
    auto s = buildSymbolicState((*backend)->snapshot());
    ASSERT_TRUE(s) << s.error().format();
    EXPECT_TRUE(s->holds({"attached_to", {"cylinder1", "table-1"}}));
    EXPECT_TRUE(s->holds({"graspable", {"cube1"}}));
    EXPECT_FALSE(s->isGraspable("table-2"));
    EXPECT_TRUE(s->isSupport("table-2"));
}

TEST(Geometric, SampledPosesAreFreeAndOnTheSurface) {
    auto f = load("tabletop.xml");
    ASSERT_TRUE(f);
    auto backend = GeometricBackend::create(f->doc, f->model, 1);
    ASSERT_TRUE(backend);
    core::Rng rng(42);
    std::printf("seed 42\n");
    for (int i = 0; i < 5; ++i) {
        auto p = (*backend)->samplePlacePosition("cube1", "table-2", {}, rng);
        ASSERT_TRUE(p);
        EXPECT_NEAR(p->position.z, 0.72 + 0.025, 0.01);
        EXPECT_NEAR(p->position.x, 0.0, 0.31);
        EXPECT_NEAR(p->position.y, 1.5, 0.41);
        auto b = (*backend)->sampleBasePose("table-2", rng);
        ASSERT_TRUE(b);
        EXPECT_GT(std::hypot(b->x - 0.0, b->y - 1.5), 0.3);
    }
}

TEST(Geometric, PlacePositionsKeepRoomForTheFingersAndHugAnOpenEdge) {
    auto f = load("tabletop.xml");
    ASSERT_TRUE(f);
    auto backend = GeometricBackend::create(f->doc, f->model, 1);
    ASSERT_TRUE(backend);
    const std::uint64_t seed = 5;
    std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
    core::Rng rng(seed);
    // table-1 (0.8 x 0.6 at x = 1) holds cube1, cylinder1 and sphere1.
    std::vector<Vec3> reserved;
    for (const auto& it : (*backend)->snapshot().items)
        if (it.reference == "table-1") reserved.push_back(it.position);
    for (int i = 0; i < 4; ++i) {
        auto p = (*backend)->samplePlacePosition("cube1", "table-1", reserved, rng);
        ASSERT_TRUE(p) << i;
        for (const auto& v : reserved)
            EXPECT_GE(std::max(std::abs(v.x - p->position.x), std::abs(v.y - p->position.y)),
                      0.05 + 0.11 - 1e-9)
                << i;
        // Within a comfortable reach of some edge (all four are open here).
        const double gap =
            std::min({0.4 - std::abs(p->position.x - 1.0), 0.3 - std::abs(p->position.y)});
        EXPECT_LT(gap, 0.16) << i;
        reserved.push_back(p->position);
    }
}

// A pin the robot reaches: solved, and the cube stands at the pin within 1 cm / 5 degrees
// (the yaw compared modulo a quarter turn: the cube looks the same).
TEST(Geometric, PinnedTabletopEndsAtThePin) {
    auto f = load("tabletop-pinned.xml");
    ASSERT_TRUE(f);
    ASSERT_EQ(f->doc.goals.size(), 1u);
    ASSERT_TRUE(f->doc.goals.front().pin);
    const std::uint64_t seed = 1;
    std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
    auto backend = GeometricBackend::create(f->doc, f->model, seed);
    ASSERT_TRUE(backend) << backend.error().format();
    auto planner = makePddlPlanner();
    SolveOptions o = solveOptions(f->doc).value();
    ASSERT_EQ(o.pins.size(), 1u);
    o.seed = seed;
    o.timeoutSeconds = 120;
    auto r = solve(**backend, *planner, f->domain, o,
                   [](const Event& e) { std::printf("%s\n", describe(e).c_str()); });
    ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
    const auto want = world::pinnedPose(f->doc.scene, f->doc.goals.front().item(),
                                        f->doc.goals.front().owner(), *f->doc.goals.front().pin);
    ASSERT_TRUE(want);
    const world::Scene& scene = (*backend)->scene();
    const auto cube = scene.idOf("cube1");
    ASSERT_TRUE(cube);
    const geometry::Pose got = scene.globalPose(*cube);
    const double d = (got.position - want->position).norm();
    const double turn = std::abs(std::remainder(got.yaw() - want->yaw(), std::numbers::pi / 2));
    std::printf("cube1 ends %.4f m and %.2f deg from its pin\n", d, turn * 180 / std::numbers::pi);
    EXPECT_LT(d, kPinPositionTolerance);
    EXPECT_LT(turn, kPinYawTolerance);
    EXPECT_TRUE(world::restingOn(scene, *cube, {*scene.idOf("table-2"), "top"}, {0.01, -1.0}));
    // The plan placed it at the pin's position object.
    bool placedAtPin = false;
    for (const auto& a : r.record.executedPlan)
        placedAtPin |= a.starts_with("(place cube1 table-2 robot pinned_cube1_pos");
    EXPECT_TRUE(placedAtPin);
}

// cylinder1 stands where cube1 is pinned: the place hits it, the block is learned, the
// cylinder is moved away and the cube placed at the pin (about 2 s on an idle machine).
TEST(Geometric, AnItemOnThePinIsMovedAway) {
    auto f = load("tabletop-pinned.xml");
    ASSERT_TRUE(f);
    world::Scene& scene0 = f->doc.scene;
    const auto cyl = scene0.idOf("cylinder1");
    const auto t2 = scene0.idOf("table-2");
    ASSERT_TRUE(cyl && t2);
    ASSERT_TRUE(scene0.reparent(*cyl, *t2, "top"));
    ASSERT_TRUE(scene0.setLocalPose(*cyl, geometry::Pose::fromXyz(-0.2, 0.1, 0.075)));
    const std::uint64_t seed = 1;
    std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
    auto backend = GeometricBackend::create(f->doc, f->model, seed);
    ASSERT_TRUE(backend) << backend.error().format();
    auto planner = makePddlPlanner();
    SolveOptions o = solveOptions(f->doc).value();
    o.seed = seed;
    o.timeoutSeconds = 120;
    auto r = solve(**backend, *planner, f->domain, o,
                   [](const Event& e) { std::printf("%s\n", describe(e).c_str()); });
    ASSERT_EQ(r.status, SolveStatus::Solved) << r.message;
    bool learnedBlock = false;
    for (const auto& it : r.record.iterations)
        for (const auto& l : it.learned)
            learnedBlock |= l.starts_with("(block cylinder1 cube1 ");
    EXPECT_TRUE(learnedBlock);
    const auto want = world::pinnedPose(f->doc.scene, f->doc.goals.front().item(),
                                        f->doc.goals.front().owner(), *f->doc.goals.front().pin);
    ASSERT_TRUE(want);
    const world::Scene& scene = (*backend)->scene();
    EXPECT_LT((scene.globalPose(*scene.idOf("cube1")).position - want->position).norm(),
              kPinPositionTolerance);
    EXPECT_GT((scene.globalPose(*scene.idOf("cylinder1")).position - want->position).norm(), 0.05);
}

// A pin off the surface or inside something the robot cannot move ends at once as bad input.
TEST(Geometric, PinsOffTheSurfaceOrInsideFurnitureAreRefused) {
    auto f = load("tabletop.xml");
    ASSERT_TRUE(f);
    // A fixed (non-graspable) box on table-2.
    world::Entity lamp;
    lamp.name = "lamp";
    lamp.kind = world::EntityKind::Item;
    lamp.graspable = false;
    lamp.shapes.push_back({geometry::Box{Eigen::Vector3d(0.1, 0.1, 0.3)}, {}, "body"});
    lamp.parent = *f->doc.scene.idOf("table-2");
    lamp.parentSurface = "top";
    lamp.local = geometry::Pose::fromXyzYaw(0.2, 0.1, 0.15, 0.0);
    ASSERT_TRUE(f->doc.scene.add(lamp));
    auto backend = GeometricBackend::create(f->doc, f->model, 1);
    ASSERT_TRUE(backend);
    auto planner = makePddlPlanner();
    for (const auto& [pin, why] : std::vector<std::pair<world::GoalPin, std::string>>{
             {{"top", 0.5, 0.0, 0.0}, "overhangs the edge"},
             {{"top", 0.2, 0.1, 0.0}, "inside lamp"},
             {{"board-2", 0.0, 0.0, 0.0}, "no support surface 'board-2'"}}) {
        SolveOptions o;
        o.goal = {{"attached_to", {"cube1", "table-2"}}};
        o.pins = {{"cube1", pin}};
        o.timeoutSeconds = 30;
        auto r = solve(**backend, *planner, f->domain, o);
        EXPECT_EQ(r.status, SolveStatus::Failed);
        EXPECT_EQ(r.errorCode, core::ErrorCode::BadInput);
        EXPECT_NE(r.message.find("the pinned placement of cube1 on table-2 is refused"),
                  std::string::npos)
            << r.message;
        EXPECT_NE(r.message.find(why), std::string::npos) << r.message;
        EXPECT_TRUE(r.record.iterations.empty());
    }
    // A pin where a graspable item stands is accepted (the planner moves the item).
    auto ok = (*backend)->resolvePin("cube1", "table-1", {"top", 0.05, 0.0, 0.0});
    ASSERT_TRUE(ok) << ok.error().format();
    EXPECT_NEAR(ok->position.x, 1.05, 1e-9);
    EXPECT_NEAR(ok->position.z, 0.72 + 0.025, 1e-9);
    EXPECT_EQ(ok->pinnedFor, "cube1");
}

} // namespace
} // namespace ts::tamp
