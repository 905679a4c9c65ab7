#pragma once
/// The shared vocabulary of every planner and learner: a planning problem, a budget and a status.
/// It lives at the bottom of the dependency chain so that methods never depend on bench/.

#include <memory>
#include <optional>
#include <string>

#include "geometry/pose.h"
#include "geometry/shapes.h"

namespace planbench::geometry {

class World;

/// One planning query: take the robot from `start` to within `goal_tolerance` of `goal`.
struct Problem {
  std::shared_ptr<const World> world;  ///< collision model shared by every method
  Robot robot;
  Pose2 start;
  Vec2 goal;
  double goal_tolerance = 2.5;
  double lattice_spacing = 5.0;   ///< the grid of the lattice methods (maps::Lattice)
  Vec2 lattice_origin{0.0, 0.0};  ///< world position of lattice point (0, 0)
  std::string scene_name;

  /// Whether a pose is within the goal tolerance.
  bool InGoal(const Pose2& p) const;
};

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
  kCrash
};

/// Lower-case name used in run records: exact, approximate, timeout, ...
const char* ToString(Status status);
/// Parses a name written by ToString.
std::optional<Status> StatusFromString(const std::string& name);
/// Whether the status counts as solved: only an exact solution does (an approximate one ends
/// outside the goal region).
inline bool IsSolved(Status s) { return s == Status::kExact; }

}  // namespace planbench::geometry
