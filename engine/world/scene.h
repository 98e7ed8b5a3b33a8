// SPDX-License-Identifier: Apache-2.0
#pragma once

// The world model: a tree of entities, each placed in its parent's frame (thesis 6.3.1).
// An entity's parent is the world, a piece of furniture, an item, or a frame such as the
// gripper. A child can be placed on one of its parent's support surfaces, in which case its
// local pose is expressed in that surface's frame (origin on the surface's top, z up), as the
// thesis's world files do ("a cylinder at z = 0.1 on table-1").

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/result.h"
#include "geometry/aabb.h"
#include "geometry/pose.h"
#include "geometry/shape.h"

namespace ts::world {

/// Stable for the life of the scene: ids are never reused after removal.
enum class EntityId : std::uint32_t {};
/// The root frame. Never an entity of its own; `parent == kWorld` means "in world frame".
inline constexpr EntityId kWorld{0};

[[nodiscard]] constexpr std::uint32_t toIndex(EntityId id) {
    return static_cast<std::uint32_t>(id);
}

enum class EntityKind : std::uint8_t {
    Furniture, ///< static structure: tables, shelves, walls, boxes that are not picked
    Item,      ///< movable objects (graspable or not)
    Frame,     ///< a shape-less frame (e.g. the gripper an item is attached to)
};
[[nodiscard]] const char* toString(EntityKind kind);

struct Colour {
    double r = 0.7, g = 0.7, b = 0.7, a = 1.0;
    friend bool operator==(const Colour&, const Colour&) = default;
};

/// One collision/visual shape of an entity, at a fixed offset in the entity's frame.
struct ShapeInstance {
    geometry::Shape shape;
    geometry::Pose entity_T_shape;
    std::string name; ///< optional part name ("top", "leg-1", "board-2")
};

/// A rectangular region objects may rest on (thesis 6.4.1). Its frame sits on the top face:
/// origin at the rectangle's centre, z up (away from the surface), x/y along the edges.
struct SupportSurface {
    std::string name;                ///< unique within its entity ("top", "board-1")
    geometry::Pose entity_T_surface; ///< frame on the surface, in the owner's frame
    double sizeX = 0.0;              ///< full extent along the surface frame's x (m)
    double sizeY = 0.0;              ///< full extent along y (m)
    double clearance = 0.0;          ///< free height above (0 = unbounded), e.g. board gap
    friend bool operator==(const SupportSurface&, const SupportSurface&) = default;
};

/// Furniture parameters kept so a world file is written back as the element it came from.
struct TableParams {
    double width = 1.0;   ///< along x (m)
    double depth = 0.6;   ///< along y (m)
    double height = 0.75; ///< floor to top face (m)
    double topThickness = 0.04;
    double legSize = 0.05; ///< square legs, edge length (m)
    friend bool operator==(const TableParams&, const TableParams&) = default;
};
struct ShelfParams {
    double width = 0.8;    ///< along x (m), outer
    double depth = 0.35;   ///< along y (m), outer; the open side faces -y
    double height = 1.6;   ///< outer (m)
    int boards = 4;        ///< horizontal boards including the bottom one; the top is a roof
    double bottom = 0.4;   ///< height of the first board's top face (m)
    double spacing = 0.35; ///< vertical distance between boards (m)
    double thickness = 0.02;
    bool back = true; ///< closed back panel
    friend bool operator==(const ShelfParams&, const ShelfParams&) = default;
};
enum class FurnitureType : std::uint8_t { None, Table, Shelf };

struct Entity {
    EntityId id{};
    std::string name;
    EntityKind kind = EntityKind::Item;
    EntityId parent = kWorld;
    /// Empty: `local` is in the parent's entity frame. Otherwise the name of one of the
    /// parent's support surfaces and `local` is in that surface's frame.
    std::string parentSurface;
    geometry::Pose local; ///< pose in the parent frame described above
    std::vector<ShapeInstance> shapes;
    std::vector<SupportSurface> surfaces;
    Colour colour;
    bool graspable = false;
    FurnitureType furniture = FurnitureType::None;
    TableParams table; ///< meaningful when furniture == Table
    ShelfParams shelf; ///< meaningful when furniture == Shelf

