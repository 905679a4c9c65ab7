#include "maps/scene.h"

#include <sys/stat.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "geometry/world.h"
#include "maps/input.h"
#include "maps/lattice.h"
#include "maps/movingai.h"
#include "maps/ros_map.h"
#include "method/errors.h"

namespace planbench::maps {
namespace {

using method::ConfigError;

int LineOf(const YAML::Node& node, int fallback) { return YamlLine(node, fallback); }

std::string Str(double v) {
  std::ostringstream ss;
  ss << v;
  return ss.str();
}

// What is wrong with the scene's start or goal ("" when both are fine); `which` gets "start" or
// "goal", so that a scene file can point at that key's line.
std::string QueryProblem(const Scene& s, const geometry::World& world, std::string* which) {
  auto check = [&](const std::string& what, geometry::Vec2 p) -> std::string {
    std::ostringstream msg;
    const auto& b = s.bounds;
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || std::abs(p.x) > kMaxSceneCoordinate ||
        std::abs(p.y) > kMaxSceneCoordinate) {
      msg << what << " (" << p.x << ", " << p.y << ") must be finite and within +-"
          << kMaxSceneCoordinate;
    } else if (p.x < b.x_min || p.x > b.x_max || p.y < b.y_min || p.y > b.y_max) {
      msg << what << " (" << p.x << ", " << p.y << ") is out of bounds [" << b.x_min << ", "
          << b.x_max << "] x [" << b.y_min << ", " << b.y_max << "]";
    } else if (!world.IsValid(p)) {
      msg << what << " (" << p.x << ", " << p.y << ") is not a valid pose: the robot disc (radius "
          << s.robot.radius << ") leaves the bounds or touches an obstacle";
    }
    return msg.str();
  };
  *which = "start";
  if (!std::isfinite(s.start.theta) || std::abs(s.start.theta) > kMaxTheta) {
    return "start theta " + Str(s.start.theta) + " must be within +-" + Str(kMaxTheta) + " rad";
  }
  std::string bad = check("start", s.start.position());
  if (!bad.empty()) return bad;
  *which = "goal";
  return check("goal", s.goal);
}

/// Walks a YAML tree and raises errors at the right line.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const YAML::Node& node, int fallback, const std::string& what) const {
    throw ConfigError(file_, LineOf(node, fallback), what);
  }

  // A mapping with exactly the allowed keys, the required ones present.
  void ExpectMap(const YAML::Node& node, const std::string& where,
                 const std::set<std::string>& required, const std::set<std::string>& optional,
                 int fallback) const {
    if (!node.IsMap()) Fail(node, fallback, where + " must be a mapping");
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) Fail(kv.first, fallback, where + " has a key that is not a name");
      const std::string key = kv.first.Scalar();
      if (!required.count(key) && !optional.count(key)) {
        Fail(kv.first, fallback, "unknown key '" + key + "' in " + where);
      }
    }
    for (const auto& key : required) {
      if (!node[key]) Fail(node, fallback, "missing key '" + key + "' in " + where);
    }
  }

  double Number(const YAML::Node& node, const std::string& what, int fallback) const {
    if (!node.IsScalar()) Fail(node, fallback, what + " must be a number");
    double value = 0.0;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      Fail(node, fallback, what + " must be a number, not '" + node.Scalar() + "'");
    }
    if (!std::isfinite(value)) Fail(node, fallback, what + " must be finite, not " + node.Scalar());
    if (std::abs(value) > kMaxSceneCoordinate) {
      Fail(node, fallback,
           what + " must be within +-" + Str(kMaxSceneCoordinate) + ", not " + node.Scalar());
    }
    return value;
  }

  double Positive(const YAML::Node& node, const std::string& what, int fallback) const {
    const double v = Number(node, what, fallback);
    if (!(v > 0.0)) Fail(node, fallback, what + " must be > 0, not " + node.Scalar());
    return v;
  }

  std::vector<double> Numbers(const YAML::Node& node, const std::string& what, size_t count,
                              int fallback) const {
    if (!node.IsSequence()) Fail(node, fallback, what + " must be a list of numbers");
    if (count > 0 && node.size() != count) {
      Fail(node, fallback,
           what + " needs " + std::to_string(count) + " numbers, has " +
               std::to_string(node.size()));
    }
    std::vector<double> out;
    for (const auto& item : node) out.push_back(Number(item, what, LineOf(node, fallback)));
    return out;
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

// One shape, `type: value`, of an obstacle or a mover (`where` names it in messages).
geometry::Obstacle ParseShape(const Reader& r, const std::string& type, const YAML::Node& value,
                              const std::string& where, int line) {
  if (type == "box") {
    const auto v = r.Numbers(value, where + " box [x_min, y_min, x_max, y_max]", 4, line);
    if (!(v[0] < v[2]) || !(v[1] < v[3])) {
      r.Fail(value, line,
             where + " box needs x_min < x_max and y_min < y_max (zero or negative size)");
    }
    return geometry::Box{v[0], v[1], v[2], v[3]};
  }
  if (type == "circle") {
    const auto v = r.Numbers(value, where + " circle [cx, cy, r]", 3, line);
    if (!(v[2] > 0.0)) r.Fail(value, line, where + " circle radius must be > 0");
    return geometry::Circle{v[0], v[1], v[2]};
  }
  if (type == "polygon") {
    if (!value.IsSequence() || value.size() < 3) {
      r.Fail(value, line, where + " polygon needs a list of at least 3 [x, y] points");
    }
    geometry::Polygon poly;
    for (const auto& p : value) {
      const auto xy = r.Numbers(p, where + " polygon point [x, y]", 2, line);
      poly.vertices.push_back({xy[0], xy[1]});
    }
    if (!geometry::IsStrictlyConvex(poly.vertices)) {
      r.Fail(value, line, where + " polygon must be convex (no repeated or collinear points)");
    }
    poly.vertices = geometry::CounterClockwise(poly.vertices);
    return poly;
  }
  throw ConfigError(
      r.file(), line,
      "unknown obstacle type '" + type + "' in " + where + " (expected box, circle or polygon)");
}

geometry::Obstacle ParseObstacle(const Reader& r, const YAML::Node& node, size_t index,
                                 int fallback) {
  const std::string where = "obstacle " + std::to_string(index + 1);
  if (!node.IsMap() || node.size() != 1) {
    r.Fail(node, fallback,
           where + " must be one of {box: [...]}, {circle: [...]}, {polygon: [...]}");
  }
  const auto kv = *node.begin();
  return ParseShape(r, kv.first.Scalar(), kv.second, where, LineOf(kv.first, fallback));
}

// The waypoints of a mover: at least two [x, y], the first its shape's centre, none repeating
// the one before it (a zero-length leg has no direction to move along).
std::vector<geometry::Vec2> ParseWaypoints(const Reader& r, const YAML::Node& node,
                                           const geometry::Obstacle& shape,
                                           const std::string& where, int line) {
  if (!node.IsSequence() || node.size() < 2) {
    r.Fail(node, line, where + " waypoints need a list of at least 2 [x, y] points");
  }
  std::vector<geometry::Vec2> points;
  for (const auto& p : node) {
    const auto xy = r.Numbers(p, where + " waypoint [x, y]", 2, line);
    if (!points.empty() && points.back().x == xy[0] && points.back().y == xy[1]) {
      r.Fail(
          p, line,
          where + " waypoint " + std::to_string(points.size() + 1) + " repeats the one before it");
    }
    points.push_back({xy[0], xy[1]});
  }
  const geometry::Vec2 c = geometry::ShapeCentre(shape);
  const double tol = 1e-9 * std::max({1.0, std::abs(c.x), std::abs(c.y)});
  if (std::abs(points[0].x - c.x) > tol || std::abs(points[0].y - c.y) > tol) {
    r.Fail(node, line,
           where + " first waypoint (" + Str(points[0].x) + ", " + Str(points[0].y) +
               ") must be the shape's centre (" + Str(c.x) + ", " + Str(c.y) +
               ") at t = 0 (a polygon's centre is the mean of its vertices)");
  }
  return points;
}

// One entry of `moving:` (CONTRACTS.md, "Moving obstacles").
geometry::MovingObstacle ParseMover(const Reader& r, const YAML::Node& node, size_t index,
                                    const geometry::Bounds& bounds, int fallback) {
  const std::string where = "moving obstacle " + std::to_string(index + 1);
  r.ExpectMap(node, where, {},
              {"box", "circle", "polygon", "velocity", "bounce", "waypoints", "speed", "mode"},
              fallback);
  const int line = LineOf(node, fallback);
  auto key_line = [&](const char* key) { return LineOf(node[key], line); };
  int shapes = 0;
  for (const char* type : {"box", "circle", "polygon"}) shapes += node[type] ? 1 : 0;
  if (shapes != 1) {
    r.Fail(node, line, where + " needs exactly one shape: box, circle or polygon");
  }
  geometry::MovingObstacle m;
  for (const char* type : {"box", "circle", "polygon"}) {
    if (node[type]) m.shape = ParseShape(r, type, node[type], where, key_line(type));
  }
  if (!node["velocity"] == !node["waypoints"]) {
    r.Fail(node, line,
           where + " needs either velocity: [vx, vy] or waypoints: [[x, y], ...], not " +
               (node["velocity"] ? "both" : "neither"));
  }
  if (node["velocity"]) {
    for (const char* key : {"speed", "mode"}) {
      if (node[key]) r.Fail(node[key], key_line(key), where + ": " + key + " goes with waypoints");
    }
    const auto v =
        r.Numbers(node["velocity"], where + " velocity [vx, vy]", 2, key_line("velocity"));
    m.velocity = {v[0], v[1]};
    if (const YAML::Node b = node["bounce"]) {
      if (!b.IsScalar() || (b.Scalar() != "true" && b.Scalar() != "false")) {
        r.Fail(b, key_line("bounce"), where + " bounce must be true or false");
      }
      m.bounce = b.Scalar() == "true";
    }
    const geometry::Bounds e = geometry::ShapeExtent(m.shape);
    if (m.bounce && (e.x_min < bounds.x_min || e.y_min < bounds.y_min || e.x_max > bounds.x_max ||
                     e.y_max > bounds.y_max)) {
      r.Fail(node, line,
             where + " leaves the bounds at t = 0: a mover that bounces must start inside them");
    }
    return m;
  }
  if (node["bounce"]) {
    r.Fail(node["bounce"], key_line("bounce"), where + ": bounce goes with velocity");
  }
  for (const char* key : {"speed", "mode"}) {
    if (!node[key]) r.Fail(node, line, "missing key '" + std::string(key) + "' in " + where);
  }
  m.has_waypoints = true;
  m.waypoints = ParseWaypoints(r, node["waypoints"], m.shape, where, key_line("waypoints"));
  m.speed = r.Positive(node["speed"], where + " speed", key_line("speed"));
  const YAML::Node mode = node["mode"];
  const std::string name = mode.IsScalar() ? mode.Scalar() : "";
  if (name == "loop") {
    m.mode = geometry::MoverMode::kLoop;
  } else if (name == "yoyo") {
    m.mode = geometry::MoverMode::kYoyo;
  } else if (name == "once") {
    m.mode = geometry::MoverMode::kOnce;
  } else {
    r.Fail(mode, key_line("mode"), where + " mode must be loop, yoyo or once, not '" + name + "'");
  }
  return m;
}

}  // namespace

