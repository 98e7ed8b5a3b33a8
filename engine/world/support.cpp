// SPDX-License-Identifier: Apache-2.0
#include "world/support.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ts::world {

namespace {

// Lowest point of the entity's shapes along -normal, as height in the surface frame.
double lowestHeight(const Entity& e, const geometry::Pose& world_T_e,
                    const geometry::Pose& world_T_s) {
    const geometry::Pose s_T_e = world_T_s.inverse() * world_T_e;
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

namespace {

// The resting test on given poses (shared by the free function and the index).
bool restingAt(const Entity& e, const geometry::Pose& world_T_e, const SupportSurface& s,
               const geometry::Pose& world_T_s, const RestingTolerance& tol) {
    if (e.shapes.empty()) return false;
    if (std::abs(lowestHeight(e, world_T_e, world_T_s)) > tol.height) return false;
    const geometry::Aabb local = localAabb(e);
    const Eigen::Vector3d centre = world_T_s.inverse() * (world_T_e * local.centre());
    if (std::abs(centre.x()) > 0.5 * s.sizeX || std::abs(centre.y()) > 0.5 * s.sizeY) return false;
    if (tol.tilt >= 0.0) {
        const Eigen::Vector3d up = world_T_s.rotate(Eigen::Vector3d::UnitZ());
        const Eigen::Vector3d itemUp = world_T_e.rotate(Eigen::Vector3d::UnitZ());
        if (std::acos(std::clamp(up.dot(itemUp), -1.0, 1.0)) > tol.tilt) return false;
    }
    return true;
}

constexpr double kUpTolerance = 1e-9; // |1 - n.z| below this: a horizontal, upward surface

} // namespace

bool restingOn(const Scene& scene, EntityId item, const SurfaceRef& ref,
               const RestingTolerance& tol) {
    const Entity* e = scene.find(item);
    const Entity* owner = scene.find(ref.owner);
    if (!e || !owner || e->shapes.empty() || item == ref.owner) return false;
    const SupportSurface* s = owner->surface(ref.surface);
    if (!s) return false;
    const geometry::Pose world_T_s = scene.globalPose(ref.owner) * s->entity_T_surface;
    return restingAt(*e, scene.globalPose(item), *s, world_T_s, tol);
}

std::optional<SurfaceRef> surfaceUnder(const Scene& scene, EntityId item,
                                       const RestingTolerance& tol) {
    return SupportIndex(scene).surfaceUnder(item, tol);
}

SupportIndex::SupportIndex(const Scene& scene) : scene_(scene), tree_(scene) {
    ids_ = scene.ids();
    const std::size_t n = ids_.size();
    slot_.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        slot_.emplace(toIndex(ids_[i]), i);
    poses_.resize(n);
    bounds_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        poses_[i] = tree_(ids_[i]);
        for (const auto& sh : scene.find(ids_[i])->shapes)
            bounds_[i].extend(geometry::shapeAabb(sh.shape, poses_[i] * sh.entity_T_shape));
    }
    surfaceRange_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Entity& e = *scene.find(ids_[i]);
        surfaceRange_[i] = {surfaces_.size(), e.surfaces.size()};
        for (const auto& s : e.surfaces) {
            surfaces_.push_back({{e.id, s.name}, &s, poses_[i] * s.entity_T_surface});
            const Eigen::Vector3d up =
                surfaces_.back().world_T_surface.rotate(Eigen::Vector3d::UnitZ());
            (std::abs(1.0 - up.z()) < kUpTolerance ? horizontal_ : tilted_)
                .push_back(surfaces_.size() - 1);
        }
        if (!bounds_[i].empty()) byTop_.push_back(i);
    }
    std::ranges::sort(horizontal_, {},
                      [&](std::size_t k) { return surfaces_[k].world_T_surface.position.z(); });
    std::ranges::sort(byTop_, {}, [&](std::size_t k) { return bounds_[k].max.z(); });
}

const geometry::Pose& SupportIndex::pose(EntityId id) const {
    static const geometry::Pose identity;
    auto it = slot_.find(toIndex(id));
    return it == slot_.end() ? identity : poses_[it->second];
}

const geometry::Aabb& SupportIndex::bounds(EntityId id) const {
    static const geometry::Aabb none;
    auto it = slot_.find(toIndex(id));
    return it == slot_.end() ? none : bounds_[it->second];
}

bool SupportIndex::restingOn(EntityId item, const Surface& s, const RestingTolerance& tol) const {
    const Entity* e = scene_.find(item);
    if (!e || item == s.ref.owner) return false;
    return restingAt(*e, pose(item), *s.surface, s.world_T_surface, tol);
}

std::optional<SurfaceRef> SupportIndex::surfaceUnder(EntityId item,
                                                     const RestingTolerance& tol) const {
    const Entity* e = scene_.find(item);
    if (!e || e->shapes.empty()) return std::nullopt;
    // The surface the item is attached to wins when it holds.
    if (!e->parentSurface.empty())
        if (auto it = slot_.find(toIndex(e->parent)); it != slot_.end()) {
            const auto [first, count] = surfaceRange_[it->second];
            for (std::size_t k = first; k < first + count; ++k)
                if (surfaces_[k].ref.surface == e->parentSurface) {
                    if (restingOn(item, surfaces_[k], tol)) return surfaces_[k].ref;
                    break;
                }
        }
    // surfaces_ is in entity order (then surface order): the smallest index wins.
    std::optional<std::size_t> best;
    auto consider = [&](std::size_t k) {
        const Surface& s = surfaces_[k];
        if (best && *best <= k) return;
        if (tree_.isAncestor(item, s.ref.owner)) return;
        if (restingOn(item, s, tol)) best = k;
    };
    // A horizontal surface can only hold the item at the height of the item's lowest point
    // (exact, from the shapes' support points: bounding boxes of rotated shapes may be loose).
    const double bottom = lowestHeight(*e, pose(item), geometry::Pose{});
    auto lo =
        std::ranges::lower_bound(horizontal_, bottom - tol.height - 1e-9, {}, [&](std::size_t k) {
            return surfaces_[k].world_T_surface.position.z();
        });
    for (auto it = lo; it != horizontal_.end() &&
                       surfaces_[*it].world_T_surface.position.z() <= bottom + tol.height + 1e-9;
         ++it)
        consider(*it);
    for (std::size_t k : tilted_)
        consider(k);
    if (!best) return std::nullopt;
    return surfaces_[*best].ref;
}

