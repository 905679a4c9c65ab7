#pragma once
/// One run of a configured method, as `plan` and every child of `planbench run` do it: Solve,
/// then the Ceres smoother when the configuration asks for it, and the record of both.

#include <cstdint>
#include <nlohmann/json_fwd.hpp>

#include "bench/record.h"
#include "geometry/problem.h"
#include "method/method.h"

namespace planbench::bench {

/// Solves `problem` with `method` (already validated by MakeMethod) within `budget`; with
/// `smooth` the result's path goes through planners::SmoothResult and the record's params say
/// `smooth: true`. Returns the run record (bench::MakeRecord); `result`, when given, receives
/// what the method returned after smoothing. On a scene with moving obstacles the run is driven
/// in closed loop (bench/closed_loop.h, with spec.closed_loop) and `smooth` has no effect.
nlohmann::json SolveAndRecord(method::Method& method, const geometry::Problem& problem,
                              RunSpec spec, bool smooth, method::MethodResult* result = nullptr);

}  // namespace planbench::bench
