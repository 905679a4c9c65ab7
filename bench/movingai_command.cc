// `planbench movingai MAP.map SCEN.scen --method M [--limit N]`: every problem of a MovingAI
// scenario file, compared with its optimal_length (CONTRACTS.md, "Command line").
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "bench/commands.h"
#include "bench/registry.h"
#include "geometry/errors.h"
#include "geometry/metrics.h"
#include "geometry/world.h"
#include "maps/movingai.h"
#include "planners/grid/grid_astar.h"

namespace planbench::bench {
namespace {

constexpr double kMatchTolerance = 1e-4;

struct MovingAiArgs {
  std::string map, scen, method;
  std::vector<std::string> settings;
  long limit = 0;
  uint64_t seed = 1;
  double time_limit = 1.0;
  bool verbose = false;
};

struct Tally {
  long problems = 0, solved = 0, matched = 0;
  double seconds = 0.0, max_error = 0.0;
};

void PrintProblem(long index, const maps::MovingAiProblem& p, bool solved, double length,
                  bool matched, double seconds) {
  char line[256];
  std::snprintf(line, sizeof(line),
                "#%ld bucket %d (%d,%d)->(%d,%d) optimal %.8f %s %.8f %s %.3f ms\n", index,
                p.bucket, p.start_x, p.start_y, p.goal_x, p.goal_y, p.optimal_length,
                solved ? "length" : "length", solved ? length : NAN,
                !solved ? "unsolved" : (matched ? "match" : "MISMATCH"), 1e3 * seconds);
  std::cout << line;
}

// The grid's own A* with MovingAI's rules: the lengths the scenario files were made with.
Tally RunGridAStar(const maps::GridMap& grid, const std::vector<maps::MovingAiProblem>& problems,
                   bool verbose) {
  Tally t;
  planners::GridAStar search(grid);
  for (const auto& p : problems) {
    const auto t0 = std::chrono::steady_clock::now();
    const planners::GridPathResult r = search.Search(p.start_x, p.start_y, p.goal_x, p.goal_y);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double error = r.found ? std::abs(r.length - p.optimal_length) : INFINITY;
    const bool matched = error <= kMatchTolerance;
    if (verbose) PrintProblem(t.problems, p, r.found, r.length, matched, s);
    ++t.problems;
    t.solved += r.found;
    t.matched += matched;
    t.seconds += s;
    if (r.found) t.max_error = std::max(t.max_error, error);
  }
  return t;
}

// Any other method on the scene built from the map (one box per merged run of blocked cells),
// one World shared by every problem; lengths in cells (the scene's world unit is one cell).
Tally RunMethod(const MovingAiArgs& args, const std::vector<maps::MovingAiProblem>& problems) {
  maps::LoadOptions options;
  options.scenario_file = args.scen;
  maps::Scene scene = maps::LoadMovingAiScene(args.map, options);
  const auto world = scene.BuildWorld();
  std::string error;
  auto method = MakeMethod(args.method, args.settings, &error);
  if (!method) throw geometry::ConfigError("--method", 0, error);
  geometry::Budget budget;
  budget.time_limit_s = args.time_limit;
  if (const std::string bad = budget.Validate(); !bad.empty()) {
    throw geometry::ConfigError("--time-limit", 0, bad);
  }
  const int height = static_cast<int>(world->bounds().height());
  Tally t;
  for (const auto& p : problems) {
    const geometry::Vec2 a = maps::MovingAiCellCentre(p.start_x, p.start_y, height);
    scene.start = {a.x, a.y, 0.0};
    scene.goal = maps::MovingAiCellCentre(p.goal_x, p.goal_y, height);
    const geometry::Problem problem = scene.MakeProblem(world);
    const geometry::MethodResult r = method->Solve(problem, budget, args.seed);
    const bool solved = r.status == geometry::Status::kExact && !r.path.empty() &&
                        geometry::IsCollisionFree(*world, r.path) && problem.InGoal(r.path.back());
    const double length = solved ? geometry::PathLength(r.path) : INFINITY;
    const double err = std::abs(length - p.optimal_length);
    const bool matched = solved && err <= kMatchTolerance;
    if (args.verbose) PrintProblem(t.problems, p, solved, length, matched, r.planning_time_s);
    ++t.problems;
    t.solved += solved;
    t.matched += matched;
    t.seconds += r.planning_time_s;
    if (solved) t.max_error = std::max(t.max_error, err);
  }
  return t;
}

}  // namespace

void AddMovingAiCommand(CLI::App* app) {
  auto args = std::make_shared<MovingAiArgs>();
  auto* cmd = app->add_subcommand(
      "movingai",
      "every problem of a MovingAI scenario file; the last line is 'matched M of N' (length "
      "equal to optimal_length within 1e-4)");
  cmd->add_option("MAP", args->map, "MovingAI .map file")->required();
  cmd->add_option("SCEN", args->scen, "MovingAI .scen file of that map")->required();
  cmd->add_option("--method,-m", args->method,
                  "method name; astar runs on the grid itself with MovingAI's rules (8 "
                  "neighbours, no corner cutting), others on the scene built from the map")
      ->required();
  cmd->add_option("--set", args->settings, "method parameter key=value (not for astar)");
  cmd->add_option("--limit", args->limit, "only the first N problems (default all)");
  cmd->add_option("--seed", args->seed, "seed of every random stream (default 1)");
  cmd->add_option("--time-limit", args->time_limit, "budget per problem in seconds (default 1)");
  cmd->add_flag("--verbose,-v", args->verbose, "one line per problem");
  cmd->callback([args] {
    try {
      const maps::GridMap grid = maps::LoadMovingAiMap(args->map);
      std::vector<maps::MovingAiProblem> problems = maps::LoadMovingAiScenarios(args->scen);
      if (args->limit < 0) throw geometry::ConfigError("--limit", 0, "must be >= 0");
      if (args->limit > 0 && static_cast<size_t>(args->limit) < problems.size()) {
        problems.resize(static_cast<size_t>(args->limit));
      }
      for (const auto& p : problems) {
        if (p.map_width != grid.width || p.map_height != grid.height) {
          throw geometry::ConfigError(args->scen, 0,
                                      "a problem is for a " + std::to_string(p.map_width) + "x" +
                                          std::to_string(p.map_height) + " map, " + args->map +
                                          " is " + std::to_string(grid.width) + "x" +
                                          std::to_string(grid.height));
        }
      }
      Tally t;
      if (args->method == "astar") {
        if (!args->settings.empty()) {
          throw geometry::ConfigError("--set", 0,
                                      "astar on a MovingAI grid follows the benchmark's rules "
                                      "and takes no parameters");
        }
        t = RunGridAStar(grid, problems, args->verbose);
      } else {
        t = RunMethod(*args, problems);
      }
      std::printf(
          "%s on %s: %ld problems, %ld solved, mean %.3f ms per problem, max |length - "
          "optimal| %.3g\n",
          args->method.c_str(), args->map.c_str(), t.problems, t.solved,
          t.problems > 0 ? 1e3 * t.seconds / t.problems : 0.0, t.max_error);
      std::printf("matched %ld of %ld\n", t.matched, t.problems);
      std::fflush(stdout);
      SetExitCode(0);
    } catch (...) {
      SetExitCode(ReportException("movingai"));
    }
  });
}

}  // namespace planbench::bench
