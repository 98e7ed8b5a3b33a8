// SPDX-License-Identifier: Apache-2.0
#include "motion/trajectory.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace ts::motion {
namespace {

// Cubic Hermite on one segment: p0, p1 positions, v0, v1 velocities (per second), d duration.
double hermitePos(double p0, double v0, double p1, double v1, double d, double s) {
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * d * v0 + (-2 * s3 + 3 * s2) * p1 +
           (s3 - s2) * d * v1;
}
double hermiteVel(double p0, double v0, double p1, double v1, double d, double s) {
    const double s2 = s * s;
    return ((6 * s2 - 6 * s) * p0 + (3 * s2 - 4 * s + 1) * d * v0 + (-6 * s2 + 6 * s) * p1 +
            (3 * s2 - 2 * s) * d * v1) /
           d;
}
// Exact peak |dq/dt| of one joint over a segment: dq/ds is quadratic in s.
double hermitePeakVel(double p0, double v0, double p1, double v1, double d) {
    const double a = 6 * p0 + 3 * d * v0 - 6 * p1 + 3 * d * v1;
    const double b = -6 * p0 - 4 * d * v0 + 6 * p1 - 2 * d * v1;
    const double c = d * v0;
    double peak = std::max(std::abs(c), std::abs(a + b + c));
    if (std::abs(a) > 1e-15) {
        const double s = -b / (2 * a);
        if (s > 0 && s < 1) peak = std::max(peak, std::abs(a * s * s + b * s + c));
    }
    return peak / d;
}

struct Spline {
    std::vector<double> times;
    std::vector<JointVector> velocities;
};

// Catmull-Rom tangents for given segment durations; zero at the ends and at flagged knots.
Spline buildSpline(std::span<const JointVector> path, std::span<const double> durations,
                   const std::vector<char>& zeroTangent) {
    const std::size_t n = path.size(), dim = path.front().size();
    Spline s;
    s.times.assign(n, 0.0);
    for (std::size_t i = 1; i < n; ++i)
        s.times[i] = s.times[i - 1] + durations[i - 1];
    s.velocities.assign(n, JointVector(dim, 0.0));
    for (std::size_t i = 1; i + 1 < n; ++i) {
        if (zeroTangent[i]) continue;
        const double dt = s.times[i + 1] - s.times[i - 1];
        for (std::size_t k = 0; k < dim; ++k)
            s.velocities[i][k] = (path[i + 1][k] - path[i - 1][k]) / dt;
    }
    return s;
}

double segmentRatio(std::span<const JointVector> path, const Spline& s, std::size_t i,
                    std::span<const double> vmax) {
    const double d = s.times[i + 1] - s.times[i];
    double r = 0;
    for (std::size_t k = 0; k < vmax.size(); ++k)
        r = std::max(r, hermitePeakVel(path[i][k], s.velocities[i][k], path[i + 1][k],
                                       s.velocities[i + 1][k], d) /
                            vmax[k]);
    return r;
}

// Segment durations whose spline respects vmax everywhere.
std::vector<double> fitDurations(std::span<const JointVector> path, std::span<const double> vmax,
                                 const std::vector<char>& zeroTangent) {
    const std::size_t n = path.size();
    std::vector<double> d(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        double t = 0;
        for (std::size_t k = 0; k < vmax.size(); ++k)
            t = std::max(t, std::abs(path[i + 1][k] - path[i][k]) / vmax[k]);
        d[i] = std::max(t, 1e-4);
    }
    // Local stretching converges quickly for Catmull-Rom; a final uniform scaling (which
    // divides every velocity by the same factor) guarantees the limit.
    for (int iter = 0; iter < 20; ++iter) {
        Spline s = buildSpline(path, d, zeroTangent);
        bool any = false;
        for (std::size_t i = 0; i + 1 < n; ++i) {
            const double r = segmentRatio(path, s, i, vmax);
            if (r > 1.0 + 1e-9) {
                d[i] *= std::min(r, 2.0) * 1.0001;
                any = true;
            }
        }
        if (!any) return d;
    }
    Spline s = buildSpline(path, d, zeroTangent);
    double worst = 0;
    for (std::size_t i = 0; i + 1 < n; ++i)
        worst = std::max(worst, segmentRatio(path, s, i, vmax));
    if (worst > 1.0)
        for (double& x : d)
            x *= worst * 1.0001;
    return d;
}

// Number of samples on segment i so no joint moves more than res between two of them.
int samplesFor(const JointTrajectory& tr, std::size_t i, double res, const JointSpace& space) {
    const auto& t = tr.knotTimes();
    const double d = t[i + 1] - t[i];
    const auto a = tr.sample(t[i]), b = tr.sample(t[i + 1]);
    double peak = 0;
    for (std::size_t k = 0; k < a.position.size(); ++k)
        peak = std::max(
            peak, hermitePeakVel(a.position[k], a.velocity[k], b.position[k], b.velocity[k], d) /
                      (k < space.stepScale.size() ? space.stepScale[k] : 1.0));
    return std::max(1, static_cast<int>(std::ceil(peak * d / res)));
}

// Segments of the curve that leave the valid space.
// With trustChords, segments at rest at both ends are skipped: they trace exactly the straight
// chord between two waypoints, which the caller's path check already covered (re-sampling it
// at other points could disagree at grazing contacts below the resolution).
std::vector<std::size_t> invalidSegments(const JointTrajectory& tr, MotionChecker& checker,
                                         bool stopAtFirst, bool trustChords) {
    std::vector<std::size_t> bad;
    const auto& t = tr.knotTimes();
    if (!checker.stateValid(tr.sample(0).position)) bad.push_back(0);
    for (std::size_t i = 0; i + 1 < t.size(); ++i) {
        if (!bad.empty() && stopAtFirst) break;
        if (trustChords) {
            const auto a = tr.sample(t[i]), b = tr.sample(t[i + 1]);
            const auto atRest = [](const JointVector& v) {
                return std::all_of(v.begin(), v.end(), [](double x) { return x == 0.0; });
            };
            if (atRest(a.velocity) && atRest(b.velocity)) continue;
        }
        const int n = samplesFor(tr, i, checker.resolution(), checker.space());
        for (int k = 1; k <= n; ++k) {
            const double time = t[i] + (t[i + 1] - t[i]) * k / n;
            if (!checker.stateValid(tr.sample(time).position)) {
                if (bad.empty() || bad.back() != i) bad.push_back(i);
                break;
            }
        }
    }
    return bad;
}

} // namespace

