#include "maps/movingai.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "geometry/world.h"
#include "maps/input.h"
#include "method/errors.h"

namespace planbench::maps {
namespace {
using method::ConfigError;

int ParseHeaderInt(std::istream& in, const std::string& key, const std::string& path, int line) {
  std::string text;
  if (!std::getline(in, text))
    throw ConfigError(path, line, "truncated header: missing '" + key + "'");
  if (!text.empty() && text.back() == '\r') text.pop_back();
  std::istringstream ss(text);
  std::string word, rest;
  long value = 0;
  if (!(ss >> word >> value) || word != key || value <= 0 || (ss >> rest)) {
    throw ConfigError(path, line, "expected '" + key + " N' with N > 0, got '" + text + "'");
  }
  if (value > 65536) {
    throw ConfigError(path, line,
                      key + " " + std::to_string(value) +
                          " is larger than the largest map side "
                          "read, 65536 (and at most " +
                          std::to_string(kMaxMapCells) + " cells)");
  }
  return static_cast<int>(value);
}
}  // namespace

GridMap LoadMovingAiMap(const std::string& path) {
  const std::string text = ReadInputFile(path, "MovingAI map");
  std::istringstream in(text);
  if (!in) throw ConfigError(path, 0, "cannot open map file");
  std::string line;
  if (!std::getline(in, line)) throw ConfigError(path, 1, "empty file (expected 'type octile')");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line.rfind("type ", 0) != 0)
    throw ConfigError(path, 1, "expected 'type octile', got '" + line + "'");
  GridMap grid;
  grid.height = ParseHeaderInt(in, "height", path, 2);
  grid.width = ParseHeaderInt(in, "width", path, 3);
  if (!std::getline(in, line) || (line != "map" && line != "map\r")) {
    throw ConfigError(path, 4, "expected 'map'");
  }
  // Sizes are checked against the limit and the file before anything is allocated.
  const long cells = static_cast<long>(grid.width) * grid.height;
  if (cells > kMaxMapCells) {
    throw ConfigError(path, 3,
                      "a " + std::to_string(grid.width) + " x " + std::to_string(grid.height) +
                          " map has " + std::to_string(cells) +
                          " cells; the largest map read has " + std::to_string(kMaxMapCells) +
                          " (4096 x 4096)");
  }
  // Rows are allocated as they are read: a header that declares more than the file holds
  // allocates nothing before its truncated row is found.
  const auto body = static_cast<long>(text.size()) - static_cast<long>(in.tellg());
  grid.blocked.reserve(static_cast<size_t>(std::max(0L, std::min(cells, body))));
  for (int row = 0; row < grid.height; ++row) {
    const int file_line = 5 + row;
    if (!std::getline(in, line)) {
      throw ConfigError(path, file_line,
                        "truncated map: " + std::to_string(grid.height) + " rows declared, " +
                            std::to_string(row) + " present");
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (static_cast<int>(line.size()) != grid.width) {
      throw ConfigError(path, file_line,
                        "row " + std::to_string(row) + " has " + std::to_string(line.size()) +
                            " cells, width is " + std::to_string(grid.width));
    }
    for (int x = 0; x < grid.width; ++x) {
      const char c = line[x];
      uint8_t blocked = 0;
      switch (c) {
        case '.':
        case 'G':
          blocked = 0;
          break;
        case '@':
        case 'O':
        case 'T':
        case 'S':
        case 'W':
          blocked = 1;
          break;
        default:
          throw ConfigError(
              path, file_line,
              std::string("unknown map character '") + c + "' at column " + std::to_string(x));
      }
      grid.blocked.push_back(blocked);
    }
  }
  int extra = 5 + grid.height;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) {
      throw ConfigError(
          path, extra,
          "more rows than the " + std::to_string(grid.height) + " the header declares");
    }
    ++extra;
  }
  return grid;
}

std::vector<MovingAiProblem> LoadMovingAiScenarios(const std::string& path) {
  const std::string text = ReadInputFile(path, "MovingAI scenario file");
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line.rfind("version", 0) != 0) {
    throw ConfigError(path, 1, "expected 'version 1'");
  }
  std::vector<MovingAiProblem> problems;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::istringstream ss(line);
    MovingAiProblem p;
    if (!(ss >> p.bucket >> p.map >> p.map_width >> p.map_height >> p.start_x >> p.start_y >>
          p.goal_x >> p.goal_y >> p.optimal_length)) {
      throw ConfigError(path, number,
                        "expected 9 fields: bucket map width height sx sy gx gy optimal_length");
    }
    p.line = number;
    problems.push_back(p);
  }
  return problems;
}

Scene LoadMovingAiScene(const std::string& path, const LoadOptions& options) {
  const GridMap grid = LoadMovingAiMap(path);
  Scene s;
  s.source = path;
  const auto slash = path.find_last_of('/');
  s.name = path.substr(slash == std::string::npos ? 0 : slash + 1);
  s.bounds = {0.0, 0.0, static_cast<double>(grid.width), static_cast<double>(grid.height)};
  s.robot = options.robot.value_or(geometry::Robot{0.4, 0.8, 1.0});
  s.lattice_spacing = options.lattice_spacing.value_or(1.0);
  s.lattice_origin = {0.5, 0.5};
  s.goal_tolerance = options.goal_tolerance.value_or(0.5);
  for (const auto& b : MergeOccupiedCells(grid, 1.0, {0.0, 0.0})) s.obstacles.push_back(b);
  const std::string scen = options.scenario_file.empty() ? path + ".scen" : options.scenario_file;
  s.has_query = false;
  if (options.start && options.goal) {
    s.start = *options.start;
    s.goal = *options.goal;
    s.has_query = true;
  } else if (std::ifstream(scen).good()) {
    const auto problems = LoadMovingAiScenarios(scen);
    if (options.scenario_index < 0 || options.scenario_index >= static_cast<int>(problems.size())) {
      throw ConfigError(scen, 0,
                        "scenario index " + std::to_string(options.scenario_index) +
                            " out of range (" + std::to_string(problems.size()) + " problems)");
    }
    const auto& p = problems[options.scenario_index];
    // The problem must be of this map: its cells inside it (the .scen's own sizes too).
    if (p.map_width != grid.width || p.map_height != grid.height) {
      throw ConfigError(scen, p.line,
                        "the problem is for a " + std::to_string(p.map_width) + " x " +
                            std::to_string(p.map_height) + " map, " + path + " is " +
                            std::to_string(grid.width) + " x " + std::to_string(grid.height));
    }
    if (!grid.InBounds(p.start_x, p.start_y) || !grid.InBounds(p.goal_x, p.goal_y)) {
      throw ConfigError(scen, p.line, "the start or goal cell lies outside the map");
    }
    const auto a = MovingAiCellCentre(p.start_x, p.start_y, grid.height);
    const auto g = MovingAiCellCentre(p.goal_x, p.goal_y, grid.height);
    s.start = {a.x, a.y, 0.0};
    s.goal = g;
    s.name += "#" + std::to_string(options.scenario_index);
    s.has_query = true;
  }
  const std::string too_big = LatticeSizeProblem(s);
  if (!too_big.empty()) throw ConfigError(path, 0, too_big);
  if (s.has_query) ValidateQuery(s, *s.BuildWorld());
  return s;
}

}  // namespace planbench::maps
