#pragma once
/// The scene's lattice as the grid searches see it, evaluated on demand: the same points, states
/// and swept one-unit moves as maps::Lattice, but each state and move is checked the first time a
/// search asks for it. A search then pays only for the cells it reaches, and all of that inside
/// its own deadline checks; building maps::Lattice's full tables first took more than a 1 s
/// budget on MovingAI's 256 x 256 maps before the search had started (issue 13).

#include <cstdint>
#include <vector>

#include "geometry/pose.h"
#include "geometry/problem.h"
#include "maps/lattice.h"

namespace planbench::geometry {
class World;
}

namespace planbench::planners::grid {

/// Lattice points (origin + i * spacing, origin + j * spacing), 0 <= i < nx, 0 <= j < ny, with
/// maps::Lattice's directions and rules for step 1 (a move from a state to a neighbouring state
/// whose straight motion the World finds valid). Not thread-safe: the memo is filled by queries.
class LazyLattice {
 public:
  static constexpr int32_t kBlocked = maps::Lattice::kBlocked;
  static constexpr int kDirections = maps::Lattice::kDirections;

  /// Takes the world, spacing, origin, start and goal of `problem` (which must outlive this);
  /// checks only the handful of points around the start and the goal.
  explicit LazyLattice(const geometry::Problem& problem);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int num_cells() const { return nx_ * ny_; }
  double spacing() const { return spacing_; }

  int Cell(int i, int j) const { return j * nx_ + i; }
  int I(int cell) const { return cell % nx_; }
  int J(int cell) const { return cell / nx_; }
  geometry::Vec2 Point(int cell) const {
    return {origin_.x + I(cell) * spacing_, origin_.y + J(cell) * spacing_};
  }
  /// The lattice cell nearest to a world position, or -1 outside the lattice.
  int NearestCell(const geometry::Vec2& p) const;

  /// Whether the robot disc at the cell's point is a valid pose (checked once, then remembered).
  bool IsState(int cell) const;
  /// Whether the cell is a state within the goal tolerance.
  bool IsGoal(int cell) const;
  /// Where a one-unit move in direction `dir` from state `cell` ends, or kBlocked.
  int32_t Move(int cell, int dir) const;

  /// As maps::Lattice::start_cell(): the state nearest the start within half a spacing, or -1.
  int start_cell() const { return start_cell_; }
  /// The goal cells (states within the goal tolerance), in cell order.
  const std::vector<int>& goal_cells() const { return goal_cells_; }

  /// States and moves checked so far (what the search has paid the World for).
  long checks() const { return checks_; }

 private:
  const geometry::World& world_;
  int nx_ = 0, ny_ = 0;
  double spacing_;
  geometry::Vec2 origin_;
  geometry::Vec2 goal_;
  double goal_tolerance_;
  // 0: not checked yet, 1: valid, 2: invalid (states), or 1: free, 2: blocked (moves).
  mutable std::vector<uint8_t> state_;
  mutable std::vector<uint8_t> move_;
  mutable long checks_ = 0;
  int start_cell_ = -1;
  std::vector<int> goal_cells_;
};

}  // namespace planbench::planners::grid
