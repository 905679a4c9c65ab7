#pragma once
/// What the lattice searches (A*, Theta*) share: joining the real start to its lattice cell,
/// the goal cells' bounding box for admissible heuristics, and assembling the returned path.

#include <optional>
#include <string>
#include <vector>

#include "geometry/problem.h"
#include "method/method.h"
#include "planners/grid/lazy_lattice.h"

namespace planbench::planners::grid {

/// The ends of a lattice query, or why there is no query to search.
struct LatticeEnds {
  int start_cell = -1;
  /// Bounding box of the goal cells in lattice indices (i_min, j_min, i_max, j_max).
  int goal_i_min = 0, goal_j_min = 0, goal_i_max = -1, goal_j_max = -1;
  /// Set when the lattice cannot answer the query (no start cell, no goal cell).
  std::optional<method::MethodResult> failure;
};

/// Finds the start cell (the lattice point nearest the start, joined to it by a valid straight
/// motion; else the nearest valid lattice point within 1.5 spacings so joined) and the goal
/// cells; a query the lattice cannot pose comes back as `failure`: kInvalidStart when no such
/// lattice point exists, kInvalidGoal when no lattice state lies within the goal tolerance.
LatticeEnds FindLatticeEnds(const geometry::Problem& problem, const LazyLattice& lattice);

/// The path problem.start -> lattice points of `cells` (in order, first the start cell), with
/// segment headings. The start cell is dropped when it coincides with the start.
geometry::Path LatticePath(const geometry::Problem& problem, const LazyLattice& lattice,
                           const std::vector<int>& cells);

/// An entry of the searches' open lists (lazy deletion: stale entries are skipped when popped).
struct OpenEntry {
  double f;
  double g;
  int vertex;
};

/// Open-list order: smallest f first; among equal f the deeper entry (larger g), which reaches
/// the goal sooner without changing which cost is found.
struct Later {
  bool operator()(const OpenEntry& a, const OpenEntry& b) const {
    return a.f > b.f || (a.f == b.f && a.g < b.g);
  }
};

/// A result with the given failure status, no path and a note.
method::MethodResult FailedResult(method::Status status, const std::string& note);

}  // namespace planbench::planners::grid
