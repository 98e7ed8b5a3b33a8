// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <algorithm>
#include <limits>

#include <Eigen/Core>

namespace ts::geometry {

/// Axis-aligned bounding box. A default-constructed box is empty (min > max).
struct Aabb {
    Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d max = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());

    Aabb() = default;
    Aabb(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) : min(lo), max(hi) {}

    [[nodiscard]] bool empty() const {
        return !(min.x() <= max.x() && min.y() <= max.y() && min.z() <= max.z());
    }
    void extend(const Eigen::Vector3d& p) {
        min = min.cwiseMin(p);
        max = max.cwiseMax(p);
    }
    void extend(const Aabb& b) {
        if (b.empty()) return;
        min = min.cwiseMin(b.min);
        max = max.cwiseMax(b.max);
    }
    [[nodiscard]] Aabb inflated(double margin) const {
        if (empty()) return *this;
        return {min.array() - margin, max.array() + margin};
    }
    [[nodiscard]] bool intersects(const Aabb& b) const {
        return !empty() && !b.empty() && (min.array() <= b.max.array()).all() &&
               (b.min.array() <= max.array()).all();
    }
    [[nodiscard]] bool contains(const Eigen::Vector3d& p) const {
        return (min.array() <= p.array()).all() && (p.array() <= max.array()).all();
    }
    [[nodiscard]] Eigen::Vector3d centre() const { return 0.5 * (min + max); }
    [[nodiscard]] Eigen::Vector3d size() const {
        return empty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(max - min);
    }
};

} // namespace ts::geometry
