#include "planners/grid/lazy_lattice.h"

#include <algorithm>
#include <cmath>

#include "geometry/world.h"

namespace planbench::planners::grid {

LazyLattice::LazyLattice(const geometry::Problem& problem)
    : world_(*problem.world),
      spacing_(problem.lattice_spacing),
      origin_(problem.lattice_origin),
      goal_(problem.goal),
      goal_tolerance_(problem.goal_tolerance) {
  const auto& b = world_.bounds();
  // maps::Lattice's extent: points strictly below the far bound.
  nx_ = std::max(0, static_cast<int>(std::ceil((b.x_max - origin_.x) / spacing_ - 1e-9)));
  ny_ = std::max(0, static_cast<int>(std::ceil((b.y_max - origin_.y) / spacing_ - 1e-9)));
  const size_t n = static_cast<size_t>(num_cells());
  state_.assign(n, 0);
  move_.assign(n * kDirections, 0);
  const int sc = NearestCell(problem.start.position());
  if (sc >= 0 && IsState(sc) &&
      geometry::Distance(Point(sc), problem.start.position()) <= 0.5 * spacing_ + 1e-9) {
    start_cell_ = sc;
  }
  // Only the cells in the tolerance's square can be goal cells.
  auto clamp_i = [&](double v, int n_max) {
    return static_cast<int>(std::clamp(v, -1.0, static_cast<double>(n_max)));
  };
  const int i0 = clamp_i(std::floor((goal_.x - goal_tolerance_ - origin_.x) / spacing_), nx_);
  const int i1 = clamp_i(std::ceil((goal_.x + goal_tolerance_ - origin_.x) / spacing_), nx_);
  const int j0 = clamp_i(std::floor((goal_.y - goal_tolerance_ - origin_.y) / spacing_), ny_);
  const int j1 = clamp_i(std::ceil((goal_.y + goal_tolerance_ - origin_.y) / spacing_), ny_);
  for (int j = std::max(j0, 0); j <= std::min(j1, ny_ - 1); ++j) {
    for (int i = std::max(i0, 0); i <= std::min(i1, nx_ - 1); ++i) {
      if (IsGoal(Cell(i, j))) goal_cells_.push_back(Cell(i, j));
    }
  }
}

int LazyLattice::NearestCell(const geometry::Vec2& p) const {
  const double fi = std::round((p.x - origin_.x) / spacing_);
  const double fj = std::round((p.y - origin_.y) / spacing_);
  if (!(fi >= 0 && fj >= 0 && fi < nx_ && fj < ny_)) return -1;
  return Cell(static_cast<int>(fi), static_cast<int>(fj));
}

bool LazyLattice::IsState(int cell) const {
  uint8_t& s = state_[cell];
  if (s == 0) {
    ++checks_;
    s = world_.IsValid(Point(cell)) ? 1 : 2;
  }
  return s == 1;
}

bool LazyLattice::IsGoal(int cell) const {
  return geometry::Distance(Point(cell), goal_) <= goal_tolerance_ && IsState(cell);
}

int32_t LazyLattice::Move(int cell, int dir) const {
  const int ii = I(cell) + maps::Lattice::kDx[dir], jj = J(cell) + maps::Lattice::kDy[dir];
  if (ii < 0 || jj < 0 || ii >= nx_ || jj >= ny_) return kBlocked;
  uint8_t& m = move_[static_cast<size_t>(cell) * kDirections + dir];
  const int next = Cell(ii, jj);
  if (m == 0) {
    bool free = IsState(cell) && IsState(next);
    if (free) {
      ++checks_;
      const geometry::Vec2 a = Point(cell), q = Point(next);
      free = world_.IsMotionValid({a.x, a.y, 0.0}, {q.x, q.y, 0.0});
    }
    m = free ? 1 : 2;
  }
  return m == 1 ? next : kBlocked;
}

}  // namespace planbench::planners::grid
