// SPDX-License-Identifier: Apache-2.0
#include "motion/robot_validity.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/rng.h"

namespace ts::motion {
namespace {

std::optional<geometry::Shape> toShape(const robot::Geometry& g) {
    if (const auto* b = std::get_if<robot::Box>(&g)) return geometry::Box{b->size};
    if (const auto* c = std::get_if<robot::Cylinder>(&g))
        return geometry::Cylinder{c->radius, c->length};
    if (const auto* s = std::get_if<robot::Sphere>(&g)) return geometry::Sphere{s->radius};
    if (const auto* c = std::get_if<robot::Capsule>(&g))
        return geometry::Capsule{c->radius, c->length};
    return std::nullopt;
}

// The rigid body a link belongs to: the nearest ancestor reached through fixed joints only.
int rigidRoot(const robot::RobotModel& m, int link) {
    while (true) {
        const auto& l = m.link(link);
        if (l.parent < 0 || l.joint < 0) return link;
        if (m.joint(l.joint).type != robot::JointType::Fixed) return link;
        link = l.parent;
    }
}

} // namespace

RobotValidity::RobotValidity(robot::RobotModelPtr model, collision::CollisionWorld& world)
    : model_(std::move(model)), world_(&world), kin_(*model_) {}

RobotValidity::~RobotValidity() {
    detach();
    for (const auto& o : objects_)
        if (world_->contains(o.id)) world_->remove(o.id);
}

core::Result<std::unique_ptr<RobotValidity>>
RobotValidity::create(robot::RobotModelPtr model, collision::CollisionWorld& world,
                      Eigen::VectorXd fullQ, std::vector<int> planned,
                      const RobotValidityOptions& options) {
    if (!model) return core::fail(core::badInput("robot validity needs a robot model"));
    if (fullQ.size() != model->nq())
        return core::fail(core::badInput("configuration has " + std::to_string(fullQ.size()) +
                                         " entries, the robot has " + std::to_string(model->nq())));
    if (planned.empty()) return core::fail(core::badInput("no planned joints"));
    for (int i : planned)
        if (i < 0 || i >= model->nq())
            return core::fail(core::badInput("planned joint index " + std::to_string(i) +
                                             " is outside the configuration"));
    std::unique_ptr<RobotValidity> v(new RobotValidity(model, world));
    v->q_ = std::move(fullQ);
    v->planned_ = std::move(planned);
    for (int link = 0; link < model->linkCount(); ++link) {
        for (const auto& c : model->link(link).collisions) {
            auto shape = toShape(c.geometry);
            if (!shape) {
                ++v->skippedMeshes_;
                continue;
            }
            collision::ObjectInfo info;
            info.group = collision::kRobotGroup;
            info.owner = static_cast<std::uint64_t>(link);
            info.name = model->link(link).name;
            const auto id = world.add(*shape, geometry::Pose(), info);
            bool moving = false;
            for (int i : v->planned_)
                moving = moving || model->moves(i, link);
            v->objects_.push_back({id, link, c.link_T_geometry, moving});
        }
    }
    v->computeAllowedSelfCollisions(options);
    return v;
}

void RobotValidity::computeAllowedSelfCollisions(const RobotValidityOptions& options) {
    const auto& m = *model_;
    if (!m.selfCollisionPairs().empty()) {
        // The model states its checked pairs (TIAGo: tiago.md section 5), the same set the
        // IK's RobotCollision uses: every other robot pair is allowed.
        const auto& checked = m.selfCollisionPairs();
        for (std::size_t i = 0; i < objects_.size(); ++i)
            for (std::size_t j = i + 1; j < objects_.size(); ++j) {
                const int a = std::min(objects_[i].link, objects_[j].link);
                const int b = std::max(objects_[i].link, objects_[j].link);
                if (!std::binary_search(checked.begin(), checked.end(), std::pair(a, b))) {
                    world_->allowCollision(objects_[i].id, objects_[j].id);
                    ++allowedSelf_;
                }
            }
        robot::forwardKinematics(m, kin_, q_);
        placeObjects(true);
        return;
    }
    // Adjacent or rigidly joined links.
    for (std::size_t i = 0; i < objects_.size(); ++i)
        for (std::size_t j = i + 1; j < objects_.size(); ++j) {
            const int a = objects_[i].link, b = objects_[j].link;
            const int ra = rigidRoot(m, a), rb = rigidRoot(m, b);
            const auto parentBody = [&](int r) {
                return m.link(r).parent >= 0 ? rigidRoot(m, m.link(r).parent) : -1;
            };
            const bool adjacent = ra == rb || parentBody(ra) == rb || parentBody(rb) == ra;
            if (adjacent) {
                world_->allowCollision(objects_[i].id, objects_[j].id);
                ++allowedSelf_;
            }
        }
    // Robot-only contacts at a configuration, as object pairs.
    collision::QueryFilter robotOnly;
    robotOnly.group = collision::kRobotGroup;
    std::vector<collision::ObjectId> scene;
    for (collision::ObjectId id : world_->objects())
        if (world_->info(id).group != collision::kRobotGroup) scene.push_back(id);
    robotOnly.ignore = scene;
    const auto selfContacts = [&](const Eigen::VectorXd& q) {
        robot::forwardKinematics(m, kin_, q);
        for (const auto& o : objects_)
            world_->setPose(
                o.id, Eigen::Isometry3d(kin_.world_T_frame[std::size_t(o.link)] * o.link_T_shape));
        return world_->contacts(robotOnly);
    };
    const auto allow = [&](collision::ObjectId a, collision::ObjectId b) {
        if (!world_->collisionAllowed(a, b)) {
            world_->allowCollision(a, b);
            ++allowedSelf_;
        }
    };
    Eigen::VectorXd neutral = q_;
    const Eigen::VectorXd modelNeutral = m.neutral();
    for (int i : planned_)
        neutral[i] = modelNeutral[i];
    for (const auto& c : selfContacts(neutral))
        allow(c.a, c.b);
    // The named configurations (play_motion poses) are collision-free on the real robot: a
    // self-contact there means the primitives approximating two links overlap, so the pair
    // is allowed as MoveIt's "Default" rule would.
    for (const auto& named : m.namedConfigurations()) {
        if (named.q.size() != q_.size()) continue;
        Eigen::VectorXd q = q_;
        for (int i : planned_)
            q[i] = named.q[i];
        for (const auto& c : selfContacts(q))
            allow(c.a, c.b);
    }

    if (options.selfCollisionSamples > 0) {
        core::Rng rng(options.samplingSeed);
        std::map<std::pair<std::uint32_t, std::uint32_t>, int> counts;
        Eigen::VectorXd q = q_;
        const auto& lo = m.lowerLimits();
        const auto& hi = m.upperLimits();
        for (int s = 0; s < options.selfCollisionSamples; ++s) {
            for (int i : planned_)
                if (std::isfinite(lo[i]) && std::isfinite(hi[i])) q[i] = rng.uniform(lo[i], hi[i]);
            for (const auto& c : selfContacts(q))
                ++counts[{static_cast<std::uint32_t>(c.a), static_cast<std::uint32_t>(c.b)}];
        }
        for (const auto& [pair, n] : counts)
            if (n >= options.alwaysFraction * options.selfCollisionSamples)
                allow(collision::ObjectId{pair.first}, collision::ObjectId{pair.second});
    }
    robot::forwardKinematics(*model_, kin_, q_);
    placeObjects(true);
}

JointSpace RobotValidity::jointSpace() const {
    JointSpace s;
    for (int i : planned_) {
        const auto& j = model_->jointOfQ(i);
        s.names.push_back(j.name);
        s.lower.push_back(model_->lowerLimits()[i]);
        s.upper.push_back(model_->upperLimits()[i]);
        const double v = model_->velocityLimits()[i];
        s.maxVelocity.push_back(v > 0 ? v : 1.0);
    }
    return s;
}

JointVector RobotValidity::plannedPart(const Eigen::VectorXd& fullQ) const {
    JointVector q;
    for (int i : planned_)
        q.push_back(fullQ[i]);
    return q;
}

Eigen::VectorXd RobotValidity::fullConfiguration(std::span<const double> q) const {
    Eigen::VectorXd full = q_;
    for (std::size_t k = 0; k < planned_.size() && k < q.size(); ++k)
        full[planned_[k]] = q[k];
    return full;
}

void RobotValidity::setFixedConfiguration(const Eigen::VectorXd& fullQ) {
    if (fullQ.size() != q_.size()) return;
    q_ = fullQ;
    robot::forwardKinematics(*model_, kin_, q_);
    placeObjects(true);
}

void RobotValidity::placeObjects(bool all) {
    // Links the planned joints do not move keep their pose, so the collision world's cached
    // distances for them stay valid between checks.
    for (const auto& o : objects_)
        if (all || o.moving)
            world_->setPose(
                o.id, Eigen::Isometry3d(kin_.world_T_frame[std::size_t(o.link)] * o.link_T_shape));
    if (attached_)
        world_->setPose(
            *attached_,
            Eigen::Isometry3d(kin_.world_T_frame[std::size_t(attachedFrame_)] * frame_T_attached_));
}

void RobotValidity::attach(const geometry::Shape& shape, robot::FrameId frame,
                           const geometry::Pose& frame_T_object, std::string name,
                           std::vector<robot::FrameId> touchingLinks) {
    detach();
    collision::ObjectInfo info;
    info.group = collision::kAttachedGroup;
    info.name = std::move(name);
    attached_ = world_->add(shape, geometry::Pose(), info);
    attachedFrame_ = frame;
    frame_T_attached_ = frame_T_object.isometry();
    // The object may touch the rigid body it hangs on (gripper palm, tool frames) and the
    // touching links (fingers).
    const int body = rigidRoot(*model_, frame);
    for (const auto& o : objects_)
        if (rigidRoot(*model_, o.link) == body ||
            std::find(touchingLinks.begin(), touchingLinks.end(), o.link) != touchingLinks.end()) {
            world_->allowCollision(*attached_, o.id);
            attachedAllowed_.push_back(o.id);
        }
    place(plannedPart(q_));
}

void RobotValidity::detach() {
    if (attached_ && world_->contains(*attached_)) world_->remove(*attached_);
    attached_.reset();
    attachedAllowed_.clear();
}

void RobotValidity::place(std::span<const double> q) {
    for (std::size_t k = 0; k < planned_.size(); ++k)
        q_[planned_[k]] = q[k];
    // Only the frames the planned joints move; the rest is up to date since
    // setFixedConfiguration / the last full pass.
    if (movedFrames_.empty()) {
        movedFrames_.assign(std::size_t(model_->linkCount()), 0);
        for (int f = 0; f < model_->linkCount(); ++f)
            for (int i : planned_)
                if (model_->moves(i, f)) movedFrames_[std::size_t(f)] = 1;
    }
    robot::forwardKinematics(*model_, kin_, q_, movedFrames_);
    placeObjects(false);
}

collision::QueryFilter RobotValidity::filter() const {
    collision::QueryFilter f;
    f.ignore = blacklist_;
    return f;
}

bool RobotValidity::valid(std::span<const double> q) {
    if (q.size() != planned_.size()) return false;
    place(q);
    collision::QueryFilter f = filter();
    f.group = collision::kRobotGroup;
    if (world_->inCollision(f)) return false;
    if (attached_ && world_->inCollision(*attached_, filter())) return false;
    return true;
}

std::optional<CollidingPair> RobotValidity::explain(std::span<const double> q) {
    if (q.size() != planned_.size()) return std::nullopt;
    place(q);
    collision::QueryFilter f = filter();
    f.group = collision::kRobotGroup;
    auto contacts = world_->contacts(f);
    if (contacts.empty() && attached_) contacts = world_->contacts(*attached_, filter());
    if (contacts.empty()) return std::nullopt;
    const auto& c =
        *std::max_element(contacts.begin(), contacts.end(),
                          [](const auto& a, const auto& b) { return a.depth < b.depth; });
    std::string first = world_->info(c.a).name, second = world_->info(c.b).name;
    // Robot (or the attached object) first, the obstacle second.
    if (world_->info(c.a).group == collision::kSceneGroup) std::swap(first, second);
    return CollidingPair{first, second};
}

} // namespace ts::motion
