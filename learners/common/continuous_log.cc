#include "learners/common/continuous_log.h"

#include "geometry/check_count.h"

namespace planbench::learners {

ContinuousTrainingLog::ContinuousTrainingLog(const TrajectoryConvergenceOptions& convergence,
                                             long max_episodes, method::Clock::time_point deadline,
                                             bool record_curve)
    : max_episodes_(max_episodes),
      eval_interval_(convergence.eval_interval),
      deadline_(deadline),
      t_train_(method::Clock::now()),
      record_curve_(record_curve),
      monitor_(convergence) {}

bool ContinuousTrainingLog::Done() const {
  return monitor_.converged() || episodes_ >= max_episodes_ || method::Clock::now() >= deadline_;
}

bool ContinuousTrainingLog::Record(const DriveEpisode& stats, double time_s) {
  ++episodes_;
  goals_ += stats.reached_goal;
  collisions_ += stats.collided;
  last_time_s_ = time_s;
  if (record_curve_) {
    curve_.push_back({episodes_, time_s, stats.return_, static_cast<int>(stats.steps),
                      stats.reached_goal, greedy_length_,
                      static_cast<double>(geometry::CollisionChecks())});
  }
  return episodes_ % eval_interval_ == 0;
}

bool ContinuousTrainingLog::Evaluate(bool reached_goal, double length) {
  greedy_length_ = reached_goal ? std::optional<double>(length) : std::nullopt;
  if (record_curve_ && !curve_.empty()) {
    curve_.back().greedy_length = greedy_length_;
    curve_.back().checks = static_cast<double>(geometry::CollisionChecks());  // its rollout's too
  }
  return monitor_.Observe(episodes_, last_time_s_, reached_goal, length);
}

void ContinuousTrainingLog::Finish(method::MethodResult* result) const {
  result->learning_curve = curve_;
  if (monitor_.converged()) {
    result->convergence_episodes = *monitor_.convergence_episode();
    result->convergence_time_s = *monitor_.convergence_time_s();
  }
  auto& extra = result->extra;
  extra["episodes"] = static_cast<double>(episodes_);
  extra["train_s"] = Elapsed();
  extra["goal_episodes"] = static_cast<double>(goals_);
  extra["collision_episodes"] = static_cast<double>(collisions_);
  extra["evaluations"] = static_cast<double>(monitor_.evaluations());
  extra["longest_stable_run"] = monitor_.longest_run();
  if (monitor_.first_goal_episode()) {
    extra["first_goal_episode"] = static_cast<double>(*monitor_.first_goal_episode());
  }
  result->note = monitor_.Summary();
}

void ContinuousTrainingLog::Finish(method::TrainingResult* result) const {
  result->episodes = episodes_;
  result->learning_curve = curve_;
  result->extra["goal_episodes"] = static_cast<double>(goals_);
  result->extra["collision_episodes"] = static_cast<double>(collisions_);
}

}  // namespace planbench::learners
