// SPDX-License-Identifier: Apache-2.0
#pragma once

// A rigid transform as position + unit quaternion. `a_T_b` is the pose of frame b in frame a;
// composition reads left to right: world_T_tool = world_T_base * base_T_tool.

#include <cmath>

#include <Eigen/Geometry>

namespace ts::geometry {

struct Pose {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity(); ///< unit quaternion

    Pose() = default;
    Pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) : position(p), orientation(q) {}
    explicit Pose(const Eigen::Vector3d& p) : position(p) {}
    explicit Pose(const Eigen::Isometry3d& iso)
        : position(iso.translation()), orientation(Eigen::Quaterniond(iso.linear())) {
        orientation.normalize();
    }

    [[nodiscard]] static Pose identity() { return {}; }
    [[nodiscard]] static Pose fromXyz(double x, double y, double z) {
        return Pose(Eigen::Vector3d(x, y, z));
    }
    /// Translation plus a rotation of `yaw` radians about +z (a base pose on the floor).
    [[nodiscard]] static Pose fromXyzYaw(double x, double y, double z, double yaw) {
        return {Eigen::Vector3d(x, y, z),
                Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))};
    }

    [[nodiscard]] Eigen::Isometry3d isometry() const {
        Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
        iso.linear() = orientation.toRotationMatrix();
        iso.translation() = position;
        return iso;
    }
    [[nodiscard]] Eigen::Matrix3d rotation() const { return orientation.toRotationMatrix(); }

    [[nodiscard]] Pose inverse() const {
        const Eigen::Quaterniond qi = orientation.conjugate();
        return {qi * (-position), qi};
    }
    /// Maps a point given in this pose's child frame into its parent frame.
    [[nodiscard]] Eigen::Vector3d operator*(const Eigen::Vector3d& p) const {
        return orientation * p + position;
    }
    [[nodiscard]] Eigen::Vector3d rotate(const Eigen::Vector3d& v) const { return orientation * v; }
    [[nodiscard]] Pose operator*(const Pose& b) const {
        Eigen::Quaterniond q = orientation * b.orientation;
        // Renormalise only when rounding has drifted: a product with an exact unit (e.g. the
        // identity) then stays bit-identical, so save -> load -> save is a fixed point.
        if (std::abs(q.squaredNorm() - 1.0) > 1e-12) q.normalize();
        return {orientation * b.position + position, q};
    }

    /// Rotation about +z of the frame's x axis projected onto the floor (radians, (-pi, pi]).
    [[nodiscard]] double yaw() const {
        const Eigen::Vector3d x = orientation * Eigen::Vector3d::UnitX();
        return std::atan2(x.y(), x.x());
    }

    [[nodiscard]] bool isApprox(const Pose& o, double tol = 1e-9) const {
        return (position - o.position).norm() <= tol &&
               std::abs(std::abs(orientation.dot(o.orientation)) - 1.0) <= tol;
    }
    /// Exact equality (q and -q are different here; use isApprox for rotation equivalence).
    friend bool operator==(const Pose& a, const Pose& b) {
        return a.position == b.position && a.orientation.coeffs() == b.orientation.coeffs();
    }
};

} // namespace ts::geometry
