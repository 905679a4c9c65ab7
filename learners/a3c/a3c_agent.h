#pragma once
/// Asynchronous advantage actor-critic on the lattice MDP (Mnih et al. 2016, "Asynchronous
/// Methods for Deep Reinforcement Learning", Algorithm S3; the paper's Eq. 26): `workers`
/// threads, each with its own episode and random stream, compute n-step returns, advantages and
/// the gradients of the entropy-regularised policy loss and of the critic's loss on a local copy
/// of the shared networks, and apply them to the shared parameters with shared RMSProp (or Adam)
/// statistics.
///
///   R_t = r_t + gamma r_{t+1} + ... + gamma^{k-1} r_{t+k-1} + gamma^k V(s_{t+k})  (0 at a
///   terminal) actor loss  -log pi(a_t | s_t) (R_t - V(s_t)) - beta H(pi(. | s_t))           (Eq.
///   26) critic loss (R_t - V(s_t))^2 / 2
///
/// Two networks, not a shared trunk with two heads: the critic's targets span the collision
/// penalty (-30) while the logits are O(1), so through a shared trunk the critic's gradients
/// would dominate the features (Mnih et al. scale the value loss by 0.5 for this reason, which
/// is one more constant to tune); two networks need none, each has its own learning rate, and
/// the cost (a second forward pass of a ~5000-weight network) is small.
///
/// Segments (Mnih et al.'s t_max): a worker applies an update after every n_steps moves, and a
/// segment runs on across episode ends: the return is cut at each end (0 after a terminal,
/// V(s') after an episode cut at the step cap), the environment resets and the segment goes on.
/// An update per episode instead would follow nearly every move while the first episodes end
/// within a few moves, and the updates (which write the shared networks) would be most of the
/// work; 2 workers then did 0.98-1.04 times the work of 1.
///
/// Concurrency: the shared parameters and their optimiser statistics (the paper's shared
/// RMSProp by default, Adam as an option) are cut into stripes with a mutex each, or, with
/// lock_free, read and written with relaxed atomics and no lock (Hogwild; SharedNetwork,
/// learners/a3c/shared_network.h, says why either is free of data races in C++'s sense, so that
/// ThreadSanitizer reports none: scripts/test --sanitize thread). A worker computes a whole
/// segment and its gradients on its local copies without any lock, then steps the shared
/// networks stripe by stripe, copying each stripe as stepped into its local copy for the next
/// segment; two workers' steps thus proceed side by side on different stripes. The gradients are
/// asynchronous in Mnih et al.'s sense: a worker's gradient was computed on parameters that
/// other workers may have updated since its copy, and a copy may mix stripes from before and
/// after another worker's update, as Mnih et al.'s lock-free reads do.

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "geometry/problem.h"
#include "learners/a3c/shared_network.h"
#include "learners/common/lattice_learning.h"
#include "learners/common/lattice_options.h"
#include "learners/env/lattice_features.h"
#include "learners/env/lattice_mdp.h"
#include "learners/nn/mlp.h"
#include "learners/nn/optimizer.h"

namespace planbench::learners {

/// Every setting of the a3c agent itself (the MDP's, with gamma, are LatticeMdpOptions; the
/// episode cap EpisodeOptions). The defaults are the documented setting of learners/README.md.
struct A3cOptions {
  std::vector<int> hidden = {64, 64};  ///< tanh hidden layers of the actor and of the critic
  double learning_rate = 1e-3;         ///< the actor's learning rate
  double critic_learning_rate = 3e-3;  ///< the critic's learning rate
  int n_steps = 5;  ///< t_max of Mnih et al.: moves per update, across episode ends
  /// The shared optimiser of both networks (Adam: on P1 it converged in fewer episodes than
  /// RMSProp at every setting tried, learners/README.md), RMSProp's settings, and Hogwild.
  SharedOptimizerOptions::Kind optimizer = SharedOptimizerOptions::Kind::kAdam;
  double rmsprop_decay = 0.99, rmsprop_epsilon = 1e-2;
  bool lock_free = false;
  double entropy_beta = 0.2;    ///< beta of Eq. 26
  int workers = 2;              ///< threads (this machine has 2 cores)
  double max_grad_norm = 10.0;  ///< each network's gradient-norm clip (0 = none)
  /// Count-based exploration bonus (Bellemare et al. 2016's A3C+; Strehl & Littman 2008): the
  /// reward a worker learns from is r + exploration_bonus / sqrt(N(s')), N(s') the visits of
  /// the next state by all workers so far (this one included). 0 = off: plain A3C, whose
  /// sampling alone never found P1's goal (learners/README.md). The recorded returns are the
  /// MDP's rewards without it.
  double exploration_bonus = 2.0;
  FeatureOptions features;  ///< dqn's state features
  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
};

/// The n-step returns of a segment of `n` rewards: R_{n-1} = r_{n-1} + gamma `bootstrap`,
/// R_t = r_t + gamma R_{t+1}; `bootstrap` is V(s_n), 0 when the segment ended at a terminal.
void NStepReturns(const double* rewards, int n, double bootstrap, double gamma, double* returns);

/// The policy loss of one step, -log pi(a | s) `advantage` - `beta` H(pi), pi = softmax(logits)
/// (the advantage is a constant: no gradient flows into the critic through it). Writes
/// dLoss/dlogits into `d_logits` (num_actions values) and returns the loss.
double PolicyLoss(const double* logits, int num_actions, int action, double advantage, double beta,
                  double* d_logits);

/// The returns of a segment that runs on across episode ends: as NStepReturns, but where an
/// episode ended after move t (`ends[t]` nonzero) R_t = r_t + gamma `end_values[t]` (0 after a
/// terminal, V(s') after a cut) and nothing of the later moves flows back into it.
void SegmentReturns(const double* rewards, const char* ends, const double* end_values, int n,
                    double bootstrap, double gamma, double* returns);

/// The agent: the shared actor and critic, their shared optimiser statistics, and the workers.
class A3cAgent : public LatticeAgent {
 public:
  using Real = LatticeFeatures::Real;
  using Matrix = nn::MatrixT<Real>;
  using Network = nn::Mlp<Real>;

