// SPDX-License-Identifier: Apache-2.0
#pragma once

// Collision and signed-distance queries over Bullet (btCollisionWorld, DBVT broadphase,
// GJK/EPA narrowphase). One collision object per shape; poses are updated in place. Bullet
// stays behind the pimpl: this header exposes only our types and Eigen.
//
// Signed distance (thesis 5.3.1, the IK's collision constraints): positive = separation,
// negative = penetration depth. Meshes collide as their convex hull.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "geometry/aabb.h"
#include "geometry/pose.h"
#include "geometry/shape.h"

namespace ts::collision {

/// Stable handle; never reused within one CollisionWorld.
enum class ObjectId : std::uint32_t {};
inline constexpr ObjectId kNoObject{0xffffffffu};

/// A tag for sets of objects (scene, robot, attached object …). Queries can restrict
/// themselves to groups and the allowed-collision matrix can allow whole group pairs.
using Group = std::uint32_t;
inline constexpr Group kSceneGroup = 0;
inline constexpr Group kRobotGroup = 1;
inline constexpr Group kAttachedGroup = 2;

struct ObjectInfo {
    Group group = kSceneGroup;
    std::uint64_t owner = 0; ///< caller's tag (e.g. world::EntityId or a robot link index)
    std::string name;        ///< for messages ("table-1/leg-2", "arm_4_link")
};

/// Signed distance between two objects. `normal` is the unit direction from A towards B:
/// moving B along +normal increases the distance at rate 1.
struct DistanceResult {
    ObjectId a = kNoObject;
    ObjectId b = kNoObject;
    double distance = 0.0;                              ///< m; < 0 penetration
    Eigen::Vector3d pointOnA = Eigen::Vector3d::Zero(); ///< world frame witness on A
    Eigen::Vector3d pointOnB = Eigen::Vector3d::Zero(); ///< world frame witness on B
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

/// A penetrating pair (a < b in id order).
struct Contact {
    ObjectId a = kNoObject;
    ObjectId b = kNoObject;
    double depth = 0.0; ///< m, > 0
    Eigen::Vector3d pointOnA = Eigen::Vector3d::Zero();
    Eigen::Vector3d pointOnB = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); ///< from A towards B
};

/// What a query considers. Pairs are also filtered by the allowed-collision matrix.
struct QueryFilter {
    /// Objects left out of this query (the per-query blacklist: e.g. the grasped object and
    /// the fingers). Order does not matter.
    std::span<const ObjectId> ignore;
    /// Pairs allowed only for this query (each as {a, b}).
    std::span<const std::pair<ObjectId, ObjectId>> allowPairs;
    /// If set, only pairs with at least one object in this group.
    std::optional<Group> group;
    /// Penetration shallower than this does not count as collision (items resting exactly on
    /// a table touch at distance 0).
    double tolerance = 1e-5;
};

/// Queries are const but keep a cache of pair results (reused while neither object moves), so
/// one CollisionWorld must not be queried from two threads at once: give each thread its own.
/// Objects with the same group and the same non-zero owner are parts of one rigid body and are
/// never tested against each other.
class CollisionWorld {
public:
    CollisionWorld();
    ~CollisionWorld();
    CollisionWorld(CollisionWorld&&) noexcept;
    CollisionWorld& operator=(CollisionWorld&&) noexcept;
    CollisionWorld(const CollisionWorld&) = delete;
    CollisionWorld& operator=(const CollisionWorld&) = delete;

    /// Adds one shape at world_T_object. Invalid shapes (see geometry::validateShape) are an
    /// assertion-level bug; callers validate first. Meshes use their convex hull.
    ObjectId add(const geometry::Shape& shape, const geometry::Pose& world_T_object,
                 ObjectInfo info = {});
    void remove(ObjectId id);
    void clear();

    void setPose(ObjectId id, const geometry::Pose& world_T_object);
    /// The same from a rigid transform (no quaternion round trip: the hot path of robot FK).
    void setPose(ObjectId id, const Eigen::Isometry3d& world_T_object);
    [[nodiscard]] geometry::Pose pose(ObjectId id) const;
    /// Disabled objects take part in no query.
    void setEnabled(ObjectId id, bool enabled);
    [[nodiscard]] bool enabled(ObjectId id) const;
    void setGroup(ObjectId id, Group group);

    [[nodiscard]] bool contains(ObjectId id) const;
    [[nodiscard]] const ObjectInfo& info(ObjectId id) const;
    [[nodiscard]] const geometry::Shape& shape(ObjectId id) const;
    [[nodiscard]] geometry::Aabb aabb(ObjectId id) const;
    [[nodiscard]] std::vector<ObjectId> objects() const;
    [[nodiscard]] std::size_t size() const;

    // Allowed-collision matrix: allowed pairs are never reported by any query.
    void allowCollision(ObjectId a, ObjectId b, bool allowed = true);
    void allowGroupCollision(Group a, Group b, bool allowed = true);
    [[nodiscard]] bool collisionAllowed(ObjectId a, ObjectId b) const;

    /// Any penetrating pair (early exit).
    [[nodiscard]] bool inCollision(const QueryFilter& filter = {}) const;
    /// `object` against everything else (early exit).
    [[nodiscard]] bool inCollision(ObjectId object, const QueryFilter& filter = {}) const;
    /// All penetrating pairs, sorted by (a, b).
    [[nodiscard]] std::vector<Contact> contacts(const QueryFilter& filter = {}) const;
    [[nodiscard]] std::vector<Contact> contacts(ObjectId object,
                                                const QueryFilter& filter = {}) const;

    /// Signed distance between a pair (ignores the ACM and filters).
    [[nodiscard]] DistanceResult distance(ObjectId a, ObjectId b) const;
    /// Signed distance from `object` (as A) to every other object whose distance is below
    /// `margin`, nearest first.
    [[nodiscard]] std::vector<DistanceResult> distanceToAll(ObjectId object, double margin,
                                                            const QueryFilter& filter = {}) const;
    /// The nearest object within `margin`, if any.
    [[nodiscard]] std::optional<DistanceResult> nearest(ObjectId object, double margin,
                                                        const QueryFilter& filter = {}) const;

    /// Objects whose AABB meets the box (broadphase only).
    [[nodiscard]] std::vector<ObjectId> queryAabb(const geometry::Aabb& box) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace ts::collision
