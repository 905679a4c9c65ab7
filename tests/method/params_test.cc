#include "method/params.h"

#include <gtest/gtest.h>

#include <string>

namespace planbench::method {
namespace {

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

TEST(ParamSet, AnUnknownNameSuggestsTheNearestValidOne) {
  double gamma = 0.9;
  long cap = 10;
  ParamSet p;
  p.Declare("discount", &gamma, "gamma");
  p.Declare("max_episode_steps", &cap, "cap");
  EXPECT_EQ(p.Set("discont", "0.5"),
            "unknown parameter 'discont'; did you mean 'discount'? (valid: discount, "
            "max_episode_steps)");
  // Too far from every name to be a misspelling: no suggestion.
  EXPECT_EQ(p.Set("xyz", "1"), "unknown parameter 'xyz' (valid: discount, max_episode_steps)");
  EXPECT_EQ(NearestName("actoins", {"actions", "step"}), "actions");
  EXPECT_EQ(NearestName("a", {"step"}), "");
}

TEST(ParamSet, ABadValueIsRefusedAndLeavesTheFieldAsItWas) {
  double rate = 0.1;
  int actions = 4;
  ParamSet p;
  p.Declare("learning_rate", &rate, "alpha", Above(0.0));
  p.Declare("actions", &actions, "4 or 8", OneOf(4, 8));
  EXPECT_EQ(p.Set("learning_rate", "0"), "parameter 'learning_rate' must be > 0, not '0'");
  EXPECT_EQ(p.Set("learning_rate", "nan"),
            "parameter 'learning_rate' expects a finite number, not 'nan'");
  EXPECT_EQ(p.Set("learning_rate", "0.1x"),
            "parameter 'learning_rate' expects a finite number, not '0.1x'");
  EXPECT_DOUBLE_EQ(rate, 0.1);
  EXPECT_EQ(p.Set("actions", "6"), "parameter 'actions' must be 4 or 8, not '6'");
  EXPECT_EQ(actions, 4);
}

TEST(ParamSet, ChoicesAndBooleansReadTheirSynonymsAndWriteOneName) {
  enum class Kind { kA, kB };
  Kind kind = Kind::kA;
  bool flag = false;
  ParamSet p;
  p.DeclareChoice<Kind>("kind", &kind, "a or b", {{"a", Kind::kA}, {"b", Kind::kB}});
  p.Declare("flag", &flag, "on/off");
  EXPECT_EQ(p.Values().at("kind"), "a");
  EXPECT_EQ(p.Set("kind", "b"), "");
  EXPECT_EQ(kind, Kind::kB);
  EXPECT_EQ(p.Values().at("kind"), "b");
  EXPECT_EQ(p.Set("kind", "c"), "parameter 'kind' expects one of: a, b, not 'c'");
  for (const char* yes : {"1", "true", "on", "yes"}) {
    flag = false;
    EXPECT_EQ(p.Set("flag", yes), "");
    EXPECT_TRUE(flag) << yes;
    EXPECT_EQ(p.Values().at("flag"), "on");
  }
  EXPECT_EQ(p.Set("flag", "no"), "");
  EXPECT_EQ(p.Values().at("flag"), "off");
  EXPECT_NE(p.Set("flag", "maybe").find("expects on/off"), std::string::npos);
}

TEST(ParamSet, NumbersAreWrittenAsTheShortestTextThatReadsBackExactly) {
  for (double v : {0.1, 1.0 / 3.0, 1e-300, 2.5e10, -0.0, 12345.678901234567}) {
    EXPECT_EQ(std::stod(FormatNumber(v)), v) << FormatNumber(v);
  }
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(30.0), "30");
  double x = 0.0;
  ParamSet p;
  p.Declare("x", &x, "a number");
  EXPECT_EQ(p.Set("x", "0.30000000000000004"), "");
  EXPECT_EQ(p.Values().at("x"), "0.30000000000000004");
  EXPECT_EQ(p.Names(), "x");
  EXPECT_EQ(ParamSet().Names(), "none");
  EXPECT_EQ(p.Describe(), "  x = 0.30000000000000004  a number\n");
}

}  // namespace
}  // namespace planbench::method
