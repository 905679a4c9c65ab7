#pragma once
/// The distance-to-goal field of the continuous learners' progress reward: Euclidean, or
/// geodesic (shortest collision-free distance on the scene's lattice, by Dijkstra over its
/// 8-connected swept moves, interpolated between lattice points). In a maze the Euclidean
/// distance has local minima (P1: the goal lies just above the first wall); the geodesic one
/// has none, and progress measured on it is still potential-based shaping (Ng et al. 1999).

#include <string>
#include <vector>

#include "geometry/pose.h"
#include "geometry/problem.h"

namespace planbench::learners {

/// Which distance the progress term measures.
enum class DistanceKind { kGeodesic, kEuclidean };

/// D(p) >= 0, zero at the goal.
class DistanceField {
 public:
  /// `wall_margin` (world units, geodesic only): a lattice move into a point whose robot
  /// clearance c is below the margin costs its length times 1 + (1 - c / margin), up to twice
  /// near a wall, so that the field's descent leads along corridors rather than grazing
  /// corners (0 = plain shortest distances). Any such field is still a potential.
  DistanceField(const geometry::Problem& problem, DistanceKind kind, double wall_margin = 0.0);

  /// Euclidean: |p - goal|. Geodesic: bilinear interpolation of the lattice distances over the
  /// corners of p's lattice cell that reach the goal (weights renormalised over them); when
  /// none does, the least D(q) + |p - q| over the 5 x 5 lattice points around p; when none of
  /// those does either (p cut off from the goal), unreachable().
  double At(const geometry::Vec2& p) const;
  /// The direction (rad) in which D falls fastest at p (central differences of At over a
  /// quarter lattice spacing); the bearing of the goal where the field is flat.
  double DescentDirection(const geometry::Vec2& p) const;
  /// Whether the start's lattice point reaches the goal on the lattice (always true for
  /// Euclidean).
  bool Reaches(const geometry::Vec2& p) const { return At(p) < unreachable_; }
  /// The value of a point that does not reach the goal: 4 bounds diagonals.
  double unreachable() const { return unreachable_; }
  DistanceKind kind() const { return kind_; }

 private:
  DistanceKind kind_;
  geometry::Vec2 goal_;
  geometry::Vec2 origin_;
  double spacing_ = 1.0;
  int nx_ = 0, ny_ = 0;
  double unreachable_ = 0.0;
  std::vector<double> lattice_;  ///< geodesic distance per lattice cell; +inf unreachable
};

/// "geodesic" or "euclidean".
const char* ToString(DistanceKind kind);

}  // namespace planbench::learners
