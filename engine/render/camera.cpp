// SPDX-License-Identifier: Apache-2.0
#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace ts::render {
namespace {

constexpr double kMaxPitch = std::numbers::pi / 2.0;
constexpr double kMinDistance = 0.05;
constexpr double kMaxDistance = 500.0;

void updateClipPlanes(Camera& camera, double radius) {
    camera.nearPlane = std::max(0.01, camera.distance * 0.02);
    camera.farPlane = camera.distance + 6.0 * radius + 60.0;
}

} // namespace

Eigen::Vector3d Camera::eye() const {
    const double cp = std::cos(pitch);
    return target +
           distance * Eigen::Vector3d(cp * std::cos(yaw), cp * std::sin(yaw), std::sin(pitch));
}

Eigen::Vector3d Camera::forward() const {
    return (target - eye()).normalized();
}

Eigen::Vector3d Camera::right() const {
    return Eigen::Vector3d(-std::sin(yaw), std::cos(yaw), 0.0);
}

Eigen::Vector3d Camera::up() const {
    return right().cross(forward()).normalized();
}

Eigen::Matrix4d Camera::view() const {
    const Eigen::Vector3d r = right();
    const Eigen::Vector3d u = up();
    const Eigen::Vector3d f = forward();
    const Eigen::Vector3d e = eye();
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    m.block<1, 3>(0, 0) = r.transpose();
    m.block<1, 3>(1, 0) = u.transpose();
    m.block<1, 3>(2, 0) = -f.transpose();
    m(0, 3) = -r.dot(e);
    m(1, 3) = -u.dot(e);
    m(2, 3) = f.dot(e);
    return m;
}

Eigen::Matrix4d Camera::projection(double aspect) const {
    const double f = 1.0 / std::tan(fovY / 2.0);
    const double n = nearPlane;
    const double fa = std::max(farPlane, nearPlane * 1.001);
    Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
    p(0, 0) = f / std::max(aspect, 1e-6);
    p(1, 1) = f;
    p(2, 2) = (fa + n) / (n - fa);
    p(2, 3) = 2.0 * fa * n / (n - fa);
    p(3, 2) = -1.0;
    return p;
}

std::optional<NamedView> parseNamedView(std::string_view name) {
    if (name == "iso") return NamedView::Iso;
    if (name == "top") return NamedView::Top;
    if (name == "front") return NamedView::Front;
    if (name == "side") return NamedView::Side;
    return std::nullopt;
}

const char* toString(NamedView view) {
    switch (view) {
    case NamedView::Iso: return "iso";
    case NamedView::Top: return "top";
    case NamedView::Front: return "front";
    case NamedView::Side: return "side";
    }
    return "iso";
}

void orbit(Camera& camera, double dYaw, double dPitch) {
    camera.yaw = std::remainder(camera.yaw + dYaw, 2.0 * std::numbers::pi);
    camera.pitch = std::clamp(camera.pitch + dPitch, -kMaxPitch, kMaxPitch);
}

void pan(Camera& camera, double dxPx, double dyPx, int heightPx) {
    const double metresPerPixel =
        2.0 * camera.distance * std::tan(camera.fovY / 2.0) / double(std::max(heightPx, 1));
    camera.target += (-dxPx * camera.right() + dyPx * camera.up()) * metresPerPixel;
}

void zoom(Camera& camera, double factor) {
    if (!(factor > 0.0) || !std::isfinite(factor)) return;
    const double before = camera.distance;
    camera.distance = std::clamp(camera.distance * factor, kMinDistance, kMaxDistance);
    camera.nearPlane = std::max(0.01, camera.nearPlane * camera.distance / before);
    camera.farPlane = std::max(camera.nearPlane * 10.0, camera.farPlane + camera.distance - before);
}

