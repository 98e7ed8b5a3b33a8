// SPDX-License-Identifier: Apache-2.0
#pragma once

// Mirrors a world::Scene into a CollisionWorld: one object per entity shape, owner = entity id,
// group kSceneGroup (items attached to a frame such as the gripper can be regrouped).

#include <string>
#include <unordered_map>
#include <vector>

#include "collision/collision_world.h"
#include "world/scene.h"

namespace ts::collision {

class SceneCollision {
public:
    /// Adds every shape of every entity of `scene` to `world`.
    SceneCollision(const world::Scene& scene, CollisionWorld& world);

    /// Updates poses from the scene (entities added or removed since are added/removed too).
    void sync(const world::Scene& scene);

    [[nodiscard]] const std::vector<ObjectId>& objectsOf(world::EntityId id) const;
    [[nodiscard]] world::EntityId entityOf(ObjectId object) const;
    [[nodiscard]] CollisionWorld& world() { return *world_; }
    [[nodiscard]] const CollisionWorld& world() const { return *world_; }

    /// Allows (or forbids again) all shape pairs between two entities. Resting contact needs
    /// no entry: it is at distance 0, below the query tolerance.
    void allowEntityPair(world::EntityId a, world::EntityId b, bool allowed = true);

    /// Penetrating pairs as entity names, for reports: "cube1 / table-1 (3.2 mm)".
    struct EntityContact {
        world::EntityId a{};
        world::EntityId b{};
        double depth = 0.0;
    };
    [[nodiscard]] std::vector<EntityContact> entityContacts(const QueryFilter& filter = {}) const;

private:
    void addEntity(const world::Entity& e, const geometry::Pose& world_T_e);
    CollisionWorld* world_;
    std::unordered_map<std::uint32_t, std::vector<ObjectId>> objects_;
    std::unordered_map<std::uint32_t, world::EntityId> owners_;
};

} // namespace ts::collision
