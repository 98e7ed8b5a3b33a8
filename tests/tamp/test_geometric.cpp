// SPDX-License-Identifier: Apache-2.0
// End to end: the loop with the real planner and the geometric executors on bundled worlds.
#include <gtest/gtest.h>

#if defined(TS_TAMP_HAVE_GEOMETRY) && defined(TS_TAMP_HAVE_PDDL_PLANNER)
#include "core/paths.h"
#include "robot/tiago.h"
#include "tamp/geometric_backend.h"
#include "tamp/loop.h"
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
    if (!f) GTEST_SKIP() << "worlds/tabletop.xml not found";
    const std::uint64_t seed = 1;
    std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
    auto backend = GeometricBackend::create(f->doc, f->model, seed);
    ASSERT_TRUE(backend) << backend.error().format();
    auto planner = makePddlPlanner();
    SolveOptions o;
    o.goal = parseGoal(f->doc.goals).value();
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
}

TEST(Geometric, SnapshotNamesEveryItemAndFurniturePiece) {
    auto f = load("tabletop.xml");
    if (!f) GTEST_SKIP() << "worlds/tabletop.xml not found";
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
    if (!f) GTEST_SKIP() << "worlds/tabletop.xml not found";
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
    if (!f) GTEST_SKIP() << "worlds/tabletop.xml not found";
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

} // namespace
} // namespace ts::tamp
#endif
