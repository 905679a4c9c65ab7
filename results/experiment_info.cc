#include "results/experiment_info.h"

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <type_traits>

namespace planbench::results {
namespace {
using nlohmann::json;

json ObstacleToJson(const geometry::Obstacle& o) {
  return std::visit(
      [](const auto& shape) -> json {
        using T = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<T, geometry::Box>) {
          return {{"box", {shape.x_min, shape.y_min, shape.x_max, shape.y_max}}};
        } else if constexpr (std::is_same_v<T, geometry::Circle>) {
          return {{"circle", {shape.cx, shape.cy, shape.r}}};
        } else {
          json points = json::array();
          for (const auto& v : shape.vertices) points.push_back({v.x, v.y});
          return {{"polygon", points}};
        }
      },
      o);
}

geometry::Obstacle ObstacleFromJson(const json& j) {
  if (j.contains("box")) {
    const auto& v = j.at("box");
    return geometry::Box{v.at(0), v.at(1), v.at(2), v.at(3)};
  }
  if (j.contains("circle")) {
    const auto& v = j.at("circle");
    return geometry::Circle{v.at(0), v.at(1), v.at(2)};
  }
  geometry::Polygon p;
  for (const auto& v : j.at("polygon")) p.vertices.push_back({v.at(0), v.at(1)});
  return p;
}

// A moving obstacle as the scene file gives it (CONTRACTS.md, "Moving obstacles").
json MoverToJson(const geometry::MovingObstacle& m) {
  json j = ObstacleToJson(m.shape);
  if (m.has_waypoints) {
    json points = json::array();
    for (const auto& w : m.waypoints) points.push_back({w.x, w.y});
    j["waypoints"] = points;
    j["speed"] = m.speed;
    j["mode"] = geometry::MoverModeName(m.mode);
  } else {
    j["velocity"] = {m.velocity.x, m.velocity.y};
    j["bounce"] = m.bounce;
  }
  return j;
}

geometry::MovingObstacle MoverFromJson(const json& j) {
  geometry::MovingObstacle m;
  m.shape = ObstacleFromJson(j);
  if (j.contains("waypoints")) {
    m.has_waypoints = true;
    for (const auto& w : j.at("waypoints")) m.waypoints.push_back({w.at(0), w.at(1)});
    m.speed = j.at("speed");
    const std::string mode = j.at("mode");
    for (const auto k :
         {geometry::MoverMode::kLoop, geometry::MoverMode::kYoyo, geometry::MoverMode::kOnce}) {
      if (mode == geometry::MoverModeName(k)) m.mode = k;
    }
  } else {
    m.velocity = {j.at("velocity").at(0), j.at("velocity").at(1)};
    m.bounce = j.at("bounce");
  }
  return m;
}

json BudgetToJson(const method::Budget& b) {
  json j = {{"time_limit_s", b.time_limit_s},
            {"max_episodes", b.max_episodes},
            {"memory_limit_mb", b.memory_limit_mb}};
  if (b.iterations > 0) j["iterations"] = b.iterations;  // absent: none (older files too)
  return j;
}

method::Budget BudgetFromJson(const json& j) {
  method::Budget b;
  b.time_limit_s = j.at("time_limit_s");
  b.max_episodes = j.at("max_episodes");
  b.memory_limit_mb = j.at("memory_limit_mb");
  b.iterations = j.value("iterations", 0L);
  return b;
}

}  // namespace

const ConfigInfo* ExperimentInfo::Config(const std::string& label) const {
  for (const auto& c : configs) {
    if (c.label == label) return &c;
  }
  return nullptr;
}

