// SPDX-License-Identifier: Apache-2.0
#include "geometry/shape.h"

#include <cmath>
#include <string>

namespace ts::geometry {

namespace {

bool positiveFinite(double v) {
    return std::isfinite(v) && v > 0.0;
}

template <class... Ts> struct Overloaded : Ts... { using Ts::operator()...; };
// Explicit guide: clang before 17 has no aggregate deduction for this.
template <class... Ts> Overloaded(Ts...) -> Overloaded<Ts...>;

} // namespace

Aabb TriangleMesh::bounds() const {
    Aabb box;
    for (const auto& v : vertices)
        box.extend(v);
    return box;
}

const char* toString(ShapeType type) {
    switch (type) {
    case ShapeType::Box: return "box";
    case ShapeType::Cylinder: return "cylinder";
    case ShapeType::Sphere: return "sphere";
    case ShapeType::Capsule: return "capsule";
    case ShapeType::Mesh: return "mesh";
    }
    return "unknown";
}

Aabb shapeAabb(const Shape& shape, const Pose& world_T_shape) {
    const Eigen::Matrix3d r = world_T_shape.rotation();
    const Eigen::Vector3d& t = world_T_shape.position;
    return std::visit(
        Overloaded{
            [&](const Box& b) {
                const Eigen::Vector3d e = r.cwiseAbs() * b.halfExtents();
                return Aabb(t - e, t + e);
            },
            [&](const Cylinder& c) {
                // Axis z': the disc of radius ρ perpendicular to a has half-extent
                // ρ sqrt(1 - a_i²) along world axis i.
                const Eigen::Vector3d a = r.col(2);
                Eigen::Vector3d e;
                for (int i = 0; i < 3; ++i)
                    e[i] = std::abs(a[i]) * 0.5 * c.height +
                           c.radius * std::sqrt(std::max(0.0, 1.0 - a[i] * a[i]));
                return Aabb(t - e, t + e);
            },
            [&](const Sphere& s) { return Aabb(t.array() - s.radius, t.array() + s.radius); },
            [&](const Capsule& c) {
                const Eigen::Vector3d e = (r.col(2) * 0.5 * c.length).cwiseAbs().array() + c.radius;
                return Aabb(t - e, t + e);
            },
            [&](const Mesh& m) {
                Aabb box;
                if (m.data)
                    for (const auto& v : m.data->vertices)
                        box.extend(world_T_shape * v);
                return box;
            },
        },
        shape);
}

core::Status validateShape(const Shape& shape) {
    return std::visit(
        Overloaded{
            [](const Box& b) -> core::Status {
                for (int i = 0; i < 3; ++i)
                    if (!positiveFinite(b.size[i]))
                        return core::fail(core::badInput(std::string("box size ") + "xyz"[i] +
                                                         " must be positive, got " +
                                                         std::to_string(b.size[i])));
                return {};
            },
            [](const Cylinder& c) -> core::Status {
                if (!positiveFinite(c.radius))
                    return core::fail(core::badInput("cylinder radius must be positive"));
                if (!positiveFinite(c.height))
                    return core::fail(core::badInput("cylinder height must be positive"));
                return {};
            },
            [](const Sphere& s) -> core::Status {
                if (!positiveFinite(s.radius))
                    return core::fail(core::badInput("sphere radius must be positive"));
                return {};
            },
            [](const Capsule& c) -> core::Status {
                if (!positiveFinite(c.radius))
                    return core::fail(core::badInput("capsule radius must be positive"));
                if (!std::isfinite(c.length) || c.length < 0.0)
                    return core::fail(core::badInput("capsule length must not be negative"));
                return {};
            },
            [](const Mesh& m) -> core::Status {
                if (!m.data || m.data->vertices.empty())
                    return core::fail(core::badInput("mesh has no vertices"));
                for (const auto& v : m.data->vertices)
                    if (!v.allFinite())
                        return core::fail(core::badInput("mesh has a non-finite vertex"));
                return {};
            },
        },
        shape);
}

Eigen::Vector3d supportPoint(const Shape& shape, const Eigen::Vector3d& d) {
    auto sgn = [](double v) { return v >= 0.0 ? 1.0 : -1.0; };
    return std::visit(
        Overloaded{
            [&](const Box& b) {
                const Eigen::Vector3d h = b.halfExtents();
                return Eigen::Vector3d(sgn(d.x()) * h.x(), sgn(d.y()) * h.y(), sgn(d.z()) * h.z());
            },
            [&](const Cylinder& c) {
                const double rxy = std::hypot(d.x(), d.y());
                Eigen::Vector3d p(0.0, 0.0, sgn(d.z()) * 0.5 * c.height);
                if (rxy > 0.0) {
                    p.x() = c.radius * d.x() / rxy;
                    p.y() = c.radius * d.y() / rxy;
                }
                return p;
            },
            [&](const Sphere& s) {
                const double n = d.norm();
                return n > 0.0 ? Eigen::Vector3d(d * (s.radius / n))
                               : Eigen::Vector3d(0.0, 0.0, s.radius);
            },
            [&](const Capsule& c) {
                const double n = d.norm();
                const Eigen::Vector3d dir =
                    n > 0.0 ? Eigen::Vector3d(d / n) : Eigen::Vector3d::UnitZ();
                return Eigen::Vector3d(dir * c.radius +
                                       Eigen::Vector3d(0.0, 0.0, sgn(d.z()) * 0.5 * c.length));
            },
            [&](const Mesh& m) {
                Eigen::Vector3d best = Eigen::Vector3d::Zero();
                double bestDot = -std::numeric_limits<double>::infinity();
                if (m.data)
                    for (const auto& v : m.data->vertices) {
                        const double dot = v.dot(d);
                        if (dot > bestDot) {
                            bestDot = dot;
                            best = v;
                        }
                    }
                return best;
            },
        },
        shape);
}

double shapeVolume(const Shape& shape) {
    return std::visit(
        Overloaded{
            [](const Box& b) { return b.size.prod(); },
            [](const Cylinder& c) { return M_PI * c.radius * c.radius * c.height; },
            [](const Sphere& s) { return 4.0 / 3.0 * M_PI * s.radius * s.radius * s.radius; },
            [](const Capsule& c) {
                return M_PI * c.radius * c.radius * (c.length + 4.0 / 3.0 * c.radius);
            },
            [](const Mesh& m) { return m.data ? m.data->bounds().size().prod() : 0.0; },
        },
        shape);
}

} // namespace ts::geometry
