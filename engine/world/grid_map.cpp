// SPDX-License-Identifier: Apache-2.0
#include "world/grid_map.h"

#include "world/global_poses.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace ts::world {

namespace {

using Point = Eigen::Vector2d;

constexpr int kMaxCellsPerSide = kMaxGridCellsPerSide;
constexpr int kCircleSegments = 16;

double cross(const Point& o, const Point& a, const Point& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Andrew's monotone chain; returns the hull counter-clockwise without repeating the first point.
std::vector<Point> convexHull(std::vector<Point> pts) {
    std::ranges::sort(pts, [](const Point& a, const Point& b) {
        return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    if (pts.size() < 3) return pts;
    std::vector<Point> hull(2 * pts.size());
    std::size_t k = 0;
    for (const auto& p : pts) {
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0)
            --k;
        hull[k++] = p;
    }
    for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i - 1]) <= 0.0)
            --k;
        hull[k++] = pts[i - 1];
    }
    hull.resize(k - 1);
    return hull;
}

void addCircle(std::vector<Point>& pts, const Eigen::Vector3d& centre, const Eigen::Vector3d& axis,
               double radius) {
    // A circumscribed polygon of the disc perpendicular to `axis`, so the projection is
    // conservative.
    Eigen::Vector3d u = axis.unitOrthogonal();
    Eigen::Vector3d v = axis.cross(u);
    const double r = radius / std::cos(M_PI / kCircleSegments);
    for (int i = 0; i < kCircleSegments; ++i) {
        const double a = 2.0 * M_PI * i / kCircleSegments;
        const Eigen::Vector3d p = centre + r * (std::cos(a) * u + std::sin(a) * v);
        pts.emplace_back(p.x(), p.y());
    }
}

std::vector<Point> footprintPoints(const geometry::Shape& shape, const geometry::Pose& pose) {
    std::vector<Point> pts;
    const Eigen::Matrix3d r = pose.rotation();
    if (const auto* b = std::get_if<geometry::Box>(&shape)) {
        const Eigen::Vector3d h = b->halfExtents();
        for (int i = 0; i < 8; ++i) {
            const Eigen::Vector3d c((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(),
                                    (i & 4) ? h.z() : -h.z());
            const Eigen::Vector3d p = pose * c;
            pts.emplace_back(p.x(), p.y());
        }
    } else if (const auto* c = std::get_if<geometry::Cylinder>(&shape)) {
        const Eigen::Vector3d a = r.col(2);
        addCircle(pts, pose.position + 0.5 * c->height * a, a, c->radius);
        addCircle(pts, pose.position - 0.5 * c->height * a, a, c->radius);
    } else if (const auto* s = std::get_if<geometry::Sphere>(&shape)) {
        addCircle(pts, pose.position, Eigen::Vector3d::UnitZ(), s->radius);
    } else if (const auto* cap = std::get_if<geometry::Capsule>(&shape)) {
        const Eigen::Vector3d a = r.col(2);
        addCircle(pts, pose.position + 0.5 * cap->length * a, Eigen::Vector3d::UnitZ(),
                  cap->radius);
        addCircle(pts, pose.position - 0.5 * cap->length * a, Eigen::Vector3d::UnitZ(),
                  cap->radius);
    } else if (const auto* m = std::get_if<geometry::Mesh>(&shape)) {
        if (m->data)
            for (const auto& v : m->data->vertices) {
                const Eigen::Vector3d p = pose * v;
                pts.emplace_back(p.x(), p.y());
            }
    }
    return pts;
}

// Marks every cell whose square meets the convex polygon (separating-axis test).
void rasterise(geometry::Grid2D& grid, const std::vector<Point>& hull) {
    if (hull.empty()) return;
    double x0 = hull[0].x(), x1 = x0, y0 = hull[0].y(), y1 = y0;
    for (const auto& p : hull) {
        x0 = std::min(x0, p.x());
        x1 = std::max(x1, p.x());
        y0 = std::min(y0, p.y());
        y1 = std::max(y1, p.y());
    }
    const geometry::Cell lo = grid.cellAt(x0, y0);
    const geometry::Cell hi = grid.cellAt(x1, y1);
    const int cx0 = std::max(lo.x, 0), cy0 = std::max(lo.y, 0);
    const int cx1 = std::min(hi.x, grid.width - 1), cy1 = std::min(hi.y, grid.height - 1);
    const double res = grid.resolution;
    for (int cy = cy0; cy <= cy1; ++cy)
        for (int cx = cx0; cx <= cx1; ++cx) {
            const double sx0 = grid.originX + cx * res, sy0 = grid.originY + cy * res;
            bool separated = false;
            if (hull.size() >= 3) {
                for (std::size_t i = 0; i < hull.size() && !separated; ++i) {
                    const Point& a = hull[i];
                    const Point& b = hull[(i + 1) % hull.size()];
                    // All four corners strictly right of a CCW edge: outside.
                    bool allRight = true;
                    for (int k = 0; k < 4 && allRight; ++k) {
                        const Point c(sx0 + ((k & 1) ? res : 0.0), sy0 + ((k & 2) ? res : 0.0));
                        if (cross(a, b, c) >= 0.0) allRight = false;
                    }
                    separated = allRight;
                }
            }
            if (!separated) grid.occupied[grid.index({cx, cy})] = 1;
        }
}

// 1-D squared distance transform (Felzenszwalb & Huttenlocher 2012) over f, in place.
void edt1d(std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
           std::vector<double>& z) {
    const int n = static_cast<int>(f.size());
    constexpr double inf = std::numeric_limits<double>::infinity();
    int k = 0;
    int first = -1;
    for (int q = 0; q < n; ++q)
        if (f[q] < inf) {
            first = q;
            break;
        }
    if (first < 0) return; // nothing finite: stays infinite
    v[0] = first;
    z[0] = -inf;
    z[1] = inf;
    for (int q = first + 1; q < n; ++q) {
        if (f[q] == inf) continue;
        double s = 0.0;
        for (;;) {
            const int p = v[k];
            s = ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * q - 2.0 * p);
            if (s <= z[k] && k > 0)
                --k;
            else
                break;
        }
        if (s <= z[k]) { // k == 0 and the new parabola dominates everywhere
            v[0] = q;
            z[0] = -inf;
            z[1] = inf;
            continue;
        }
        ++k;
        v[k] = q;
        z[k] = s;
        z[k + 1] = inf;
    }
    k = 0;
    for (int q = 0; q < n; ++q) {
        while (z[k + 1] < q)
            ++k;
        const double dq = q - v[k];
        d[q] = dq * dq + f[v[k]];
    }
    f.swap(d);
}

