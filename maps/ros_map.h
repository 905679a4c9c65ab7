#pragma once
/// ROS map_server maps: a YAML file naming a PGM image, its resolution and origin.

#include <string>

#include "maps/grid.h"
#include "maps/scene.h"

namespace planbench::maps {

/// The metadata of a map_server YAML file.
struct RosMapInfo {
  std::string image;  ///< resolved path of the image
  double resolution = 0.05;
  geometry::Vec2 origin;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  int origin_line = 0;      ///< the YAML line of `origin`, for the messages of the grid's extent
  int resolution_line = 0;  ///< the YAML line of `resolution`: the map's size in metres
};

/// Reads the YAML metadata. Throws ConfigError.
RosMapInfo LoadRosMapInfo(const std::string& yaml_path);

/// Reads an 8-bit PGM (P5 binary or P2 text) and thresholds it in trinary mode: occupancy
/// p = (255 - v) / 255 (v / 255 when negated); p > occupied_thresh is occupied, p < free_thresh
/// free, anything between unknown, which is occupied unless `unknown_is_free`.
GridMap LoadRosGrid(const RosMapInfo& info, bool unknown_is_free);

/// A Scene of the map with robot, start and goal from `options` (robot default: TurtleBot3
/// Burger, radius 0.105 m, wheel separation 0.160 m, 0.22 m/s). Without start and goal the scene
/// has has_query = false.
Scene LoadRosScene(const std::string& yaml_path, const LoadOptions& options);

}  // namespace planbench::maps
