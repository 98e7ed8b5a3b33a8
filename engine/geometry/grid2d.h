// SPDX-License-Identifier: Apache-2.0
#pragma once

// A plain occupancy grid on the floor plane: the interface between the world (which
// projects and dilates the scene onto it, world/grid_map.h) and base navigation (nav/).

#include <cmath>
#include <cstdint>
#include <vector>

namespace ts::geometry {

struct Cell {
    int x = 0;
    int y = 0;
    friend bool operator==(const Cell&, const Cell&) = default;
};

struct Grid2D {
    double resolution = 0.05;           ///< cell edge (m)
    double originX = 0.0;               ///< world x of the lower-left corner of cell (0, 0)
    double originY = 0.0;               ///< world y of the lower-left corner of cell (0, 0)
    int width = 0;                      ///< cells along x
    int height = 0;                     ///< cells along y
    std::vector<std::uint8_t> occupied; ///< width*height, row-major (y * width + x); 1 = blocked

    [[nodiscard]] bool inBounds(Cell c) const {
        return c.x >= 0 && c.y >= 0 && c.x < width && c.y < height;
    }
    [[nodiscard]] std::size_t index(Cell c) const {
        return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width) +
               static_cast<std::size_t>(c.x);
    }
    /// Out-of-bounds cells count as blocked.
    [[nodiscard]] bool blocked(Cell c) const { return !inBounds(c) || occupied[index(c)] != 0; }
    [[nodiscard]] Cell cellAt(double x, double y) const {
        return {static_cast<int>(std::floor((x - originX) / resolution)),
                static_cast<int>(std::floor((y - originY) / resolution))};
    }
    /// World coordinates of a cell's centre.
    [[nodiscard]] double centreX(Cell c) const { return originX + (c.x + 0.5) * resolution; }
    [[nodiscard]] double centreY(Cell c) const { return originY + (c.y + 0.5) * resolution; }
};

} // namespace ts::geometry
