// SPDX-License-Identifier: Apache-2.0
// Reach every board (issue 17): items on a shelf board from 0.4 m to 1.3 m with 0.25 m
// clear above are fetched onto a table and placed back; an item out of reach is refused with
// a message naming the limit.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "core/paths.h"
#include "robot/tiago.h"
#include "tamp/geometric_backend.h"
#include "tamp/loop.h"
#include "tamp/reach_limits.h"
#include "tamp/solve_request.h"
#include "world/support.h"
#include "world/world_file.h"

namespace ts::tamp {
namespace {

// A one-board shelf facing the robot (board top at `board`, `clear` free above it, `depth`
// deep) with a 5 x 5 x 8 cm box on it, `behind` m behind the board's centre, and a jar on a
// table. Goal: the box onto the table and the jar onto the shelf.
std::string shelfWorld(double board, double clear, double depth = 0.4, double behind = 0.0) {
    char xml[2400];
    std::snprintf(xml, sizeof xml, R"(<world version="1" name="reach">
  <robot x="0" y="0" yaw="1.5708"/>
  <planner seed="1" time_budget="120" max_iterations="60"/>
  <shelf name="pantry">
    <size width="0.8" depth="%.3f" height="%.3f"/>
    <boards count="1" bottom="%.3f" spacing="0.35" thickness="0.02"/>
    <position x="0" y="1.4" z="0"/>
  </shelf>
  <table name="table">
    <size width="0.8" depth="0.6" height="0.72"/>
    <position x="1.4" y="0" z="0"/>
    <orientation yaw="1.5707963"/>
  </table>
  <object><name name="box_small"/><size x="0.05" y="0.05" z="0.08"/>
    <position x="0" y="%.3f" z="0.04"/><orientation x="0" y="0" z="0" w="1"/>
    <reference ref="pantry" surface="board-1"/><shape shape="box"/>
    <graspable graspable="true"/></object>
  <object><name name="jar"/><size radius="0.03" height="0.12"/>
    <position x="0" y="0" z="0.06"/><orientation x="0" y="0" z="0" w="1"/>
    <reference ref="table" surface="top"/><shape shape="cylinder"/>
    <graspable graspable="true"/></object>
  <goal>(attached_to box_small table)</goal>
  <goal>(attached_to jar pantry)</goal>
</world>)",
                  depth, board + clear + 0.02, board, behind);
    return xml;
}

struct ShelfRun {
    SolveResult result;
    std::unique_ptr<GeometricBackend> backend;
};

ShelfRun solveWorld(const std::string& xml, std::uint64_t seed) {
    auto doc = world::loadWorldFromString(xml, "reach.xml");
    EXPECT_TRUE(doc) << doc.error().format();
    auto model = robot::tiago::loadTiago();
    EXPECT_TRUE(model) << model.error().format();
    auto domain = loadTiagoDomain();
    EXPECT_TRUE(domain);
    if (!doc || !model || !domain) return {};
    auto backend = GeometricBackend::create(*doc, *model, seed);
    EXPECT_TRUE(backend) << backend.error().format();
    if (!backend) return {};
    auto planner = makePddlPlanner();
    SolveOptions o = solveOptions(*doc).value();
    o.seed = seed;
    o.timeoutSeconds = 120;
    ShelfRun run;
    run.result = solve(**backend, *planner, *domain, o);
    run.backend = std::move(*backend);
    return run;
}

class ReachEveryBoard : public ::testing::TestWithParam<double> {};

TEST_P(ReachEveryBoard, FetchesFromAndPlacesOntoTheBoard) {
    const double board = GetParam();
    for (std::uint64_t seed : {1u, 2u}) {
        SCOPED_TRACE("board " + std::to_string(board) + " m, seed " + std::to_string(seed));
        std::printf("board %.2f m, seed %llu\n", board, static_cast<unsigned long long>(seed));
        ShelfRun run = solveWorld(shelfWorld(board, 0.25), seed);
        ASSERT_TRUE(run.backend);
        ASSERT_EQ(run.result.status, SolveStatus::Solved) << run.result.message;
        const world::Scene& scene = run.backend->scene();
        auto box = scene.idOf("box_small"), jar = scene.idOf("jar");
        auto table = scene.idOf("table"), pantry = scene.idOf("pantry");
        ASSERT_TRUE(box && jar && table && pantry);
        EXPECT_TRUE(world::restingOn(scene, *box, {*table, "top"}, {0.01, -1.0}));
        EXPECT_TRUE(world::restingOn(scene, *jar, {*pantry, "board-1"}, {0.01, -1.0}));
    }
}

INSTANTIATE_TEST_SUITE_P(Heights, ReachEveryBoard,
                         ::testing::Values(0.40, 0.55, 0.70, 0.85, 1.00, 1.15, 1.30),
                         [](const auto& p) {
                             return "board_" + std::to_string(int(p.param * 100 + 0.5)) + "cm";
                         });

// The user's kitchen: the small box in the middle of the top board (1.20 m, 0.28 m clear).
TEST(ReachEveryBoard, KitchenWorldSolves) {
    std::string path = core::findDataFile("worlds/kitchen.xml");
    ASSERT_FALSE(path.empty());
    auto doc = world::loadWorld(path);
    ASSERT_TRUE(doc) << doc.error().format();
    const std::string xml = world::saveWorldToString(*doc);
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        std::printf("seed %llu\n", static_cast<unsigned long long>(seed));
        ShelfRun run = solveWorld(xml, seed);
        ASSERT_TRUE(run.backend);
        EXPECT_EQ(run.result.status, SolveStatus::Solved)
            << "seed " << seed << ": " << run.result.message;
    }
}