bool ignored(const GlobalPoses& tree, const Entity& e, const GridMapOptions& opt) {
    if (opt.ignoreItems && e.kind == EntityKind::Item) return true;
    for (EntityId id : opt.ignore)
        if (tree.isAncestor(id, e.id)) return true;
    return false;
}

} // namespace

geometry::Grid2D projectScene(const Scene& scene, const GridMapOptions& opt) {
    geometry::Grid2D grid;
    grid.resolution =
        (std::isfinite(opt.resolution) && opt.resolution > 1e-4) ? opt.resolution : 0.05;

    struct Part {
        geometry::Shape const* shape;
        geometry::Pose pose;
    };
    std::vector<Part> parts;
    geometry::Aabb bounds;
    const GlobalPoses poses(scene); // one pass: deep support chains stay linear
    scene.forEach([&](const Entity& e) {
        if (e.shapes.empty() || ignored(poses, e, opt)) return;
        const geometry::Pose& world_T_e = poses(e.id);
        for (const auto& s : e.shapes) {
            const geometry::Pose pose = world_T_e * s.entity_T_shape;
            const geometry::Aabb box = geometry::shapeAabb(s.shape, pose);
            if (box.empty() || box.max.z() < opt.minHeight || box.min.z() > opt.maxHeight) continue;
            parts.push_back({&s.shape, pose});
            bounds.extend(box);
        }
    });

    double x0, y0, x1, y1;
    if (opt.area && !opt.area->empty()) {
        x0 = opt.area->min.x();
        y0 = opt.area->min.y();
        x1 = opt.area->max.x();
        y1 = opt.area->max.y();
    } else {
        geometry::Aabb area = bounds;
        for (const auto& p : opt.include)
            area.extend(Eigen::Vector3d(p.x(), p.y(), 0.0));
        if (area.empty()) area = geometry::Aabb(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
        const double pad = std::max(0.0, opt.padding);
        x0 = area.min.x() - pad;
        y0 = area.min.y() - pad;
        x1 = area.max.x() + pad;
        y1 = area.max.y() + pad;
    }
    // Snap the origin to the resolution so maps of the same world line up.
    grid.originX = std::floor(x0 / grid.resolution) * grid.resolution;
    grid.originY = std::floor(y0 / grid.resolution) * grid.resolution;
    // Clamped as doubles: a far-away include point must not overflow the int conversion.
    auto cells = [&](double extent) {
        const double n = std::ceil(extent / grid.resolution);
        return static_cast<int>(
            std::clamp(std::isfinite(n) ? n : 1.0, 1.0, static_cast<double>(kMaxCellsPerSide)));
    };
    grid.width = cells(x1 - grid.originX);
    grid.height = cells(y1 - grid.originY);
    grid.occupied.assign(static_cast<std::size_t>(grid.width) * grid.height, 0);
    for (const auto& part : parts)
        rasterise(grid, convexHull(footprintPoints(*part.shape, part.pose)));
    return grid;
}

geometry::Grid2D dilate(const geometry::Grid2D& grid, double radius,
                        std::vector<float>* distances) {
    geometry::Grid2D out = grid;
    const int w = grid.width, h = grid.height;
    const std::size_t n = static_cast<std::size_t>(w) * h;
    constexpr double inf = std::numeric_limits<double>::infinity();
    std::vector<double> field(n);
    for (std::size_t i = 0; i < n; ++i)
        field[i] = grid.occupied[i] ? 0.0 : inf;
    const int m = std::max(w, h);
    std::vector<double> f(m), d(m), z(m + 1);
    std::vector<int> v(m);
    // Columns then rows.
    f.resize(h);
    d.resize(h);
    for (int x = 0; x < w; ++x) {
        for (int y = 0; y < h; ++y)
            f[y] = field[static_cast<std::size_t>(y) * w + x];
        edt1d(f, d, v, z);
        for (int y = 0; y < h; ++y)
            field[static_cast<std::size_t>(y) * w + x] = f[y];
    }
    f.resize(w);
    d.resize(w);
    for (int y = 0; y < h; ++y) {
        std::copy_n(field.begin() + static_cast<std::ptrdiff_t>(y) * w, w, f.begin());
        edt1d(f, d, v, z);
        std::copy_n(f.begin(), w, field.begin() + static_cast<std::ptrdiff_t>(y) * w);
    }
    const double limit = radius / grid.resolution;
    const double limit2 = limit * limit + 1e-9;
    for (std::size_t i = 0; i < n; ++i)
        out.occupied[i] = field[i] <= limit2 ? 1 : 0;
    if (distances) {
        distances->resize(n);
        for (std::size_t i = 0; i < n; ++i)
            (*distances)[i] = field[i] == inf
                                  ? std::numeric_limits<float>::infinity()
                                  : static_cast<float>(std::sqrt(field[i]) * grid.resolution);
    }
    return out;
}

GridMap buildGridMap(const Scene& scene, const GridMapOptions& options) {
    GridMap map;
    map.occupancy = projectScene(scene, options);
    map.dilated = dilate(map.occupancy, std::max(0.0, options.robotRadius), &map.clearance);
    return map;
}

std::optional<geometry::Cell> nearestFreeCell(const geometry::Grid2D& grid, geometry::Cell from,
                                              double maxRadius) {
    if (grid.width <= 0 || grid.height <= 0) return std::nullopt;
    if (!grid.blocked(from)) return from;
    const int maxR = static_cast<int>(std::ceil(std::max(0.0, maxRadius) / grid.resolution));
    std::optional<geometry::Cell> best;
    long long bestD2 = std::numeric_limits<long long>::max();
    for (int r = 1; r <= maxR; ++r) {
        if (best && static_cast<long long>(r) * r > bestD2) break;
        auto consider = [&](int x, int y) {
            const geometry::Cell c{x, y};
            if (grid.blocked(c)) return;
            const long long dx = x - from.x, dy = y - from.y;
            const long long d2 = dx * dx + dy * dy;
            if (d2 < bestD2) {
                bestD2 = d2;
                best = c;
            }
        };
        for (int dx = -r; dx <= r; ++dx) {
            consider(from.x + dx, from.y - r);
            consider(from.x + dx, from.y + r);
        }
        for (int dy = -r + 1; dy <= r - 1; ++dy) {
            consider(from.x - r, from.y + dy);
            consider(from.x + r, from.y + dy);
        }
    }
    if (best && std::sqrt(static_cast<double>(bestD2)) * grid.resolution > maxRadius + 1e-9)
        return std::nullopt;
    return best;
}

} // namespace ts::world
