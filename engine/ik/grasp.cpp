// SPDX-License-Identifier: Apache-2.0
#include "ik/grasp.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace ts::ik {

namespace {

// Frame with x = approach, y = finger axis (made orthogonal), z = x cross y.
Eigen::Matrix3d frameFrom(const Eigen::Vector3d& approach, const Eigen::Vector3d& fingers) {
    Eigen::Matrix3d R;
    const Eigen::Vector3d x = approach.normalized();
    Eigen::Vector3d y = fingers - fingers.dot(x) * x;
    if (y.norm() < 1e-9) y = x.unitOrthogonal();
    y.normalize();
    R.col(0) = x;
    R.col(1) = y;
    R.col(2) = x.cross(y);
    return R;
}

// Raises a horizontal approach's surface point so the palm clears the support below.
Eigen::Vector3d raised(Eigen::Vector3d p, const Eigen::Vector3d& approach, double bottom,
                       double top, const GraspOptions& o) {
    if (std::abs(approach.z()) > 0.3) return p;
    const double want = std::min(bottom + o.palmClearance, top - 0.005);
    if (p.z() < want) p.z() = want;
    return p;
}

// The same horizontal approach near the object's top, when that differs from `p`.
std::optional<Eigen::Vector3d> highVariant(const Eigen::Vector3d& p,
                                           const Eigen::Vector3d& approach, double top,
                                           const GraspOptions& o) {
    if (o.highGraspBelowTop <= 0 || std::abs(approach.z()) > 0.3) return std::nullopt;
    const double z = top - o.highGraspBelowTop;
    if (z < p.z() + 0.01) return std::nullopt;
    return Eigen::Vector3d(p.x(), p.y(), z);
}

GraspCandidate makeCandidate(const Eigen::Vector3d& surfacePoint, const Eigen::Matrix3d& R,
                             const GraspOptions& o, std::string label, bool top, double width) {
    GraspCandidate c;
    c.world_T_grasp.linear() = R;
    c.world_T_grasp.translation() = surfacePoint + o.depth * R.col(0);
    c.world_T_pregrasp = c.world_T_grasp;
    c.world_T_pregrasp.translation() -= o.pregraspDistance * R.col(0);
    c.label = std::move(label);
    c.top = top;
    c.width = width;
    return c;
}

// Prefer the finger axis whose frame z points up (a level wrist) among equivalent choices.
Eigen::Vector3d levelFingers(const Eigen::Vector3d& approach, Eigen::Vector3d fingers) {
    if (approach.cross(fingers).z() < 0) fingers = -fingers;
    return fingers;
}

void boxCandidates(const Eigen::Vector3d& size, const geometry::Pose& world_T_object,
                   const GraspOptions& o, std::vector<GraspCandidate>& out) {
    const Eigen::Matrix3d R = world_T_object.rotation();
    const Eigen::Vector3d c = world_T_object.position;
    // The six faces by outward normal; world-down-most is the bottom, world-up-most the top.
    int bottom = 0, topFace = 0;
    double minZ = 2, maxZ = -2;
    for (int f = 0; f < 6; ++f) {
        const double z = (f % 2 ? -1.0 : 1.0) * R(2, f / 2);
        if (z < minZ) minZ = z, bottom = f;
        if (z > maxZ) maxZ = z, topFace = f;
    }
    static const char* kFaceNames[6] = {"+x", "-x", "+y", "-y", "+z", "-z"};
    for (int f = 0; f < 6; ++f) {
        if (f == bottom) continue;
        const bool isTop = f == topFace && maxZ > 0.7;
        if (isTop ? !o.allowTop : !o.allowSide) continue;
        const int axis = f / 2;
        const Eigen::Vector3d n = (f % 2 ? -1.0 : 1.0) * R.col(axis);
        const Eigen::Vector3d approach = -n;
        const double halfZ = 0.5 * (std::abs(R(2, 0)) * size.x() + std::abs(R(2, 1)) * size.y() +
                                    std::abs(R(2, 2)) * size.z());
        const Eigen::Vector3d surface =
            raised(c + 0.5 * size[axis] * n, approach, c.z() - halfZ, c.z() + halfZ, o);
        const auto high = highVariant(surface, approach, c.z() + halfZ, o);
        for (int k = 1; k <= 2; ++k) {
            const int across = (axis + k) % 3;
            const double width = size[across];
            if (width > o.maxWidth) continue;
            const Eigen::Vector3d fingers = levelFingers(approach, R.col(across));
            const std::string label =
                std::string(isTop ? "top " : "side ") + kFaceNames[f] + " fingers " + "xyz"[across];
            out.push_back(
                makeCandidate(surface, frameFrom(approach, fingers), o, label, isTop, width));
            if (high)
                out.push_back(makeCandidate(*high, frameFrom(approach, fingers), o, label + " high",
                                            isTop, width));
        }
    }
}

void cylinderCandidates(double radius, double height, const geometry::Pose& world_T_object,
                        const GraspOptions& o, std::vector<GraspCandidate>& out) {
    const double width = 2 * radius;
    const Eigen::Matrix3d R = world_T_object.rotation();
    const Eigen::Vector3d c = world_T_object.position;
    Eigen::Vector3d axis = R.col(2);
    if (axis.z() < 0) axis = -axis; // "up" end of the cylinder
    const bool upright = axis.z() > 0.7;
    if (o.allowSide && width <= o.maxWidth) {
        const int nt = std::max(1, o.cylinderHeights);
        for (int j = 0; j < nt; ++j) {
            // t in (-1, 1) (eq. 19), kept away from the rims.
            const double t = nt == 1 ? 0.0 : -0.6 + 1.2 * j / (nt - 1);
            for (int k = 0; k < o.cylinderAngles; ++k) {
                const double alpha = 2 * M_PI * k / o.cylinderAngles;
                // phi(alpha, t) = (r cos a, r sin a, h t) in the object frame.
                const Eigen::Vector3d local(radius * std::cos(alpha), radius * std::sin(alpha),
                                            0.5 * height * t);
                const Eigen::Vector3d approach =
                    -(R * Eigen::Vector3d(std::cos(alpha), std::sin(alpha), 0));
                const double halfZ = 0.5 * height * std::abs(axis.z()) +
                                     radius * std::sqrt(std::max(0.0, 1 - axis.z() * axis.z()));
                const Eigen::Vector3d surface =
                    raised(c + R * local, approach, c.z() - halfZ, c.z() + halfZ, o);
                const Eigen::Vector3d fingers = levelFingers(approach, approach.cross(axis));
                char label[48];
                std::snprintf(label, sizeof label, "cylinder %.0f deg t %.1f", alpha * 180 / M_PI,
                              t);
                out.push_back(
                    makeCandidate(surface, frameFrom(approach, fingers), o, label, false, width));
                if (j + 1 == nt) {
                    if (auto high = highVariant(surface, approach, c.z() + halfZ, o))
                        out.push_back(makeCandidate(*high, frameFrom(approach, fingers), o,
                                                    std::string(label) + " high", false, width));
                }
            }
        }
    }
    if (o.allowTop && upright && width <= o.maxWidth) {
        for (int k = 0; k < 4; ++k) {
            const double yaw = M_PI * k / 4;
            const Eigen::Vector3d fingers = R * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0);
            char label[32];
            std::snprintf(label, sizeof label, "top %.0f deg", yaw * 180 / M_PI);
            out.push_back(makeCandidate(c + 0.5 * height * axis, frameFrom(-axis, fingers), o,
                                        label, true, width));
        }
    }
}

