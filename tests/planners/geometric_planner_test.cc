#include "planners/sampling/geometric_planner.h"

#include <gtest/gtest.h>

#include "geometry/metrics.h"
#include "planner_test_util.h"

namespace planbench::planners {
namespace {

using testing::ExactlyCollisionFree;
using testing::Load;

bool SamePath(const geometry::Path& a, const geometry::Path& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].x != b[i].x || a[i].y != b[i].y) return false;
  }
  return true;
}

TEST(OmplGeometric, TheSameSeedGivesTheSamePathEvenAfterOtherRuns) {
  const auto s = Load("P2");
  for (auto planner :
       {GeometricPlanner::kRrt, GeometricPlanner::kRrtConnect, GeometricPlanner::kFmt}) {
    OmplGeometricMethod method(planner);
    const auto first = method.Solve(s.problem, {}, 11);
    const auto other = method.Solve(s.problem, {}, 12);
    const auto again = method.Solve(s.problem, {}, 11);
    ASSERT_EQ(first.status, method::Status::kExact) << method.name();
    EXPECT_TRUE(SamePath(first.path, again.path)) << method.name();
    EXPECT_FALSE(SamePath(first.path, other.path)) << method.name();
    EXPECT_EQ(first.extra.at("ompl_seed"), 12.0);  // the run seed, made non-zero
  }
}

TEST(OmplGeometric, OptimizingPlannersBeatRrtOnLength) {
  const auto s = Load("P1");
  method::Budget budget;
  budget.time_limit_s = 1.0;
  OmplGeometricMethod rrt(GeometricPlanner::kRrt);
  OmplGeometricMethod bit(GeometricPlanner::kBitStar);
  double rrt_total = 0.0, bit_total = 0.0;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    rrt_total += geometry::PathLength(rrt.Solve(s.problem, budget, seed).path);
    bit_total += geometry::PathLength(bit.Solve(s.problem, budget, seed).path);
  }
  EXPECT_LT(bit_total, rrt_total);
  EXPECT_LT(bit_total / 3.0, 1.05 * testing::ReferenceLength("P1"));
}

TEST(OmplGeometric, SimplifiedPathsAreShorterAndStillCollisionFree) {
  const auto s = Load("P3");
  OmplGeometricMethod rrt(GeometricPlanner::kRrtConnect);
  ASSERT_EQ(rrt.params().Set("simplify", "true"), "");
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const auto r = rrt.Solve(s.problem, {}, seed);
    ASSERT_EQ(r.status, method::Status::kExact);
    EXPECT_TRUE(ExactlyCollisionFree(s.problem, r.path));
    EXPECT_LE(geometry::PathLength(r.path), r.extra.at("unsimplified_length") + 1e-9);
  }
}

TEST(OmplGeometric, ParametersAreDeclaredPerPlanner) {
  OmplGeometricMethod rrt_star(GeometricPlanner::kRrtStar);
  for (const char* p :
       {"range", "goal_bias", "rewire_factor", "simplify", "stop_on_first_solution"}) {
    EXPECT_TRUE(rrt_star.params().Has(p)) << p;
  }
  EXPECT_FALSE(rrt_star.params().Has("samples_per_batch"));
  OmplGeometricMethod rrt_connect(GeometricPlanner::kRrtConnect);
  EXPECT_FALSE(rrt_connect.params().Has("stop_on_first_solution"));  // it always stops there
  EXPECT_NE(rrt_star.params().Set("goal_bias", "1.5"), "");
  EXPECT_NE(rrt_star.params().Set("range", "-1"), "");
}

}  // namespace
}  // namespace planbench::planners
