#include "planners/sampling/control_planner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/metrics.h"
#include "geometry/pose.h"
#include "planner_test_util.h"
#include "support/sanitizers.h"

namespace planbench::planners {
namespace {

using geometry::WrapAngle;
using testing::ExactlyCollisionFree;
using testing::Load;

// A differential-drive robot cannot move sideways: between two poses joined by one constant
// control its centre moves along the chord at the mean of the two headings (forwards or
// backwards). Checked from the poses alone, independently of the model's code.
::testing::AssertionResult IsDiffDriveTrajectory(const geometry::Path& path, double max_step) {
  for (size_t i = 1; i < path.size(); ++i) {
    const auto& a = path[i - 1];
    const auto& b = path[i];
    const double chord = geometry::Distance(a, b);
    if (chord > max_step + 1e-9) {
      return ::testing::AssertionFailure()
             << "poses " << i - 1 << ", " << i << " are " << chord << " apart";
    }
    if (chord < 1e-9) continue;  // a turn on the spot
    const double mid = a.theta + 0.5 * WrapAngle(b.theta - a.theta);
    const double direction = std::atan2(b.y - a.y, b.x - a.x);
    const double off = std::abs(WrapAngle(direction - mid));
    if (std::min(off, geometry::kPi - off) > 1e-6) {
      return ::testing::AssertionFailure()
             << "pose " << i << " moves " << off << " rad off the robot's heading";
    }
  }
  return ::testing::AssertionSuccess();
}

TEST(OmplControl, TrajectoriesFollowTheDiffDriveArcsDenselyAndCollisionFree) {
  for (auto planner : {ControlPlanner::kSst, ControlPlanner::kRrt}) {
    for (const char* scene : {"P1", "P3"}) {
      const auto s = Load(scene);
      OmplControlMethod method(planner);
      if (planner == ControlPlanner::kSst) {
        ASSERT_EQ(method.params().Set("stop_on_first_solution", "true"), "");
      }
      method::Budget budget;
      budget.time_limit_s = 5.0;  // room for a loaded machine; it stops at the first solution
      const auto r = method.Solve(s.problem, budget, 5);
      ASSERT_EQ(r.status, method::Status::kExact) << method.name() << " on " << scene;
      EXPECT_TRUE(ExactlyCollisionFree(s.problem, r.path)) << method.name();
      EXPECT_TRUE(IsDiffDriveTrajectory(r.path, 1.0)) << method.name() << " on " << scene;
      EXPECT_DOUBLE_EQ(r.path.front().theta, s.problem.start.theta);
      // At least one pose per control step.
      EXPECT_GE(r.path.size(), r.extra.at("controls") + 1.0);
    }
  }
}

TEST(OmplControl, SstCostIsTheTrajectorysArcLength) {
  const auto s = Load("P1");
  OmplControlMethod sst(ControlPlanner::kSst);
  method::Budget budget;
  budget.time_limit_s = 2.0 * testing::kWallClockScale;
  const auto r = sst.Solve(s.problem, budget, 2);
  ASSERT_EQ(r.status, method::Status::kExact);
  ASSERT_FALSE(r.progress.empty());
  // The dense polyline's chords (at most a world unit of arc each) fall short of the arcs by
  // their sagittas only.
  const double arc = r.progress.back().best_cost;
  const double chords = geometry::PathLength(r.path);
  EXPECT_GE(arc, chords - 1e-9);
  EXPECT_LE(arc, 1.001 * chords);
}

TEST(OmplControl, ValidateRefusesMaxStepsBelowMinStepsForBothPlanners) {
  for (auto planner : {ControlPlanner::kSst, ControlPlanner::kRrt}) {
    OmplControlMethod method(planner);
    EXPECT_EQ(method.Validate(), "") << method.name();
    ASSERT_EQ(method.params().Set("min_steps", "5"), "");
    ASSERT_EQ(method.params().Set("max_steps", "2"), "");  // each value fine on its own
    EXPECT_NE(method.Validate().find("max_steps"), std::string::npos) << method.name();
    ASSERT_EQ(method.params().Set("max_steps", "5"), "");
    EXPECT_EQ(method.Validate(), "") << method.name();
  }
}

TEST(OmplControl, ValidateRefusesAStepThatOmplWouldReplace) {
  ControlPlannerOptions options;
  options.step = 1e-17;
  EXPECT_NE(options.Validate().find("step"), std::string::npos);
  options.step = 1e-3;
  EXPECT_EQ(options.Validate(), "");
}

TEST(OmplControl, ControlsHeldForAVeryLargeMaxStepsStillEndWithinTheBudget) {
  const auto s = Load("P1");
  for (auto planner : {ControlPlanner::kSst, ControlPlanner::kRrt}) {
    OmplControlMethod method(planner);
    ASSERT_EQ(method.params().Set("max_steps", "100000000"), "");
    ASSERT_EQ(method.Validate(), "");
    method::Budget budget;
    budget.time_limit_s = 0.2;
    const auto r = method.Solve(s.problem, budget, 3);
    EXPECT_LE(r.planning_time_s, budget.time_limit_s + 0.3) << method.name();
    EXPECT_NE(r.status, method::Status::kCrash) << method.name() << ": " << r.note;
  }
}

TEST(OmplControl, KinodynamicRrtIsReproduciblePerSeed) {
  const auto s = Load("P2");
  OmplControlMethod krrt(ControlPlanner::kRrt);
  const auto a = krrt.Solve(s.problem, {}, 21);
  const auto b = krrt.Solve(s.problem, {}, 21);
  ASSERT_EQ(a.status, method::Status::kExact);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].x, b.path[i].x);
    EXPECT_EQ(a.path[i].y, b.path[i].y);
  }
}

}  // namespace
}  // namespace planbench::planners
