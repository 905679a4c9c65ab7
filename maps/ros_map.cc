#include "maps/ros_map.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "maps/input.h"
#include "maps/scene.h"
#include "method/errors.h"

namespace planbench::maps {
namespace {
using method::ConfigError;

double Number(const YAML::Node& n, const std::string& file, const std::string& what) {
  const int line = YamlLine(n, 1);
  double v = 0.0;
  try {
    if (!n.IsScalar()) throw ConfigError(file, line, what + " must be a number");
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw ConfigError(file, line, what + " must be a number, not '" + n.Scalar() + "'");
  }
  if (!std::isfinite(v) || std::abs(v) > kMaxSceneCoordinate) {
    throw ConfigError(file, line,
                      what + " must be finite and within +-1e6, not '" + n.Scalar() + "'");
  }
  return v;
}

// A PGM header field: a decimal integer in [1, max], else a ConfigError at its byte offset.
int HeaderInt(const std::string& token, long offset, const std::string& file,
              const std::string& what, long max) {
  long v = 0;
  const bool digits = !token.empty() && token.size() <= 9 &&
                      token.find_first_not_of("0123456789") == std::string::npos;
  if (digits) v = std::stol(token);
  if (!digits || v < 1 || v > max) {
    throw ConfigError(file, 0,
                      "byte " + std::to_string(offset) + ": PGM " + what + " '" + token +
                          "' must be an integer in [1, " + std::to_string(max) + "]");
  }
  return static_cast<int>(v);
}

// Reads the next PGM header token, skipping whitespace and # comments; `offset` gets the byte
// offset where it starts (for messages: a PGM has no lines to speak of).
bool NextToken(std::istream& in, std::string* token, long* offset) {
  token->clear();
  int c;
  while ((c = in.get()) != EOF) {
    if (c == '#') {
      while ((c = in.get()) != EOF && c != '\n') {
      }
    } else if (!std::isspace(c)) {
      break;
    }
  }
  if (c == EOF) return false;
  *offset = static_cast<long>(in.tellg()) - 1;
  do {
    token->push_back(static_cast<char>(c));
  } while ((c = in.peek()) != EOF && !std::isspace(c) && in.get());
  return true;
}
}  // namespace

RosMapInfo LoadRosMapInfo(const std::string& path) {
  const YAML::Node root = LoadYamlDocument(ReadInputFile(path, "ROS map file"), path);
  if (!root.IsMap()) throw ConfigError(path, 1, "a ROS map must be a YAML mapping");
  for (const char* key : {"image", "resolution", "origin"}) {
    if (!root[key]) throw ConfigError(path, 1, std::string("missing key '") + key + "'");
  }
  RosMapInfo info;
  if (!root["image"].IsScalar() || root["image"].Scalar().empty()) {
    throw ConfigError(path, YamlLine(root["image"], 1), "image must be a file name");
  }
  const std::string image = root["image"].Scalar();
  const auto slash = path.find_last_of('/');
  info.image = (image.empty() || image[0] == '/' || slash == std::string::npos)
                   ? image
                   : path.substr(0, slash + 1) + image;
  // A missing or unreadable image is the YAML's mistake: named at its `image:` line, with why.
  try {
    CheckInputFile(info.image, "PGM image");
  } catch (const ConfigError& e) {
    throw ConfigError(path, YamlLine(root["image"], 1), "image '" + image + "': " + e.what());
  }
  info.origin_line = YamlLine(root["origin"], 1);
  info.resolution_line = YamlLine(root["resolution"], 1);
  info.resolution = Number(root["resolution"], path, "resolution");
  if (!(info.resolution >= 1e-6)) {
    throw ConfigError(
        path, YamlLine(root["resolution"], 1),
        "resolution must be >= 1e-6 (metres a cell), not " + root["resolution"].Scalar());
  }
  const YAML::Node origin = root["origin"];
  if (!origin.IsSequence() || origin.size() < 2 || origin.size() > 3) {
    throw ConfigError(path, YamlLine(origin, 1), "origin must be [x, y, yaw]");
  }
  info.origin = {Number(origin[0], path, "origin x"), Number(origin[1], path, "origin y")};
  if (origin.size() == 3) Number(origin[2], path, "origin yaw");
  if (root["negate"]) {
    const double negate = Number(root["negate"], path, "negate");
    if (negate != 0.0 && negate != 1.0)
      throw ConfigError(path, YamlLine(root["negate"], 1), "negate must be 0 or 1");
    info.negate = negate != 0.0;
  }
  for (const char* key : {"occupied_thresh", "free_thresh"}) {
    if (!root[key]) continue;
    const double v = Number(root[key], path, key);
    if (!(v >= 0.0 && v <= 1.0))
      throw ConfigError(path, YamlLine(root[key], 1), std::string(key) + " must be in [0, 1]");
    (std::string(key) == "free_thresh" ? info.free_thresh : info.occupied_thresh) = v;
  }
  if (!(info.free_thresh < info.occupied_thresh)) {
    // At the line of the one given when the other is the default.
    const YAML::Node given = root["free_thresh"] ? root["free_thresh"] : root["occupied_thresh"];
    throw ConfigError(path, YamlLine(given, 1),
                      "free_thresh must be below occupied_thresh (their defaults: 0.196 and "
                      "0.65)");
  }
  return info;
}

GridMap LoadRosGrid(const RosMapInfo& info, bool unknown_is_free) {
  const std::string& file = info.image;
  std::istringstream in(ReadInputFile(file, "PGM image"));
  const long file_size = static_cast<long>(in.str().size());
  std::string magic, w, h, maxval;
  long at = 0, w_at = 0, h_at = 0, maxval_at = 0;
  if (!NextToken(in, &magic, &at) || (magic != "P5" && magic != "P2")) {
    throw ConfigError(file, 0, "byte 0: not a PGM image (expected P5 or P2)");
  }
  if (!NextToken(in, &w, &w_at) || !NextToken(in, &h, &h_at) ||
      !NextToken(in, &maxval, &maxval_at)) {
    throw ConfigError(file, 0,
                      "byte " + std::to_string(file_size) +
                          ": truncated PGM header (expected width, height and maxval)");
  }
  GridMap grid;
  grid.width = HeaderInt(w, w_at, file, "width", 65536);
  grid.height = HeaderInt(h, h_at, file, "height", 65536);
  const int max_value = HeaderInt(maxval, maxval_at, file, "maxval (8-bit images only)", 255);
  // Sizes are checked against the limit and the file's length before anything is allocated.
  const long n_cells = static_cast<long>(grid.width) * grid.height;
  if (n_cells > kMaxMapCells) {
    throw ConfigError(file, 0,
                      "byte " + std::to_string(w_at) + ": a " + w + " x " + h + " image has " +
                          std::to_string(n_cells) + " cells; the largest map read has " +
                          std::to_string(kMaxMapCells) + " (4096 x 4096)");
  }
  const size_t n = static_cast<size_t>(n_cells);
  std::vector<int> values(n);
  if (magic == "P5") {
    in.get();  // the single whitespace after maxval
    const long data_at = static_cast<long>(in.tellg());
    if (data_at < 0 || file_size - data_at < n_cells) {
      throw ConfigError(file, 0,
                        "byte " + std::to_string(std::max(0L, data_at)) + ": truncated PGM data: " +
                            std::to_string(n_cells) + " bytes needed for " + w + " x " + h + ", " +
                            std::to_string(std::max(0L, file_size - data_at)) + " present");
    }
    for (size_t i = 0; i < n; ++i) values[i] = static_cast<unsigned char>(in.get());
  } else {
    for (size_t i = 0; i < n; ++i) {
      const long value_at = static_cast<long>(in.tellg());
      if (!(in >> values[i]) || values[i] < 0 || values[i] > max_value) {
        throw ConfigError(file, 0,
                          "byte " + std::to_string(std::max(0L, value_at)) + ": PGM value " +
                              std::to_string(i) + " is missing or not in [0, maxval]");
      }
    }
  }
  grid.blocked.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const double v = values[i] * 255.0 / max_value;
    const double p = info.negate ? v / 255.0 : (255.0 - v) / 255.0;
    if (p > info.occupied_thresh) {
      grid.blocked[i] = 1;
    } else if (p < info.free_thresh) {
      grid.blocked[i] = 0;
    } else {
      grid.blocked[i] = unknown_is_free ? 0 : 1;
    }
  }
  return grid;
}

