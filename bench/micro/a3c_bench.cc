// Micro-benchmark of a3c's workers (learners/a3c): training on P1 with its defaults for 1 and 2
// worker threads: the first 200 episodes of a fresh agent an iteration (all workers together,
// each episode with the greedy rollout the convergence rule needs). Reported as rates of the wall
// clock (the workers run in parallel): environment steps and updates (one n-step segment's
// gradients applied to the shared networks) a second. On a machine with two free cores, 2 workers
// should do at least 1.6 times the work of 1.
#include <benchmark/benchmark.h>

#include <ctime>
#include <memory>

#include "geometry/world.h"
#include "learners/a3c/a3c_agent.h"
#include "learners/a3c/a3c_method.h"
#include "maps/scene.h"

namespace {

void BM_A3cTrain(benchmark::State& state) {
  const auto scene =
      planbench::maps::LoadScene(std::string(PLANBENCH_SHARED_DIR) + "/scenes/P1.yaml");
  const auto problem = scene.MakeProblem(scene.BuildWorld());
  auto options = planbench::learners::A3cDefaults();
  options.agent.workers = static_cast<int>(state.range(0));
  const planbench::learners::LatticeMdp mdp(problem, options.lattice.mdp);
  planbench::learners::ConvergenceOptions never;
  never.window = 1 << 30;  // measure training, not the stop
  planbench::geometry::Budget budget;
  budget.time_limit_s = 1e9;
  budget.max_episodes = 200;
  double steps = 0, updates = 0;
  uint64_t seed = 1;
  const std::clock_t cpu0 = std::clock();
  for (auto _ : state) {
    // A fresh agent each iteration, so that 1 and 2 workers time the same phase of training
    // (episodes lengthen as the policy learns to avoid the walls).
    state.PauseTiming();
    auto agent = std::make_unique<planbench::learners::A3cAgent>(
        problem, mdp, options.lattice.episodes, options.agent, seed++);
    planbench::learners::TrainingLog log(mdp, never, budget, planbench::learners::Clock::now());
    state.ResumeTiming();
    agent->Train(&log);
    steps += static_cast<double>(agent->env_steps());
    updates += static_cast<double>(agent->updates());
  }
  state.counters["env_steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  state.counters["updates_per_s"] = benchmark::Counter(updates, benchmark::Counter::kIsRate);
  // The process's CPU seconds a wall second (set-up included): near 2 with 2 workers when both
  // get a core; near 1 on a machine whose other jobs leave this one core's worth.
  state.counters["cpu_per_s"] = benchmark::Counter(
      static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_A3cTrain)
    ->ArgName("workers")
    ->Arg(1)
    ->Arg(2)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
