#include "geometry/problem.h"

#include <gtest/gtest.h>

namespace planbench::geometry {
namespace {

TEST(Problem, StatusNamesRoundTrip) {
  for (Status s : {Status::kExact, Status::kApproximate, Status::kTimeout, Status::kInfeasible,
                   Status::kInvalidStart, Status::kInvalidGoal, Status::kCrash}) {
    EXPECT_EQ(StatusFromString(ToString(s)), s);
  }
  EXPECT_FALSE(StatusFromString("solved").has_value());
  EXPECT_STREQ(ToString(Status::kInvalidStart), "invalid_start");
}

TEST(Problem, BudgetValidationNamesTheField) {
  Budget b;
  EXPECT_EQ(b.Validate(), "");
  b.time_limit_s = -1;
  EXPECT_NE(b.Validate().find("time_limit_s"), std::string::npos);
}

TEST(Problem, InGoalUsesTheTolerance) {
  Problem p;
  p.goal = {10, 10};
  p.goal_tolerance = 2.5;
  EXPECT_TRUE(p.InGoal({12.5, 10, 0}));
  EXPECT_FALSE(p.InGoal({12.6, 10, 0}));
}

}  // namespace
}  // namespace planbench::geometry
