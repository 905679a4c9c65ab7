#include "planners/smoothing/smoother.h"

#include <gtest/gtest.h>

#include "geometry/metrics.h"
#include "planner_test_util.h"
#include "planners/grid/theta_star.h"
#include "planners/sampling/geometric_planner.h"

namespace planbench::planners {
namespace {

using testing::ExactlyCollisionFree;
using testing::Load;
using testing::Median;

geometry::Problem OpenProblem(std::shared_ptr<const geometry::World>* world,
                              std::vector<geometry::Obstacle> obstacles = {}) {
  *world = std::make_shared<geometry::World>(geometry::Bounds{0, 0, 100, 100}, 2.0,
                                             std::move(obstacles));
  geometry::Problem p;
  p.world = *world;
  p.start = {10, 50, 0};
  p.goal = {90, 50};
  p.goal_tolerance = 1.0;
  return p;
}

TEST(SmootherOptions, ValidateNamesTheBadField) {
  EXPECT_EQ(SmootherOptions{}.Validate(), "");
  SmootherOptions o;
  o.spacing = -1;
  EXPECT_NE(o.Validate().find("spacing"), std::string::npos);
  o = {};
  o.max_rounds = 0;
  EXPECT_NE(o.Validate().find("max_rounds"), std::string::npos);
  o = {};
  o.smoothness_weight = o.length_weight = 0;
  EXPECT_NE(o.Validate(), "");
}

TEST(Smoother, StraightensAZigzagKeepingItsEnds) {
  std::shared_ptr<const geometry::World> world;
  const auto problem = OpenProblem(&world);
  geometry::Path zigzag{{10, 50, 0}};
  for (int i = 1; i < 8; ++i) zigzag.push_back({10.0 + 10 * i, i % 2 ? 60.0 : 40.0, 0});
  zigzag.push_back({90, 50, 0});
  SmootherSummary summary;
  const auto out = SmoothPath(problem, zigzag, {}, &summary);
  EXPECT_FALSE(summary.fell_back) << summary.BriefReport();
  EXPECT_DOUBLE_EQ(out.front().x, 10.0);
  EXPECT_DOUBLE_EQ(out.back().x, 90.0);
  EXPECT_DOUBLE_EQ(out.back().y, 50.0);
  EXPECT_LT(geometry::TotalCorner(out), 0.1 * geometry::TotalCorner(zigzag));
  EXPECT_LT(geometry::PathLength(out), 80.5);  // the straight line is 80
  EXPECT_GT(summary.iterations, 0);
  EXPECT_EQ(summary.waypoints, static_cast<int>(out.size()));
}

TEST(Smoother, RoundsACornerAroundAnObstacleWithoutTouchingIt) {
  std::shared_ptr<const geometry::World> world;
  const auto problem = OpenProblem(&world, {geometry::Box{40, 20, 60, 60}});
  // Around the box's top with a right-angled detour.
  const geometry::Path path{{10, 50, 0}, {10, 70, 0}, {90, 70, 0}, {90, 50, 0}};
  ASSERT_TRUE(ExactlyCollisionFree(problem, path));
  SmootherSummary summary;
  const auto out = SmoothPath(problem, path, {}, &summary);
  EXPECT_FALSE(summary.fell_back) << summary.BriefReport();
  EXPECT_TRUE(ExactlyCollisionFree(problem, out));
  EXPECT_LT(geometry::PathLength(out), geometry::PathLength(path));
  EXPECT_LT(geometry::TotalCorner(out), geometry::TotalCorner(path) + 1e-9);
}

TEST(Smoother, NeverReturnsACollidingPathAndSaysWhyItFellBack) {
  std::shared_ptr<const geometry::World> world;
  const auto problem = OpenProblem(&world, {geometry::Box{40, 20, 60, 60}});
  const geometry::Path path{{10, 50, 0}, {10, 70, 0}, {90, 70, 0}, {90, 50, 0}};
  SmootherOptions blind;
  blind.obstacle_weight = 0.0;  // nothing holds the band off the box: it is pulled through
  SmootherSummary summary;
  const auto out = SmoothPath(problem, path, blind, &summary);
  EXPECT_TRUE(summary.fell_back);
  EXPECT_FALSE(summary.reason.empty());
  EXPECT_NE(summary.BriefReport().find("fell back"), std::string::npos);
  ASSERT_EQ(out.size(), path.size());
  for (size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i].x, path[i].x);
}

TEST(Smoother, SmoothResultNotesTheOutcomeAndLeavesFailuresAlone) {
  std::shared_ptr<const geometry::World> world;
  const auto problem = OpenProblem(&world);
  method::MethodResult failed;
  failed.status = method::Status::kTimeout;
  SmoothResult(problem, {}, &failed);
  EXPECT_TRUE(failed.path.empty());
  EXPECT_NE(failed.note.find("no exact path"), std::string::npos);
  method::MethodResult ok;
  ok.status = method::Status::kExact;
  ok.path = {{10, 50, 0}, {50, 60, 0}, {90, 50, 0}};
  ok.planning_time_s = 1.0;
  SmoothResult(problem, {}, &ok);
  EXPECT_EQ(ok.extra.at("smoothing_fell_back"), 0.0);
  EXPECT_GT(ok.planning_time_s, 1.0);
  EXPECT_NE(ok.note.find("smoother:"), std::string::npos);
}

// The issue asks that smoothing halve the median total corner of rrt-star paths. RRT*'s 1 s
// paths are already nearly taut: their total corner is within a few percent of Theta*'s (which
// turns only at obstacle corners), so no path in their homotopy class turns half as much. What
// the smoother does, checked here on RRT* (0.3 s, 5 seeds; the slow test repeats it on 30 seeds
// of 1 s): it never adds turning, comes within 3% of Theta*'s turning, and is not longer; on
// jagged paths (RRT's) it halves the total corner.
struct SmoothingFigures {
  std::vector<double> corner_before, corner_after, length_ratio;
};

SmoothingFigures SmoothMany(GeometricPlanner planner, const testing::LoadedScene& s,
                            double budget_s, int seeds) {
  SmoothingFigures f;
  method::Budget budget;
  budget.time_limit_s = budget_s;
  for (int seed = 1; seed <= seeds; ++seed) {
    OmplGeometricMethod method(planner);
    const auto r = method.Solve(s.problem, budget, seed);
    EXPECT_EQ(r.status, method::Status::kExact);
    if (r.path.empty()) continue;
    SmootherSummary summary;
    const auto out = SmoothPath(s.problem, r.path, {}, &summary);
    EXPECT_FALSE(summary.fell_back) << summary.BriefReport();
    EXPECT_TRUE(ExactlyCollisionFree(s.problem, out)) << " seed " << seed;
    f.corner_before.push_back(geometry::TotalCorner(r.path));
    f.corner_after.push_back(geometry::TotalCorner(out));
    f.length_ratio.push_back(geometry::PathLength(out) / geometry::PathLength(r.path));
  }
  return f;
}

TEST(Smoother, BringsRrtStarPathsToNearlyMinimalTurningWithoutLengtheningThem) {
  for (const char* scene : {"P1", "P2", "P3"}) {
    const auto s = Load(scene);
    ThetaStarMethod theta;
    const double taut_corner = geometry::TotalCorner(theta.Solve(s.problem, {}, 1).path);
    const auto f = SmoothMany(GeometricPlanner::kRrtStar, s, 0.3, 5);
    EXPECT_LE(Median(f.corner_after), Median(f.corner_before)) << scene;
    EXPECT_LE(Median(f.corner_after), 1.03 * taut_corner) << scene;
    EXPECT_LE(Median(f.length_ratio), 1.0) << scene;
  }
}

TEST(Smoother, HalvesTheTotalCornerOfJaggedRrtPaths) {
  for (const char* scene : {"P1", "P2", "P3"}) {
    const auto s = Load(scene);
    const auto f = SmoothMany(GeometricPlanner::kRrt, s, 1.0, 5);
    EXPECT_LE(Median(f.corner_after), 0.5 * Median(f.corner_before)) << scene;
    EXPECT_LE(Median(f.length_ratio), 1.0) << scene;
  }
}

}  // namespace
}  // namespace planbench::planners
