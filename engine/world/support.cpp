// SPDX-License-Identifier: Apache-2.0
#include "world/support.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ts::world {

namespace {

// Lowest point of the entity's shapes along -normal, as height in the surface frame.
double lowestHeight(const Scene& scene, const Entity& e, const geometry::Pose& world_T_s) {
    const geometry::Pose s_T_e = world_T_s.inverse() * scene.globalPose(e.id);
    double lowest = std::numeric_limits<double>::infinity();
    for (const auto& shape : e.shapes) {
        const geometry::Pose s_T_shape = s_T_e * shape.entity_T_shape;
        const Eigen::Vector3d down = s_T_shape.orientation.conjugate() * Eigen::Vector3d(0, 0, -1);
        const Eigen::Vector3d p = s_T_shape * geometry::supportPoint(shape.shape, down);
        lowest = std::min(lowest, p.z());
    }
    return lowest;
}

geometry::Aabb localAabb(const Entity& e) {
    geometry::Aabb box;
    for (const auto& s : e.shapes)
        box.extend(geometry::shapeAabb(s.shape, s.entity_T_shape));
    return box;
}

// Bounds of a world-frame box expressed in another frame (AABB of the 8 transformed corners).
geometry::Aabb boxInFrame(const geometry::Aabb& world, const geometry::Pose& frame_T_world) {
    geometry::Aabb out;
    for (int i = 0; i < 8; ++i) {
        const Eigen::Vector3d c((i & 1) ? world.max.x() : world.min.x(),
                                (i & 2) ? world.max.y() : world.min.y(),
                                (i & 4) ? world.max.z() : world.min.z());
        out.extend(frame_T_world * c);
    }
    return out;
}

} // namespace

std::vector<SurfaceRef> allSurfaces(const Scene& scene) {
    std::vector<SurfaceRef> out;
    scene.forEach([&](const Entity& e) {
        for (const auto& s : e.surfaces)
            out.push_back({e.id, s.name});
    });
    return out;
}

bool restingOn(const Scene& scene, EntityId item, const SurfaceRef& ref,
               const RestingTolerance& tol) {
    const Entity* e = scene.find(item);
    const Entity* owner = scene.find(ref.owner);
    if (!e || !owner || e->shapes.empty() || item == ref.owner) return false;
    const SupportSurface* s = owner->surface(ref.surface);
    if (!s) return false;
    const geometry::Pose world_T_s = scene.globalPose(ref.owner) * s->entity_T_surface;
    if (std::abs(lowestHeight(scene, *e, world_T_s)) > tol.height) return false;
    const geometry::Aabb local = localAabb(*e);
    const Eigen::Vector3d centre = world_T_s.inverse() * (scene.globalPose(item) * local.centre());
    if (std::abs(centre.x()) > 0.5 * s->sizeX || std::abs(centre.y()) > 0.5 * s->sizeY)
        return false;
    if (tol.tilt >= 0.0) {
        const Eigen::Vector3d up = world_T_s.rotate(Eigen::Vector3d::UnitZ());
        const Eigen::Vector3d itemUp = scene.globalPose(item).rotate(Eigen::Vector3d::UnitZ());
        if (std::acos(std::clamp(up.dot(itemUp), -1.0, 1.0)) > tol.tilt) return false;
    }
    return true;
}

std::optional<SurfaceRef> surfaceUnder(const Scene& scene, EntityId item,
                                       const RestingTolerance& tol) {
    const Entity* e = scene.find(item);
    if (!e) return std::nullopt;
    // The surface the item is attached to wins when it holds.
    if (!e->parentSurface.empty()) {
        SurfaceRef parentRef{e->parent, e->parentSurface};
        if (restingOn(scene, item, parentRef, tol)) return parentRef;
    }
    for (const auto& ref : allSurfaces(scene)) {
        if (scene.isAncestor(item, ref.owner)) continue;
        if (restingOn(scene, item, ref, tol)) return ref;
    }
    return std::nullopt;
}

Footprint footprintOf(const Entity& e) {
    Footprint f;
    const geometry::Aabb box = localAabb(e);
    if (box.empty()) return f;
    const Eigen::Vector3d size = box.size();
    f.sizeX = size.x();
    f.sizeY = size.y();
    f.height = size.z();
    f.originHeight = -box.min.z();
    if (e.shapes.size() == 1) {
        const auto& s = e.shapes.front();
        const bool upright =
            std::abs((s.entity_T_shape.orientation * Eigen::Vector3d::UnitZ()).z()) > 1.0 - 1e-9;
        const bool centred = s.entity_T_shape.position.head<2>().norm() < 1e-12;
        if (centred && upright) {
            if (const auto* c = std::get_if<geometry::Cylinder>(&s.shape)) f.radius = c->radius;
            if (const auto* c = std::get_if<geometry::Capsule>(&s.shape)) f.radius = c->radius;
        }
        if (centred)
            if (const auto* sp = std::get_if<geometry::Sphere>(&s.shape)) f.radius = sp->radius;
    }
    return f;
}

