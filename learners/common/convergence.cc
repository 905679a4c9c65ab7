#include "learners/common/convergence.h"

#include <cmath>
#include <sstream>

namespace planbench::learners {

std::string ConvergenceOptions::Validate() const {
  if (window < 1) return "window (K) must be >= 1";
  return "";
}

bool ConvergenceMonitor::Observe(long episode, double time_s, bool reached_goal,
                                 const std::vector<int64_t>& signature) {
  ++episodes_;
  if (converged_) return true;
  if (!reached_goal) {
    run_ = 0;
    signature_.clear();
    return false;
  }
  if (!first_goal_episode_) first_goal_episode_ = episode;
  if (run_ > 0 && signature == signature_) {
    ++run_;
  } else {
    run_ = 1;
    signature_ = signature;
    run_start_episode_ = episode;
    run_start_time_s_ = time_s;
  }
  if (run_ > longest_run_) longest_run_ = run_;
  converged_ = run_ >= options_.window;
  return converged_;
}

std::optional<long> ConvergenceMonitor::convergence_episode() const {
  if (!converged_) return std::nullopt;
  return run_start_episode_;
}

std::optional<double> ConvergenceMonitor::convergence_time_s() const {
  if (!converged_) return std::nullopt;
  return run_start_time_s_;
}

std::string ConvergenceMonitor::Summary() const {
  std::ostringstream ss;
  if (converged_) {
    ss << "converged at episode " << run_start_episode_ << " (greedy path unchanged for "
       << options_.window << " episodes)";
    return ss.str();
  }
  ss << "not converged after " << episodes_ << " episodes: ";
  if (!first_goal_episode_) {
    ss << "the greedy rollout never reached the goal";
  } else {
    ss << "greedy rollout first reached the goal at episode " << *first_goal_episode_
       << ", longest run of an unchanged path " << longest_run_ << " of " << options_.window
       << ", current run " << run_;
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
  if (converged_) return true;
  if (!reached_goal) {
    run_ = 0;
    return false;
  }
  if (!first_goal_episode_) first_goal_episode_ = episode;
  if (run_ > 0 && std::abs(length - run_length_) < options_.tolerance * run_length_) {
    ++run_;
  } else {
    run_ = 1;
    run_length_ = length;
    run_start_episode_ = episode;
    run_start_time_s_ = time_s;
  }
  if (run_ > longest_run_) longest_run_ = run_;
  converged_ = run_ >= options_.window;
  return converged_;
}

std::optional<long> TrajectoryConvergenceMonitor::convergence_episode() const {
  if (!converged_) return std::nullopt;
  return run_start_episode_;
}

std::optional<double> TrajectoryConvergenceMonitor::convergence_time_s() const {
  if (!converged_) return std::nullopt;
  return run_start_time_s_;
}

std::string TrajectoryConvergenceMonitor::Summary() const {
  std::ostringstream ss;
  if (converged_) {
    ss << "converged at episode " << run_start_episode_ << " (noise-free path length within "
       << options_.tolerance * 100 << "% for " << options_.window << " evaluations, every "
       << options_.eval_interval << " episodes)";
    return ss.str();
  }
  ss << "not converged after " << last_episode_ << " episodes (" << evaluations_
     << " evaluations): ";
  if (!first_goal_episode_) {
    ss << "the noise-free rollout never reached the goal";
  } else {
    ss << "the noise-free rollout first reached the goal at episode " << *first_goal_episode_
       << ", longest run of a steady length " << longest_run_ << " of " << options_.window
       << ", current run " << run_;
  }
  return ss.str();
}

}  // namespace planbench::learners
