#include "maps/grid.h"

namespace planbench::maps {

std::vector<geometry::Box> MergeOccupiedCells(const GridMap& grid, double s, geometry::Vec2 o) {
  std::vector<uint8_t> used(grid.blocked.size(), 0);
  auto take = [&](int x, int row) {
    const size_t k = static_cast<size_t>(row) * grid.width + x;
    return grid.blocked[k] && !used[k];
  };
  std::vector<geometry::Box> boxes;
  for (int row = 0; row < grid.height; ++row) {
    for (int x = 0; x < grid.width; ++x) {
      if (!take(x, row)) continue;
      int x_end = x + 1;
      while (x_end < grid.width && take(x_end, row)) ++x_end;
      int row_end = row + 1;
      for (; row_end < grid.height; ++row_end) {
        bool full = true;
        for (int k = x; k < x_end && full; ++k) full = take(k, row_end);
        if (!full) break;
      }
      for (int r = row; r < row_end; ++r) {
        for (int k = x; k < x_end; ++k) used[static_cast<size_t>(r) * grid.width + k] = 1;
      }
      boxes.push_back({o.x + x * s, o.y + (grid.height - row_end) * s, o.x + x_end * s,
                       o.y + (grid.height - row) * s});
      x = x_end - 1;
    }
  }
  return boxes;
}

}  // namespace planbench::maps
