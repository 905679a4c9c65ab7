#include "bench/record.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "bench/closed_loop.h"
#include "geometry/metrics.h"
#include "geometry/world.h"

namespace planbench::bench {
namespace {
using nlohmann::json;

json Optional(const std::optional<double>& v) { return v && std::isfinite(*v) ? json(*v) : json(); }
json Finite(double v) { return std::isfinite(v) ? json(v) : json(); }

/// [episode, time_s, return, steps, reached_goal, greedy_length (null: does not reach),
/// checks (collision checks since the query began; null: not counted)] each.
json Curve(const std::vector<method::EpisodeSample>& samples) {
  json curve = json::array();
  for (const auto& e : samples) {
    curve.push_back({e.episode, e.time_s, e.return_, e.steps, e.reached_goal,
                     Optional(e.greedy_length), Optional(e.checks)});
  }
  return curve;
}

json Extra(const std::map<std::string, double>& values) {
  json extra;
  for (const auto& [k, v] : values) extra[k] = Finite(v);
  return extra;
}

json Base(const RunSpec& spec) {
  json r;
  r["method"] = spec.method;
  r["label"] = spec.label.empty() ? spec.method : spec.label;
  r["scene"] = spec.scene;
  r["seed"] = spec.seed;
  r["time_limit_s"] = spec.budget.time_limit_s;
  r["time_limit_source"] = spec.time_limit_default ? "method default" : "budget";
  r["max_episodes"] = spec.budget.max_episodes;
  if (spec.budget.iterations > 0) r["iterations"] = spec.budget.iterations;
  r["params"] = spec.params;
  return r;
}
}  // namespace

json MakeRecord(const RunSpec& spec, const method::MethodResult& result,
                const geometry::Problem& problem) {
  json r = Base(spec);
  const auto& path = result.path;
  const bool has_path = !path.empty();
  const geometry::SolutionPathCheck check = geometry::CheckSolutionPath(problem, path);
  const bool solved = result.status == method::Status::kExact && check.valid();
  r["status"] = method::ToString(result.status);
  r["solved"] = solved;
  r["path_valid"] = has_path ? json(check.starts_at_start && check.collision_free) : json();
  r["reaches_goal"] = check.reaches_goal;
  r["planning_time_s"] = result.planning_time_s;
  r["convergence_time_s"] = Optional(result.convergence_time_s);
  r["convergence_episodes"] =
      result.convergence_episodes ? json(*result.convergence_episodes) : json();
  if (!result.stopped_by.empty()) r["stopped_by"] = result.stopped_by;
  r["last_improvement_s"] = Optional(result.last_improvement_s);
  json p = json::array();
  for (const auto& pose : path) p.push_back({pose.x, pose.y, pose.theta});
  r["path"] = p;
  r["path_length"] = has_path ? json(geometry::PathLength(path)) : json();
  r["path_length_lattice"] =
      has_path ? json(geometry::PathLength(path) / problem.lattice_spacing) : json();
  // A method whose path is not its decisions (hrl-ddpg: a driven trajectory, decided by options)
  // says how many steps it decided in extra.path_steps.
  const auto decided = result.extra.find("path_steps");
  r["path_steps"] = !has_path                       ? json()
                    : decided != result.extra.end() ? json(static_cast<long>(decided->second))
                                                    : json(geometry::PathSteps(path));
  r["total_corner_rad"] = has_path ? json(geometry::TotalCorner(path)) : json();
  r["min_clearance"] = has_path ? Finite(geometry::MinClearance(*problem.world, path)) : json();
  r["cumulative_reward"] = Optional(result.cumulative_reward);
  if (result.collision_checks) r["collision_checks"] = *result.collision_checks;
  if (!result.progress.empty()) {
    json prog = json::array();
    // [time_s, best_cost, checks]: checks, the collision checks since the query began, where
    // counted.
    for (const auto& s : result.progress) {
      json sample = {s.time_s, Finite(s.best_cost)};
      if (s.checks) sample.push_back(*s.checks);
      prog.push_back(sample);
    }
    r["progress"] = prog;
  }
  if (!result.learning_curve.empty()) r["learning_curve"] = Curve(result.learning_curve);
  if (!result.extra.empty()) r["extra"] = Extra(result.extra);
  if (!result.note.empty()) r["note"] = result.note;
  return r;
}

void AddClosedLoopFields(const ClosedLoopOutcome& o, const std::optional<double>& optimum,
                         bool solved, json* record) {
  json& r = *record;
  json trajectory = json::array();
  for (const auto& p : o.trajectory) trajectory.push_back({p.pose.x, p.pose.y, p.pose.theta, p.t});
  r["trajectory"] = trajectory;
  r["time_to_goal_s"] = Optional(o.time_to_goal_s);
  r["collision"] = o.collision_obstacle.empty()
                       ? json()
                       : json{{"obstacle", o.collision_obstacle}, {"t", o.collision_t}};
  r["min_separation"] = Finite(o.min_separation);
  r["danger_time_s"] = o.danger_time_s;
  r["decision_time_s"] = {{"mean", o.decision_mean_s}, {"max", o.decision_max_s}};
  r["decisions"] = o.decisions;
  r["decision_overruns"] = o.overruns;
  r["static_optimum_length"] = Optional(optimum);
  const double driven = geometry::PathLength(o.path);
  r["spl"] = !optimum ? json() : solved ? json(*optimum / std::max(*optimum, driven)) : json(0.0);
}

json MakeFailureRecord(const RunSpec& spec, method::Status status, double wall_s,
                       const std::string& note) {
  json r = Base(spec);
  r["status"] = method::ToString(status);
  r["solved"] = false;
  r["path_valid"] = json();
  r["reaches_goal"] = false;
  r["planning_time_s"] = wall_s;
  for (const char* k : {"convergence_time_s", "convergence_episodes", "last_improvement_s",
                        "path_length", "path_length_lattice", "path_steps", "total_corner_rad",
                        "min_clearance", "cumulative_reward"}) {
    r[k] = json();
  }
  r["path"] = json::array();
  r["note"] = note;
  return r;
}

json MakeTrainingRecord(const RunSpec& spec, const method::TrainingResult& result,
                        const std::vector<std::string>& train_scenes,
                        const std::string& policy_file) {
  json r = Base(spec);
  r["kind"] = "training";
  r["status"] = method::ToString(result.status);
  r["solved"] = false;
  r["train_s"] = result.train_s;
  r["episodes"] = result.episodes ? json(*result.episodes) : json();
  r["train_scenes"] = train_scenes;
  r["policy_file"] = policy_file.empty() ? json() : json(policy_file);
  r["learning_curve"] = Curve(result.learning_curve);
  if (!result.extra.empty()) r["extra"] = Extra(result.extra);
  if (!result.note.empty()) r["note"] = result.note;
  return r;
}

json MakeTrainingFailureRecord(const RunSpec& spec, method::Status status, double wall_s,
                               const std::vector<std::string>& train_scenes,
                               const std::string& note) {
  method::TrainingResult result;
  result.status = status;
  result.train_s = wall_s;
  result.note = note;
  return MakeTrainingRecord(spec, result, train_scenes, "");
}

bool IsTrainingRecord(const json& record) {
  const auto it = record.find("kind");
  return it != record.end() && it->is_string() && it->get<std::string>() == "training";
}

}  // namespace planbench::bench
