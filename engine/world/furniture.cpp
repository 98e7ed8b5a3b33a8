// SPDX-License-Identifier: Apache-2.0
#include "world/furniture.h"

#include <array>
#include <cmath>
#include <string>
#include <type_traits>

namespace ts::world {

namespace {

bool positiveFinite(double v) {
    return std::isfinite(v) && v > 0.0;
}

ShapeInstance box(std::string name, double sx, double sy, double sz, double x, double y, double z) {
    return {geometry::Box{Eigen::Vector3d(sx, sy, sz)}, geometry::Pose::fromXyz(x, y, z),
            std::move(name)};
}

void buildTable(Entity& e) {
    const TableParams& p = e.table;
    const double t = p.topThickness;
    const double leg = p.legSize;
    const double legHeight = p.height - t;
    e.shapes.clear();
    e.shapes.push_back(box("top", p.width, p.depth, t, 0.0, 0.0, p.height - 0.5 * t));
    const double lx = 0.5 * p.width - 0.5 * leg;
    const double ly = 0.5 * p.depth - 0.5 * leg;
    int n = 1;
    for (double sy : {-1.0, 1.0})
        for (double sx : {-1.0, 1.0})
            e.shapes.push_back(box("leg-" + std::to_string(n++), leg, leg, legHeight, sx * lx,
                                   sy * ly, 0.5 * legHeight));
    e.surfaces = {
        SupportSurface{"top", geometry::Pose::fromXyz(0.0, 0.0, p.height), p.width, p.depth, 0.0}};
}

void buildShelf(Entity& e) {
    const ShelfParams& p = e.shelf;
    const double t = p.thickness;
    const double innerW = p.width - 2.0 * t;
    const double innerD = p.back ? p.depth - t : p.depth;
    const double innerY = p.back ? -0.5 * t : 0.0; // open side faces -y, back at +y
    e.shapes.clear();
    e.shapes.push_back(
        box("side-left", t, p.depth, p.height, -0.5 * p.width + 0.5 * t, 0.0, 0.5 * p.height));
    e.shapes.push_back(
        box("side-right", t, p.depth, p.height, 0.5 * p.width - 0.5 * t, 0.0, 0.5 * p.height));
    if (p.back)
        e.shapes.push_back(
            box("back", innerW, t, p.height, 0.0, 0.5 * p.depth - 0.5 * t, 0.5 * p.height));
    e.shapes.push_back(box("roof", innerW, innerD, t, 0.0, innerY, p.height - 0.5 * t));
    e.surfaces.clear();
    for (int i = 0; i < p.boards; ++i) {
        const double top = p.bottom + i * p.spacing;
        const std::string name = "board-" + std::to_string(i + 1);
        e.shapes.push_back(box(name, innerW, innerD, t, 0.0, innerY, top - 0.5 * t));
        const double ceiling = i + 1 < p.boards ? top + p.spacing - t : p.height - t;
        e.surfaces.push_back(SupportSurface{name, geometry::Pose::fromXyz(0.0, innerY, top), innerW,
                                            innerD, ceiling - top});
    }
}

} // namespace

core::Status validate(const TableParams& p) {
    if (!positiveFinite(p.width) || !positiveFinite(p.depth) || !positiveFinite(p.height))
        return core::fail(core::badInput("table width, depth and height must be positive"));
    if (!positiveFinite(p.topThickness) || p.topThickness >= p.height)
        return core::fail(
            core::badInput("table top thickness must be positive and below the height"));
    if (!positiveFinite(p.legSize) || 2.0 * p.legSize > std::min(p.width, p.depth))
        return core::fail(core::badInput("table legs must be positive and fit under the top"));
    return {};
}

core::Status validate(const ShelfParams& p) {
    if (!positiveFinite(p.width) || !positiveFinite(p.depth) || !positiveFinite(p.height))
        return core::fail(core::badInput("shelf width, depth and height must be positive"));
    if (!positiveFinite(p.thickness) || 3.0 * p.thickness >= std::min(p.width, p.depth) ||
        2.0 * p.thickness >= p.height)
        return core::fail(core::badInput("shelf board thickness must be positive and small "
                                         "against the shelf's size"));
    if (p.boards < 1 || p.boards > 64)
        return core::fail(core::badInput("a shelf needs between 1 and 64 boards"));
    if (!std::isfinite(p.bottom) || p.bottom < p.thickness)
        return core::fail(core::badInput("the lowest board must be at least one board "
                                         "thickness above the floor"));
    if (!positiveFinite(p.spacing) || p.spacing <= p.thickness)
        return core::fail(core::badInput("board spacing must exceed the board thickness"));
    const double last = p.bottom + (p.boards - 1) * p.spacing;
    if (last >= p.height - p.thickness - 1e-9)
        return core::fail(core::badInput("the boards do not fit: the highest board's top is at " +
                                         std::to_string(last) + " m but the roof starts at " +
                                         std::to_string(p.height - p.thickness) + " m"));
    return {};
}

namespace {

// Shared by makeTable and makeShelf: validates the parameters (errors name the piece) and
// builds the boards and legs.
template <class Params>
core::Result<Entity> makeFurniture(std::string name, const Params& params,
                                   const geometry::Pose& parent_T_piece) {
    constexpr bool kTable = std::is_same_v<Params, TableParams>;
    if (auto s = validate(params); !s) {
        core::Error e = s.error();
        e.within(std::string(kTable ? "table '" : "shelf '") + name + "'");
        return core::fail(std::move(e));
    }
    Entity e;
    e.name = std::move(name);
    e.kind = EntityKind::Furniture;
    e.local = parent_T_piece;
    if constexpr (kTable) {
        e.furniture = FurnitureType::Table;
        e.table = params;
        e.colour = Colour{0.55, 0.38, 0.22, 1.0};
        buildTable(e);
    } else {
        e.furniture = FurnitureType::Shelf;
        e.shelf = params;
        e.colour = Colour{0.62, 0.47, 0.30, 1.0};
        buildShelf(e);
    }
    return e;
}

} // namespace

core::Result<Entity> makeTable(std::string name, const TableParams& params,
                               const geometry::Pose& parent_T_table) {
    return makeFurniture(std::move(name), params, parent_T_table);
}

core::Result<Entity> makeShelf(std::string name, const ShelfParams& params,
                               const geometry::Pose& parent_T_shelf) {
    return makeFurniture(std::move(name), params, parent_T_shelf);
}

core::Status rebuildFurniture(Entity& entity) {
    switch (entity.furniture) {
    case FurnitureType::Table:
        if (auto s = validate(entity.table); !s) return s;
        buildTable(entity);
        return {};
    case FurnitureType::Shelf:
        if (auto s = validate(entity.shelf); !s) return s;
        buildShelf(entity);
        return {};
    case FurnitureType::None: return {};
    }
    return {};
}

std::optional<SupportSurface> topSurfaceOf(const Entity& entity) {
    geometry::Aabb box;
    for (const auto& s : entity.shapes)
        box.extend(geometry::shapeAabb(s.shape, s.entity_T_shape));
    if (box.empty()) return std::nullopt;
    const Eigen::Vector3d c = box.centre();
    const Eigen::Vector3d size = box.size();
    return SupportSurface{"top", geometry::Pose::fromXyz(c.x(), c.y(), box.max.z()), size.x(),
                          size.y(), 0.0};
}

std::optional<SupportSurface> flatTopSurfaceOf(const Entity& entity) {
    constexpr double kFlat = 2e-3; // m: how far below the top a face point may lie
    geometry::Aabb box;
    for (const auto& s : entity.shapes)
        box.extend(geometry::shapeAabb(s.shape, s.entity_T_shape));
    if (box.empty()) return std::nullopt;
    const double top = box.max.z();
    geometry::Aabb face; // the flat face's extent in x/y (z = top)
    for (const auto& s : entity.shapes) {
        const geometry::Aabb b = geometry::shapeAabb(s.shape, s.entity_T_shape);
        if (b.max.z() < top - kFlat) continue; // ends below the top: does not matter
        const Eigen::Matrix3d r = s.entity_T_shape.orientation.toRotationMatrix();
        auto vertical = [&](int axis) { return std::abs(r.col(axis).z()) > 1.0 - 1e-6; };
        if (std::holds_alternative<geometry::Box>(s.shape)) {
            if (!vertical(0) && !vertical(1) && !vertical(2)) return std::nullopt;
            face.extend(b);
        } else if (const auto* c = std::get_if<geometry::Cylinder>(&s.shape)) {
            if (!vertical(2)) return std::nullopt;
            // The inscribed square of the disc: a footprint inside it is fully supported.
            const Eigen::Vector3d p = s.entity_T_shape.position;
            const double h = c->radius / std::sqrt(2.0);
            face.extend(Eigen::Vector3d(p.x() - h, p.y() - h, top));
            face.extend(Eigen::Vector3d(p.x() + h, p.y() + h, top));
        } else if (const auto* m = std::get_if<geometry::Mesh>(&s.shape)) {
            if (!m->data) return std::nullopt;
            geometry::Aabb tri;
            double area = 0.0;
            for (const auto& t : m->data->triangles) {
                std::array<Eigen::Vector3d, 3> v;
                bool high = true;
                for (int k = 0; k < 3; ++k) {
                    v[k] = s.entity_T_shape * m->data->vertices[t[k]];
                    high = high && v[k].z() >= top - kFlat;
                }
                if (!high) continue;
                area += 0.5 * std::abs((v[1] - v[0]).head<2>().x() * (v[2] - v[0]).head<2>().y() -
                                       (v[1] - v[0]).head<2>().y() * (v[2] - v[0]).head<2>().x());
                for (const auto& p : v)
                    tri.extend(p);
            }
            if (tri.empty()) return std::nullopt;
            const Eigen::Vector3d ts = tri.size();
            if (area < 0.5 * ts.x() * ts.y()) return std::nullopt;
            face.extend(tri);
        } else {
            return std::nullopt; // sphere, capsule: no flat top
        }
    }
    const Eigen::Vector3d size = face.size();
    if (face.empty() || size.x() < 0.01 || size.y() < 0.01) return std::nullopt;
    const Eigen::Vector3d c = face.centre();
    return SupportSurface{"top", geometry::Pose::fromXyz(c.x(), c.y(), top), size.x(), size.y(),
                          0.0};
}

void refreshTopSurface(Entity& entity, bool carries) {
    if (entity.furniture != FurnitureType::None) return;
    entity.surfaces.clear();
    auto top = entity.kind == EntityKind::Furniture || carries ? topSurfaceOf(entity)
                                                               : flatTopSurfaceOf(entity);
    if (top) entity.surfaces.push_back(*top);
}

} // namespace ts::world
