#include "geometry/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/world.h"

namespace planbench::geometry {

double PathLength(const Path& path) {
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i) length += Distance(path[i - 1], path[i]);
  return length;
}

int PathSteps(const Path& path) { return path.empty() ? 0 : static_cast<int>(path.size()) - 1; }

double TotalCorner(const Path& path) {
  double total = 0.0;
  bool have_heading = false;
  double heading = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    const double dx = path[i].x - path[i - 1].x, dy = path[i].y - path[i - 1].y;
    if (dx == 0.0 && dy == 0.0) continue;
    const double h = std::atan2(dy, dx);
    if (have_heading) total += std::abs(WrapAngle(h - heading));
    heading = h;
    have_heading = true;
  }
  return total;
}

double MinClearance(const World& world, const Path& path) {
  double best = std::numeric_limits<double>::infinity();
  const double step = 0.1 * world.robot_radius();
  for (size_t i = 0; i < path.size(); ++i) {
    best = std::min(best, world.ObstacleClearance(path[i].position()));
    if (i + 1 == path.size()) break;
    const double length = Distance(path[i], path[i + 1]);
    const int n = static_cast<int>(std::ceil(length / step));
    for (int k = 1; k < n; ++k) {
      const double t = static_cast<double>(k) / n;
      best = std::min(best,
                      world.ObstacleClearance(Vec2{path[i].x + t * (path[i + 1].x - path[i].x),
                                                   path[i].y + t * (path[i + 1].y - path[i].y)}));
    }
  }
  return best;
}

bool IsCollisionFree(const World& world, const Path& path) {
  if (path.empty()) return false;
  if (path.size() == 1) return world.IsValid(path.front());
  for (size_t i = 1; i < path.size(); ++i) {
    if (!world.IsMotionValid(path[i - 1], path[i])) return false;
  }
  return true;
}

SolutionPathCheck CheckSolutionPath(const Problem& problem, const Path& path) {
  SolutionPathCheck check;
  if (path.empty()) return check;
  check.starts_at_start = Distance(path.front(), problem.start) <= 1e-6;
  check.reaches_goal = problem.InGoal(path.back());
  check.collision_free = IsCollisionFree(*problem.world, path);
  return check;
}

}  // namespace planbench::geometry
