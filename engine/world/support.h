// SPDX-License-Identifier: Apache-2.0
#pragma once

// Support-surface queries (thesis 6.4.1): "is X resting on S" and "sample a free spot on S".

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/rng.h"
#include "geometry/pose.h"
#include "world/global_poses.h"
#include "world/scene.h"

namespace ts::world {

struct SurfaceRef {
    EntityId owner{};
    std::string surface; ///< name within the owner
    friend bool operator==(const SurfaceRef&, const SurfaceRef&) = default;
};

/// All support surfaces in the scene, in entity order.
[[nodiscard]] std::vector<SurfaceRef> allSurfaces(const Scene& scene);

struct RestingTolerance {
    double height = 0.005; ///< |bottom of the item − surface| allowed (m)
    double tilt = -1.0;    ///< max angle between item z and surface normal (rad); < 0: ignore
};

/// True when the item's lowest point lies on the surface's plane (within tolerance) and the
/// item's centre projects inside the surface rectangle.
[[nodiscard]] bool restingOn(const Scene& scene, EntityId item, const SurfaceRef& surface,
                             const RestingTolerance& tol = {});

/// The surface the item rests on, if any (the first in entity order; items' own surfaces are
/// considered too, for stacks).
[[nodiscard]] std::optional<SurfaceRef> surfaceUnder(const Scene& scene, EntityId item,
                                                     const RestingTolerance& tol = {});

/// World poses and bounds of every entity and the world frame of every support surface,
/// computed once in O(entities) (each pose from its parent's, so a stack of n boxes costs n,
/// not n² frame-tree walks), with the horizontal surfaces sorted by height. Queries over a
/// whole scene use it instead of walking the tree per (item, surface) pair. It describes the
/// scene as it was when built: rebuild after a change.
class SupportIndex {
public:
    explicit SupportIndex(const Scene& scene);

    struct Surface {
        SurfaceRef ref;
        const SupportSurface* surface = nullptr;
        geometry::Pose world_T_surface;
    };

    [[nodiscard]] const Scene& scene() const { return scene_; }
    /// world_T_entity (identity for unknown ids).
    [[nodiscard]] const geometry::Pose& pose(EntityId id) const;
    /// World bounds of the entity's shapes (empty for frames and unknown ids).
    [[nodiscard]] const geometry::Aabb& bounds(EntityId id) const;
    /// In entity order, then each entity's surface order.
    [[nodiscard]] const std::vector<Surface>& surfaces() const { return surfaces_; }

    /// Same rule and answer as surfaceUnder(scene, item, tol), in O(log surfaces + k) for the
    /// k surfaces at the item's height.
    [[nodiscard]] std::optional<SurfaceRef> surfaceUnder(EntityId item,
                                                         const RestingTolerance& tol = {}) const;
    /// Same as restingOn(scene, item, surface, tol) with the cached poses.
    [[nodiscard]] bool restingOn(EntityId item, const Surface& surface,
                                 const RestingTolerance& tol = {}) const;

    /// An entity (not the item, nor one of its descendants or ancestors) whose top the item
    /// stands on: the item's bounding-box bottom within `tolerance` of the other's top, with
    /// overlapping footprints. Catches what has no support surface, e.g. a lid on the walls
    /// of a box, an item leaning on a furniture part. The first in entity order.
    [[nodiscard]] std::optional<EntityId> entityUnder(EntityId item, double tolerance) const;

    /// Highest surface or entity top below the item's bottom, under the item's centre (for
    /// surfaces) or footprint (for entities): the item's bottom minus it, or the height of the
    /// item's bottom above the floor when nothing is below.
    [[nodiscard]] double gapBelow(EntityId item, double tolerance) const;

private:
    const Scene& scene_;
    GlobalPoses tree_;                                    ///< poses and O(1) ancestor tests
    std::unordered_map<std::uint32_t, std::size_t> slot_; ///< id → index in the arrays below
    std::vector<geometry::Pose> poses_;
    std::vector<geometry::Aabb> bounds_;
    std::vector<EntityId> ids_;
    std::vector<Surface> surfaces_;
    std::vector<std::pair<std::size_t, std::size_t>> surfaceRange_; ///< per slot: first, count
    std::vector<std::size_t> horizontal_; ///< indices of surfaces_ facing up, by height
    std::vector<std::size_t> tilted_;     ///< the others, always tested
    std::vector<std::size_t> byTop_;      ///< entity slots with shapes, by bounds max z
};

/// The footprint to place: a rectangle (sizeX × sizeY) or a disc (radius > 0), centred on the
/// item's origin in the surface plane. `height` is the item's extent above the surface.
struct Footprint {
    double sizeX = 0.05;
    double sizeY = 0.05;
    double radius = 0.0;         ///< > 0: disc instead of rectangle
    double height = 0.05;        ///< extent above the surface when resting (m)
    double originHeight = 0.025; ///< item origin above its lowest point (m): the pose's z
    double clearance = 0.01;     ///< min gap to other items on the surface (m)
};

/// The footprint of an entity from its shapes (bounding box in its own frame; a disc for a
/// single upright cylinder or sphere at the origin).
[[nodiscard]] Footprint footprintOf(const Entity& entity);

struct SampleOptions {
    int attempts = 100;
    bool randomYaw = true;
    double edgeMargin = 0.02; ///< keep the footprint this far inside the surface edges (m)
    EntityId ignore{};        ///< an entity not counted as an obstacle (the item being placed)
    /// > 0: only spots whose footprint comes within this distance of the margin line (a band
    /// along the edges, where a robot standing at the edge reaches without passing over other
    /// items); the edge is chosen with probability proportional to its length.
    double edgeBand = 0.0;
};

/// A pose in the surface frame (x, y, z = footprint.originHeight, a yaw about the surface
/// normal) where the footprint fits inside the rectangle (minus edgeMargin) and keeps
/// `clearance` from every other entity's bounds in the volume above the surface (tested on
/// bounding rectangles in the surface frame, so conservative). nullopt after `attempts`
/// failures or when the footprint cannot fit (too wide, or taller than the clearance).
[[nodiscard]] std::optional<geometry::Pose> sampleFreeSpot(core::Rng& rng, const Scene& scene,
                                                           const SurfaceRef& surface,
                                                           const Footprint& footprint,
                                                           const SampleOptions& options = {});

/// Height of the entity's origin above its lowest point when upright (for centred primitives,
/// half the height): the z to use in a surface frame so the entity rests on it.
[[nodiscard]] double restingOffset(const Entity& entity);

/// Items above the floor that rest neither on a support surface nor on the top of another
/// entity (a lid on the walls of a box is held up; bounding boxes decide the latter). Used by
/// `tamp check`.
struct FloatingItem {
    EntityId id{};
    std::string name;
    double gap = 0.0; ///< distance from the item's bottom down to the closest surface (m)
};
[[nodiscard]] std::vector<FloatingItem> floatingItems(const Scene& scene, double tolerance = 0.005);

} // namespace ts::world
