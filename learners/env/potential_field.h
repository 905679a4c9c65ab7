#pragma once
/// The artificial potential field of PDQN (Yu, Su & Liao 2020, Eq. 24-25; Khatib 1986 for the
/// repulsive term): an attractive bowl around the goal plus an optional repulsive ridge near
/// obstacles, used by the lattice MDP as a reward term, as potential-based shaping and as the
/// initial Q-values.

#include <memory>
#include <string>

#include "geometry/pose.h"
#include "geometry/problem.h"

namespace planbench::geometry {
class World;
}

namespace planbench::learners {

/// Gains of the field. Distances are scene-size free: the attractive term measures distance in
/// units of the bounds' diagonal, the repulsive term clearance in lattice units.
struct PotentialFieldOptions {
  double attractive_gain = 1.0;  ///< k of Eq. 24: U_att = k/2 (|X - X_g| / diagonal)^2
  double repulsive_gain = 1.0;   ///< eta: U_rep = eta/2 (1/rho - 1/rho0)^2 for rho < rho0; 0 = off
  double repulsive_range = 2.0;  ///< rho0, lattice units of clearance where repulsion starts
  double min_clearance = 0.25;   ///< rho is clamped here (lattice units) so U_rep stays finite
  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
};

/// U(X) = U_att(X) + U_rep(X) >= 0, zero at the goal (when no obstacle is near it).
class PotentialField {
 public:
  /// Reads the goal, the lattice spacing and the world (for clearance) from `problem`.
  PotentialField(const geometry::Problem& problem, PotentialFieldOptions options);

  /// Eq. 24: k/2 |X - X_g|^2, distance in units of the bounds' diagonal.
  double Attractive(const geometry::Vec2& p) const;
  /// Khatib's repulsive term, rho = World::ObstacleClearance in lattice units; a point where the
  /// robot is not a valid pose (in an obstacle or across the bounds) gets the clamped maximum.
  /// The bounds count only through validity: touching them is allowed, and the paper's start
  /// and goal lie on them. Zero when repulsive_gain is 0.
  double Repulsive(const geometry::Vec2& p) const;
  /// The total potential U(X).
  double U(const geometry::Vec2& p) const { return Attractive(p) + Repulsive(p); }

  const PotentialFieldOptions& options() const { return options_; }

 private:
  std::shared_ptr<const geometry::World> world_;
  geometry::Vec2 goal_;
  double spacing_;
  PotentialFieldOptions options_;
  double diagonal_;
};

}  // namespace planbench::learners
