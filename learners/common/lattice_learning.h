#pragma once
/// What every learner on the lattice MDP shares, so that q-learning and the DQN family differ
/// only in how they learn: the greedy rollout, the checks before training, the episode loop
/// under the one convergence rule (convergence.h) and the budget, and the filling of the
/// MethodResult (path, cumulative reward, learning curve, status and note).

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "geometry/problem.h"
#include "learners/common/convergence.h"
#include "learners/env/lattice_mdp.h"
#include "method/method.h"
#include "method/stopwatch.h"

namespace planbench::learners {

// The clock of every learner's timings is every method's (method/stopwatch.h).
using method::Clock;
using method::DeadlineAfter;
using method::SecondsSince;

/// A deterministic policy's path from the start.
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
  bool cut = false;  ///< cut short by the deadline: not recorded (the training loop then ends)
};

/// Rolls a deterministic policy out from the start: it stops at the goal, at a collision, or at
/// the first revisited state (a deterministic policy would cycle for ever). Reuses its buffers.
class GreedyRoller {
 public:
  explicit GreedyRoller(const LatticeMdp& mdp) : mdp_(mdp), visit_stamp_(mdp.num_states(), 0) {}

  /// `action_of(state)` gives the policy's action; returns the rollout (valid until the next Run).
  template <class Policy>
  const Rollout& Run(Policy&& action_of) {
    rollout_.states.clear();
    rollout_.reached_goal = rollout_.collided = rollout_.looped = false;
    rollout_.return_ = 0.0;
    if (++stamp_ == 0) {
      std::fill(visit_stamp_.begin(), visit_stamp_.end(), 0);
      stamp_ = 1;
    }
    int s = mdp_.start_state();
    rollout_.states.push_back(s);
    visit_stamp_[s] = stamp_;
    if (mdp_.IsGoal(s)) {
      rollout_.reached_goal = true;
      return rollout_;
    }
    // A loop-free rollout visits each state at most once, so this bound never decides the end.
    for (int t = 0; t <= mdp_.num_valid_states(); ++t) {
      const LatticeMdp::Transition& tr = mdp_.Step(s, action_of(s));
      rollout_.return_ += tr.reward;
      if (tr.outcome == LatticeMdp::kCollision) {
        rollout_.collided = true;
        break;
      }
      rollout_.states.push_back(tr.next);
      if (tr.outcome == LatticeMdp::kGoal) {
        rollout_.reached_goal = true;
        break;
      }
      if (visit_stamp_[tr.next] == stamp_) {
        rollout_.looped = true;
        break;
      }
      visit_stamp_[tr.next] = stamp_;
      s = tr.next;
    }
    return rollout_;
  }

 private:
  const LatticeMdp& mdp_;
  Rollout rollout_;
  std::vector<uint32_t> visit_stamp_;
  uint32_t stamp_ = 0;
};

class TrainingLog;

/// What the lattice learners' Solve (lattice_driver.h) needs from an agent: training recorded
/// in a TrainingLog, the greedy rollout, and what the record says of it.
class LatticeAgent {
 public:
  virtual ~LatticeAgent() = default;
  /// Trains until `log` is done (the convergence rule, the episode budget or the time limit),
  /// recording each episode with the greedy rollout after it.
  virtual void Train(TrainingLog* log) = 0;
  /// The greedy policy's rollout from the start (no exploration, no learning).
  virtual const Rollout& GreedyRollout() = 0;
  /// The current epsilon or temperature (a3c: its policy's entropy), for the record.
  virtual double exploration_value() const = 0;
  /// Moves (options) before an episode is cut.
  virtual long max_episode_steps() const = 0;
};

/// An agent that learns one episode at a time: its Train is the one episode loop.
class LatticeLearner : public LatticeAgent {
 public:
  /// Runs training episode `episode` (0-based: it sets the exploration schedule) from the start.
  virtual EpisodeStats TrainEpisode(long episode) = 0;
  /// The learning curve's greedy_length of a rollout: by default the lattice path's
  /// (learners::GreedyLength); a learner that drives its rollouts gives what it drove.
  virtual std::optional<double> GreedyLength(const LatticeMdp& mdp, const Rollout& rollout) const;
  /// Episode after episode until `log` is done; an episode cut by the deadline ends it
  /// unrecorded.
  void Train(TrainingLog* log) override;
};

/// Why a lattice learner cannot train on a problem.
struct Refusal {
  method::Status status;
  std::string note;
};

/// The checks before training: a start state, a goal cell, a collision-free move from the start
/// to its lattice point, and a goal that some action sequence reaches (with step k the robot
/// only stands on lattice points congruent to the start modulo k). Nothing when all hold.
std::optional<Refusal> CheckLatticeProblem(const geometry::Problem& problem, const LatticeMdp& mdp);

/// The start of a lattice learner's Solve: records the MDP's size (extra states and actions)
/// and, when CheckLatticeProblem refuses the problem, fills the result (status, note, planning
/// time from `t0`) and returns true: the learner then returns it as it is.
bool RefuseUnlearnable(const geometry::Problem& problem, const LatticeMdp& mdp,
                       Clock::time_point t0, method::MethodResult* result);

/// Length (world units) of the rollout's path from the start's lattice point, as
/// AttachGreedyPath would return it (less the start's offset to that point, at most half a
/// spacing); none when the rollout does not reach the goal.
std::optional<double> GreedyLength(const LatticeMdp& mdp, const Rollout& rollout);
/// What building a lattice MDP will cost, forecast before it is built.
struct SetupForecast {
  long cells = 0;        ///< lattice points the tables cover
  double seconds = 0.0;  ///< forecast wall time of the World queries that build them
};

