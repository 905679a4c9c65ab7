#pragma once
/// What the OMPL adapters share, behind an OMPL-free header: seeding OMPL's process-global
/// random number generation for one run, watching an anytime planner's best cost, and reading
/// how a run ended.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "method/method.h"
#include "method/stopwatch.h"

namespace ompl::base {
class ProblemDefinition;
class RealVectorBounds;
struct PlannerStatus;
}  // namespace ompl::base

namespace planbench::geometry {
class World;
}

namespace planbench::planners::sampling {

/// Sets `bounds` (two dimensions) to the positions of the robot's centre that keep its disc
/// inside the world: the world's bounds shrunk by the robot radius.
void SetCentreBounds(const geometry::World& world, ompl::base::RealVectorBounds* bounds);

/// OMPL's seed for a run seed: OMPL seeds are 32-bit and non-zero, so the run seed is reduced
/// modulo 2^32 - 1 and shifted by one (injective for seeds below 2^32 - 1).
uint32_t OmplSeed(uint64_t seed);

/// Whether the start and the goal point are valid poses, as OMPL's planners need; if not, sets
/// result's status (kInvalidStart when the start is not, else kInvalidGoal) and note.
bool EndsAreValid(const geometry::Problem& problem, method::MethodResult* result);

/// Sets result->status from how an OMPL planner's solve() ended: `status` is what it returned
/// (CRASH when it threw), `pdef` the problem it solved. Only a solution that `pdef` holds as
/// exact is kExact. An approximate one (or an exact status without an exact solution) is
/// kTimeout: a sampler cannot prove the goal unreachable, so the budget ran out, which the
/// contract calls a timeout; OMPL's approximate path ends elsewhere and is never returned, and
/// how far off it ended goes into the note and extra["approximate_distance"]. Invalid start and
/// goal keep their names; everything else (crash, abort, unknown) is kCrash.
void SetStatusFromOmpl(const ompl::base::PlannerStatus& status,
                       const ompl::base::ProblemDefinition& pdef, method::MethodResult* result);

/// One OMPL run's hold on OMPL's process-global state.
///
/// OMPL draws every RNG's seed from one process-wide seed generator, which ompl::RNG::setSeed
/// re-seeds (OMPL logs that "changing seed now will not lead to deterministic sampling", because
/// in general other threads may be drawing seeds too). This class takes a process-wide lock,
/// re-seeds the generator with the run's seed (the complaint is silenced) and holds the lock
/// until the run ends, so every RNG the run's planner, samplers and goal create gets a seed that
/// depends only on the run seed and on the (deterministic) order of their creation.
/// Consequence: OMPL runs in one process are serialised; use processes for parallel runs.
/// It also sets OMPL's log level to warnings (OMPL writes information to stdout, where the CLI
/// writes records).
class OmplRun {
 public:
  explicit OmplRun(uint64_t seed);
  /// The seed OMPL was given.
  uint32_t ompl_seed() const { return ompl_seed_; }

 private:
  std::unique_lock<std::mutex> lock_;
  uint32_t ompl_seed_;
};

/// Watches a planner through its termination condition: the planner evaluates it every
/// iteration, so the deadline is enforced there and, for anytime planners, the best cost is
/// polled there (at most every `poll_interval_s`), on the planner's own thread. Thread-safe:
/// PRM evaluates its condition from two threads.
class AnytimeMonitor {
 public:
  using Clock = method::Clock;

  /// `best_cost` returns the planner's current best cost (+inf before a solution); null for a
  /// planner that is not anytime or that reports improvements through Report() (then only the
  /// deadline is watched).
  AnytimeMonitor(Clock::time_point start, double time_limit_s, std::function<double()> best_cost,
                 double poll_interval_s = 2e-4);

  /// True once the deadline has passed, or when the next call, if it waits as long as the
  /// second longest wait between two calls so far, would come after it by more than 20 ms or a
  /// tenth of the budget, whichever is more. (A first solution is not watched here: OMPL stops
  /// there itself, see stop_on_first_solution in the adapters.)
  /// With a budget of iterations (LimitIterations), true from the call after the last
  /// iteration's, each call counting one (`counts` false: a look that is not an iteration).
  bool ShouldStop(bool counts = true);

  /// A budget of work: the planner stops after `iterations` calls of its condition, as OMPL's
  /// IterationTerminationCondition counts them; the time limit stays the safety net. Before the
  /// planner runs.
  void LimitIterations(long iterations) { max_iterations_ = iterations; }
  /// Calls of the condition so far that counted.
  long calls() const { return calls_.load(); }

  /// Reports a new best cost now (for planners that call back on each improvement instead of
  /// exposing a best-cost property). Thread-safe.
  void Report(double cost);

  /// Seconds since `start`.
  double Elapsed() const;

  /// Records the final cost of the returned path at `time_s` (an improvement the last poll
  /// missed) and fills progress, convergence_time_s and last_improvement_s of `result`, and,
  /// on a budget of iterations, stopped_by and extra["condition_calls"].
  void Finish(double final_cost, double time_s, method::MethodResult* result);

 private:
  void Poll(double now_s);
  // The process's collision checks (geometry/check_count.h): a sample's work.
  double Checks() const;
  // Notes why the condition first said stop ("iterations" or "time_limit").
  void Stopped(const char* why);

  Clock::time_point start_;
  Clock::time_point deadline_;
  Clock::duration overrun_;  // allowed past the deadline before a wait is cut short
  std::function<double()> best_cost_;
  bool reported_ = false;  // progress came through Report()
  double poll_interval_s_;
  std::mutex gap_mutex_;           // guards the three below
  Clock::time_point last_call_{};  // of ShouldStop
  Clock::duration longest_gap_{};  // between two calls of ShouldStop
  Clock::duration second_gap_{};   // the second longest
  std::mutex mutex_;
  double last_poll_s_ = -1.0;
  std::vector<method::ProgressSample> progress_;
  long max_iterations_ = 0;
  std::atomic<long> calls_{0};
  std::string stopped_by_;  // guarded by gap_mutex_
};

}  // namespace planbench::planners::sampling