JointTrajectory::JointTrajectory(std::vector<double> times, std::vector<JointVector> positions,
                                 std::vector<JointVector> velocities)
    : times_(std::move(times)), positions_(std::move(positions)),
      velocities_(std::move(velocities)) {
    assert(times_.size() == positions_.size() && times_.size() == velocities_.size());
}

TrajectorySample JointTrajectory::sample(double t) const {
    TrajectorySample out;
    if (times_.empty()) return out;
    t = std::clamp(t, 0.0, times_.back());
    out.time = t;
    if (times_.size() == 1) {
        out.position = positions_.front();
        out.velocity.assign(out.position.size(), 0.0);
        return out;
    }
    auto it = std::upper_bound(times_.begin(), times_.end(), t);
    std::size_t i = static_cast<std::size_t>(it - times_.begin());
    i = std::clamp<std::size_t>(i, 1, times_.size() - 1) - 1;
    const double d = times_[i + 1] - times_[i];
    const double s = d > 0 ? (t - times_[i]) / d : 0.0;
    const std::size_t dim = positions_[i].size();
    out.position.resize(dim);
    out.velocity.resize(dim);
    for (std::size_t k = 0; k < dim; ++k) {
        out.position[k] = hermitePos(positions_[i][k], velocities_[i][k], positions_[i + 1][k],
                                     velocities_[i + 1][k], d, s);
        out.velocity[k] = hermiteVel(positions_[i][k], velocities_[i][k], positions_[i + 1][k],
                                     velocities_[i + 1][k], d, s);
    }
    return out;
}

