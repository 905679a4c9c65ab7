#include "method/budget.h"

#include <gtest/gtest.h>

#include <limits>

namespace planbench::method {
namespace {

TEST(Status, NamesRoundTrip) {
  for (Status s : {Status::kExact, Status::kApproximate, Status::kTimeout, Status::kInfeasible,
                   Status::kInvalidStart, Status::kInvalidGoal, Status::kCrash}) {
    EXPECT_EQ(StatusFromString(ToString(s)), s);
  }
  EXPECT_FALSE(StatusFromString("solved").has_value());
  EXPECT_STREQ(ToString(Status::kInvalidStart), "invalid_start");
}

TEST(Budget, ValidationNamesTheField) {
  Budget b;
  EXPECT_EQ(b.Validate(), "");
  b.time_limit_s = -1;
  EXPECT_NE(b.Validate().find("time_limit_s"), std::string::npos);
}

TEST(Budget, RefusesLimitsTheClockOrTheRunnerCannotHold) {
  Budget b;
  b.time_limit_s = kMaxTimeLimitS;
  EXPECT_EQ(b.Validate(), "");
  b.time_limit_s = kMaxTimeLimitS * 2;
  EXPECT_NE(b.Validate().find("at most 1e6 s"), std::string::npos) << b.Validate();
  b = Budget{};
  b.time_limit_s = std::numeric_limits<double>::infinity();
  EXPECT_NE(b.Validate().find("time_limit_s"), std::string::npos);
  b = Budget{};
  b.max_episodes = 0;
  EXPECT_NE(b.Validate().find("max_episodes"), std::string::npos);
  b = Budget{};
  b.memory_limit_mb = kMaxMemoryLimitMb + 1;
  EXPECT_NE(b.Validate().find("memory_limit_mb must be at most"), std::string::npos);
}

}  // namespace
}  // namespace planbench::method
