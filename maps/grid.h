#pragma once
/// Occupancy grids (MovingAI maps, ROS maps) and their conversion to a few collision boxes.

#include <cstdint>
#include <vector>

#include "geometry/shapes.h"

namespace planbench::maps {

/// A row-major occupancy grid; row 0 is the top row of the file it came from.
struct GridMap {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> blocked;  ///< 1 = occupied

  bool Blocked(int x, int row) const { return blocked[static_cast<size_t>(row) * width + x] != 0; }
  bool InBounds(int x, int row) const { return x >= 0 && row >= 0 && x < width && row < height; }
  /// Free and inside the grid.
  bool Free(int x, int row) const { return InBounds(x, row) && !Blocked(x, row); }
};

/// Covers the occupied cells with axis-aligned boxes, greedily merging each cell with the
/// widest run to its right and then as many identical runs below as are free to take. Cell
/// (x, row) becomes [ox + x s, ox + (x + 1) s] x [oy + (H - 1 - row) s, oy + (H - row) s], so the
/// world's y axis points up while the file's rows go down.
std::vector<geometry::Box> MergeOccupiedCells(const GridMap& grid, double cell_size,
                                              geometry::Vec2 origin);

}  // namespace planbench::maps