void fitTo(Camera& camera, const Eigen::AlignedBox3d& box, double aspect) {
    std::vector<Eigen::Vector3d> corners;
    if (!box.isEmpty())
        for (int i = 0; i < 8; ++i)
            corners.push_back(box.corner(Eigen::AlignedBox3d::CornerType(i)));
    fitTo(camera, corners, aspect);
}

void fitTo(Camera& camera, const std::vector<Eigen::Vector3d>& points, double aspect) {
    Eigen::AlignedBox3d box;
    for (const auto& p : points)
        box.extend(p);
    if (box.isEmpty()) {
        camera.target = Eigen::Vector3d(0.0, 0.0, 0.5);
        camera.distance = 5.0;
        updateClipPlanes(camera, 2.0);
        return;
    }
    const double radius = std::max(0.5 * box.diagonal().norm(), 0.05);
    const double tanY = std::tan(camera.fovY / 2.0);
    const double tanX = tanY * std::max(aspect, 1e-3);
    const Eigen::Vector3d r = camera.right();
    const Eigen::Vector3d u = camera.up();
    const Eigen::Vector3d f = camera.forward();
    // Centre the points' extent across the view, then take the smallest distance at which
    // every point projects inside it with a margin: a point at offset p from the target
    // needs d >= |p.r| / tanX - p.f (and likewise along up).
    double minR = 1e300, maxR = -1e300, minU = 1e300, maxU = -1e300;
    for (const auto& p : points) {
        const Eigen::Vector3d q = p - box.center();
        minR = std::min(minR, q.dot(r));
        maxR = std::max(maxR, q.dot(r));
        minU = std::min(minU, q.dot(u));
        maxU = std::max(maxU, q.dot(u));
    }
    camera.target = box.center() + r * 0.5 * (minR + maxR) + u * 0.5 * (minU + maxU);
    double needed = 0.0;
    for (const auto& point : points) {
        const Eigen::Vector3d p = point - camera.target;
        needed = std::max({needed, std::abs(p.dot(r)) * 1.06 / tanX - p.dot(f),
                           std::abs(p.dot(u)) * 1.06 / tanY - p.dot(f)});
    }
    camera.distance = std::clamp(needed, kMinDistance, kMaxDistance);
    updateClipPlanes(camera, radius);
}

void setView(Camera& camera, NamedView view, const Eigen::AlignedBox3d& box, double aspect) {
    std::vector<Eigen::Vector3d> corners;
    if (!box.isEmpty())
        for (int i = 0; i < 8; ++i)
            corners.push_back(box.corner(Eigen::AlignedBox3d::CornerType(i)));
    setView(camera, view, corners, aspect);
}

void setView(Camera& camera, NamedView view, const std::vector<Eigen::Vector3d>& points,
             double aspect) {
    constexpr double pi = std::numbers::pi;
    switch (view) {
    case NamedView::Iso:
        camera.yaw = -pi / 4.0 - 0.35;
        camera.pitch = 0.6155; // atan(1/sqrt(2)): the true isometric elevation
        break;
    case NamedView::Top:
        camera.yaw = -pi / 2.0;
        camera.pitch = kMaxPitch;
        break;
    case NamedView::Front:
        camera.yaw = -pi / 2.0;
        camera.pitch = 0.12;
        break;
    case NamedView::Side:
        camera.yaw = 0.0;
        camera.pitch = 0.12;
        break;
    }
    fitTo(camera, points, aspect);
}

Ray pixelRay(const Camera& camera, double x, double y, int width, int height) {
    const double w = double(std::max(width, 1));
    const double h = double(std::max(height, 1));
    const double ndcX = 2.0 * x / w - 1.0;
    const double ndcY = 1.0 - 2.0 * y / h;
    const double t = std::tan(camera.fovY / 2.0);
    const Eigen::Vector3d dir =
        camera.forward() + camera.right() * ndcX * t * (w / h) + camera.up() * ndcY * t;
    return Ray{camera.eye(), dir.normalized()};
}

} // namespace ts::render
