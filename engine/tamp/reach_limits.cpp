// SPDX-License-Identifier: Apache-2.0
#include "tamp/reach_limits.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "world/global_poses.h"
#include "world/support.h"

namespace ts::tamp {
namespace {

using Eigen::Vector3d;

// Provable bounds, from the chain in tiago.md section 1 (torso at its 0.35 m limit):
// arm_2's origin is at 0.0985 + 0.193 + 0.597 + 0.35 - 0.151 - 0.031 = 1.0565 m, and the
// links from it to the wrist centre (arm_6/arm_7 origin) add up to 0.0895 + 0.2245 + 0.1654
// + 0.150 = 0.6294 m. The grasp frame lies 0.1966 m beyond the wrist centre on the approach
// axis, so a horizontal approach has the grasp at the wrist's height (<= 1.686 m) and one
// from above 0.1966 m lower (<= 1.49 m).
constexpr double kProvableSideHeight = 1.686;
constexpr double kProvableTopHeight = 1.49;
// Horizontally arm_2 stays within 0.094 + 0.1265 m of the base centre, so the grasp frame
// within 0.2206 + 0.6294 + 0.1966 = 1.047 m; the base's front may pass under a top or a
// board by up to its radius (0.27 m) before its torso hits.
constexpr double kProvableDepth = 1.047 + 0.27;
// The hand (gripper_link box, 0.078 x 0.103 across the approach) needs 0.078 m of free height
// for a side grasp; from above the box reaches 0.138 m over the grasp frame (at the top).
constexpr double kProvableSideClearance = 0.078;
constexpr double kProvableTopHeadroom = 0.138;

// Practical bounds: what the collision-aware whole-body IK reaches on shelves (issue 17's
// sweeps of tests/tamp/test_reach.cpp and worlds/kitchen.xml; the robot's links are its
// collision capsules, d_safe 0.01 m).
constexpr double kPracticalSideHeight = 1.62;
constexpr double kPracticalTopHeight = 1.30;
constexpr double kPracticalDepth = 0.58;
constexpr double kPracticalSideClearance = 0.14;
// A side grasp lower than the wrist's radius (arm_6: a 0.048 m sphere, plus d_safe) above a
// walled surface keeps the wrist outside its edge: 0.1966 m behind the grasp frame, less
// the sphere (a 5 cm cube 0.165 m behind the edge is fetched, 0.215 m is not).
constexpr double kLowGraspHeight = 0.058;
constexpr double kPracticalLowGraspDepth = 0.19;
constexpr double kPracticalTopHeadroom = 0.30;

struct Bounds {
    double sideHeight, topHeight, depth, sideClearance, topHeadroom;
};

constexpr Bounds bounds(ReachGrade grade) {
    return grade == ReachGrade::Provable
               ? Bounds{kProvableSideHeight, kProvableTopHeight, kProvableDepth,
                        kProvableSideClearance, kProvableTopHeadroom}
               : Bounds{kPracticalSideHeight, kPracticalTopHeight, kPracticalDepth,
                        kPracticalSideClearance, kPracticalTopHeadroom};
}

std::string metres(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f m", v);
    return buf;
}

} // namespace

const char* toString(ReachLimit limit) {
    switch (limit) {
    case ReachLimit::Height: return "height";
    case ReachLimit::Depth: return "depth";
    case ReachLimit::Clearance: return "clearance";
    }
    return "?";
}

bool edgeWalled(const world::Scene& scene, const world::Entity& owner,
                const world::SupportSurface& surface, double ex, double ey, double lx, double ly) {
    constexpr double kProbeHeight = 0.05; // m above the surface
    const double z =
        surface.clearance > 0 ? std::min(kProbeHeight, 0.5 * surface.clearance) : kProbeHeight;
    const Eigen::Isometry3d world_T_owner = scene.globalPose(owner.id).isometry();
    const Eigen::Isometry3d world_T_surface = world_T_owner * surface.entity_T_surface.isometry();
    for (double out : {0.005, 0.015, 0.03}) {
        const double px = ex != 0 ? ex * (0.5 * surface.sizeX + out) : lx;
        const double py = ey != 0 ? ey * (0.5 * surface.sizeY + out) : ly;
        const Vector3d w = world_T_surface * Vector3d(px, py, z);
        for (const auto& sh : owner.shapes) {
            const auto* b = std::get_if<geometry::Box>(&sh.shape);
            if (!b) continue;
            const Vector3d l = (world_T_owner * sh.entity_T_shape.isometry()).inverse() * w;
            if ((l.cwiseAbs() - 0.5 * b->size).maxCoeff() < 0) return true;
        }
    }
    return false;
}

std::optional<ReachVerdict> reachLimit(const world::Scene& scene, world::EntityId item,
                                       const ik::GraspOptions& options, ReachGrade grade) {
    const world::Entity* e = scene.find(item);
    if (!e || e->shapes.empty()) return std::nullopt;
    auto under = world::surfaceUnder(scene, item, {0.02, -1.0});
    if (!under) return std::nullopt;
    const world::Entity* owner = scene.find(under->owner);
    const world::SupportSurface* surf = owner ? owner->surface(under->surface) : nullptr;
    auto world_T_surface = scene.surfacePose(under->owner, under->surface);
    if (!surf || !world_T_surface) return std::nullopt;
    const Bounds b = bounds(grade);
    const geometry::Pose world_T_shape = scene.globalPose(item) * e->shapes.front().entity_T_shape;
    const auto candidates = ik::graspCandidates(e->shapes.front().shape, world_T_shape, options);
    if (candidates.empty()) return std::nullopt; // too wide: said elsewhere
    const Eigen::Isometry3d surface_T_world = world_T_surface->isometry().inverse();
    const double itemTop =
        world::GlobalPoses(scene).worldAabb(item).max.z() - world_T_surface->position.z();
    const std::string where = surf->name + " of " + owner->name;
    // Edges the hand can come in over (the floor in front is not asked: a bound).
    const double hx = 0.5 * surf->sizeX, hy = 0.5 * surf->sizeY;
    struct Edge {
        double ex, ey;
    };
    const std::array<Edge, 4> edges{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};
    auto depthOf = [&](const Vector3d& world_p) {
        const Vector3d l = surface_T_world * world_p;
        double best = std::numeric_limits<double>::infinity();
        for (const auto& [ex, ey] : edges) {
            if (edgeWalled(scene, *owner, *surf, ex, ey, l.x(), l.y())) continue;
            const double gap = ex != 0 ? hx - ex * l.x() : hy - ey * l.y();
            best = std::min(best, std::max(0.0, gap));
        }
        return best;
    };
    double sideZ = std::numeric_limits<double>::infinity(), topZ = sideZ;
    double sideTopZ = -sideZ; // the highest side grasp
    double sideDepth = sideZ, topDepth = sideZ;
    bool side = false, top = false;
    for (const auto& c : candidates) {
        const Vector3d p = c.world_T_grasp.translation();
        (c.top ? top : side) = true;
        (c.top ? topZ : sideZ) = std::min(c.top ? topZ : sideZ, p.z());
        if (!c.top) sideTopZ = std::max(sideTopZ, p.z());
        (c.top ? topDepth : sideDepth) = std::min(c.top ? topDepth : sideDepth, depthOf(p));
    }
    const bool walled = surf->clearance > 0;
    struct Stop {
        ReachLimit limit;
        std::string clause;
    };
    auto sideStop = [&]() -> std::optional<Stop> {
        if (walled && surf->clearance < b.sideClearance)
            return Stop{ReachLimit::Clearance, where + " leaves " + metres(surf->clearance) +
                                                   " of free height, less than the " +
                                                   metres(b.sideClearance) +
                                                   " the hand needs for a side grasp"};
        if (sideZ > b.sideHeight)
            return Stop{ReachLimit::Height, "its side grasps are at " + metres(sideZ) +
                                                " or higher, above the " + metres(b.sideHeight) +
                                                " the TIAGo's wrist reaches with the torso up"};
        if (sideDepth > b.depth)
            return Stop{ReachLimit::Depth, "its nearest side grasp is " + metres(sideDepth) +
                                               " behind the nearest open edge of " + where +
                                               ", beyond the " + metres(b.depth) +
                                               " the TIAGo reaches past an edge"};
        const double above = sideTopZ - world_T_surface->position.z();
        if (grade == ReachGrade::Practical && walled && above < kLowGraspHeight &&
            sideDepth > kPracticalLowGraspDepth)
            return Stop{ReachLimit::Depth, "its nearest side grasp is " + metres(sideDepth) +
                                               " behind the nearest open edge of " + where +
                                               " and only " + metres(above) +
                                               " above it: the wrist would have to pass over the " +
                                               "edge lower than it can (a grasp that low reaches " +
                                               metres(kPracticalLowGraspDepth) + " past an edge)"};
        return std::nullopt;
    };
    auto topStop = [&]() -> std::optional<Stop> {
        if (walled && surf->clearance < itemTop + b.topHeadroom)
            return Stop{ReachLimit::Clearance, "a top grasp needs " +
                                                   metres(itemTop + b.topHeadroom) +
                                                   " of free height above " + where +
                                                   ", which leaves " + metres(surf->clearance)};
        if (topZ > b.topHeight)
            return Stop{ReachLimit::Height, "a top grasp at " + metres(topZ) + " is above the " +
                                                metres(b.topHeight) +
                                                " the TIAGo reaches from above"};
        if (topDepth > b.depth)
            return Stop{ReachLimit::Depth, "a top grasp is " + metres(topDepth) +
                                               " behind the nearest open edge of " + where +
                                               ", beyond the " + metres(b.depth) +
                                               " the TIAGo reaches past an edge"};
        return std::nullopt;
    };
    std::optional<Stop> s = side ? sideStop() : std::nullopt;
    std::optional<Stop> t = top ? topStop() : std::nullopt;
    if ((side && !s) || (top && !t)) return std::nullopt;
    const Stop& first = s ? *s : *t;
    ReachVerdict v;
    v.limit = first.limit;
    v.message = first.clause;
    if (s && t) v.message += "; " + t->clause;
    return v;
}

} // namespace ts::tamp
