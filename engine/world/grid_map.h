// SPDX-License-Identifier: Apache-2.0
#pragma once

// Projection of the scene onto the floor for the base (thesis 6.4.1): shapes whose height
// range meets the robot's body are rasterised onto a Grid2D, which is then dilated by the
// robot's footprint radius with a circular mask (the thesis's convolution; computed exactly
// through a Euclidean distance transform).

#include <optional>
#include <vector>

#include "geometry/grid2d.h"
#include "world/scene.h"

namespace ts::world {

/// The map grows to include the scene and the `include` points, up to this many cells per side.
inline constexpr int kMaxGridCellsPerSide = 8192;

struct GridMapOptions {
    double resolution = 0.05;  ///< m per cell
    double robotRadius = 0.27; ///< dilation radius (TIAGo base footprint)
    double padding = 1.0;      ///< free border around the scene bounds (m)
    double minHeight = 0.0;    ///< shapes entirely below this height are ignored (m)
    double maxHeight = 2.0;    ///< shapes entirely above this height are ignored (m)
    /// Optional fixed map area (world x/y); default: scene bounds + padding, grown to include
    /// `include` points (e.g. the robot start).
    std::optional<geometry::Aabb> area;
    std::vector<Eigen::Vector2d> include;
    bool ignoreItems = false;     ///< project furniture only
    std::vector<EntityId> ignore; ///< entities (and their descendants) left out
};

struct GridMap {
    geometry::Grid2D occupancy; ///< raw projection (1 = a shape is above the cell)
    geometry::Grid2D dilated;   ///< occupancy dilated by robotRadius: free = base centre fits
    /// Distance (m) from each cell centre to the nearest occupied cell centre; +inf when the
    /// map has no obstacle. Same indexing as the grids.
    std::vector<float> clearance;
};

[[nodiscard]] GridMap buildGridMap(const Scene& scene, const GridMapOptions& options = {});

/// Raw projection only.
[[nodiscard]] geometry::Grid2D projectScene(const Scene& scene, const GridMapOptions& options = {});

/// Cells whose centre lies within `radius` of an occupied cell centre become occupied.
/// Returns the dilated grid; `distances` (optional) receives the distance field in metres.
[[nodiscard]] geometry::Grid2D dilate(const geometry::Grid2D& grid, double radius,
                                      std::vector<float>* distances = nullptr);

/// The free cell nearest (Euclidean, in cells) to `from`, searching up to maxRadius metres.
[[nodiscard]] std::optional<geometry::Cell>
nearestFreeCell(const geometry::Grid2D& grid, geometry::Cell from, double maxRadius = 5.0);

/// True when (x, y) lies on the map's area (also false for NaN; no int overflow far away).
[[nodiscard]] inline bool insideMap(const geometry::Grid2D& grid, double x, double y) {
    return x >= grid.originX && y >= grid.originY &&
           x < grid.originX + grid.width * grid.resolution &&
           y < grid.originY + grid.height * grid.resolution;
}

/// Free for the base centre; a point outside the map is not free.
[[nodiscard]] inline bool isFree(const geometry::Grid2D& grid, double x, double y) {
    return insideMap(grid, x, y) && !grid.blocked(grid.cellAt(x, y));
}

} // namespace ts::world