  /// gamma is the MDP's. Throws std::invalid_argument on invalid options (callers validate).
  A3cAgent(const geometry::Problem& problem, const LatticeMdp& mdp, const EpisodeOptions& episodes,
           A3cOptions options, uint64_t seed);

  /// Runs options.workers threads until `log` is done (the convergence rule, the episode
  /// budget or the time limit); each finished episode is recorded in `log` with the greedy
  /// rollout of the shared policy at that moment, one worker at a time, in the order they end.
  /// An episode cut short by the stop is not recorded. Rethrows a worker's exception.
  void Train(TrainingLog* log) override;
  /// The greedy (argmax, lowest index among ties) rollout of the shared actor. Not during Train.
  const Rollout& GreedyRollout() override;

  /// What one worker did in the last Train: for the benchmark's CPU-normalised figures.
  struct WorkerStats {
    long env_steps = 0, updates = 0;
    double cpu_s = 0.0;           ///< the thread's CPU time (user + system)
    long voluntary_switches = 0;  ///< times the thread slept: waits for a mutex, mostly
  };
  /// One entry a worker, for the last Train.
  const std::vector<WorkerStats>& worker_stats() const { return worker_stats_; }
  /// For the benchmark: each worker of the next Train stops on its own after `moves` moves
  /// (0: no such limit), so that every thread does the same work.
  void set_moves_per_worker(long moves) { moves_per_worker_ = moves; }

  /// Loads trained parameters (actor's then critic's, the networks' flat layouts).
  void LoadParameters(const std::vector<float>& actor_then_critic);
  /// The actor's then the critic's parameters, as a network file stores them.
  std::vector<float> Parameters() const;
  /// "19-64-64-4+19-64-64-1": the actor's and the critic's shapes.
  std::string NetworkShapes() const;

  const Network& actor() const { return actor_; }
  const Network& critic() const { return critic_; }
  const LatticeFeatures& features() const { return features_; }
  long max_episode_steps() const override { return max_steps_; }
  long env_steps() const { return env_steps_.load(); }
  long updates() const { return updates_.load(); }
  /// The mean entropy of the shared policy along the last recorded greedy rollout.
  double greedy_entropy() const { return greedy_entropy_; }
  /// The record's final_exploration: greedy_entropy() (a3c explores by sampling its policy).
  double exploration_value() const override { return greedy_entropy_; }

 private:
  /// A worker's buffers for one segment of up to n_steps moves.
  struct Segment {
    Segment(int features, int actions, int n)
        : x(features, n),
          d_logits(actions, n),
          d_value(1, n),
          actions(n),
          ends(n),
          rewards(n),
          end_values(n),
          returns(n),
          advantage(n) {}
    Matrix x, d_logits, d_value;
    std::vector<int> actions;
    std::vector<char> ends;  ///< an episode ended after this move
    std::vector<double> rewards, end_values, returns, advantage;
  };
  void RunWorker(int index, TrainingLog* log);
  /// The gradients of the summed losses of a segment's `t` moves (features, actions, rewards
  /// and episode ends in `seg`) on a worker's copies, bootstrapped from V(last_state) unless the
  /// last move ended an episode, clipped to max_grad_norm.
  void SegmentGradients(int t, int last_state, Network* actor, Network* critic, Segment* seg) const;
  /// The convergence rule's greedy rollout of `actor` (a worker's copy) as an episode ends,
  /// then the episode's record under the log's lock. False when training has stopped.
  bool RecordEpisode(const EpisodeStats& stats, Network& actor, GreedyRoller* roller,
                     TrainingLog* log);

  const LatticeMdp& mdp_;
  LatticeFeatures features_;
  A3cOptions options_;
  long max_steps_;
  uint64_t seed_;
  /// The networks outside Train: initial, loaded or trained parameters.
  Network actor_, critic_;
  /// Their parameters and optimiser statistics as the workers share them during Train.
  SharedNetwork shared_actor_, shared_critic_;
  /// One worker at a time records in the log (and greedy_entropy_), at every episode's end: on
  /// a cache line of their own, away from what the workers read at every move.
  alignas(64) std::mutex log_mutex_;
  double greedy_entropy_ = 0.0;
  /// Read by every worker at every move and written at most once a Train: on a cache line of
  /// their own, so that nothing written often shares it (false sharing; greedy_entropy_ did).
  alignas(64) std::atomic<bool> stop_{false};
  /// N(s), shared by the workers: relaxed atomic increments, so a count may lag another worker's
  /// visit by a few moves (which only shifts a bonus), but there is no data race.
  std::unique_ptr<std::atomic<uint32_t>[]> visits_;
  long moves_per_worker_ = 0;
  /// Totals over the workers, added up by Train after they end (each worker counts its own, so
  /// that no counter is written by several threads in the hot loop).
  alignas(64) std::atomic<long> env_steps_{0}, updates_{0};
  std::vector<WorkerStats> worker_stats_;
  GreedyRoller roller_;
};

}  // namespace planbench::learners
