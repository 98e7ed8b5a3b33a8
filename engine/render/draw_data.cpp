// SPDX-License-Identifier: Apache-2.0
#include "render/draw_data.h"

#include <algorithm>

namespace ts::render {

Shape Shape::box(double x, double y, double z) {
    return {ShapeKind::Box, {x, y, z}, nullptr};
}
Shape Shape::sphere(double radius) {
    return {ShapeKind::Sphere, {radius, radius, radius}, nullptr};
}
Shape Shape::cylinder(double radius, double length) {
    return {ShapeKind::Cylinder, {radius, radius, length}, nullptr};
}
Shape Shape::capsule(double radius, double length) {
    return {ShapeKind::Capsule, {radius, radius, length}, nullptr};
}
Shape Shape::cone(double radius, double height) {
    return {ShapeKind::Cone, {radius, radius, height}, nullptr};
}
Shape Shape::fromMesh(std::shared_ptr<const MeshData> mesh, const Eigen::Vector3d& scale) {
    return {ShapeKind::Mesh, scale, std::move(mesh)};
}

Eigen::AlignedBox3d bounds(const DrawItem& item) {
    Eigen::AlignedBox3d local;
    const Eigen::Vector3d s = item.shape.size;
    switch (item.shape.kind) {
    case ShapeKind::Box: local = {-0.5 * s, 0.5 * s}; break;
    case ShapeKind::Sphere:
        local = {-Eigen::Vector3d::Constant(s.x()), Eigen::Vector3d::Constant(s.x())};
        break;
    case ShapeKind::Cylinder:
        local = {Eigen::Vector3d(-s.x(), -s.x(), -0.5 * s.z()),
                 Eigen::Vector3d(s.x(), s.x(), 0.5 * s.z())};
        break;
    case ShapeKind::Capsule:
        local = {Eigen::Vector3d(-s.x(), -s.x(), -0.5 * s.z() - s.x()),
                 Eigen::Vector3d(s.x(), s.x(), 0.5 * s.z() + s.x())};
        break;
    case ShapeKind::Cone:
        local = {Eigen::Vector3d(-s.x(), -s.x(), 0.0), Eigen::Vector3d(s.x(), s.x(), s.z())};
        break;
    case ShapeKind::Mesh:
        if (item.shape.mesh)
            for (const auto& p : item.shape.mesh->positions)
                local.extend(p.cast<double>().cwiseProduct(s));
        break;
    }
    Eigen::AlignedBox3d world;
    if (local.isEmpty()) return world;
    for (int i = 0; i < 8; ++i)
        world.extend(item.world_T_shape * local.corner(Eigen::AlignedBox3d::CornerType(i)));
    return world;
}

std::vector<Eigen::Vector3d> framingPoints(const DrawData& data) {
    std::vector<Eigen::Vector3d> points;
    for (const auto& item : data.items) {
        const auto b = bounds(item);
        if (b.isEmpty()) continue;
        for (int i = 0; i < 8; ++i)
            points.push_back(b.corner(Eigen::AlignedBox3d::CornerType(i)));
    }
    for (const auto& line : data.polylines)
        points.insert(points.end(), line.points.begin(), line.points.end());
    for (const auto& a : data.arrows) {
        points.push_back(a.from);
        points.push_back(a.to);
    }
    return points;
}

Eigen::AlignedBox3d bounds(const DrawData& data) {
    Eigen::AlignedBox3d box;
    for (const auto& item : data.items) {
        const auto b = bounds(item);
        if (!b.isEmpty()) box.extend(b);
    }
    for (const auto& line : data.polylines)
        for (const auto& p : line.points)
            box.extend(p);
    for (const auto& a : data.arrows) {
        box.extend(a.from);
        box.extend(a.to);
    }
    return box;
}

} // namespace ts::render
