// SPDX-License-Identifier: Apache-2.0
#pragma once

// An orbit camera around a target point, z-up world, and the controls a viewport needs.

#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

namespace ts::render {

struct Camera {
    Eigen::Vector3d target = Eigen::Vector3d(0.0, 0.0, 0.5); ///< world point orbited (m)
    double distance = 5.0;                                   ///< eye to target (m)
    double yaw = -2.2;   ///< azimuth of the eye around world z from +x (rad)
    double pitch = 0.55; ///< elevation of the eye above the xy plane (rad), |pitch| <= pi/2
    double fovY = 0.7;   ///< vertical field of view (rad)
    double nearPlane = 0.05;
    double farPlane = 200.0;

    [[nodiscard]] Eigen::Vector3d eye() const;
    /// Unit vectors of the camera frame in the world: right, up, and forward (eye → target).
    [[nodiscard]] Eigen::Vector3d right() const;
    [[nodiscard]] Eigen::Vector3d up() const;
    [[nodiscard]] Eigen::Vector3d forward() const;
    [[nodiscard]] Eigen::Matrix4d view() const; ///< world → eye (OpenGL convention)
    [[nodiscard]] Eigen::Matrix4d projection(double aspect) const; ///< perspective, GL clip
};

enum class NamedView : unsigned char { Iso, Top, Front, Side };

[[nodiscard]] std::optional<NamedView> parseNamedView(std::string_view name);
[[nodiscard]] const char* toString(NamedView view);

/// Rotates the eye around the target: dYaw about world z, dPitch up (rad). Pitch is clamped.
void orbit(Camera& camera, double dYaw, double dPitch);
/// Moves the target (and eye) in the view plane by a drag of (dx, dy) pixels (x right,
/// y down) so that the point under the cursor follows it, for a viewport `heightPx` high.
void pan(Camera& camera, double dxPx, double dyPx, int heightPx);
/// Moves the eye towards the target: factor < 1 zooms in. Distance stays within limits.
void zoom(Camera& camera, double factor);
/// Keeps the direction, moves target and distance so the box fills the view.
void fitTo(Camera& camera, const Eigen::AlignedBox3d& box, double aspect);
/// Keeps the direction, moves target and distance so all points are in view.
void fitTo(Camera& camera, const std::vector<Eigen::Vector3d>& points, double aspect);
/// Sets the direction of a named view, then fits the box.
void setView(Camera& camera, NamedView view, const Eigen::AlignedBox3d& box, double aspect);
/// Sets the direction of a named view, then fits the points.
void setView(Camera& camera, NamedView view, const std::vector<Eigen::Vector3d>& points,
             double aspect);

/// A ray through pixel (x, y) (top-left origin) of a width x height viewport.
struct Ray {
    Eigen::Vector3d origin;
    Eigen::Vector3d direction; ///< unit
};
[[nodiscard]] Ray pixelRay(const Camera& camera, double x, double y, int width, int height);

} // namespace ts::render