std::vector<TrajectorySample> JointTrajectory::sampleAtRate(double rate) const {
    std::vector<TrajectorySample> out;
    if (times_.empty() || !(rate > 0)) return out;
    const double T = duration();
    const auto n = static_cast<std::size_t>(std::floor(T * rate + 1e-9));
    out.reserve(n + 2);
    for (std::size_t k = 0; k <= n; ++k)
        out.push_back(sample(static_cast<double>(k) / rate));
    if (out.back().time < T - 1e-12) out.push_back(sample(T));
    return out;
}

double JointTrajectory::peakVelocityRatio(std::span<const double> maxVelocity,
                                          int perSegment) const {
    double r = 0;
    for (std::size_t i = 0; i + 1 < times_.size(); ++i)
        for (int k = 0; k <= perSegment; ++k) {
            const auto s = sample(times_[i] + (times_[i + 1] - times_[i]) * k / perSegment);
            for (std::size_t j = 0; j < s.velocity.size(); ++j)
                r = std::max(r, std::abs(s.velocity[j]) / maxVelocity[j]);
        }
    return r;
}

core::Result<JointTrajectory> timeParametrize(std::span<const JointVector> input,
                                              const JointSpace& space, const TimingOptions& options,
                                              MotionChecker* checker) {
    if (auto ok = space.validate(); !ok) return core::fail(ok.error());
    if (input.empty()) return core::fail(core::badInput("cannot time an empty path"));
    for (const auto& q : input)
        if (q.size() != space.dimension())
            return core::fail(core::badInput("path waypoint has " + std::to_string(q.size()) +
                                             " joints, the space has " +
                                             std::to_string(space.dimension())));
    if (!(options.velocityScale > 0 && options.velocityScale <= 1))
        return core::fail(core::badInput("velocity scale must be in (0, 1]"));

    std::vector<JointVector> path;
    for (const auto& q : input)
        if (path.empty() || maxJointDelta(path.back(), q) > 1e-12) path.push_back(q);
    if (path.size() == 1)
        return JointTrajectory({0.0}, {path.front()}, {JointVector(space.dimension(), 0.0)});

    std::vector<double> vmax(space.maxVelocity);
    for (double& v : vmax)
        v *= options.velocityScale;

    std::vector<char> zero(path.size(), 0);
    int refinements = 0;
    for (;;) {
        const auto d = fitDurations(path, vmax, zero);
        Spline s = buildSpline(path, d, zero);
        JointTrajectory tr(s.times, path, s.velocities);
        if (!checker) return tr;
        const auto bad = invalidSegments(tr, *checker, false, true);
        if (bad.empty()) return tr;
        if (refinements < options.maxRefinements) {
            // Split the offending segments at their midpoints: a point on the checked
            // straight segment pulls the spline towards it.
            ++refinements;
            std::vector<JointVector> next;
            std::vector<char> nextZero;
            std::size_t b = 0;
            for (std::size_t i = 0; i < path.size(); ++i) {
                next.push_back(path[i]);
                nextZero.push_back(zero[i]);
                if (b < bad.size() && bad[b] == i && i + 1 < path.size()) {
                    JointVector mid(path[i].size());
                    for (std::size_t k = 0; k < mid.size(); ++k)
                        mid[k] = 0.5 * (path[i][k] + path[i + 1][k]);
                    next.push_back(std::move(mid));
                    nextZero.push_back(0);
                    ++b;
                }
            }
            path = std::move(next);
            zero = std::move(nextZero);
            continue;
        }
        // Fall back to stopping at the knots of offending segments: a Hermite segment with
        // zero end tangents traces its straight chord exactly, which was checked.
        bool changed = false;
        for (std::size_t i : bad) {
            if (i == 0 && !checker->stateValid(path.front()))
                return core::fail(core::badInput("the path's first waypoint is invalid"));
            for (std::size_t k : {i, i + 1})
                if (k < zero.size() && !zero[k]) zero[k] = changed = true;
        }
        if (!changed)
            return core::fail(core::Error(core::ErrorCode::Internal,
                                          "the path's straight segments are not valid at the "
                                          "checker's resolution"));
    }
}

bool trajectoryValid(const JointTrajectory& trajectory, MotionChecker& checker) {
    if (trajectory.empty()) return false;
    return invalidSegments(trajectory, checker, true, false).empty();
}

} // namespace ts::motion