std::shared_ptr<const geometry::World> Scene::BuildWorld() const {
  return std::make_shared<geometry::World>(bounds, robot.radius, obstacles, moving);
}

geometry::Problem Scene::MakeProblem(std::shared_ptr<const geometry::World> world) const {
  geometry::Problem p;
  p.world = std::move(world);
  p.robot = robot;
  p.start = start;
  p.goal = goal;
  p.goal_tolerance = goal_tolerance;
  p.lattice_spacing = lattice_spacing;
  p.lattice_origin = lattice_origin;
  p.scene_name = name;
  return p;
}

Scene ParseScene(const std::string& text, const std::string& file) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw ConfigError(file, 0, "empty file (expected a planbench-scene/1 YAML mapping)");
  }
  if (text.find('\0') != std::string::npos) {
    throw ConfigError(file, 0, "binary data (expected a planbench-scene/1 YAML mapping)");
  }
  const YAML::Node root = LoadYamlDocument(text, file);
  Reader r(file);
  if (!root.IsMap())
    r.Fail(root, 1, "a scene must be a YAML mapping with format: planbench-scene/1");
  r.ExpectMap(root, "the scene", {"format", "name", "bounds", "robot", "start", "goal"},
              {"lattice", "obstacles", "moving"}, 1);
  const YAML::Node format = root["format"];
  if (!format.IsScalar() || format.Scalar() != "planbench-scene/1") {
    r.Fail(format, 1, "format must be planbench-scene/1");
  }
  Scene s;
  s.source = file;
  const YAML::Node name = root["name"];
  if (!name.IsScalar() || name.Scalar().empty()) r.Fail(name, 1, "name must be a non-empty string");
  s.name = name.Scalar();

  const YAML::Node bounds = root["bounds"];
  r.ExpectMap(bounds, "bounds", {"width", "height"}, {}, LineOf(root, 1));
  s.bounds = {0.0, 0.0, r.Positive(bounds["width"], "bounds.width", 1),
              r.Positive(bounds["height"], "bounds.height", 1)};

  const YAML::Node robot = root["robot"];
  r.ExpectMap(robot, "robot", {"radius", "wheel_base", "max_wheel_speed"}, {}, 1);
  s.robot.radius = r.Positive(robot["radius"], "robot.radius", 1);
  s.robot.wheel_base = r.Positive(robot["wheel_base"], "robot.wheel_base", 1);
  s.robot.max_wheel_speed = r.Positive(robot["max_wheel_speed"], "robot.max_wheel_speed", 1);

  const YAML::Node start = root["start"];
  r.ExpectMap(start, "start", {"x", "y"}, {"theta"}, 1);
  s.start = {r.Number(start["x"], "start.x", 1), r.Number(start["y"], "start.y", 1),
             start["theta"] ? r.Number(start["theta"], "start.theta", 1) : 0.0};
  if (std::abs(s.start.theta) > kMaxTheta) {
    r.Fail(
        start["theta"], 1,
        "start.theta must be within +-" + Str(kMaxTheta) + " rad, not " + start["theta"].Scalar());
  }

  const YAML::Node lattice = root["lattice"];
  if (lattice) {
    r.ExpectMap(lattice, "lattice", {"spacing"}, {}, 1);
    s.lattice_spacing = r.Positive(lattice["spacing"], "lattice.spacing", 1);
    if (s.lattice_spacing > std::min(s.bounds.width(), s.bounds.height())) {
      r.Fail(lattice["spacing"], 1, "lattice.spacing must not exceed the bounds");
    }
    const std::string too_big = LatticeSizeProblem(s);
    if (!too_big.empty()) r.Fail(lattice["spacing"], 1, too_big);
  } else {
    s.lattice_spacing = s.robot.radius;  // the paper's 5 px lattice for its 5 px robot radius
  }

  const YAML::Node goal = root["goal"];
  r.ExpectMap(goal, "goal", {"x", "y"}, {"tolerance"}, 1);
  s.goal = {r.Number(goal["x"], "goal.x", 1), r.Number(goal["y"], "goal.y", 1)};
  s.goal_tolerance = goal["tolerance"] ? r.Positive(goal["tolerance"], "goal.tolerance", 1)
                                       : 0.5 * s.lattice_spacing;

  const YAML::Node obstacles = root["obstacles"];
  if (obstacles && !obstacles.IsNull()) {
    if (!obstacles.IsSequence()) r.Fail(obstacles, 1, "obstacles must be a list");
    for (size_t i = 0; i < obstacles.size(); ++i) {
      s.obstacles.push_back(ParseObstacle(r, obstacles[i], i, LineOf(obstacles, 1)));
    }
  }
  const YAML::Node moving = root["moving"];
  if (moving && !moving.IsNull()) {
    if (!moving.IsSequence()) r.Fail(moving, 1, "moving must be a list");
    for (size_t i = 0; i < moving.size(); ++i) {
      s.moving.push_back(ParseMover(r, moving[i], i, s.bounds, LineOf(moving, 1)));
      const double rate = geometry::MoverPath(s.moving.back(), s.bounds).BreakpointRate();
      if (!(rate <= geometry::kMaxMoverBreakpointRate)) {
        r.Fail(moving[i], LineOf(moving, 1),
               "moving obstacle " + std::to_string(i + 1) + " changes its velocity " + Str(rate) +
                   " times a second (reflections or waypoints passed); at most " +
                   Str(geometry::kMaxMoverBreakpointRate) + ": slow it or give it more room");
      }
    }
  }
  // The default lattice (spacing = radius) is bounded too; the key's line is the robot's.
  if (!lattice) {
    const std::string too_big = LatticeSizeProblem(s);
    if (!too_big.empty())
      r.Fail(robot["radius"], 1, too_big + " (the default spacing is robot.radius)");
  }
  // Start and goal are checked against the world they live in, and reported at their key's
  // line (from the parser's marks: the message's words say nothing about where).
  const auto world = s.BuildWorld();
  std::string which;
  const std::string bad = QueryProblem(s, *world, &which);
  if (!bad.empty()) r.Fail(root[which], 1, bad);
  // The start must be valid at t = 0 against the movers too (the goal only against the static
  // world: CONTRACTS.md); reported at the mover's line.
  const int hit = world->MoverHitAt(s.start.position(), 0.0);
  if (hit >= 0) {
    r.Fail(moving[hit], 1,
           "start (" + Str(s.start.x) + ", " + Str(s.start.y) + ") touches moving obstacle " +
               std::to_string(hit + 1) + " at t = 0 (robot radius " + Str(s.robot.radius) + ")");
  }
  return s;
}

