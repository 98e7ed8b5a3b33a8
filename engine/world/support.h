// SPDX-License-Identifier: Apache-2.0
#pragma once

// Support-surface queries (thesis 6.4.1): "is X resting on S" and "sample a free spot on S".

#include <optional>
#include <string>
#include <vector>

#include "core/rng.h"
#include "geometry/pose.h"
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

/// Items resting on nothing: not on the floor and on no support surface (within tolerance).
/// Used by `tamp check`.
struct FloatingItem {
    EntityId id{};
    std::string name;
    double gap = 0.0; ///< distance from the item's bottom down to the closest surface (m)
};
[[nodiscard]] std::vector<FloatingItem> floatingItems(const Scene& scene, double tolerance = 0.005);

} // namespace ts::world
