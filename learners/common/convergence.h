#pragma once
/// The one convergence rule of every planbench learner (the paper never defines its
/// "convergence round"; PAPER.md asks for one explicit rule, the same for all learners).
///
/// Rule. After every training episode the learner rolls out its greedy policy from the start
/// (no exploration, no learning) and reports whether that rollout reached the goal without a
/// collision, and the rollout's signature: the sequence of discrete states it visited (for a
/// continuous learner, the sequence of lattice cells its path passes). The learner has
/// converged when K consecutive episodes (K = `window`, default 20) end with a rollout that
/// reaches the goal with the same signature.
///  - convergence episode: the first of those K episodes (episodes count from 1), i.e. the
///    number of training episodes the learner needed to reach its final greedy path;
///  - convergence time: training wall time at the end of that episode;
///  - training stops at the K-th episode, when the rule is confirmed.
/// A learner whose budget runs out first reports status timeout and how far it got (Summary()).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace planbench::learners {

/// Parameters of the rule.
struct ConvergenceOptions {
  int window = 20;  ///< K: consecutive episodes with the same goal-reaching greedy path
  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
};

/// What both forms of the rule keep of the stream of rollouts: the run under way of goal-reaching
/// rollouts that agree with its first one (where it started, in episodes and training time),
/// the longest run, and the first rollout that reached the goal.
class StableRun {
 public:
  /// Records the rollout after `episode`, `time_s` into training: whether it reached the goal
  /// and whether it agrees with the run under way (`same`, read only when one is). Returns true
  /// when it starts a new run: later rollouts must agree with this one.
  bool Observe(long episode, double time_s, bool reached_goal, bool same, int window);
  bool converged() const { return converged_; }
  /// The first episode of the run, and the training time at its end, once `window` agree.
  std::optional<long> convergence_episode() const;
  std::optional<double> convergence_time_s() const;
  int current() const { return run_; }
  int longest() const { return longest_run_; }
  long start_episode() const { return run_start_episode_; }
  std::optional<long> first_goal_episode() const { return first_goal_episode_; }

 private:
  int run_ = 0;
  int longest_run_ = 0;
  long run_start_episode_ = 0;
  double run_start_time_s_ = 0.0;
  std::optional<long> first_goal_episode_;
  bool converged_ = false;
};

/// Applies the rule to the stream of greedy rollouts, one per training episode.
class ConvergenceMonitor {
 public:
  explicit ConvergenceMonitor(ConvergenceOptions options = {}) : options_(options) {}

  /// Records the greedy rollout after training episode `episode` (1-based, increasing), which
  /// ended `time_s` seconds into training. Returns true once the rule holds (and from then on).
  bool Observe(long episode, double time_s, bool reached_goal,
               const std::vector<int64_t>& signature);

  bool converged() const { return run_.converged(); }
  /// The first episode of the K-run, once converged.
  std::optional<long> convergence_episode() const { return run_.convergence_episode(); }
  /// Training time at the end of the convergence episode, once converged.
  std::optional<double> convergence_time_s() const { return run_.convergence_time_s(); }
  /// Length of the current run of identical goal-reaching rollouts.
  int current_run() const { return run_.current(); }
  /// Longest such run seen.
  int longest_run() const { return run_.longest(); }
  /// First episode whose greedy rollout reached the goal.
  std::optional<long> first_goal_episode() const { return run_.first_goal_episode(); }
  const ConvergenceOptions& options() const { return options_; }

  /// One line for a run record: where it converged, or how far it got.
  std::string Summary() const;

 private:
  ConvergenceOptions options_;
  std::vector<int64_t> signature_;  ///< the run's first rollout's
  StableRun run_;
  long episodes_ = 0;  ///< episodes observed (the summary says how many)
};

/// The continuous form of the rule, for learners whose greedy path is a driven trajectory (no
/// two are ever identical, so "the same signature" becomes "the same length, within a
/// tolerance"). Every `eval_interval` training episodes the learner rolls its noise-free policy
/// out from the start; it has converged when K (`window`) consecutive evaluations reach the
/// goal without a collision and each one's length differs from the first of the K by less than
/// `tolerance` (relative). Convergence episode and time are those of the first of the K.
struct TrajectoryConvergenceOptions {
  int window = 5;           ///< K consecutive evaluations
  double tolerance = 0.01;  ///< relative change of the path length allowed within the K
  int eval_interval = 5;    ///< training episodes between evaluations
  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
};

/// Applies the continuous rule to the stream of evaluations.
class TrajectoryConvergenceMonitor {
 public:
  explicit TrajectoryConvergenceMonitor(TrajectoryConvergenceOptions options = {})
      : options_(options) {}
  /// Records the evaluation after training episode `episode` (1-based), `time_s` into training.
  /// Returns true once the rule holds (and from then on).
  bool Observe(long episode, double time_s, bool reached_goal, double length);
  bool converged() const { return run_.converged(); }
  std::optional<long> convergence_episode() const { return run_.convergence_episode(); }
  std::optional<double> convergence_time_s() const { return run_.convergence_time_s(); }
  int current_run() const { return run_.current(); }
  int longest_run() const { return run_.longest(); }
  std::optional<long> first_goal_episode() const { return run_.first_goal_episode(); }
  long evaluations() const { return evaluations_; }
  /// One line for a run record: where it converged, or how far it got.
  std::string Summary() const;

 private:
  TrajectoryConvergenceOptions options_;
  double run_length_ = 0.0;  ///< the run's first evaluation's
  StableRun run_;
  long evaluations_ = 0;
  long last_episode_ = 0;
};

}  // namespace planbench::learners
