// SPDX-License-Identifier: Apache-2.0
#include "motion/path_smoothing.h"

#include <algorithm>
#include <cmath>

namespace ts::motion {
namespace {

JointVector lerp(std::span<const double> a, std::span<const double> b, double t) {
    JointVector q(a.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        q[i] = a[i] + t * (b[i] - a[i]);
    return q;
}

// Distance from p to the segment a-b in joint space.
double distanceToSegment(std::span<const double> p, std::span<const double> a,
                         std::span<const double> b) {
    double ab2 = 0, apab = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        ab2 += (b[i] - a[i]) * (b[i] - a[i]);
        apab += (p[i] - a[i]) * (b[i] - a[i]);
    }
    const double t = ab2 > 0 ? std::clamp(apab / ab2, 0.0, 1.0) : 0.0;
    double d2 = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double c = a[i] + t * (b[i] - a[i]) - p[i];
        d2 += c * c;
    }
    return std::sqrt(d2);
}

} // namespace

double pathLength(std::span<const JointVector> path) {
    double s = 0;
    for (std::size_t i = 1; i < path.size(); ++i)
        s += jointDistance(path[i - 1], path[i]);
    return s;
}

double pathEnergy(std::span<const JointVector> path) {
    double s = 0;
    for (std::size_t i = 1; i < path.size(); ++i) {
        const double d = jointDistance(path[i - 1], path[i]);
        s += d * d;
    }
    return s;
}

int reduceVertices(JointPath& path, MotionChecker& checker, const core::Deadline& deadline) {
    if (path.size() < 3) return 0;
    // From each kept waypoint jump to the farthest later waypoint in straight line of sight.
    JointPath out{path.front()};
    int removed = 0;
    std::size_t i = 0;
    while (i + 1 < path.size()) {
        std::size_t next = i + 1;
        if (!deadline.stop()) {
            for (std::size_t j = path.size() - 1; j > i + 1; --j) {
                if (checker.motionValid(path[i], path[j])) {
                    next = j;
                    break;
                }
                if (deadline.stop()) break;
            }
        }
        removed += static_cast<int>(next - i - 1);
        out.push_back(path[next]);
        i = next;
    }
    path = std::move(out);
    return removed;
}

int randomShortcuts(JointPath& path, MotionChecker& checker, core::Rng& rng, int attempts,
                    const core::Deadline& deadline) {
    int applied = 0;
    for (int a = 0; a < attempts && path.size() >= 3 && !deadline.stop(); ++a) {
        // Cumulative lengths, recomputed after each change (paths are short).
        std::vector<double> cum(path.size(), 0.0);
        for (std::size_t i = 1; i < path.size(); ++i)
            cum[i] = cum[i - 1] + jointDistance(path[i - 1], path[i]);
        const double total = cum.back();
        if (total <= 0) break;
        double s1 = rng.uniform(0, total), s2 = rng.uniform(0, total);
        if (s1 > s2) std::swap(s1, s2);
        const auto segOf = [&](double s) {
            auto it = std::upper_bound(cum.begin(), cum.end(), s);
            std::size_t k = static_cast<std::size_t>(it - cum.begin());
            return std::clamp<std::size_t>(k, 1, path.size() - 1) - 1;
        };
        const std::size_t i = segOf(s1), j = segOf(s2);
        if (j <= i) continue; // same segment: already straight
        const auto pointAt = [&](std::size_t seg, double s) {
            const double len = cum[seg + 1] - cum[seg];
            return lerp(path[seg], path[seg + 1], len > 0 ? (s - cum[seg]) / len : 0.0);
        };
        JointVector a1 = pointAt(i, s1), a2 = pointAt(j, s2);
        const double oldLen = (cum[i + 1] - s1) + (cum[j] - cum[i + 1]) + (s2 - cum[j]);
        // A shortcut that saves less than 0.5 % of the path is not worth its dense check.
        if (jointDistance(a1, a2) >= oldLen - std::max(1e-9, 0.005 * total)) continue;
        if (!checker.motionValid(a1, a2)) continue;
        JointPath out(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(i) + 1);
        out.push_back(std::move(a1));
        out.push_back(std::move(a2));
        out.insert(out.end(), path.begin() + static_cast<std::ptrdiff_t>(j) + 1, path.end());
        path = std::move(out);
        removeCollinear(path, 1e-9);
        ++applied;
    }
    return applied;
}

