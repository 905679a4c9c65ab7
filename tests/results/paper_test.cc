#include "results/paper.h"

#include <gtest/gtest.h>

#include <string>

namespace planbench::results::paper {
namespace {

TEST(Paper, HrlClaimsAreClaimsOneToFiveOnTheHrlLabels) {
  const auto& hrl = HrlTable1Claims();
  ASSERT_EQ(hrl.size(), 5u);  // claim 6 compares learners, not Table 1 rows
  for (size_t i = 0; i < hrl.size(); ++i) {
    const Claim& plain = DirectionalClaims()[i];
    EXPECT_EQ(std::string(hrl[i].id), std::string(plain.id) + " (hrl-ddpg)");
    EXPECT_STREQ(hrl[i].text, plain.text);
    ASSERT_EQ(hrl[i].tests.size(), plain.tests.size());
    for (size_t j = 0; j < plain.tests.size(); ++j) {
      EXPECT_EQ(std::string(hrl[i].tests[j].base), std::string("hrl-") + plain.tests[j].base);
      EXPECT_EQ(std::string(hrl[i].tests[j].other), std::string("hrl-") + plain.tests[j].other);
      EXPECT_STREQ(hrl[i].tests[j].metric, plain.tests[j].metric);
      EXPECT_EQ(hrl[i].tests[j].expected_sign, plain.tests[j].expected_sign);
    }
  }
}

TEST(Paper, TheLearnerComparisonHoldsDdpgBesideHrlDdpg) {
  int ddpg = 0, hrl = 0;
  for (const auto& l : Learners()) {
    ddpg += std::string(l.label) == "ddpg";
    hrl += std::string(l.label) == "hrl-ddpg";
  }
  EXPECT_EQ(ddpg, 1);
  EXPECT_EQ(hrl, 1);
}

}  // namespace
}  // namespace planbench::results::paper
