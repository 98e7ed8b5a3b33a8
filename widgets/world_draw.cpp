// SPDX-License-Identifier: Apache-2.0
#include "world_draw.h"

#include <variant>

namespace ts::widgets {

namespace {

render::Rgba toRgba(const world::Colour& c, float alpha) {
    return {float(c.r), float(c.g), float(c.b), float(c.a) * alpha};
}

} // namespace

std::shared_ptr<const render::MeshData> WorldDrawBuilder::meshFor(const geometry::Mesh& mesh) {
    if (!mesh.data) return nullptr;
    auto it = meshes_.find(mesh.data.get());
    if (it != meshes_.end()) return it->second;
    auto data = std::make_shared<render::MeshData>();
    data->positions.reserve(mesh.data->vertices.size());
    for (const auto& v : mesh.data->vertices)
        data->positions.push_back(v.cast<float>());
    data->indices.reserve(mesh.data->triangles.size() * 3);
    for (const auto& t : mesh.data->triangles)
        for (auto i : t)
            data->indices.push_back(i);
    meshes_[mesh.data.get()] = data;
    return data;
}

void WorldDrawBuilder::appendEntity(const world::Scene& scene, const world::Entity& e,
                                    std::uint32_t flags, render::DrawData& out,
                                    const geometry::Pose* world_T_entity, float alpha) {
    const geometry::Pose pose = world_T_entity ? *world_T_entity : scene.globalPose(e.id);
    for (const auto& s : e.shapes) {
        render::DrawItem item;
        item.entityId = toId(e.id);
        item.flags = flags;
        item.color = toRgba(e.colour, alpha);
        if (alpha < 1.0f) item.flags |= render::kTransparent;
        item.world_T_shape = (pose * s.entity_T_shape).isometry();
        bool ok = true;
        std::visit(
            [&](const auto& shape) {
                using S = std::decay_t<decltype(shape)>;
                if constexpr (std::is_same_v<S, geometry::Box>)
                    item.shape = render::Shape::box(shape.size.x(), shape.size.y(), shape.size.z());
                else if constexpr (std::is_same_v<S, geometry::Cylinder>)
                    item.shape = render::Shape::cylinder(shape.radius, shape.height);
                else if constexpr (std::is_same_v<S, geometry::Sphere>)
                    item.shape = render::Shape::sphere(shape.radius);
                else if constexpr (std::is_same_v<S, geometry::Capsule>)
                    item.shape = render::Shape::capsule(shape.radius, shape.length);
                else {
                    auto m = meshFor(shape);
                    if (!m)
                        ok = false;
                    else
                        item.shape = render::Shape::fromMesh(std::move(m));
                }
            },
            s.shape);
        if (ok) out.items.push_back(std::move(item));
    }
}

void WorldDrawBuilder::build(const world::WorldDocument& world, const WorldDrawOptions& options,
                             render::DrawData& out) {
    out.items.clear();
    out.surfaces.clear();
    const world::Scene& scene = world.scene;
    scene.forEach([&](const world::Entity& e) {
        const Id id = toId(e.id);
        if (options.hidden.contains(id)) return;
        std::uint32_t flags = 0;
        if (options.selected.contains(id)) flags |= render::kSelected;
        if (options.hovered == id) flags |= render::kHovered;
        if (options.unpickable.contains(id)) flags |= render::kNoPick;
        appendEntity(scene, e, flags, out);
        if (options.highlightSurfaces) {
            for (const auto& s : e.surfaces) {
                const auto pose = scene.surfacePose(e.id, s.name);
                if (!pose) continue;
                render::SurfaceHighlight h;
                h.world_T_surface = pose->isometry();
                h.size = {s.sizeX, s.sizeY};
                h.entityId = id;
                if (options.hovered == id)
                    h.color = {0.2f, 0.85f, 0.35f, 0.55f};
                else
                    h.color = {0.2f, 0.75f, 0.35f, 0.22f};
                out.surfaces.push_back(h);
            }
        }
    });
    for (const auto& [id, pose] : options.ghosts)
        if (const auto* e = scene.find(toEntityId(id)))
            appendEntity(scene, *e, render::kGhost | render::kNoPick, out, &pose);
    if (options.drawRobot && !options.hidden.contains(kRobotId)) {
        std::uint32_t flags = 0;
        if (options.selected.contains(kRobotId)) flags |= render::kSelected;
        if (options.hovered == kRobotId) flags |= render::kHovered;
        if (options.unpickable.contains(kRobotId)) flags |= render::kNoPick;
        if (robot_ && robot_->loaded())
            robot_->append(robot_->startConfiguration(world.robot), kRobotId, flags, out);
        else
            appendRobotSilhouette(world.robot.x, world.robot.y, world.robot.yaw, flags, out);
    }
}

void appendRobotSilhouette(double x, double y, double yaw, std::uint32_t flags,
                           render::DrawData& out, float alpha) {
    // TIAGo's published outline: base ⌀0.54 m × 0.3 m, torso column to ~1.1 m, head on top.
    const Eigen::Isometry3d base = geometry::Pose::fromXyzYaw(x, y, 0.0, yaw).isometry();
    auto add = [&](render::Shape shape, const Eigen::Vector3d& at, render::Rgba colour) {
        render::DrawItem item;
        item.shape = std::move(shape);
        item.world_T_shape = base * Eigen::Translation3d(at);
        item.color = colour;
        item.color.a *= alpha;
        item.entityId = kRobotId;
        item.flags = flags | (alpha < 1.0f ? render::kTransparent : 0u);
        out.items.push_back(std::move(item));
    };
    const render::Rgba white{0.92f, 0.92f, 0.9f, 1.0f};
    const render::Rgba dark{0.18f, 0.19f, 0.21f, 1.0f};
    add(render::Shape::cylinder(0.27, 0.28), {0, 0, 0.16}, white);
    add(render::Shape::box(0.26, 0.28, 0.62), {-0.06, 0, 0.61}, dark);
    add(render::Shape::box(0.30, 0.32, 0.12), {-0.04, 0, 0.98}, white);
    add(render::Shape::sphere(0.11), {-0.02, 0, 1.16}, dark);
    add(render::Shape::box(0.32, 0.08, 0.08), {0.14, -0.14, 0.92}, white);
    // A nose showing the heading.
    add(render::Shape::cone(0.05, 0.10), {0.27, 0, 0.18}, render::Rgba{1.0f, 0.55f, 0.1f, 1.0f});
    out.items.back().world_T_shape = base * Eigen::Translation3d(0.24, 0, 0.18) *
                                     Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY());
}

} // namespace ts::widgets

