// Micro-benchmark of a3c's workers (learners/a3c): training on P1 with its defaults for 1 and 2
// worker threads, each thread a fixed number of moves (kMovesPerThread) of a fresh agent an
// iteration, each episode with the greedy rollout the convergence rule needs. A fixed number of
// moves a thread, not of episodes for all: each thread has the same work, so neither waits for
// the other to finish inside the timed region. Reported as rates of the wall clock (the workers
// run in parallel): environment steps and updates (one n-step segment's gradients applied to the
// shared networks) a second. BM_A3cIndependent runs two agents with one worker each, side by side
// on their own threads, sharing nothing: the most that this machine gives two threads of this
// work at the moment, to compare BM_A3cTrain/workers:2 with. lock_free:1 steps the shared
// networks with relaxed atomics and no lock (Hogwild); rmsprop:1 with the shared RMSProp (one
// moment) instead of Adam's two.
//
// Wall rates on a machine that others load say little about scaling, so each also reports what
// does not depend on the load: the work per CPU second of the workers (equal for 1 and 2 workers
// when sharing costs nothing), the share of the wall time each worker thread was on a CPU
// (below 1 when it waited for a lock or for a core) and its sleeps per update (a wait for a
// mutex is a sleep; a preemption by another process is not).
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

// Moves each worker thread makes an iteration: the first episodes of a fresh agent, which end
// within a few moves (the hardest case for sharing: an episode's end is a greedy rollout).
constexpr long kMovesPerThread = 20000;

// P1 and a3c's defaults with `workers` threads, Hogwild or not, Adam or RMSProp.
struct Setup {
  Setup(int workers, bool lock_free, bool rmsprop)
      : scene(planbench::maps::LoadScene(std::string(PLANBENCH_SHARED_DIR) + "/scenes/P1.yaml")),
        problem(scene.MakeProblem(scene.BuildWorld())),
        options(learners::A3cDefaults()),
        mdp(problem, options.lattice.mdp) {
    options.agent.workers = workers;
    options.agent.lock_free = lock_free;
    options.agent.optimizer = rmsprop ? learners::SharedOptimizerOptions::Kind::kRmsProp
                                      : learners::SharedOptimizerOptions::Kind::kAdam;
    never.window = 1 << 30;  // measure training, not the stop
    budget.time_limit_s = 1e9;
    budget.max_episodes = 1L << 40;
  }
  std::unique_ptr<learners::A3cAgent> MakeAgent(uint64_t seed) const {
    auto agent = std::make_unique<learners::A3cAgent>(problem, mdp, options.lattice.episodes,
                                                      options.agent, seed);
    agent->set_moves_per_worker(kMovesPerThread);
    return agent;
  }
  // Trains `agent` for kMovesPerThread moves a worker; returns the wall seconds.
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
  const Setup setup(static_cast<int>(state.range(0)), state.range(1) != 0, state.range(2) != 0);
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
BENCHMARK(BM_A3cTrain)
    ->ArgNames({"workers", "lock_free", "rmsprop"})
    ->Args({1, 0, 0})
    ->Args({2, 0, 0})
    ->Args({1, 1, 0})
    ->Args({2, 1, 0})
    ->Args({1, 0, 1})
    ->Args({2, 0, 1})
    ->Args({2, 1, 1})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_A3cIndependent(benchmark::State& state) {
  const Setup setup(1, false, state.range(1) != 0);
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
    ->ArgNames({"agents", "rmsprop"})
    ->Args({2, 0})
    ->Args({2, 1})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
