// SPDX-License-Identifier: Apache-2.0
#pragma once

// Furniture builders: entities made of several boxes with named support surfaces.
// Frames: a furniture entity's origin is at the centre of its footprint on the floor, z up,
// so placing it at z = 0 stands it on the floor.

#include <string>

#include "core/result.h"
#include "world/scene.h"

namespace ts::world {

/// A table: a top and four legs. Surface "top" covers the whole top face.
[[nodiscard]] core::Result<Entity> makeTable(std::string name, const TableParams& params,
                                             const geometry::Pose& parent_T_table = {});

/// A bookcase: two sides, an optional back, a roof and `boards` boards; the open side faces
/// -y. Surfaces "board-1" (lowest) … "board-N", each the free area between the sides (and in
/// front of the back), with `clearance` up to the next board or the roof.
[[nodiscard]] core::Result<Entity> makeShelf(std::string name, const ShelfParams& params,
                                             const geometry::Pose& parent_T_shelf = {});

/// Rebuilds shapes and surfaces of a table/shelf entity from its params (after an edit).
[[nodiscard]] core::Status rebuildFurniture(Entity& entity);

/// Checks the parameters: positive sizes, boards that fit inside the height.
[[nodiscard]] core::Status validate(const TableParams& params);
[[nodiscard]] core::Status validate(const ShelfParams& params);

/// The top face of an entity's shapes as one support surface named "top" (the bounding box's
/// top in the entity frame). Used for boxes written as plain thesis `<object>`s.
[[nodiscard]] std::optional<SupportSurface> topSurfaceOf(const Entity& entity);

/// The top face of an entity as support surface "top" when that face is flat: every shape
/// that reaches the entity's highest point ends there in a horizontal face (a box standing on
/// one of its faces, an upright cylinder, a mesh whose highest triangles form a flat face
/// covering at least half of their bounding rectangle). nullopt for a rounded or slanted top
/// (sphere, capsule, a box on its edge) or a top face narrower than 1 cm.
[[nodiscard]] std::optional<SupportSurface> flatTopSurfaceOf(const Entity& entity);

/// Sets the surfaces of a plain object (not a table or shelf) from its shapes: furniture and
/// an entity something rests on (`carries`) offer topSurfaceOf, any other entity its
/// flatTopSurfaceOf when it has one. The loader and the editor both use it.
void refreshTopSurface(Entity& entity, bool carries);

} // namespace ts::world
