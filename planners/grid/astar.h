#pragma once
/// A* on the scene's lattice (Hart, Nilsson & Raphael, "A Formal Basis for the Heuristic
/// Determination of Minimum Cost Paths", IEEE Trans. SSC 4(2), 1968).

#include <chrono>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "maps/lattice.h"
#include "method/method.h"
#include "planners/grid/lazy_lattice.h"

namespace planbench::planners {

/// Options of the lattice A*: the one place of its settings and defaults.
struct AStarOptions {
  int neighbours = 8;  ///< 4 (even compass directions) or 8
  /// Returns an empty string when valid, else the bad field and why.
  std::string Validate() const;
};

/// A search over lattice cells: the cells from the start cell to the first goal cell popped.
struct LatticeSearchResult {
  bool found = false;
  std::vector<int> cells;    ///< start cell first, a goal cell last; empty when not found
  double cost = 0.0;         ///< world units along the cells
  long expanded = 0;         ///< cells taken off the open list
  bool timed_out = false;    ///< the deadline ended the search
  bool out_of_work = false;  ///< `max_expansions` ended the search
};

/// Shortest path over the lattice's move graph from `start_cell` to any goal cell. An edge is a
/// move of Lattice::Move (swept-checked, so no corner is ever cut); its cost is the spacing
/// times 1 or sqrt(2). The heuristic is the octile (8 neighbours) or Manhattan (4) distance to
/// the goal cells' bounding box: admissible and consistent, so the first goal popped is optimal.
/// The search gives up (found false, timed_out true) once `deadline_s` seconds have passed
/// since `start`, checked every 16 expansions, or (found false, out_of_work true) after
/// `max_expansions` expansions when it is > 0 (a budget of work, Budget::iterations).
LatticeSearchResult LatticeAStarSearch(
    const maps::Lattice& lattice, int start_cell, const AStarOptions& options,
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now(),
    double deadline_s = std::numeric_limits<double>::infinity(), long max_expansions = 0);
/// The same search on a lattice checked on demand (what `astar` runs): identical moves, so the
/// same path, but only the reached cells are paid for, inside the deadline.
LatticeSearchResult LatticeAStarSearch(
    const grid::LazyLattice& lattice, int start_cell, const AStarOptions& options,
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now(),
    double deadline_s = std::numeric_limits<double>::infinity(), long max_expansions = 0);

/// `astar`: the lattice A* as a Method. The path runs from the real start to its lattice cell,
/// then through lattice points to a goal cell; a goal the lattice cannot reach is kInfeasible.
class AStarMethod : public method::Method {
 public:
  AStarMethod();
  std::string name() const override { return "astar"; }
  method::Capabilities capabilities() const override;
  std::string Validate() const override { return options_.Validate(); }
  method::MethodResult Solve(const geometry::Problem& problem, const method::Budget& budget,
                             uint64_t seed) override;

 private:
  AStarOptions options_;
};

}  // namespace planbench::planners