double restingOffset(const Entity& e) {
    const geometry::Aabb box = localAabb(e);
    return box.empty() ? 0.0 : -box.min.z();
}

std::optional<geometry::Pose> sampleFreeSpot(core::Rng& rng, const Scene& scene,
                                             const SurfaceRef& ref, const Footprint& fp,
                                             const SampleOptions& options) {
    const Entity* owner = scene.find(ref.owner);
    if (!owner) return std::nullopt;
    const SupportSurface* s = owner->surface(ref.surface);
    if (!s) return std::nullopt;
    if (s->clearance > 0.0 && fp.height > s->clearance) return std::nullopt;
    const geometry::Pose world_T_s = scene.globalPose(ref.owner) * s->entity_T_surface;
    const geometry::Pose s_T_world = world_T_s.inverse();

    // Obstacles: bounding rectangles (surface frame) of entities in the slab above the surface.
    struct Rect {
        double x0, y0, x1, y1;
    };
    std::vector<Rect> obstacles;
    const double slabTop = fp.height + 0.01;
    scene.forEach([&](const Entity& e) {
        if (e.id == ref.owner || e.shapes.empty()) return;
        if (options.ignore != EntityId{} && scene.isAncestor(options.ignore, e.id)) return;
        const geometry::Aabb b = boxInFrame(scene.worldAabb(e.id), s_T_world);
        if (b.empty() || b.max.z() < 1e-4 || b.min.z() > slabTop) return;
        obstacles.push_back({b.min.x(), b.min.y(), b.max.x(), b.max.y()});
    });

    const double limX = 0.5 * s->sizeX - options.edgeMargin;
    const double limY = 0.5 * s->sizeY - options.edgeMargin;
    for (int attempt = 0; attempt < std::max(1, options.attempts); ++attempt) {
        const double yaw = options.randomYaw ? rng.uniform(-M_PI, M_PI) : 0.0;
        double hx = fp.radius, hy = fp.radius;
        if (fp.radius <= 0.0) {
            const double c = std::abs(std::cos(yaw)), sn = std::abs(std::sin(yaw));
            hx = 0.5 * (c * fp.sizeX + sn * fp.sizeY);
            hy = 0.5 * (sn * fp.sizeX + c * fp.sizeY);
        }
        if (hx > limX || hy > limY) {
            if (!options.randomYaw) return std::nullopt;
            continue;
        }
        double x = rng.uniform(-limX + hx, limX - hx);
        double y = rng.uniform(-limY + hy, limY - hy);
        if (options.edgeBand > 0.0) {
            // A point of the band: an edge by length, a depth into the surface within the band.
            const double ax = limX - hx, ay = limY - hy;
            const double depth = rng.uniform(0.0, options.edgeBand);
            const double side = rng.uniform(0.0, 2.0 * (ax + ay));
            const double sign = side < ax + ay ? 1.0 : -1.0;
            if (std::fmod(side, ax + ay) < ax)
                y = sign * std::max(0.0, ay - depth); // along an x-extent edge (±y side)
            else
                x = sign * std::max(0.0, ax - depth); // along a y-extent edge (±x side)
        }
        const double g = fp.clearance;
        const bool blocked = std::ranges::any_of(obstacles, [&](const Rect& r) {
            return x + hx + g > r.x0 && x - hx - g < r.x1 && y + hy + g > r.y0 && y - hy - g < r.y1;
        });
        if (!blocked) return geometry::Pose::fromXyzYaw(x, y, fp.originHeight, yaw);
    }
    return std::nullopt;
}

std::vector<FloatingItem> floatingItems(const Scene& scene, double tolerance) {
    std::vector<FloatingItem> out;
    RestingTolerance tol;
    tol.height = tolerance;
    scene.forEach([&](const Entity& e) {
        if (e.kind != EntityKind::Item || e.shapes.empty()) return;
        const geometry::Aabb box = scene.worldAabb(e.id);
        if (box.min.z() <= tolerance) return; // on the floor
        if (surfaceUnder(scene, e.id, tol)) return;
        // Gap down to the highest surface below the item's centre (or the floor).
        double best = box.min.z();
        const Eigen::Vector3d c = box.centre();
        for (const auto& ref : allSurfaces(scene)) {
            if (scene.isAncestor(e.id, ref.owner)) continue;
            const auto pose = scene.surfacePose(ref.owner, ref.surface);
            const SupportSurface* s = scene.find(ref.owner)->surface(ref.surface);
            const Eigen::Vector3d local = pose->inverse() * c;
            if (std::abs(local.x()) > 0.5 * s->sizeX || std::abs(local.y()) > 0.5 * s->sizeY)
                continue;
            const double gap = box.min.z() - pose->position.z();
            if (gap > -tolerance && gap < best) best = gap;
        }
        out.push_back({e.id, e.name, best});
    });
    return out;
}

} // namespace ts::world
