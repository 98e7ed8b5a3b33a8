// SPDX-License-Identifier: Apache-2.0
#include "render/scene_draw.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <numbers>
#include <variant>

#include "geometry/mesh_import.h"
#include "world/global_poses.h"

namespace ts::render {
namespace {

template <class... Ts> struct Overloaded : Ts... { using Ts::operator()...; };

/// Converted meshes, keyed by the source mesh's address and checked against a weak pointer
/// so a freed and reused address is never mistaken for the old mesh. Stable MeshData
/// objects let the renderer cache their GPU copies across frames.
class MeshCache {
public:
    std::shared_ptr<const MeshData>
    convert(const std::shared_ptr<const geometry::TriangleMesh>& m) {
        if (!m) return nullptr;
        const std::lock_guard lock(mutex_);
        auto it = byMesh_.find(m.get());
        if (it != byMesh_.end() && !it->second.source.expired()) return it->second.data;
        auto data = std::make_shared<MeshData>();
        data->positions.reserve(m->vertices.size());
        for (const auto& v : m->vertices)
            data->positions.push_back(v.cast<float>());
        data->indices.reserve(m->triangles.size() * 3);
        for (const auto& t : m->triangles)
            data->indices.insert(data->indices.end(), t.begin(), t.end());
        if (byMesh_.size() > 4096) byMesh_.clear();
        byMesh_[m.get()] = Entry{m, data};
        return data;
    }

    std::shared_ptr<const MeshData> fromFile(const std::string& path) {
        {
            const std::lock_guard lock(mutex_);
            auto it = byPath_.find(path);
            if (it != byPath_.end()) return it->second;
        }
        std::shared_ptr<const MeshData> data;
        if (auto mesh = geometry::importMesh(path)) data = convert(*mesh);
        const std::lock_guard lock(mutex_);
        byPath_[path] = data; // a failure is remembered too: not retried every frame
        return data;
    }

