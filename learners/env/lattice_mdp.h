#pragma once
/// The lattice MDP of the paper's grid learners (Yu, Su & Liao 2020, Sec. 2.3 and Table 1):
/// states are the valid lattice points (40 x 40 in P1), optionally times 8 headings; actions
/// are compass moves of `step` lattice units; a move that collides fails the episode. Every
/// transition and reward is precomputed into one table, so a step is a single look-up.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "geometry/pose.h"
#include "geometry/problem.h"
#include "learners/env/potential_field.h"
#include "maps/lattice.h"

namespace planbench::learners {

/// The base reward term, selectable as in the paper's Eq. 16-17.
enum class BaseReward {
  kSparse,    ///< no base term: only goal reward, collision penalty and step cost
  kDiscrete,  ///< Eq. 17: +1 for the state's best action, -1 for its worst, 0 otherwise
  kProgress,  ///< Eq. 16, continuous: progress toward the goal, in lattice units
};

/// Name of a base reward ("sparse", "discrete", "progress").
const char* ToString(BaseReward reward);

/// The reward of one transition is the sum of the enabled terms below (and the field terms of
/// LatticeMdpOptions). Progress is the decrease of the Euclidean distance to the goal and
/// distance is the length moved, both in units of the MDP's longest move (step, times sqrt 2
/// when diagonal moves exist), so one set of gains serves every action set.
///  - With progress_gain <= distance_cost, zero initial Q-values are optimistic (Q0 = 0 >= Q*:
///    the progress never promises more than the remaining moves cost), which is what makes the
///    greedy learner explore systematically (Sutton & Barto, Sec. 2.6). Our default 1.1 is
///    slightly greedier than that bound: fewer episodes, paths still near the shortest.
///  - "Best" and "worst" in Eq. 17 rank a state's actions by that progress; colliding actions
///    rank worst of all.
///  - The collision penalty (200) is twice the discounted cost of wandering for ever at one
///    longest move a step (1 / (1 - gamma) = 100 with gamma = 0.99), so a learned crash is
///    never preferred to going on.
///  - The goal ends the costs (goal_reward 0), so returns are negative, as the paper's are.
struct RewardOptions {
  BaseReward base = BaseReward::kProgress;
  double progress_gain = 1.1;        ///< Eq. 16: reward per longest-move of progress
  double discrete_gain = 1.0;        ///< Eq. 17: the magnitude of the +1 / -1
  double goal_reward = 0.0;          ///< added on the move that reaches the goal region
  double collision_penalty = 200.0;  ///< subtracted on a move that collides
  double step_cost = 0.0;            ///< subtracted on every move
  double distance_cost = 1.0;        ///< subtracted per longest-move of distance moved
  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
};

/// The three uses of the potential field U of Eq. 24-25, each independent and combinable.
struct FieldUse {
  bool reward =
      false;  ///< the paper's literal Eq. 25: r += j U(X'), X' the position after the move
  bool shaping = false;  ///< potential-based shaping (Ng et al. 1999): r += gamma Phi(s') - Phi(s)
  bool init = false;  ///< initial Q(s, a) = -init_gain U(landing point of a): the "influence value"
};

/// Everything that defines one lattice MDP (Table 1's M-conditions are the first three).
struct LatticeMdpOptions {
  int actions = 4;   ///< 4 or 8 (see LatticeMdp for the sets)
  int step = 1;      ///< lattice units per move (the paper's action step, 1 or 3)
  int headings = 1;  ///< 1 (state = lattice point) or 8 (state = lattice point x heading)
  RewardOptions reward;
  PotentialFieldOptions field;
  FieldUse field_use;
  double field_reward_gain = -0.5;  ///< j of Eq. 25 (negative: the bowl attracts)
  double shaping_gain = 10.0;       ///< Phi(s) = -shaping_gain U(X(s)); Phi(terminal) = 0
  double init_gain = 10.0;          ///< Q0(s, a) = q_init - init_gain U(landing point)
  double q_init = 0.0;              ///< constant part of the initial Q-values
  double discount = 0.99;           ///< gamma, used by the shaping term
  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
};

/// The lattice MDP on maps::Lattice (one Lattice per step size, its swept move table).
///
/// Action sets. Without headings the actions are absolute compass moves: 4 = E, N, W, S and
/// 8 = E, NE, N, ..., SE (Lattice direction order). With 8 headings the actions are relative to
/// the heading, which is how we read the paper's "adjusting the direction of the action set"
/// (M4): 4 = {forward, forward-left 45 deg, forward-right 45 deg, reverse}, 8 = {forward, +-45,
/// +-90, +-135, reverse}. The move goes in the new heading and the robot keeps it, so with the
/// 4-set a path can only bend by 45 degrees a step (no right angles, the paper's point), and the
/// explicit reverse (a U-turn, 180 deg) lets the robot leave a dead end or its start heading.
///
/// Termination: a move whose swept disc collides (or leaves the bounds) fails the episode; the
/// robot is returned to the start by the next episode. A move that passes through the goal
/// region ends there (Lattice::Move), and the episode ends with the goal reward.
class LatticeMdp {
 public:
  enum Outcome : uint8_t { kMoved = 0, kGoal = 1, kCollision = 2 };
  /// One table entry: the reward, the next state (-1 after a collision) and the outcome.
  struct Transition {
    double reward;
    int32_t next;
    uint8_t outcome;
  };

