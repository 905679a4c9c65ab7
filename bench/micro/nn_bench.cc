// Micro-benchmarks of learners/nn and learners/dqn: one forward + backward pass of a Q-network
// on a batch of 32, one DQN / Double DQN training step of the agent (sample 32 transitions,
// target network pass, online forward and backward, gradient clip, Adam, Polyak target and
// average), and one bare DQN update of a 3-64-64-8 network beside the same update as a plain
// Eigen loop (BM_DqnUpdate, BM_DqnUpdatePlainEigen).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <random>
#include <vector>

#include "geometry/world.h"
#include "learners/dqn/dqn_agent.h"
#include "learners/dqn/dqn_method.h"
#include "learners/nn/loss.h"
#include "learners/nn/mlp.h"
#include "learners/nn/optimizer.h"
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

// ---------------------------------------------------------------------------------------------
// One full DQN update of a 3-64-64-8 network (tanh hidden, linear output, float) on a batch of
// 64: the target network's forward pass on the next states, the online forward pass, the Huber
// loss's gradient at the taken actions, the backward pass and an Adam step. BM_DqnUpdate runs it
// through learners/nn; BM_DqnUpdatePlainEigen is the same update written as a plain loop over
// fixed-size Eigen matrices (no framework), the ceiling learners/nn is measured against
// (target: >= 0.7 of its rate); scripts/torch_dqn_update.py times it in PyTorch.

constexpr int kIn = 3, kHidden = 64, kOut = 8, kBatch = 64;
constexpr float kGamma = 0.95f;

// A batch of transitions, the same for both benchmarks.
struct DqnBatch {
  MatrixT<float> x, x_next;
  std::vector<int> action;
  std::vector<float> reward;
  std::vector<uint8_t> terminal;
};

DqnBatch MakeBatch() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  DqnBatch b;
  b.x.resize(kIn, kBatch);
  b.x_next.resize(kIn, kBatch);
  for (int i = 0; i < kBatch; ++i) {
    for (int r = 0; r < kIn; ++r) {
      b.x(r, i) = u(rng);
      b.x_next(r, i) = u(rng);
    }
    b.action.push_back(static_cast<int>(rng() % kOut));
    b.reward.push_back(u(rng));
    b.terminal.push_back(rng() % 8 == 0);
  }
  return b;
}

// The Huber (delta 1) gradient of the mean loss at the taken actions, from the target values.
template <class Next, class Q, class D>
void TdGradient(const DqnBatch& b, const Next& next, const Q& q, D* d_output) {
  d_output->setZero();
  for (int i = 0; i < kBatch; ++i) {
    const float y = b.reward[i] + (b.terminal[i] ? 0.0f : kGamma * next.col(i).maxCoeff());
    const float e = q(b.action[i], i) - y;
    (*d_output)(b.action[i], i) = std::clamp(e, -1.0f, 1.0f) / kBatch;
  }
}

planbench::learners::nn::MlpShape UpdateShape() { return {kIn, {kHidden, kHidden}, kOut}; }

// Runs `n` updates through learners/nn from `init` and returns the online parameters.
struct NnUpdate {
  Mlp<float> online{UpdateShape()}, target{UpdateShape()};
  std::unique_ptr<planbench::learners::nn::Optimizer<float>> adam;
  const planbench::learners::nn::Loss huber{LossOptions{LossOptions::Kind::kHuber, 1.0}};
  MatrixT<float> d_output{kOut, kBatch};
  explicit NnUpdate(uint64_t seed) {
    std::mt19937_64 rng(seed);
    online.Initialize(rng);
    target.Initialize(rng);
    adam = planbench::learners::nn::MakeOptimizer<float>(online.parameters().size(), {});
  }
  void Step(const DqnBatch& b) {
    const MatrixT<float>& next = target.Predict(b.x_next);
    const MatrixT<float>& q = online.Forward(b.x);
    TdGradient(b, next, q, &d_output);
    online.Backward(d_output);
    adam->Step(online.parameters(), online.gradients());
  }
};

