// SPDX-License-Identifier: Apache-2.0
#include "ik/robot_collision.h"

#include <algorithm>

#include "geometry/mesh_import.h"

namespace ts::ik {

using collision::ObjectId;
using robot::FrameId;

namespace {

std::uint32_t raw(ObjectId id) {
    return static_cast<std::uint32_t>(id);
}

std::optional<geometry::Shape> toShape(const robot::Geometry& g, double pad,
                                       const core::LogSink& log, const std::string& link) {
    if (const auto* b = std::get_if<robot::Box>(&g))
        return geometry::Box{b->size + Eigen::Vector3d::Constant(2 * pad)};
    if (const auto* c = std::get_if<robot::Cylinder>(&g))
        return geometry::Cylinder{c->radius + pad, c->length + 2 * pad};
    if (const auto* s = std::get_if<robot::Sphere>(&g)) return geometry::Sphere{s->radius + pad};
    if (const auto* c = std::get_if<robot::Capsule>(&g))
        return geometry::Capsule{c->radius + pad, c->length};
    const auto& m = std::get<robot::Mesh>(g);
    if (m.path.empty()) {
        log.warning("link '" + link + "': mesh '" + m.filename + "' not found, no collision");
        return std::nullopt;
    }
    auto mesh = geometry::importMesh(m.path, 1.0);
    if (!mesh) {
        log.warning("link '" + link + "': " + mesh.error().format());
        return std::nullopt;
    }
    auto scaled = std::make_shared<geometry::TriangleMesh>(**mesh);
    for (auto& v : scaled->vertices)
        v = v.cwiseProduct(m.scale);
    geometry::Mesh out;
    out.data = std::move(scaled);
    out.source = m.path;
    return geometry::Shape(std::move(out));
}

} // namespace

RobotCollision::RobotCollision(robot::RobotModelPtr model, collision::CollisionWorld& world,
                               RobotCollisionOptions options, const core::LogSink& log)
    : model_(std::move(model)), world_(&world), options_(std::move(options)), kin_(*model_) {
    linkObjects_.resize(std::size_t(model_->linkCount()));
    robot::forwardKinematics(*model_, kin_, model_->neutral());
    addLinkShapes(log);
    configurePairs();
}

RobotCollision::~RobotCollision() {
    detach();
    for (const Part& p : parts_)
        world_->remove(p.id);
}

void RobotCollision::addLinkShapes(const core::LogSink& log) {
    const robot::RobotModel& m = *model_;
    for (FrameId f = 0; f < m.linkCount(); ++f) {
        const robot::Link& link = m.link(f);
        int k = 0;
        for (const auto& c : link.collisions) {
            auto shape = toShape(c.geometry, options_.padding, log, link.name);
            if (!shape) continue;
            if (auto ok = geometry::validateShape(*shape); !ok) {
                log.warning("link '" + link.name + "': " + ok.error().message);
                continue;
            }
            collision::ObjectInfo info;
            info.group = collision::kRobotGroup;
            info.owner = std::uint64_t(f);
            info.name =
                link.collisions.size() > 1 ? link.name + "#" + std::to_string(k) : link.name;
            const Eigen::Isometry3d world_T =
                kin_.world_T_frame[std::size_t(f)] * c.link_T_geometry;
            const ObjectId id = world_->add(*shape, geometry::Pose(world_T), info);
            parts_.push_back({id, f, c.link_T_geometry});
            linkObjects_[std::size_t(f)].push_back(id);
            linkOfObject_[raw(id)] = f;
            ++k;
        }
    }
}

void RobotCollision::configurePairs() {
    const robot::RobotModel& m = *model_;
    const std::size_t n = std::size_t(m.linkCount());
    checked_.assign(n, std::vector<char>(n, 0));
    auto hasGeometry = [&](FrameId f) { return !linkObjects_[std::size_t(f)].empty(); };
    if (!options_.checkedPairs.empty()) {
        for (const auto& [a, b] : options_.checkedPairs) {
            auto fa = m.findFrame(a), fb = m.findFrame(b);
            if (!fa || !fb || *fa == *fb) continue;
            checked_[std::size_t(*fa)][std::size_t(*fb)] = 1;
            checked_[std::size_t(*fb)][std::size_t(*fa)] = 1;
        }
    } else if (!m.selfCollisionPairs().empty()) {
        for (const auto& [a, b] : m.selfCollisionPairs()) {
            checked_[std::size_t(a)][std::size_t(b)] = 1;
            checked_[std::size_t(b)][std::size_t(a)] = 1;
        }
    } else {
        // Rigid body of each link: the top link reached through fixed joints.
        std::vector<FrameId> body(n), geoParent(n, -1);
        for (FrameId f = 0; f < FrameId(n); ++f) {
            FrameId b = f;
            while (m.link(b).parent >= 0 &&
                   m.joint(m.link(b).joint).type == robot::JointType::Fixed)
                b = m.link(b).parent;
            body[std::size_t(f)] = b;
            FrameId p = m.link(f).parent;
            while (p >= 0 && !hasGeometry(p))
                p = m.link(p).parent;
            geoParent[std::size_t(f)] = p;
        }
        for (FrameId a = 0; a < FrameId(n); ++a)
            for (FrameId b = a + 1; b < FrameId(n); ++b) {
                if (!hasGeometry(a) || !hasGeometry(b)) continue;
                if (body[std::size_t(a)] == body[std::size_t(b)]) continue;
                if (geoParent[std::size_t(a)] == b || geoParent[std::size_t(b)] == a) continue;
                checked_[std::size_t(a)][std::size_t(b)] =
                    checked_[std::size_t(b)][std::size_t(a)] = 1;
            }
    }
    if (!options_.selfCollision)
        for (auto& row : checked_)
            std::fill(row.begin(), row.end(), 0);
    for (std::size_t i = 0; i < parts_.size(); ++i)
        for (std::size_t j = i + 1; j < parts_.size(); ++j) {
            const FrameId a = parts_[i].link, b = parts_[j].link;
            const bool check = a != b && checked_[std::size_t(a)][std::size_t(b)];
            world_->allowCollision(parts_[i].id, parts_[j].id, !check);
        }
}

bool RobotCollision::pairChecked(FrameId a, FrameId b) const {
    return checked_[std::size_t(a)][std::size_t(b)] != 0;
}

const std::vector<ObjectId>& RobotCollision::objectsOf(FrameId link) const {
    return linkObjects_[std::size_t(link)];
}

FrameId RobotCollision::linkOf(ObjectId object) const {
    auto it = linkOfObject_.find(raw(object));
    return it == linkOfObject_.end() ? -1 : it->second;
}

void RobotCollision::setConfiguration(const Eigen::VectorXd& q) {
    robot::forwardKinematics(*model_, kin_, q);
    update(kin_);
}

void RobotCollision::update(const robot::KinematicsData& kin) {
    for (const Part& p : parts_)
        world_->setPose(p.id,
                        Eigen::Isometry3d(kin.world_T_frame[std::size_t(p.link)] * p.link_T_shape));
    if (attached_)
        world_->setPose(
            *attached_,
            Eigen::Isometry3d(kin.world_T_frame[std::size_t(attachedFrame_)] * frame_T_attached_));
    if (&kin != &kin_) kin_.world_T_frame = kin.world_T_frame;
}

bool RobotCollision::selfCollision() const {
    return !selfContacts().empty();
}

std::vector<std::pair<FrameId, FrameId>> RobotCollision::selfContacts() const {
    std::vector<std::pair<FrameId, FrameId>> out;
    for (const Part& p : parts_) {
        for (const auto& c : world_->contacts(p.id)) {
            const ObjectId other = c.a == p.id ? c.b : c.a;
            const FrameId l = linkOf(other);
            if (l > p.link) out.emplace_back(p.link, l);
        }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

bool RobotCollision::sceneCollision(std::span<const ObjectId> ignore) const {
    collision::QueryFilter filter;
    filter.ignore = ignore;
    auto hitsScene = [&](ObjectId self) {
        for (const auto& c : world_->contacts(self, filter)) {
            const ObjectId other = c.a == self ? c.b : c.a;
            if (linkOf(other) < 0 && (!attached_ || other != *attached_)) return true;
        }
        return false;
    };
    for (const Part& p : parts_)
        if (hitsScene(p.id)) return true;
    return attached_ && hitsScene(*attached_);
}

std::vector<ObstacleKey> RobotCollision::collidingObstacles() const {
    std::vector<ObstacleKey> out;
    auto collect = [&](ObjectId self) {
        for (const auto& c : world_->contacts(self)) {
            const ObjectId other = c.a == self ? c.b : c.a;
            if (linkOf(other) < 0 && (!attached_ || other != *attached_))
                out.push_back(world_->info(other).owner);
        }
    };
    for (const Part& p : parts_)
        collect(p.id);
    if (attached_) collect(*attached_);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

ObjectId RobotCollision::attach(const geometry::Shape& shape, FrameId frame,
                                const Eigen::Isometry3d& frame_T_object, ObstacleKey key,
                                std::string name) {
    detach();
    const robot::RobotModel& m = *model_;
    collision::ObjectInfo info;
    info.group = collision::kAttachedGroup;
    info.owner = key;
    info.name = name;
    attachedFrame_ = frame;
    frame_T_attached_ = frame_T_object;
    attachedKey_ = key;
    attachedName_ = std::move(name);
    const ObjectId id = world_->add(
        shape, geometry::Pose(kin_.world_T_frame[std::size_t(frame)] * frame_T_object), info);
    attached_ = id;
    // The hand: the rigid body holding `frame` and everything below it (the fingers).
    FrameId top = frame;
    while (m.link(top).parent >= 0 && m.joint(m.link(top).joint).type == robot::JointType::Fixed)
        top = m.link(top).parent;
    for (const Part& p : parts_) {
        auto chain = m.chain(p.link);
        const bool inHand = std::find(chain.begin(), chain.end(), top) != chain.end();
        world_->allowCollision(id, p.id, inHand);
    }
    return id;
}

void RobotCollision::detach() {
    if (!attached_) return;
    world_->remove(*attached_);
    attached_.reset();
    attachedFrame_ = -1;
}

void RobotCollision::distances(const robot::KinematicsData& kin, double margin,
                               std::span<const char> movingLinks, std::vector<LinkContact>& out) {
    update(kin);
    auto moving = [&](FrameId f) { return movingLinks.empty() || movingLinks[std::size_t(f)]; };
    for (const Part& p : parts_) {
        if (!moving(p.link)) continue;
        for (const auto& d : world_->distanceToAll(p.id, margin)) {
            if (attached_ && d.b == *attached_) continue; // reported from the attached side
            LinkContact c;
            c.link = p.link;
            c.distance = d.distance;
            c.pointOnLink = d.pointOnA;
            c.pointOnOther = d.pointOnB;
            c.normal = d.normal;
            const FrameId other = linkOf(d.b);
            if (other >= 0) {
                if (moving(other) && other < p.link) continue; // the other side reports it
                c.otherLink = other;
            } else {
                c.obstacle = world_->info(d.b).owner;
            }
            out.push_back(c);
        }
    }
    if (attached_ && moving(attachedFrame_)) {
        for (const auto& d : world_->distanceToAll(*attached_, margin)) {
            LinkContact c;
            c.link = attachedFrame_;
            c.distance = d.distance;
            c.pointOnLink = d.pointOnA;
            c.pointOnOther = d.pointOnB;
            c.normal = d.normal;
            const FrameId other = linkOf(d.b);
            if (other >= 0)
                c.otherLink = other;
            else
                c.obstacle = world_->info(d.b).owner;
            out.push_back(c);
        }
    }
}

std::string RobotCollision::obstacleName(ObstacleKey key) const {
    if (attached_ && key == attachedKey_) return attachedName_;
    for (ObjectId id : world_->objects()) {
        if (linkOf(id) >= 0) continue;
        const auto& info = world_->info(id);
        if (info.owner != key) continue;
        const auto slash = info.name.find('/');
        return slash == std::string::npos ? info.name : info.name.substr(0, slash);
    }
    return DistanceQuery::obstacleName(key);
}

} // namespace ts::ik
