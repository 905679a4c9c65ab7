#pragma once
/// Deep Q-learning on the lattice MDP: DQN (Mnih et al. 2015; the paper's Eq. 23) and, by one
/// flag, Double DQN (van Hasselt, Guez & Silver 2016; the paper's Eq. 27), as mlpack does
/// rather than as two copies. Q(s, .; theta) is an MLP (learners/nn) on the state's features
/// (lattice_features.h), trained from a replay buffer (replay_buffer.h) against a target
/// network theta^-, hard-copied every N updates or Polyak-averaged, with epsilon-greedy or
/// Boltzmann exploration on a schedule (learners/common/exploration.h).
///
///   DQN  (Eq. 23): y = r + gamma max_a' Q(s', a'; theta^-)
///   DDQN (Eq. 27): y = r + gamma Q(s', argmax_a' Q(s', a'; theta); theta^-)
///   y = r at a terminal (goal or collision); loss l(Q(s, a; theta) - y), Huber or MSE.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "geometry/problem.h"
#include "learners/common/convergence.h"
#include "learners/common/exploration.h"
#include "learners/common/lattice_learning.h"
#include "learners/common/lattice_options.h"
#include "learners/dqn/replay_buffer.h"
#include "learners/env/lattice_features.h"
#include "learners/env/lattice_mdp.h"
#include "learners/nn/loss.h"
#include "learners/nn/mlp.h"
#include "learners/nn/optimizer.h"

namespace planbench::learners {

/// Every setting of the agent itself (the MDP's, with the discount gamma, are
/// LatticeMdpOptions; exploration and the episode cap EpisodeOptions). The defaults are the
/// documented setting of learners/README.md; DqnDefaults adds the variants' lattice conditions.
struct DqnOptions {
  std::vector<int> hidden = {64, 64};  ///< tanh hidden layers
  /// Adam at 3e-3 (3x Adam's usual 1e-3: the lattice's values are learned in a few thousand
  /// steps).
  nn::OptimizerOptions optimizer{nn::OptimizerOptions::Kind::kAdam, 3e-3};
  nn::LossOptions loss;   ///< Huber, delta 1
  bool double_q = false;  ///< Eq. 27 instead of Eq. 23
  int batch_size = 32;
  int buffer_size = 20000;  ///< replay capacity, transitions
  /// Store each (state, action) once (ReplayBuffer's distinct mode: the MDP is deterministic).
  bool distinct_replay = false;
  int warmup_steps = 32;  ///< environment steps before the first update
  /// Gradient steps per environment step (the replay ratio): 0.25 = one every 4 steps (Mnih et
  /// al. 2015), 4 = four per step.
  double updates_per_step = 4.0;
  /// > 0: copy theta to theta^- every target_update gradient steps; 0: Polyak, target_tau.
  int target_update = 0;
  double target_tau = 0.01;
  double max_grad_norm = 10.0;  ///< global gradient-norm clip (0 = none)
  /// Count-based optimism, after R-max (Brafman & Tennenholtz 2002): a pair (s, a) tried fewer
  /// than optimism_visits times is "unknown" and worth the MDP's initial value Q0(s, a)
  /// (LatticeMdp::InitialQ: q_init, or the potential field's seeded values with
  /// potential_field init), both when the agent acts (so it tries what it has not) and in the
  /// bootstrap,
  ///   y = r + gamma max_a' Q^(s', a'),  Q^(s', a') = Q0(s', a') if N(s', a') < m, else
  ///                                                  Q(s', a'; theta^-),
  /// so the value of an unexplored region travels back to the states that lead to it. The
  /// lattice MDP is deterministic, so one visit (m = 1) tells a pair's reward and next state
  /// exactly. This is q-learning's table initialisation carried over: its zeros are optimistic
  /// (learners/README.md) and its field-seeded values are the paper's "influence value".
  /// With epsilon-greedy alone (epsilon 1 -> 0.01) some seeds never find P1's goal within 30 s
  /// (learners/README.md). The network only ever fits known pairs; the greedy rollouts use it
  /// alone. 0 = off.
  int optimism_visits = 1;
  /// > 0: an unknown pair is worth min(Q0, Q(s, a) + optimism_margin), Q the network's own
  /// estimate, so that what the network has generalised (a ray that says "wall ahead") spares
  /// the agent from trying every colliding move once; 0 = off (Q0 alone, R-max). Fewer episodes,
  /// sometimes longer paths (learners/README.md).
  double optimism_margin = 0.0;
  /// Start the network at Q = 0 everywhere (output layer zeroed), like q-learning's table;
  /// otherwise Glorot's random outputs can rank a known pair above an unknown one.
  bool zero_output_init = true;
  /// The greedy rollouts (the convergence rule's and the returned path's) take the lowest-index
  /// action among those within greedy_tolerance of the best value: q-learning's "lowest index
  /// among ties", with ties up to the network's resolution, so that two equally short paths
  /// (a lattice has many) do not trade places with every update. 0 = exact ties only.
  double greedy_tolerance = 0.0;
  /// The greedy rollouts use a Polyak-Ruppert average of the online weights (Polyak &
  /// Juditsky 1992), theta_avg <- eval_tau theta + (1 - eval_tau) theta_avg per update, which
  /// averages out the updates' noise; 0 = the online network itself. Training is unchanged.
  double eval_tau = 1e-3;
  /// The greedy rollouts value an untried pair as training does (Q0, or its cap), as
  /// q-learning's table holds Q0 until a pair is tried; otherwise the network's extrapolation
  /// for a pair it never fitted decides. Off after LoadParameters (no visit counts).
  bool greedy_optimism = true;
  FeatureOptions features;
  /// Pre-training on the MDP's initial Q-values (the potential field's "influence value" when
  /// its init use is on): full-batch regression on every reachable (state, action), MSE, until
  /// the mean squared error is below pretrain_goal or pretrain_epochs have passed (the paper's
  /// BPNN: up to 1000 epochs, goal 1e-4). 0 epochs = off.
  int pretrain_epochs = 200;
  double pretrain_goal = 1e-4;
  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
};

/// The agent on one lattice MDP: two networks, the replay buffer, the run's random stream.
class DqnAgent : public LatticeLearner {
 public:
  using Real = LatticeFeatures::Real;
  using Matrix = nn::MatrixT<Real>;
  using Network = nn::Mlp<Real>;