void subdivide(JointPath& path, double spacing) {
    if (path.size() < 2 || spacing <= 0) return;
    JointPath out{path.front()};
    for (std::size_t i = 1; i < path.size(); ++i) {
        const double d = jointDistance(path[i - 1], path[i]);
        const int n = std::max(1, static_cast<int>(std::ceil(d / spacing)));
        for (int k = 1; k < n; ++k)
            out.push_back(lerp(path[i - 1], path[i], static_cast<double>(k) / n));
        out.push_back(path[i]);
    }
    path = std::move(out);
}

int minimiseEnergy(JointPath& path, MotionChecker& checker, const SmoothingOptions& options,
                   const core::Deadline& deadline) {
    if (path.size() < 3) return 0;
    subdivide(path, options.waypointSpacing);
    const JointSpace& space = checker.space();
    int accepted = 0;
    JointVector candidate(space.dimension());
    JointPath next;
    for (int it = 0; it < options.energyIterations && !deadline.stop(); ++it) {
        // A sweep that gained less than 1 % of the energy is the last one: further sweeps
        // would re-check the whole path for almost nothing.
        const double energyBefore = pathEnergy(path);
        const auto converged = [&] { return pathEnergy(path) > 0.99 * energyBefore; };
        // Jacobi step on every waypoint at once; one check of the whole new path is far
        // cheaper than checking each move, and in free space it is almost always accepted.
        next = path;
        double moved = 0;
        for (std::size_t i = 1; i + 1 < path.size(); ++i)
            for (std::size_t k = 0; k < candidate.size(); ++k) {
                const double mean = 0.5 * (path[i - 1][k] + path[i + 1][k]);
                next[i][k] = std::clamp(path[i][k] + options.energyStep * (mean - path[i][k]),
                                        space.lower[k], space.upper[k]);
                moved = std::max(moved, std::abs(next[i][k] - path[i][k]));
            }
        if (moved < 1e-9) break;
        if (checker.pathValid(next)) {
            path.swap(next);
            accepted += static_cast<int>(path.size() - 2);
            if (converged()) break;
            continue;
        }
        // Near obstacles: Gauss-Seidel, each move checked on its own.
        int acceptedThisSweep = 0;
        for (std::size_t i = 1; i + 1 < path.size() && !deadline.stop(); ++i) {
            double move2 = 0;
            for (std::size_t k = 0; k < candidate.size(); ++k) {
                const double mean = 0.5 * (path[i - 1][k] + path[i + 1][k]);
                candidate[k] = std::clamp(path[i][k] + options.energyStep * (mean - path[i][k]),
                                          space.lower[k], space.upper[k]);
                move2 += (candidate[k] - path[i][k]) * (candidate[k] - path[i][k]);
            }
            if (move2 < 1e-12) continue;
            if (!checker.motionValid(path[i - 1], candidate)) continue;
            if (!checker.motionValid(candidate, path[i + 1])) continue;
            path[i] = candidate;
            ++accepted;
            ++acceptedThisSweep;
        }
        if (acceptedThisSweep == 0 || converged()) break;
    }
    removeCollinear(path, 1e-9);
    return accepted;
}

void removeCollinear(JointPath& path, double tolerance) {
    if (path.size() < 3) return;
    JointPath out{path.front()};
    for (std::size_t i = 1; i + 1 < path.size(); ++i) {
        if (distanceToSegment(path[i], out.back(), path[i + 1]) > tolerance) out.push_back(path[i]);
    }
    out.push_back(path.back());
    path = std::move(out);
}

SmoothingStats smoothPath(JointPath& path, MotionChecker& checker, core::Rng& rng,
                          const SmoothingOptions& options, const core::Deadline& deadline) {
    SmoothingStats stats;
    stats.lengthBefore = pathLength(path);
    stats.energyBefore = pathEnergy(path);
    if (options.shortcut) {
        stats.shortcutsApplied += reduceVertices(path, checker, deadline);
        stats.shortcutsApplied +=
            randomShortcuts(path, checker, rng, options.shortcutAttempts, deadline);
    }
    if (options.minimiseEnergy)
        stats.energyMovesAccepted = minimiseEnergy(path, checker, options, deadline);
    stats.lengthAfter = pathLength(path);
    stats.energyAfter = pathEnergy(path);
    return stats;
}

} // namespace ts::motion
