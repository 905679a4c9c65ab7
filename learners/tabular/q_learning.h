#pragma once
/// Tabular Q-learning (Watkins & Dayan 1992; the paper's baseline, Yu, Su & Liao 2020 Sec. 2.4)
/// on the lattice MDP: Q(s,a) += alpha [r + gamma max_a' Q(s',a') - Q(s,a)], with epsilon-greedy
/// or Boltzmann (Eq. 22) exploration, trained until the convergence rule of
/// learners/common/convergence.h holds, then rolled out greedily.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "learners/common/convergence.h"
#include "learners/common/exploration.h"
#include "learners/common/lattice_learning.h"
#include "learners/common/lattice_options.h"
#include "learners/env/lattice_mdp.h"
#include "method/method.h"

namespace planbench::learners {

/// Q-learning's own options (the MDP's, with the discount, are LatticeMdpOptions; exploration
/// and the episode cap EpisodeOptions).
struct QLearningOptions {
  double learning_rate = 1.0;  ///< alpha; 1 is exact for the deterministic lattice MDP
  /// Backward replay (Lin 1992): after each episode its transitions are updated again this many
  /// times, last to first, so that what the episode found travels back along it at once.
  int replay_sweeps = 1;
  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
};

/// The Q-learning agent on one lattice MDP. Holds the table and the run's random stream.
class QLearner : public LatticeLearner {
 public:
  /// gamma is the MDP's (LatticeMdpOptions::discount).
  QLearner(const LatticeMdp& mdp, const EpisodeOptions& episodes, QLearningOptions options,
           uint64_t seed);

  /// Runs training episode `episode` (0-based: it sets the exploration schedule) from the start.
  EpisodeStats TrainEpisode(long episode) override;
  /// The greedy (lowest-index tie-break) rollout from the start; no learning.
  const Rollout& GreedyRollout() override;

  /// One Q-learning update of (s, a) from the MDP's table.
  void Update(int s, int a);

  std::vector<double>& q() { return q_; }
  const std::vector<double>& q() const { return q_; }
  long max_episode_steps() const override { return max_steps_; }
  double exploration_value() const override { return exploration_.value(); }

 private:
  const LatticeMdp& mdp_;
  QLearningOptions options_;
  double discount_;
  Rng rng_;
  ExplorationPolicy exploration_;
  std::vector<double> q_;
  long max_steps_;
  GreedyRoller roller_;
  std::vector<std::pair<int, int>> episode_;  ///< (state, action) of the current episode
};

/// The whole configuration of `q-learning`: the one place its parameters and defaults live.
struct QLearningMethodOptions {
  /// The shared lattice-learner options; their defaults are this learner's tuned setting
  /// (learners/README.md).
  LatticeLearnerOptions lattice;
  QLearningOptions learner;
  std::string save;    ///< write the trained table here
  std::string policy;  ///< load the table from here instead of training
};

/// The `q-learning` method: builds the lattice MDP from its parameters, trains (or loads a
/// table with `policy`), and returns the greedy path. Parameters are listed by `planbench list`
/// and land in the run record; Table 1's M-conditions are `actions`, `step`, `headings` and
/// `potential_field`.
class QLearningMethod : public method::Method {
 public:
  QLearningMethod();
  std::string name() const override { return "q-learning"; }
  method::Capabilities capabilities() const override;
  /// The lattice options' checks, Q-learning's, and a readable `policy` table header.
  std::string Validate() const override;
  /// "" unless a `policy` table was saved for another lattice shape than the problem's.
  std::string CheckProblem(const geometry::Problem& problem) const override;
  /// Expects a valid configuration (Validate). Throws method::ConfigError when the `policy`
  /// table does not fit the problem (another shape) or cannot be read after all.
  method::MethodResult Solve(const geometry::Problem& problem, const method::Budget& budget,
                             uint64_t seed) override;

  const QLearningMethodOptions& options() const { return options_; }

 private:
  QLearningMethodOptions options_;
};

/// Registry entry of `q-learning`.
method::MethodInfo QLearningInfo();

}  // namespace planbench::learners
