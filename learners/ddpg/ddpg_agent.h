#pragma once
/// Deep deterministic policy gradient (Lillicrap et al. 2016, "Continuous control with deep
/// reinforcement learning") on the differential-drive environment, with the refinements of TD3
/// (Fujimoto, van Hoof & Meger 2018, "Addressing function approximation error in actor-critic
/// methods") as options: twin critics with the minimum target, target-policy smoothing and a
/// delayed actor update. The networks are learners/nn's Mlp (tanh hidden layers), in float.

#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "learners/common/continuous_log.h"
#include "learners/common/convergence.h"
#include "learners/common/exploration.h"
#include "learners/common/replay_ring.h"
#include "learners/common/schedule.h"
#include "learners/env/drive_env.h"
#include "learners/nn/mlp.h"
#include "learners/nn/optimizer.h"
#include "method/params.h"

namespace planbench::learners {

/// Exploration noise added to the actor's action while training.
enum class NoiseKind { kGaussian, kOrnsteinUhlenbeck };

/// Every setting of `ddpg`, with its defaults: the environment's, the agent's, the
/// convergence rule's and the policy files'. The one place they live (DdpgMethod declares
/// its parameters onto these fields).
struct DdpgOptions {
  DriveEnvOptions env;
  std::vector<int> hidden{64, 64};     ///< hidden widths of actor and critic (tanh)
  double actor_learning_rate = 1e-3;   ///< Adam
  double critic_learning_rate = 1e-3;  ///< Adam
  int batch_size = 64;
  long buffer_size = 200000;       ///< replay ring, transitions
  long warmup_steps = 1000;        ///< uniform random actions before the first update
  double updates_per_step = 1.0;   ///< gradient steps per environment step
  double target_tau = 0.005;       ///< Polyak rate of the target networks per update
  bool twin_critics = true;        ///< TD3: two critics, the target takes their minimum
  bool target_smoothing = true;    ///< TD3: clipped Gaussian noise on the target action
  double target_noise = 0.2;       ///< its standard deviation (actions in [-1, 1])
  double target_noise_clip = 0.5;  ///< and its clip
  int policy_delay = 2;            ///< TD3: actor and targets updated every N critic updates
  double max_grad_norm = 0.0;      ///< clip each network's gradient norm (0 = off)
  NoiseKind noise = NoiseKind::kGaussian;
  /// Standard deviation of the exploration noise (actions in [-1, 1]) over environment steps
  /// after the warm-up (episodes vary from 1 step to max_episode_steps, so steps are the
  /// clock of experience).
  Schedule noise_sigma{Schedule::Shape::kExponential, 0.3, 0.05, 20000.0};
  double ou_theta = 0.15;  ///< Ornstein-Uhlenbeck mean reversion per step
  /// Evaluation rollouts (the convergence rule's and the returned path) drive the target actor,
  /// a Polyak average of the online one (steadier: the rule asks for a steady length), or the
  /// online actor itself.
  bool eval_target_actor = true;
  TrajectoryConvergenceOptions convergence;
  std::string save;    ///< write actor and critics here after training
  std::string policy;  ///< load them from here and drive without training
  /// Returns "" when valid, else the bad field (parameter name) and why.
  std::string Validate() const;
};

/// A noise-free rollout of the actor from the start.
struct DriveRollout {
  geometry::Path path;  ///< the driven trajectory (start first), DriveEnv's trace
  bool reached_goal = false;
  bool collided = false;
  double return_ = 0.0;
  long steps = 0;
  double length = 0.0;  ///< sum of the path's segment lengths
  geometry::Pose2 end;  ///< where it ended (before the return to the start on a collision)
};

/// The policy-gradient objective J = -mean_j Q(s_j, tanh(actor(s_j))) of a batch of states
/// (columns) and its gradient with respect to the actor's parameters, written into
/// actor.gradients(): dJ/dtheta = -mean dQ/da * da/dtheta, the critic's gradient with respect
/// to its action input backpropagated through tanh and the actor (Silver et al. 2014). The
/// critic's input is the state stacked over the action; its gradients() are overwritten.
/// Returns J.
template <typename Scalar>
double ActorObjectiveGradient(nn::Mlp<Scalar>& actor, nn::Mlp<Scalar>& critic,
                              const Eigen::Ref<const nn::MatrixT<Scalar>>& states);

/// The agent: actor, critic(s), their targets and optimisers, the replay ring and the noise.
class DdpgAgent {
 public:
  using Matrix = nn::MatrixT<float>;
  using Vector = nn::VectorT<float>;

