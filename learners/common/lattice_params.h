#pragma once
/// The parameters every lattice learner declares under the same names (q-learning, dqn, ddqn,
/// pdqn): the lattice MDP of Table 1 with its rewards and potential field, the exploration
/// policy with its schedules, the discount, the episode cap and the convergence window. One
/// declaration, so that `--set actions=8` or `--set collision_penalty=50` means the same thing
/// for every learner and lands in the record under the same key.

#include <functional>
#include <string>
#include <vector>

#include "geometry/params.h"
#include "learners/common/convergence.h"
#include "learners/common/exploration.h"
#include "learners/env/lattice_mdp.h"

namespace planbench::learners {

using geometry::AtLeast;
using geometry::OneOf;
using geometry::Within;

/// Parses a potential_field value: "off", "on" (= reward+init, the paper's reading) or a
/// '+'-joined combination of reward, shaping and init.
FieldUse ParseFieldUse(const std::string& text);
/// The values potential_field accepts.
const std::vector<std::string>& FieldUseChoices();

/// The shared parameters and their storage. A method holds one as a member, sets the defaults it
/// wants in the fields, then calls Declare in its constructor (ParamSet keeps pointers to the
/// fields, so the method must not be copied or moved afterwards; methods live in unique_ptrs).
struct LatticeLearnerParams {
  // The M-conditions of Table 1.
  int actions = 4, step = 1, headings = 1;
  std::string potential_field = "off";
  // Rewards (RewardOptions).
  std::string reward = "progress";
  double progress_gain = 1.1, discrete_gain = 1.0;
  double goal_reward = 0.0, collision_penalty = 200.0, step_cost = 0.0, distance_cost = 1.0;
  // The potential field.
  double attractive_gain = 1.0, repulsive_gain = 1.0, repulsive_range = 2.0;
  double field_reward_gain = -0.5, shaping_gain = 10.0, init_gain = 10.0, q_init = 0.0;
  // Exploration.
  std::string exploration = "epsilon-greedy", schedule = "exponential";
  double epsilon_start = 0.0, epsilon_end = 0.0, epsilon_decay = 100.0;
  double temperature_start = 0.1, temperature_end = 0.001, temperature_decay = 100.0;
  // The learning problem.
  double discount = 0.99;
  long max_episode_steps = 0;
  int convergence_window = 20;

  /// Registers every field above in `params`.
  void Declare(geometry::ParamSet& params);
  /// The MDP the fields describe; throws geometry::ConfigError naming `method` when inconsistent.
  LatticeMdpOptions MdpOptions(const std::string& method) const;
  /// The exploration policy and its schedules.
  ExplorationOptions Exploration() const;
  /// The convergence rule.
  ConvergenceOptions Convergence() const;
};

}  // namespace planbench::learners
