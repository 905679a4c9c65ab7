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
/// setting (learners/README.md); a learner with other defaults starts from a preset
/// (ConditionPreset, NetworkLearnerPreset) in the one function that builds its options (e.g.
/// DqnDefaults).
struct LatticeLearnerOptions {
  LatticeMdpOptions mdp;
  EpisodeOptions episodes;
  ConvergenceOptions convergence;

  /// Which of the shared parameters a learner uses: it declares only those (as the geometric
  /// planners declare `range` or `batch_size` only where they apply).
  struct Uses {
    /// exploration, schedule, epsilon_* and temperature_* (a3c samples its own policy).
    bool exploration = true;
    /// q_init and field_init_gain (a3c has no Q-values to seed).
    bool q_values = true;
  };
  /// Declares the shared parameters that `uses` names onto the fields above (the names of
  /// learners/README.md). ParamSet keeps pointers to the fields: the struct must not move
  /// afterwards (it lives in a non-copyable Method).
  void Declare(method::ParamSet& params, Uses uses);
  void Declare(method::ParamSet& params) { Declare(params, Uses{}); }
  /// "" when the options, together, describe a run; otherwise what is wrong, naming the
  /// parameters (the structs' own checks, and uses of the potential field that would do
  /// nothing).
  std::string Validate() const;
};

/// The conditions of Table 1 (PAPER.md, learners/README.md): the MDP a lattice learner learns
/// on, by its actions, step, headings and potential field.
///   M1: 40x40, 4 actions, step 1      M2: 40x40, 8 actions, step 1
///   M3: 40x40, 8 actions, step 3      M4: 40x40x8 (headings 8), 4 actions, step 3
///   M5: M1 with the potential field   M6: M4 with the potential field (potential_field=on)
enum class Condition { kM1, kM2, kM3, kM4, kM5, kM6 };

/// Sets `mdp`'s actions, step, headings and field uses (off, or on = reward+init) to
/// `condition`'s; the rest of `mdp` is left as it is.
void ApplyCondition(Condition condition, LatticeMdpOptions* mdp);

/// The lattice options of a learner under `condition`: the shared defaults (q-learning's tuned
/// setting, whose MDP is M1) with the condition's MDP. q-learning takes M1; hrl-ddpg M4.
LatticeLearnerOptions ConditionPreset(Condition condition);

/// The preset of the learners with a network (dqn, ddqn, pdqn, a3c) under `condition` (M4; M6
/// for pdqn): ConditionPreset with gamma 0.95 and a collision penalty of 30 (twice the
/// discounted cost of wandering for ever, as q-learning's 200 is at gamma 0.99), which keeps
/// the values in a range a small network fits, and episodes cut at 200 moves.
LatticeLearnerOptions NetworkLearnerPreset(Condition condition);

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