  /// Networks sized for `env`'s observation; every random stream from `seed`.
  DdpgAgent(DriveEnv& env, const DdpgOptions& options, uint64_t seed);

  /// Trains and rolls out on `env` from now on (another scene, another hop): the networks and
  /// the replay ring are kept, so one agent learns across environments. Its observation size
  /// must be this agent's; throws std::invalid_argument otherwise.
  void set_env(DriveEnv& env);
  DriveEnv& env() { return *env_; }

  /// Runs training episode `episode` (0-based) from the start:
  /// noisy actions, stores transitions, updates. Stops early once `deadline` has passed.
  DriveEpisode TrainEpisode(long episode, std::chrono::steady_clock::time_point deadline);
  /// The noise-free rollout from the start (no learning) of the evaluation actor (the target
  /// actor with eval_target_actor, else the online one), with its trajectory.
  DriveRollout Rollout();
  /// One gradient step of the critic(s) (and, every policy_delay, of the actor and the
  /// targets) on a minibatch from the replay ring. Needs at least one stored transition.
  void Update();
  /// Stores one transition.
  void Store(const float* obs, const double action[2], double reward, const float* next,
             bool terminal);

  /// The online actor's deterministic action in [-1, 1]^2 for one observation.
  void Act(const float* obs, double action[2]) { ActWith(actor_, obs, action); }
  /// The evaluation actor's.
  void ActForEvaluation(const float* obs, double action[2]) {
    ActWith(options_.eval_target_actor ? actor_target_ : actor_, obs, action);
  }

  nn::Mlp<float>& actor() { return actor_; }
  /// The actor that evaluation rollouts drive (what a policy file stores).
  const nn::Mlp<float>& evaluation_actor() const {
    return options_.eval_target_actor ? actor_target_ : actor_;
  }
  nn::Mlp<float>& critic(int k) { return k == 0 ? critic1_ : critic2_; }
  const nn::Mlp<float>& actor() const { return actor_; }
  const nn::Mlp<float>& critic(int k) const { return k == 0 ? critic1_ : critic2_; }
  /// Sets the networks' parameters (and their targets) from saved vectors.
  void LoadParameters(const Vector& actor, const Vector& critic1, const Vector& critic2);
  long env_steps() const { return env_steps_; }
  long gradient_steps() const { return gradient_steps_; }
  long stored() const { return replay_.size(); }
  double recent_critic_loss() const { return critic_loss_; }
  double noise_sigma() const { return sigma_; }

 private:
  double Gaussian();
  void ActWith(nn::Mlp<float>& actor, const float* obs, double action[2]);

  DriveEnv* env_;
  DdpgOptions options_;
  int obs_;
  Rng rng_;
  nn::Mlp<float> actor_, actor_target_, critic1_, critic1_target_, critic2_, critic2_target_;
  std::unique_ptr<nn::Optimizer<float>> actor_opt_, critic1_opt_, critic2_opt_;
  ContinuousReplay replay_;
  long env_steps_ = 0, gradient_steps_ = 0, critic_updates_ = 0;
  double update_credit_ = 0.0;
  double sigma_ = 0.0;
  double ou_[2] = {0.0, 0.0};
  double critic_loss_ = 0.0;
  // Scratch of Update.
  Matrix s_, s2_, a_, sa_, s2a2_, y_, d_, act_in_;
  Vector r_, term_;
  std::vector<float> obs_now_, obs_next_;
};

}  // namespace planbench::learners