// A board at 1.8 m: above what the wrist reaches with the torso up. The loop proves it
// before planning, and the message names the limit.
TEST(ReachEveryBoard, TooHighIsUnsolvableAndSaysHeight) {
    ShelfRun run = solveWorld(shelfWorld(1.8, 0.3), 1);
    ASSERT_TRUE(run.backend);
    EXPECT_EQ(run.result.status, SolveStatus::Unsolvable) << run.result.message;
    EXPECT_NE(run.result.message.find("box_small is out of the TIAGo's reach (height)"),
              std::string::npos)
        << run.result.message;
}

// The reach limits on their own, for each limit: provable ones for a high board and a very
// deep one and a gap too low for the hand; nothing for the kitchen's top board.
TEST(ReachLimits, NameTheLimitThatStopsEveryGrasp) {
    auto limitOf = [](const std::string& xml, ReachGrade grade) -> std::optional<ReachVerdict> {
        auto doc = world::loadWorldFromString(xml, "reach.xml");
        EXPECT_TRUE(doc) << doc.error().format();
        if (!doc) return std::nullopt;
        auto box = doc->scene.idOf("box_small");
        EXPECT_TRUE(box);
        if (!box) return std::nullopt;
        return reachLimit(doc->scene, *box, {}, grade);
    };
    EXPECT_FALSE(limitOf(shelfWorld(1.20, 0.28), ReachGrade::Provable));
    EXPECT_FALSE(limitOf(shelfWorld(1.20, 0.28), ReachGrade::Practical));
    auto high = limitOf(shelfWorld(1.8, 0.3), ReachGrade::Provable);
    ASSERT_TRUE(high);
    EXPECT_EQ(high->limit, ReachLimit::Height) << high->message;
    // 1.5 m deep, the box 1.4 m behind the open front: beyond the arm even from the edge.
    auto deep = limitOf(shelfWorld(1.0, 0.3, 1.5, 0.69), ReachGrade::Provable);
    ASSERT_TRUE(deep);
    EXPECT_EQ(deep->limit, ReachLimit::Depth) << deep->message;
    // 0.7 m deep, the box at the back: the IK's practical limit, not a proof.
    EXPECT_FALSE(limitOf(shelfWorld(1.0, 0.3, 0.7, 0.3), ReachGrade::Provable));
    auto back = limitOf(shelfWorld(1.0, 0.3, 0.7, 0.3), ReachGrade::Practical);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->limit, ReachLimit::Depth) << back->message;
    // A 5 cm cube 0.22 m behind the front: grasped that low, the wrist cannot pass the edge.
    {
        std::string cube = shelfWorld(1.0, 0.3, 0.4, 0.05);
        const std::string tall = R"(<size x="0.05" y="0.05" z="0.08"/>
    <position x="0" y="0.050" z="0.04"/>)";
        auto at = cube.find(tall);
        ASSERT_NE(at, std::string::npos);
        cube.replace(at, tall.size(), R"(<size x="0.05" y="0.05" z="0.05"/>
    <position x="0" y="0.050" z="0.025"/>)");
        auto low = limitOf(cube, ReachGrade::Practical);
        ASSERT_TRUE(low);
        EXPECT_EQ(low->limit, ReachLimit::Depth) << low->message;
        EXPECT_FALSE(limitOf(shelfWorld(1.0, 0.3, 0.4, 0.05), ReachGrade::Practical));
    }
    // 7 cm above the board: the hand does not fit beside the item (and not over it).
    auto low = limitOf(shelfWorld(1.0, 0.07), ReachGrade::Provable);
    ASSERT_TRUE(low);
    EXPECT_EQ(low->limit, ReachLimit::Clearance) << low->message;
}

} // namespace
} // namespace ts::tamp
