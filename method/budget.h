#pragma once
/// What a method is given besides its problem (a budget) and how its query ended (a status).

#include <optional>
#include <string>

namespace planbench::method {

/// The longest time limit (and runner grace) accepted, in seconds: about 11.6 days. Beyond some
/// 292 years a deadline overflows the clock's nanoseconds and every run is an instant timeout;
/// this bound leaves the sums of limit, grace and start time far from that.
constexpr double kMaxTimeLimitS = 1e6;
/// The largest memory limit accepted, in MB (1 TB): the runner's byte count must fit rlim_t.
constexpr double kMaxMemoryLimitMb = 1e6;

/// Resources a method may spend on one query.
struct Budget {
  double time_limit_s = 1.0;      ///< wall time for the whole query (learners: training + rollout)
  long max_episodes = 5000;       ///< learners: training episodes
  double memory_limit_mb = 4096;  ///< enforced by the runner, recorded by everyone
  /// A budget of work for the planners (0: none, the time limit alone): the iterations of the
  /// planner's own loop, counted as OMPL's IterationTerminationCondition counts them (calls of
  /// the termination condition), or a grid search's expansions. A loaded machine cannot change
  /// it: with a fixed seed the same iterations run and the same path comes back. The time limit
  /// stays the safety net, and a run it ends says so (MethodResult::stopped_by).
  long iterations = 0;

  /// Returns an empty string when valid, else the name of the bad field and why.
  std::string Validate() const;
};

/// How a query ended, after OMPL's PlannerStatus, with `infeasible` for proven-unreachable goals.
enum class Status {
  kExact,
  kApproximate,
  kTimeout,
  kInfeasible,
  kInvalidStart,
  kInvalidGoal,
  kCrash,
  /// A closed-loop run's robot touched an obstacle, static or moving, or left the bounds.
  kCollision
};

/// Lower-case name used in run records: exact, approximate, timeout, ..., collision.
const char* ToString(Status status);
/// Parses a name written by ToString.
std::optional<Status> StatusFromString(const std::string& name);

}  // namespace planbench::method
