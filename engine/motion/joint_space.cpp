// SPDX-License-Identifier: Apache-2.0
#include "motion/joint_space.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "motion/state_validity.h"

namespace ts::motion {

core::Status JointSpace::validate() const {
    const std::size_t n = names.size();
    if (n == 0) return core::fail(core::badInput("joint space has no joints"));
    if (lower.size() != n || upper.size() != n || maxVelocity.size() != n)
        return core::fail(core::badInput("joint space: " + std::to_string(n) + " names but " +
                                         std::to_string(lower.size()) + " lower, " +
                                         std::to_string(upper.size()) + " upper and " +
                                         std::to_string(maxVelocity.size()) + " velocity limits"));
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(lower[i]) || !std::isfinite(upper[i]) || lower[i] > upper[i])
            return core::fail(core::badInput("joint '" + names[i] + "': limits [" +
                                             std::to_string(lower[i]) + ", " +
                                             std::to_string(upper[i]) + "] are not a range"));
        if (!std::isfinite(maxVelocity[i]) || maxVelocity[i] <= 0)
            return core::fail(
                core::badInput("joint '" + names[i] + "': velocity limit must be positive"));
    }
    if (!stepScale.empty()) {
        if (stepScale.size() != n)
            return core::fail(core::badInput("joint space: " + std::to_string(n) + " names but " +
                                             std::to_string(stepScale.size()) + " step scales"));
        for (std::size_t i = 0; i < n; ++i)
            if (!std::isfinite(stepScale[i]) || stepScale[i] <= 0)
                return core::fail(
                    core::badInput("joint '" + names[i] + "': step scale must be positive"));
    }
    return {};
}

double JointSpace::scaledDelta(std::span<const double> a, std::span<const double> b) const {
    if (stepScale.empty()) return maxJointDelta(a, b);
    double m = 0;
    for (std::size_t i = 0; i < a.size() && i < stepScale.size(); ++i)
        m = std::max(m, std::abs(a[i] - b[i]) / stepScale[i]);
    return m;
}

bool JointSpace::contains(std::span<const double> q, double tolerance) const {
    if (q.size() != dimension()) return false;
    for (std::size_t i = 0; i < q.size(); ++i)
        if (!(q[i] >= lower[i] - tolerance && q[i] <= upper[i] + tolerance)) return false;
    return true;
}

int JointSpace::indexOf(const std::string& name) const {
    auto it = std::find(names.begin(), names.end(), name);
    return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

JointSpace tiagoArmTorsoSpace() {
    JointSpace s;
    s.names = {"torso_lift_joint", "arm_1_joint", "arm_2_joint", "arm_3_joint",
               "arm_4_joint",      "arm_5_joint", "arm_6_joint", "arm_7_joint"};
    s.lower = {0.0, 0.0, -1.570796, -3.534292, -0.392699, -2.094395, -1.413717, -2.094395};
    s.upper = {0.35, 2.748894, 1.090831, 1.570796, 2.356194, 2.094395, 1.413717, 2.094395};
    s.maxVelocity = {0.07, 1.95, 1.95, 2.35, 2.35, 1.95, 1.76, 1.76};
    return s;
}

double jointDistance(std::span<const double> a, std::span<const double> b) {
    double s = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        s += (a[i] - b[i]) * (a[i] - b[i]);
    return std::sqrt(s);
}

double maxJointDelta(std::span<const double> a, std::span<const double> b) {
    double m = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        m = std::max(m, std::abs(a[i] - b[i]));
    return m;
}

MotionChecker::MotionChecker(const JointSpace& space, StateValidity& validity, double resolution)
    : space_(&space), validity_(&validity), resolution_(resolution > 0 ? resolution : 0.01),
      scratch_(space.dimension()) {}

bool MotionChecker::stateValid(std::span<const double> q) {
    ++checks_;
    if (!space_->contains(q)) return false;
    return validity_->valid(q);
}

bool MotionChecker::motionValid(std::span<const double> a, std::span<const double> b) {
    const double delta = space_->scaledDelta(a, b);
    const int steps = std::max(1, static_cast<int>(std::ceil(delta / resolution_)));
    // End state first (most likely to fail), then bisection order so collisions are found
    // early: the van der Corput sequence over the interior samples.
    if (!stateValid(b)) return false;
    if (steps == 1) return true;
    // Breadth-first bisection of the interior samples 1..steps-1: coarse samples first, so
    // a collision is usually found after few checks.
    std::vector<int>& order = order_;
    std::vector<std::pair<int, int>>& queue = queue_;
    order.clear();
    queue.assign(1, {0, steps});
    for (std::size_t head = 0; head < queue.size(); ++head) {
        const auto [lo, hi] = queue[head];
        if (hi - lo < 2) continue;
        const int mid = lo + (hi - lo) / 2;
        order.push_back(mid);
        queue.emplace_back(lo, mid);
        queue.emplace_back(mid, hi);
    }
    for (int s : order) {
        const double t = static_cast<double>(s) / steps;
        for (std::size_t i = 0; i < scratch_.size(); ++i)
            scratch_[i] = a[i] + t * (b[i] - a[i]);
        if (!stateValid(scratch_)) return false;
    }
    return true;
}

bool MotionChecker::pathValid(std::span<const JointVector> path) {
    if (path.empty()) return false;
    if (!stateValid(path.front())) return false;
    for (std::size_t i = 1; i < path.size(); ++i)
        if (!motionValid(path[i - 1], path[i])) return false;
    return true;
}

} // namespace ts::motion
