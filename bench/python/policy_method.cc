#include "bench/python/policy_method.h"

#include <pybind11/numpy.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "geometry/world.h"
#include "learners/common/continuous_log.h"
#include "learners/common/convergence_params.h"
#include "learners/common/lattice_learning.h"
#include "method/errors.h"
#include "method/stopwatch.h"

namespace py = pybind11;

namespace planbench::python {
namespace {

using learners::DriveEnv;
using learners::DriveOutcome;
using method::Clock;
using method::SecondsSince;

/// ddpg's DriveRollout, of a Python policy.
struct Rollout {
  geometry::Path path;
  bool reached_goal = false, collided = false;
  double return_ = 0.0, length = 0.0;
  long steps = 0;
  geometry::Pose2 end;
};

/// The action a policy returned, as two finite numbers; ConfigError otherwise.
void ReadAction(const py::object& a, double out[2]) {
  const auto arr = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!arr || arr.size() != 2) {
    throw method::ConfigError("evaluate", 0, "the policy must return an action of 2 numbers");
  }
  out[0] = arr.data()[0];
  out[1] = arr.data()[1];
  if (!std::isfinite(out[0]) || !std::isfinite(out[1])) {
    throw method::ConfigError("evaluate", 0, "the policy returned a non-finite action");
  }
}

/// The noise-free rollout from the start (DdpgAgent::Rollout with the policy as the actor).
Rollout RollOut(DriveEnv& env, const py::object& policy) {
  Rollout r;
  env.Reset();
  r.path.push_back(env.pose());
  py::array_t<float> obs(env.observation_size());
  while (true) {
    env.Observe(obs.mutable_data());
    double action[2];
    ReadAction(policy(obs), action);
    const auto step = env.Step(action, &r.path);
    ++r.steps;
    r.return_ += step.reward;
    if (step.done()) {
      r.reached_goal = step.outcome == DriveOutcome::kGoal;
      r.collided = step.outcome == DriveOutcome::kCollision;
      break;
    }
  }
  r.end = env.pose();
  for (size_t i = 1; i < r.path.size(); ++i)
    r.length += geometry::Distance(r.path[i - 1], r.path[i]);
  return r;
}

void Attach(const Rollout& r, method::MethodResult* result) {
  result->cumulative_reward = r.return_;
  result->extra["rollout_steps"] = static_cast<double>(r.steps);
  result->extra["rollout_end_x"] = r.end.x;
  result->extra["rollout_end_y"] = r.end.y;
  if (r.reached_goal) result->path = r.path;
}

/// What `train` reports to: log.episode(return_, steps, reached_goal, collided=False) records a
/// training episode and returns whether training must stop (the rule held, the budget ran out).
/// Shared with Python, which may keep it: once its run has ended it refuses every call.
struct TrainingLog {
  learners::ContinuousTrainingLog* log;
  DriveEnv* env;
  py::object policy;
  Rollout last;
  bool have_last = false;

  const learners::ContinuousTrainingLog& Live() const {
    if (log == nullptr) throw std::logic_error("this training log's run has ended");
    return *log;
  }
  bool Episode(double return_, long steps, bool reached_goal, bool collided) {
    if (Live().Done()) return true;
    learners::DriveEpisode e{return_, steps, reached_goal, collided};
    if (log->Record(e, log->Elapsed())) {
      last = RollOut(*env, policy);
      have_last = true;
      log->Evaluate(last.reached_goal, last.length);
    }
    return log->Done();
  }
};

}  // namespace

PolicyMethod::PolicyMethod(py::object policy, py::object train)
    : policy_(std::move(policy)), train_(std::move(train)) {
  options_.env.Declare(params());
  auto& p = params();
  learners::DeclareTrajectoryConvergence(p, &options_.convergence);
  p.Declare("env", &env_, "the environment the policy acts in", {"drive"});
}

method::Capabilities PolicyMethod::capabilities() const {
  method::Capabilities c;
  c.kinematic = true;
  c.learns = !train_.is_none();
  return c;
}

std::string PolicyMethod::Validate() const {
  const std::string env = options_.env.Validate();
  return env.empty() ? options_.convergence.Validate() : env;
}

method::MethodResult PolicyMethod::Solve(const geometry::Problem& problem,
                                         const method::Budget& budget, uint64_t seed) {
  const auto t0 = Clock::now();
  method::MethodResult result;
  if (!problem.world->IsValid(problem.start)) {
    result.status = method::Status::kInvalidStart;
    result.planning_time_s = SecondsSince(t0);
    return result;
  }
  DriveEnv env(problem, options_.env);
  if (options_.env.distance == learners::DistanceKind::kGeodesic && !env.GoalReachable()) {
    result.status = method::Status::kInfeasible;
    learners::AppendNote("no lattice path from the start to the goal (distance=geodesic)", &result);
    result.planning_time_s = SecondsSince(t0);
    return result;
  }
  result.extra["observation_size"] = env.observation_size();
  Rollout last;
  if (train_.is_none()) {
    last = RollOut(env, policy_);
    result.status = last.reached_goal ? method::Status::kExact : method::Status::kApproximate;
    result.note = "a Python policy, evaluated without training";
  } else {
    learners::ContinuousTrainingLog log(options_.convergence, budget.max_episodes,
                                        method::DeadlineAfter(t0, budget.time_limit_s));
    auto tl = std::make_shared<TrainingLog>(TrainingLog{&log, &env, policy_, {}, false});
    try {
      train_(problem.scene_name, seed, tl);
    } catch (...) {
      tl->log = nullptr;
      throw;
    }
    tl->log = nullptr;  // the trainer may keep it: later calls raise instead of reading freed state
    const bool converged = log.converged();
    log.Finish(&result);
    // As ddpg: the last evaluation's path when it converged there, else a fresh rollout.
    last = converged && tl->have_last ? tl->last : RollOut(env, policy_);
    result.status = converged ? method::Status::kExact : method::Status::kTimeout;
  }
  Attach(last, &result);
  if (!last.reached_goal) {
    learners::AppendNote(std::string("the policy's rollout ") +
                             (last.collided ? "collides" : "does not reach the goal"),
                         &result);
  }
  result.planning_time_s = SecondsSince(t0);
  return result;
}

void BindTrainingLog(py::module_& m) {
  py::class_<TrainingLog, std::shared_ptr<TrainingLog>>(
      m, "TrainingLog", "what a trainer reports its episodes to (planbench.evaluate)")
      .def("episode", &TrainingLog::Episode, py::arg("return_"), py::arg("steps"),
           py::arg("reached_goal"), py::arg("collided") = false,
           "records one training episode; returns whether training must stop now (the "
           "convergence rule held, or the budget ran out)")
      .def_property_readonly("done", [](const TrainingLog& t) { return t.Live().Done(); })
      .def_property_readonly("episodes", [](const TrainingLog& t) { return t.Live().episodes(); })
      .def_property_readonly("elapsed_s", [](const TrainingLog& t) { return t.Live().Elapsed(); })
      .def_property_readonly("converged",
                             [](const TrainingLog& t) { return t.Live().converged(); });
}

}  // namespace planbench::python
