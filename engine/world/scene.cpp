// SPDX-License-Identifier: Apache-2.0
#include "world/scene.h"

#include "world/global_poses.h"

#include <algorithm>
#include <cmath>

namespace ts::world {

const char* toString(EntityKind kind) {
    switch (kind) {
    case EntityKind::Furniture: return "furniture";
    case EntityKind::Item: return "item";
    case EntityKind::Frame: return "frame";
    }
    return "unknown";
}

namespace {

// Normalises in place when needed (so a pose read from a file keeps its exact value), with a
// norm that neither overflows (1e200) nor underflows; false for zero or out-of-range norms.
bool normaliseOrientation(Eigen::Quaterniond& q) {
    const double n = q.coeffs().stableNorm();
    if (!std::isfinite(n) || n < 1e-9) return false;
    if (std::abs(n - 1.0) > 1e-12) q.coeffs() /= n;
    return true;
}

} // namespace

const SupportSurface* Entity::surface(std::string_view surfaceName) const {
    for (const auto& s : surfaces)
        if (s.name == surfaceName) return &s;
    return nullptr;
}

core::Result<EntityId> Scene::add(Entity e) {
    if (e.name.empty()) return core::fail(core::badInput("an entity needs a name"));
    if (byName_.contains(e.name))
        return core::fail(core::badInput("duplicate entity name '" + e.name + "'"));
    if (e.name == "world")
        return core::fail(core::badInput("'world' is reserved for the root frame"));
    if (e.parent != kWorld) {
        const Entity* p = find(e.parent);
        if (!p) return core::fail(core::notFound("entity '" + e.name + "': unknown parent"));
        if (!e.parentSurface.empty() && !p->surface(e.parentSurface))
            return core::fail(core::notFound("entity '" + e.name + "': parent '" + p->name +
                                             "' has no support surface '" + e.parentSurface + "'"));
    } else if (!e.parentSurface.empty()) {
        return core::fail(
            core::badInput("entity '" + e.name + "': the world has no support surfaces"));
    }
    for (const auto& s : e.shapes)
        if (auto st = geometry::validateShape(s.shape); !st) {
            core::Error err = st.error();
            err.within("entity '" + e.name + "'");
            return core::fail(std::move(err));
        }
    if (!e.local.position.allFinite() || !e.local.orientation.coeffs().allFinite())
        return core::fail(core::badInput("entity '" + e.name + "': non-finite pose"));
    if (!normaliseOrientation(e.local.orientation))
        return core::fail(core::badInput("entity '" + e.name +
                                         "': the orientation quaternion is zero or out of range"));
    e.id = EntityId{nextId_++};
    const EntityId id = e.id;
    byName_.emplace(e.name, id);
    order_.push_back(id);
    entities_.emplace(toIndex(id), std::move(e));
    ++revision_;
    return id;
}

core::Status Scene::remove(EntityId id) {
    const Entity* e = find(id);
    if (!e) return core::fail(core::notFound("no entity with id " + std::to_string(toIndex(id))));
    for (EntityId c : children(id))
        if (auto s = reparent(c, kWorld); !s) return s;
    byName_.erase(e->name);
    std::erase(order_, id);
    entities_.erase(toIndex(id));
    ++revision_;
    return {};
}

const Entity* Scene::find(EntityId id) const {
    auto it = entities_.find(toIndex(id));
    return it == entities_.end() ? nullptr : &it->second;
}

Entity* Scene::findMutable(EntityId id) {
    auto it = entities_.find(toIndex(id));
    return it == entities_.end() ? nullptr : &it->second;
}

const Entity* Scene::find(std::string_view name) const {
    auto id = idOf(name);
    return id ? find(*id) : nullptr;
}

std::optional<EntityId> Scene::idOf(std::string_view name) const {
    auto it = byName_.find(std::string(name));
    if (it == byName_.end()) return std::nullopt;
    return it->second;
}

std::vector<EntityId> Scene::children(EntityId parent) const {
    std::vector<EntityId> out;
    for (EntityId id : order_)
        if (entities_.at(toIndex(id)).parent == parent) out.push_back(id);
    return out;
}

std::vector<EntityId> Scene::descendants(EntityId parent) const {
    std::vector<EntityId> out;
    std::vector<EntityId> stack = children(parent);
    std::ranges::reverse(stack);
    while (!stack.empty()) {
        const EntityId id = stack.back();
        stack.pop_back();
        out.push_back(id);
        auto c = children(id);
        for (auto it = c.rbegin(); it != c.rend(); ++it)
            stack.push_back(*it);
    }
    return out;
}

bool Scene::isAncestor(EntityId ancestor, EntityId id) const {
    // Bounded walk: the tree is acyclic by construction, the bound guards against bugs.
    for (std::size_t steps = 0; steps <= entities_.size() + 1; ++steps) {
        if (id == ancestor) return true;
        if (id == kWorld) return false;
        const Entity* e = find(id);
        if (!e) return false;
        id = e->parent;
    }
    return false;
}

geometry::Pose Scene::parentFramePose(EntityId parent, std::string_view parentSurface) const {
    if (parent == kWorld) return {};
    const Entity* p = find(parent);
    if (!p) return {};
    geometry::Pose pose = globalPose(parent);
    if (!parentSurface.empty())
        if (const SupportSurface* s = p->surface(parentSurface)) pose = pose * s->entity_T_surface;
    return pose;
}

geometry::Pose Scene::globalPose(EntityId id) const {
    const Entity* e = find(id);
    if (!e) return {};
    geometry::Pose pose = e->local;
    // Bounded walk: add() and reparent() keep the tree acyclic; the bound guards against bugs.
    for (std::size_t guard = 0; e->parent != kWorld && guard <= entities_.size(); ++guard) {
        const Entity* p = find(e->parent);
        if (!p) break;
        if (!e->parentSurface.empty())
            if (const SupportSurface* s = p->surface(e->parentSurface))
                pose = s->entity_T_surface * pose;
        pose = p->local * pose;
        e = p;
    }
    return pose;
}

std::optional<geometry::Pose> Scene::surfacePose(EntityId owner, std::string_view surface) const {
    const Entity* e = find(owner);
    if (!e) return std::nullopt;
    const SupportSurface* s = e->surface(surface);
    if (!s) return std::nullopt;
    return globalPose(owner) * s->entity_T_surface;
}

geometry::Aabb Scene::worldAabb(EntityId id) const {
    geometry::Aabb box;
    const Entity* e = find(id);
    if (!e) return box;
    const geometry::Pose world_T_e = globalPose(id);
    for (const auto& s : e->shapes)
        box.extend(geometry::shapeAabb(s.shape, world_T_e * s.entity_T_shape));
    return box;
}

geometry::Aabb Scene::bounds() const {
    geometry::Aabb box;
    const GlobalPoses poses(*this);
    for (EntityId id : order_)
        box.extend(poses.worldAabb(id));
    return box;
}

core::Status Scene::setLocalPose(EntityId id, const geometry::Pose& local) {
    Entity* e = findMutable(id);
    if (!e) return core::fail(core::notFound("no entity with id " + std::to_string(toIndex(id))));
    geometry::Pose checked = local;
    if (!local.position.allFinite() || !local.orientation.coeffs().allFinite() ||
        !normaliseOrientation(checked.orientation))
        return core::fail(core::badInput("entity '" + e->name + "': invalid pose"));
    e->local = checked;
    ++revision_;
    return {};
}

core::Status Scene::setGlobalPose(EntityId id, const geometry::Pose& world_T_entity) {
    const Entity* e = find(id);
    if (!e) return core::fail(core::notFound("no entity with id " + std::to_string(toIndex(id))));
    const geometry::Pose world_T_frame = parentFramePose(e->parent, e->parentSurface);
    return setLocalPose(id, world_T_frame.inverse() * world_T_entity);
}

core::Status Scene::reparent(EntityId id, EntityId newParent, std::string_view parentSurface) {
    Entity* e = findMutable(id);
    if (!e) return core::fail(core::notFound("no entity with id " + std::to_string(toIndex(id))));
    if (newParent != kWorld) {
        const Entity* p = find(newParent);
        if (!p)
            return core::fail(core::notFound("cannot attach '" + e->name + "': unknown parent"));
        if (isAncestor(id, newParent))
            return core::fail(core::badInput("cannot attach '" + e->name + "' to '" + p->name +
                                             "': it would create a reference cycle"));
        if (!parentSurface.empty() && !p->surface(parentSurface))
            return core::fail(core::notFound("'" + p->name + "' has no support surface '" +
                                             std::string(parentSurface) + "'"));
    } else if (!parentSurface.empty()) {
        return core::fail(core::badInput("the world has no support surfaces"));
    }
    const geometry::Pose world_T_entity = globalPose(id);
    const geometry::Pose world_T_frame = parentFramePose(newParent, parentSurface);
    e->parent = newParent;
    e->parentSurface = std::string(parentSurface);
    e->local = world_T_frame.inverse() * world_T_entity;
    ++revision_;
    return {};
}

core::Status Scene::rename(EntityId id, std::string newName) {
    Entity* e = findMutable(id);
    if (!e) return core::fail(core::notFound("no entity with id " + std::to_string(toIndex(id))));
    if (newName == e->name) return {};
    if (newName.empty() || newName == "world")
        return core::fail(core::badInput("invalid entity name '" + newName + "'"));
    if (byName_.contains(newName))
        return core::fail(core::badInput("duplicate entity name '" + newName + "'"));
    byName_.erase(e->name);
    byName_.emplace(newName, id);
    e->name = std::move(newName);
    ++revision_;
    return {};
}

} // namespace ts::world
