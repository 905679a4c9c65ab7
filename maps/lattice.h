#pragma once
/// The lattice of the grid learners and grid search: valid lattice points and, for every point
/// and compass direction, where a move of k lattice units ends, precomputed with swept checks so
/// that a learner's environment step is one table look-up.

#include <cstdint>
#include <vector>

#include "geometry/pose.h"
#include "geometry/problem.h"

namespace planbench::geometry {
class World;
}

namespace planbench::maps {

/// Options of the move tables.
struct LatticeOptions {
  int step = 1;  ///< lattice units per move (the paper's action step: 1 or 3)
  /// Returns an empty string when valid, else the bad field and why.
  std::string Validate() const;
};

/// Lattice points (origin + i * spacing, origin + j * spacing), 0 <= i < nx, 0 <= j < ny.
/// Directions are the 8 compass moves, counter-clockwise from east (0 E, 1 NE, 2 N, ... 7 SE);
/// a 4-direction action set uses the even ones.
class Lattice {
 public:
  /// Result of a move that collides (or leaves the bounds).
  static constexpr int32_t kBlocked = -1;
  static constexpr int kDirections = 8;
  static const int kDx[kDirections];
  static const int kDy[kDirections];

  /// The lattice's points along x and y: those strictly below the far bounds,
  /// 0 <= i < (x_max - origin) / spacing (what the constructor builds, without building it).
  struct Extent {
    int nx = 0, ny = 0;
  };
  static Extent ExtentOf(const geometry::Problem& problem);

  /// Builds the tables for `problem` (its world, lattice spacing and origin, goal).
  Lattice(const geometry::Problem& problem, LatticeOptions options = {});

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int num_cells() const { return nx_ * ny_; }
  double spacing() const { return spacing_; }
  int step() const { return options_.step; }

  int Cell(int i, int j) const { return j * nx_ + i; }
  int I(int cell) const { return cell % nx_; }
  int J(int cell) const { return cell / nx_; }
  geometry::Vec2 Point(int cell) const {
    return {origin_.x + I(cell) * spacing_, origin_.y + J(cell) * spacing_};
  }
  /// The lattice cell nearest to a world position, or -1 outside the lattice.
  int NearestCell(const geometry::Vec2& p) const;

  /// A lattice point is a state when the robot disc there is a valid pose.
  bool IsState(int cell) const { return valid_[cell] != 0; }
  int num_states() const { return num_states_; }
  /// Whether the cell's point lies within the goal tolerance.
  bool IsGoal(int cell) const { return goal_[cell] != 0; }

  /// Where a move of step() units in direction `dir` from state `cell` ends: the landing cell,
  /// the first goal cell it passes through, or kBlocked when the swept disc collides.
  int32_t Move(int cell, int dir) const { return moves_[cell * kDirections + dir]; }

  /// Cell nearest to the start (a state, or -1 when none is within half a spacing and valid).
  int start_cell() const { return start_cell_; }
  /// Some goal cell (the one nearest to the goal), or -1 when no state is in the goal region.
  int goal_cell() const { return goal_cell_; }

 private:
  int nx_, ny_;
  double spacing_;
  geometry::Vec2 origin_;
  LatticeOptions options_;
  std::vector<uint8_t> valid_;
  std::vector<uint8_t> goal_;
  std::vector<int32_t> moves_;
  int num_states_ = 0;
  int start_cell_ = -1;
  int goal_cell_ = -1;
};

}  // namespace planbench::maps
