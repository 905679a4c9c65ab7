// `planbench plan SCENE --method M`: one run of one method on one scene, its record and summary.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/closed_loop.h"
#include "bench/commands.h"
#include "bench/record.h"
#include "bench/registry.h"
#include "bench/scene_options.h"
#include "bench/solve.h"
#include "geometry/world.h"
#include "maps/scene.h"
#include "method/errors.h"

namespace planbench::bench {
namespace {

// Range checks on the flag's text, before CLI11 converts it (CLI11's own validators print
// their bounds as 300-digit numbers).
CLI::Validator NonNegativeInteger() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const bool digits =
            !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        return digits && text.size() < 20 ? "" : "must be an integer >= 0, not '" + text + "'";
      },
      "INT>=0");
}
CLI::Validator PositiveInteger() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const bool digits =
            !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
        return digits && text.size() < 19 && std::stoll(text) > 0
                   ? ""
                   : "must be an integer >= 1, not '" + text + "'";
      },
      "INT>=1");
}

struct PlanArgs {
  SceneArgs scene;
  std::string method, label, json_file, save, policy;
  std::vector<std::string> settings;
  std::vector<std::string> closed_loop;
  uint64_t seed = 1;
  double time_limit = 0.0;  ///< 0: the method's default (MethodInfo::default_time_limit_s)
  long episodes = 0;
  long iterations = 0;
  bool smooth = false;
};

/// The --closed-loop key=value flags as options; ConfigError names a bad one.
ClosedLoopOptions ClosedLoopFromFlags(const std::vector<std::string>& flags) {
  ClosedLoopOptions loop;
  for (const auto& kv : flags) {
    const auto eq = kv.find('=');
    const std::string bad = eq == std::string::npos || eq == 0
                                ? "--closed-loop expects key=value, not '" + kv + "'"
                                : loop.Set(kv.substr(0, eq), kv.substr(eq + 1));
    if (!bad.empty()) throw method::ConfigError("--closed-loop", 0, bad);
  }
  if (const std::string bad = loop.Validate(); !bad.empty())
    throw method::ConfigError("--closed-loop", 0, bad);
  return loop;
}

}  // namespace

void AddPlanCommand(CLI::App* app) {
  auto args = std::make_shared<PlanArgs>();
  auto* cmd = app->add_subcommand(
      "plan", "one run of one method on one scene; exit 0 solved, 1 not solved, 2 bad input");
  args->scene.AddTo(cmd);
  cmd->add_option("--method,-m", args->method, "method name (see planbench list)")->required();
  cmd->add_option("--set", args->settings,
                  "method parameter key=value (repeatable; `planbench list --params` lists them)");
  // Range checks on the text, before CLI11 converts it: "-3" would wrap to 2^64 - 3 as a seed.
  cmd->add_option("--seed", args->seed, "seed of every random stream, an integer >= 0 (default 1)")
      ->check(NonNegativeInteger());
  // The budget's flags carry the experiment file's key names as well (budget: {time_limit_s,
  // max_episodes}), so one vocabulary serves both.
  cmd->add_option("--time-limit,--time-limit-s", args->time_limit,
                  "wall-time budget in seconds, > 0 (experiment key time_limit_s; default: the "
                  "method's, which `planbench list --params` shows)")
      ->check(PositiveSeconds());
  cmd->add_option("--episodes,--max-episodes", args->episodes,
                  "learners: training episode budget, >= 1 (experiment key max_episodes; "
                  "default 5000)")
      ->check(PositiveInteger());
  cmd->add_option("--iterations", args->iterations,
                  "planners: a budget of work, >= 1: iterations of the planner's loop (a grid "
                  "search's expansions), the time limit staying the safety net (experiment key "
                  "iterations)")
      ->check(PositiveInteger());
  cmd->add_option("--closed-loop", args->closed_loop,
                  "scenes with moving obstacles: a closed-loop option key=value (repeatable): "
                  "control_dt, max_sim_time_s, realtime, safety_distance, prediction "
                  "(current|constant_velocity), horizon_s, replan_period_s, replan_time_s, "
                  "tracking_margin, lookahead");
  cmd->add_flag("--smooth", args->smooth, "smooth the method's path with the Ceres smoother");
  cmd->add_option("--json", args->json_file, "write the run record to FILE (- for stdout)");
  cmd->add_option("--label", args->label, "label of this configuration in the record");
  cmd->add_option("--save", args->save, "learners: save the learned policy to FILE");
  cmd->add_option("--policy", args->policy,
                  "learners: load a policy from FILE instead of training");
  cmd->callback([args] {
    try {
      const maps::Scene scene = args->scene.Load();
      if (!scene.has_query) {
        throw method::ConfigError(scene.source, 0,
                                  "this map has no start and goal: give --start and --goal");
      }
      const ClosedLoopOptions loop = ClosedLoopFromFlags(args->closed_loop);
      auto settings = args->settings;
      if (!args->save.empty()) settings.push_back("save=" + args->save);
      if (!args->policy.empty()) settings.push_back("policy=" + args->policy);
      std::string error;
      auto method = MakeMethod(args->method, settings, &error);
      if (!method) {
        // A known method's message starts with its name; an unknown one is the flag's fault.
        const bool known = error.rfind(args->method + ": ", 0) == 0;
        throw method::ConfigError(known ? "" : "--method", 0, error);
      }
      if (!scene.moving.empty() && !DrivesInClosedLoop(method->capabilities()))
        throw method::ConfigError("--method", 0, ClosedLoopRefusal(args->method, scene.name));
      method::Budget budget;
      const bool time_limit_default = !(args->time_limit > 0.0);
      budget.time_limit_s = time_limit_default ? DefaultTimeLimit(args->method) : args->time_limit;
      if (args->episodes > 0) budget.max_episodes = args->episodes;
      budget.iterations = args->iterations;
      const std::string bad = budget.Validate();
      if (!bad.empty()) throw method::ConfigError("budget", 0, bad);
      const auto world = scene.BuildWorld();
      const auto problem = scene.MakeProblem(world);
      const RunSpec spec{args->method,       args->label, scene.name,
                         args->seed,         budget,      method->params().Values(),
                         time_limit_default, loop};
      method::MethodResult result;
      const nlohmann::json record = SolveAndRecord(*method, problem, spec, args->smooth, &result);
      // With --json - stdout carries the record alone (for | jq): the summary goes to stderr.
      std::ostream& summary = args->json_file == "-" ? std::cerr : std::cout;
      summary << record["label"].get<std::string>() << " on " << scene.name << ": "
              << record["status"].get<std::string>()
              << (record["solved"].get<bool>() ? ", solved" : ", not solved");
      if (!record["path_length"].is_null()) summary << ", length " << record["path_length"].dump();
      summary << ", " << result.planning_time_s << " s";
      if (record["status"] == "timeout") {
        summary << " (timeout at the " << budget.time_limit_s
                << " s budget: give more with --time-limit)";
      }
      summary << "\n";
      // Why a run did not solve is the method's note: say it here, not only in the record.
      if (!record["solved"].get<bool>() && !result.note.empty()) {
        summary << "  " << result.note << "\n";
      }
      if (args->json_file == "-") {
        std::cout << record.dump() << "\n";
      } else if (!args->json_file.empty()) {
        std::ofstream out(args->json_file);
        out << record.dump() << "\n";
        if (!out) throw method::ConfigError(args->json_file, 0, "cannot write the record");
      }
      SetExitCode(record["solved"].get<bool>() ? 0 : 1);
    } catch (...) {
      SetExitCode(ReportException("plan"));
    }
  });
}

}  // namespace planbench::bench
