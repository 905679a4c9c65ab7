#include "learners/common/lattice_learning.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry/check_count.h"
#include "geometry/world.h"
#include "maps/lattice.h"

namespace planbench::learners {

std::optional<Refusal> CheckLatticeProblem(const geometry::Problem& problem,
                                           const LatticeMdp& mdp) {
  if (mdp.start_state() < 0) {
    return Refusal{method::Status::kInvalidStart,
                   "no valid lattice point within half a spacing of the start"};
  }
  if (mdp.lattice().goal_cell() < 0) {
    return Refusal{method::Status::kInvalidGoal, "no valid lattice point in the goal region"};
  }
  const geometry::Pose2 start_point = mdp.StatePose(mdp.start_state());
  const bool start_on_lattice = geometry::Distance(start_point, problem.start) <= 1e-9;
  if (!start_on_lattice && !problem.world->IsMotionValid(problem.start, start_point)) {
    return Refusal{method::Status::kInvalidStart,
                   "the start cannot reach its nearest lattice point collision-free"};
  }
  if (!mdp.GoalReachable()) {
    // A property of the MDP, not of learning: no amount of training can reach the goal, so say
    // so instead of spending the budget.
    return Refusal{
        method::Status::kInfeasible,
        "the goal is not reachable on this lattice MDP (step " +
            std::to_string(mdp.options().step) +
            ": the robot only stands on lattice points congruent to the start modulo the "
            "step, and every route to the goal leaves them)"};
  }
  return std::nullopt;
}

SetupForecast ForecastLatticeMdpSetup(const geometry::Problem& problem,
                                      const LatticeMdpOptions& options) {
  const geometry::World& world = *problem.world;
  const double s = problem.lattice_spacing;
  const geometry::Vec2 o = problem.lattice_origin;
  const maps::Lattice::Extent extent = maps::Lattice::ExtentOf(problem);
  const double nx = extent.nx, ny = extent.ny;
  SetupForecast forecast;
  forecast.cells = static_cast<long>(nx * ny);
  if (forecast.cells <= 0) return forecast;
  constexpr long kSamples = 64;
  const long samples = std::min(kSamples, forecast.cells);
  // The first queries pay for cold caches; one of each, untimed, first.
  const geometry::Vec2 p0 = problem.start.position();
  (void)world.IsValid(p0);
  (void)world.ObstacleClearance(p0);
  (void)world.IsMotionValid(problem.start, problem.start);
  const long stride = std::max(1L, forecast.cells / samples);
  std::vector<double> seconds;
  seconds.reserve(samples);
  for (long k = 0; k < samples; ++k) {
    // One cell in each of `samples` equal runs of cells, at a pseudo-random place in its run,
    // so that the sample is not one column of the map.
    const long cell = (k * forecast.cells) / samples + (k * 7919) % stride;
    const long i = cell % static_cast<long>(nx), j = cell / static_cast<long>(nx);
    const geometry::Vec2 p{o.x + i * s, o.y + j * s};
    const auto t = Clock::now();
    if (world.IsValid(p)) {
      (void)world.ObstacleClearance(p);  // the potential field's query
      for (int d = 0; d < maps::Lattice::kDirections; ++d) {
        geometry::Pose2 a{p.x, p.y, 0.0};
        for (int m = 1; m <= options.step; ++m) {
          const geometry::Pose2 q{p.x + m * s * maps::Lattice::kDx[d],
                                  p.y + m * s * maps::Lattice::kDy[d], 0.0};
          if (!world.IsMotionValid(a, q)) break;
          a = q;
        }
      }
    }
    seconds.push_back(SecondsSince(t));
  }
  // The slowest sixteenth is dropped: on a loaded machine one preempted sample would otherwise
  // be scaled by the map's size (1000 times on a 256 x 256 map) and refuse a small scene.
  std::sort(seconds.begin(), seconds.end());
  const size_t kept = seconds.size() - seconds.size() / 16;
  double sum = 0.0;
  for (size_t k = 0; k < kept; ++k) sum += seconds[k];
  forecast.seconds = sum / static_cast<double>(kept) * static_cast<double>(forecast.cells);
  return forecast;
}

bool RefuseSetupOverBudget(const geometry::Problem& problem, const LatticeMdpOptions& options,
                           const method::Budget& budget, Clock::time_point t0,
                           method::MethodResult* result) {
  const SetupForecast forecast = ForecastLatticeMdpSetup(problem, options);
  result->extra["setup_forecast_s"] = forecast.seconds;
  const double left = budget.time_limit_s - SecondsSince(t0);
  if (forecast.seconds < left) return false;
  result->status = method::Status::kTimeout;
  result->extra["lattice_cells"] = static_cast<double>(forecast.cells);
  AppendNote("the lattice MDP's tables (" + std::to_string(forecast.cells) +
                 " cells) would take about " + std::to_string(forecast.seconds) +
                 " s to build, more than the budget's " + std::to_string(std::max(0.0, left)) +
                 " s left: not built",
             result);
  result->planning_time_s = SecondsSince(t0);
  return true;
}

bool OutOfTime(const char* phase, const method::Budget& budget, Clock::time_point t0,
               method::MethodResult* result) {
  if (SecondsSince(t0) < budget.time_limit_s) return false;
  result->status = method::Status::kTimeout;
  AppendNote(std::string("the budget ended ") + phase + ", before training", result);
  result->planning_time_s = SecondsSince(t0);
  return true;
}

bool RefuseUnlearnable(const geometry::Problem& problem, const LatticeMdp& mdp,
                       Clock::time_point t0, method::MethodResult* result) {
  result->extra["states"] = mdp.num_valid_states();
  result->extra["actions"] = mdp.num_actions();
  const auto refusal = CheckLatticeProblem(problem, mdp);
  if (!refusal) return false;
  result->status = refusal->status;
  AppendNote(refusal->note, result);
  result->planning_time_s = SecondsSince(t0);
  return true;
}

std::optional<double> GreedyLength(const LatticeMdp& mdp, const Rollout& rollout) {
  if (!rollout.reached_goal) return std::nullopt;
  double length = 0.0;
  for (size_t i = 1; i < rollout.states.size(); ++i) {
    length +=
        geometry::Distance(mdp.StatePose(rollout.states[i - 1]), mdp.StatePose(rollout.states[i]));
  }
  return length;
}

TrainingLog::TrainingLog(const LatticeMdp& mdp, const ConvergenceOptions& convergence,
                         const method::Budget& budget, Clock::time_point t0)
    : mdp_(mdp),
      budget_(budget),
      t0_(t0),
      t_train_(Clock::now()),
      monitor_(convergence),
      start_in_goal_(mdp.IsGoal(mdp.start_state())),
      converged_(start_in_goal_) {}  // nothing to learn: the start lies in the goal region

bool TrainingLog::Done() const {
  return converged_ || episode_ >= budget_.max_episodes || OutOfTime();
}

bool TrainingLog::Record(const EpisodeStats& stats, double t, const Rollout& rollout) {
  return Record(stats, t, rollout, learners::GreedyLength(mdp_, rollout));
}

bool TrainingLog::Record(const EpisodeStats& stats, double t, const Rollout& rollout,
                         std::optional<double> greedy_length) {
  if (converged_) return true;
  ++episode_;
  total_steps_ += stats.steps;
  collisions_ += stats.collided;
  goals_ += stats.reached_goal;
  curve_.push_back({episode_, t, stats.return_, stats.steps, stats.reached_goal, greedy_length,
                    static_cast<double>(geometry::CollisionChecks())});
  signature_.assign(rollout.states.begin(), rollout.states.end());
  converged_ = monitor_.Observe(episode_, t, rollout.reached_goal, signature_);
  return converged_;
}

void TrainingLog::Finish(double final_exploration, method::MethodResult* result) const {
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

std::optional<double> LatticeLearner::GreedyLength(const LatticeMdp& mdp,
                                                   const Rollout& rollout) const {
  return learners::GreedyLength(mdp, rollout);
}

void LatticeLearner::Train(TrainingLog* log) {
  while (!log->Done()) {
    const EpisodeStats stats = TrainEpisode(log->episodes());
    if (stats.cut) break;
    const double t = log->Elapsed();
    const Rollout& rollout = GreedyRollout();
    log->Record(stats, t, rollout, GreedyLength(log->mdp(), rollout));
  }
}

bool TrainUntilConverged(LatticeAgent& learner, const LatticeMdp& mdp,
                         const ConvergenceOptions& convergence, const method::Budget& budget,
                         Clock::time_point t0, method::MethodResult* result) {
  TrainingLog log(mdp, convergence, budget, t0);
  learner.Train(&log);
  log.Finish(learner.exploration_value(), result);
  return log.converged();
}

void AttachGreedyPath(const geometry::Problem& problem, const LatticeMdp& mdp,
                      const Rollout& rollout, method::MethodResult* result) {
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

void AppendNote(const std::string& note, method::MethodResult* result) {
  if (note.empty()) return;
  result->note += (result->note.empty() ? "" : "; ") + note;
}

void FinishTrainedResult(bool converged, const Rollout& rollout, Clock::time_point t0,
                         method::MethodResult* result) {
  result->status = converged ? method::Status::kExact : method::Status::kTimeout;
  if (!converged && !rollout.reached_goal) {
    AppendNote("the greedy rollout does not reach the goal", result);
  }
  result->planning_time_s = SecondsSince(t0);
}

void NoteLoadedPolicy(const std::string& path, const std::string& trained_scene,
                      const geometry::Problem& problem, method::MethodResult* result) {
  result->note = "policy loaded from " + path + ", no training";
  if (trained_scene != problem.scene_name) {
    result->note += " (trained on scene '" + trained_scene + "')";
  }
}

void FinishLoadedResult(const Rollout& rollout, Clock::time_point t0, method::MethodResult* result,
                        const char* whose) {
  result->status = rollout.reached_goal ? method::Status::kExact : method::Status::kApproximate;
  if (!rollout.reached_goal) {
    AppendNote(std::string(whose) + " greedy rollout does not reach the goal (it " +
                   (rollout.collided ? "collides"
                    : rollout.looped ? "loops"
                                     : "stops") +
                   " after " + std::to_string(rollout.states.size() - 1) + " moves)",
               result);
  }
  result->planning_time_s = SecondsSince(t0);
}

}  // namespace planbench::learners
