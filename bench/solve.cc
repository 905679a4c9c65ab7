#include "bench/solve.h"

#include <nlohmann/json.hpp>

#include "bench/closed_loop.h"
#include "geometry/check_count.h"
#include "geometry/world.h"
#include "planners/smoothing/smoother.h"

namespace planbench::bench {

nlohmann::json SolveAndRecord(method::Method& method, const geometry::Problem& problem,
                              RunSpec spec, bool smooth, method::MethodResult* out) {
  const double checks_at_query = static_cast<double>(geometry::CollisionChecks());
  if (problem.world->HasMovers()) {
    // Closed loop: `plan` and `run` refuse a method that cannot drive before this point.
    if (!DrivesInClosedLoop(method.capabilities())) {
      return MakeFailureRecord(spec, method::Status::kCrash, 0.0,
                               ClosedLoopRefusal(spec.method, spec.scene));
    }
    method::MethodResult result;
    nlohmann::json record = RunClosedLoop(method, problem, spec, spec.closed_loop, &result);
    record["collision_checks"] = static_cast<double>(geometry::CollisionChecks()) - checks_at_query;
    if (out != nullptr) *out = std::move(result);
    return record;
  }
  method::MethodResult result = method.Solve(problem, spec.budget, spec.seed);
  // The Solve's collision checks, and its samples' counts from the query's start (the methods
  // sample the process's count).
  result.collision_checks = static_cast<double>(geometry::CollisionChecks()) - checks_at_query;
  for (auto& s : result.progress)
    if (s.checks) *s.checks -= checks_at_query;
  for (auto& e : result.learning_curve)
    if (e.checks) *e.checks -= checks_at_query;
  if (smooth) {
    spec.params["smooth"] = "true";
    planners::SmoothResult(problem, planners::SmootherOptions{}, &result);
  }
  nlohmann::json record = MakeRecord(spec, result, problem);
  if (out != nullptr) *out = std::move(result);
  return record;
}

}  // namespace planbench::bench