void sphereCandidates(double radius, const geometry::Pose& world_T_object, const GraspOptions& o,
                      std::vector<GraspCandidate>& out) {
    const double width = 2 * radius;
    if (width > o.maxWidth) return;
    const Eigen::Vector3d c = world_T_object.position;
    // psi(theta, phi) = r (sin t cos p, sin t sin p, cos t), world-aligned (a sphere looks the
    // same in any orientation). theta in (0, pi/2]: the upper hemisphere and the equator; the
    // lower half mirrors it and is out of the gripper's reach from above.
    const int np = std::max(1, o.spherePolar);
    if (o.allowSide) {
        for (int i = 0; i < np; ++i) {
            const double theta = M_PI / 2 - (M_PI / 4) * i / std::max(1, np - 1) * (np > 1);
            for (int k = 0; k < o.sphereAzimuths; ++k) {
                const double phi = 2 * M_PI * k / o.sphereAzimuths;
                const Eigen::Vector3d dir(std::sin(theta) * std::cos(phi),
                                          std::sin(theta) * std::sin(phi), std::cos(theta));
                const Eigen::Vector3d fingers(-std::sin(phi), std::cos(phi), 0);
                char label[48];
                std::snprintf(label, sizeof label, "sphere theta %.0f phi %.0f", theta * 180 / M_PI,
                              phi * 180 / M_PI);
                out.push_back(makeCandidate(c + radius * dir,
                                            frameFrom(-dir, levelFingers(-dir, fingers)), o, label,
                                            false, width));
            }
        }
    }
    if (o.allowTop) {
        for (int k = 0; k < 4; ++k) {
            const double yaw = M_PI * k / 4;
            char label[32];
            std::snprintf(label, sizeof label, "top %.0f deg", yaw * 180 / M_PI);
            out.push_back(makeCandidate(c + radius * Eigen::Vector3d::UnitZ(),
                                        frameFrom(-Eigen::Vector3d::UnitZ(),
                                                  Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0)),
                                        o, label, true, width));
        }
    }
}

} // namespace

