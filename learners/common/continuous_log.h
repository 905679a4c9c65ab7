#pragma once
/// The bookkeeping of a continuous learner's episode loop (ddpg's Solve and Train, the hop
/// controller's trainer), the counterpart of TrainingLog (lattice_learning.h) for driven
/// episodes: as Stable-Baselines3's OffPolicyAlgorithm runs every off-policy algorithm's loop
/// (count the episodes, stop at the budget, log), each learner only says what an episode and an
/// evaluation are. It owns the budget's stop (episodes, deadline), the episode counters, the
/// learning curve, the continuous convergence rule on the noise-free evaluations and the keys of
/// the result they fill; the learner adds what is its own (ddpg: env_steps, gradient_steps,
/// final_noise_sigma, recent_critic_loss).

#include <optional>
#include <vector>

#include "learners/common/convergence.h"
#include "method/method.h"
#include "method/stopwatch.h"

namespace planbench::learners {

/// One driven training episode's account.
struct DriveEpisode {
  double return_ = 0.0;
  long steps = 0;
  bool reached_goal = false;
  bool collided = false;
};

/// The loop's log. Training starts at construction. Not thread-safe.
class ContinuousTrainingLog {
 public:
  /// Stops after `max_episodes` recorded episodes, at `deadline`, or once the rule of
  /// `convergence` holds; an evaluation is due every convergence.eval_interval episodes. With
  /// `record_curve` off no learning curve is kept (the hop trainer's hundreds of thousands of
  /// hops, which no record shows).
  ContinuousTrainingLog(const TrajectoryConvergenceOptions& convergence, long max_episodes,
                        method::Clock::time_point deadline, bool record_curve = true);
  /// Whether training must stop: the rule held, max_episodes were recorded or the deadline
  /// passed.
  bool Done() const;
  /// Seconds since training started.
  double Elapsed() const { return method::SecondsSince(t_train_); }
  /// Records a finished training episode (numbered from 1 in the order of the calls) that ended
  /// `time_s` into training; returns whether an evaluation is due after it.
  bool Record(const DriveEpisode& stats, double time_s);
  /// Records the noise-free evaluation after the latest episode: its greedy length goes to that
  /// episode's sample and the following ones' until the next evaluation (none when it misses
  /// the goal). Returns whether the rule holds.
  bool Evaluate(bool reached_goal, double length);
  bool converged() const { return monitor_.converged(); }
  long episodes() const { return episodes_; }

  /// Fills a Solve's result: learning_curve, convergence_episodes / convergence_time_s (when
  /// converged), note (the rule's summary) and extra episodes, train_s, goal_episodes,
  /// collision_episodes, evaluations, longest_stable_run and first_goal_episode.
  void Finish(method::MethodResult* result) const;
  /// Fills a Train's result (which evaluates per problem, not through this log): episodes,
  /// learning_curve and extra goal_episodes and collision_episodes.
  void Finish(method::TrainingResult* result) const;

 private:
  const long max_episodes_, eval_interval_;
  const method::Clock::time_point deadline_, t_train_;
  const bool record_curve_;
  TrajectoryConvergenceMonitor monitor_;
  std::vector<method::EpisodeSample> curve_;
  std::optional<double> greedy_length_;
  double last_time_s_ = 0.0;
  long episodes_ = 0, goals_ = 0, collisions_ = 0;
};

}  // namespace planbench::learners
