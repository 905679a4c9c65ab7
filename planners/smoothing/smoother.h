#pragma once
/// A Ceres path smoother for any method's path: an elastic band (Quinlan & Khatib, "Elastic
/// bands: connecting path planning and control", ICRA 1993) solved as nonlinear least squares,
/// with the World's clearance as the obstacle term and the World as the final judge.

#include <string>

#include "geometry/problem.h"
#include "method/method.h"

namespace planbench::planners {

/// Options of the smoother; every field has a default, Validate() names a bad one. Weights are
/// of continuous energies (curvature squared, length, penalty) so they do not depend on spacing.
struct SmootherOptions {
  double spacing = 0.0;            ///< resampling distance, world units (0: half a robot radius)
  double smoothness_weight = 1.0;  ///< on the integral of squared curvature
  double length_weight = 1.0;      ///< on the integral of squared speed (tension)
  double obstacle_weight = 100.0;  ///< on the integral of the squared clearance shortfall
  double clearance_margin = 0.0;   ///< penalised below this clearance (0: a tenth of a radius)
  int max_iterations = 100;        ///< Levenberg-Marquardt iterations per round
  int max_rounds = 3;              ///< a colliding result is re-solved with 4x the obstacle weight
  /// Returns an empty string when valid, else the bad field and why.
  std::string Validate() const;
};

/// What one call did, after ceres::Solver::Summary.
struct SmootherSummary {
  bool fell_back = true;  ///< the input was returned (see reason)
  std::string reason;     ///< why it fell back, empty when smoothed
  int waypoints = 0;      ///< after resampling, ends included
  int rounds = 0;
  int iterations = 0;                           ///< Ceres iterations over all rounds
  double initial_cost = 0.0, final_cost = 0.0;  ///< Ceres costs of the last round
  double input_length = 0.0, output_length = 0.0;
  double input_corner = 0.0, output_corner = 0.0;  ///< total corner, rad
  double time_s = 0.0;
  /// One line: waypoints, rounds, cost, length and corner before and after, and the outcome.
  std::string BriefReport() const;
};

/// Smooths `path` (start to goal region) for `problem`: resamples every segment at the spacing
/// (so the resampled polyline is the input itself), frees the interior waypoints and minimises
/// curvature, length and a clearance penalty. The result is checked with the World (collision
/// free, same start, end in the goal region); a result that fails every round is never
/// returned: the input comes back and the summary says why.
geometry::Path SmoothPath(const geometry::Problem& problem, const geometry::Path& path,
                          const SmootherOptions& options, SmootherSummary* summary);

/// `--smooth` for a method's result: smooths an exact result's path in place, adds the time to
/// planning_time_s, and records the outcome in the note and in extra (smoothing_time_s,
/// smoothing_fell_back). Results without an exact path are left as they are, with a note.
void SmoothResult(const geometry::Problem& problem, const SmootherOptions& options,
                  method::MethodResult* result);

}  // namespace planbench::planners
