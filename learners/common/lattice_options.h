#pragma once
/// The configuration every lattice learner shares (q-learning, dqn, ddqn, pdqn, and any learner
/// on the lattice MDP): the MDP of Table 1 with its rewards and potential field, the exploration
/// policy with its schedules, the episode cap and the convergence window, declared under the
/// same parameter names for every learner, so that `--set actions=8` or
/// `--set collision_penalty=50` means the same thing everywhere and lands in the record under
/// the same key. The option structs themselves are the storage: Declare points the ParamSet at
/// their fields, so there is no copy of a setting and no second default.

#include <functional>
#include <string>
#include <vector>

#include "learners/common/convergence.h"
#include "learners/common/exploration.h"
#include "learners/env/lattice_mdp.h"
#include "method/params.h"

namespace planbench::learners {

/// The time limit of a lattice learner with a network (dqn, ddqn, pdqn, a3c, hrl-ddpg) when a
/// budget gives none (MethodInfo::default_time_limit_s): they train for seconds on P1 (dqn 4.2 s,
/// ddqn 2.6 s, pdqn 0.7 s on a 2-core machine at load 12), where q-learning needs milliseconds.
constexpr double kDeepLearnerTimeLimitS = 15.0;

// The checks of ParamSet::Declare that the learners' parameters use.
using method::Above;
using method::AtLeast;
using method::IntAtLeast;
using method::IntWithin;
using method::LongAtLeast;
using method::OneOf;
using method::Within;
using method::WithinOpen;
/// lo < v <= hi, "must be in (lo, hi]": a rate that must be positive.
std::function<std::string(double)> AboveAtMost(double lo, double hi);

/// How a lattice learner's agent runs its episodes: what it needs besides the MDP (whose
/// options hold the one discount, LatticeMdpOptions::discount).
struct EpisodeOptions {
  ExplorationOptions exploration;
  long max_episode_steps = 0;  ///< an episode is cut after this many moves; 0 = valid points
  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
};

/// Everything a lattice learner shares with the others. Its defaults are q-learning's tuned
/// setting (learners/README.md); a learner with other defaults sets them in the one function
/// that builds its options (e.g. DqnDefaults).
struct LatticeLearnerOptions {
  LatticeMdpOptions mdp;
  EpisodeOptions episodes;
  ConvergenceOptions convergence;

  /// Declares every shared parameter onto the fields above (the names of learners/README.md).
  /// ParamSet keeps pointers to the fields: the struct must not move afterwards (it lives in a
  /// non-copyable Method).
  void Declare(method::ParamSet& params);
  /// "" when the options, together, describe a run; otherwise what is wrong, naming the
  /// parameters (the structs' own checks, and uses of the potential field that would do
  /// nothing).
  std::string Validate() const;
};

/// Declares `hidden`, the widths of a network's tanh hidden layers ("64,64"; "" = none), onto
/// `hidden` (the DQN family's Q-network, a3c's actor and critic).
void DeclareHiddenLayers(method::ParamSet& params, std::vector<int>* hidden,
                         const std::string& description);

/// The name potential_field writes for a combination of uses: off, on (= reward+init, the
/// paper's reading) or the uses joined by '+' (reward, shaping, init in this order).
std::string FieldUseName(const FieldUse& use);
/// Parses a potential_field value (one of FieldUseChoices()); false on any other text.
bool ParseFieldUse(const std::string& text, FieldUse* use);
/// The values potential_field accepts.
const std::vector<std::string>& FieldUseChoices();

}  // namespace planbench::learners
