// SPDX-License-Identifier: Apache-2.0
#pragma once

// What the renderer draws, as plain data. Built from the world and robot state by
// render/scene_draw.h (or by hand in tests); the renderer owns no world logic.
// Frames: world is z-up, metres. Colours are sRGB in 0..1.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "render/camera.h"

namespace ts::render {

struct Rgba {
    float r = 0.7f;
    float g = 0.7f;
    float b = 0.7f;
    float a = 1.0f;
    friend bool operator==(const Rgba&, const Rgba&) = default;
};

/// A triangle mesh in its own frame. Normals are optional (one per position); without them
/// the renderer computes smooth normals from the triangles. Shared between draw items: the
/// renderer uploads it once and caches it by the object's identity.
struct MeshData {
    std::vector<Eigen::Vector3f> positions;
    std::vector<Eigen::Vector3f> normals;
    std::vector<std::uint32_t> indices; ///< three per triangle
};

enum class ShapeKind : std::uint8_t {
    Box,      ///< size = full extents (x, y, z), centred on the frame
    Sphere,   ///< size.x = radius
    Cylinder, ///< size.x = radius, size.z = length along local z, centred
    Capsule,  ///< size.x = radius, size.z = length of the straight part along z, centred
    Cone,     ///< size.x = base radius, size.z = height; base at z = 0, apex at +z
    Mesh,     ///< mesh, scaled by size (per axis)
};

struct Shape {
    ShapeKind kind = ShapeKind::Box;
    Eigen::Vector3d size = Eigen::Vector3d::Ones();
    std::shared_ptr<const MeshData> mesh; ///< only for ShapeKind::Mesh

    [[nodiscard]] static Shape box(double x, double y, double z);
    [[nodiscard]] static Shape sphere(double radius);
    [[nodiscard]] static Shape cylinder(double radius, double length);
    [[nodiscard]] static Shape capsule(double radius, double length);
    [[nodiscard]] static Shape cone(double radius, double height);
    [[nodiscard]] static Shape fromMesh(std::shared_ptr<const MeshData> mesh,
                                        const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());
};

/// Per-item flags, combined with |.
enum DrawFlag : std::uint32_t {
    kSelected = 1u << 0,    ///< outlined (and slightly tinted)
    kHovered = 1u << 1,     ///< thin outline in the hover colour
    kGhost = 1u << 2,       ///< semi-transparent preview (a goal placement): no shadow
    kTransparent = 1u << 3, ///< drawn blended with the colour's alpha
    kNoShadow = 1u << 4,    ///< casts no shadow
    kNoPick = 1u << 5,      ///< invisible to picking even with an entity id
};

struct DrawItem {
    Shape shape;
    Eigen::Isometry3d world_T_shape = Eigen::Isometry3d::Identity();
    Rgba color;
    std::uint32_t entityId = 0; ///< returned by picking; 0 = not pickable
    std::uint32_t flags = 0;    ///< DrawFlag bits
};

/// A path drawn as a screen-space ribbon of constant pixel width, on top of the depth test.
struct Polyline {
    std::vector<Eigen::Vector3d> points; ///< world, metres
    Rgba color{0.1f, 0.45f, 0.9f, 1.0f};
    float widthPx = 3.0f;            ///< at a 720-pixel-high image; scales with the image height
    bool showThroughObjects = false; ///< when set, hidden parts are drawn faintly
    bool markPoints = false;         ///< a small dot at every vertex
};

/// A fact arrow (e.g. learned (block X Y)): an arc from `from` to `to` with an arrowhead and
/// an optional label at its apex.
struct Arrow {
    Eigen::Vector3d from = Eigen::Vector3d::Zero();
    Eigen::Vector3d to = Eigen::Vector3d::UnitX();
    Rgba color{0.9f, 0.25f, 0.1f, 1.0f};
    std::string label;
    double arcHeight = -1.0; ///< lift of the arc's apex (m); negative: 30 % of the length
};

/// A support surface on hover: a tinted rectangle slightly above the surface, with a border.
struct SurfaceHighlight {
    Eigen::Isometry3d world_T_surface = Eigen::Isometry3d::Identity(); ///< z = normal
    Eigen::Vector2d size = Eigen::Vector2d::Ones(); ///< full extents along x and y (m)
    Rgba color{0.2f, 0.8f, 0.35f, 0.35f};
    std::uint32_t entityId = 0;
};

/// A text label anchored at a world point, drawn in screen space with the built-in font.
struct Label {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    std::string text; ///< printable ASCII; other characters draw as '?'
    Rgba color{0.1f, 0.1f, 0.1f, 1.0f};
    Rgba background{1.0f, 1.0f, 1.0f, 0.8f};
};

struct Lighting {
    Eigen::Vector3d towardsLight = Eigen::Vector3d(0.45, 0.3, 1.0); ///< world, any length
    float ambient = 0.35f;
    float diffuse = 0.75f;
    bool shadows = true;
};

struct Grid {
    bool visible = true;
    double spacing = 0.5;    ///< m between minor lines; every 4th line is a major one
    double halfExtent = 0.0; ///< grid radius (m); 0: fit to the scene. The floor fades out beyond
    Rgba floorColor{0.86f, 0.87f, 0.88f, 1.0f};
    Rgba lineColor{0.55f, 0.57f, 0.6f, 1.0f};
};

struct DrawData {
    Camera camera;
    std::vector<DrawItem> items;
    std::vector<Polyline> polylines;
    std::vector<Arrow> arrows;
    std::vector<SurfaceHighlight> surfaces;
    std::vector<Label> labels;
    Lighting lighting;
    Grid grid;
    Rgba backgroundTop{0.72f, 0.78f, 0.86f, 1.0f};
    Rgba backgroundBottom{0.93f, 0.94f, 0.95f, 1.0f};
    Rgba selectionColor{1.0f, 0.6f, 0.05f, 1.0f};
    Rgba hoverColor{0.2f, 0.65f, 1.0f, 1.0f};
};

/// World-space bounds of the items (and polylines/arrows); empty when there is nothing.
[[nodiscard]] Eigen::AlignedBox3d bounds(const DrawData& data);
/// Points whose view frames the scene: the corners of every item's world bounds, and the
/// polyline and arrow points. Tighter to fit a camera to than the corners of bounds(data).
[[nodiscard]] std::vector<Eigen::Vector3d> framingPoints(const DrawData& data);
/// Bounds of one item's shape in the world.
[[nodiscard]] Eigen::AlignedBox3d bounds(const DrawItem& item);

} // namespace ts::render
