// `planbench verify DIR`: the invariants that CI checks on the output of `planbench run`.
#include <CLI/CLI.hpp>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <queue>
#include <set>
#include <sstream>
#include <tuple>

#include "bench/closed_loop.h"
#include "bench/commands.h"
#include "bench/experiment.h"
#include "bench/record_file.h"
#include "geometry/metrics.h"
#include "geometry/world.h"
#include "maps/lattice.h"
#include "method/errors.h"
#include "results/ompl_log.h"
#include "results/paper.h"

namespace planbench::bench {
namespace {

using nlohmann::json;

/// Shortest lattice path from the start point to a goal point over the lattice's swept-checked
/// unit moves (8 directions, or the 4 axis directions), world units; NaN when the start is not
/// a lattice point or no goal point is reachable. This is what an exact lattice A* must find.
double LatticeOptimum(const geometry::Problem& problem, int directions) {
  const maps::Lattice lattice(problem, maps::LatticeOptions{1});
  const int start = lattice.start_cell();
  if (start < 0 || geometry::Distance(lattice.Point(start), problem.start.position()) > 1e-9) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  std::vector<double> dist(lattice.num_cells(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[start] = 0.0;
  open.push({0.0, start});
  while (!open.empty()) {
    const auto [d, cell] = open.top();
    open.pop();
    if (d > dist[cell]) continue;
    if (lattice.IsGoal(cell)) return d;
    for (int dir = 0; dir < maps::Lattice::kDirections; dir += (directions == 4 ? 2 : 1)) {
      const int next = lattice.Move(cell, dir);
      if (next < 0) continue;
      const double step = geometry::Distance(lattice.Point(cell), lattice.Point(next));
      if (d + step < dist[next]) {
        dist[next] = d + step;
        open.push({dist[next], next});
      }
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

/// The lattice A*'s neighbourhood from its run parameters (planners' astar: `neighbours`).
int Directions(const json& params) {
  for (const char* key : {"neighbours", "neighbors", "connectivity"}) {
    if (params.contains(key) && params[key].is_string() && params[key].get<std::string>() == "4")
      return 4;
  }
  return 8;
}

bool Contains(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

struct Verifier {
  std::string dir;
  std::vector<std::string> problems;

  void Fail(const std::string& where, const std::string& what) {
    problems.push_back(where + ": " + what);
  }

  void Run(const std::vector<std::string>& required) {
    const results::ExperimentInfo info = ReadExperimentInfo(dir);
    CheckRecords(info);
    CheckReport(info, required);
    for (const char* csv :
         {"summary.csv", "statuses.csv", "table1.csv", "table2.csv", "table1_hrl.csv",
          "table2_hrl.csv", "learners.csv", "families.csv", "claims.csv"}) {
      if (!std::ifstream(dir + "/" + csv)) Fail(dir + "/" + csv, "missing");
    }
    for (const auto& s : info.scenes) {
      const std::string log = dir + "/ompl/" + results::SafeFileName(s.name) + ".log";
      if (!std::ifstream(log)) Fail(log, "missing");
    }
  }

 private:
  std::map<std::string, double> optimum_cache_;  ///< by scene/directions

  // Every planned run recorded once, and each record's path against its scene.
  void CheckRecords(const results::ExperimentInfo& info) {
    std::map<std::string, geometry::Problem> scene_problems;
    for (const auto& s : info.scenes) {
      const maps::Scene scene{s};
      scene_problems[s.name] = scene.MakeProblem(scene.BuildWorld());
    }
    const std::string records_path = dir + "/records.jsonl";
    std::ifstream probe(records_path);
    if (!probe) throw method::ConfigError(records_path, 0, "cannot open file");
    std::string warning;
    const auto records = ReadRecordFile(records_path, false, &warning);
    if (!warning.empty()) Fail(records_path, warning);

    std::set<std::tuple<std::string, std::string, uint64_t>> planned, seen;
    for (const auto& r : info.runs) planned.insert({r.label, r.scene, r.seed});
    int line = 0;
    for (const auto& r : records) {
      ++line;
      const std::string where = records_path + ":" + std::to_string(line);
      const std::string label = r.value("label", ""), scene = r.value("scene", "");
      const uint64_t seed = r.value("seed", uint64_t{0});
      const std::string what = label + " on " + scene + " seed " + std::to_string(seed);
      if (!planned.count({label, scene, seed})) continue;  // not this experiment's: left alone
      if (!seen.insert({label, scene, seed}).second) Fail(where, what + ": recorded twice");
      const auto sp = scene_problems.find(scene);
      if (sp == scene_problems.end()) continue;
      CheckRecord(r, sp->second, where, what);
    }
    for (const auto& r : info.runs) {
      if (!seen.count({r.label, r.scene, r.seed})) {
        Fail(records_path,
             r.label + " on " + r.scene + " seed " + std::to_string(r.seed) + ": not recorded");
      }
    }
  }

  // A record's path: collision-free, to the goal when solved, A*'s on the lattice optimum.
  void CheckRecord(const json& r, const geometry::Problem& problem, const std::string& where,
                   const std::string& what) {
    geometry::Path path;
    for (const auto& p : r.value("path", json::array()))
      path.push_back({p.at(0), p.at(1), p.at(2)});
    const bool solved = r.value("solved", false);
    const std::string status = r.value("status", "");
    if (r.contains("path_valid") && r["path_valid"].is_boolean() && !r["path_valid"].get<bool>()) {
      Fail(where,
           what + ": path_valid is false (the path collides or does not start at the start)");
    }
    if (!path.empty() && !geometry::IsCollisionFree(*problem.world, path)) {
      Fail(where, what + ": the path collides (re-checked against the scene)");
    }
    if (solved && path.empty()) Fail(where, what + ": solved without a path");
    if (solved && !path.empty() && !problem.InGoal(path.back())) {
      Fail(where, what + ": solved, but the path ends outside the goal region");
    }
    if (status == "exact" && !solved) {
      Fail(where, what + ": status exact, but the path was rejected (" +
                      (path.empty() ? std::string("no path") : "collides or misses the goal") +
                      ")");
    }
    // A closed-loop run's: a collision is never solved, and a solved trajectory is free of the
    // static and the moving obstacles by the exact check.
    if (status == "collision" && solved) Fail(where, what + ": status collision, but solved");
    if (r.contains("trajectory") && r["trajectory"].is_array()) {
      if (solved && r["time_to_goal_s"].is_null())
        Fail(where, what + ": solved in closed loop without a time_to_goal_s");
      std::vector<TrajectoryPoint> trajectory;
      for (const auto& p : r["trajectory"])
        trajectory.push_back({{p.at(0), p.at(1), p.at(2)}, p.at(3)});
      std::string why;
      if (solved && !TrajectoryIsFree(*problem.world, problem.robot.wheel_base, trajectory, &why))
        Fail(where, what + ": the solved trajectory is not free: " + why);
      return;  // not a planner's path: the lattice optimum below does not apply
    }
    if (r.value("method", "") == "astar" && solved) {
      const int dirs = Directions(r.value("params", json::object()));
      const std::string key = r.value("scene", "") + "/" + std::to_string(dirs);
      if (!optimum_cache_.count(key)) optimum_cache_[key] = LatticeOptimum(problem, dirs);
      const double optimum = optimum_cache_[key];
      const double length = geometry::PathLength(path);
      if (std::isfinite(optimum) && std::abs(length - optimum) > 1e-6 * std::max(1.0, optimum)) {
        std::ostringstream msg;
        msg.precision(10);
        msg << what << ": A* path length " << length << " is off the " << dirs
            << "-connected lattice optimum " << optimum;
        Fail(where, msg.str());
      }
    }
  }

  // The report and its tables.
  void CheckReport(const results::ExperimentInfo& info, const std::vector<std::string>& required) {
    std::ifstream in(dir + "/report.md");
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string report = buffer.str();
    const std::string report_path = dir + "/report.md";
    if (!in) {
      Fail(report_path, "missing");
    } else {
      std::vector<std::pair<std::string, std::string>> headings = {
          {"## Statuses", "the statuses table"},
          {"## Figures 8-9", "the Figures 8-9 comparison"},
          {"## Sampling planners against learners", "the sampling against learning section"},
          {"## The paper's directional claims", "the claims"}};
      for (const auto& s : info.scenes)
        headings.push_back({"## Scene " + s.name + "\n", "the table of scene " + s.name});
      std::set<std::string> want(required.begin(), required.end());
      for (const auto& r : info.runs) {
        for (const auto& row : results::paper::Table1()) {
          if (r.label == row.label) want.insert("table1");
        }
        if (r.label == results::paper::kTable2Label) want.insert("table2");
        // hrl-ddpg's rows (hrl-M1..hrl-M6) have their own Table 1 beside q-learning's.
        if (r.label.rfind(results::paper::kHrlPrefix + std::string("M"), 0) == 0)
          want.insert("table1-hrl");
      }
      if (want.count("table1"))
        headings.push_back({"## Table 1: ", "Table 1 of the paper beside ours"});
      if (want.count("table2"))
        headings.push_back({"## Table 2: ", "Table 2 of the paper beside ours"});
      for (const auto& [heading, name] : headings) {
        if (!Contains(report, heading))
          Fail(report_path,
               "no " + name + " (heading '" + heading.substr(0, heading.find('\n')) + "')");
      }
      if (want.count("table1") && !Contains(report, "| M1 |"))
        Fail(report_path, "Table 1 has no row M1");
      if (want.count("table1-hrl") && !Contains(report, "## Table 1 with hrl-ddpg"))
        Fail(
            report_path,
            "no Table 1 with hrl-ddpg (heading '## Table 1 with hrl-ddpg'), though hrl-M rows ran");
    }
  }
};

}  // namespace

void AddVerifyCommand(CLI::App* app) {
  auto dir = std::make_shared<std::string>();
  auto required = std::make_shared<std::vector<std::string>>();
  auto* cmd = app->add_subcommand(
      "verify",
      "check a run directory: no colliding path, no solved run without a path to the goal, A* "
      "on the lattice optimum, every planned run recorded once, the report with all its tables. "
      "Exit 0 fine, 1 a check failed, 2 bad input");
  cmd->add_option("dir", *dir, "the --out directory of planbench run")->required();
  cmd->add_option("--require", *required,
                  "a table the report must hold even without its labels: table1, table2")
      ->check(CLI::IsMember({"table1", "table2"}));
  cmd->callback([dir, required] {
    try {
      Verifier v;
      v.dir = *dir;
      v.Run(*required);
      for (const auto& p : v.problems) std::cout << p << "\n";
      std::cout << "planbench verify: " << *dir << ": "
                << (v.problems.empty() ? "every check passed"
                                       : std::to_string(v.problems.size()) + " failed checks")
                << "\n";
      SetExitCode(v.problems.empty() ? 0 : 1);
    } catch (...) {
      SetExitCode(ReportException("verify"));
    }
  });
}

}  // namespace planbench::bench