    static MeshCache& instance() {
        static MeshCache cache;
        return cache;
    }

private:
    struct Entry {
        std::weak_ptr<const geometry::TriangleMesh> source;
        std::shared_ptr<const MeshData> data;
    };
    std::mutex mutex_;
    std::map<const geometry::TriangleMesh*, Entry> byMesh_;
    std::map<std::string, std::shared_ptr<const MeshData>> byPath_;
};

Shape toShape(const geometry::Shape& shape) {
    return std::visit(
        Overloaded{
            [](const geometry::Box& b) { return Shape::box(b.size.x(), b.size.y(), b.size.z()); },
            [](const geometry::Cylinder& c) { return Shape::cylinder(c.radius, c.height); },
            [](const geometry::Sphere& s) { return Shape::sphere(s.radius); },
            [](const geometry::Capsule& c) { return Shape::capsule(c.radius, c.length); },
            [](const geometry::Mesh& m) {
                return Shape::fromMesh(MeshCache::instance().convert(m.data));
            }},
        shape);
}

bool contains(const std::vector<world::EntityId>& ids, world::EntityId id) {
    return std::find(ids.begin(), ids.end(), id) != ids.end();
}

/// Top centre of an entity's world bounds (where arrows and labels attach).
Eigen::Vector3d topOf(const geometry::Aabb& box, const geometry::Pose& world_T_entity) {
    if (box.empty()) return world_T_entity.position;
    return {0.5 * (box.min.x() + box.max.x()), 0.5 * (box.min.y() + box.max.y()), box.max.z()};
}

} // namespace

Rgba toRgba(const world::Colour& c) {
    return {float(c.r), float(c.g), float(c.b), float(c.a)};
}

void addEntityAt(DrawData& data, const world::Entity& entity, const geometry::Pose& world_T_entity,
                 std::uint32_t flags, std::uint32_t pick) {
    const Eigen::Isometry3d world_T_e = world_T_entity.isometry();
    for (const auto& instance : entity.shapes) {
        DrawItem item;
        item.shape = toShape(instance.shape);
        if (item.shape.kind == ShapeKind::Mesh && !item.shape.mesh) continue;
        item.world_T_shape = world_T_e * instance.entity_T_shape.isometry();
        item.color = toRgba(entity.colour);
        item.entityId = pick;
        item.flags = flags;
        data.items.push_back(std::move(item));
    }
}

void addScene(DrawData& data, const world::Scene& scene, const SceneDrawOptions& options) {
    const world::GlobalPoses poses(scene); // one pass: deep support chains stay linear
    scene.forEach([&](const world::Entity& e) {
        if (contains(options.hidden, e.id)) return;
        std::uint32_t flags = 0;
        const bool hovered = contains(options.hovered, e.id);
        if (contains(options.selected, e.id)) flags |= kSelected;
        if (hovered) flags |= kHovered;
        if (contains(options.unpickable, e.id)) flags |= kNoPick;
        addEntityAt(data, e, poses(e.id), flags, pickId(e.id));
        if (options.labelItems && e.kind == world::EntityKind::Item) {
            Label label;
            label.position =
                topOf(poses.worldAabb(e.id), poses(e.id)) + Eigen::Vector3d(0, 0, 0.02);
            label.text = e.name;
            data.labels.push_back(std::move(label));
        }
        if (options.highlightSurfaces)
            for (const auto& s : e.surfaces)
                addSurfaceHighlight(data, scene, {e.id, s.name},
                                    hovered ? kSurfaceHoverTint : kSurfaceTint);
    });
    for (const auto& [id, pose] : options.ghosts)
        if (const world::Entity* e = scene.find(id))
            addEntityAt(data, *e, pose, kGhost | kNoPick, pickId(id));
}

void addRobotSilhouette(DrawData& data, double x, double y, double yaw, std::uint32_t flags,
                        std::uint32_t pick) {
    // TIAGo's published outline: base 0.54 m across, 0.3 m high, torso column to ~1.1 m,
    // head on top.
    const Eigen::Isometry3d base = geometry::Pose::fromXyzYaw(x, y, 0.0, yaw).isometry();
    auto add = [&](Shape shape, const Eigen::Isometry3d& base_T_shape, Rgba colour) {
        DrawItem item;
        item.shape = std::move(shape);
        item.world_T_shape = base * base_T_shape;
        item.color = colour;
        item.entityId = pick;
        item.flags = flags;
        data.items.push_back(std::move(item));
    };
    auto at = [](double px, double py, double pz) {
        return Eigen::Isometry3d(Eigen::Translation3d(px, py, pz));
    };
    const Rgba white{0.92f, 0.92f, 0.9f, 1.0f};
    const Rgba dark{0.18f, 0.19f, 0.21f, 1.0f};
    add(Shape::cylinder(0.27, 0.28), at(0, 0, 0.16), white);
    add(Shape::box(0.26, 0.28, 0.62), at(-0.06, 0, 0.61), dark);
    add(Shape::box(0.30, 0.32, 0.12), at(-0.04, 0, 0.98), white);
    add(Shape::sphere(0.11), at(-0.02, 0, 1.16), dark);
    add(Shape::box(0.32, 0.08, 0.08), at(0.14, -0.14, 0.92), white);
    add(Shape::cone(0.05, 0.10),
        at(0.24, 0, 0.18) * Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitY()),
        Rgba{1.0f, 0.55f, 0.1f, 1.0f});
}

DrawData fromScene(const world::Scene& scene, const SceneDrawOptions& options, NamedView view,
                   double aspect) {
    DrawData data;
    addScene(data, scene, options);
    setView(data.camera, view, framingPoints(data), aspect);
    return data;
}

std::vector<Eigen::Isometry3d> robotFramePoses(const robot::RobotModel& model,
                                               const Eigen::VectorXd& q) {
    robot::KinematicsData kin(model);
    if (q.size() != model.nq() || !q.allFinite()) {
        robot::forwardKinematics(model, kin, model.neutral());
    } else {
        robot::forwardKinematics(model, kin, q);
    }
    return kin.world_T_frame;
}

