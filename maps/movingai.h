#pragma once
/// MovingAI 2D pathfinding benchmark maps (`.map`) and scenarios (`.scen`).

#include <string>
#include <vector>

#include "maps/grid.h"
#include "maps/scene.h"

namespace planbench::maps {

/// One problem line of a `.scen` file (coordinates are columns and rows of the map).
struct MovingAiProblem {
  int bucket = 0;
  std::string map;
  int map_width = 0, map_height = 0;
  int start_x = 0, start_y = 0, goal_x = 0, goal_y = 0;
  double optimal_length = 0.0;
  int line = 0;  ///< its line in the .scen file, for messages
};

/// Reads a `.map`: `.` and `G` are passable; `@ O T S W` are blocked. Throws ConfigError.
GridMap LoadMovingAiMap(const std::string& path);

/// Reads a `version 1` `.scen` file. Throws ConfigError with the bad line.
std::vector<MovingAiProblem> LoadMovingAiScenarios(const std::string& path);

/// A Scene of the map: one box per merged run of blocked cells, bounds [0, W] x [0, H], the
/// lattice at the cell centres (spacing 1, origin (0.5, 0.5)); start and goal from problem
/// `options.scenario_index` of `options.scenario_file` (default MAP.map.scen) when present.
Scene LoadMovingAiScene(const std::string& path, const LoadOptions& options);

/// World position of the centre of cell (x, row) of a map of the given height.
inline geometry::Vec2 MovingAiCellCentre(int x, int row, int height) {
  return {x + 0.5, height - 1 - row + 0.5};
}

}  // namespace planbench::maps
