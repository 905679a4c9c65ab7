#include "bench/solve.h"

#include <nlohmann/json.hpp>

#include "planners/smoothing/smoother.h"

namespace planbench::bench {

nlohmann::json SolveAndRecord(method::Method& method, const geometry::Problem& problem,
                              RunSpec spec, bool smooth, method::MethodResult* out) {
  method::MethodResult result = method.Solve(problem, spec.budget, spec.seed);
  if (smooth) {
    spec.params["smooth"] = "true";
    planners::SmoothResult(problem, planners::SmootherOptions{}, &result);
  }
  nlohmann::json record = MakeRecord(spec, result, problem);
  if (out != nullptr) *out = std::move(result);
  return record;
}

}  // namespace planbench::bench