std::vector<GraspCandidate> graspCandidates(const geometry::Shape& shape,
                                            const geometry::Pose& world_T_object,
                                            const GraspOptions& options) {
    std::vector<GraspCandidate> out;
    if (const auto* b = std::get_if<geometry::Box>(&shape)) {
        boxCandidates(b->size, world_T_object, options, out);
    } else if (const auto* c = std::get_if<geometry::Cylinder>(&shape)) {
        cylinderCandidates(c->radius, c->height, world_T_object, options, out);
    } else if (const auto* cap = std::get_if<geometry::Capsule>(&shape)) {
        cylinderCandidates(cap->radius, cap->length + 2 * cap->radius, world_T_object, options,
                           out);
    } else if (const auto* s = std::get_if<geometry::Sphere>(&shape)) {
        sphereCandidates(s->radius, world_T_object, options, out);
    } else if (const auto* m = std::get_if<geometry::Mesh>(&shape); m && m->data) {
        const geometry::Aabb box = m->data->bounds();
        geometry::Pose centre = world_T_object;
        centre.position = world_T_object * (0.5 * (box.min + box.max));
        boxCandidates(box.max - box.min, centre, options, out);
    }
    return out;
}

void sortByApproach(std::vector<GraspCandidate>& candidates, const Eigen::Vector3d& viewpoint) {
    auto score = [&](const GraspCandidate& c) {
        Eigen::Vector3d away = c.world_T_grasp.translation() - viewpoint;
        away.z() = 0;
        if (away.norm() < 1e-9) return 0.0;
        return -c.world_T_grasp.linear().col(0).dot(away.normalized());
    };
    std::stable_sort(
        candidates.begin(), candidates.end(),
        [&](const GraspCandidate& a, const GraspCandidate& b) { return score(a) < score(b); });
}

GraspChoice chooseGrasp(IkSolver& solver, const std::vector<GraspCandidate>& candidates,
                        const IkRequest& request, core::Rng& rng, DistanceQuery* query,
                        const core::CancelToken& token) {
    GraspChoice choice;
    auto newObjects = [&](const IkResult& r) {
        int n = 0;
        for (ObstacleKey k : r.collidingObstacles)
            if (std::find(request.alreadyBlocking.begin(), request.alreadyBlocking.end(), k) ==
                request.alreadyBlocking.end())
                ++n;
        return n;
    };
    auto qualifies = [&](const IkResult& r) {
        if (r.status != IkStatus::CollidesWithObjects) return false;
        for (ObstacleKey k : r.collidingObstacles)
            if ((request.grasped && k == *request.grasped) ||
                (request.reference && k == *request.reference))
                return false;
        return true;
    };
    bool sawReference = false;
    for (const GraspCandidate& c : candidates) {
        if (token.cancelled()) {
            choice.status = IkStatus::Cancelled;
            return choice;
        }
        IkRequest r = request;
        r.world_T_target = c.world_T_grasp;
        GraspAttempt attempt{c, solver.solve(r, rng, query, token)};
        const IkStatus s = attempt.ik.status;
        choice.attempts.push_back(std::move(attempt));
        const std::size_t index = choice.attempts.size() - 1;
        const IkResult& ik = choice.attempts.back().ik;
        if (s == IkStatus::Success) {
            choice.chosen = index;
            choice.status = IkStatus::Success;
            return choice;
        }
        if (s == IkStatus::CollidesWithReference) sawReference = true;
        if (qualifies(ik)) {
            const IkResult* best = choice.chosen ? &choice.attempts[*choice.chosen].ik : nullptr;
            if (!best || newObjects(ik) < newObjects(*best) ||
                (newObjects(ik) == newObjects(*best) &&
                 ik.collidingObstacles.size() < best->collidingObstacles.size()))
                choice.chosen = index;
        }
    }
    if (choice.chosen)
        choice.status = IkStatus::CollidesWithObjects;
    else
        choice.status = sawReference ? IkStatus::CollidesWithReference : IkStatus::NoSolution;
    return choice;
}

} // namespace ts::ik