    [[nodiscard]] const SupportSurface* surface(std::string_view surfaceName) const;
};

/// A scene owns its entities. Not thread-safe; copy it for a worker thread.
class Scene {
public:
    Scene() = default;

    /// Adds an entity; `e.id` is ignored and assigned. Fails on an empty or duplicate name, an
    /// unknown parent or parent surface, or invalid shapes.
    [[nodiscard]] core::Result<EntityId> add(Entity e);
    /// Removes an entity; its children are reparented to the world keeping their global poses.
    [[nodiscard]] core::Status remove(EntityId id);

    [[nodiscard]] const Entity* find(EntityId id) const;
    [[nodiscard]] Entity* findMutable(EntityId id);
    [[nodiscard]] const Entity* find(std::string_view name) const;
    [[nodiscard]] std::optional<EntityId> idOf(std::string_view name) const;
    [[nodiscard]] bool contains(EntityId id) const { return find(id) != nullptr; }
    [[nodiscard]] std::size_t size() const { return order_.size(); }
    [[nodiscard]] bool empty() const { return order_.empty(); }

    /// Entities in insertion order (stable, used for canonical output).
    [[nodiscard]] std::vector<EntityId> ids() const { return order_; }
    template <typename Fn> void forEach(Fn&& fn) const {
        for (EntityId id : order_)
            fn(entities_.at(toIndex(id)));
    }
    [[nodiscard]] std::vector<EntityId> children(EntityId parent) const;
    /// All descendants, depth first.
    [[nodiscard]] std::vector<EntityId> descendants(EntityId parent) const;
    /// True if `ancestor` is `id` itself or on the path from `id` to the world.
    [[nodiscard]] bool isAncestor(EntityId ancestor, EntityId id) const;

    /// world_T_entity: composition of the local poses up the tree. kWorld gives identity.
    [[nodiscard]] geometry::Pose globalPose(EntityId id) const;
    /// world_T_frame of the frame a child of `parent` with `parentSurface` is expressed in.
    [[nodiscard]] geometry::Pose parentFramePose(EntityId parent,
                                                 std::string_view parentSurface) const;
    /// world_T_surface.
    [[nodiscard]] std::optional<geometry::Pose> surfacePose(EntityId owner,
                                                            std::string_view surface) const;
    /// World-frame bounds of all the entity's shapes (empty box for frames).
    [[nodiscard]] geometry::Aabb worldAabb(EntityId id) const;
    /// World-frame bounds of everything.
    [[nodiscard]] geometry::Aabb bounds() const;

    /// Sets the pose in the entity's current parent frame.
    [[nodiscard]] core::Status setLocalPose(EntityId id, const geometry::Pose& local);
    /// Moves the entity so that its global pose becomes world_T_entity (parent unchanged).
    [[nodiscard]] core::Status setGlobalPose(EntityId id, const geometry::Pose& world_T_entity);
    /// Changes the parent keeping the global pose (attach to the gripper, place on a table).
    /// `parentSurface` empty: the new parent's entity frame. Fails on cycles or unknown ids.
    [[nodiscard]] core::Status reparent(EntityId id, EntityId newParent,
                                        std::string_view parentSurface = {});
    /// Renames; fails on duplicates.
    [[nodiscard]] core::Status rename(EntityId id, std::string newName);

    /// Increases on every change (add, remove, pose, reparent, edit through findMutable is not
    /// tracked: call touch()). Renderers compare it to skip unchanged frames.
    [[nodiscard]] std::uint64_t revision() const { return revision_; }
    void touch() { ++revision_; }

private:
    std::unordered_map<std::uint32_t, Entity> entities_;
    std::unordered_map<std::string, EntityId> byName_;
    std::vector<EntityId> order_;
    std::uint32_t nextId_ = 1;
    std::uint64_t revision_ = 0;
};

} // namespace ts::world
