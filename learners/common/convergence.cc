#include "learners/common/convergence.h"

#include <cmath>
#include <sstream>

namespace planbench::learners {

std::string ConvergenceOptions::Validate() const {
  if (window < 1) return "window (K) must be >= 1";
  return "";
}

bool StableRun::Observe(long episode, double time_s, bool reached_goal, bool same, int window) {
  if (!reached_goal) {
    run_ = 0;
    return false;
  }
  if (!first_goal_episode_) first_goal_episode_ = episode;
  const bool restart = !(run_ > 0 && same);
  if (restart) {
    run_ = 1;
    run_start_episode_ = episode;
    run_start_time_s_ = time_s;
  } else {
    ++run_;
  }
  if (run_ > longest_run_) longest_run_ = run_;
  converged_ = run_ >= window;
  return restart;
}

std::optional<long> StableRun::convergence_episode() const {
  if (!converged_) return std::nullopt;
  return run_start_episode_;
}

std::optional<double> StableRun::convergence_time_s() const {
  if (!converged_) return std::nullopt;
  return run_start_time_s_;
}

bool ConvergenceMonitor::Observe(long episode, double time_s, bool reached_goal,
                                 const std::vector<int64_t>& signature) {
  ++episodes_;
  if (run_.converged()) return true;
  if (run_.Observe(episode, time_s, reached_goal, signature == signature_, options_.window)) {
    signature_ = signature;
  }
  if (!reached_goal) signature_.clear();
  return run_.converged();
}

std::string ConvergenceMonitor::Summary() const {
  std::ostringstream ss;
  if (run_.converged()) {
    ss << "converged at episode " << run_.start_episode() << " (greedy path unchanged for "
       << options_.window << " episodes)";
    return ss.str();
  }
  ss << "not converged after " << episodes_ << " episodes: ";
  if (!run_.first_goal_episode()) {
    ss << "the greedy rollout never reached the goal";
  } else {
    ss << "greedy rollout first reached the goal at episode " << *run_.first_goal_episode()
       << ", longest run of an unchanged path " << run_.longest() << " of " << options_.window
       << ", current run " << run_.current();
  }
  return ss.str();
}

std::string TrajectoryConvergenceOptions::Validate() const {
  if (window < 1) return "convergence_window (K) must be >= 1";
  if (!(tolerance >= 0.0 && tolerance < 1.0)) return "convergence_tolerance must be in [0, 1)";
  if (eval_interval < 1) return "eval_interval must be >= 1";
  return "";
}

bool TrajectoryConvergenceMonitor::Observe(long episode, double time_s, bool reached_goal,
                                           double length) {
  ++evaluations_;
  last_episode_ = episode;
  if (run_.converged()) return true;
  const bool same = std::abs(length - run_length_) < options_.tolerance * run_length_;
  if (run_.Observe(episode, time_s, reached_goal, same, options_.window)) run_length_ = length;
  return run_.converged();
}

std::string TrajectoryConvergenceMonitor::Summary() const {
  std::ostringstream ss;
  if (run_.converged()) {
    ss << "converged at episode " << run_.start_episode() << " (noise-free path length within "
       << options_.tolerance * 100 << "% for " << options_.window << " evaluations, every "
       << options_.eval_interval << " episodes)";
    return ss.str();
  }
  ss << "not converged after " << last_episode_ << " episodes (" << evaluations_
     << " evaluations): ";
  if (!run_.first_goal_episode()) {
    ss << "the noise-free rollout never reached the goal";
  } else {
    ss << "the noise-free rollout first reached the goal at episode " << *run_.first_goal_episode()
       << ", longest run of a steady length " << run_.longest() << " of " << options_.window
       << ", current run " << run_.current();
  }
  return ss.str();
}

}  // namespace planbench::learners
