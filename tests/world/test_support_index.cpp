// SPDX-License-Identifier: Apache-2.0
// The support index against the per-pair queries it replaces (a cross-check on random
// scenes), on deep stacks, and the floating-item check that uses it.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/rng.h"
#include "world/furniture.h"
#include "world/global_poses.h"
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

/// `n` boxes of 4 x 4 x 2 cm, each on the top of the one before (the first on `base`'s top),
/// their centres `lift` above the surface below (0.01: resting).
std::vector<EntityId> addStack(Scene& s, EntityId base, int n, double lift) {
    std::vector<EntityId> stack;
    EntityId below = base;
    for (int i = 0; i < n; ++i) {
        Entity e = box("b" + std::to_string(i), 0.04, 0.04, 0.02);
        e.kind = EntityKind::Item;
        e.parent = below;
        e.parentSurface = "top";
        e.local = Pose::fromXyz(0, 0, lift);
        if (auto top = topSurfaceOf(e)) e.surfaces.push_back(*top);
        below = *s.add(std::move(e));
        stack.push_back(below);
    }
    return stack;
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

/// The definition gapBelow had before the height-sorted walk: every surface under the item's
/// centre and every entity under its footprint, the smallest gap above -tolerance.
double bruteForceGapBelow(const Scene& scene, EntityId item, double tolerance) {
    const geometry::Aabb box = scene.worldAabb(item);
    if (box.empty()) return 0.0;
    double best = box.min.z();
    const Vector3d c = box.centre();
    for (const auto& ref : allSurfaces(scene)) {
        if (scene.isAncestor(item, ref.owner)) continue;
        const SupportSurface& sf = *scene.find(ref.owner)->surface(ref.surface);
        const Pose world_T_s = *scene.surfacePose(ref.owner, ref.surface);
        const Vector3d local = world_T_s.inverse() * c;
        if (std::abs(local.x()) > 0.5 * sf.sizeX || std::abs(local.y()) > 0.5 * sf.sizeY) continue;
        const double gap = box.min.z() - world_T_s.position.z();
        if (gap > -tolerance && gap < best) best = gap;
    }
    for (EntityId other : scene.ids()) {
        const geometry::Aabb b = scene.worldAabb(other);
        if (b.empty() || other == item || scene.isAncestor(item, other) ||
            scene.isAncestor(other, item))
            continue;
        const double ox = std::min(box.max.x(), b.max.x()) - std::max(box.min.x(), b.min.x());
        const double oy = std::min(box.max.y(), b.max.y()) - std::max(box.min.y(), b.min.y());
        if (ox <= 1e-6 || oy <= 1e-6) continue;
        const double gap = box.min.z() - b.max.z();
        if (gap > -tolerance && gap < best) best = gap;
    }
    return best;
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
        // Tolerances off the scenes' round sizes: at exactly 0.02 a gap sits on the boundary,
        // where the two ways of composing poses differ in the last bit.
        for (double tolerance : {1e-3, 0.0137})
            for (EntityId id : s.ids())
                EXPECT_NEAR(index.gapBelow(id, tolerance), bruteForceGapBelow(s, id, tolerance),
                            1e-12)
                    << "round " << round << ", " << s.find(id)->name;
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
    const std::vector<EntityId> stack = addStack(s, table, 3000, 0.01);
    const SupportIndex index(s);
    EXPECT_NEAR(index.pose(stack.back()).position.z(), tp.height + 0.02 * 2999 + 0.01, 1e-9);
    EXPECT_EQ(index.surfaceUnder(stack.front()), (SurfaceRef{table, "top"}));
    for (std::size_t i = 1; i < stack.size(); ++i)
        ASSERT_EQ(index.surfaceUnder(stack[i]), (SurfaceRef{stack[i - 1], "top"})) << i;
    EXPECT_TRUE(floatingItems(s).empty());
}

TEST(GlobalPoses, AgreesWithTheSceneWalksOnRandomTrees) {
    constexpr std::uint64_t kSeed = 23;
    std::printf("seed %llu\n", static_cast<unsigned long long>(kSeed));
    core::Rng rng(kSeed);
    for (int round = 0; round < 10; ++round) {
        Scene s;
        TableParams tp;
        std::vector<EntityId> all{*s.add(*makeTable(
            "table", tp, Pose::fromXyzYaw(rng.uniform(-1, 1), 0, 0, rng.uniform(-3, 3))))};
        for (int i = 0; i < 60; ++i) {
            Entity e = box("e" + std::to_string(i), 0.05, 0.04, 0.03);
            e.kind = EntityKind::Item;
            if (rng.uniform01() < 0.8) {
                e.parent = all[rng.below(all.size())];
                if (s.find(e.parent)->surface("top") && rng.uniform01() < 0.5)
                    e.parentSurface = "top";
            }
            e.local =
                Pose(Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 1)),
                     Eigen::Quaterniond(Eigen::AngleAxisd(
                         rng.uniform(-3, 3), Vector3d(rng.uniform(-1, 1), 1, 0.5).normalized())));
            if (auto top = topSurfaceOf(e)) e.surfaces.push_back(*top);
            all.push_back(*s.add(std::move(e)));
        }
        // Reparenting keeps the tree acyclic but puts children before their new parents in
        // entity order: the one-pass walk must not rely on that order.
        for (int k = 0; k < 10; ++k) {
            const EntityId a = all[rng.below(all.size())], b = all[rng.below(all.size())];
            if (!s.isAncestor(a, b)) {
                ASSERT_TRUE(s.reparent(a, b));
            }
        }
        const GlobalPoses poses(s);
        for (EntityId a : all) {
            const Pose p = poses(a), q = s.globalPose(a);
            EXPECT_LT((p.position - q.position).norm(), 1e-12) << round;
            EXPECT_LT(p.orientation.angularDistance(q.orientation), 1e-12) << round;
            const geometry::Aabb x = poses.worldAabb(a), y = s.worldAabb(a);
            EXPECT_LT((x.min - y.min).norm() + (x.max - y.max).norm(), 1e-12);
            EXPECT_EQ(poses.surface(a, "top").has_value(), s.surfacePose(a, "top").has_value());
            EXPECT_TRUE(poses.isAncestor(kWorld, a));
            EXPECT_FALSE(poses.isAncestor(a, kWorld));
            for (EntityId b : all)
                ASSERT_EQ(poses.isAncestor(a, b), s.isAncestor(a, b)) << round;
        }
        EXPECT_FALSE(poses.isAncestor(EntityId{9999}, all.front()));
        EXPECT_TRUE(poses(EntityId{9999}).position.isZero());
    }
}

// Every box of a deep stack a centimetre above the one below: each is floating, and the gap
// below each is found through the O(1) ancestor test (a walk per pair made this cubic:
// tamp check on 2,000 such boxes took 380 s).
TEST(FloatingItems, EveryBoxOfAFloatingStackIsReportedWithItsGap) {
    Scene s;
    TableParams tp;
    addStack(s, *s.add(*makeTable("table", tp, Pose::fromXyz(0, 0, 0))), 3000, 0.02);
    const auto floating = floatingItems(s);
    ASSERT_EQ(floating.size(), 3000u);
    for (const auto& f : floating)
        ASSERT_NEAR(f.gap, 0.01, 1e-9) << f.name;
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
