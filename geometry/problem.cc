#include "geometry/problem.h"

#include <cmath>

namespace planbench::geometry {

bool Problem::InGoal(const Pose2& p) const {
  return std::hypot(p.x - goal.x, p.y - goal.y) <= goal_tolerance;
}

}  // namespace planbench::geometry