Scene LoadRosScene(const std::string& path, const LoadOptions& options) {
  const RosMapInfo info = LoadRosMapInfo(path);
  const GridMap grid = LoadRosGrid(info, options.unknown_is_free);
  Scene s;
  s.source = path;
  const auto slash = path.find_last_of('/');
  s.name = path.substr(slash == std::string::npos ? 0 : slash + 1);
  const double r = info.resolution;
  s.bounds = {info.origin.x, info.origin.y, info.origin.x + grid.width * r,
              info.origin.y + grid.height * r};
  s.robot = options.robot.value_or(geometry::Robot{0.105, 0.160, 0.22});
  s.lattice_spacing = options.lattice_spacing.value_or(s.robot.radius);
  s.lattice_origin = info.origin;
  s.goal_tolerance = options.goal_tolerance.value_or(0.5 * s.lattice_spacing);
  if (std::max(std::abs(s.bounds.x_max), std::abs(s.bounds.y_max)) > kMaxSceneCoordinate) {
    throw ConfigError(path, info.origin_line,
                      "origin + size x resolution reaches beyond +-1e6 (the largest coordinate)");
  }
  // The lattice's size is the map's extent (the image's cells x `resolution`) over the spacing
  // (the robot's radius unless given): named at the resolution's line, with the image's size.
  const std::string too_big = LatticeSizeProblem(s);
  if (!too_big.empty()) {
    std::ostringstream msg;
    msg << "resolution " << r << " x the image's " << grid.width << " x " << grid.height
        << " cells: " << too_big;
    throw ConfigError(path, info.resolution_line, msg.str());
  }
  for (const auto& b : MergeOccupiedCells(grid, r, info.origin)) s.obstacles.push_back(b);
  s.has_query = options.start.has_value() && options.goal.has_value();
  if (s.has_query) {
    s.start = *options.start;
    s.goal = *options.goal;
    ValidateQuery(s, *s.BuildWorld());
  }
  return s;
}

}  // namespace planbench::maps
