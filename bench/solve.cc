#include "bench/solve.h"

#include <nlohmann/json.hpp>

#include "geometry/check_count.h"
#include "planners/smoothing/smoother.h"

namespace planbench::bench {

nlohmann::json SolveAndRecord(method::Method& method, const geometry::Problem& problem,
                              RunSpec spec, bool smooth, method::MethodResult* out) {
  const double checks_at_query = static_cast<double>(geometry::CollisionChecks());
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
