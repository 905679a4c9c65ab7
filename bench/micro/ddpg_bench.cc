// Micro-benchmarks of the continuous learner: one step of the differential-drive environment
// on P1 (the exact arc, its swept check against the FCL world, and the observation with 16
// rays), and one full DDPG / TD3 update (two hidden layers of 64, batch 64), the number
// scripts/torch_ddpg_update.py times with PyTorch for comparison; and one Drive of hrl-ddpg's
// hop controller (the built-in one) over a 3-spacing hop on P1.
#include <benchmark/benchmark.h>

#include <random>

#include "geometry/world.h"
#include "learners/ddpg/ddpg_agent.h"
#include "learners/env/drive_env.h"
#include "learners/hrl/hop_controller.h"
#include "maps/scene.h"

namespace {

using planbench::learners::DdpgAgent;
using planbench::learners::DdpgOptions;
using planbench::learners::DriveEnv;

planbench::geometry::Problem P1() {
  const auto scene =
      planbench::maps::LoadScene(std::string(PLANBENCH_SHARED_DIR) + "/scenes/P1.yaml");
  return scene.MakeProblem(scene.BuildWorld());
}

// Random actions biased forward, so that most steps move (a colliding step resets).
void BM_DriveEnvStep(benchmark::State& state) {
  const auto problem = P1();
  DriveEnv env(problem, {});
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-0.3, 1.0);
  std::vector<double> actions(2 * 4096);
  for (double& a : actions) a = u(rng);
  std::vector<float> obs(env.observation_size());
  size_t k = 0;
  long resets = 0;
  for (auto _ : state) {
    const auto step = env.Step(&actions[k]);
    env.Observe(obs.data());
    benchmark::DoNotOptimize(obs.data());
    k = (k + 2) % actions.size();
    if (step.done()) {
      env.Reset();
      ++resets;
    }
  }
  state.counters["resets"] = static_cast<double>(resets);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DriveEnvStep);

// One update: sample 64 transitions, target actor and critic pass, critic forward, backward
// and Adam, actor forward through the critic, backward and Adam, Polyak targets. Argument 0 =
// DDPG (one critic, actor every update), 1 = TD3 (twin critics, target smoothing; the actor
// and the targets every second update, as TD3 runs).
void BM_DdpgUpdate(benchmark::State& state) {
  const auto problem = P1();
  DdpgOptions options;
  options.hidden = {64, 64};
  options.batch_size = 64;
  const bool td3 = state.range(0) != 0;
  options.twin_critics = td3;
  options.target_smoothing = td3;
  options.policy_delay = td3 ? 2 : 1;
  DriveEnv env(problem, options.env);
  DdpgAgent agent(env, options, 1);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<float> u(-1, 1);
  std::vector<float> obs(env.observation_size()), next(env.observation_size());
  for (int i = 0; i < 5000; ++i) {
    for (auto& x : obs) x = u(rng);
    for (auto& x : next) x = u(rng);
    const double a[2] = {u(rng), u(rng)};
    agent.Store(obs.data(), a, u(rng), next.data(), i % 50 == 0);
  }
  for (auto _ : state) {
    agent.Update();
    benchmark::DoNotOptimize(agent.actor().parameters().data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DdpgUpdate)->Arg(0)->Arg(1);

// One Drive of a 3-spacing hop (15 or 21 world units) on P1 with the built-in controller:
// observation with 16 rays, the actor's forward pass and the swept arc check per control step,
// the stack environment of the call included. 256 fixed hops in P1's free space, cycled.
void BM_HopController(benchmark::State& state) {
  const auto problem = P1();
  const auto controller = planbench::learners::BuiltinHopController();
  planbench::learners::HopTrainingOptions options;
  options.hop_spacings = {3};
  const auto hops = planbench::learners::SampleHops(problem, options, 256, 1);
  size_t k = 0;
  long steps = 0, arrived = 0;
  for (auto _ : state) {
    const auto& h = hops[k++ % hops.size()];
    const auto r =
        controller->Drive(problem, h.from, h.waypoint, options.tolerance, h.max_steps, nullptr);
    steps += r.steps;
    arrived += r.outcome == planbench::learners::HopOutcome::kArrived;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["steps_per_hop"] =
      static_cast<double>(steps) / static_cast<double>(state.iterations());
  state.counters["arrived"] =
      static_cast<double>(arrived) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_HopController);

}  // namespace
