#include <yaml-cpp/yaml.h>

#include <sstream>

#include "bench/experiment_reader.h"
#include "maps/generator.h"
#include "maps/input.h"

namespace planbench::bench::experiment_internal {
namespace {

geometry::Vec2 ReadPoint(const Reader& r, const YAML::Node& node, const std::string& what) {
  if (!node.IsSequence() || node.size() != 2) r.Fail(node, what + " must be [x, y]");
  return {r.Number(node[0], what + " x"), r.Number(node[1], what + " y")};
}

/// A range `[low, high]`, or one number for both (`mover_speed: 5`), of positive numbers.
void ReadRange(const Reader& r, const YAML::Node& node, const std::string& what, double* low,
               double* high) {
  if (node.IsSequence()) {
    if (node.size() != 2) r.Fail(node, what + " must be a number or [low, high]");
    *low = r.Positive(node[0], what + " low");
    *high = r.Positive(node[1], what + " high");
    if (*low > *high) r.Fail(node, what + ": low must not exceed high");
  } else {
    *low = *high = r.Positive(node, what);
  }
}

/// The generator's movers (maps::RandomSceneOptions): num_movers discs, their speed and radius
/// ranges and DynaBARN's pattern (line: to and fro between two points of the bounds' edge;
/// bounce: a constant velocity reflecting off the bounds).
void ReadGeneratedMovers(const Reader& r, const YAML::Node& g, maps::RandomSceneOptions* o) {
  if (g["num_movers"])
    o->num_movers = static_cast<int>(
        r.Integer(g["num_movers"], "generate.num_movers", 0, maps::kMaxGeneratedMovers));
  if (g["mover_speed"])
    ReadRange(r, g["mover_speed"], "generate.mover_speed", &o->mover_speed_min,
              &o->mover_speed_max);
  if (g["mover_radius"])
    ReadRange(r, g["mover_radius"], "generate.mover_radius", &o->mover_radius_min,
              &o->mover_radius_max);
  if (g["mover_pattern"]) {
    const std::string p = r.Text(g["mover_pattern"], "generate.mover_pattern");
    if (p == "line") {
      o->mover_pattern = maps::MoverPattern::kLine;
    } else if (p == "bounce") {
      o->mover_pattern = maps::MoverPattern::kBounce;
    } else {
      r.Fail(g["mover_pattern"], "generate.mover_pattern must be line or bounce, not '" + p + "'");
    }
  }
}

SceneEntry ReadGenerated(const Reader& r, const YAML::Node& node) {
  r.ExpectMap(node, "a generated scene", {"generate"}, {"name"});
  const YAML::Node g = node["generate"];
  r.ExpectMap(g, "generate", {"seed"},
              {"width", "height", "num_boxes", "num_circles", "min_size", "max_size", "start",
               "goal", "goal_tolerance", "lattice_spacing", "max_attempts", "robot", "num_movers",
               "mover_speed", "mover_radius", "mover_pattern"});
  maps::RandomSceneOptions o;
  const auto seed = static_cast<uint64_t>(r.Integer(g["seed"], "generate.seed", 0));
  if (g["width"]) o.width = r.Positive(g["width"], "generate.width");
  if (g["height"]) o.height = r.Positive(g["height"], "generate.height");
  if (g["num_boxes"])
    o.num_boxes = static_cast<int>(
        r.Integer(g["num_boxes"], "generate.num_boxes", 0, maps::kMaxGeneratedObstacles));
  if (g["num_circles"])
    o.num_circles = static_cast<int>(
        r.Integer(g["num_circles"], "generate.num_circles", 0, maps::kMaxGeneratedObstacles));
  if (g["min_size"]) o.min_size = r.Positive(g["min_size"], "generate.min_size");
  if (g["max_size"]) o.max_size = r.Positive(g["max_size"], "generate.max_size");
  if (g["start"]) o.start = ReadPoint(r, g["start"], "generate.start");
  if (g["goal"]) o.goal = ReadPoint(r, g["goal"], "generate.goal");
  if (g["goal_tolerance"])
    o.goal_tolerance = r.Positive(g["goal_tolerance"], "generate.goal_tolerance");
  if (g["lattice_spacing"])
    o.lattice_spacing = r.Positive(g["lattice_spacing"], "generate.lattice_spacing");
  if (g["max_attempts"])
    o.max_attempts = static_cast<int>(
        r.Integer(g["max_attempts"], "generate.max_attempts", 1, maps::kMaxGeneratedAttempts));
  if (g["robot"]) {
    const YAML::Node robot = g["robot"];
    r.ExpectMap(robot, "generate.robot", {}, {"radius", "wheel_base", "max_wheel_speed"});
    if (robot["radius"]) o.robot.radius = r.Positive(robot["radius"], "generate.robot.radius");
    if (robot["wheel_base"])
      o.robot.wheel_base = r.Positive(robot["wheel_base"], "generate.robot.wheel_base");
    if (robot["max_wheel_speed"]) {
      o.robot.max_wheel_speed =
          r.Positive(robot["max_wheel_speed"], "generate.robot.max_wheel_speed");
    }
  }
  ReadGeneratedMovers(r, g, &o);
  const std::string bad = o.Validate();
  if (!bad.empty()) r.Fail(g, "generate: " + bad);
  SceneEntry e;
  try {
    e.scene = maps::GenerateRandomScene(seed, o);
  } catch (const ConfigError& err) {
    r.Fail(g, std::string("generate: ") + err.what());
  }
  if (node["name"]) {
    e.scene.name = r.Text(node["name"], "name");
    e.scene.source = e.scene.name;
  }
  std::ostringstream id;
  id << "generate seed=" << seed << " width=" << o.width << " height=" << o.height
     << " num_boxes=" << o.num_boxes << " num_circles=" << o.num_circles
     << " min_size=" << o.min_size << " max_size=" << o.max_size << " start=" << o.start.x << ","
     << o.start.y << " goal=" << o.goal.x << "," << o.goal.y
     << " goal_tolerance=" << o.goal_tolerance << " lattice_spacing=" << o.lattice_spacing
     << " max_attempts=" << o.max_attempts << " robot=" << o.robot.radius << ","
     << o.robot.wheel_base << "," << o.robot.max_wheel_speed;
  // Only a scene with movers names them, so that every earlier identity (resume, merge) stays.
  if (o.num_movers > 0) {
    id << " num_movers=" << o.num_movers << " mover_speed=" << o.mover_speed_min << ","
       << o.mover_speed_max << " mover_radius=" << o.mover_radius_min << "," << o.mover_radius_max
       << " mover_pattern=" << (o.mover_pattern == maps::MoverPattern::kBounce ? "bounce" : "line");
  }
  e.identity = id.str();
  e.source = e.identity;
  e.where = r.Where(node);
  return e;
}

/// A map file without a query of its own (a ROS map_server YAML), given one by the entry:
/// {file: map.yaml, start: [x, y] or [x, y, theta], goal: [x, y], robot: {radius, wheel_base,
/// max_wheel_speed}, tolerance, spacing, name}, as `plan` takes --start, --goal and --robot-*.
SceneEntry ReadMapWithQuery(const Reader& r, const YAML::Node& node) {
  r.ExpectMap(node, "a map scene", {"file", "start", "goal"},
              {"robot", "tolerance", "spacing", "name"});
  const std::string given = r.Text(node["file"], "file");
  const std::string path = Relative(r.file(), given);
  maps::LoadOptions o;
  const YAML::Node start = node["start"];
  if (!start.IsSequence() || (start.size() != 2 && start.size() != 3))
    r.Fail(start, "start must be [x, y] or [x, y, theta]");
  o.start = geometry::Pose2{r.Number(start[0], "start x"), r.Number(start[1], "start y"),
                            start.size() == 3 ? r.Number(start[2], "start theta") : 0.0};
  o.goal = ReadPoint(r, node["goal"], "goal");
  if (const YAML::Node robot = node["robot"]) {
    r.ExpectMap(robot, "robot", {}, {"radius", "wheel_base", "max_wheel_speed"});
    geometry::Robot b;
    if (robot["radius"]) b.radius = r.Positive(robot["radius"], "robot.radius");
    b.wheel_base =
        robot["wheel_base"] ? r.Positive(robot["wheel_base"], "robot.wheel_base") : 2.0 * b.radius;
    if (robot["max_wheel_speed"])
      b.max_wheel_speed = r.Positive(robot["max_wheel_speed"], "robot.max_wheel_speed");
    o.robot = b;
  }
  if (node["tolerance"]) o.goal_tolerance = r.Positive(node["tolerance"], "tolerance");
  if (node["spacing"]) o.lattice_spacing = r.Positive(node["spacing"], "spacing");
  SceneEntry e;
  try {
    e.scene = maps::LoadScene(path, o);
  } catch (const ConfigError& err) {
    r.Fail(node, "scene '" + given + "': " + err.what());
  }
  if (node["name"]) e.scene.name = r.Text(node["name"], "name");
  std::ostringstream id;
  id << Canonical(path) << " start=" << o.start->x << "," << o.start->y << "," << o.start->theta
     << " goal=" << o.goal->x << "," << o.goal->y;
  if (o.robot)
    id << " robot=" << o.robot->radius << "," << o.robot->wheel_base << ","
       << o.robot->max_wheel_speed;
  if (o.goal_tolerance) id << " tolerance=" << *o.goal_tolerance;
  if (o.lattice_spacing) id << " spacing=" << *o.lattice_spacing;
  e.identity = id.str();
  e.source = given;
  e.where = r.Where(node);
  return e;
}

}  // namespace

SceneEntry ReadScene(const Reader& r, const YAML::Node& node) {
  if (node.IsMap() && node["file"]) return ReadMapWithQuery(r, node);
  if (node.IsMap()) return ReadGenerated(r, node);
  const std::string given = r.Text(node, "a scene");
  const auto& builtin = maps::BuiltinSceneNames();
  const bool is_builtin = std::find(builtin.begin(), builtin.end(), given) != builtin.end();
  const std::string path = is_builtin ? maps::ResolveScenePath(given) : Relative(r.file(), given);
  SceneEntry e;
  try {
    e.scene = maps::LoadScene(path);
  } catch (const ConfigError& err) {
    r.Fail(node, "scene '" + given + "': " + err.what());
  }
  if (!e.scene.has_query) r.Fail(node, "scene '" + given + "' has no start and goal");
  e.source = is_builtin ? "built-in " + given : given;
  e.identity = is_builtin && path == given ? e.source : Canonical(path);
  e.where = r.Where(node);
  return e;
}

}  // namespace planbench::bench::experiment_internal