void addRobot(DrawData& data, const robot::RobotModel& model, const Eigen::VectorXd& q,
              const RobotDrawOptions& options, const world::Scene* scene) {
    const std::vector<Eigen::Isometry3d> poses = robotFramePoses(model, q);
    for (int f = 0; f < model.linkCount(); ++f) {
        for (const auto& visual : model.link(f).visuals) {
            DrawItem item;
            item.world_T_shape = poses[std::size_t(f)] * visual.link_T_geometry;
            item.entityId = options.pickId;
            item.flags = options.flags;
            item.color = options.defaultColour;
            if (visual.rgba)
                item.color = {float((*visual.rgba)[0]), float((*visual.rgba)[1]),
                              float((*visual.rgba)[2]), float((*visual.rgba)[3])};
            bool ok = true;
            std::visit(
                Overloaded{[&](const robot::Box& b) {
                               item.shape = Shape::box(b.size.x(), b.size.y(), b.size.z());
                           },
                           [&](const robot::Cylinder& c) {
                               item.shape = Shape::cylinder(c.radius, c.length);
                           },
                           [&](const robot::Sphere& s) { item.shape = Shape::sphere(s.radius); },
                           [&](const robot::Capsule& c) {
                               item.shape = Shape::capsule(c.radius, c.length);
                           },
                           [&](const robot::Mesh& m) {
                               auto mesh = m.path.empty() ? nullptr
                                                          : MeshCache::instance().fromFile(m.path);
                               ok = mesh != nullptr;
                               item.shape = Shape::fromMesh(std::move(mesh), m.scale);
                           }},
                visual.geometry);
            if (ok) data.items.push_back(std::move(item));
        }
    }
    if (scene == nullptr) return;
    for (const auto& a : options.attached) {
        const world::Entity* entity = scene->find(a.item);
        const robot::FrameId frame = a.frame >= 0 ? a.frame : model.graspFrame();
        if (entity == nullptr || frame < 0 || frame >= model.linkCount()) continue;
        const geometry::Pose world_T_item =
            geometry::Pose(poses[std::size_t(frame)]) * a.frame_T_item;
        addEntityAt(data, *entity, world_T_item, options.flags, pickId(a.item));
    }
}

void addSurfaceHighlight(DrawData& data, const world::Scene& scene,
                         const world::SurfaceRef& surface, const Rgba& colour) {
    const world::Entity* owner = scene.find(surface.owner);
    if (owner == nullptr) return;
    const world::SupportSurface* s = owner->surface(surface.surface);
    const auto pose = scene.surfacePose(surface.owner, surface.surface);
    if (s == nullptr || !pose) return;
    SurfaceHighlight h;
    h.world_T_surface = pose->isometry();
    h.size = {s->sizeX, s->sizeY};
    h.color = colour;
    h.entityId = pickId(surface.owner);
    data.surfaces.push_back(h);
}

void addBlockArrow(DrawData& data, const world::Scene& scene, world::EntityId blocker,
                   world::EntityId blocked, std::string label) {
    const world::Entity* a = scene.find(blocker);
    const world::Entity* b = scene.find(blocked);
    if (a == nullptr || b == nullptr) return;
    Arrow arrow;
    arrow.from =
        topOf(scene.worldAabb(blocker), scene.globalPose(blocker)) + Eigen::Vector3d(0, 0, 0.01);
    arrow.to =
        topOf(scene.worldAabb(blocked), scene.globalPose(blocked)) + Eigen::Vector3d(0, 0, 0.01);
    arrow.label = label.empty() ? "block " + a->name + " " + b->name : std::move(label);
    data.arrows.push_back(std::move(arrow));
}

void addBasePath(DrawData& data, const std::vector<Eigen::Vector3d>& xyYaw, const Rgba& colour) {
    Polyline line;
    for (const auto& p : xyYaw)
        line.points.emplace_back(p.x(), p.y(), 0.01);
    line.color = colour;
    line.widthPx = 3.0f;
    if (line.points.size() >= 2) data.polylines.push_back(std::move(line));
}

void addFramePath(DrawData& data, const robot::RobotModel& model,
                  const std::vector<Eigen::VectorXd>& path, robot::FrameId frame,
                  const Rgba& colour) {
    if (frame < 0 || frame >= model.linkCount()) return;
    Polyline line;
    robot::KinematicsData kin(model);
    for (const auto& q : path) {
        if (q.size() != model.nq() || !q.allFinite()) continue;
        robot::forwardKinematics(model, kin, q, frame);
        line.points.push_back(kin.world_T_frame[std::size_t(frame)].translation());
    }
    line.color = colour;
    line.widthPx = 2.5f;
    line.showThroughObjects = true;
    if (line.points.size() >= 2) data.polylines.push_back(std::move(line));
}

Eigen::VectorXd startConfiguration(const robot::RobotModel& model, const world::RobotStart& start) {
    return robot::startConfiguration(model, start.x, start.y, start.yaw, start.armPose);
}

DrawData fromWorld(const world::WorldDocument& doc, const robot::RobotModel* robot, NamedView view,
                   double aspect) {
    DrawData data;
    addScene(data, doc.scene);
    if (robot != nullptr) addRobot(data, *robot, startConfiguration(*robot, doc.robot));
    setView(data.camera, view, framingPoints(data), aspect);
    return data;
}

} // namespace ts::render
