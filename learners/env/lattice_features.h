#pragma once
/// The state features of the Q-networks on the lattice MDP (the "environment" role of mlpack's
/// RL layout): what a network sees of a state, computed once per state into a table, so that a
/// training batch gathers columns instead of querying the world.

#include <string>
#include <vector>

#include "geometry/problem.h"
#include "learners/env/lattice_mdp.h"
#include "learners/nn/mlp.h"

namespace planbench::learners {

/// Which features, and their scales. With the defaults a state of P1 is 11 numbers (headings=1)
/// or 19 (headings=8):
///  - position: x and y of the lattice point, scaled to [-1, 1] over the bounds (2);
///  - heading: one-hot of the 8 headings, only when the MDP has headings (8);
///  - rays: for each of the 8 compass directions (counted from the heading when the MDP has
///    headings, so ray 0 looks forward; from east otherwise), how many consecutive moves of the
///    MDP's step are free, up to ray_length, divided by ray_length (8). A ray ends early at the
///    goal, which counts as free. They tell the network where the walls are, which a position
///    alone makes it learn point by point;
///  - clearance: World::Clearance at the point over clearance_range lattice units, clipped to
///    [0, 1] (1).
struct FeatureOptions {
  bool position = true;
  bool heading = true;
  bool rays = true;
  int ray_length = 3;  ///< moves of the MDP's step
  bool clearance = true;
  double clearance_range = 4.0;  ///< lattice units
  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
};

/// The names of the features `options` give on an MDP with `headings` (1 or 8), in row order
/// ("x", "y", "heading3", "ray5", "clearance"); empty when none applies.
std::vector<std::string> FeatureNames(const FeatureOptions& options, int headings);

/// The feature vector of every state of one MDP, one column a state (zeros for invalid rows).
class LatticeFeatures {
 public:
  using Real = float;
  using Matrix = nn::MatrixT<Real>;

  LatticeFeatures(const geometry::Problem& problem, const LatticeMdp& mdp, FeatureOptions options);

  int size() const { return static_cast<int>(table_.rows()); }
  /// The features of `state`, a column view.
  auto Of(int state) const { return table_.col(state); }
  /// The whole table (features x states).
  const Matrix& table() const { return table_; }
  /// Names of the rows, for the README and debugging ("x", "y", "heading3", "ray5", ...).
  const std::vector<std::string>& names() const { return names_; }

 private:
  Matrix table_;
  std::vector<std::string> names_;
};

}  // namespace planbench::learners
