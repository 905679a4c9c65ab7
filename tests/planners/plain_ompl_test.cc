#include "planners/sampling/plain_ompl.h"

#include <gtest/gtest.h>

#include "planner_test_util.h"
#include "planners/sampling/geometric_planner.h"

namespace planbench::planners {
namespace {

// The overhead benchmark compares like with like only if both programs find the same paths.
TEST(PlainOmpl, FindsTheSameFirstPathsAsPlanbench) {
  for (const char* scene : {"P1", "P2", "P3"}) {
    const auto s = testing::Load(scene);
    OmplGeometricMethod rrt_star(GeometricPlanner::kRrtStar);
    ASSERT_EQ(rrt_star.params().Set("stop_on_first_solution", "true"), "");
    for (uint64_t seed = 0; seed < 8; ++seed) {
      const auto r = rrt_star.Solve(s.problem, {}, seed);
      const geometry::Path plain =
          PlainOmplFirstSolution(s.problem, GeometricPlanner::kRrtStar, {}, seed, 1.0);
      ASSERT_EQ(r.status, method::Status::kExact) << scene << " seed " << seed;
      ASSERT_EQ(r.path.size(), plain.size()) << scene << " seed " << seed;
      for (size_t i = 0; i < plain.size(); ++i) {
        EXPECT_EQ(r.path[i].x, plain[i].x) << scene << " seed " << seed << " pose " << i;
        EXPECT_EQ(r.path[i].y, plain[i].y) << scene << " seed " << seed << " pose " << i;
      }
    }
  }
}

}  // namespace
}  // namespace planbench::planners
