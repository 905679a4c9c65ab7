#include "learners/dqn/replay_buffer.h"

#include <gtest/gtest.h>

#include <set>

namespace planbench::learners {
namespace {

Experience E(int state, int action, float reward = 0.0f) {
  Experience e;
  e.state = state;
  e.next = state + 1;
  e.action = static_cast<uint8_t>(action);
  e.reward = reward;
  return e;
}

TEST(ReplayBuffer, ARingOverwritesTheOldestOnceFull) {
  ReplayBuffer b(3);
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(b.Add(E(i, 0, static_cast<float>(i))));
  EXPECT_EQ(b.size(), 3u);
  std::multiset<float> rewards;
  for (size_t i = 0; i < b.size(); ++i) rewards.insert(b[i].reward);
  EXPECT_EQ(rewards, (std::multiset<float>{2.0f, 3.0f, 4.0f}));
  EXPECT_FALSE(b.distinct());
}

TEST(ReplayBuffer, DistinctModeStoresEachPairOnceAndForgetsOverwrittenOnes) {
  ReplayBuffer b(2, /*actions=*/4, /*pairs=*/40);
  EXPECT_TRUE(b.Add(E(1, 2)));
  EXPECT_FALSE(b.Add(E(1, 2)));  // the same (state, action): nothing new
  EXPECT_TRUE(b.Add(E(1, 3)));
  EXPECT_EQ(b.size(), 2u);
  EXPECT_TRUE(b.Add(E(5, 0)));  // overwrites (1, 2)
  EXPECT_TRUE(b.Add(E(1, 2)));  // so it can come back, overwriting (1, 3)
  EXPECT_FALSE(b.Add(E(5, 0)));
  EXPECT_THROW(b.Add(E(10, 0)), std::out_of_range);
}

TEST(ReplayBuffer, SamplesAreSeededAndInRange) {
  ReplayBuffer b(100);
  for (int i = 0; i < 10; ++i) b.Add(E(i, 0));
  Rng r1(4), r2(4);
  std::vector<uint32_t> a, c;
  b.Sample(64, r1, &a);
  b.Sample(64, r2, &c);
  EXPECT_EQ(a, c);
  std::set<uint32_t> seen(a.begin(), a.end());
  EXPECT_LE(*seen.rbegin(), 9u);
  EXPECT_GE(seen.size(), 8u);  // 64 draws of 10 miss one with probability < 0.01
  EXPECT_THROW(ReplayBuffer(0), std::invalid_argument);
}

}  // namespace
}  // namespace planbench::learners
