#include "planners/smoothing/smoother.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "geometry/metrics.h"
#include "geometry/world.h"
#include "method/params.h"
#include "method/stopwatch.h"

namespace planbench::planners {
namespace {

// Smoothness: the second difference of three consecutive waypoints p0, p1, p2 at spacing s,
//   r = sqrt(w / s^3) (p0 - 2 p1 + p2),
// so that sum |r|^2 = w sum |p''|^2 s ~ w * integral of squared curvature along the path
// (p'' ~ (p0 - 2 p1 + p2) / s^2 for a path parametrised by arc length).
struct SmoothnessResidual {
  explicit SmoothnessResidual(double scale) : scale(scale) {}
  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* p2, T* r) const {
    for (int k = 0; k < 2; ++k) r[k] = T(scale) * (p0[k] - T(2.0) * p1[k] + p2[k]);
    return true;
  }
  static ceres::CostFunction* Create(double weight, double spacing) {
    return new ceres::AutoDiffCostFunction<SmoothnessResidual, 2, 2, 2, 2>(
        new SmoothnessResidual(std::sqrt(weight / (spacing * spacing * spacing))));
  }
  double scale;
};

// Length (tension): the difference of two consecutive waypoints,
//   r = sqrt(w / s) (p1 - p0),
// so that sum |r|^2 = w sum |p'|^2 s ~ w * integral of squared speed. For a fixed number of
// waypoints it is smallest for the shortest path with evenly spaced waypoints, which keeps the
// waypoints from bunching while it pulls the path taut.
struct LengthResidual {
  explicit LengthResidual(double scale) : scale(scale) {}
  template <typename T>
  bool operator()(const T* p0, const T* p1, T* r) const {
    for (int k = 0; k < 2; ++k) r[k] = T(scale) * (p1[k] - p0[k]);
    return true;
  }
  static ceres::CostFunction* Create(double weight, double spacing) {
    return new ceres::AutoDiffCostFunction<LengthResidual, 2, 2, 2>(
        new LengthResidual(std::sqrt(weight / spacing)));
  }
  double scale;
};

// Obstacle clearance: the shortfall of the World's clearance to obstacles c(q) below the margin
// m at q, the mean of K = 1 or 2 waypoints (a waypoint, or the midpoint of a segment, so that
// segments cannot cut a corner between two waypoints that are each clear of it),
//   r = sqrt(w s) max(0, m - c(q)),   dr/dp_k = -sqrt(w s) grad c(q) / K  where c(q) < m,
// so that sum r^2 ~ w * integral of the squared shortfall. (The world's bounds are not a
// residual but bounds on the waypoints' coordinates: touching them is allowed, and the paper's
// start and goal do.) c comes from FCL through World, which is not templated on Ceres' Jet type,
// so this residual cannot be auto-differentiated. Its gradient is written by hand: the
// residual is flat (zero) wherever c >= m, which is most of the path, so only there one
// clearance query is made; elsewhere grad c comes from central differences of c (4 queries for
// every block together, where ceres::NumericDiffCostFunction would make 4 per block, penalty or
// not). c is 1-Lipschitz with gradient the unit vector away from the nearest obstacle point,
// smooth except on the medial axis, so central differences are accurate (error O(h^2)) wherever
// the gradient exists.
class ClearanceCost : public ceres::CostFunction {
 public:
  ClearanceCost(const geometry::World& world, double margin, double weight, double spacing,
                int blocks)
      : world_(world), margin_(margin), scale_(std::sqrt(weight * spacing)), blocks_(blocks) {
    set_num_residuals(1);
    for (int k = 0; k < blocks; ++k) mutable_parameter_block_sizes()->push_back(2);
  }
  // At a waypoint (one block) or at a segment's midpoint (two blocks).
  static ceres::CostFunction* AtPoint(const geometry::World& world, double margin, double weight,
                                      double spacing) {
    return new ClearanceCost(world, margin, weight, spacing, 1);
  }
  static ceres::CostFunction* AtMidpoint(const geometry::World& world, double margin, double weight,
                                         double spacing) {
    return new ClearanceCost(world, margin, weight, spacing, 2);
  }

