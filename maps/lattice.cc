#include "maps/lattice.h"

#include <cmath>
#include <limits>
#include <string>

#include "geometry/world.h"

namespace planbench::maps {

const int Lattice::kDx[Lattice::kDirections] = {1, 1, 0, -1, -1, -1, 0, 1};
const int Lattice::kDy[Lattice::kDirections] = {0, 1, 1, 1, 0, -1, -1, -1};

std::string LatticeOptions::Validate() const {
  if (step < 1) return "step must be >= 1";
  return "";
}

Lattice::Extent Lattice::ExtentOf(const geometry::Problem& problem) {
  const auto& b = problem.world->bounds();
  const double s = problem.lattice_spacing;
  const geometry::Vec2 o = problem.lattice_origin;
  // Points strictly below the far bound: 0 <= i < (x_max - origin) / spacing.
  return {std::max(0, static_cast<int>(std::ceil((b.x_max - o.x) / s - 1e-9))),
          std::max(0, static_cast<int>(std::ceil((b.y_max - o.y) / s - 1e-9)))};
}

Lattice::Lattice(const geometry::Problem& problem, LatticeOptions options)
    : spacing_(problem.lattice_spacing), origin_(problem.lattice_origin), options_(options) {
  const geometry::World& world = *problem.world;
  const Extent extent = ExtentOf(problem);
  nx_ = extent.nx;
  ny_ = extent.ny;
  const int n = num_cells();
  valid_.assign(n, 0);
  goal_.assign(n, 0);
  double best_goal = std::numeric_limits<double>::infinity();
  for (int c = 0; c < n; ++c) {
    const auto p = Point(c);
    valid_[c] = world.IsValid(p) ? 1 : 0;
    num_states_ += valid_[c];
    const double dg = geometry::Distance(p, problem.goal);
    if (valid_[c] && dg <= problem.goal_tolerance) {
      goal_[c] = 1;
      if (dg < best_goal) {
        best_goal = dg;
        goal_cell_ = c;
      }
    }
  }
  const int sc = NearestCell(problem.start.position());
  if (sc >= 0 && valid_[sc] &&
      geometry::Distance(Point(sc), problem.start.position()) <= 0.5 * spacing_ + 1e-9) {
    start_cell_ = sc;
  }
  moves_.assign(static_cast<size_t>(n) * kDirections, kBlocked);
  for (int c = 0; c < n; ++c) {
    if (!valid_[c]) continue;
    const int i = I(c), j = J(c);
    for (int d = 0; d < kDirections; ++d) {
      int32_t result = kBlocked;
      int prev = c;
      // Walk the move one lattice unit at a time: each unit is swept, and a unit that lands in
      // the goal region ends the move there.
      for (int m = 1; m <= options_.step; ++m) {
        const int ii = i + m * kDx[d], jj = j + m * kDy[d];
        if (ii < 0 || jj < 0 || ii >= nx_ || jj >= ny_) break;
        const int next = Cell(ii, jj);
        if (!valid_[next]) break;
        const auto a = Point(prev), q = Point(next);
        if (!world.IsMotionValid({a.x, a.y, 0.0}, {q.x, q.y, 0.0})) break;
        prev = next;
        if (m == options_.step || goal_[next]) {
          result = next;
          break;
        }
      }
      moves_[static_cast<size_t>(c) * kDirections + d] = result;
    }
  }
}

int Lattice::NearestCell(const geometry::Vec2& p) const {
  const int i = static_cast<int>(std::lround((p.x - origin_.x) / spacing_));
  const int j = static_cast<int>(std::lround((p.y - origin_.y) / spacing_));
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return -1;
  return Cell(i, j);
}

}  // namespace planbench::maps
