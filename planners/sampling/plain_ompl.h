#pragma once
/// The plain OMPL program that planbench's OMPL adapter is measured against (issue 13, "lower
/// overhead around OMPL"): what a user of OMPL alone would write for the same query, behind an
/// OMPL-free header so that the micro-benchmarks can run it beside the adapter.

#include <cstdint>

#include "geometry/pose.h"
#include "geometry/problem.h"
#include "planners/sampling/geometric_planner.h"

namespace planbench::planners {

/// RRT* (or Informed RRT*, or RRT-Connect) to its first solution with OMPL alone: the plane bounded
/// by the centres that keep the disc inside the world, World::IsValid and World::IsMotionValid as
/// checker and motion validator, the goal point with the tolerance, path length with a
/// threshold that any solution meets, the planner parameters of `options`, OMPL seeded as
/// OmplRun does, and a `time_limit_s` termination condition. Nothing else: no record, no
/// re-check, no progress. Returns the path (start first), empty when none was found.
geometry::Path PlainOmplFirstSolution(const geometry::Problem& problem, GeometricPlanner planner,
                                      const GeometricPlannerOptions& options, uint64_t seed,
                                      double time_limit_s);

}  // namespace planbench::planners
