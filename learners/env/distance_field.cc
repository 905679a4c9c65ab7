#include "learners/env/distance_field.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include "geometry/world.h"
#include "maps/lattice.h"

namespace planbench::learners {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

const char* ToString(DistanceKind kind) {
  return kind == DistanceKind::kGeodesic ? "geodesic" : "euclidean";
}

DistanceField::DistanceField(const geometry::Problem& problem, DistanceKind kind,
                             double wall_margin)
    : kind_(kind), goal_(problem.goal), origin_(problem.lattice_origin) {
  if (kind_ == DistanceKind::kEuclidean) {
    // No lattice to build (its validity checks cost more than a hop controller's whole Drive).
    const auto& b = problem.world->bounds();
    spacing_ = problem.lattice_spacing;
    unreachable_ = 4.0 * std::hypot(b.width(), b.height());
    return;
  }
  const maps::Lattice lattice(problem, maps::LatticeOptions{1});
  spacing_ = lattice.spacing();
  nx_ = lattice.nx();
  ny_ = lattice.ny();
  unreachable_ = 4.0 * std::hypot(nx_ * spacing_, ny_ * spacing_);
  // Dijkstra from every goal cell (seeded with its distance to the goal point) over the
  // 8-connected swept moves of step 1; moves are symmetric, so distances from the goal are
  // distances to it.
  lattice_.assign(lattice.num_cells(), kInf);
  std::vector<double> factor(lattice.num_cells(), 1.0);
  if (wall_margin > 0.0) {
    for (int c = 0; c < lattice.num_cells(); ++c) {
      if (!lattice.IsState(c)) continue;
      const double clearance = problem.world->Clearance(lattice.Point(c));
      factor[c] = 1.0 + std::max(0.0, 1.0 - clearance / wall_margin);
    }
  }
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  for (int c = 0; c < lattice.num_cells(); ++c) {
    if (lattice.IsState(c) && lattice.IsGoal(c)) {
      lattice_[c] = geometry::Distance(lattice.Point(c), goal_);
      open.push({lattice_[c], c});
    }
  }
  while (!open.empty()) {
    const auto [d, c] = open.top();
    open.pop();
    if (d > lattice_[c]) continue;
    for (int dir = 0; dir < maps::Lattice::kDirections; ++dir) {
      const int32_t next = lattice.Move(c, dir);
      if (next == maps::Lattice::kBlocked) continue;
      const double nd =
          d + factor[next] * geometry::Distance(lattice.Point(c), lattice.Point(next));
      if (nd < lattice_[next]) {
        lattice_[next] = nd;
        open.push({nd, next});
      }
    }
  }
}

double DistanceField::At(const geometry::Vec2& p) const {
  if (kind_ == DistanceKind::kEuclidean) return geometry::Distance(p, goal_);
  const double fx = (p.x - origin_.x) / spacing_, fy = (p.y - origin_.y) / spacing_;
  const int i0 = static_cast<int>(std::floor(fx)), j0 = static_cast<int>(std::floor(fy));
  const double ax = fx - i0, ay = fy - j0;
  double sum = 0.0, weight = 0.0;
  for (int dj = 0; dj <= 1; ++dj) {
    for (int di = 0; di <= 1; ++di) {
      const int i = i0 + di, j = j0 + dj;
      if (i < 0 || j < 0 || i >= nx_ || j >= ny_) continue;
      const double v = lattice_[j * nx_ + i];
      if (!std::isfinite(v)) continue;
      const double w = (di ? ax : 1.0 - ax) * (dj ? ay : 1.0 - ay);
      sum += w * v;
      weight += w;
    }
  }
  if (weight > 1e-9) return sum / weight;
  double best = unreachable_;
  const int ic = static_cast<int>(std::lround(fx)), jc = static_cast<int>(std::lround(fy));
  for (int j = jc - 2; j <= jc + 2; ++j) {
    for (int i = ic - 2; i <= ic + 2; ++i) {
      if (i < 0 || j < 0 || i >= nx_ || j >= ny_) continue;
      const double v = lattice_[j * nx_ + i];
      if (!std::isfinite(v)) continue;
      const geometry::Vec2 q{origin_.x + i * spacing_, origin_.y + j * spacing_};
      best = std::min(best, v + geometry::Distance(p, q));
    }
  }
  return best;
}

double DistanceField::DescentDirection(const geometry::Vec2& p) const {
  const double h = 0.25 * spacing_;
  const double gx = At({p.x + h, p.y}) - At({p.x - h, p.y});
  const double gy = At({p.x, p.y + h}) - At({p.x, p.y - h});
  if (std::hypot(gx, gy) < 1e-12 || !std::isfinite(gx) || !std::isfinite(gy)) {
    return std::atan2(goal_.y - p.y, goal_.x - p.x);
  }
  return std::atan2(-gy, -gx);
}

}  // namespace planbench::learners
