#pragma once
/// The one interface that planners and learners both implement (DESIGN.md): a name, declared
/// capabilities, named parameters, and Solve(problem, budget, seed).

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/diff_drive.h"
#include "geometry/pose.h"
#include "geometry/problem.h"
#include "method/budget.h"
#include "method/params.h"

namespace planbench::method {

/// What a method can do, after OMPL's PlannerSpecs.
struct Capabilities {
  bool optimizing = false;  ///< minimises path length
  bool anytime = false;     ///< improves its solution while time remains
  bool kinematic = false;   ///< its paths are feasible for the differential-drive model
  bool learns = false;      ///< trains before it plans (episodes, convergence)
  /// Learns on some problems (Method::Train) and then solves others unchanged (an experiment's
  /// `train_scenes:` / `test_scenes:`).
  bool transfers = false;
  /// Searches the lattice's graph (A*, Theta*): the report's `grid` family. A planner that is
  /// neither this nor a learner is a sampling planner's peer (the `sampling` family).
  bool grid_search = false;
  /// A stand-in that the test suite registers (bench/test_methods.cc): the `test` family, left
  /// out of the report's comparisons.
  bool test_double = false;
  /// More than one thread grows its solution (OMPL's PRM* grows its roadmap on one while another
  /// looks for a path), so that even a budget of work does not fix what it finds: where it stops
  /// depends on the scheduler. `compare` keeps the wall-clock rule for it on a work budget.
  bool scheduler_dependent = false;
  /// Acts step by step (dwa, a learned policy): MakeController gives a controller that the
  /// closed-loop simulator (bench/closed_loop.h) asks for wheel speeds at every control step.
  bool acts_step_by_step = false;
  /// Plans a geometric path quickly from any valid pose (A*, Theta*, OMPL's geometric planners),
  /// so that the replanning executor (bench/replanner.h) can drive it among moving obstacles.
  bool replans = false;
};

/// A method's decisions in a closed-loop run: wheel speeds for the next control step. It may
/// read the static world and the movers' positions up to the current time (World::MoverCentre,
/// World::MoverVelocity over the last step), never later ones: the simulator moves the movers.
class Controller {
 public:
  virtual ~Controller() = default;
  /// Wheel speeds to hold from time `t` at `pose` for the next control step.
  virtual geometry::WheelSpeeds Act(const geometry::Pose2& pose, double t) = 0;
};

/// One sample of an anytime method's best cost over time.
struct ProgressSample {
  double time_s = 0.0;
  double best_cost = 0.0;
  /// Collision checks made since the query began (geometry/check_count.h), when counted: the
  /// axis of the equal-work curves. A method samples geometry::CollisionChecks(), the process's
  /// count; bench::SolveAndRecord makes it relative to the query's start.
  std::optional<double> checks;
};

/// One training episode of a learner.
struct EpisodeSample {
  long episode = 0;
  double time_s = 0.0;   ///< wall time since training started, at the episode's end
  double return_ = 0.0;  ///< undiscounted sum of rewards
  int steps = 0;
  bool reached_goal = false;
  /// Length (world units) of the path the greedy policy would return after this episode, or
  /// none when its rollout does not reach the goal: what the learner offers at this time, for
  /// the equal-budget curves that put learners and planners on one time axis.
  std::optional<double> greedy_length;
  /// Collision checks made since the query began, at the episode's end (its greedy rollout
  /// included), when counted: the axis of the equal-work curves. Sampled and made relative as
  /// ProgressSample::checks.
  std::optional<double> checks;
};

/// What one Solve returns. The metrics of the run record are computed from `path` by the caller.
struct MethodResult {
  Status status = Status::kCrash;
  geometry::Path path;           ///< start to goal region, every segment collision-free
  double planning_time_s = 0.0;  ///< query to returned path (learners: training + rollout)
  std::optional<double> convergence_time_s;   ///< planners: first solution; learners: rule held
  std::optional<long> convergence_episodes;   ///< learners: first episode of the K-run
  std::optional<double> last_improvement_s;   ///< anytime planners: time of the last improvement
  std::optional<double> cumulative_reward;    ///< learners: return of the greedy rollout
  std::vector<ProgressSample> progress;       ///< anytime planners
  std::vector<EpisodeSample> learning_curve;  ///< learners
  std::map<std::string, double> extra;        ///< method-specific numbers (graph states, ...)
  std::string note;                           ///< anything the record should say (fallbacks)
  /// Collision checks the Solve made (geometry/check_count.h); set by bench::SolveAndRecord.
  std::optional<double> collision_checks;
  /// Which budget ended the search: "iterations" (Budget::iterations spent), "time_limit" (the
  /// clock ended a run on a budget of iterations: the safety net, not the work budget), or ""
  /// (the method ended on its own, or ran on the time limit alone).
  std::string stopped_by;
};

/// What Method::Train returns: the training run's account (its record is written like a run's).
struct TrainingResult {
  /// kExact: trained (its own rule held) and saved; kTimeout: the budget ran out, what was
  /// learned by then is saved; any other status: nothing saved, `note` says why.
  Status status = Status::kCrash;
  double train_s = 0.0;          ///< wall time of the training
  std::optional<long> episodes;  ///< training episodes over all problems
  std::vector<EpisodeSample> learning_curve;
  std::map<std::string, double> extra;  ///< method-specific numbers
  std::string note;
};

/// A planning method. Its configuration lives in one Options struct (a member), whose fields
/// the constructor declares with params().Declare(...), so that a benchmark can log and set
/// them; nothing else holds a copy of a setting or a second default. Non-copyable: the
/// ParamSet points into the method.
///
/// A method's life (after OMPL's setup()/checkValidity() and Ceres' Options::IsValid): made
/// by the registry, its parameters set, then Validate() once; a bad combination is refused
/// there (exit 2) before any run. Solve never throws for configuration: what it cannot do
/// with a valid configuration on a given problem is a status in its result.
class Method {
 public:
  Method() = default;
  Method(const Method&) = delete;
  Method& operator=(const Method&) = delete;
  virtual ~Method() = default;
  /// The method's name as on the command line ("rrt-star").
  virtual std::string name() const = 0;
  virtual Capabilities capabilities() const = 0;
  /// "" when the parameters, together, describe a configuration Solve can run; otherwise
  /// what is wrong, naming the parameters. Called by the registry once they are set.
  virtual std::string Validate() const { return ""; }
  /// Plans (and, for learners, trains) within the budget; the seed fixes every random stream.
  virtual MethodResult Solve(const geometry::Problem& problem, const Budget& budget,
                             uint64_t seed) = 0;
  /// Learns on `problems` (the train scenes' queries) within `budget` and writes what it
  /// learned to `save_path`, a file that the parameter named by policy_parameter() reads back
  /// so that Solve runs it unchanged on other problems. Only for capabilities().transfers; the
  /// default throws method::ConfigError (the method does not train across scenes).
  virtual TrainingResult Train(const std::vector<const geometry::Problem*>& problems,
                               const Budget& budget, uint64_t seed, const std::string& save_path);
  /// The parameter that loads what Train saved ("policy" for ddpg, "controller" for hrl-ddpg).
  virtual std::string policy_parameter() const { return "policy"; }
  /// "" when the method, as configured and validated, can take `problem` on; otherwise why it
  /// cannot, whatever the budget and seed: a policy file saved for another lattice, another
  /// observation or another robot. `run` asks it of every scene an entry runs on before the
  /// first run and refuses the experiment (exit 2, FILE:LINE of the entry), as it refuses every
  /// other bad combination. Cheap (reads a file's header, no training); Solve must still
  /// refuse what this refuses (by a ConfigError: `plan` exits 2, a run's record is a crash).
  virtual std::string CheckProblem(const geometry::Problem& /*problem*/) const { return ""; }
  /// For capabilities().acts_step_by_step: a controller for `problem` deciding every `control_dt`
  /// seconds, its random streams seeded by `seed`. The default returns null (it does not act).
  virtual std::unique_ptr<Controller> MakeController(const geometry::Problem& /*problem*/,
                                                     double /*control_dt*/, uint64_t /*seed*/) {
    return nullptr;
  }

  ParamSet& params() { return params_; }
  const ParamSet& params() const { return params_; }

 private:
  ParamSet params_;
};

}  // namespace planbench::method

namespace planbench::method {

/// How a registry names and builds a method.
struct MethodInfo {
  std::string name;     ///< command-line name, lower case with dashes
  std::string summary;  ///< one line for `planbench list`
  std::unique_ptr<Method> (*make)();
  /// The time limit of a run whose budget gives none (`plan` without --time-limit, an experiment
  /// entry whose budgets have no time_limit_s, `movingai`): enough for the method to solve P1 (a
  /// deep learner trains for seconds where a planner needs milliseconds). bench::DefaultTimeLimit
  /// reads it; a method without its own takes Budget's.
  double default_time_limit_s = Budget().time_limit_s;
};

}  // namespace planbench::method
