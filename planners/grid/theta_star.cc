#include "planners/grid/theta_star.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>

#include "geometry/world.h"
#include "method/stopwatch.h"
#include "planners/grid/lattice_query.h"
#include "planners/grid/lazy_lattice.h"

namespace planbench::planners {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The check of `resolution`, for the options and their declaration alike.
std::string CheckResolution(int v) { return method::IntWithin(1, 16)(v); }

}  // namespace

std::string ThetaStarOptions::Validate() const {
  const std::string bad = CheckResolution(resolution);
  return bad.empty() ? "" : "resolution " + bad;
}

ThetaStarMethod::ThetaStarMethod() {
  params().Declare("resolution", &options_.resolution,
                   "lattice points per scene lattice spacing along each axis (1: the scene's "
                   "lattice)",
                   CheckResolution);
}

method::Capabilities ThetaStarMethod::capabilities() const {
  method::Capabilities c;
  c.optimizing = true;  // minimises length over any-angle paths between lattice points
  c.grid_search = true;
  c.replans = true;  // the closed loop replans it from the current pose
  return c;
}

method::MethodResult ThetaStarMethod::Solve(const geometry::Problem& problem,
                                            const method::Budget& budget, uint64_t /*seed*/) {
  const method::Stopwatch clock;
  const geometry::World& world = *problem.world;
  // The refined lattice: resolution points per scene lattice spacing, with the scene lattice's
  // origin, so that it contains every scene lattice point and every one-unit move between them
  // (a scene move is two or more refined moves along the same segment). Whatever path `astar`
  // finds is then a path of this lattice too, and Theta* (which never loses a move-graph path)
  // cannot call a gap infeasible that the scene's lattice passes. States and moves are checked
  // as the search reaches them (LazyLattice), inside its deadline.
  geometry::Problem fine = problem;
  fine.lattice_spacing = problem.lattice_spacing / options_.resolution;
  const grid::LazyLattice lattice(fine);
  const double spacing = lattice.spacing();
  const int n = lattice.num_cells();
  const int root = n;        // the real start
  const int target = n + 1;  // the goal point itself
  const bool goal_valid = world.IsValid(problem.goal);
  auto position = [&](int v) -> geometry::Vec2 {
    if (v == root) return problem.start.position();
    if (v == target) return problem.goal;
    return lattice.Point(v);
  };
  auto is_goal = [&](int v) { return v == target || (v < n && lattice.IsGoal(v)); };
  auto segment_free = [&](const geometry::Vec2& p, const geometry::Vec2& q) {
    return world.IsMotionValid({p.x, p.y, 0.0}, {q.x, q.y, 0.0});
  };
  // The lattice points around a position (within one diagonal of the lattice).
  auto cells_near = [&](const geometry::Vec2& p) {
    std::vector<int> cells;
    const int c = lattice.NearestCell(p);
    if (c < 0) return cells;
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const int i = lattice.I(c) + di, j = lattice.J(c) + dj;
        if (i < 0 || j < 0 || i >= lattice.nx() || j >= lattice.ny()) continue;
        const int cell = lattice.Cell(i, j);
        if (lattice.IsState(cell) && geometry::Distance(p, lattice.Point(cell)) <= 1.5 * spacing) {
          cells.push_back(cell);
        }
      }
    }
    return cells;
  };
  std::vector<uint8_t> near_goal(n, 0);
  if (goal_valid) {
    for (int c : cells_near(problem.goal)) near_goal[c] = 1;
  }
  const bool any_goal = goal_valid || !lattice.goal_cells().empty();
  auto fail = [&](method::Status status, const std::string& note) {
    auto r = grid::FailedResult(status, note);
    r.planning_time_s = clock.Seconds();
    return r;
  };
  if (!world.IsValid(problem.start)) {
    return fail(method::Status::kInvalidStart, "the start is not a valid pose");
  }
  if (!any_goal) {
    return fail(method::Status::kInvalidGoal,
                "no valid pose at the goal or lattice point within its tolerance");
  }
  // Euclidean distance to the goal disc: admissible for every target, and consistent.
  auto heuristic = [&](int v) {
    return std::max(0.0, geometry::Distance(position(v), problem.goal) - problem.goal_tolerance);
  };
  // Basic Theta* asks for the same pair again whenever a vertex is re-opened; the swept check
  // is the search's whole cost, so answers are kept.
  long line_of_sight_checks = 0;
  std::unordered_map<int64_t, bool> seen;
  auto line_of_sight = [&](int a, int b) {
    const int64_t key = static_cast<int64_t>(std::min(a, b)) * (n + 2) + std::max(a, b);
    const auto it = seen.find(key);
    if (it != seen.end()) return it->second;
    ++line_of_sight_checks;
    const bool visible = segment_free(position(a), position(b));
    seen.emplace(key, visible);
    return visible;
  };
  std::vector<double> g(n + 2, kInf);
  std::vector<int> parent(n + 2, -1);
  std::vector<uint8_t> closed(n + 2, 0);
  std::priority_queue<grid::OpenEntry, std::vector<grid::OpenEntry>, grid::Later> open;
  g[root] = 0.0;
  closed[root] = 1;
  for (int c : cells_near(problem.start.position())) {
    if (!line_of_sight(root, c)) continue;
    g[c] = geometry::Distance(problem.start.position(), lattice.Point(c));
    parent[c] = root;
    open.push({g[c] + heuristic(c), g[c], c});
  }
  if (open.empty()) {
    return fail(method::Status::kInvalidStart,
                "no lattice point around the start is reachable from it");
  }
  // Path 2 of Theta*: straight from s's parent when it sees `next`; else path 1 via s, along a
  // swept lattice move (or the checked segment to the goal point).
  auto update = [&](int s, int next) {
    const int p = parent[s];
    double candidate;
    int via;
    if (line_of_sight(p, next)) {
      candidate = g[p] + geometry::Distance(position(p), position(next));
      via = p;
    } else {
      candidate = g[s] + geometry::Distance(position(s), position(next));
      via = s;
    }
    if (candidate < g[next]) {
      g[next] = candidate;
      parent[next] = via;
      open.push({candidate + heuristic(next), candidate, next});
    }
  };
  long expanded = 0;
  int reached = -1;
  bool timed_out = false, out_of_work = false;
  while (!open.empty()) {
    const grid::OpenEntry top = open.top();
    open.pop();
    const int s = top.vertex;
    if (closed[s]) continue;
    closed[s] = 1;
    // Every expansion: one costs up to 16 swept checks, some of them long lines of sight.
    ++expanded;
    if (clock.Seconds() > budget.time_limit_s) {
      timed_out = true;
      break;
    }
    if (budget.iterations > 0 && expanded > budget.iterations) {
      expanded = budget.iterations;
      out_of_work = true;
      break;
    }
    if (is_goal(s)) {
      reached = s;
      break;
    }
    for (int d = 0; d < maps::Lattice::kDirections; ++d) {
      const int32_t next = lattice.Move(s, d);
      if (next != maps::Lattice::kBlocked && !closed[next]) update(s, next);
    }
    if (near_goal[s] && !closed[target] && segment_free(lattice.Point(s), problem.goal)) {
      update(s, target);
    }
  }
  method::MethodResult result;
  result.extra["expanded"] = static_cast<double>(expanded);
  result.extra["line_of_sight_checks"] = static_cast<double>(line_of_sight_checks);
  result.extra["lattice_spacing"] = spacing;
  if (budget.iterations > 0 && (timed_out || out_of_work))
    result.stopped_by = out_of_work ? "iterations" : "time_limit";
  if (out_of_work) {
    result.status = method::Status::kTimeout;
    result.note = "the budget of " + std::to_string(budget.iterations) +
                  " expansions ended before the search did";
  } else if (reached < 0) {
    result.status = timed_out ? method::Status::kTimeout : method::Status::kInfeasible;
    result.note = timed_out ? "the budget ended before the search did"
                            : "no path at this resolution: no path through the refined "
                              "lattice's points reaches the goal region (every reachable "
                              "lattice state expanded)";
  } else {
    result.status = method::Status::kExact;
    for (int v = reached; v != root; v = parent[v]) {
      const geometry::Vec2 p = position(v);
      result.path.push_back({p.x, p.y, 0.0});
    }
    result.path.push_back(problem.start);
    std::reverse(result.path.begin(), result.path.end());
    geometry::AssignSegmentHeadings(result.path);
  }
  result.planning_time_s = clock.Seconds();
  if (!result.path.empty()) result.convergence_time_s = result.planning_time_s;
  return result;
}

}  // namespace planbench::planners
