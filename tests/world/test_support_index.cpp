// SPDX-License-Identifier: Apache-2.0
// The support index against the per-pair queries it replaces (a cross-check on random
// scenes), on deep stacks, and the floating-item check that uses it.
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "world/furniture.h"
#include "world/support.h"
#include "world/world_file.h"

namespace ts::world {
namespace {

using Eigen::Vector3d;
using geometry::Pose;

Entity box(const std::string& name, double sx, double sy, double sz) {
    Entity e;
    e.name = name;
    e.shapes.push_back({geometry::Box{Vector3d(sx, sy, sz)}, {}, {}});
    return e;
}

/// The definition surfaceUnder had before the index: the parent surface when it holds,
/// else the first surface in entity order the item rests on.
std::optional<SurfaceRef> bruteForceSurfaceUnder(const Scene& scene, EntityId item,
                                                 const RestingTolerance& tol) {
    const Entity* e = scene.find(item);
    if (!e) return std::nullopt;
    if (!e->parentSurface.empty()) {
        const SurfaceRef parentRef{e->parent, e->parentSurface};
        if (restingOn(scene, item, parentRef, tol)) return parentRef;
    }
    for (const auto& ref : allSurfaces(scene)) {
        if (scene.isAncestor(item, ref.owner)) continue;
        if (restingOn(scene, item, ref, tol)) return ref;
    }
    return std::nullopt;
}

TEST(SupportIndex, AgreesWithThePerPairQueriesOnRandomScenes) {
    constexpr std::uint64_t kSeed = 19;
    std::printf("seed %llu\n", static_cast<unsigned long long>(kSeed));
    core::Rng rng(kSeed);
    for (int round = 0; round < 20; ++round) {
        Scene s;
        std::vector<EntityId> supports;
        for (int t = 0; t < 3; ++t) {
            TableParams tp;
            tp.height = rng.uniform(0.4, 0.9);
            supports.push_back(*s.add(
                *makeTable("table-" + std::to_string(t), tp,
                           Pose::fromXyzYaw(2.0 * t, rng.uniform(-1, 1), 0, rng.uniform(-3, 3)))));
        }
        // Items: on a table top or on an earlier item, some resting, some a little above,
        // some turned on their side.
        std::vector<EntityId> items;
        for (int i = 0; i < 40; ++i) {
            Entity e = box("item-" + std::to_string(i), 0.05, 0.04, 0.03);
            e.kind = EntityKind::Item;
            const bool onItem = !items.empty() && rng.uniform01() < 0.5;
            const EntityId parent =
                onItem ? items[rng.below(items.size())] : supports[rng.below(supports.size())];
            e.parent = parent;
            if (!onItem) e.parentSurface = "top";
            const double lift = rng.uniform01() < 0.3 ? rng.uniform(0.0, 0.02) : 0.0;
            const bool side = rng.uniform01() < 0.2;
            const double half = side ? 0.025 : 0.015;
            // An item's frame is its centre; on an item, stand on its top (0.015 above).
            const double z = (onItem ? 0.015 : 0.0) + half + lift;
            e.local = Pose(Vector3d(rng.uniform(-0.3, 0.3) * (onItem ? 0.1 : 1.0),
                                    rng.uniform(-0.2, 0.2) * (onItem ? 0.1 : 1.0), z),
                           side ? Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitY()))
                                : Eigen::Quaterniond::Identity());
            if (auto top = topSurfaceOf(e)) e.surfaces.push_back(*top);
            items.push_back(*s.add(std::move(e)));
        }
        const SupportIndex index(s);
        for (const RestingTolerance tol : {RestingTolerance{}, RestingTolerance{0.02, -1.0}})
            for (EntityId id : s.ids()) {
                EXPECT_EQ(index.surfaceUnder(id, tol), bruteForceSurfaceUnder(s, id, tol))
                    << "round " << round << ", " << s.find(id)->name;
                EXPECT_EQ(surfaceUnder(s, id, tol), bruteForceSurfaceUnder(s, id, tol));
                const Pose a = index.pose(id), b = s.globalPose(id);
                EXPECT_LT((a.position - b.position).norm(), 1e-12);
                EXPECT_LT(a.orientation.angularDistance(b.orientation), 1e-12);
            }
    }
}

TEST(SupportIndex, ADeepStackIsIndexedInOnePass) {
    Scene s;
    TableParams tp;
    const EntityId table = *s.add(*makeTable("table", tp, Pose::fromXyz(0, 0, 0)));
    EntityId below = table;
    std::vector<EntityId> stack;
    for (int i = 0; i < 3000; ++i) {
        Entity e = box("b" + std::to_string(i), 0.04, 0.04, 0.02);
        e.kind = EntityKind::Item;
        e.parent = below;
        e.parentSurface = "top";
        e.local = Pose::fromXyz(0, 0, 0.01);
        if (auto top = topSurfaceOf(e)) e.surfaces.push_back(*top);
        below = *s.add(std::move(e));
        stack.push_back(below);
    }
    const SupportIndex index(s);
    EXPECT_NEAR(index.pose(stack.back()).position.z(), tp.height + 0.02 * 2999 + 0.01, 1e-9);
    EXPECT_EQ(index.surfaceUnder(stack.front()), (SurfaceRef{table, "top"}));
    for (std::size_t i = 1; i < stack.size(); ++i)
        ASSERT_EQ(index.surfaceUnder(stack[i]), (SurfaceRef{stack[i - 1], "top"})) << i;
    EXPECT_TRUE(floatingItems(s).empty());
}

TEST(FloatingItems, ALidOnTheWallsOfABoxRestsOnThem) {
    Scene s;
    auto furniture = [&](Entity e, double x, double y, double z) {
        e.kind = EntityKind::Furniture;
        e.local = Pose::fromXyz(x, y, z);
        return *s.add(std::move(e));
    };
    // An open box 0.2 x 0.2 x 0.1 m: walls only, no support surfaces anywhere.
    furniture(box("wall_w", 0.01, 0.2, 0.1), -0.095, 0, 0.05);
    furniture(box("wall_e", 0.01, 0.2, 0.1), 0.095, 0, 0.05);
    furniture(box("wall_s", 0.18, 0.01, 0.1), 0, -0.095, 0.05);
    furniture(box("wall_n", 0.18, 0.01, 0.1), 0, 0.095, 0.05);
    Entity lid = box("lid", 0.2, 0.2, 0.01);
    lid.kind = EntityKind::Item;
    lid.graspable = true;
    lid.local = Pose::fromXyz(0, 0, 0.105);
    const EntityId id = *s.add(std::move(lid));
    EXPECT_TRUE(floatingItems(s).empty()) << floatingItems(s).front().gap;
    EXPECT_TRUE(SupportIndex(s).entityUnder(id, 0.005).has_value());
    // 3 cm higher it floats, 30 mm above the walls' tops (not 130 mm above the floor).
    ASSERT_TRUE(s.setLocalPose(id, Pose::fromXyz(0, 0, 0.135)));
    const auto floating = floatingItems(s);
    ASSERT_EQ(floating.size(), 1u);
    EXPECT_EQ(floating.front().name, "lid");
    EXPECT_NEAR(floating.front().gap, 0.03, 1e-9);
    // Beside the box, touching a wall only along an edge: not held up by it.
    ASSERT_TRUE(s.setLocalPose(id, Pose::fromXyz(0.2, 0, 0.105)));
    EXPECT_EQ(floatingItems(s).size(), 1u);
}

} // namespace
} // namespace ts::world
