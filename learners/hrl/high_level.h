#pragma once
/// The high level of `hrl-ddpg` (issue 11): SMDP Q-learning over options (Sutton, Precup &
/// Singh 1999), an option being "drive to this lattice neighbour" executed by a
/// WaypointController. The options at a lattice state are the lattice MDP's actions under the
/// M-conditions (`actions`, `step`, `headings`); their rewards and the potential field's
/// initial values are the MDP's (LatticeMdp), so that the high level learns on the lattice
/// learners' MDP, only its transitions are driven. Backup of option o from s, lasting tau:
///   Q(s, o) += alpha [r + gamma^tau max_o' Q(s', o') - Q(s, o)]   (no bootstrap at terminals)
/// with tau the option's driven time in units of one straight lattice move at full wheel
/// speed (step * spacing / max_wheel_speed), so that with a controller that drives a move
/// straight in exactly that time the SMDP is the lattice MDP, and a hop that turns first (or
/// weaves) is discounted for the time it takes.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geometry/problem.h"
#include "learners/common/exploration.h"
#include "learners/common/lattice_learning.h"
#include "learners/common/lattice_options.h"
#include "learners/env/lattice_mdp.h"
#include "learners/hrl/waypoint_controller.h"
#include "learners/tabular/q_learning.h"

namespace planbench::learners {

/// The high level's own options (the MDP, exploration and episode cap are the lattice ones).
struct HighLevelOptions {
  /// alpha of the SMDP backup and the backward replays of each episode's recorded option
  /// transitions at its end (Lin 1992), as q-learning's; the transitions are replayed, not
  /// driven again.
  QLearningOptions backup;
  /// World units: an option has arrived within this of its waypoint (the ddpg controller's
  /// training tolerance, HopTrainingOptions::tolerance).
  double waypoint_tolerance = 1.25;
  long option_max_steps = 40;  ///< control steps before an option times out
  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
};

/// How one option ended, for the high level.
enum class OptionEnd : uint8_t {
  kArrived,         ///< at its waypoint (not the goal)
  kGoal,            ///< at the goal: the episode ends
  kLatticeBlocked,  ///< the lattice move's swept check collides: not driven, the episode fails
  kCollision,       ///< the controller's next arc would collide: the episode fails
  kTimeout,         ///< option_max_steps without arriving: the episode fails
};

/// One executed option: what the SMDP backup needs and what the record counts.
struct OptionStep {
  int state = -1, option = 0;
  double reward = 0.0;
  double tau = 0.0;  ///< duration, in straight full-speed lattice moves
  int next = -1;     ///< the waypoint's lattice state; -1 when the episode failed
  OptionEnd end = OptionEnd::kArrived;
  HopResult hop;
  bool terminal() const { return end != OptionEnd::kArrived; }
};

/// The SMDP Q-learning backup of one option (the formula of the file comment): returns Q(s, o)
/// after it. `next_q` is the row of Q(s', .) (ignored when `terminal`).
double SmdpBackup(double q, double alpha, double reward, double gamma, double tau,
                  const double* next_q, int num_options, bool terminal);

/// A greedy rollout of the high level through the controller, with what it drove.
struct DrivenRollout {
  Rollout rollout;         ///< the waypoint states (start first), outcome and return
  geometry::Path path;     ///< the driven trajectory from the problem's start (when traced)
  double length = 0.0;     ///< world units driven
  long control_steps = 0;  ///< the controller's steps
  bool timed_out = false;  ///< an option timed out (rollout.collided is then set too)
};

/// SMDP Q-learning of the waypoint choice. Holds the table, the run's random stream and the
/// controller (not owned). Training episodes and greedy rollouts start at the problem's start
/// pose; a failed option ends the episode (the next one starts at the start, as in the paper).
class HighLevelLearner : public LatticeLearner {
 public:
  /// gamma is the MDP's (LatticeMdpOptions::discount); `deadline` cuts an episode or a rollout
  /// short (checked before every option).
  HighLevelLearner(const geometry::Problem& problem, const LatticeMdp& mdp,
                   const EpisodeOptions& episodes, HighLevelOptions options,
                   const WaypointController& controller, uint64_t seed, Clock::time_point deadline);

  /// An episode cut by the deadline says so (EpisodeStats::cut): it is not recorded.
  EpisodeStats TrainEpisode(long episode) override;
  /// The greedy rollout, driven, without the trajectory (the convergence rule's).
  const Rollout& GreedyRollout() override;
  double exploration_value() const override { return exploration_.value(); }

  /// The greedy rollout with its driven trajectory when `trace` (the returned path).
  const DrivenRollout& Drive(bool trace);
  /// The last greedy rollout (GreedyRollout or Drive).
  const DrivenRollout& last_rollout() const { return rollout_; }

  /// Executes option `option` from lattice state `state`, the robot at `pose`.
  OptionStep Execute(int state, int option, const geometry::Pose2& pose, geometry::Path* trace);

  /// The learning curve's greedy_length: the driven length of the last greedy rollout.
  std::optional<double> GreedyLength(const LatticeMdp& mdp, const Rollout& rollout) const override;

  std::vector<double>& q() { return q_; }
  const std::vector<double>& q() const { return q_; }
  long max_episode_steps() const override { return max_steps_; }

  /// Training counters (greedy rollouts excluded).
  long options() const { return options_run_; }
  long option_collisions() const { return option_collisions_; }
  long option_timeouts() const { return option_timeouts_; }
  long control_steps() const { return control_steps_; }

 private:
  void Update(const OptionStep& step);

  const geometry::Problem& problem_;
  const LatticeMdp& mdp_;
  HighLevelOptions options_;
  const WaypointController& controller_;
  double discount_;
  double move_seconds_;  ///< seconds of one straight full-speed lattice move: tau's unit
  Rng rng_;
  ExplorationPolicy exploration_;
  std::vector<double> q_;
  long max_steps_;
  Clock::time_point deadline_;
  std::vector<OptionStep> episode_;
  DrivenRollout rollout_;
  std::vector<uint32_t> visit_stamp_;
  uint32_t stamp_ = 0;
  long options_run_ = 0, option_collisions_ = 0, option_timeouts_ = 0, control_steps_ = 0;
};

}  // namespace planbench::learners
