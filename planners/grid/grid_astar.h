#pragma once
/// A* directly on an occupancy grid with the MovingAI benchmark's rules (Sturtevant,
/// "Benchmarks for Grid-Based Pathfinding", IEEE Trans. CIAIG 4(2), 2012): 8-connected,
/// diagonal moves cost sqrt(2) and need both side cells free (no corner cutting).

#include <cstdint>
#include <utility>
#include <vector>

#include "maps/grid.h"

namespace planbench::planners {

/// Result of one grid search.
struct GridPathResult {
  bool found = false;
  double length = 0.0;                     ///< in cells
  std::vector<std::pair<int, int>> cells;  ///< (x, row) from start to goal
  long expanded = 0;
};

/// A reusable grid A*: the search buffers are allocated once per map and reset in O(1) per query
/// by a generation counter, so a scenario file of hundreds of problems allocates nothing.
class GridAStar {
 public:
  explicit GridAStar(const maps::GridMap& grid);

  /// Shortest path between two cells (x, row); not found when either is blocked or the goal
  /// is unreachable. The heuristic is the octile distance, consistent for these moves.
  GridPathResult Search(int start_x, int start_row, int goal_x, int goal_row);

 private:
  struct OpenEntry {
    double f;
    double g;
    int cell;
  };
  const maps::GridMap& grid_;
  std::vector<double> g_;
  std::vector<int> parent_;
  std::vector<uint32_t> seen_;    // generation in which g_ and parent_ were set
  std::vector<uint32_t> closed_;  // generation in which the cell was expanded
  uint32_t generation_ = 0;
  std::vector<OpenEntry> open_;
};

}  // namespace planbench::planners