const geometry::SceneSpec* ExperimentInfo::Scene(const std::string& name) const {
  for (const auto& s : scenes) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

json ToJson(const ExperimentInfo& info) {
  json j;
  j["format"] = "planbench-experiment-info/1";
  j["name"] = info.name;
  j["file"] = info.file;
  j["scenes"] = json::array();
  for (const auto& s : info.scenes) {
    json obstacles = json::array();
    for (const auto& o : s.obstacles) obstacles.push_back(ObstacleToJson(o));
    j["scenes"].push_back({
        {"name", s.name},
        {"source", s.source},
        {"bounds", {s.bounds.x_min, s.bounds.y_min, s.bounds.x_max, s.bounds.y_max}},
        {"robot",
         {{"radius", s.robot.radius},
          {"wheel_base", s.robot.wheel_base},
          {"max_wheel_speed", s.robot.max_wheel_speed}}},
        {"start", {s.start.x, s.start.y, s.start.theta}},
        {"goal", {s.goal.x, s.goal.y}},
        {"goal_tolerance", s.goal_tolerance},
        {"lattice_spacing", s.lattice_spacing},
        {"lattice_origin", {s.lattice_origin.x, s.lattice_origin.y}},
        {"obstacles", obstacles},
    });
    // Only scenes with movers have the key, so that earlier files (and merge hashes) stay.
    if (!s.moving.empty()) {
      json& moving = j["scenes"].back()["moving"] = json::array();
      for (const auto& m : s.moving) moving.push_back(MoverToJson(m));
    }
  }
  j["configs"] = json::array();
  for (const auto& c : info.configs) {
    j["configs"].push_back({{"label", c.label},
                            {"method", c.method},
                            {"family", c.family},
                            {"anytime", c.anytime},
                            {"kinematic", c.kinematic},
                            {"settings", c.settings},
                            {"params", c.params},
                            {"smooth", c.smooth},
                            {"budget", BudgetToJson(c.budget)}});
    if (c.transfers) j["configs"].back()["transfers"] = true;
    if (!c.policy_parameter.empty()) j["configs"].back()["policy_parameter"] = c.policy_parameter;
    if (!c.train_set.empty()) j["configs"].back()["train_set"] = c.train_set;
  }
  // Only experiments with train_scenes have these keys, so earlier experiment.json files (and
  // their merge hashes) stay as they were.
  if (!info.train_sets.empty()) {
    j["train_sets"] = json::array();
    for (const auto& t : info.train_sets)
      j["train_sets"].push_back({{"name", t.name}, {"scenes", t.scenes}, {"sources", t.sources}});
    j["trainings"] = json::array();
    for (const auto& r : info.trainings) j["trainings"].push_back({r.label, r.scene, r.seed});
  }
  j["missing"] = json::array();
  for (const auto& m : info.missing) {
    j["missing"].push_back({{"label", m.label}, {"method", m.method}, {"where", m.where}});
  }
  j["runs"] = json::array();
  for (const auto& r : info.runs) j["runs"].push_back({r.label, r.scene, r.seed});
  return j;
}

ExperimentInfo ExperimentInfoFromJson(const json& j) {
  try {
    if (j.value("format", "") != "planbench-experiment-info/1") {
      throw std::runtime_error("format is not planbench-experiment-info/1");
    }
    ExperimentInfo info;
    info.name = j.at("name");
    info.file = j.at("file");
    for (const auto& s : j.at("scenes")) {
      geometry::SceneSpec scene;
      scene.name = s.at("name");
      scene.source = s.at("source");
      const auto& b = s.at("bounds");
      scene.bounds = {b.at(0), b.at(1), b.at(2), b.at(3)};
      const auto& robot = s.at("robot");
      scene.robot = {robot.at("radius"), robot.at("wheel_base"), robot.at("max_wheel_speed")};
      scene.start = {s.at("start").at(0), s.at("start").at(1), s.at("start").at(2)};
      scene.goal = {s.at("goal").at(0), s.at("goal").at(1)};
      scene.goal_tolerance = s.at("goal_tolerance");
      scene.lattice_spacing = s.at("lattice_spacing");
      scene.lattice_origin = {s.at("lattice_origin").at(0), s.at("lattice_origin").at(1)};
      for (const auto& o : s.at("obstacles")) scene.obstacles.push_back(ObstacleFromJson(o));
      if (s.contains("moving")) {
        for (const auto& m : s.at("moving")) scene.moving.push_back(MoverFromJson(m));
      }
      info.scenes.push_back(std::move(scene));
    }
    for (const auto& c : j.at("configs")) {
      ConfigInfo config;
      config.label = c.at("label");
      config.method = c.at("method");
      config.family = c.at("family");
      config.anytime = c.at("anytime");
      config.kinematic = c.at("kinematic");
      config.settings = c.at("settings").get<std::map<std::string, std::string>>();
      config.params = c.at("params").get<std::map<std::string, std::string>>();
      config.smooth = c.at("smooth");
      config.budget = BudgetFromJson(c.at("budget"));
      config.transfers = c.value("transfers", false);
      config.policy_parameter = c.value("policy_parameter", "");
      config.train_set = c.value("train_set", "");
      info.configs.push_back(std::move(config));
    }
    for (const auto& m : j.at("missing")) {
      info.missing.push_back({m.at("label"), m.at("method"), m.at("where")});
    }
    for (const auto& r : j.at("runs")) info.runs.push_back({r.at(0), r.at(1), r.at(2)});
    if (j.contains("train_sets")) {
      for (const auto& t : j.at("train_sets")) {
        info.train_sets.push_back({t.at("name"), t.at("scenes").get<std::vector<std::string>>(),
                                   t.at("sources").get<std::vector<std::string>>()});
      }
      for (const auto& r : j.at("trainings")) info.trainings.push_back({r.at(0), r.at(1), r.at(2)});
    }
    return info;
  } catch (const json::exception& e) {
    throw std::runtime_error(std::string("malformed experiment information: ") + e.what());
  }
}

}  // namespace planbench::results
