#include "planners/reactive/dwa.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>

#include "geometry/world.h"
#include "maps/lattice.h"
#include "method/params.h"
#include "method/stopwatch.h"

namespace planbench::planners {
namespace {

using geometry::Pose2;
using geometry::Vec2;
constexpr double kInf = std::numeric_limits<double>::infinity();

double Wrap(double a) { return std::remainder(a, 2.0 * geometry::kPi); }

}  // namespace

std::string DwaOptions::Validate() const {
  if (!(max_accel > 0.0)) return "max_accel must be > 0";
  if (!(max_rot_accel > 0.0)) return "max_rot_accel must be > 0";
  if (v_samples < 2 || v_samples > 101) return "v_samples must be in [2, 101]";
  if (omega_samples < 2 || omega_samples > 201) return "omega_samples must be in [2, 201]";
  if (!(sim_step_s > 0.0)) return "sim_step_s must be > 0";
  if (!(heading_time_s > 0.0)) return "heading_time_s must be > 0";
  if (!(sim_time_s >= sim_step_s) || sim_time_s / sim_step_s > 1000)
    return "sim_time_s must be at least sim_step_s and at most 1000 of them";
  if (!(weight_heading >= 0.0) || !(weight_clearance >= 0.0) || !(weight_speed >= 0.0))
    return "the weights must be >= 0";
  if (!(clearance_max > 0.0)) return "clearance_max must be > 0";
  if (!(max_sim_time_s > 0.0) || !(control_dt > 0.0) || max_sim_time_s / control_dt > 1e7)
    return "max_sim_time_s must be > 0 and at most 10^7 control steps";
  if (!(mover_margin >= 0.0)) return "mover_margin must be >= 0";
  if (carrot_cells < 1 || carrot_cells > 100) return "carrot_cells must be in [1, 100]";
  if (!(control_dt > 0.0) || control_dt > 10.0) return "control_dt must be in (0, 10]";
  return "";
}

GoalField::GoalField(const geometry::Problem& problem) : problem_(problem) {
  const maps::Lattice lattice(problem);
  nx_ = lattice.nx();
  ny_ = lattice.ny();
  spacing_ = lattice.spacing();
  origin_ = problem.lattice_origin;
  const int n = lattice.num_cells();
  dist_.assign(n, kInf);
  next_.assign(n, -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  for (int c = 0; c < n; ++c) {
    if (lattice.IsState(c) && lattice.IsGoal(c)) {
      dist_[c] = geometry::Distance(lattice.Point(c), problem.goal);
      open.push({dist_[c], c});
    }
  }
  // Moves are symmetric (a swept straight segment), so the field grows from the goal outward.
  while (!open.empty()) {
    const auto [d, c] = open.top();
    open.pop();
    if (d > dist_[c]) continue;
    for (int dir = 0; dir < maps::Lattice::kDirections; ++dir) {
      const int32_t to = lattice.Move(c, dir);
      if (to == maps::Lattice::kBlocked) continue;
      const double nd = d + geometry::Distance(lattice.Point(c), lattice.Point(to));
      if (nd < dist_[to]) {
        dist_[to] = nd;
        next_[to] = c;
        open.push({nd, to});
      }
    }
  }
}

int GoalField::Entry(const Vec2& p) const {
  const int i0 = static_cast<int>(std::floor((p.x - origin_.x) / spacing_));
  const int j0 = static_cast<int>(std::floor((p.y - origin_.y) / spacing_));
  int best = -1;
  double best_d = kInf;
  for (int j = j0; j <= j0 + 1; ++j) {
    for (int i = i0; i <= i0 + 1; ++i) {
      if (i < 0 || j < 0 || i >= nx_ || j >= ny_) continue;
      const int c = j * nx_ + i;
      if (!std::isfinite(dist_[c])) continue;
      const Vec2 q{origin_.x + i * spacing_, origin_.y + j * spacing_};
      const double d = geometry::Distance(p, q) + dist_[c];
      if (d < best_d && problem_.world->IsMotionValid({p.x, p.y, 0.0}, {q.x, q.y, 0.0})) {
        best_d = d;
        best = c;
      }
    }
  }
  return best;
}

double GoalField::Distance(const Vec2& p) const {
  const int c = Entry(p);
  if (c < 0) return kInf;
  const Vec2 q{origin_.x + (c % nx_) * spacing_, origin_.y + (c / nx_) * spacing_};
  return geometry::Distance(p, q) + dist_[c];
}

bool GoalField::Carrot(const Vec2& p, int cells, Vec2* out) const {
  int c = Entry(p);
  if (c < 0) return false;
  for (int k = 0; k < cells && next_[c] >= 0; ++k) c = next_[c];
  if (next_[c] < 0) {  // a goal cell: the goal itself
    *out = problem_.goal;
    return true;
  }
  *out = {origin_.x + (c % nx_) * spacing_, origin_.y + (c / nx_) * spacing_};
  return true;
}

DwaController::DwaController(const geometry::Problem& problem, const DwaOptions& options,
                             double control_dt)
    : problem_(problem), options_(options), dt_(control_dt), model_(problem.robot.wheel_base) {
  if (options_.heading == DwaHeading::kGeodesic) field_ = std::make_unique<GoalField>(problem);
}

DwaController::~DwaController() = default;

double DwaController::HeadingScore(const Pose2& end) const {
  Vec2 target = problem_.goal;
  if (field_) {
    Vec2 carrot;
    if (field_->Carrot(end.position(), options_.carrot_cells, &carrot)) target = carrot;
  }
  const double dx = target.x - end.x, dy = target.y - end.y;
  if (std::hypot(dx, dy) < 1e-9) return 1.0;
  return 1.0 - std::abs(Wrap(std::atan2(dy, dx) - end.theta)) / geometry::kPi;
}

geometry::WheelSpeeds DwaController::Act(const Pose2& pose, double t) {
  const geometry::World& w = *problem_.world;
  const double vmax = problem_.robot.max_wheel_speed;
  const double half_base = 0.5 * problem_.robot.wheel_base;
  const double omega_max = vmax / half_base;
  // The movers as predicted from now: where they are, at their velocity over the last step.
  std::vector<geometry::MovingObstacle> movers;
  for (int i = 0; i < static_cast<int>(w.movers().size()); ++i) {
    geometry::MovingObstacle m;
    m.shape = w.MoverShapeAt(i, t);
    m.velocity = w.MoverVelocity(i, t, dt_);
    m.bounce = false;
    movers.push_back(std::move(m));
  }
  const geometry::World predicted(w.bounds(), w.robot_radius(), {}, movers);
  const bool has_movers = !movers.empty();
  // The dynamic window.
  const double v_lo = std::max(0.0, v_ - options_.max_accel * dt_);
  const double v_hi = std::min(vmax, v_ + options_.max_accel * dt_);
  const double w_lo = std::max(-omega_max, omega_ - options_.max_rot_accel * dt_);
  const double w_hi = std::min(omega_max, omega_ + options_.max_rot_accel * dt_);
  const int steps = static_cast<int>(std::ceil(options_.sim_time_s / options_.sim_step_s - 1e-9));
  double best = -kInf, best_v = 0.0, best_w = 0.0;
  double rot_best = -kInf, rot_w = 0.0;  // the fallback: a turn in place
  for (int a = 0; a < options_.v_samples; ++a) {
    const double v = v_lo + (v_hi - v_lo) * a / (options_.v_samples - 1);
    for (int b = 0; b < options_.omega_samples; ++b) {
      double om = w_lo + (w_hi - w_lo) * b / (options_.omega_samples - 1);
      // Within the wheels' limit: |v| + |omega| L / 2 <= top wheel speed.
      if (v + std::abs(om) * half_base > vmax + 1e-9) {
        om = std::copysign((vmax - v) / half_base, om);
        if (om < w_lo - 1e-12 || om > w_hi + 1e-12) continue;
      }
      const geometry::WheelSpeeds u = model_.FromTwist(v, om);
      // The first control step must be free, exactly.
      if (!w.IsArcValid(pose, u, dt_, model_)) continue;
      if (has_movers && !predicted.IsArcValidAt(pose, 0.0, u, dt_, model_)) continue;
      double clearance = kInf, travelled_to_contact = kInf;
      Pose2 end = pose;
      for (int k = 1; k <= steps; ++k) {
        const double s = std::min(options_.sim_time_s, k * options_.sim_step_s);
        end = model_.Propagate(pose, u, s);
        double c = w.Clearance(end.position());
        if (has_movers)
          c = std::min(c, predicted.Separation(end.position(), s) - options_.mover_margin);
        clearance = std::min(clearance, c);
        if (c <= 0.0) {
          travelled_to_contact = v * s;
          break;
        }
      }
      // Admissible: it can stop before the first predicted contact.
      if (std::isfinite(travelled_to_contact) &&
          v * v > 2.0 * options_.max_accel * travelled_to_contact)
        continue;
      const double heading = HeadingScore(
          model_.Propagate(pose, u, std::min(options_.heading_time_s, options_.sim_time_s)));
      const double clear =
          std::clamp(clearance, 0.0, options_.clearance_max) / options_.clearance_max;
      const double score = options_.weight_heading * heading + options_.weight_clearance * clear +
                           options_.weight_speed * v / vmax;
      if (score > best) best = score, best_v = v, best_w = om;
      if (v == 0.0 && heading > rot_best) rot_best = heading, rot_w = om;
    }
  }
  if (!(best > -kInf)) {
    best_v = 0.0;
    best_w = rot_best > -kInf ? rot_w : 0.0;
  }
  v_ = best_v;
  omega_ = best_w;
  return model_.FromTwist(best_v, best_w);
}

DwaMethod::DwaMethod() {
  params().DeclareChoice("heading", &options_.heading,
                         "heading term: geodesic (down the lattice distance field) or goal "
                         "(straight to the goal, the original)",
                         {{"geodesic", DwaHeading::kGeodesic}, {"goal", DwaHeading::kGoal}});
  params().Declare("max_accel", &options_.max_accel, "linear acceleration bound (units/s^2)",
                   method::Above(0.0));
  params().Declare("max_rot_accel", &options_.max_rot_accel, "angular acceleration bound (rad/s^2)",
                   method::Above(0.0));
  params().Declare("v_samples", &options_.v_samples, "linear speeds sampled in the window",
                   method::IntWithin(2, 101));
  params().Declare("omega_samples", &options_.omega_samples, "angular speeds sampled in the window",
                   method::IntWithin(2, 201));
  params().Declare("sim_time_s", &options_.sim_time_s, "prediction horizon of each arc (s)",
                   method::Above(0.0));
  params().Declare("sim_step_s", &options_.sim_step_s, "prediction sampling step (s)",
                   method::Above(0.0));
  params().Declare("heading_time_s", &options_.heading_time_s,
                   "the heading is scored at the arc's pose after this long (s)",
                   method::Above(0.0));
  params().Declare("weight_heading", &options_.weight_heading, "weight of the heading term",
                   method::AtLeast(0.0));
  params().Declare("weight_clearance", &options_.weight_clearance, "weight of the clearance term",
                   method::AtLeast(0.0));
  params().Declare("weight_speed", &options_.weight_speed, "weight of the speed term",
                   method::AtLeast(0.0));
  params().Declare("clearance_max", &options_.clearance_max,
                   "clearance that scores full marks (world units)", method::Above(0.0));
  params().Declare("mover_margin", &options_.mover_margin,
                   "extra size given to predicted movers (world units)", method::AtLeast(0.0));
  params().Declare("carrot_cells", &options_.carrot_cells,
                   "geodesic heading: lattice cells down the field to aim at",
                   method::IntWithin(1, 100));
  params().Declare("control_dt", &options_.control_dt,
                   "static scenes: the control step of its own loop (s)", method::Above(0.0));
  params().Declare("max_sim_time_s", &options_.max_sim_time_s,
                   "static scenes: simulated seconds of its own loop before a timeout",
                   method::Above(0.0));
}

method::Capabilities DwaMethod::capabilities() const {
  method::Capabilities c;
  c.kinematic = true;  // it drives the differential-drive arcs
  c.acts_step_by_step = true;
  return c;
}

std::unique_ptr<method::Controller> DwaMethod::MakeController(const geometry::Problem& problem,
                                                              double control_dt,
                                                              uint64_t /*seed*/) {
  return std::make_unique<DwaController>(problem, options_, control_dt);
}

method::MethodResult DwaMethod::Solve(const geometry::Problem& problem,
                                      const method::Budget& budget, uint64_t /*seed*/) {
  const method::Stopwatch clock;
  method::MethodResult result;
  if (!problem.world->IsValid(problem.start)) {
    result.status = method::Status::kInvalidStart;
    return result;
  }
  DwaController controller(problem, options_, options_.control_dt);
  const geometry::DiffDriveModel model(problem.robot.wheel_base);
  Pose2 pose = problem.start;
  result.path.push_back(pose);
  result.status = method::Status::kTimeout;
  long steps = 0;
  const long max_steps =
      static_cast<long>(std::ceil(options_.max_sim_time_s / options_.control_dt));
  while (!problem.InGoal(pose)) {
    if (steps >= max_steps) {
      result.stopped_by = "simulated_time";
      result.note = "dwa did not reach the goal in " + std::to_string(options_.max_sim_time_s) +
                    " simulated seconds (trapped where no admissible command improves its "
                    "objective: dwa is a local planner)";
      break;
    }
    if (clock.Passed(budget.time_limit_s) ||
        (budget.iterations > 0 && steps >= budget.iterations)) {
      result.stopped_by = budget.iterations > 0 && steps >= budget.iterations ? "iterations"
                          : budget.iterations > 0                             ? "time_limit"
                                                                              : "";
      result.note = "the budget ended before dwa reached the goal";
      break;
    }
    const geometry::WheelSpeeds u = controller.Act(pose, 0.0);
    ++steps;
    // Its first step is exactly free (DwaController), so the path stays collision-free; points
    // at most one world unit apart along each arc.
    const double len = std::abs(geometry::DiffDriveModel::LinearSpeed(u)) * options_.control_dt;
    const int pieces = std::max(1, static_cast<int>(std::ceil(len)));
    for (int k = 1; k <= pieces; ++k)
      result.path.push_back(model.Propagate(pose, u, options_.control_dt * k / pieces));
    pose = result.path.back();
  }
  if (problem.InGoal(pose)) {
    result.status = method::Status::kExact;
  } else {
    result.path.clear();  // the contract: no path unless solved (the steps are in extra)
  }
  result.extra["path_steps"] = static_cast<double>(steps);
  result.planning_time_s = clock.Seconds();
  if (result.status == method::Status::kExact) result.convergence_time_s = result.planning_time_s;
  return result;
}

}  // namespace planbench::planners
