#include "planners/grid/grid_astar.h"

#include <algorithm>
#include <cmath>

namespace planbench::planners {
namespace {

constexpr double kSqrt2 = 1.41421356237309504880;
constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};

double Octile(int dx, int dy) {
  dx = std::abs(dx);
  dy = std::abs(dy);
  return std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy);
}

}  // namespace

GridAStar::GridAStar(const maps::GridMap& grid)
    : grid_(grid),
      g_(grid.blocked.size()),
      parent_(grid.blocked.size()),
      seen_(grid.blocked.size(), 0),
      closed_(grid.blocked.size(), 0) {}

GridPathResult GridAStar::Search(int sx, int sr, int gx, int gr) {
  GridPathResult result;
  if (!grid_.Free(sx, sr) || !grid_.Free(gx, gr)) return result;
  if (++generation_ == 0) {  // wrapped: forget every stamp
    std::fill(seen_.begin(), seen_.end(), 0);
    std::fill(closed_.begin(), closed_.end(), 0);
    generation_ = 1;
  }
  const int w = grid_.width;
  // Smallest f first; ties go to the larger g, the entry nearer the goal.
  auto later = [](const OpenEntry& a, const OpenEntry& b) {
    return a.f > b.f || (a.f == b.f && a.g < b.g);
  };
  open_.clear();
  const int start = sr * w + sx, goal = gr * w + gx;
  g_[start] = 0.0;
  parent_[start] = -1;
  seen_[start] = generation_;
  open_.push_back({Octile(gx - sx, gr - sr), 0.0, start});
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), later);
    const OpenEntry top = open_.back();
    open_.pop_back();
    if (closed_[top.cell] == generation_) continue;
    closed_[top.cell] = generation_;
    ++result.expanded;
    if (top.cell == goal) {
      result.found = true;
      result.length = g_[goal];
      for (int c = goal; c >= 0; c = parent_[c]) result.cells.push_back({c % w, c / w});
      std::reverse(result.cells.begin(), result.cells.end());
      return result;
    }
    const int x = top.cell % w, r = top.cell / w;
    for (int d = 0; d < 8; ++d) {
      const int nx = x + kDx[d], nr = r + kDy[d];
      if (!grid_.Free(nx, nr)) continue;
      // A diagonal move may not cut a blocked corner: both cells beside it must be free.
      if (d % 2 == 1 && (!grid_.Free(nx, r) || !grid_.Free(x, nr))) continue;
      const int next = nr * w + nx;
      if (closed_[next] == generation_) continue;
      const double candidate = top.g + (d % 2 == 0 ? 1.0 : kSqrt2);
      if (seen_[next] == generation_ && candidate >= g_[next]) continue;
      seen_[next] = generation_;
      g_[next] = candidate;
      parent_[next] = top.cell;
      open_.push_back({candidate + Octile(gx - nx, gr - nr), candidate, next});
      std::push_heap(open_.begin(), open_.end(), later);
    }
  }
  return result;
}

}  // namespace planbench::planners
