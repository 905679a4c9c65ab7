#include "bench/replanner.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "bench/closed_loop.h"
#include "geometry/world.h"
#include "method/stopwatch.h"

namespace planbench::bench {
namespace {

using geometry::Obstacle;
using geometry::Vec2;

/// The obstacle grown by m: a box by m on every side, a circle's radius by m, a convex polygon
/// with its edges moved out by m (the mitred offset, which holds the rounded one).
Obstacle Grown(const Obstacle& o, double m) {
  if (m <= 0.0) return o;
  if (const auto* b = std::get_if<geometry::Box>(&o))
    return geometry::Box{b->x_min - m, b->y_min - m, b->x_max + m, b->y_max + m};
  if (const auto* c = std::get_if<geometry::Circle>(&o))
    return geometry::Circle{c->cx, c->cy, c->r + m};
  const auto v = geometry::CounterClockwise(std::get<geometry::Polygon>(o).vertices);
  geometry::Polygon out;
  const size_t n = v.size();
  const auto normal = [&](size_t i) {  // outward unit normal of edge i -> i + 1
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    return Vec2{(b.y - a.y) / len, -(b.x - a.x) / len};
  };
  for (size_t i = 0; i < n; ++i) {
    const Vec2 n1 = normal((i + n - 1) % n), n2 = normal(i);
    const double k = m / (1.0 + n1.x * n2.x + n1.y * n2.y);
    out.vertices.push_back({v[i].x + k * (n1.x + n2.x), v[i].y + k * (n1.y + n2.y)});
  }
  return out;
}

/// Half the diagonal of the shape's bounding box: how far it reaches from its centre, at most.
double Reach(const Obstacle& o) {
  const geometry::Bounds e = geometry::ShapeExtent(o);
  return 0.5 * std::hypot(e.width(), e.height());
}

bool Outside(const Obstacle& o, const geometry::Bounds& b) {
  const geometry::Bounds e = geometry::ShapeExtent(o);
  return e.x_max < b.x_min || e.x_min > b.x_max || e.y_max < b.y_min || e.y_min > b.y_max;
}

}  // namespace

ReplanningController::ReplanningController(method::Method& planner,
                                           const geometry::Problem& problem,
                                           const ClosedLoopOptions& options,
                                           const method::Budget& budget, uint64_t seed)
    : planner_(planner),
      problem_(problem),
      options_(options),
      budget_(budget),
      seed_(seed),
      tracker_(problem.robot, options.control_dt, options.lookahead) {}

ReplanningController::~ReplanningController() = default;

std::unique_ptr<geometry::World> ReplanningController::Predicted(double t) const {
  const geometry::World& w = *problem_.world;
  std::vector<geometry::MovingObstacle> movers;
  for (int i = 0; i < static_cast<int>(w.movers().size()); ++i) {
    geometry::MovingObstacle m;
    m.shape = w.MoverShapeAt(i, t);
    m.bounce = false;
    if (options_.prediction == Prediction::kConstantVelocity)
      m.velocity = w.MoverVelocity(i, t, options_.control_dt);
    movers.push_back(std::move(m));
  }
  return std::make_unique<geometry::World>(w.bounds(), w.robot_radius(), std::vector<Obstacle>{},
                                           std::move(movers));
}

bool ReplanningController::PlanPredictedToCollide(const geometry::Pose2& pose, double t) const {
  if (!tracker_.HasPath()) return false;
  const auto predicted = Predicted(t);
  const geometry::Path& path = tracker_.path();
  // Below top speed: the tracker slows at corners and turns in place, so it arrives later.
  const double speed = 0.7 * problem_.robot.max_wheel_speed;
  geometry::Pose2 a = pose;
  double s = 0.0;
  for (size_t k = tracker_.next_vertex(); k < path.size() && s < options_.horizon_s; ++k) {
    const geometry::Pose2& b = path[k];
    const double h = std::hypot(b.x - a.x, b.y - a.y) / speed;
    if (!predicted->IsMotionValidAt(a, s, b, s + h)) return true;
    s += h;
    a = b;
  }
  // At the plan's end the robot stays there until the horizon's end.
  return s < options_.horizon_s && !predicted->IsMotionValidAt(a, s, a, options_.horizon_s);
}

bool ReplanningController::Replan(const geometry::Pose2& pose, double t) {
  const geometry::World& w = *problem_.world;
  const double r = w.robot_radius();
  // The movers' occupancy: where they are now, and (constant velocity) along their sweeps.
  std::vector<Obstacle> now, swept;
  for (int i = 0; i < static_cast<int>(w.movers().size()); ++i) {
    const Obstacle shape = w.MoverShapeAt(i, t);
    now.push_back(shape);
    if (options_.prediction != Prediction::kConstantVelocity) continue;
    const Vec2 v = w.MoverVelocity(i, t, options_.control_dt);
    const double speed = std::hypot(v.x, v.y);
    if (!(speed > 0.0)) continue;
    const double step = (Reach(shape) + r) / speed;
    const int copies = std::min(64, static_cast<int>(std::ceil(options_.horizon_s / step)));
    for (int k = 1; k <= copies; ++k) {
      const double s = std::min(options_.horizon_s, k * step);
      swept.push_back(geometry::Translated(shape, {v.x * s, v.y * s}));
    }
  }
  // From the most cautious world to the least: the sweeps with the tracking margin, without
  // it, the movers where they are now, the static world alone. A mover that blocks a corridor
  // makes the first ones infeasible; the plan through it then waits (Act) until the prediction
  // clears.
  struct Attempt {
    double margin;
    bool sweeps, movers;
  };
  std::vector<Attempt> attempts;
  if (options_.tracking_margin > 0.0) attempts.push_back({options_.tracking_margin, true, true});
  if (!swept.empty()) attempts.push_back({0.0, true, true});
  if (!now.empty()) attempts.push_back({0.0, false, true});
  attempts.push_back({0.0, false, false});
  for (const Attempt& at : attempts) {
    std::vector<Obstacle> obstacles;
    for (const auto& o : w.obstacles()) obstacles.push_back(Grown(o, at.margin));
    std::vector<const Obstacle*> occupied;
    if (at.movers)
      for (const auto& o : now) occupied.push_back(&o);
    if (at.sweeps)
      for (const auto& o : swept) occupied.push_back(&o);
    for (const Obstacle* o : occupied) {
      const Obstacle g = Grown(*o, at.margin);
      if (Outside(g, w.bounds())) continue;
      if (ObstacleDistance(g, pose.position()) <= r + 1e-6) continue;  // holds the robot now
      if (ObstacleDistance(g, problem_.goal) <= r + 1e-6) continue;    // covers the goal
      obstacles.push_back(g);
    }
    auto world = std::make_shared<geometry::World>(w.bounds(), r, std::move(obstacles));
    if (at.margin > 0.0 && (!world->IsValid(pose) || !world->IsValid(problem_.goal))) continue;
    geometry::Problem q = problem_;
    q.world = world;
    q.start = pose;
    method::Budget b = budget_;
    b.time_limit_s = options_.replan_time_s;
    ++replans_;
    const method::MethodResult result =
        planner_.Solve(q, b, seed_ + static_cast<uint64_t>(replans_));
    if (result.status == method::Status::kExact && result.path.size() >= 2) {
      // A lattice path goes from the pose to its lattice point first, often behind the robot:
      // its first vertices are cut short where the planning world allows it.
      geometry::Path path = result.path;
      while (path.size() > 2 && world->IsMotionValid(path[0], path[2]))
        path.erase(path.begin() + 1);
      tracker_.SetPath(std::move(path));
      return true;
    }
    // A planner that ran out of time has no time for another world.
    if (result.status == method::Status::kTimeout) break;
  }
  return false;
}

geometry::WheelSpeeds ReplanningController::Act(const geometry::Pose2& pose, double t) {
  bool due = !tracker_.HasPath() || t - last_replan_ >= options_.replan_period_s - 1e-9;
  if (!due && PlanPredictedToCollide(pose, t)) {
    due = true;
    ++predicted_collisions_;
  }
  if (due) {
    last_replan_ = t;
    if (!Replan(pose, t)) ++failed_;
    // A plan through a mover's predicted sweep (the last resort of Replan) waits there,
    // unless staying is predicted to be hit as well: then it goes on.
    if (!tracker_.HasPath() ||
        (PlanPredictedToCollide(pose, t) &&
         Predicted(t)->IsMotionValidAt(pose, 0.0, pose, options_.horizon_s))) {
      ++waits_;
      return {0.0, 0.0};
    }
  }
  return tracker_.Track(pose);
}

std::map<std::string, double> ReplanningController::Stats() const {
  return {{"replans", static_cast<double>(replans_)},
          {"failed_replans", static_cast<double>(failed_)},
          {"predicted_collisions", static_cast<double>(predicted_collisions_)},
          {"waits", static_cast<double>(waits_)}};
}

}  // namespace planbench::bench
