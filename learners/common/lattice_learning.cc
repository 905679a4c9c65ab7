#include "learners/common/lattice_learning.h"

#include "geometry/world.h"

namespace planbench::learners {

std::optional<Refusal> CheckLatticeProblem(const geometry::Problem& problem,
                                           const LatticeMdp& mdp) {
  if (mdp.start_state() < 0) {
    return Refusal{geometry::Status::kInvalidStart,
                   "no valid lattice point within half a spacing of the start"};
  }
  if (mdp.lattice().goal_cell() < 0) {
    return Refusal{geometry::Status::kInvalidGoal, "no valid lattice point in the goal region"};
  }
  const geometry::Pose2 start_point = mdp.StatePose(mdp.start_state());
  const bool start_on_lattice = geometry::Distance(start_point, problem.start) <= 1e-9;
  if (!start_on_lattice && !problem.world->IsMotionValid(problem.start, start_point)) {
    return Refusal{geometry::Status::kInvalidStart,
                   "the start cannot reach its nearest lattice point collision-free"};
  }
  if (!mdp.GoalReachable()) {
    // A property of the MDP, not of learning: no amount of training can reach the goal, so say
    // so instead of spending the budget.
    return Refusal{
        geometry::Status::kInfeasible,
        "the goal is not reachable on this lattice MDP (step " +
            std::to_string(mdp.options().step) +
            ": the robot only stands on lattice points congruent to the start modulo the "
            "step, and every route to the goal leaves them)"};
  }
  return std::nullopt;
}

bool RefuseUnlearnable(const geometry::Problem& problem, const LatticeMdp& mdp,
                       Clock::time_point t0, geometry::MethodResult* result) {
  result->extra["states"] = mdp.num_valid_states();
  result->extra["actions"] = mdp.num_actions();
  const auto refusal = CheckLatticeProblem(problem, mdp);
  if (!refusal) return false;
  result->status = refusal->status;
  AppendNote(refusal->note, result);
  result->planning_time_s = SecondsSince(t0);
  return true;
}

TrainingLog::TrainingLog(const LatticeMdp& mdp, const ConvergenceOptions& convergence,
                         const geometry::Budget& budget, Clock::time_point t0)
    : budget_(budget),
      t0_(t0),
      t_train_(Clock::now()),
      monitor_(convergence),
      start_in_goal_(mdp.IsGoal(mdp.start_state())),
      converged_(start_in_goal_) {}  // nothing to learn: the start lies in the goal region

bool TrainingLog::Done() const {
  return converged_ || episode_ >= budget_.max_episodes || OutOfTime();
}

bool TrainingLog::Record(const EpisodeStats& stats, double t, const Rollout& rollout) {
  if (converged_) return true;
  ++episode_;
  total_steps_ += stats.steps;
  collisions_ += stats.collided;
  goals_ += stats.reached_goal;
  curve_.push_back({episode_, t, stats.return_, stats.steps, stats.reached_goal});
  signature_.assign(rollout.states.begin(), rollout.states.end());
  converged_ = monitor_.Observe(episode_, t, rollout.reached_goal, signature_);
  return converged_;
}

void TrainingLog::Finish(double final_exploration, geometry::MethodResult* result) const {
  result->learning_curve = curve_;
  if (start_in_goal_) {
    result->convergence_episodes = 0;
    result->convergence_time_s = 0.0;
  } else if (monitor_.converged()) {
    result->convergence_episodes = *monitor_.convergence_episode();
    result->convergence_time_s = *monitor_.convergence_time_s();
  }
  auto& extra = result->extra;
  extra["episodes"] = static_cast<double>(episode_);
  extra["train_s"] = SecondsSince(t_train_);
  extra["total_steps"] = static_cast<double>(total_steps_);
  extra["collision_episodes"] = static_cast<double>(collisions_);
  extra["goal_episodes"] = static_cast<double>(goals_);
  extra["longest_stable_run"] = monitor_.longest_run();
  extra["final_exploration"] = final_exploration;
  if (monitor_.first_goal_episode()) {
    extra["first_goal_episode"] = static_cast<double>(*monitor_.first_goal_episode());
  }
  if (!start_in_goal_) result->note = monitor_.Summary();
}

bool TrainUntilConverged(LatticeLearner& learner, const LatticeMdp& mdp,
                         const ConvergenceOptions& convergence, const geometry::Budget& budget,
                         Clock::time_point t0, geometry::MethodResult* result) {
  TrainingLog log(mdp, convergence, budget, t0);
  while (!log.Done()) {
    const EpisodeStats stats = learner.TrainEpisode(log.episodes());
    const double t = log.Elapsed();
    log.Record(stats, t, learner.GreedyRollout());
  }
  log.Finish(learner.exploration_value(), result);
  return log.converged();
}

void AttachGreedyPath(const geometry::Problem& problem, const LatticeMdp& mdp,
                      const Rollout& rollout, geometry::MethodResult* result) {
  result->cumulative_reward = rollout.return_;
  result->extra["greedy_moves"] = static_cast<double>(rollout.states.size() - 1);
  if (!rollout.reached_goal) return;
  const geometry::Pose2 start_point = mdp.StatePose(mdp.start_state());
  geometry::Path path{problem.start};
  if (geometry::Distance(start_point, problem.start) > 1e-9) path.push_back(start_point);
  for (size_t i = 1; i < rollout.states.size(); ++i) {
    path.push_back(mdp.StatePose(rollout.states[i]));
  }
  geometry::AssignSegmentHeadings(path);
  path.front().theta = problem.start.theta;
  result->path = std::move(path);
}

void AppendNote(const std::string& note, geometry::MethodResult* result) {
  if (note.empty()) return;
  result->note += (result->note.empty() ? "" : "; ") + note;
}

void FinishTrainedResult(bool converged, const Rollout& rollout, Clock::time_point t0,
                         geometry::MethodResult* result) {
  result->status = converged ? geometry::Status::kExact : geometry::Status::kTimeout;
  if (!converged && !rollout.reached_goal) {
    AppendNote("the greedy rollout does not reach the goal", result);
  }
  result->planning_time_s = SecondsSince(t0);
}

void NoteLoadedPolicy(const std::string& path, const std::string& trained_scene,
                      const geometry::Problem& problem, geometry::MethodResult* result) {
  result->note = "policy loaded from " + path + ", no training";
  if (trained_scene != problem.scene_name) {
    result->note += " (trained on scene '" + trained_scene + "')";
  }
}

void FinishLoadedResult(const Rollout& rollout, Clock::time_point t0,
                        geometry::MethodResult* result) {
  result->status = rollout.reached_goal ? geometry::Status::kExact : geometry::Status::kApproximate;
  if (!rollout.reached_goal) {
    AppendNote(std::string("the loaded policy's greedy rollout does not reach the goal (it ") +
                   (rollout.collided ? "collides"
                    : rollout.looped ? "loops"
                                     : "stops") +
                   " after " + std::to_string(rollout.states.size() - 1) + " moves)",
               result);
  }
  result->planning_time_s = SecondsSince(t0);
}

}  // namespace planbench::learners
