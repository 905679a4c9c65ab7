// Micro-benchmark of a3c's workers (learners/a3c): training on P1 with its defaults for 1 and 2
// worker threads: the first 200 episodes of a fresh agent an iteration (all workers together,
// each episode with the greedy rollout the convergence rule needs). Reported as rates of the wall
// clock (the workers run in parallel): environment steps and updates (one n-step segment's
// gradients applied to the shared networks) a second. On a machine with two free cores, 2 workers
// should do at least 1.6 times the work of 1.
//
// Wall rates on a machine that others load say little about scaling, so each also reports what
// does not depend on the load: the work per CPU second of the workers (equal for 1 and 2 workers
// when sharing costs nothing), the share of the wall time each worker thread was on a CPU
// (below 1 when it waited for a lock or for a core) and its sleeps per update (a wait for a
// mutex is a sleep; a preemption by another process is not). BM_A3cIndependent runs agents with
// one worker each, side by side on their own threads, sharing nothing: the most that this machine
// gives two threads of this work at the moment, to compare BM_A3cTrain/workers:2 with.
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include "geometry/world.h"
#include "learners/a3c/a3c_agent.h"
#include "learners/a3c/a3c_method.h"
#include "maps/scene.h"
#include "method/stopwatch.h"

namespace {

namespace learners = planbench::learners;

// What the iterations of one benchmark did, summed.
struct Totals {
  double steps = 0, updates = 0, cpu_s = 0, thread_wall_s = 0, sleeps = 0;
  void Add(const learners::A3cAgent& agent, double wall_s) {
    steps += static_cast<double>(agent.env_steps());
    updates += static_cast<double>(agent.updates());
    for (const auto& w : agent.worker_stats()) {
      cpu_s += w.cpu_s;
      sleeps += static_cast<double>(w.voluntary_switches);
      thread_wall_s += wall_s;
    }
  }
  void Report(benchmark::State& state) const {
    state.counters["env_steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
    state.counters["updates_per_s"] = benchmark::Counter(updates, benchmark::Counter::kIsRate);
    state.counters["steps_per_cpu_s"] = steps / cpu_s;
    state.counters["updates_per_cpu_s"] = updates / cpu_s;
    // The workers' CPU seconds a wall second: near 2 with 2 workers when neither waits.
    state.counters["cpu_per_s"] = benchmark::Counter(cpu_s, benchmark::Counter::kIsRate);
    state.counters["cpu_per_thread"] = cpu_s / thread_wall_s;
    state.counters["sleeps_per_update"] = sleeps / updates;
  }
};

// P1 and a3c's defaults with `workers` threads and `n_steps` moves an update.
struct Setup {
  explicit Setup(int workers, int n_steps = 5)
      : scene(planbench::maps::LoadScene(std::string(PLANBENCH_SHARED_DIR) + "/scenes/P1.yaml")),
        problem(scene.MakeProblem(scene.BuildWorld())),
        options(learners::A3cDefaults()),
        mdp(problem, options.lattice.mdp) {
    options.agent.workers = workers;
    options.agent.n_steps = n_steps;
    never.window = 1 << 30;  // measure training, not the stop
    budget.time_limit_s = 1e9;
    budget.max_episodes = 200;
  }
  std::unique_ptr<learners::A3cAgent> MakeAgent(uint64_t seed) const {
    return std::make_unique<learners::A3cAgent>(problem, mdp, options.lattice.episodes,
                                                options.agent, seed);
  }
  // Trains `agent` for the first 200 episodes; returns the wall seconds.
  double Train(learners::A3cAgent* agent) const {
    learners::TrainingLog log(mdp, never, budget, learners::Clock::now());
    const planbench::method::Stopwatch clock;
    agent->Train(&log);
    return clock.Seconds();
  }
  planbench::maps::Scene scene;
  planbench::geometry::Problem problem;
  learners::A3cMethodOptions options;
  learners::LatticeMdp mdp;
  learners::ConvergenceOptions never;
  planbench::method::Budget budget;
};

void BM_A3cTrain(benchmark::State& state) {
  const Setup setup(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  Totals totals;
  uint64_t seed = 1;
  for (auto _ : state) {
    // A fresh agent each iteration, so that 1 and 2 workers time the same phase of training
    // (episodes lengthen as the policy learns to avoid the walls).
    state.PauseTiming();
    auto agent = setup.MakeAgent(seed++);
    state.ResumeTiming();
    const double wall_s = setup.Train(agent.get());
    totals.Add(*agent, wall_s);
  }
  totals.Report(state);
}
// n_steps 5 is a3c's default; 20 makes a quarter as many updates a move, which shows how much of
// what a second worker costs is paid at the updates (the shared networks' cache lines).
BENCHMARK(BM_A3cTrain)
    ->ArgNames({"workers", "n_steps"})
    ->Args({1, 5})
    ->Args({2, 5})
    ->Args({1, 20})
    ->Args({2, 20})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_A3cIndependent(benchmark::State& state) {
  const Setup setup(1, static_cast<int>(state.range(1)));
  const int agents = static_cast<int>(state.range(0));
  Totals totals;
  uint64_t seed = 1;
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<std::unique_ptr<learners::A3cAgent>> trained;
    for (int i = 0; i < agents; ++i) trained.push_back(setup.MakeAgent(seed++));
    std::vector<double> wall_s(agents);
    state.ResumeTiming();
    std::vector<std::thread> threads;
    for (int i = 0; i < agents; ++i) {
      threads.emplace_back([&, i] { wall_s[i] = setup.Train(trained[i].get()); });
    }
    for (auto& t : threads) t.join();
    for (int i = 0; i < agents; ++i) totals.Add(*trained[i], wall_s[i]);
  }
  totals.Report(state);
}
BENCHMARK(BM_A3cIndependent)
    ->ArgNames({"agents", "n_steps"})
    ->Args({2, 5})
    ->Args({2, 20})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