std::optional<EntityId> SupportIndex::entityUnder(EntityId item, double tolerance) const {
    const geometry::Aabb& box = bounds(item);
    if (box.empty()) return std::nullopt;
    const double bottom = box.min.z();
    auto lo = std::ranges::lower_bound(byTop_, bottom - tolerance, {},
                                       [&](std::size_t k) { return bounds_[k].max.z(); });
    std::optional<std::size_t> best;
    for (auto it = lo; it != byTop_.end() && bounds_[*it].max.z() <= bottom + tolerance; ++it) {
        const std::size_t k = *it;
        const EntityId other = ids_[k];
        if (other == item || (best && *best <= k)) continue;
        if (tree_.isAncestor(item, other) || tree_.isAncestor(other, item)) continue;
        const geometry::Aabb& b = bounds_[k];
        // Footprints overlap with some area (touching edges do not hold anything up).
        const double ox = std::min(box.max.x(), b.max.x()) - std::max(box.min.x(), b.min.x());
        const double oy = std::min(box.max.y(), b.max.y()) - std::max(box.min.y(), b.min.y());
        if (ox > 1e-6 && oy > 1e-6) best = k;
    }
    if (!best) return std::nullopt;
    return ids_[*best];
}

double SupportIndex::gapBelow(EntityId item, double tolerance) const {
    const geometry::Aabb& box = bounds(item);
    if (box.empty()) return 0.0;
    const double bottom = box.min.z();
    double best = bottom; // the floor
    const Eigen::Vector3d c = box.centre();
    // Only what lies below bottom + tolerance counts (a gap above -tolerance), and the highest
    // of it gives the smallest gap: walk the height-sorted lists down from there and stop at
    // the first that is under the item (linear in what is skipped, not in the scene).
    const double limit = bottom + tolerance + 1e-9; // a margin: the exact test is below
    auto counts = [&](double top) { return bottom - top > -tolerance; };
    auto under = [&](const Surface& s) {
        if (tree_.isAncestor(item, s.ref.owner)) return false;
        const Eigen::Vector3d local = s.world_T_surface.inverse() * c;
        return std::abs(local.x()) <= 0.5 * s.surface->sizeX &&
               std::abs(local.y()) <= 0.5 * s.surface->sizeY;
    };
    auto consider = [&](double top) {
        if (counts(top)) best = std::min(best, bottom - top);
    };
    auto end = std::ranges::lower_bound(horizontal_, limit, {}, [&](std::size_t k) {
        return surfaces_[k].world_T_surface.position.z();
    });
    for (auto it = end; it != horizontal_.begin();) {
        const Surface& s = surfaces_[*--it];
        if (!counts(s.world_T_surface.position.z()) || !under(s)) continue;
        consider(s.world_T_surface.position.z());
        break;
    }
    for (std::size_t k : tilted_)
        if (under(surfaces_[k])) consider(surfaces_[k].world_T_surface.position.z());
    auto top = std::ranges::lower_bound(byTop_, limit, {},
                                        [&](std::size_t k) { return bounds_[k].max.z(); });
    for (auto it = top; it != byTop_.begin();) {
        const std::size_t k = *--it;
        const EntityId other = ids_[k];
        const geometry::Aabb& b = bounds_[k];
        if (!counts(b.max.z()) || other == item || tree_.isAncestor(item, other) ||
            tree_.isAncestor(other, item))
            continue;
        const double ox = std::min(box.max.x(), b.max.x()) - std::max(box.min.x(), b.min.x());
        const double oy = std::min(box.max.y(), b.max.y()) - std::max(box.min.y(), b.min.y());
        if (ox <= 1e-6 || oy <= 1e-6) continue;
        consider(b.max.z());
        break;
    }
    return best;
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
    const GlobalPoses poses(scene); // one pass, not a walk up the tree per entity
    scene.forEach([&](const Entity& e) {
        if (e.id == ref.owner || e.shapes.empty()) return;
        if (options.ignore != EntityId{} && poses.isAncestor(options.ignore, e.id)) return;
        const geometry::Aabb b = boxInFrame(poses.worldAabb(e.id), s_T_world);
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
    const SupportIndex index(scene); // one pass over the frame tree, not one per item
    scene.forEach([&](const Entity& e) {
        if (e.kind != EntityKind::Item || e.shapes.empty()) return;
        const geometry::Aabb& box = index.bounds(e.id);
        if (box.min.z() <= tolerance) return; // on the floor
        if (index.surfaceUnder(e.id, tol)) return;
        // Held up by an entity without a support surface: a lid on the walls of a box.
        if (index.entityUnder(e.id, tolerance)) return;
        out.push_back({e.id, e.name, index.gapBelow(e.id, tolerance)});
    });
    return out;
}

} // namespace ts::world
