// SPDX-License-Identifier: Apache-2.0
#include "nav/path_follower.h"

#include <algorithm>
#include <cmath>

namespace ts::nav {
namespace {

constexpr double kTurnFirst = 0.15; // rad: larger misalignments are turned out in place

} // namespace

BaseSample BaseTrajectory::sample(double t) const {
    if (knots_.empty()) return {};
    if (t <= knots_.front().time) return knots_.front();
    if (t >= knots_.back().time) {
        BaseSample s = knots_.back();
        s.linear = s.angular = 0;
        return s;
    }
    auto it = std::upper_bound(knots_.begin(), knots_.end(), t,
                               [](double v, const BaseSample& k) { return v < k.time; });
    const BaseSample& b = *it;
    const BaseSample& a = *(it - 1);
    const double d = b.time - a.time;
    const double s = d > 0 ? (t - a.time) / d : 1.0;
    BaseSample out = a;
    out.time = t;
    out.pose.x = a.pose.x + s * (b.pose.x - a.pose.x);
    out.pose.y = a.pose.y + s * (b.pose.y - a.pose.y);
    out.pose.theta = wrapAngle(a.pose.theta + s * wrapAngle(b.pose.theta - a.pose.theta));
    return out;
}

std::vector<BaseSample> BaseTrajectory::sampleAtRate(double rate) const {
    std::vector<BaseSample> out;
    if (knots_.empty() || !(rate > 0)) return out;
    const double T = duration();
    const auto n = static_cast<std::size_t>(std::floor(T * rate + 1e-9));
    for (std::size_t k = 0; k <= n; ++k)
        out.push_back(sample(static_cast<double>(k) / rate));
    if (out.back().time < T - 1e-12) out.push_back(sample(T));
    return out;
}

BaseTrajectory followPath(std::span<const PathPoint> points, const BaseLimits& limits) {
    std::vector<BaseSample> knots;
    if (points.empty()) return BaseTrajectory();
    BaseSample cur;
    cur.pose = points.front().pose;
    cur.pose.theta = wrapAngle(cur.pose.theta);
    knots.push_back(cur);
    const double wmax = limits.maxYawRate;

    const auto turnTo = [&](double theta) {
        const double delta = wrapAngle(theta - knots.back().pose.theta);
        if (std::abs(delta) < 1e-9) return;
        const double dt = std::abs(delta) / wmax;
        knots.back().linear = 0;
        knots.back().angular = delta / dt;
        BaseSample next;
        next.time = knots.back().time + dt;
        next.pose = knots.back().pose;
        next.pose.theta = wrapAngle(next.pose.theta + delta);
        knots.push_back(next);
    };

    for (std::size_t i = 1; i < points.size(); ++i) {
        const PathPoint& p = points[i];
        if (p.drive == Drive::TurnInPlace) {
            turnTo(p.pose.theta);
            continue;
        }
        const double dx = p.pose.x - knots.back().pose.x, dy = p.pose.y - knots.back().pose.y;
        const double dist = std::hypot(dx, dy);
        if (dist < 1e-9) {
            turnTo(p.pose.theta);
            continue;
        }
        const bool forward = p.drive == Drive::Forward;
        const double heading = forward ? std::atan2(dy, dx) : std::atan2(-dy, -dx);
        if (dist > kCrabTolerance &&
            std::abs(wrapAngle(heading - knots.back().pose.theta)) > kTurnFirst)
            turnTo(heading);
        const double endTheta =
            std::abs(wrapAngle(p.pose.theta - heading)) > kTurnFirst + 0.4 ? heading : p.pose.theta;
        const double delta = wrapAngle(endTheta - knots.back().pose.theta);
        const double vmax = forward ? limits.maxForward : limits.maxReverse;
        const double dt = std::max(dist / vmax, std::abs(delta) / wmax);
        knots.back().linear = (forward ? 1.0 : -1.0) * dist / dt;
        knots.back().angular = delta / dt;
        BaseSample next;
        next.time = knots.back().time + dt;
        next.pose = {p.pose.x, p.pose.y, wrapAngle(knots.back().pose.theta + delta)};
        knots.push_back(next);
    }
    knots.back().linear = knots.back().angular = 0;
    return BaseTrajectory(std::move(knots));
}

} // namespace ts::nav