  bool Evaluate(double const* const* p, double* r, double** jacobians) const override {
    geometry::Vec2 q{0.0, 0.0};
    for (int k = 0; k < blocks_; ++k) {
      q.x += p[k][0] / blocks_;
      q.y += p[k][1] / blocks_;
    }
    const double shortfall = margin_ - world_.ObstacleClearance(q);
    r[0] = scale_ * std::max(0.0, shortfall);
    if (jacobians == nullptr) return true;
    double gx = 0.0, gy = 0.0;
    if (shortfall > 0.0) {
      constexpr double h = 1e-5;
      gx = (world_.ObstacleClearance({q.x + h, q.y}) - world_.ObstacleClearance({q.x - h, q.y})) /
           (2.0 * h);
      gy = (world_.ObstacleClearance({q.x, q.y + h}) - world_.ObstacleClearance({q.x, q.y - h})) /
           (2.0 * h);
    }
    for (int k = 0; k < blocks_; ++k) {
      if (jacobians[k] == nullptr) continue;
      jacobians[k][0] = -scale_ * gx / blocks_;
      jacobians[k][1] = -scale_ * gy / blocks_;
    }
    return true;
  }

 private:
  const geometry::World& world_;
  double margin_, scale_;
  int blocks_;
};

// Every segment cut into pieces no longer than `spacing`; the input's vertices are kept, so the
// resampled polyline is the input path itself and starts collision-free.
std::vector<geometry::Vec2> Resample(const geometry::Path& path, double spacing) {
  std::vector<geometry::Vec2> points{path.front().position()};
  for (size_t i = 1; i < path.size(); ++i) {
    const geometry::Vec2 a = path[i - 1].position(), b = path[i].position();
    const double length = geometry::Distance(a, b);
    if (length == 0.0) continue;
    const int n = std::max(1, static_cast<int>(std::ceil(length / spacing - 1e-9)));
    for (int k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      points.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
  }
  return points;
}

}  // namespace

std::string SmootherOptions::Validate() const {
  const auto non_negative = method::AtLeast(0.0);
  const auto at_least_one = method::IntAtLeast(1);
  for (const auto& [name, bad] :
       {std::pair<const char*, std::string>{"spacing", non_negative(spacing)},
        {"smoothness_weight", non_negative(smoothness_weight)},
        {"length_weight", non_negative(length_weight)},
        {"obstacle_weight", non_negative(obstacle_weight)},
        {"clearance_margin", non_negative(clearance_margin)},
        {"max_iterations", at_least_one(max_iterations)},
        {"max_rounds", at_least_one(max_rounds)}}) {
    if (!bad.empty()) return std::string(name) + " " + bad;
  }
  if (smoothness_weight + length_weight == 0.0) {
    return "smoothness_weight and length_weight cannot both be 0";
  }
  return "";
}

std::string SmootherSummary::BriefReport() const {
  char line[320];
  std::snprintf(line, sizeof(line),
                "smoother: %d waypoints, %d rounds, %d iterations, cost %.4g -> %.4g, length "
                "%.2f -> %.2f, corner %.3f -> %.3f rad, %.1f ms, %s%s",
                waypoints, rounds, iterations, initial_cost, final_cost, input_length,
                output_length, input_corner, output_corner, 1e3 * time_s,
                fell_back ? "fell back to the input: " : "smoothed path collision-free",
                reason.c_str());
  return line;
}

geometry::Path SmoothPath(const geometry::Problem& problem, const geometry::Path& path,
                          const SmootherOptions& options, SmootherSummary* summary) {
  const method::Stopwatch clock;
  SmootherSummary local;
  SmootherSummary& s = summary != nullptr ? *summary : local;
  s = SmootherSummary{};
  auto finish = [&](const geometry::Path& out) {
    s.output_length = geometry::PathLength(out);
    s.output_corner = geometry::TotalCorner(out);
    s.time_s = clock.Seconds();
    return out;
  };
  s.input_length = geometry::PathLength(path);
  s.input_corner = geometry::TotalCorner(path);
  if (const std::string bad = options.Validate(); !bad.empty()) {
    s.reason = "bad options: " + bad;
    return finish(path);
  }
  if (path.size() < 2) {
    s.reason = "nothing to smooth";
    return finish(path);
  }
  const geometry::World& world = *problem.world;
  const double radius = world.robot_radius();
  const double spacing = options.spacing > 0.0 ? options.spacing : 0.5 * radius;
  const double margin = options.clearance_margin > 0.0 ? options.clearance_margin : 0.1 * radius;
  const std::vector<geometry::Vec2> initial = Resample(path, spacing);
  const int n = static_cast<int>(initial.size());
  s.waypoints = n;
  if (n < 3) {
    s.reason = "a single segment has no interior waypoint";
    return finish(path);
  }

  double obstacle_weight = options.obstacle_weight;
  for (int round = 0; round < options.max_rounds; ++round, obstacle_weight *= 4.0) {
    s.rounds = round + 1;
    std::vector<double> xy(2 * n);
    for (int i = 0; i < n; ++i) {
      xy[2 * i] = initial[i].x;
      xy[2 * i + 1] = initial[i].y;
    }
    auto p = [&](int i) { return &xy[2 * i]; };
    ceres::Problem ceres_problem;
    // The disc stays inside the world when its centre stays in the bounds shrunk by its radius.
    const geometry::Bounds& b = world.bounds();
    for (int i = 0; i < n; ++i) {
      ceres_problem.AddParameterBlock(p(i), 2);
      ceres_problem.SetParameterLowerBound(p(i), 0, b.x_min + radius);
      ceres_problem.SetParameterUpperBound(p(i), 0, b.x_max - radius);
      ceres_problem.SetParameterLowerBound(p(i), 1, b.y_min + radius);
      ceres_problem.SetParameterUpperBound(p(i), 1, b.y_max - radius);
    }
    ceres_problem.SetParameterBlockConstant(p(0));      // the start
    ceres_problem.SetParameterBlockConstant(p(n - 1));  // the end, inside the goal region
    for (int i = 0; i + 1 < n; ++i) {
      if (options.length_weight > 0.0) {
        ceres_problem.AddResidualBlock(LengthResidual::Create(options.length_weight, spacing),
                                       nullptr, p(i), p(i + 1));
      }
      if (obstacle_weight > 0.0) {
        ceres_problem.AddResidualBlock(
            ClearanceCost::AtMidpoint(world, margin, obstacle_weight, spacing), nullptr, p(i),
            p(i + 1));
      }
      if (i >= 1 && obstacle_weight > 0.0) {
        ceres_problem.AddResidualBlock(
            ClearanceCost::AtPoint(world, margin, obstacle_weight, spacing), nullptr, p(i));
      }
      if (i >= 1 && options.smoothness_weight > 0.0) {
        ceres_problem.AddResidualBlock(
            SmoothnessResidual::Create(options.smoothness_weight, spacing), nullptr, p(i - 1), p(i),
            p(i + 1));
      }
    }
    ceres::Solver::Options solver;
    solver.max_num_iterations = options.max_iterations;
    solver.num_threads = 1;
    solver.linear_solver_type = solver.sparse_linear_algebra_library_type == ceres::NO_SPARSE
                                    ? ceres::DENSE_QR
                                    : ceres::SPARSE_NORMAL_CHOLESKY;
    solver.logging_type = ceres::SILENT;
    ceres::Solver::Summary ceres_summary;
    ceres::Solve(solver, &ceres_problem, &ceres_summary);
    s.iterations += static_cast<int>(ceres_summary.iterations.size());
    s.initial_cost = ceres_summary.initial_cost;
    s.final_cost = ceres_summary.final_cost;

    geometry::Path out;
    out.push_back(problem.start);
    for (int i = 1; i < n; ++i) out.push_back({xy[2 * i], xy[2 * i + 1], 0.0});
    out.back() = {path.back().x, path.back().y, 0.0};
    geometry::AssignSegmentHeadings(out);
    if (geometry::CheckSolutionPath(problem, out).valid()) {
      s.fell_back = false;
      s.reason.clear();
      return finish(out);
    }
    s.reason = "every round's result collided (last obstacle weight " +
               std::to_string(obstacle_weight) + ")";
    if (obstacle_weight == 0.0) break;
  }
  return finish(path);
}

void SmoothResult(const geometry::Problem& problem, const SmootherOptions& options,
                  method::MethodResult* result) {
  auto add_note = [&](const std::string& text) {
    result->note += (result->note.empty() ? "" : "; ") + text;
  };
  if (result->status != method::Status::kExact || result->path.empty()) {
    add_note("smoother: no exact path to smooth");
    return;
  }
  SmootherSummary summary;
  result->path = SmoothPath(problem, result->path, options, &summary);
  result->planning_time_s += summary.time_s;
  result->extra["smoothing_time_s"] = summary.time_s;
  result->extra["smoothing_fell_back"] = summary.fell_back ? 1.0 : 0.0;
  add_note(summary.BriefReport());
}

}  // namespace planbench::planners
