// `planbench movingai MAP.map SCEN.scen --method M [--limit N]`: every problem of a MovingAI
// scenario file, compared with its optimal_length (CONTRACTS.md, "Command line").
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "bench/commands.h"
#include "bench/registry.h"
#include "geometry/metrics.h"
#include "geometry/world.h"
#include "maps/movingai.h"
#include "method/errors.h"
#include "method/stopwatch.h"
#include "planners/grid/grid_astar.h"

namespace planbench::bench {
namespace {

constexpr double kMatchTolerance = 1e-4;

struct MovingAiArgs {
  std::string map, scen, method = "astar";
  std::vector<std::string> settings;
  long limit = 0;
  uint64_t seed = 1;
  double time_limit = 0.0;  ///< 0: the method's default (DefaultTimeLimit)
  bool verbose = false;
};

struct Tally {
  long problems = 0, solved = 0, matched = 0;
  long shorter = 0;  ///< any-angle paths shorter than the 8-connected optimum
  double seconds = 0.0, max_error = 0.0;
};

/// Methods whose paths are any-angle: shorter than the 8-connected optimum of the .scen file is
/// what they are for, never a mismatch. (MovingAI's optimal_length is 8-connected; the
/// any-angle optimum is not in the file.)
bool AnyAngle(const std::string& method) { return method == "theta-star"; }

/// One problem's verdict: "match", "shorter than the 8-connected optimum", "MISMATCH".
struct Outcome {
  bool matched = false;
  bool shorter = false;
};

Outcome Judge(bool solved, double length, double optimal, bool any_angle) {
  Outcome o;
  if (!solved) return o;
  o.matched = std::abs(length - optimal) <= kMatchTolerance;
  if (!o.matched && any_angle && length < optimal) o.matched = o.shorter = true;
  return o;
}

void PrintProblem(long index, const maps::MovingAiProblem& p, bool solved, double length,
                  const Outcome& o, double seconds) {
  char line[256];
  std::snprintf(line, sizeof(line),
                "#%ld bucket %d (%d,%d)->(%d,%d) optimal %.8f %s %.8f %s %.3f ms\n", index,
                p.bucket, p.start_x, p.start_y, p.goal_x, p.goal_y, p.optimal_length, "length",
                solved ? length : NAN,
                !solved     ? "unsolved"
                : o.shorter ? "shorter than the 8-connected optimum"
                : o.matched ? "match"
                            : "MISMATCH",
                1e3 * seconds);
  std::cout << line;
}

/// N problems spread evenly over the file's problems in bucket order, so that --limit samples
/// every difficulty (the first N of a .scen are all in bucket 0, a few cells long).
std::vector<maps::MovingAiProblem> Spread(std::vector<maps::MovingAiProblem> problems, size_t n) {
  if (n == 0 || n >= problems.size()) return problems;
  std::stable_sort(problems.begin(), problems.end(),
                   [](const auto& a, const auto& b) { return a.bucket < b.bucket; });
  std::vector<maps::MovingAiProblem> out;
  for (size_t i = 0; i < n; ++i) {
    const size_t k = n == 1 ? problems.size() - 1 : i * (problems.size() - 1) / (n - 1);
    out.push_back(problems[k]);
  }
  return out;
}

/// The file name without its directory.
std::string BaseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The grid's own A* with MovingAI's rules: the lengths the scenario files were made with.
Tally RunGridAStar(const maps::GridMap& grid, const std::vector<maps::MovingAiProblem>& problems,
                   bool verbose) {
  Tally t;
  planners::GridAStar search(grid);
  for (const auto& p : problems) {
    const method::Stopwatch clock;
    const planners::GridPathResult r = search.Search(p.start_x, p.start_y, p.goal_x, p.goal_y);
    const double s = clock.Seconds();
    const double error = r.found ? std::abs(r.length - p.optimal_length) : INFINITY;
    const Outcome o = Judge(r.found, r.length, p.optimal_length, false);
    if (verbose) PrintProblem(t.problems, p, r.found, r.length, o, s);
    ++t.problems;
    t.solved += r.found;
    t.matched += o.matched;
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
  if (!method) throw method::ConfigError("--method", 0, error);
  method::Budget budget;
  budget.time_limit_s = args.time_limit > 0.0 ? args.time_limit : DefaultTimeLimit(args.method);
  if (const std::string bad = budget.Validate(); !bad.empty()) {
    throw method::ConfigError("--time-limit", 0, bad);
  }
  const int height = static_cast<int>(world->bounds().height());
  Tally t;
  for (const auto& p : problems) {
    const geometry::Vec2 a = maps::MovingAiCellCentre(p.start_x, p.start_y, height);
    scene.start = {a.x, a.y, 0.0};
    scene.goal = maps::MovingAiCellCentre(p.goal_x, p.goal_y, height);
    const geometry::Problem problem = scene.MakeProblem(world);
    const method::MethodResult r = method->Solve(problem, budget, args.seed);
    const bool solved = r.status == method::Status::kExact && !r.path.empty() &&
                        geometry::IsCollisionFree(*world, r.path) && problem.InGoal(r.path.back());
    const double length = solved ? geometry::PathLength(r.path) : INFINITY;
    const double err = std::abs(length - p.optimal_length);
    const Outcome o = Judge(solved, length, p.optimal_length, AnyAngle(args.method));
    if (args.verbose) PrintProblem(t.problems, p, solved, length, o, r.planning_time_s);
    ++t.problems;
    t.solved += solved;
    t.matched += o.matched;
    t.shorter += o.shorter;
    t.seconds += r.planning_time_s;
    if (solved && !o.shorter) t.max_error = std::max(t.max_error, err);
  }
  return t;
}

}  // namespace

void AddMovingAiCommand(CLI::App* app) {
  auto args = std::make_shared<MovingAiArgs>();
  auto* cmd = app->add_subcommand(
      "movingai",
      "every problem of a MovingAI scenario file; the last line is 'matched M of N' (length "
      "equal to optimal_length within 1e-4; for theta-star also shorter than that 8-connected "
      "optimum). Exit 0 when every problem is solved and matched, 1 otherwise, 2 bad input");
  cmd->add_option("MAP", args->map, "MovingAI .map file")->required();
  cmd->add_option("SCEN", args->scen, "MovingAI .scen file of that map")->required();
  cmd->add_option("--method,-m", args->method,
                  "method name (default astar); astar runs on the grid itself with MovingAI's "
                  "rules (8 neighbours, no corner cutting), others on the scene built from the "
                  "map");
  cmd->add_option("--set", args->settings, "method parameter key=value (not for astar)");
  cmd->add_option("--limit", args->limit,
                  "only N problems, spread evenly over the file's buckets (default all)");
  cmd->add_option("--seed", args->seed, "seed of every random stream (default 1)");
  cmd->add_option(
         "--time-limit", args->time_limit,
         "budget per problem in seconds, > 0 (default: the method's, which `planbench list "
         "--params` shows)")
      ->check(PositiveSeconds());
  cmd->add_flag("--verbose,-v", args->verbose, "one line per problem");
  cmd->callback([args] {
    try {
      const maps::GridMap grid = maps::LoadMovingAiMap(args->map);
      std::vector<maps::MovingAiProblem> problems = maps::LoadMovingAiScenarios(args->scen);
      if (args->limit < 0) throw method::ConfigError("--limit", 0, "must be >= 0");
      problems = Spread(std::move(problems), static_cast<size_t>(args->limit));
      for (const auto& p : problems) {
        // A .scen names its map: a scenario of another map of the same size would "match" by
        // chance or not at all, and say nothing either way.
        if (BaseName(p.map) != BaseName(args->map)) {
          throw method::ConfigError(
              args->scen, 0,
              "its problems are for map '" + p.map + "', not " + BaseName(args->map));
        }
        if (p.map_width != grid.width || p.map_height != grid.height) {
          throw method::ConfigError(args->scen, 0,
                                    "a problem is for a " + std::to_string(p.map_width) + "x" +
                                        std::to_string(p.map_height) + " map, " + args->map +
                                        " is " + std::to_string(grid.width) + "x" +
                                        std::to_string(grid.height));
        }
      }
      Tally t;
      if (args->method == "astar") {
        if (!args->settings.empty()) {
          throw method::ConfigError("--set", 0,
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
      if (t.shorter > 0) {
        std::printf("%ld of them shorter than the 8-connected optimum (any-angle paths)\n",
                    t.shorter);
      }
      std::printf("matched %ld of %ld\n", t.matched, t.problems);
      std::fflush(stdout);
      SetExitCode(t.solved == t.problems && t.matched == t.problems ? 0 : 1);
    } catch (...) {
      SetExitCode(ReportException("movingai"));
    }
  });
}

}  // namespace planbench::bench
