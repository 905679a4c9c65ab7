#include "planners/grid/lattice_query.h"

#include <algorithm>

#include "geometry/world.h"

namespace planbench::planners::grid {

LatticeEnds FindLatticeEnds(const geometry::Problem& problem, const LazyLattice& lattice) {
  LatticeEnds ends;
  const geometry::Vec2 start = problem.start.position();
  auto joins = [&](int cell) {
    const geometry::Vec2 p = lattice.Point(cell);
    return problem.world->IsMotionValid(problem.start, {p.x, p.y, 0.0});
  };
  ends.start_cell = lattice.start_cell();
  if (ends.start_cell < 0 || !joins(ends.start_cell)) {
    // A start off the lattice (a ROS map's start in metres, beside a wall) is valid for
    // `check` when the robot fits there: join it to the nearest valid lattice point within
    // 1.5 spacings that a checked straight motion reaches, as theta-star does.
    ends.start_cell = -1;
    const double spacing = lattice.spacing();
    double best = 1.5 * spacing + 1e-9;
    const int c = lattice.NearestCell(start);
    for (int dj = -2; c >= 0 && dj <= 2; ++dj) {
      for (int di = -2; di <= 2; ++di) {
        const int i = lattice.I(c) + di, j = lattice.J(c) + dj;
        if (i < 0 || j < 0 || i >= lattice.nx() || j >= lattice.ny()) continue;
        const int cell = lattice.Cell(i, j);
        const double d = geometry::Distance(start, lattice.Point(cell));
        if (lattice.IsState(cell) && d < best && joins(cell)) {
          best = d;
          ends.start_cell = cell;
        }
      }
    }
  }
  if (ends.start_cell < 0) {
    ends.failure = FailedResult(
        method::Status::kInvalidStart,
        "the start is valid, but no valid lattice point within 1.5 lattice spacings of it is "
        "reachable by a collision-free straight motion (try a finer --spacing)");
    return ends;
  }
  const std::vector<int>& goals = lattice.goal_cells();
  if (goals.empty()) {
    ends.failure = FailedResult(method::Status::kInvalidGoal,
                                "no valid lattice point lies within the goal tolerance, which the "
                                "path must end in (try a larger --tolerance or a finer --spacing)");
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

method::MethodResult FailedResult(method::Status status, const std::string& note) {
  method::MethodResult result;
  result.status = status;
  result.note = note;
  return result;
}

}  // namespace planbench::planners::grid