#include "robot/robot_model.h"
#include "robot/tiago.h"

namespace ts::widgets {

RobotDrawer::RobotDrawer() {
    auto model = robot::tiago::loadTiago();
    if (model) {
        model_ = *model;
        data_ = std::make_unique<robot::KinematicsData>(*model_);
    }
}

RobotDrawer::~RobotDrawer() = default;

int RobotDrawer::nq() const {
    return model_ ? model_->nq() : 3;
}

int RobotDrawer::qIndex(const std::string& joint) const {
    if (!model_) return -1;
    auto i = model_->qIndex(joint);
    return i ? *i : -1;
}

Eigen::VectorXd RobotDrawer::startConfiguration(const world::RobotStart& start) const {
    if (!model_) return Eigen::Vector3d(start.x, start.y, start.yaw);
    Eigen::VectorXd q = model_->neutral();
    for (const std::string& name : {start.armPose, std::string("home")}) {
        if (name.empty()) continue;
        if (auto named = model_->namedConfiguration(name)) {
            q = *named;
            break;
        }
    }
    robot::tiago::setBase(q, start.x, start.y, start.yaw);
    return q;
}

void RobotDrawer::append(const Eigen::VectorXd& q, std::uint32_t pickId, std::uint32_t flags,
                         render::DrawData& out, float alpha) {
    if (!model_ || q.size() != model_->nq()) {
        const double x = q.size() > 0 ? q[0] : 0, y = q.size() > 1 ? q[1] : 0,
                     yaw = q.size() > 2 ? q[2] : 0;
        const std::size_t before = out.items.size();
        appendRobotSilhouette(x, y, yaw, flags, out, alpha);
        for (std::size_t i = before; i < out.items.size(); ++i)
            out.items[i].entityId = pickId;
        return;
    }
    robot::forwardKinematics(*model_, *data_, q);
    for (std::size_t l = 0; l < model_->links().size(); ++l) {
        const auto& link = model_->links()[l];
        for (const auto& v : link.visuals) {
            render::DrawItem item;
            bool ok = true;
            std::visit(
                [&](const auto& g) {
                    using G = std::decay_t<decltype(g)>;
                    if constexpr (std::is_same_v<G, robot::Box>)
                        item.shape = render::Shape::box(g.size.x(), g.size.y(), g.size.z());
                    else if constexpr (std::is_same_v<G, robot::Cylinder>)
                        item.shape = render::Shape::cylinder(g.radius, g.length);
                    else if constexpr (std::is_same_v<G, robot::Sphere>)
                        item.shape = render::Shape::sphere(g.radius);
                    else if constexpr (std::is_same_v<G, robot::Capsule>)
                        item.shape = render::Shape::capsule(g.radius, g.length);
                    else
                        ok = false;
                },
                v.geometry);
            if (!ok) continue;
            item.world_T_shape = data_->world_T_frame[l] * v.link_T_geometry;
            if (v.rgba)
                item.color = {float((*v.rgba)[0]), float((*v.rgba)[1]), float((*v.rgba)[2]),
                              float((*v.rgba)[3])};
            else
                item.color = {0.85f, 0.85f, 0.85f, 1.0f};
            item.color.a *= alpha;
            item.entityId = pickId;
            item.flags = flags | (alpha < 1.0f ? render::kTransparent : 0u);
            out.items.push_back(std::move(item));
        }
    }
}

Eigen::Isometry3d RobotDrawer::graspPose(const Eigen::VectorXd& q) {
    if (!model_ || q.size() != model_->nq()) return Eigen::Isometry3d::Identity();
    robot::forwardKinematics(*model_, *data_, q);
    return data_->world_T_frame[std::size_t(model_->graspFrame())];
}

} // namespace ts::widgets
