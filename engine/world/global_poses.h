// SPDX-License-Identifier: Apache-2.0
#pragma once

// The world poses of every entity of a scene, computed in one pass over the frame tree.
// Scene::globalPose walks up to the world (O(depth)), so a loop calling it for every entity is
// quadratic on a deep support chain: 5,000 boxes stacked one on another took 24 s to check.
// Loops over entities take their poses (and ancestor tests) from here instead: O(entities)
// to build, O(1) per query. A snapshot: rebuild it after the scene changes.

#include <cstdint>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "geometry/aabb.h"
#include "geometry/pose.h"
#include "world/scene.h"

namespace ts::world {

class GlobalPoses {
public:
    explicit GlobalPoses(const Scene& scene);

    /// world_T_entity, as Scene::globalPose (identity for kWorld and unknown ids).
    [[nodiscard]] const geometry::Pose& operator()(EntityId id) const;
    /// world_T_surface, as Scene::surfacePose.
    [[nodiscard]] std::optional<geometry::Pose> surface(EntityId owner,
                                                        std::string_view name) const;
    /// World-frame bounds of the entity's shapes, as Scene::worldAabb.
    [[nodiscard]] geometry::Aabb worldAabb(EntityId id) const;
    /// As Scene::isAncestor (an entity is its own ancestor; the world is everyone's).
    [[nodiscard]] bool isAncestor(EntityId ancestor, EntityId id) const;

private:
    const Scene& scene_;
    std::unordered_map<std::uint32_t, std::size_t> slot_; ///< id → index below
    std::vector<geometry::Pose> poses_;
    std::vector<std::size_t> enter_, exit_; ///< depth-first visit times: ancestors in O(1)
};

} // namespace ts::world