std::string MovingObstaclesProblem(const Scene& s) {
  if (s.moving.empty()) return "";
  return "scene '" + s.name + "' has moving obstacles (" + std::to_string(s.moving.size()) +
         "): training needs static scenes (a run on it is driven in closed loop)";
}

std::string LatticeSizeProblem(const geometry::SceneSpec& s) {
  const double spacing = s.lattice_spacing;
  if (!std::isfinite(spacing) || !(spacing > 0.0)) return "the lattice spacing must be > 0";
  // In doubles: the point count of a fine lattice overflows any integer type.
  const double nx = std::ceil((s.bounds.x_max - s.lattice_origin.x) / spacing - 1e-9);
  const double ny = std::ceil((s.bounds.y_max - s.lattice_origin.y) / spacing - 1e-9);
  if (!(nx * ny <= static_cast<double>(kMaxLatticePoints))) {
    std::ostringstream msg;
    msg << "a lattice spacing of " << spacing << " over bounds " << s.bounds.width() << " x "
        << s.bounds.height() << " gives " << nx << " x " << ny
        << " lattice points; the largest lattice the suite builds has " << kMaxLatticePoints
        << " points (1024 x 1024): use a larger spacing";
    return msg.str();
  }
  return "";
}

void ValidateQuery(const Scene& s, const geometry::World& world) {
  std::string which;
  const std::string bad = QueryProblem(s, world, &which);
  if (!bad.empty()) throw ConfigError(s.source, 0, bad);
}

