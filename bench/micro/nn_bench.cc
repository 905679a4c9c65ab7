// Micro-benchmarks of learners/nn and learners/dqn: one forward + backward pass of a Q-network
// on a batch of 32, and one DQN / Double DQN training step (sample 32 transitions, target
// network pass, online forward and backward, gradient clip, Adam, Polyak target and average).
#include <benchmark/benchmark.h>

#include <random>

#include "geometry/world.h"
#include "learners/dqn/dqn_agent.h"
#include "learners/dqn/dqn_method.h"
#include "learners/nn/loss.h"
#include "learners/nn/mlp.h"
#include "maps/scene.h"

namespace {

using planbench::learners::nn::LossOptions;
using planbench::learners::nn::MatrixT;
using planbench::learners::nn::Mlp;

// {inputs, hidden width} of a two-hidden-layer network with 4 outputs: 19 = the M4 features.
template <typename Scalar>
void BM_MlpForwardBackward(benchmark::State& state) {
  const int inputs = static_cast<int>(state.range(0));
  const int width = static_cast<int>(state.range(1));
  std::mt19937_64 rng(1);
  Mlp<Scalar> net({inputs, {width, width}, 4});
  net.Initialize(rng);
  const MatrixT<Scalar> x = MatrixT<Scalar>::Random(inputs, 32);
  const MatrixT<Scalar> target = MatrixT<Scalar>::Random(4, 32);
  const planbench::learners::nn::Loss loss(LossOptions{LossOptions::Kind::kHuber, 1.0});
  MatrixT<Scalar> grad;
  for (auto _ : state) {
    benchmark::DoNotOptimize(loss.Mean<Scalar>(net.Forward(x), target, &grad));
    net.Backward(grad);
    benchmark::DoNotOptimize(net.gradients().data());
  }
  state.SetItemsProcessed(state.iterations() * 32);
}
BENCHMARK_TEMPLATE(BM_MlpForwardBackward, float)->Args({19, 32})->Args({19, 64})->Args({19, 128});
BENCHMARK_TEMPLATE(BM_MlpForwardBackward, double)->Args({19, 64});

// One training step of the agent on P1 (M4 conditions, the dqn defaults), after 2000 moves of
// experience. Argument: 1 = Double DQN (Eq. 27), 0 = DQN (Eq. 23).
void BM_DqnTrainStep(benchmark::State& state) {
  const auto scene =
      planbench::maps::LoadScene(std::string(PLANBENCH_SHARED_DIR) + "/scenes/P1.yaml");
  const auto problem = scene.MakeProblem(scene.BuildWorld());
  auto options = planbench::learners::DqnDefaults(planbench::learners::DqnVariant::kDqn);
  options.agent.double_q = state.range(0) != 0;
  options.agent.warmup_steps = 1 << 30;  // fill the buffer without training
  const planbench::learners::LatticeMdp mdp(problem, options.lattice.mdp);
  planbench::learners::DqnAgent agent(problem, mdp, options.lattice.episodes, options.agent, 1);
  for (long e = 0; agent.env_steps() < 2000; ++e) agent.TrainEpisode(e);
  for (auto _ : state) benchmark::DoNotOptimize(agent.TrainStep());
  state.counters["replay"] = static_cast<double>(agent.replay().size());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DqnTrainStep)->Arg(0)->Arg(1);

}  // namespace
