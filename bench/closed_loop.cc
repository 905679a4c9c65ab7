#include "bench/closed_loop.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bench/registry.h"
#include "bench/replanner.h"
#include "bench/tracker.h"
#include "geometry/diff_drive.h"
#include "geometry/metrics.h"
#include "geometry/planar.h"
#include "geometry/world.h"
#include "method/params.h"
#include "method/stopwatch.h"

namespace planbench::bench {
namespace {

using geometry::Pose2;
using geometry::Vec2;
using geometry::WheelSpeeds;
constexpr double kInf = std::numeric_limits<double>::infinity();

bool ParseNumber(const std::string& text, double* out) {
  std::istringstream in(text);
  double v;
  if (!(in >> v) || !(in >> std::ws).eof() || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

/// The robot's signed distance to the bounds (negative outside them).
double BoundsDistance(const geometry::World& w, const Vec2& p) {
  const auto& b = w.bounds();
  const double r = w.robot_radius();
  return std::min({p.x - r - b.x_min, b.x_max - p.x - r, p.y - r - b.y_min, b.y_max - p.y - r});
}

/// What the robot at p, just past its first contact at time t, touches: a mover first (the
/// static world was free at the contact's start when a mover is touched), then the bounds, then
/// the nearest static obstacle.
std::string NameContact(const geometry::World& w, const Vec2& p, double t) {
  const int m = w.MoverHitAt(p, t);
  if (m >= 0) return "moving " + std::to_string(m + 1);
  if (BoundsDistance(w, p) < 0.0) return "bounds";
  double best = kInf;
  size_t best_i = 0;
  for (size_t i = 0; i < w.obstacles().size(); ++i) {
    const double d = ObstacleDistance(w.obstacles()[i], p);
    if (d < best) best = d, best_i = i;
  }
  if (w.obstacles().empty() || best > w.robot_radius() + 1e-6) {
    // Grazing within the checks' tolerance: the nearest of the bounds and the obstacles.
    if (w.obstacles().empty() || BoundsDistance(w, p) < best - w.robot_radius()) return "bounds";
  }
  return "static " + std::to_string(best_i + 1);
}

/// The state the simulator steps.
class Stepper {
 public:
  Stepper(const geometry::Problem& problem, const ClosedLoopOptions& options,
          ClosedLoopOutcome* out)
      : p_(problem), w_(*problem.world), o_(options), model_(problem.robot.wheel_base), out_(out) {}

  /// Drives u from (pose, t) for h seconds; false when the run ended inside (goal, collision).
  bool Drive(Pose2* pose, double* t, WheelSpeeds u, double h) {
    if (!(h > 0.0)) return true;
    if (!w_.IsArcValidAt(*pose, *t, u, h, model_)) {
      // The first contact: a prefix of the arc is valid up to it, invalid after.
      double lo = 0.0, hi = h;
      for (int k = 0; k < 60 && hi - lo > 1e-9; ++k) {
        const double mid = 0.5 * (lo + hi);
        (w_.IsArcValidAt(*pose, *t, u, mid, model_) ? lo : hi) = mid;
      }
      const Pose2 at = model_.Propagate(*pose, u, hi);
      Sample(*pose, *t, u, lo);
      AddArc(*pose, u, lo);
      out_->end = ClosedLoopOutcome::End::kCollision;
      out_->collision_obstacle = NameContact(w_, at.position(), *t + hi);
      out_->collision_t = *t + hi;
      *pose = model_.Propagate(*pose, u, lo);
      *t += lo;
      out_->trajectory.push_back({*pose, *t});
      return false;
    }
    // The goal, at the step's end or at one of three instants inside it.
    double run = h;
    for (int k = 1; k <= 4; ++k) {
      const double s = h * k / 4;
      if (p_.InGoal(model_.Propagate(*pose, u, s))) {
        run = s;
        break;
      }
    }
    Sample(*pose, *t, u, run);
    AddArc(*pose, u, run);
    *pose = model_.Propagate(*pose, u, run);
    *t += run;
    out_->trajectory.push_back({*pose, *t});
    if (p_.InGoal(*pose)) {
      out_->end = ClosedLoopOutcome::End::kGoal;
      out_->time_to_goal_s = *t;
      return false;
    }
    return true;
  }

 private:
  /// Separation and danger time over the step, at its end and three instants inside.
  void Sample(const Pose2& pose, double t, WheelSpeeds u, double h) {
    if (!w_.HasMovers() || !(h > 0.0)) return;
    for (int k = 1; k <= 4; ++k) {
      const double s = h * k / 4;
      const double sep = w_.Separation(model_.Propagate(pose, u, s).position(), t + s);
      out_->min_separation = std::min(out_->min_separation, sep);
      if (sep < o_.safety_distance) out_->danger_time_s += h / 4;
    }
  }

  /// The arc's points into the path, at most one world unit apart.
  void AddArc(const Pose2& pose, WheelSpeeds u, double h) {
    const double len = std::abs(geometry::DiffDriveModel::LinearSpeed(u)) * h;
    const int pieces = std::max(1, static_cast<int>(std::ceil(len / 1.0)));
    for (int k = 1; k <= pieces; ++k)
      out_->path.push_back(model_.Propagate(pose, u, h * k / pieces));
  }

  const geometry::Problem& p_;
  const geometry::World& w_;
  const ClosedLoopOptions& o_;
  geometry::DiffDriveModel model_;
  ClosedLoopOutcome* out_;
};

}  // namespace

std::string ClosedLoopOptions::Validate() const {
  if (!(control_dt > 0.0) || control_dt > 10.0) return "control_dt must be in (0, 10] s";
  if (!(max_sim_time_s > 0.0) || max_sim_time_s > 1e5) return "max_sim_time_s must be in (0, 1e5]";
  if (max_sim_time_s / control_dt > 1e7) return "max_sim_time_s / control_dt must be at most 1e7";
  if (!(safety_distance >= 0.0)) return "safety_distance must be >= 0";
  if (!(horizon_s >= 0.0) || horizon_s > 100.0) return "horizon_s must be in [0, 100]";
  if (!(replan_period_s > 0.0)) return "replan_period_s must be > 0";
  if (!(replan_time_s > 0.0) || replan_time_s > 60.0) return "replan_time_s must be in (0, 60]";
  if (!(tracking_margin >= 0.0)) return "tracking_margin must be >= 0";
  if (!(lookahead > 0.0)) return "lookahead must be > 0";
  return "";
}

std::string ClosedLoopOptions::Set(const std::string& key, const std::string& value) {
  const std::map<std::string, double*> numbers = {
      {"control_dt", &control_dt},           {"max_sim_time_s", &max_sim_time_s},
      {"safety_distance", &safety_distance}, {"horizon_s", &horizon_s},
      {"replan_period_s", &replan_period_s}, {"replan_time_s", &replan_time_s},
      {"tracking_margin", &tracking_margin}, {"lookahead", &lookahead}};
  if (const auto it = numbers.find(key); it != numbers.end()) {
    if (!ParseNumber(value, it->second)) return key + " must be a number, not '" + value + "'";
    return "";
  }
  if (key == "realtime") {
    if (value != "true" && value != "false") return "realtime must be true or false";
    realtime = value == "true";
    return "";
  }
  if (key == "prediction") {
    if (value == "current") {
      prediction = Prediction::kCurrent;
    } else if (value == "constant_velocity") {
      prediction = Prediction::kConstantVelocity;
    } else {
      return "prediction must be current or constant_velocity, not '" + value + "'";
    }
    return "";
  }
  std::vector<std::string> names;
  for (const auto& [k, v] : Values()) names.push_back(k);
  const std::string near = method::NearestName(key, names);
  return "unknown closed-loop option '" + key + "'" +
         (near.empty() ? "" : " (did you mean " + near + "?)") + "; " +
         method::ParamSet::ExpectsOneOf(names);
}

std::map<std::string, std::string> ClosedLoopOptions::Values() const {
  const auto num = [](double v) { return method::FormatNumber(v); };
  return {{"control_dt", num(control_dt)},
          {"max_sim_time_s", num(max_sim_time_s)},
          {"realtime", realtime ? "true" : "false"},
          {"safety_distance", num(safety_distance)},
          {"prediction", prediction == Prediction::kCurrent ? "current" : "constant_velocity"},
          {"horizon_s", num(horizon_s)},
          {"replan_period_s", num(replan_period_s)},
          {"replan_time_s", num(replan_time_s)},
          {"tracking_margin", num(tracking_margin)},
          {"lookahead", num(lookahead)}};
}

double ObstacleDistance(const geometry::Obstacle& o, const Vec2& p) {
  if (const auto* c = std::get_if<geometry::Circle>(&o))
    return std::hypot(p.x - c->cx, p.y - c->cy) - c->r;
  if (const auto* b = std::get_if<geometry::Box>(&o)) {
    return geometry::planar::PolygonSignedDistance(
        {{b->x_min, b->y_min}, {b->x_max, b->y_min}, {b->x_max, b->y_max}, {b->x_min, b->y_max}},
        p);
  }
  return geometry::planar::PolygonSignedDistance(
      geometry::CounterClockwise(std::get<geometry::Polygon>(o).vertices), p);
}

bool TrajectoryIsFree(const geometry::World& world, double wheel_base,
                      const std::vector<TrajectoryPoint>& trajectory, std::string* why) {
  const geometry::DiffDriveModel model(wheel_base);
  for (size_t k = 0; k + 1 < trajectory.size(); ++k) {
    const Pose2& a = trajectory[k].pose;
    const Pose2& b = trajectory[k + 1].pose;
    const double h = trajectory[k + 1].t - trajectory[k].t;
    const std::string at =
        "step " + std::to_string(k + 1) + " (t = " + method::FormatNumber(trajectory[k].t) + " s)";
    if (!(h >= 0.0)) {
      *why = at + ": time runs backwards";
      return false;
    }
    if (h == 0.0) {
      if (std::hypot(b.x - a.x, b.y - a.y) > 1e-9) {
        *why = at + ": the robot jumps";
        return false;
      }
      continue;
    }
    const double dtheta = std::remainder(b.theta - a.theta, 2.0 * geometry::kPi);
    const double cx = b.x - a.x, cy = b.y - a.y, chord = std::hypot(cx, cy);
    const double mid = a.theta + 0.5 * dtheta;
    const double sign = cx * std::cos(mid) + cy * std::sin(mid) < 0.0 ? -1.0 : 1.0;
    const double half = std::abs(std::sin(0.5 * dtheta));
    const double v =
        sign * (half < 1e-12 ? chord / h : std::abs(dtheta / h) * chord / (2.0 * half));
    const WheelSpeeds u = model.FromTwist(v, dtheta / h);
    const Pose2 end = model.Propagate(a, u, h);
    if (std::hypot(end.x - b.x, end.y - b.y) > 1e-6 * (1.0 + chord)) {
      *why = at + ": the two poses are not joined by an arc of the differential drive";
      return false;
    }
    if (!world.IsArcValidAt(a, trajectory[k].t, u, h, model)) {
      *why = at + ": the arc collides";
      return false;
    }
  }
  return true;
}

ClosedLoopOutcome Simulate(const geometry::Problem& problem, method::Controller& controller,
                           const ClosedLoopOptions& options, double wall_limit_s) {
  const method::Stopwatch wall;
  ClosedLoopOutcome out;
  out.min_separation = kInf;
  Pose2 pose = problem.start;
  double t = 0.0;
  out.trajectory.push_back({pose, t});
  out.path.push_back(pose);
  if (problem.world->HasMovers())
    out.min_separation = problem.world->Separation(pose.position(), 0.0);
  if (!problem.world->IsValidAt(pose, 0.0)) {
    out.end = ClosedLoopOutcome::End::kCollision;
    out.collision_obstacle = NameContact(*problem.world, pose.position(), 0.0);
    out.wall_s = wall.Seconds();
    return out;
  }
  if (problem.InGoal(pose)) {
    out.end = ClosedLoopOutcome::End::kGoal;
    out.time_to_goal_s = 0.0;
    out.wall_s = wall.Seconds();
    return out;
  }
  Stepper stepper(problem, options, &out);
  WheelSpeeds last{0.0, 0.0};
  double decision_sum = 0.0;
  const double dt = options.control_dt;
  const long steps = static_cast<long>(std::ceil(options.max_sim_time_s / dt - 1e-9));
  for (long k = 0; k < steps; ++k) {
    if (wall.Passed(wall_limit_s)) {
      out.end = ClosedLoopOutcome::End::kWallTimeout;
      break;
    }
    const method::Stopwatch decision;
    WheelSpeeds u = controller.Act(pose, t);
    const double d = decision.Seconds();
    // A controller may not exceed the robot's wheels: the simulator saturates what it asks.
    const double vmax = problem.robot.max_wheel_speed;
    u = {std::clamp(u.left, -vmax, vmax), std::clamp(u.right, -vmax, vmax)};
    if (!std::isfinite(u.left) || !std::isfinite(u.right)) u = {0.0, 0.0};
    ++out.decisions;
    decision_sum += d;
    out.decision_max_s = std::max(out.decision_max_s, d);
    if (d > dt) {
      ++out.overruns;
      // On a robot the last command goes on while the decision overruns.
      if (options.realtime && !stepper.Drive(&pose, &t, last, d - dt)) break;
    }
    const double h = std::min(dt, options.max_sim_time_s - t);
    if (!(h > 0.0)) break;
    if (!stepper.Drive(&pose, &t, u, h)) break;
    last = u;
    if (t >= options.max_sim_time_s - 1e-12) break;
  }
  if (out.decisions > 0) out.decision_mean_s = decision_sum / static_cast<double>(out.decisions);
  out.wall_s = wall.Seconds();
  return out;
}

namespace {

/// The lattice learners (q-learning, the DQN family, a3c): they learn a static plan, a lattice
/// path. The continuous learners (ddpg, hrl-ddpg) drive the arcs themselves and are to act step by
/// step among the movers; they do not drive in closed loop yet.
bool DrivesStaticPlanBlind(const method::Capabilities& c) { return c.learns && !c.kinematic; }

/// A lattice learner's static plan, followed blind (issue 20: "the baseline of a learned plan
/// that does not look"): the pure-pursuit tracker the replanning executor uses, on the one path
/// the learner returned for the static scene, never replanned whatever the movers do.
class BlindPlanController : public method::Controller {
 public:
  /// A lattice path is a polyline that a differential drive can follow exactly, turning in place
  /// at each vertex and driving straight: the tracker turns in place whenever its target lies
  /// more than this off the heading, so the drive keeps to the path the learner checked instead
  /// of arcing off it (whose corners may lie at the static obstacles' edge).
  static constexpr double kTurnInPlaceAbove = 0.01;
  /// And it drives onto each vertex (within this) before it turns, so that no corner is cut.
  static constexpr double kReached = 0.01;
  BlindPlanController(const geometry::Robot& robot, const ClosedLoopOptions& o, geometry::Path plan)
      : tracker_(robot, o.control_dt, o.lookahead, kTurnInPlaceAbove, kReached) {
    tracker_.SetPath(std::move(plan));
  }
  geometry::WheelSpeeds Act(const geometry::Pose2& pose, double /*t*/) override {
    return tracker_.Track(pose);
  }

 private:
  PurePursuit tracker_;
};

}  // namespace

bool DrivesInClosedLoop(const method::Capabilities& c) {
  return c.acts_step_by_step || c.replans || DrivesStaticPlanBlind(c);
}

std::string ClosedLoopRefusal(const std::string& name, const std::string& scene) {
  std::string can;
  for (const auto& info : AllMethods()) {
    const auto m = info.make();
    if (!m || !DrivesInClosedLoop(m->capabilities())) continue;
    can += (can.empty() ? "" : ", ") + info.name;
  }
  return name + " cannot drive in closed loop, which scene '" + scene +
         "' needs for its moving obstacles: the methods that can are " + can;
}

nlohmann::json RunClosedLoop(method::Method& method, const geometry::Problem& problem,
                             const RunSpec& spec, const ClosedLoopOptions& options,
                             method::MethodResult* result_out) {
  const method::Stopwatch clock;
  const method::Capabilities caps = method.capabilities();
  method::MethodResult result;
  ClosedLoopOutcome outcome;
  std::map<std::string, double> executor_extra;
  if (caps.acts_step_by_step) {
    auto controller = method.MakeController(problem, options.control_dt, spec.seed);
    if (!controller) {
      result.status = method::Status::kCrash;
      result.note = spec.method + " declares that it acts step by step but made no controller";
    } else {
      outcome = Simulate(problem, *controller, options, spec.budget.time_limit_s);
    }
  } else if (DrivesStaticPlanBlind(caps)) {
    // The learner trains and plans on the static scene (its Solve sees the static obstacles
    // only: World::IsValid ignores the movers), within the run's budget; the drive gets what of
    // the wall-time budget is left. A failed plan is not driven: the run ends with its status.
    const method::MethodResult plan = method.Solve(problem, spec.budget, spec.seed);
    executor_extra["static_plan_s"] = plan.planning_time_s;
    if (plan.convergence_episodes)
      executor_extra["static_plan_convergence_episodes"] =
          static_cast<double>(*plan.convergence_episodes);
    if (!plan.path.empty()) executor_extra["static_plan_length"] = geometry::PathLength(plan.path);
    if (plan.status == method::Status::kExact && !plan.path.empty()) {
      BlindPlanController controller(problem.robot, options, plan.path);
      outcome = Simulate(problem, controller, options,
                         std::max(1e-3, spec.budget.time_limit_s - clock.Seconds()));
    } else {
      result.status = plan.status;
      result.note = "the static plan it would drive failed (" +
                    std::string(method::ToString(plan.status)) + "): " + plan.note;
      outcome.trajectory = {{problem.start, 0.0}};
      outcome.path = {problem.start};
      outcome.min_separation = std::numeric_limits<double>::infinity();
    }
  } else {
    ReplanningController controller(method, problem, options, spec.budget, spec.seed);
    outcome = Simulate(problem, controller, options, spec.budget.time_limit_s);
    executor_extra = controller.Stats();
  }
  if (result.note.empty()) {
    switch (outcome.end) {
      case ClosedLoopOutcome::End::kGoal:
        result.status = method::Status::kExact;
        break;
      case ClosedLoopOutcome::End::kCollision:
        result.status = method::Status::kCollision;
        result.note = "collided with " + outcome.collision_obstacle +
                      " at t = " + method::FormatNumber(outcome.collision_t) + " s";
        break;
      case ClosedLoopOutcome::End::kSimTimeout:
        result.status = method::Status::kTimeout;
        result.note = "the goal was not reached within max_sim_time_s = " +
                      method::FormatNumber(options.max_sim_time_s) + " s of simulated time";
        break;
      case ClosedLoopOutcome::End::kWallTimeout:
        result.status = method::Status::kTimeout;
        result.note = "the wall-time budget of " + method::FormatNumber(spec.budget.time_limit_s) +
                      " s ended the closed-loop run";
        break;
    }
    result.path = outcome.path;
  }
  result.extra = executor_extra;
  result.extra["path_steps"] =
      static_cast<double>(std::max<size_t>(outcome.trajectory.size(), 1) - 1);
  result.planning_time_s = clock.Seconds();
  RunSpec with_loop = spec;
  for (const auto& [k, v] : options.Values()) with_loop.params["closed_loop." + k] = v;
  nlohmann::json record = MakeRecord(with_loop, result, problem);
  // SPL (Anderson et al., "On Evaluation of Embodied Navigation Agents", 2018): success weighted
  // by the static optimum over the driven length. The optimum is Theta*'s any-angle length in
  // the static world (a close upper bound of the true one; the ratio is capped at 1).
  std::optional<double> optimum;
  std::string error;
  if (auto theta = MakeMethod("theta-star", {}, &error)) {
    method::Budget b;
    b.time_limit_s = 10.0;
    const method::MethodResult opt = theta->Solve(problem, b, spec.seed);
    if (opt.status == method::Status::kExact && !opt.path.empty())
      optimum = geometry::PathLength(opt.path);
  }
  AddClosedLoopFields(outcome, optimum, record.value("solved", false), &record);
  if (result_out != nullptr) *result_out = std::move(result);
  return record;
}

}  // namespace planbench::bench
