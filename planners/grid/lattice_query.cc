#include "planners/grid/lattice_query.h"

#include <algorithm>

#include "geometry/world.h"

namespace planbench::planners::grid {

LatticeEnds FindLatticeEnds(const geometry::Problem& problem, const LazyLattice& lattice) {
  LatticeEnds ends;
  ends.start_cell = lattice.start_cell();
  if (ends.start_cell < 0) {
    ends.failure = FailedResult(geometry::Status::kInvalidStart,
                                "no valid lattice point within half a spacing of the start");
    return ends;
  }
  const geometry::Vec2 p = lattice.Point(ends.start_cell);
  if (!problem.world->IsMotionValid(problem.start, {p.x, p.y, 0.0})) {
    ends.failure = FailedResult(geometry::Status::kInvalidStart,
                                "the motion from the start to its lattice point collides");
    return ends;
  }
  const std::vector<int>& goals = lattice.goal_cells();
  if (goals.empty()) {
    ends.failure = FailedResult(geometry::Status::kInvalidGoal,
                                "no valid lattice point lies within the goal tolerance");
    return ends;
  }
  ends.goal_i_min = ends.goal_i_max = lattice.I(goals.front());
  ends.goal_j_min = ends.goal_j_max = lattice.J(goals.front());
  for (int c : goals) {
    ends.goal_i_min = std::min(ends.goal_i_min, lattice.I(c));
    ends.goal_i_max = std::max(ends.goal_i_max, lattice.I(c));
    ends.goal_j_min = std::min(ends.goal_j_min, lattice.J(c));
    ends.goal_j_max = std::max(ends.goal_j_max, lattice.J(c));
  }
  return ends;
}

geometry::Path LatticePath(const geometry::Problem& problem, const LazyLattice& lattice,
                           const std::vector<int>& cells) {
  geometry::Path path;
  path.push_back(problem.start);
  for (int c : cells) {
    const geometry::Vec2 p = lattice.Point(c);
    if (geometry::Distance(p, path.back().position()) == 0.0) continue;
    path.push_back({p.x, p.y, 0.0});
  }
  geometry::AssignSegmentHeadings(path);
  return path;
}

geometry::MethodResult FailedResult(geometry::Status status, const std::string& note) {
  geometry::MethodResult result;
  result.status = status;
  result.note = note;
  return result;
}

}  // namespace planbench::planners::grid