/// Times, on a fixed sample of lattice cells spread over the map, the World queries that
/// maps::Lattice and the potential field make for each cell (its validity, its 8 moves of
/// `options.step` swept units, its clearance), and scales them to every cell. The tables are
/// built in one piece by maps::Lattice, which takes no deadline: this is how a learner honours
/// a budget that its MDP alone would overrun (MovingAI's 256 x 256 maps: seconds, issue 13).
/// Costs about 1/64 of a P1 build (at most 64 cells are sampled).
SetupForecast ForecastLatticeMdpSetup(const geometry::Problem& problem,
                                      const LatticeMdpOptions& options);

/// The first step of a lattice learner's Solve: when the forecast set-up does not fit the time
/// left of the budget (counted from `t0`), fills `result` as a timeout (no path, a note with the
/// forecast, extra setup_forecast_s and lattice_cells) and returns true; the learner returns it
/// as it is. Sets extra["setup_forecast_s"] either way.
bool RefuseSetupOverBudget(const geometry::Problem& problem, const LatticeMdpOptions& options,
                           const method::Budget& budget, Clock::time_point t0,
                           method::MethodResult* result);

/// Between the set-up's phases (the MDP built, the agent made, pre-training): when the budget
/// has ended, fills `result` as a timeout whose note names `phase` and returns true.
bool OutOfTime(const char* phase, const method::Budget& budget, Clock::time_point t0,
               method::MethodResult* result);

/// The one episode loop's bookkeeping: the convergence rule on the greedy rollouts, the budget,
/// the learning curve and the counters, and the filling of the result. TrainUntilConverged runs
/// it one episode at a time; an asynchronous learner (a3c) feeds it from its workers, one call
/// at a time under its own lock, in the order the episodes end, so that every learner keeps the
/// same rule, budget and record. Not thread-safe.
class TrainingLog {
 public:
  /// Training starts now; `t0` is the query's start (budget.time_limit_s counts from it).
  TrainingLog(const LatticeMdp& mdp, const ConvergenceOptions& convergence,
              const method::Budget& budget, Clock::time_point t0);
  /// Whether training must stop: the rule held, or budget.max_episodes episodes were recorded,
  /// or the time limit passed.
  bool Done() const;
  /// Whether the time limit has passed (thread-safe: it reads only the clock).
  bool OutOfTime() const { return SecondsSince(t0_) >= budget_.time_limit_s; }
  /// Training time so far (thread-safe: it reads only the clock).
  double Elapsed() const { return SecondsSince(t_train_); }
  /// Records a finished training episode (numbered in the order of the calls, from 1) that
  /// ended `time_s` into training (Elapsed() then; the greedy rollout is not training time), and
  /// the greedy rollout after it; returns whether the rule holds.
  bool Record(const EpisodeStats& stats, double time_s, const Rollout& rollout);
  /// As Record, with the learning curve's greedy_length given (none: not reached).
  bool Record(const EpisodeStats& stats, double time_s, const Rollout& rollout,
              std::optional<double> greedy_length);
  const LatticeMdp& mdp() const { return mdp_; }
  bool converged() const { return converged_; }
  /// Episodes recorded so far.
  long episodes() const { return episode_; }
  /// Fills the result as TrainUntilConverged documents; `final_exploration` goes to
  /// extra["final_exploration"].
  void Finish(double final_exploration, method::MethodResult* result) const;

 private:
  const LatticeMdp& mdp_;
  const method::Budget budget_;
  const Clock::time_point t0_, t_train_;
  ConvergenceMonitor monitor_;
  std::vector<int64_t> signature_;
  std::vector<method::EpisodeSample> curve_;
  long episode_ = 0, total_steps_ = 0, collisions_ = 0, goals_ = 0;
  bool start_in_goal_, converged_;
};

/// Trains `learner` episode after episode until the convergence rule holds or the budget is
/// spent (budget.max_episodes; budget.time_limit_s counted from `t0`, the query's start).
/// Fills result->learning_curve, convergence_episodes / convergence_time_s (training time, from
/// the loop's start), note (the rule's summary) and extra (episodes, train_s, total_steps,
/// collision_episodes, goal_episodes, longest_stable_run, final_exploration, first_goal_episode).
/// Returns whether the rule held. A start inside the goal region converges at episode 0.
bool TrainUntilConverged(LatticeAgent& learner, const LatticeMdp& mdp,
                         const ConvergenceOptions& convergence, const method::Budget& budget,
                         Clock::time_point t0, method::MethodResult* result);

/// Sets result->cumulative_reward (the rollout's return), extra["greedy_moves"] and, when the
/// rollout reaches the goal, result->path: the problem's start, its lattice point when they
/// differ, then the rollout's lattice points, with segment headings. No path otherwise.
void AttachGreedyPath(const geometry::Problem& problem, const LatticeMdp& mdp,
                      const Rollout& rollout, method::MethodResult* result);

/// The status of a trained learner: exact when converged, else timeout, with the note "the
/// greedy rollout does not reach the goal" appended when it does not. Sets planning_time_s.
void FinishTrainedResult(bool converged, const Rollout& rollout, Clock::time_point t0,
                         method::MethodResult* result);

/// Notes that the policy was loaded from `path` (saved on `trained_scene`), not trained.
void NoteLoadedPolicy(const std::string& path, const std::string& trained_scene,
                      const geometry::Problem& problem, method::MethodResult* result);

/// The status of a loaded policy: exact when its greedy rollout reaches the goal, else
/// approximate, with a note saying how the rollout ends (`whose` names the policy in it).
/// Sets planning_time_s.
void FinishLoadedResult(const Rollout& rollout, Clock::time_point t0, method::MethodResult* result,
                        const char* whose = "the loaded policy's");

/// Appends `note` to result->note ("; "-separated).
void AppendNote(const std::string& note, method::MethodResult* result);

}  // namespace planbench::learners