namespace {
// A planbench scene sets its own query, robot and lattice: options meant for a map that has
// none would be ignored without a word (`check P1 --spacing 1e-3` reported spacing 5).
void RefuseMapOptions(const std::string& path, const LoadOptions& options) {
  std::string given;
  auto add = [&](bool set, const char* what) {
    if (set) given += std::string(given.empty() ? "" : ", ") + what;
  };
  add(options.start.has_value(), "start");
  add(options.goal.has_value(), "goal");
  add(options.robot.has_value(), "robot");
  add(options.goal_tolerance.has_value(), "tolerance");
  add(options.lattice_spacing.has_value(), "spacing");
  if (given.empty()) return;
  throw ConfigError(path, 0,
                    given +
                        " given, but a planbench scene sets its own start, goal, robot and "
                        "lattice: --start, --goal, --robot-radius, --wheel-base, "
                        "--max-wheel-speed, --tolerance and --spacing (and an experiment "
                        "entry's start, goal, robot, tolerance and spacing) are for maps (ROS "
                        "map_server YAML, MovingAI .map); edit a copy of the scene instead");
}
}  // namespace

Scene LoadScene(const std::string& given_path, const LoadOptions& options) {
  const std::string path = ResolveScenePath(given_path);
  if (IsBuiltinScene(path)) {
    Scene scene = ParseScene(EmbeddedScenes().at(path), path);
    RefuseMapOptions(path, options);
    return scene;
  }
  auto ends_with = [&](const std::string& suffix) {
    return path.size() >= suffix.size() &&
           path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends_with(".map")) return LoadMovingAiScene(path, options);
  // A mistyped name ("P4", "p1") reads as a missing file: say which names are built in.
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) {
    std::string names;
    for (const auto& n : BuiltinSceneNames()) names += (names.empty() ? "" : ", ") + n;
    throw ConfigError(path, 0, "no such file, and not a built-in scene (built-in: " + names + ")");
  }
  const std::string text = ReadInputFile(path, "scene file");
  // A ROS map_server file is YAML with an `image:` key and no `format:` key.
  bool is_ros = false;
  if (text.find('\0') == std::string::npos) {
    try {
      // Through the shared checks: yaml-cpp alone can loop forever on some malformed text.
      const YAML::Node root = LoadYamlDocument(text, path);
      is_ros = root.IsMap() && root["image"] && !root["format"];
    } catch (const ConfigError&) {
      // fall through: ParseScene reports the syntax error with its line
    }
  }
  if (is_ros) return LoadRosScene(path, options);
  // Parsed first: text that is no scene at all (a damaged map's YAML) gets the parser's message.
  Scene scene = ParseScene(text, path);
  RefuseMapOptions(path, options);
  return scene;
}

std::vector<std::string> BuiltinSceneNames() {
  // The paper's scenes first, then the dynamic ones, each in name order.
  std::vector<std::string> names;
  for (const bool paper : {true, false}) {
    for (const auto& [name, text] : EmbeddedScenes()) {
      if ((name == "P1" || name == "P2" || name == "P3") == paper) names.push_back(name);
    }
  }
  return names;
}

bool IsBuiltinScene(const std::string& name) { return EmbeddedScenes().count(name) != 0; }

std::string ResolveScenePath(const std::string& name_or_path) {
  // PLANBENCH_SHARED_DIR points the built-in names at other files (edited copies of the scenes).
  // Only the paper's scenes come from shared/; the dynamic ones are this checkout's.
  const char* env = std::getenv("PLANBENCH_SHARED_DIR");
  const bool paper = name_or_path == "P1" || name_or_path == "P2" || name_or_path == "P3";
  if (env != nullptr && paper) return std::string(env) + "/scenes/" + name_or_path + ".yaml";
  return name_or_path;
}

}  // namespace planbench::maps
