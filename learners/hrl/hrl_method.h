#pragma once
/// The `hrl-ddpg` method (issue 11; the paper's "DDPG based on neural networks and hierarchical
/// reinforcement learning", Yu, Su & Liao 2020): a high level that learns by SMDP Q-learning
/// which lattice neighbour to drive to next (high_level.h), and a low level that drives there
/// with wheel speeds (WaypointController: the goal-conditioned ddpg controller, or the scripted
/// turn-then-drive one). Returns the driven trajectory of the greedy rollout.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "learners/common/lattice_options.h"
#include "learners/hrl/high_level.h"
#include "learners/hrl/waypoint_controller.h"
#include "method/method.h"

namespace planbench::learners {

/// Which low level executes the options.
enum class LowLevel {
  kDdpg,      ///< the goal-conditioned ddpg controller (learners/hrl/hop_controller.h)
  kScripted,  ///< turn in place, then drive straight (scripted_controller.h): the ablation
};

/// The whole configuration of `hrl-ddpg`: the one place its parameters and defaults live.
struct HrlDdpgMethodOptions {
  /// The lattice learners' shared parameters: the M-conditions, rewards, potential field,
  /// exploration, episode cap, convergence window (HrlDdpgDefaults: M4, as dqn).
  LatticeLearnerOptions lattice;
  HighLevelOptions high;  ///< the SMDP backup, replay, option tolerance and time-out
  LowLevel low_level = LowLevel::kDdpg;
  /// low_level=ddpg: builtin (embedded in the binary) | train (train one first, counted in the
  /// run's time) | a controller FILE.
  std::string controller = "builtin";
  double scripted_dt = 0.5;  ///< low_level=scripted: seconds of a control step
  std::string save;          ///< write the high level's trained Q-table here
  std::string policy;        ///< load the high level's Q-table from here instead of training
};

/// hrl-ddpg's defaults, in one place: dqn's M-conditions (ConditionPreset under M4: actions 4,
/// step 3, headings 8, no potential field); q-learning's tuned rewards and exploration (the high
/// level is a table); gamma 0.997 per unit of an option's duration (about q-learning's 0.99 per
/// move over the hops that turn first, learners/README.md); episodes cut at 200 options, because
/// every option is driven.
HrlDdpgMethodOptions HrlDdpgDefaults();

/// hrl-ddpg as a planbench Method.
class HrlDdpgMethod : public method::Method {
 public:
  HrlDdpgMethod();
  std::string name() const override { return "hrl-ddpg"; }
  method::Capabilities capabilities() const override;
  /// The lattice options' and the high level's checks; `controller` other than builtin with
  /// the scripted low level; an unreadable `policy` table. No side effects (a controller FILE
  /// is read when the parameter is set).
  std::string Validate() const override;
  /// "" unless a `policy` table was saved for another lattice shape, scene or goal than the
  /// problem's (the controller is checked when `controller` is set).
  std::string CheckProblem(const geometry::Problem& problem) const override;
  /// Expects a valid configuration. Throws method::ConfigError when the `policy` table was
  /// saved for another scene, goal or shape.
  method::MethodResult Solve(const geometry::Problem& problem, const method::Budget& budget,
                             uint64_t seed) override;
  /// Trains the low level, the hop controller, on hops in the free space of `problems` (an
  /// experiment's train scenes; TrainHopController with its defaults, at most
  /// budget.max_episodes hops within budget.time_limit_s, from `seed`) and writes it to
  /// `save_path` as a controller file. kExact when its held-out success rate (generated scenes
  /// 101-104, never the experiment's) reached the threshold, kTimeout when the budget came first
  /// (the best evaluated controller is saved). The high level is not trained: a table of one
  /// scene and goal, it learns on each test scene in Solve (what transfers is the low level).
  /// Only with low_level=ddpg (capabilities().transfers).
  method::TrainingResult Train(const std::vector<const geometry::Problem*>& problems,
                               const method::Budget& budget, uint64_t seed,
                               const std::string& save_path) override;
  /// What Train saves is a controller (`controller=FILE`).
  std::string policy_parameter() const override { return "controller"; }

  const HrlDdpgMethodOptions& options() const { return options_; }

 private:
  class Parts;  // one Solve's agent, controller and table (lattice_driver.h)

  /// The low level of a run, and the seconds spent training it (0 unless controller=train);
  /// none when training it failed (`note` says why).
  std::shared_ptr<const WaypointController> MakeController(uint64_t seed,
                                                           Clock::time_point deadline,
                                                           double* train_s, std::string* note);

  HrlDdpgMethodOptions options_;
  /// The FILE controller, read when `controller` is set, or the builtin one, read at the first
  /// run; shared by the runs: Drive is const and keeps no state.
  std::shared_ptr<const WaypointController> controller_;
};

/// Registry entry of `hrl-ddpg`.
method::MethodInfo HrlDdpgInfo();

}  // namespace planbench::learners
