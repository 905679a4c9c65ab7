#include "results/run.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace planbench::results {
namespace {
using nlohmann::json;

std::optional<double> Number(const json& record, const char* key) {
  const auto it = record.find(key);
  if (it == record.end() || it->is_null()) return std::nullopt;
  if (!it->is_number()) throw std::runtime_error(std::string("'") + key + "' is not a number");
  const double v = it->get<double>();
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

std::string Text(const json& record, const char* key) {
  const auto it = record.find(key);
  if (it == record.end() || !it->is_string()) {
    throw std::runtime_error(std::string("'") + key + "' is missing or not a string");
  }
  return it->get<std::string>();
}

// The closed-loop fields of a record that has a trajectory (CONTRACTS.md).
ClosedLoop ClosedLoopFromJson(const json& r) {
  ClosedLoop c;
  for (const auto& p : r["trajectory"]) {
    if (!p.is_array() || p.size() != 4)
      throw std::runtime_error("a trajectory sample must be [x, y, theta, t]");
    c.trajectory.push_back(
        {p[0].get<double>(), p[1].get<double>(), p[2].get<double>(), p[3].get<double>()});
  }
  c.time_to_goal_s = Number(r, "time_to_goal_s");
  if (r.contains("collision") && r["collision"].is_object()) {
    const json& hit = r["collision"];
    if (!hit.contains("obstacle") || !hit["obstacle"].is_string())
      throw std::runtime_error("'collision' needs an obstacle name");
    c.collision_obstacle = hit["obstacle"].get<std::string>();
    c.collision_t = Number(hit, "t");
  }
  c.min_separation = Number(r, "min_separation");
  c.danger_time_s = Number(r, "danger_time_s").value_or(0.0);
  if (r.contains("decision_time_s") && r["decision_time_s"].is_object()) {
    c.decision_mean_s = Number(r["decision_time_s"], "mean");
    c.decision_max_s = Number(r["decision_time_s"], "max");
  }
  c.decisions = Number(r, "decisions");
  c.decision_overruns = Number(r, "decision_overruns");
  c.spl = Number(r, "spl");
  return c;
}

}  // namespace

const std::vector<MetricInfo>& Metrics() {
  static const std::vector<MetricInfo> metrics = {
      {"planning_time_s", "planning time", "s", false},
      {"path_length", "path length", "world units", false},
      {"path_length_lattice", "path length", "lattice units", false},
      {"path_steps", "path steps", "", false},
      {"total_corner_rad", "total corner", "rad", false},
      {"min_clearance", "min clearance", "world units", true},
      {"convergence_time_s", "convergence time", "s", false},
      {"convergence_episodes", "convergence episodes", "", false},
      {"last_improvement_s", "last improvement", "s", false},
      {"cumulative_reward", "cumulative reward", "", true},
      {"memory_mb", "peak memory", "MB", false},
  };
  return metrics;
}

const MetricInfo& Metric(const std::string& key) {
  for (const auto& m : Metrics()) {
    if (key == m.key) return m;
  }
  throw std::out_of_range("unknown metric '" + key + "'");
}

std::optional<double> Run::Value(const std::string& key) const {
  const auto it = metrics.find(key);
  return it == metrics.end() ? std::nullopt : it->second;
}

Run RunFromJson(const json& r) {
  if (!r.is_object()) throw std::runtime_error("a record must be a JSON object");
  Run run;
  run.method = Text(r, "method");
  run.label =
      r.contains("label") && r["label"].is_string() ? r["label"].get<std::string>() : run.method;
  run.scene = Text(r, "scene");
  run.status = Text(r, "status");
  if (r.contains("kind") && r["kind"].is_string()) run.kind = r["kind"].get<std::string>();
  run.train_s = Number(r, "train_s");
  run.collision_checks = Number(r, "collision_checks");
  run.episodes = Number(r, "episodes");
  run.max_episodes = Number(r, "max_episodes");
  if (r.contains("iterations") && r["iterations"].is_number_integer())
    run.iterations = r["iterations"].get<long>();
  if (r.contains("stopped_by") && r["stopped_by"].is_string())
    run.stopped_by = r["stopped_by"].get<std::string>();
  if (!r.contains("seed") || !r["seed"].is_number_integer() || r["seed"].get<long long>() < 0) {
    throw std::runtime_error("'seed' is missing or not a non-negative integer");
  }
  run.seed = r["seed"].get<uint64_t>();
  if (!r.contains("solved") || !r["solved"].is_boolean()) {
    throw std::runtime_error("'solved' is missing or not a boolean");
  }
  run.solved = r["solved"].get<bool>();
  if (r.contains("path_valid") && r["path_valid"].is_boolean()) {
    run.path_valid = r["path_valid"].get<bool>();
  }
  run.reaches_goal = r.value("reaches_goal", false);
  if (r.contains("note") && r["note"].is_string()) run.note = r["note"].get<std::string>();
  if (r.contains("path")) {
    for (const auto& p : r["path"]) {
      if (!p.is_array() || p.size() != 3)
        throw std::runtime_error("a path pose must be [x, y, theta]");
      run.path.push_back({p[0].get<double>(), p[1].get<double>(), p[2].get<double>()});
    }
  }
  for (const auto& m : Metrics()) run.metrics[m.key] = Number(r, m.key);
  if (r.contains("params") && r["params"].is_object()) {
    for (const auto& [k, v] : r["params"].items()) {
      run.params[k] = v.is_string() ? v.get<std::string>() : v.dump();
    }
  }
  if (r.contains("extra") && r["extra"].is_object()) {
    for (const auto& [k, v] : r["extra"].items()) {
      if (v.is_number() && std::isfinite(v.get<double>())) run.extra[k] = v.get<double>();
    }
  }
  if (r.contains("progress")) {
    // [time_s, best_cost] or, where collision checks were counted, [time_s, best_cost, checks].
    for (const auto& s : r["progress"]) {
      if (!s.is_array() || (s.size() != 2 && s.size() != 3) || !s[0].is_number()) continue;
      method::ProgressSample p;
      p.time_s = s[0].get<double>();
      p.best_cost =
          s[1].is_number() ? s[1].get<double>() : std::numeric_limits<double>::quiet_NaN();
      if (s.size() == 3 && s[2].is_number()) p.checks = s[2].get<double>();
      run.progress.push_back(p);
    }
  }
  if (r.contains("learning_curve")) {
    // [episode, time_s, return, steps, reached_goal, greedy_length, checks]; records written
    // before the collision checks were counted have 6 values, before the greedy length 5.
    for (const auto& e : r["learning_curve"]) {
      if (!e.is_array() || e.size() < 5 || e.size() > 7)
        throw std::runtime_error("a learning-curve entry needs 5 to 7 values");
      method::EpisodeSample s;
      s.episode = e[0].get<long>();
      s.time_s = e[1].get<double>();
      s.return_ = e[2].is_number() ? e[2].get<double>() : std::numeric_limits<double>::quiet_NaN();
      s.steps = e[3].get<int>();
      s.reached_goal = e[4].get<bool>();
      if (e.size() >= 6 && e[5].is_number()) s.greedy_length = e[5].get<double>();
      if (e.size() == 7 && e[6].is_number()) s.checks = e[6].get<double>();
      run.learning_curve.push_back(s);
    }
  }
  if (r.contains("trajectory") && r["trajectory"].is_array())
    run.closed_loop = ClosedLoopFromJson(r);
  return run;
}

}  // namespace planbench::results