  /// gamma is the MDP's (LatticeMdpOptions::discount). Throws std::invalid_argument on invalid
  /// options (callers validate first).
  DqnAgent(const geometry::Problem& problem, const LatticeMdp& mdp, const EpisodeOptions& episodes,
           DqnOptions options, uint64_t seed);

  /// One episode from the start: act, store, and (after the warm-up) take updates_per_step
  /// gradient steps per move.
  EpisodeStats TrainEpisode(long episode) override;
  /// The greedy rollout of greedy_network() (lowest index among ties, see greedy_tolerance).
  const Rollout& GreedyRollout() override;
  double exploration_value() const override { return exploration_.value(); }

  /// Stores a transition in the replay buffer and counts a visit of (state, action).
  void Remember(const Experience& e);
  /// One gradient step on a batch sampled from the replay buffer (not empty); returns the
  /// batch's mean loss before the step.
  double TrainStep();
  /// Fits the online network to the MDP's initial Q-values (see DqnOptions::pretrain_epochs)
  /// and copies it to the target; returns the final mean squared error. Stops early (after the
  /// epoch that passes it) at `deadline`, so that pre-training stays inside the run's budget.
  double Pretrain(int epochs, double goal, Clock::time_point deadline = Clock::time_point::max());

  /// The parameters of the network the greedy rollouts use (the average, or the online one).
  const Network& greedy_network() const { return options_.eval_tau > 0 ? average_ : online_; }
  /// Loads trained parameters into every network (online, target, average): the agent then
  /// acts as the one that was saved.
  void LoadParameters(const nn::VectorT<Real>& parameters);

  /// Q(s, .; theta) of the online network, num_actions values.
  void QValues(int state, double* q);
  /// The values the greedy rollouts use: the averaged network's, or the online one's.
  void GreedyValues(int state, double* q);

  /// The online network theta and the target network theta^- (writable for tests and for
  /// loading trained weights).
  const Network& online() const { return online_; }
  Network& online() { return online_; }
  const Network& target() const { return target_; }
  Network& target() { return target_; }
  const LatticeFeatures& features() const { return features_; }
  const ReplayBuffer& replay() const { return replay_; }
  long env_steps() const { return env_steps_; }
  /// Q0(s, a), the value of an unknown pair.
  double InitialValue(int state, int action) const {
    return initial_q_[static_cast<size_t>(state) * mdp_.num_actions() + action];
  }
  /// The value of an unknown pair: Q0, capped at the network's estimate plus
  /// optimism_margin when that is on.
  Real Optimistic(int state, int action, Real estimate) const {
    const Real q0 = static_cast<Real>(InitialValue(state, action));
    if (options_.optimism_margin <= 0) return q0;
    const Real cap = estimate + static_cast<Real>(options_.optimism_margin);
    return cap < q0 ? cap : q0;
  }
  /// Whether (s, a) is unknown to the optimism rule (tried fewer than optimism_visits times).
  bool Unknown(int state, int action) const {
    return visits(state, action) < static_cast<uint32_t>(options_.optimism_visits);
  }
  /// Training visits of (s, a).
  uint32_t visits(int state, int action) const {
    return counts_[static_cast<size_t>(state) * mdp_.num_actions() + action];
  }
  long gradient_steps() const { return gradient_steps_; }
  long max_episode_steps() const override { return max_steps_; }
  /// Mean loss of the last 100 gradient steps (0 before any).
  double recent_loss() const;
  const DqnOptions& options() const { return options_; }

 private:
  void UpdateTarget();

  const LatticeMdp& mdp_;
  DqnOptions options_;
  double discount_;
  Rng rng_;
  ExplorationPolicy exploration_;
  LatticeFeatures features_;
  Network online_, target_, average_;
  std::unique_ptr<nn::Optimizer<Real>> optimizer_;
  nn::Loss loss_;
  ReplayBuffer replay_;
  long max_steps_;
  long env_steps_ = 0, gradient_steps_ = 0;
  double update_credit_ = 0.0;
  GreedyRoller roller_;
  std::vector<uint32_t> counts_;   ///< N(s, a), training visits
  std::vector<double> initial_q_;  ///< Q0(s, a), the value of an unknown pair
  bool counts_valid_ = true;       ///< false once parameters were loaded instead of trained
  // Scratch of TrainStep, kept to avoid allocations.
  std::vector<uint32_t> batch_;
  Matrix x_, x_next_, d_output_;
  std::vector<double> losses_;
  size_t loss_next_ = 0;
};

}  // namespace planbench::learners
