#include "maps/ros_map.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "geometry/errors.h"

namespace planbench::maps {
namespace {
using geometry::ConfigError;

double Number(const YAML::Node& n, const std::string& file, const std::string& what) {
  const int line = n.Mark().line + 1;
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) throw ConfigError(file, line, what + " must be finite");
    return v;
  } catch (const YAML::Exception&) {
    throw ConfigError(file, line, what + " must be a number");
  }
}

// Reads the next PGM header token, skipping whitespace and # comments.
bool NextToken(std::istream& in, std::string* token) {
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
  do {
    token->push_back(static_cast<char>(c));
  } while ((c = in.peek()) != EOF && !std::isspace(c) && in.get());
  return true;
}
}  // namespace

RosMapInfo LoadRosMapInfo(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path, 0, "cannot open file");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path, e.mark.line + 1, "malformed YAML: " + e.msg);
  }
  if (!root.IsMap()) throw ConfigError(path, 1, "a ROS map must be a YAML mapping");
  for (const char* key : {"image", "resolution", "origin"}) {
    if (!root[key]) throw ConfigError(path, 1, std::string("missing key '") + key + "'");
  }
  RosMapInfo info;
  const std::string image = root["image"].as<std::string>();
  const auto slash = path.find_last_of('/');
  info.image = (image.empty() || image[0] == '/' || slash == std::string::npos)
                   ? image
                   : path.substr(0, slash + 1) + image;
  info.resolution = Number(root["resolution"], path, "resolution");
  if (!(info.resolution > 0.0)) {
    throw ConfigError(path, root["resolution"].Mark().line + 1, "resolution must be > 0");
  }
  const YAML::Node origin = root["origin"];
  if (!origin.IsSequence() || origin.size() < 2) {
    throw ConfigError(path, origin.Mark().line + 1, "origin must be [x, y, yaw]");
  }
  info.origin = {Number(origin[0], path, "origin x"), Number(origin[1], path, "origin y")};
  if (root["negate"]) info.negate = Number(root["negate"], path, "negate") != 0.0;
  if (root["occupied_thresh"])
    info.occupied_thresh = Number(root["occupied_thresh"], path, "occupied_thresh");
  if (root["free_thresh"]) info.free_thresh = Number(root["free_thresh"], path, "free_thresh");
  if (!(info.free_thresh < info.occupied_thresh)) {
    throw ConfigError(path, 1, "free_thresh must be below occupied_thresh");
  }
  return info;
}

GridMap LoadRosGrid(const RosMapInfo& info, bool unknown_is_free) {
  std::ifstream in(info.image, std::ios::binary);
  if (!in) throw ConfigError(info.image, 0, "cannot open map image");
  std::string magic, w, h, maxval;
  if (!NextToken(in, &magic) || (magic != "P5" && magic != "P2")) {
    throw ConfigError(info.image, 1, "not a PGM image (expected P5 or P2)");
  }
  if (!NextToken(in, &w) || !NextToken(in, &h) || !NextToken(in, &maxval)) {
    throw ConfigError(info.image, 0, "truncated PGM header");
  }
  GridMap grid;
  try {
    grid.width = std::stoi(w);
    grid.height = std::stoi(h);
  } catch (const std::exception&) {
    throw ConfigError(info.image, 0, "bad PGM size '" + w + " " + h + "'");
  }
  const int max_value = std::atoi(maxval.c_str());
  if (grid.width <= 0 || grid.height <= 0 || max_value <= 0 || max_value > 255) {
    throw ConfigError(info.image, 0, "unsupported PGM (need 8-bit, positive size)");
  }
  const size_t n = static_cast<size_t>(grid.width) * grid.height;
  std::vector<int> values(n);
  if (magic == "P5") {
    in.get();  // the single whitespace after maxval
    std::vector<unsigned char> raw(n);
    if (!in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(n))) {
      throw ConfigError(info.image, 0, "truncated PGM data");
    }
    for (size_t i = 0; i < n; ++i) values[i] = raw[i];
  } else {
    for (size_t i = 0; i < n; ++i) {
      if (!(in >> values[i])) throw ConfigError(info.image, 0, "truncated PGM data");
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
