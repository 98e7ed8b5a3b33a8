// SPDX-License-Identifier: Apache-2.0
#include "render/demo_scene.h"

#include <cmath>
#include <numbers>

namespace ts::render {
namespace {

Eigen::Isometry3d at(double x, double y, double z, double yaw = 0.0) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(x, y, z);
    t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return t;
}

void addTable(DrawData& d, std::uint32_t id, double x, double y, double w, double depth, double h) {
    const Rgba wood{0.62f, 0.45f, 0.3f, 1.0f};
    d.items.push_back({Shape::box(w, depth, 0.04), at(x, y, h - 0.02), wood, id, 0});
    for (double sx : {-1.0, 1.0})
        for (double sy : {-1.0, 1.0})
            d.items.push_back(
                {Shape::box(0.05, 0.05, h - 0.04),
                 at(x + sx * (w / 2 - 0.05), y + sy * (depth / 2 - 0.05), (h - 0.04) / 2), wood, id,
                 0});
}

} // namespace

DrawData demoDrawData(bool overlays) {
    DrawData d;
    addTable(d, 1, 1.2, 0.0, 1.2, 0.8, 0.75);
    // A shelf: two boards on side panels.
    const Rgba shelf{0.78f, 0.78f, 0.74f, 1.0f};
    for (double z : {0.3, 0.7, 1.1})
        d.items.push_back({Shape::box(0.4, 1.0, 0.03), at(-0.3, 1.4, z), shelf, 2, 0});
    for (double y : {0.9, 1.9})
        d.items.push_back({Shape::box(0.4, 0.03, 1.2), at(-0.3, y, 0.6), shelf, 2, 0});
    // Items on the table.
    const double top = 0.75;
    d.items.push_back({Shape::box(0.06, 0.06, 0.06),
                       at(1.0, -0.15, top + 0.03, 0.3),
                       {0.85f, 0.2f, 0.15f, 1},
                       10,
                       0});
    d.items.push_back(
        {Shape::box(0.06, 0.06, 0.06), at(1.15, 0.1, top + 0.03), {0.2f, 0.45f, 0.85f, 1}, 11, 0});
    d.items.push_back(
        {Shape::cylinder(0.035, 0.14), at(1.4, -0.1, top + 0.07), {0.2f, 0.7f, 0.3f, 1}, 12, 0});
    d.items.push_back(
        {Shape::sphere(0.04), at(1.45, 0.2, top + 0.04), {0.95f, 0.8f, 0.15f, 1}, 13, 0});
    d.items.push_back({Shape::box(0.06, 0.06, 0.06),
                       at(-0.3, 1.2, 0.7 + 0.015 + 0.03),
                       {0.6f, 0.3f, 0.75f, 1},
                       14,
                       0});
    // A robot stand-in: base, torso, head, an arm of capsules.
    const Rgba white{0.92f, 0.92f, 0.92f, 1.0f};
    const Rgba dark{0.25f, 0.26f, 0.28f, 1.0f};
    d.items.push_back({Shape::cylinder(0.27, 0.3), at(0.2, -0.2, 0.15), white, 100, 0});
    d.items.push_back({Shape::box(0.25, 0.3, 0.7), at(0.15, -0.2, 0.65), dark, 100, 0});
    d.items.push_back({Shape::sphere(0.11), at(0.17, -0.2, 1.15), white, 100, 0});
    Eigen::Isometry3d arm = at(0.45, -0.2, 0.95);
    arm.linear() = Eigen::AngleAxisd(std::numbers::pi / 2.0 - 0.4, Eigen::Vector3d::UnitY())
                       .toRotationMatrix();
    d.items.push_back({Shape::capsule(0.05, 0.35), arm, dark, 100, 0});

    if (overlays) {
        // Select the red cube, ghost its goal on the shelf.
        for (auto& item : d.items)
            if (item.entityId == 10) item.flags |= kSelected;
        d.items.push_back({Shape::box(0.06, 0.06, 0.06),
                           at(-0.3, 1.55, 0.3 + 0.015 + 0.03),
                           {0.85f, 0.2f, 0.15f, 1},
                           0,
                           kGhost});
        Polyline base;
        base.points = {{0.2, -0.2, 0.01}, {0.0, 0.3, 0.01}, {0.2, 0.8, 0.01}, {0.35, 1.3, 0.01}};
        base.color = {0.1f, 0.45f, 0.95f, 1.0f};
        base.markPoints = true;
        d.polylines.push_back(base);
        Polyline ee;
        for (int i = 0; i <= 20; ++i) {
            const double t = double(i) / 20.0;
            ee.points.push_back({0.6 + 0.4 * t, -0.2 + 0.05 * t,
                                 0.95 - 0.1 * t + 0.25 * std::sin(t * std::numbers::pi)});
        }
        ee.color = {0.95f, 0.55f, 0.1f, 1.0f};
        ee.widthPx = 2.5f;
        d.polylines.push_back(ee);
        Arrow block;
        block.from = {1.15, 0.1, top + 0.07};
        block.to = {1.0, -0.15, top + 0.07};
        block.label = "block c2 c1";
        d.arrows.push_back(block);
        SurfaceHighlight s;
        s.world_T_surface = at(-0.3, 1.4, 0.3 + 0.015);
        s.size = {0.38, 0.96};
        d.surfaces.push_back(s);
        d.labels.push_back({{0.17, -0.2, 1.3}, "tiago", {0.1f, 0.1f, 0.1f, 1}, {1, 1, 1, 0.75f}});
    }
    setView(d.camera, NamedView::Iso, framingPoints(d), 16.0 / 9.0);
    return d;
}

} // namespace ts::render