  /// Builds the lattice for options.step and every table. Throws std::invalid_argument on
  /// invalid options (callers validate first).
  LatticeMdp(const geometry::Problem& problem, LatticeMdpOptions options);

  /// The environment step: one table look-up.
  const Transition& Step(int state, int action) const {
    return table_[static_cast<size_t>(state) * num_actions_ + action];
  }

  /// Rows of the tables: lattice cells x headings (invalid cells are rows never reached).
  int num_states() const { return num_states_; }
  int num_actions() const { return num_actions_; }
  int headings() const { return options_.headings; }
  /// States the robot can occupy: valid lattice points x headings.
  int num_valid_states() const { return lattice_.num_states() * options_.headings; }
  /// The start state, or -1 when no lattice point is near enough to the start.
  int start_state() const { return start_state_; }
  bool IsGoal(int state) const { return lattice_.IsGoal(Cell(state)); }
  bool IsValid(int state) const { return lattice_.IsState(Cell(state)); }

  int Cell(int state) const { return state / options_.headings; }
  int Heading(int state) const { return state % options_.headings; }
  int State(int cell, int heading) const { return cell * options_.headings + heading; }
  /// The compass direction (Lattice order) in which `action` moves from `state`.
  int MoveDirection(int state, int action) const;
  /// The heading after `action` from `state` (0 without headings).
  int NextHeading(int state, int action) const;
  /// The state's lattice point, with its heading (k pi/4) or 0 without headings.
  geometry::Pose2 StatePose(int state) const;

  /// Whether some sequence of actions takes the start to the goal (breadth-first search over the
  /// table). With step k the robot only ever stands on lattice points congruent to the start
  /// modulo k (or on a goal point it passes), so a corridor off that sub-lattice can cut it off.
  bool GoalReachable() const;
  /// Fewest moves from the start to the goal, or -1 when unreachable.
  int ShortestMoves() const;

  /// U(X) at the state's lattice point (the field of the options, whether used or not).
  double Potential(int state) const;
  /// The initial Q-table, num_states() x num_actions(), row-major.
  std::vector<double> InitialQ() const;

  const maps::Lattice& lattice() const { return lattice_; }
  const LatticeMdpOptions& options() const { return options_; }
  const PotentialField& field() const { return field_; }

 private:
  void BuildTables(const geometry::Problem& problem);

  LatticeMdpOptions options_;
  maps::Lattice lattice_;
  PotentialField field_;
  int num_actions_;
  int num_states_;
  int start_state_ = -1;
  std::vector<Transition> table_;
  std::vector<double> cell_potential_;
  std::vector<double> init_q_;
};

}  // namespace planbench::learners
