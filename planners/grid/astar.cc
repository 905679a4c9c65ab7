#include "planners/grid/astar.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>

#include "method/stopwatch.h"
#include "planners/grid/lattice_query.h"

namespace planbench::planners {
namespace {

constexpr double kSqrt2 = 1.41421356237309504880;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The check of `neighbours`, for the options and their declaration alike.
std::string CheckNeighbours(int v) { return method::OneOf(4, 8)(v); }

}  // namespace

std::string AStarOptions::Validate() const {
  const std::string bad = CheckNeighbours(neighbours);
  return bad.empty() ? "" : "neighbours " + bad;
}

namespace {

// The search over either lattice: `Lattice` is maps::Lattice (prebuilt tables) or
// grid::LazyLattice (states and moves checked when first asked for); the goal cells lie in the
// box (gi0, gj0)-(gi1, gj1).
template <class Lattice>
LatticeSearchResult Search(const Lattice& lattice, int start_cell, const AStarOptions& options,
                           std::chrono::steady_clock::time_point start, double deadline_s,
                           long max_expansions, int gi0, int gj0, int gi1, int gj1) {
  LatticeSearchResult result;
  const int n = lattice.num_cells();
  if (start_cell < 0 || start_cell >= n || !lattice.IsState(start_cell) || gi1 < 0) return result;
  const double s = lattice.spacing();
  const bool eight = options.neighbours == 8;
  // Distance, in moves, to the goal cells' box; every goal cell lies inside it.
  auto heuristic = [&](int c) {
    const int i = lattice.I(c), j = lattice.J(c);
    const int dx = std::max({gi0 - i, 0, i - gi1});
    const int dy = std::max({gj0 - j, 0, j - gj1});
    if (!eight) return s * (dx + dy);
    return s * (std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy));
  };
  std::vector<double> g(n, kInf);
  std::vector<int> parent(n, -1);
  std::vector<uint8_t> closed(n, 0);
  std::priority_queue<grid::OpenEntry, std::vector<grid::OpenEntry>, grid::Later> open;
  g[start_cell] = 0.0;
  open.push({heuristic(start_cell), 0.0, start_cell});
  const int step = eight ? 1 : 2;
  while (!open.empty()) {
    const grid::OpenEntry top = open.top();
    open.pop();
    if (closed[top.vertex]) continue;  // a stale duplicate
    closed[top.vertex] = 1;
    // An expansion costs at most 8 swept checks (about 0.1 ms on a MovingAI map), so a check
    // every 16 keeps the overrun to a few milliseconds.
    if (++result.expanded % 16 == 0 && method::SecondsSince(start) > deadline_s) {
      result.timed_out = true;
      return result;
    }
    if (max_expansions > 0 && result.expanded > max_expansions) {
      result.expanded = max_expansions;
      result.out_of_work = true;
      return result;
    }
    if (lattice.IsGoal(top.vertex)) {
      result.found = true;
      result.cost = g[top.vertex];
      for (int c = top.vertex; c >= 0; c = parent[c]) result.cells.push_back(c);
      std::reverse(result.cells.begin(), result.cells.end());
      return result;
    }
    for (int d = 0; d < maps::Lattice::kDirections; d += step) {
      const int32_t next = lattice.Move(top.vertex, d);
      if (next == maps::Lattice::kBlocked || closed[next]) continue;
      const double cost = (d % 2 == 0) ? s : s * kSqrt2;
      const double candidate = g[top.vertex] + cost;
      if (candidate < g[next]) {
        g[next] = candidate;
        parent[next] = top.vertex;
        open.push({candidate + heuristic(next), candidate, next});
      }
    }
  }
  return result;
}

}  // namespace

LatticeSearchResult LatticeAStarSearch(const maps::Lattice& lattice, int start_cell,
                                       const AStarOptions& options,
                                       std::chrono::steady_clock::time_point start,
                                       double deadline_s, long max_expansions) {
  int gi0 = lattice.nx(), gj0 = lattice.ny(), gi1 = -1, gj1 = -1;
  for (int c = 0; c < lattice.num_cells(); ++c) {
    if (!lattice.IsGoal(c)) continue;
    gi0 = std::min(gi0, lattice.I(c));
    gj0 = std::min(gj0, lattice.J(c));
    gi1 = std::max(gi1, lattice.I(c));
    gj1 = std::max(gj1, lattice.J(c));
  }
  return Search(lattice, start_cell, options, start, deadline_s, max_expansions, gi0, gj0, gi1,
                gj1);
}

LatticeSearchResult LatticeAStarSearch(const grid::LazyLattice& lattice, int start_cell,
                                       const AStarOptions& options,
                                       std::chrono::steady_clock::time_point start,
                                       double deadline_s, long max_expansions) {
  int gi0 = lattice.nx(), gj0 = lattice.ny(), gi1 = -1, gj1 = -1;
  for (int c : lattice.goal_cells()) {
    gi0 = std::min(gi0, lattice.I(c));
    gj0 = std::min(gj0, lattice.J(c));
    gi1 = std::max(gi1, lattice.I(c));
    gj1 = std::max(gj1, lattice.J(c));
  }
  return Search(lattice, start_cell, options, start, deadline_s, max_expansions, gi0, gj0, gi1,
                gj1);
}

AStarMethod::AStarMethod() {
  params().Declare("neighbours", &options_.neighbours,
                   "moves per lattice point: 4 (axis-aligned) or 8 (with diagonals)",
                   CheckNeighbours);
}

method::Capabilities AStarMethod::capabilities() const {
  method::Capabilities c;
  c.optimizing = true;  // optimal over the lattice's move graph
  c.grid_search = true;
  c.replans = true;  // the closed loop replans it from the current pose
  return c;
}

method::MethodResult AStarMethod::Solve(const geometry::Problem& problem,
                                        const method::Budget& budget, uint64_t /*seed*/) {
  const method::Stopwatch clock;
  // States and moves are checked as the search reaches them, inside its deadline checks.
  const grid::LazyLattice lattice(problem);
  grid::LatticeEnds ends = grid::FindLatticeEnds(problem, lattice);
  if (ends.failure) {
    ends.failure->planning_time_s = clock.Seconds();
    return *ends.failure;
  }
  const LatticeSearchResult search = LatticeAStarSearch(
      lattice, ends.start_cell, options_, clock.start(), budget.time_limit_s, budget.iterations);
  method::MethodResult result;
  result.extra["expanded"] = static_cast<double>(search.expanded);
  result.extra["lattice_checks"] = static_cast<double>(lattice.checks());
  if (budget.iterations > 0 && (search.timed_out || search.out_of_work))
    result.stopped_by = search.out_of_work ? "iterations" : "time_limit";
  if (search.timed_out || search.out_of_work) {
    result.status = method::Status::kTimeout;
    result.note = search.out_of_work ? "the budget of " + std::to_string(budget.iterations) +
                                           " expansions ended before the search did"
                                     : "the budget ended before the search did";
  } else if (!search.found) {
    result.status = method::Status::kInfeasible;
    result.note =
        "no path at this resolution: no lattice path reaches the goal region (every reachable "
        "lattice state expanded)";
  } else {
    result.status = method::Status::kExact;
    result.path = grid::LatticePath(problem, lattice, search.cells);
  }
  result.planning_time_s = clock.Seconds();
  result.convergence_time_s =
      result.path.empty() ? std::nullopt : std::optional<double>(result.planning_time_s);
  return result;
}

}  // namespace planbench::planners
