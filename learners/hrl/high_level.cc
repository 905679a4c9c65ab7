#include "learners/hrl/high_level.h"

#include <algorithm>
#include <cmath>

namespace planbench::learners {

std::string HighLevelOptions::Validate() const {
  const std::string bad = backup.Validate();
  if (!bad.empty()) return bad;
  if (!(waypoint_tolerance > 0.0)) return "waypoint_tolerance must be > 0";
  if (option_max_steps < 1) return "option_max_steps must be >= 1";
  return "";
}

double SmdpBackup(double q, double alpha, double reward, double gamma, double tau,
                  const double* next_q, int num_options, bool terminal) {
  double target = reward;
  if (!terminal) {
    double best = next_q[0];
    for (int b = 1; b < num_options; ++b) best = std::max(best, next_q[b]);
    target += std::pow(gamma, tau) * best;
  }
  return q + alpha * (target - q);
}

HighLevelLearner::HighLevelLearner(const geometry::Problem& problem, const LatticeMdp& mdp,
                                   const EpisodeOptions& episodes, HighLevelOptions options,
                                   const WaypointController& controller, uint64_t seed,
                                   Clock::time_point deadline)
    : problem_(problem),
      mdp_(mdp),
      options_(options),
      controller_(controller),
      discount_(mdp.options().discount),
      move_seconds_(mdp.options().step * problem.lattice_spacing / problem.robot.max_wheel_speed),
      rng_(seed),
      exploration_(episodes.exploration),
      q_(mdp.InitialQ()),
      max_steps_(episodes.max_episode_steps > 0 ? episodes.max_episode_steps
                                                : mdp.lattice().num_states()),
      deadline_(deadline),
      visit_stamp_(mdp.num_states(), 0) {}

OptionStep HighLevelLearner::Execute(int state, int option, const geometry::Pose2& pose,
                                     geometry::Path* trace) {
  OptionStep step;
  step.state = state;
  step.option = option;
  const LatticeMdp::Transition& tr = mdp_.Step(state, option);
  if (tr.outcome == LatticeMdp::kCollision) {
    // The lattice move's swept disc collides: its waypoint lies behind or inside an obstacle (or
    // out of bounds), so a controller driving toward it would collide too. Not driven; the
    // lattice's collision reward, as the lattice learners get it.
    step.reward = tr.reward;
    step.end = OptionEnd::kLatticeBlocked;
    return step;
  }
  const bool goal = tr.outcome == LatticeMdp::kGoal;
  // The goal option aims at the goal itself, within its tolerance, so that arriving is reaching.
  const geometry::Vec2 waypoint = goal ? problem_.goal : mdp_.StatePose(tr.next).position();
  const double tolerance = goal ? std::min(options_.waypoint_tolerance, problem_.goal_tolerance)
                                : options_.waypoint_tolerance;
  step.hop =
      controller_.Drive(problem_, pose, waypoint, tolerance, options_.option_max_steps, trace);
  step.tau = static_cast<double>(step.hop.steps) * controller_.dt() / move_seconds_;
  switch (step.hop.outcome) {
    case HopOutcome::kArrived:
      step.reward = tr.reward;
      step.next = tr.next;
      step.end = goal ? OptionEnd::kGoal : OptionEnd::kArrived;
      break;
    case HopOutcome::kCollision:
      step.reward = -mdp_.options().reward.collision_penalty;
      step.end = OptionEnd::kCollision;
      break;
    case HopOutcome::kTimeout:
      // The robot stands somewhere off the lattice, where the high level has no state: the
      // option failed as a collision does (penalty, back to the start).
      step.reward = -mdp_.options().reward.collision_penalty;
      step.end = OptionEnd::kTimeout;
      break;
  }
  return step;
}

void HighLevelLearner::Update(const OptionStep& step) {
  const int n = mdp_.num_actions();
  double& value = q_[static_cast<size_t>(step.state) * n + step.option];
  const double* next = step.terminal() ? nullptr : q_.data() + static_cast<size_t>(step.next) * n;
  value = SmdpBackup(value, options_.backup.learning_rate, step.reward, discount_, step.tau, next,
                     n, step.terminal());
}

EpisodeStats HighLevelLearner::TrainEpisode(long episode) {
  exploration_.BeginEpisode(episode);
  EpisodeStats stats;
  const int n = mdp_.num_actions();
  episode_.clear();
  int s = mdp_.start_state();
  geometry::Pose2 pose = problem_.start;
  for (long t = 0; t < max_steps_ && Clock::now() < deadline_; ++t) {
    const int o = exploration_.Select(q_.data() + static_cast<size_t>(s) * n, n, rng_);
    const OptionStep step = Execute(s, o, pose, nullptr);
    Update(step);
    if (options_.backup.replay_sweeps > 0) episode_.push_back(step);
    ++options_run_;
    control_steps_ += step.hop.steps;
    stats.return_ += step.reward;
    ++stats.steps;
    if (step.terminal()) {
      stats.reached_goal = step.end == OptionEnd::kGoal;
      stats.collided = !stats.reached_goal;
      option_collisions_ +=
          step.end == OptionEnd::kCollision || step.end == OptionEnd::kLatticeBlocked;
      option_timeouts_ += step.end == OptionEnd::kTimeout;
      break;
    }
    s = step.next;
    pose = step.hop.end;
  }
  for (int sweep = 0; sweep < options_.backup.replay_sweeps; ++sweep) {
    for (auto it = episode_.rbegin(); it != episode_.rend(); ++it) Update(*it);
  }
  stats.cut = Clock::now() >= deadline_;
  return stats;
}

std::optional<double> HighLevelLearner::GreedyLength(const LatticeMdp& /*mdp*/,
                                                     const Rollout& rollout) const {
  if (!rollout.reached_goal) return std::nullopt;
  return rollout_.length;
}

const Rollout& HighLevelLearner::GreedyRollout() { return Drive(false).rollout; }

const DrivenRollout& HighLevelLearner::Drive(bool trace) {
  DrivenRollout& r = rollout_;
  r.rollout.states.clear();
  r.rollout.reached_goal = r.rollout.collided = r.rollout.looped = false;
  r.rollout.return_ = 0.0;
  r.path.clear();
  r.length = 0.0;
  r.control_steps = 0;
  r.timed_out = false;
  if (++stamp_ == 0) {
    std::fill(visit_stamp_.begin(), visit_stamp_.end(), 0);
    stamp_ = 1;
  }
  const int n = mdp_.num_actions();
  int s = mdp_.start_state();
  geometry::Pose2 pose = problem_.start;
  if (trace) r.path.push_back(pose);
  r.rollout.states.push_back(s);
  visit_stamp_[s] = stamp_;
  if (mdp_.IsGoal(s) && problem_.InGoal(pose)) {
    r.rollout.reached_goal = true;
    return r;
  }
  // A loop-free rollout visits each state at most once, so this bound never decides the end.
  for (int t = 0; t <= mdp_.num_valid_states() && Clock::now() < deadline_; ++t) {
    const int o = ArgMax(q_.data() + static_cast<size_t>(s) * n, n);
    const OptionStep step = Execute(s, o, pose, trace ? &r.path : nullptr);
    r.rollout.return_ += step.reward;
    r.length += step.hop.length;
    r.control_steps += step.hop.steps;
    if (step.terminal()) {
      r.rollout.reached_goal = step.end == OptionEnd::kGoal;
      r.rollout.collided = !r.rollout.reached_goal;
      r.timed_out = step.end == OptionEnd::kTimeout;
      if (r.rollout.reached_goal) r.rollout.states.push_back(step.next);
      break;
    }
    r.rollout.states.push_back(step.next);
    if (visit_stamp_[step.next] == stamp_) {
      r.rollout.looped = true;
      break;
    }
    visit_stamp_[step.next] = stamp_;
    s = step.next;
    pose = step.hop.end;
  }
  return r;
}

}  // namespace planbench::learners
