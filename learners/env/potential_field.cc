#include "learners/env/potential_field.h"

#include <algorithm>
#include <cmath>

#include "geometry/world.h"

namespace planbench::learners {

std::string PotentialFieldOptions::Validate() const {
  if (!std::isfinite(attractive_gain) || attractive_gain < 0) return "attractive_gain must be >= 0";
  if (!std::isfinite(repulsive_gain) || repulsive_gain < 0) return "repulsive_gain must be >= 0";
  if (!(repulsive_range > 0) || !std::isfinite(repulsive_range)) {
    return "repulsive_range must be > 0";
  }
  if (!(min_clearance > 0) || !(min_clearance < repulsive_range)) {
    return "min_clearance must be in (0, repulsive_range)";
  }
  return "";
}

PotentialField::PotentialField(const geometry::Problem& problem, PotentialFieldOptions options)
    : world_(problem.world),
      goal_(problem.goal),
      spacing_(problem.lattice_spacing),
      options_(options) {
  const auto& b = world_->bounds();
  diagonal_ = std::hypot(b.x_max - b.x_min, b.y_max - b.y_min);
}

double PotentialField::Attractive(const geometry::Vec2& p) const {
  const double d = geometry::Distance(p, goal_) / diagonal_;
  return 0.5 * options_.attractive_gain * d * d;
}

double PotentialField::Repulsive(const geometry::Vec2& p) const {
  if (options_.repulsive_gain == 0.0) return 0.0;
  const double clearance = world_->IsValid(p) ? world_->ObstacleClearance(p) / spacing_ : 0.0;
  const double rho = std::max(clearance, options_.min_clearance);
  if (rho >= options_.repulsive_range) return 0.0;
  const double x = 1.0 / rho - 1.0 / options_.repulsive_range;
  return 0.5 * options_.repulsive_gain * x * x;
}

}  // namespace planbench::learners
