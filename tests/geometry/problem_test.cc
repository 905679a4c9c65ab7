#include "geometry/problem.h"

#include <gtest/gtest.h>

#include "geometry/params.h"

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

TEST(ParamSet, SetsChecksAndReportsValues) {
  double gamma = 0.99;
  int actions = 4;
  bool field = false;
  std::string mode = "a";
  ParamSet p;
  p.Declare("discount", &gamma, "gamma",
            [](double v) { return v >= 0 && v <= 1 ? "" : "must be in [0, 1]"; });
  p.Declare("actions", &actions, "4 or 8",
            [](int v) { return v == 4 || v == 8 ? "" : "must be 4 or 8"; });
  p.Declare("field", &field, "on/off");
  p.Declare("mode", &mode, "a or b", {"a", "b"});
  EXPECT_EQ(p.Values().at("discount"), "0.99");  // shortest text that reads back exactly
  EXPECT_EQ(p.Set("discount", "0.5"), "");
  EXPECT_DOUBLE_EQ(gamma, 0.5);
  EXPECT_NE(p.Set("discount", "2").find("must be in [0, 1]"), std::string::npos);
  EXPECT_NE(p.Set("actions", "4.5").find("expects an integer"), std::string::npos);
  EXPECT_EQ(p.Set("field", "on"), "");
  EXPECT_TRUE(field);
  EXPECT_NE(p.Set("mode", "c").find("expects one of: a, b"), std::string::npos);
  const std::string unknown = p.Set("colour", "red");
  EXPECT_NE(unknown.find("unknown parameter 'colour' (valid: actions, discount, field, mode)"),
            std::string::npos)
      << unknown;
  EXPECT_EQ(actions, 4);
}

}  // namespace
}  // namespace planbench::geometry
