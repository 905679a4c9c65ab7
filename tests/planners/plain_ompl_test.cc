#include "planners/sampling/plain_ompl.h"

#include <gtest/gtest.h>

#include "planner_test_util.h"
#include "planners/sampling/geometric_planner.h"

namespace planbench::planners {
namespace {

// The overhead benchmark compares like with like only if both programs find the same paths.
TEST(PlainOmpl, FindsTheSameFirstPathsAsPlanbench) {
  for (const GeometricPlanner planner :
       {GeometricPlanner::kRrtStar, GeometricPlanner::kRrtConnect}) {
    for (const char* scene : {"P1", "P2", "P3"}) {
      const auto s = testing::Load(scene);
      OmplGeometricMethod method(planner);
      if (planner == GeometricPlanner::kRrtStar) {
        ASSERT_EQ(method.params().Set("stop_on_first_solution", "true"), "");
      }
      const std::string what = method.name() + " on " + scene + " seed ";
      for (uint64_t seed = 0; seed < 8; ++seed) {
        const auto r = method.Solve(s.problem, {}, seed);
        const geometry::Path plain = PlainOmplFirstSolution(s.problem, planner, {}, seed, 1.0);
        ASSERT_EQ(r.status, method::Status::kExact) << what << seed;
        ASSERT_EQ(r.path.size(), plain.size()) << what << seed;
        for (size_t i = 0; i < plain.size(); ++i) {
          EXPECT_EQ(r.path[i].x, plain[i].x) << what << seed << " pose " << i;
          EXPECT_EQ(r.path[i].y, plain[i].y) << what << seed << " pose " << i;
        }
      }
    }
  }
}

}  // namespace
}  // namespace planbench::planners
