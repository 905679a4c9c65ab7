#pragma once
/// Theta*: any-angle search on the scene's lattice (Nash, Daniel, Koenig & Felner, "Theta*:
/// Any-Angle Path Planning on Grids", AAAI 2007), with the World's swept check as line of sight.

#include <string>

#include "method/method.h"

namespace planbench::planners {

/// Options of Theta*: the one place of its settings and defaults.
struct ThetaStarOptions {
  int resolution = 2;  ///< refined lattice points per scene lattice spacing, in [1, 16]
  /// Returns an empty string when valid, else the bad field and why.
  std::string Validate() const;
};

/// `theta-star`: Basic Theta* over the move graph of a lattice `resolution` times finer than the
/// scene's and containing its points (same origin; resolution 1 is the scene's lattice), so that
/// it finds a path wherever `astar` does and its `infeasible` says "no path at this resolution".
/// A vertex's parent may be any vertex it sees
/// (World::IsMotionValid), so paths leave the lattice's 45-degree headings. The real start is
/// the root vertex, joined to the lattice points around it, and the goal point is a vertex
/// joined to the lattice points around it, so paths run from the start to the goal itself (or
/// to a lattice point within the tolerance). Not guaranteed shortest: vertices are lattice
/// points, which keep their distance from obstacle corners. On the paper's scenes the shortest
/// path through the 5 px lattice's points is 2-4 % longer than the true shortest path, through
/// a 2.5 px lattice's points within 1 %: hence the default resolution 2.
class ThetaStarMethod : public method::Method {
 public:
  ThetaStarMethod();
  std::string name() const override { return "theta-star"; }
  method::Capabilities capabilities() const override;
  std::string Validate() const override { return options_.Validate(); }
  method::MethodResult Solve(const geometry::Problem& problem, const method::Budget& budget,
                             uint64_t seed) override;

 private:
  ThetaStarOptions options_;
};

}  // namespace planbench::planners
