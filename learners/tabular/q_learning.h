#pragma once
/// Tabular Q-learning (Watkins & Dayan 1992; the paper's baseline, Yu, Su & Liao 2020 Sec. 2.4)
/// on the lattice MDP: Q(s,a) += alpha [r + gamma max_a' Q(s',a') - Q(s,a)], with epsilon-greedy
/// or Boltzmann (Eq. 22) exploration, trained until the convergence rule of
/// learners/common/convergence.h holds, then rolled out greedily.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "geometry/method.h"
#include "learners/common/convergence.h"
#include "learners/common/exploration.h"
#include "learners/env/lattice_mdp.h"

namespace planbench::learners {

/// Options of the learner (the MDP's are LatticeMdpOptions).
struct QLearningOptions {
  double learning_rate = 1.0;  ///< alpha; 1 is exact for the deterministic lattice MDP
  double discount = 0.99;      ///< gamma
  ExplorationOptions exploration;
  long max_episode_steps =
      0;  ///< an episode is cut after this many moves; 0 = the number of valid lattice points
  /// Backward replay (Lin 1992): after each episode its transitions are updated again this many
  /// times, last to first, so that what the episode found travels back along it at once.
  int replay_sweeps = 1;
  ConvergenceOptions convergence;
  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
};

/// The greedy policy's path from the start.
struct Rollout {
  std::vector<int> states;  ///< start state first
  bool reached_goal = false;
  bool collided = false;
  bool looped = false;   ///< revisited a state (a deterministic policy then cycles forever)
  double return_ = 0.0;  ///< undiscounted sum of rewards
};

/// One training episode's account.
struct EpisodeStats {
  double return_ = 0.0;
  int steps = 0;
  bool reached_goal = false;
  bool collided = false;
};

/// The Q-learning agent on one lattice MDP. Holds the table and the run's random stream.
class QLearner {
 public:
  QLearner(const LatticeMdp& mdp, QLearningOptions options, uint64_t seed);

  /// Runs training episode `episode` (0-based: it sets the exploration schedule) from the start.
  EpisodeStats TrainEpisode(long episode);
  /// The greedy (lowest-index tie-break) rollout from the start; no learning.
  const Rollout& GreedyRollout();

  /// One Q-learning update of (s, a) from the MDP's table.
  void Update(int s, int a);

  std::vector<double>& q() { return q_; }
  const std::vector<double>& q() const { return q_; }
  long max_episode_steps() const { return max_steps_; }
  double exploration_value() const { return exploration_.value(); }

 private:
  const LatticeMdp& mdp_;
  QLearningOptions options_;
  Rng rng_;
  ExplorationPolicy exploration_;
  std::vector<double> q_;
  long max_steps_;
  Rollout rollout_;
  std::vector<std::pair<int, int>> episode_;  ///< (state, action) of the current episode
  std::vector<uint32_t> visit_stamp_;
  uint32_t stamp_ = 0;
};

/// The `q-learning` method: builds the lattice MDP from its parameters, trains (or loads a
/// table with `policy`), and returns the greedy path. Parameters are listed by `planbench list`
/// and land in the run record; Table 1's M-conditions are `actions`, `step`, `headings` and
/// `potential_field`.
class QLearningMethod : public geometry::Method {
 public:
  QLearningMethod();
  std::string name() const override { return "q-learning"; }
  geometry::Capabilities capabilities() const override;
  /// Throws geometry::ConfigError on inconsistent parameters, an unreadable `policy` file or a
  /// table of the wrong shape (the plan command turns it into exit status 2).
  geometry::MethodResult Solve(const geometry::Problem& problem, const geometry::Budget& budget,
                               uint64_t seed) override;

  /// The options the parameters currently describe (throws ConfigError when inconsistent).
  LatticeMdpOptions MdpOptions() const;
  QLearningOptions LearnerOptions() const;

 private:
  // Parameters (declared in the constructor).
  int actions_ = 4, step_ = 1, headings_ = 1;
  std::string reward_ = "progress";
  double progress_gain_ = 1.1, discrete_gain_ = 1.0;
  double goal_reward_ = 0.0, collision_penalty_ = 200.0, step_cost_ = 0.0, distance_cost_ = 1.0;
  std::string potential_field_ = "off";
  double attractive_gain_ = 1.0, repulsive_gain_ = 1.0, repulsive_range_ = 2.0;
  double field_reward_gain_ = -0.5, shaping_gain_ = 10.0, init_gain_ = 10.0, q_init_ = 0.0;
  std::string exploration_ = "epsilon-greedy", schedule_ = "exponential";
  double epsilon_start_ = 0.0, epsilon_end_ = 0.0, epsilon_decay_ = 100.0;
  double temperature_start_ = 0.1, temperature_end_ = 0.001, temperature_decay_ = 100.0;
  double learning_rate_ = 1.0, discount_ = 0.99;
  long max_episode_steps_ = 0;
  int replay_sweeps_ = 1;
  int convergence_window_ = 20;
  std::string save_, policy_;
};

/// Registry entry of `q-learning`.
geometry::MethodInfo QLearningInfo();

}  // namespace planbench::learners
