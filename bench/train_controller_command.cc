// `planbench train-controller --out FILE [--seed N] [--time-limit S]`: trains hrl-ddpg's
// goal-conditioned ddpg hop controller on random short hops in generated scenes
// (learners/hrl/hop_controller.h) and writes it; experiments/controllers/hrl-ddpg.controller,
// the controller embedded in the binary, is this command's output with its defaults.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <memory>

#include "bench/commands.h"
#include "learners/hrl/hop_controller.h"
#include "method/errors.h"

namespace planbench::bench {
namespace {

struct TrainControllerArgs {
  std::string out;
  uint64_t seed = 1;
  double time_limit_s = 120.0;
  long max_episodes = 0;           // 0: the options' default
  double success_threshold = 0.0;  // 0: the options' default
};

}  // namespace

void AddTrainControllerCommand(CLI::App* app) {
  auto args = std::make_shared<TrainControllerArgs>();
  auto* cmd = app->add_subcommand(
      "train-controller",
      "train hrl-ddpg's low level, the goal-conditioned ddpg hop controller, on random hops of "
      "1 and 3 lattice spacings in generated scenes, until held-out hops succeed >= 99 % or the "
      "time limit; write it to --out (experiments/controllers/hrl-ddpg.controller is built "
      "in). Exit 0 threshold reached, 1 saved without reaching it, 2 bad input");
  cmd->add_option("--out", args->out, "the controller file to write")->required();
  cmd->add_option("--seed", args->seed, "seed of the agent and of the training hops (1)");
  cmd->add_option("--time-limit", args->time_limit_s, "seconds of training at most (120)");
  cmd->add_option("--max-episodes", args->max_episodes, "training hops at most (default: none)");
  cmd->add_option("--success-threshold", args->success_threshold,
                  "held-out success rate that ends training (0.99)");
  cmd->callback([args] {
    try {
      if (!(args->time_limit_s > 0 && args->time_limit_s <= method::kMaxTimeLimitS)) {
        throw method::ConfigError("", 0, "train-controller: --time-limit must be > 0");
      }
      if (args->max_episodes < 0) {
        throw method::ConfigError("", 0, "train-controller: --max-episodes must be >= 0");
      }
      learners::HopTrainingOptions options;
      if (args->max_episodes > 0) options.max_episodes = args->max_episodes;
      if (args->success_threshold != 0.0) options.success_threshold = args->success_threshold;
      const auto deadline = learners::DeadlineAfter(learners::Clock::now(), args->time_limit_s);
      const learners::HopTrainingResult r =
          learners::TrainHopController(options, args->seed, deadline, args->out);
      std::printf("train_s %.1f\nepisodes %ld\nenv_steps %ld\nevaluations %d\n", r.train_s,
                  r.episodes, r.env_steps, r.evaluations);
      std::printf("held_out_success %.3f (%d hops on scenes", r.held_out_success, r.held_out_hops);
      for (const uint64_t s : options.held_out_scene_seeds) {
        std::printf(" %llu", static_cast<unsigned long long>(s));
      }
      std::printf(
          ")\nstatus %s\nwrote %s\n",
          r.status == method::Status::kExact ? "threshold reached" : "threshold not reached",
          args->out.c_str());
      SetExitCode(r.status == method::Status::kExact ? 0 : 1);
    } catch (...) {
      SetExitCode(ReportException("train-controller"));
    }
  });
}

}  // namespace planbench::bench
