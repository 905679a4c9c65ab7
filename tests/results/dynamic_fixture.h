#pragma once
// A synthetic closed-loop experiment for the report's "Moving obstacles" section: two scenes
// with movers at two speeds and three configurations of three families, with records in the
// contract's closed-loop format (CONTRACTS.md). Test data only: no method produced it.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fixture.h"

namespace planbench::results::testing {

/// A scene with a disc moving at `speed` (bouncing) and a box following two waypoints.
inline geometry::SceneSpec DynamicScene(const std::string& name, double speed) {
  geometry::SceneSpec s = PaperScene("P1");
  s.name = name;
  s.source = "test " + name;
  s.robot.max_wheel_speed = 10.0;
  geometry::MovingObstacle disc;
  disc.shape = geometry::Circle{100, 120, 5};
  disc.velocity = {speed, 0.0};
  geometry::MovingObstacle box;
  box.shape = geometry::Box{20, 60, 30, 70};
  box.has_waypoints = true;
  box.waypoints = {{25, 65}, {25, 85}};
  box.speed = 0.5 * speed;
  box.mode = geometry::MoverMode::kYoyo;
  s.moving = {disc, box};
  return s;
}

/// One closed-loop record: `outcome` is "goal", "moving", "static" or "timeout".
inline nlohmann::json DynamicRecord(const std::string& label, const std::string& method,
                                    const std::string& scene, int seed,
                                    const std::string& outcome) {
  const bool goal = outcome == "goal";
  nlohmann::json r;
  r["method"] = method;
  r["label"] = label;
  r["scene"] = scene;
  r["seed"] = seed;
  r["status"] = goal ? "exact" : outcome == "timeout" ? "timeout" : "collision";
  r["solved"] = goal;
  r["reaches_goal"] = goal;
  nlohmann::json trajectory = nlohmann::json::array(), path = nlohmann::json::array();
  for (int k = 0; k <= 40; ++k) {
    const double t = 0.1 * k, y = 5 + 4.5 * k;
    trajectory.push_back({5.0, y, 1.5707963267948966, t});
    path.push_back({5.0, y, 1.5707963267948966});
  }
  r["trajectory"] = trajectory;
  r["path"] = goal ? path : nlohmann::json::array();
  r["time_to_goal_s"] = goal ? nlohmann::json(4.0) : nlohmann::json();
  r["collision"] = outcome == "moving"   ? nlohmann::json{{"obstacle", "moving 1"}, {"t", 2.5}}
                   : outcome == "static" ? nlohmann::json{{"obstacle", "static 3"}, {"t", 1.5}}
                                         : nlohmann::json();
  r["min_separation"] = outcome == "moving" ? 0.0 : 2.0 + seed;
  r["danger_time_s"] = 0.5;
  r["decision_time_s"] = {{"mean", 0.002}, {"max", 0.01 * seed}};
  r["decisions"] = 40;
  r["decision_overruns"] = seed == 1 ? 1 : 0;
  r["spl"] = goal ? 0.9 : 0.0;
  r["params"] = nlohmann::json::object();
  return r;
}

/// D9 (movers at 0.5 times the robot's top speed) and D8 (at 1.0): astar (grid) reaches the
/// goal in 3 of 4 seeds on each and hits a mover once; dwa (reactive) reaches it in 4 of 4;
/// ddpg (learner) hits a static obstacle twice and times out twice.
inline Fixture MakeDynamicFixture() {
  Fixture f;
  f.info.name = "dynamic-test";
  f.info.file = "dynamic-test.yaml";
  f.info.scenes = {DynamicScene("D9", 5.0), DynamicScene("D8", 10.0)};
  f.info.configs = {Config("astar", "astar", "grid"), Config("dwa", "dwa", "reactive"),
                    Config("ddpg", "ddpg", "learner")};
  for (const char* scene : {"D9", "D8"}) {
    for (int seed = 1; seed <= 4; ++seed) {
      f.records.push_back(
          DynamicRecord("astar", "astar", scene, seed, seed == 4 ? "moving" : "goal"));
      f.records.push_back(DynamicRecord("dwa", "dwa", scene, seed, "goal"));
      f.records.push_back(
          DynamicRecord("ddpg", "ddpg", scene, seed, seed <= 2 ? "static" : "timeout"));
      for (const char* label : {"astar", "dwa", "ddpg"})
        f.info.runs.push_back({label, scene, static_cast<uint64_t>(seed)});
    }
  }
  for (const auto& r : f.records) f.runs.push_back(RunFromJson(r));
  return f;
}

}  // namespace planbench::results::testing
