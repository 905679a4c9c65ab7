#include "bench/scene_options.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <sstream>

#include "method/errors.h"

namespace planbench::bench {
namespace {
std::vector<double> ParseList(const std::string& text, const std::string& what, size_t min,
                              size_t max) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      size_t used = 0;
      const double v = std::stod(item, &used);
      if (used != item.size() || !std::isfinite(v)) throw std::invalid_argument(item);
      out.push_back(v);
    } catch (const std::exception&) {
      throw method::ConfigError("--" + what, 0, "'" + item + "' is not a finite number");
    }
  }
  if (out.size() < min || out.size() > max) {
    throw method::ConfigError("--" + what, 0,
                              "expected " + std::to_string(min) + " to " + std::to_string(max) +
                                  " comma-separated numbers");
  }
  return out;
}
}  // namespace

void SceneArgs::AddTo(CLI::App* app) {
  app->add_option("SCENE", scene,
                  "scene file (planbench-scene/1 YAML), ROS map_server YAML, MovingAI .map, or a "
                  "built-in name (P1, P2, P3; D1, D2, D3, crossing have moving obstacles)")
      ->required();
  app->add_option("--start", start, "start x,y[,theta] for maps without a query");
  app->add_option("--goal", goal, "goal x,y for maps without a query");
  app->add_option("--robot-radius", robot_radius, "robot radius for maps without a robot");
  app->add_option("--wheel-base", wheel_base, "wheel separation for maps without a robot");
  app->add_option("--max-wheel-speed", max_wheel_speed,
                  "wheel speed bound for maps without a robot");
  app->add_option("--tolerance", tolerance, "goal tolerance for maps without a query");
  app->add_option("--spacing", spacing, "lattice spacing for maps");
  app->add_flag("--unknown-free", unknown_free,
                "ROS maps: unknown cells are free (default occupied)");
  app->add_option("--scenario", scenario, "MovingAI: index of the .scen problem (default 0)");
}

maps::Scene SceneArgs::Load() const {
  // 0 is "not given"; anything else must be a size the scene format would accept.
  for (const auto& [flag, value] : {std::pair<const char*, double>{"robot-radius", robot_radius},
                                    {"wheel-base", wheel_base},
                                    {"max-wheel-speed", max_wheel_speed},
                                    {"tolerance", tolerance},
                                    {"spacing", spacing}}) {
    if (value != 0.0 && !(value > 0.0 && value <= maps::kMaxSceneCoordinate)) {
      std::ostringstream v;
      v << value;
      throw method::ConfigError(std::string("--") + flag, 0,
                                "must be > 0 and at most 1e6, not " + v.str());
    }
  }
  maps::LoadOptions o;
  if (robot_radius > 0.0 || wheel_base > 0.0 || max_wheel_speed > 0.0) {
    geometry::Robot r;
    if (robot_radius > 0.0) r.radius = robot_radius;
    r.wheel_base = wheel_base > 0.0 ? wheel_base : 2.0 * r.radius;
    if (max_wheel_speed > 0.0) r.max_wheel_speed = max_wheel_speed;
    o.robot = r;
  }
  if (!start.empty()) {
    const auto v = ParseList(start, "start", 2, 3);
    o.start = geometry::Pose2{v[0], v[1], v.size() > 2 ? v[2] : 0.0};
  }
  if (!goal.empty()) {
    const auto v = ParseList(goal, "goal", 2, 2);
    o.goal = geometry::Vec2{v[0], v[1]};
  }
  if (tolerance > 0.0) o.goal_tolerance = tolerance;
  if (spacing > 0.0) o.lattice_spacing = spacing;
  o.unknown_is_free = unknown_free;
  o.scenario_index = scenario;
  return maps::LoadScene(scene, o);
}

}  // namespace planbench::bench