void BM_DqnUpdate(benchmark::State& state) {
  const DqnBatch batch = MakeBatch();
  NnUpdate u(1);
  for (auto _ : state) {
    u.Step(batch);
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(u.online.parameters().data());
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DqnUpdate);

// The same network and update as fixed-size Eigen matrices over one flat parameter array in
// learners/nn's layout (per layer W column-major, then b), so the two can be compared exactly.
class PlainDqnUpdate {
 public:
  static constexpr int kW1 = kHidden * kIn, kW2 = kHidden * kHidden, kW3 = kOut * kHidden;
  static constexpr int kSize = kW1 + kHidden + kW2 + kHidden + kW3 + kOut;
  template <int R, int C>
  using M = Eigen::Matrix<float, R, C>;
  template <int R, int C>
  using View = Eigen::Map<M<R, C>>;

  PlainDqnUpdate(const float* online, const float* target) {
    std::copy(online, online + kSize, theta_.data());
    std::copy(target, target + kSize, target_.data());
    m_.setZero();
    v_.setZero();
  }

  void Step(const DqnBatch& b) {
    const M<kIn, kBatch> x = b.x, x_next = b.x_next;
    Forward(target_.data(), x_next, &h1_, &h2_, &q_next_);
    Forward(theta_.data(), x, &h1_, &h2_, &q_);
    TdGradient(b, q_next_, q_, &d_q_);
    // Backward: dW = delta a^T, db = sum of delta's columns, through tanh by 1 - a^2.
    float* g = grad_.data();
    const float* p = theta_.data();
    View<kOut, kHidden>(g + kW1 + kHidden + kW2 + kHidden).noalias() = d_q_ * h2_.transpose();
    View<kOut, 1>(g + kSize - kOut) = d_q_.rowwise().sum();
    d2_.noalias() =
        Eigen::Map<const M<kOut, kHidden>>(p + kW1 + kHidden + kW2 + kHidden).transpose() * d_q_;
    d2_.array() *= 1.0f - h2_.array().square();
    View<kHidden, kHidden>(g + kW1 + kHidden).noalias() = d2_ * h1_.transpose();
    View<kHidden, 1>(g + kW1 + kHidden + kW2) = d2_.rowwise().sum();
    d1_.noalias() = Eigen::Map<const M<kHidden, kHidden>>(p + kW1 + kHidden).transpose() * d2_;
    d1_.array() *= 1.0f - h1_.array().square();
    View<kHidden, kIn>(g).noalias() = d1_ * x.transpose();
    View<kHidden, 1>(g + kW1) = d1_.rowwise().sum();
    // Adam (lr 1e-3, 0.9, 0.999, 1e-8), the bias corrections folded as in learners/nn.
    ++t_;
    b1t_ *= 0.9;
    b2t_ *= 0.999;
    const float step = static_cast<float>(1e-3 * std::sqrt(1.0 - b2t_) / (1.0 - b1t_));
    const float eps = static_cast<float>(1e-8 * std::sqrt(1.0 - b2t_));
    m_ = 0.9f * m_ + 0.1f * grad_;
    v_ = 0.999f * v_ + 0.001f * grad_.square();
    theta_ -= step * m_ / (v_.sqrt() + eps);
  }

  const float* parameters() const { return theta_.data(); }

 private:
  static void Forward(const float* p, const M<kIn, kBatch>& x, M<kHidden, kBatch>* h1,
                      M<kHidden, kBatch>* h2, M<kOut, kBatch>* q) {
    h1->noalias() = Eigen::Map<const M<kHidden, kIn>>(p) * x;
    h1->colwise() += Eigen::Map<const M<kHidden, 1>>(p + kW1);
    *h1 = h1->array().tanh();
    h2->noalias() = Eigen::Map<const M<kHidden, kHidden>>(p + kW1 + kHidden) * *h1;
    h2->colwise() += Eigen::Map<const M<kHidden, 1>>(p + kW1 + kHidden + kW2);
    *h2 = h2->array().tanh();
    q->noalias() = Eigen::Map<const M<kOut, kHidden>>(p + kW1 + kHidden + kW2 + kHidden) * *h2;
    q->colwise() += Eigen::Map<const M<kOut, 1>>(p + kSize - kOut);
  }

  Eigen::Array<float, kSize, 1> theta_, target_, grad_, m_, v_;
  M<kHidden, kBatch> h1_, h2_, d1_, d2_;
  M<kOut, kBatch> q_, q_next_, d_q_;
  long t_ = 0;
  double b1t_ = 1.0, b2t_ = 1.0;
};

void BM_DqnUpdatePlainEigen(benchmark::State& state) {
  const DqnBatch batch = MakeBatch();
  NnUpdate nn(1);
  auto plain = std::make_unique<PlainDqnUpdate>(nn.online.parameters().data(),
                                                nn.target.parameters().data());
  // The same update: ten steps of each from the same weights agree to float rounding.
  for (int i = 0; i < 10; ++i) {
    nn.Step(batch);
    plain->Step(batch);
  }
  const Eigen::Map<const Eigen::VectorXf> a(plain->parameters(), PlainDqnUpdate::kSize);
  const double diff = (a - nn.online.parameters()).cwiseAbs().maxCoeff();
  if (diff > 1e-5) state.SkipWithError("the plain loop's update differs from learners/nn's");
  for (auto _ : state) {
    plain->Step(batch);
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(plain->parameters());
  state.counters["max_diff_vs_nn"] = diff;
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DqnUpdatePlainEigen);

}  // namespace
