// Micro-benchmarks of learners/: the lattice MDP's environment step (a table look-up; the
// target is >= 50 million steps a second on one core on P1) and whole Q-learning episodes.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "geometry/world.h"
#include "learners/env/lattice_mdp.h"
#include "learners/tabular/q_learning.h"
#include "maps/scene.h"

namespace {

using planbench::learners::LatticeMdp;
using planbench::learners::LatticeMdpOptions;

planbench::geometry::Problem P1() {
  const auto scene =
      planbench::maps::LoadScene(std::string(PLANBENCH_SHARED_DIR) + "/scenes/P1.yaml");
  return scene.MakeProblem(scene.BuildWorld());
}

LatticeMdpOptions Condition(int actions, int step, int headings) {
  LatticeMdpOptions o;
  o.actions = actions;
  o.step = step;
  o.headings = headings;
  o.field_use.reward = o.field_use.init = true;
  return o;
}

// Random actions from a precomputed ring, so that the loop measures the environment and not the
// random generator; a terminal step (goal or collision) returns the robot to the start, as the
// paper's episodes do.
void BM_LatticeMdpStep(benchmark::State& state) {
  const auto problem = P1();
  const LatticeMdp mdp(problem,
                       Condition(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                                 static_cast<int>(state.range(2))));
  std::mt19937_64 rng(1);
  std::vector<uint8_t> actions(1 << 16);
  for (auto& a : actions) a = static_cast<uint8_t>(rng() % mdp.num_actions());
  const int start = mdp.start_state();
  int s = start;
  double total = 0.0;
  size_t i = 0;
  for (auto _ : state) {
    const LatticeMdp::Transition& t = mdp.Step(s, actions[i++ & 0xffff]);
    total += t.reward;
    s = t.outcome == LatticeMdp::kMoved ? t.next : start;
    benchmark::DoNotOptimize(s);
  }
  benchmark::DoNotOptimize(total);
  state.SetItemsProcessed(state.iterations());
}
// {actions, step, headings}: Table 1's M1, M2, M3 and M4/M6.
BENCHMARK(BM_LatticeMdpStep)->Args({4, 1, 1})->Args({8, 1, 1})->Args({8, 3, 1})->Args({4, 3, 8});

// The same, but a terminal step restarts at a random valid state, so that the walk covers the
// whole table instead of the few states near the start (the harder case for the caches).
void BM_LatticeMdpStepSpread(benchmark::State& state) {
  const auto problem = P1();
  const LatticeMdp mdp(problem,
                       Condition(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                                 static_cast<int>(state.range(2))));
  std::mt19937_64 rng(1);
  std::vector<uint8_t> actions(1 << 16);
  for (auto& a : actions) a = static_cast<uint8_t>(rng() % mdp.num_actions());
  std::vector<int> valid;
  for (int s = 0; s < mdp.num_states(); ++s) {
    if (mdp.IsValid(s) && !mdp.IsGoal(s)) valid.push_back(s);
  }
  std::vector<int> restarts(1 << 12);
  for (auto& r : restarts) r = valid[rng() % valid.size()];
  int s = restarts[0];
  double total = 0.0;
  size_t i = 0, j = 0;
  for (auto _ : state) {
    const LatticeMdp::Transition& t = mdp.Step(s, actions[i++ & 0xffff]);
    total += t.reward;
    s = t.outcome == LatticeMdp::kMoved ? t.next : restarts[j++ & 0xfff];
    benchmark::DoNotOptimize(s);
  }
  benchmark::DoNotOptimize(total);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LatticeMdpStepSpread)->Args({4, 1, 1})->Args({8, 3, 1})->Args({4, 3, 8});

// Training episodes of the learner (exploration, the update and the step), in steps a second.
void BM_QLearningEpisodes(benchmark::State& state) {
  const auto problem = P1();
  const LatticeMdp mdp(problem, Condition(4, 1, 1));
  planbench::learners::EpisodeOptions episodes;
  episodes.exploration.epsilon.start = episodes.exploration.epsilon.end = 0.1;
  planbench::learners::QLearner agent(mdp, episodes, planbench::learners::QLearningOptions{}, 1);
  long episode = 0, steps = 0;
  for (auto _ : state) steps += agent.TrainEpisode(episode++).steps;
  state.SetItemsProcessed(steps);
}
BENCHMARK(BM_QLearningEpisodes);

}  // namespace
