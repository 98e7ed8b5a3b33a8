// SPDX-License-Identifier: Apache-2.0
#include "collision/scene_collision.h"

#include <algorithm>
#include <map>

#include "world/global_poses.h"

namespace ts::collision {

SceneCollision::SceneCollision(const world::Scene& scene, CollisionWorld& world) : world_(&world) {
    const world::GlobalPoses poses(scene); // one pass: deep support chains stay linear
    scene.forEach([&](const world::Entity& e) { addEntity(e, poses(e.id)); });
}

void SceneCollision::addEntity(const world::Entity& e, const geometry::Pose& world_T_e) {
    auto& list = objects_[world::toIndex(e.id)];
    for (const auto& s : e.shapes) {
        ObjectInfo info;
        info.group = kSceneGroup;
        info.owner = world::toIndex(e.id);
        info.name = s.name.empty() ? e.name : e.name + "/" + s.name;
        const ObjectId id = world_->add(s.shape, world_T_e * s.entity_T_shape, std::move(info));
        list.push_back(id);
        owners_[static_cast<std::uint32_t>(id)] = e.id;
    }
}

void SceneCollision::sync(const world::Scene& scene) {
    // Removed entities.
    for (auto it = objects_.begin(); it != objects_.end();) {
        if (!scene.contains(world::EntityId{it->first})) {
            for (ObjectId o : it->second) {
                world_->remove(o);
                owners_.erase(static_cast<std::uint32_t>(o));
            }
            it = objects_.erase(it);
        } else {
            ++it;
        }
    }
    const world::GlobalPoses poses(scene);
    scene.forEach([&](const world::Entity& e) {
        auto it = objects_.find(world::toIndex(e.id));
        if (it == objects_.end() || it->second.size() != e.shapes.size()) {
            if (it != objects_.end()) {
                for (ObjectId o : it->second) {
                    world_->remove(o);
                    owners_.erase(static_cast<std::uint32_t>(o));
                }
                objects_.erase(it);
            }
            addEntity(e, poses(e.id));
            return;
        }
        const geometry::Pose& world_T_e = poses(e.id);
        for (std::size_t i = 0; i < e.shapes.size(); ++i) {
            const geometry::Pose p = world_T_e * e.shapes[i].entity_T_shape;
            if (!(world_->pose(it->second[i]) == p)) world_->setPose(it->second[i], p);
        }
    });
}

const std::vector<ObjectId>& SceneCollision::objectsOf(world::EntityId id) const {
    static const std::vector<ObjectId> kNone;
    auto it = objects_.find(world::toIndex(id));
    return it == objects_.end() ? kNone : it->second;
}

world::EntityId SceneCollision::entityOf(ObjectId object) const {
    auto it = owners_.find(static_cast<std::uint32_t>(object));
    return it == owners_.end() ? world::kWorld : it->second;
}

void SceneCollision::allowEntityPair(world::EntityId a, world::EntityId b, bool allowed) {
    for (ObjectId x : objectsOf(a))
        for (ObjectId y : objectsOf(b))
            world_->allowCollision(x, y, allowed);
}

std::vector<SceneCollision::EntityContact>
SceneCollision::entityContacts(const QueryFilter& filter) const {
    std::map<std::pair<std::uint32_t, std::uint32_t>, double> deepest;
    for (const Contact& c : world_->contacts(filter)) {
        world::EntityId a = entityOf(c.a), b = entityOf(c.b);
        if (a == world::kWorld || b == world::kWorld || a == b) continue;
        // Copy out of std::minmax: it returns references to its (temporary) arguments.
        const std::pair<std::uint32_t, std::uint32_t> key =
            std::minmax(world::toIndex(a), world::toIndex(b));
        double& d = deepest[key];
        d = std::max(d, c.depth);
    }
    std::vector<EntityContact> out;
    for (const auto& [key, depth] : deepest)
        out.push_back({world::EntityId{key.first}, world::EntityId{key.second}, depth});
    return out;
}

} // namespace ts::collision
