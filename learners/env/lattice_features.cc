#include "learners/env/lattice_features.h"

#include <algorithm>

#include "geometry/world.h"

namespace planbench::learners {

std::string FeatureOptions::Validate() const {
  if (!position && !heading && !rays && !clearance) return "features: at least one kind is needed";
  if (ray_length < 1 || ray_length > 40) return "ray_length must be in [1, 40]";
  if (!(clearance_range > 0)) return "clearance_range must be > 0";
  return "";
}

std::vector<std::string> FeatureNames(const FeatureOptions& options, int headings) {
  std::vector<std::string> names;
  if (options.position) names.insert(names.end(), {"x", "y"});
  if (options.heading && headings == 8) {
    for (int h = 0; h < 8; ++h) names.push_back("heading" + std::to_string(h));
  }
  if (options.rays) {
    for (int d = 0; d < 8; ++d) names.push_back("ray" + std::to_string(d));
  }
  if (options.clearance) names.push_back("clearance");
  return names;
}

LatticeFeatures::LatticeFeatures(const geometry::Problem& problem, const LatticeMdp& mdp,
                                 FeatureOptions options)
    : names_(FeatureNames(options, mdp.headings())) {
  const bool headings = mdp.headings() == 8;

  const maps::Lattice& lattice = mdp.lattice();
  const auto& b = problem.world->bounds();
  table_ = Matrix::Zero(static_cast<Eigen::Index>(names_.size()), mdp.num_states());
  for (int s = 0; s < mdp.num_states(); ++s) {
    if (!mdp.IsValid(s)) continue;
    const int cell = mdp.Cell(s);
    const geometry::Vec2 p = lattice.Point(cell);
    int row = 0;
    if (options.position) {
      table_(row++, s) = static_cast<Real>(2.0 * (p.x - b.x_min) / (b.x_max - b.x_min) - 1.0);
      table_(row++, s) = static_cast<Real>(2.0 * (p.y - b.y_min) / (b.y_max - b.y_min) - 1.0);
    }
    if (options.heading && headings) {
      table_(row + mdp.Heading(s), s) = 1;
      row += 8;
    }
    if (options.rays) {
      const int base = headings ? mdp.Heading(s) : 0;
      for (int k = 0; k < 8; ++k) {
        const int dir = (base + k) % 8;
        int free = 0, c = cell;
        while (free < options.ray_length) {
          const int next = lattice.Move(c, dir);
          if (next == maps::Lattice::kBlocked) break;
          ++free;
          if (lattice.IsGoal(next)) {
            free = options.ray_length;  // the goal ends the ray as open
            break;
          }
          c = next;
        }
        table_(row++, s) = static_cast<Real>(free) / options.ray_length;
      }
    }
    if (options.clearance) {
      const double c = problem.world->Clearance(p) / (lattice.spacing() * options.clearance_range);
      table_(row++, s) = static_cast<Real>(std::clamp(c, 0.0, 1.0));
    }
  }
}

}  // namespace planbench::learners
