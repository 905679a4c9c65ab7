#include "learners/common/replay_ring.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace planbench::learners {
namespace {

TEST(ReplayRing, PushesSlotsInOrderAndWrapsToTheOldest) {
  ReplayRing ring(3);
  std::vector<long> slots;
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(ring.next(), i % 3);
    slots.push_back(ring.Push());
    EXPECT_EQ(ring.size(), std::min(i + 1, 3));
  }
  EXPECT_EQ(slots, (std::vector<long>{0, 1, 2, 0, 1, 2, 0}));
  EXPECT_TRUE(ring.full());
  EXPECT_THROW(ReplayRing(0), std::invalid_argument);
}

// The draw is the one every replay made before the ring was shared (dqn: UniformInt; ddpg:
// the same multiply-shift on a long size), so that training stays bit-identical.
TEST(ReplayRing, SamplesAsUniformIntOnOneDrawEach) {
  ReplayRing ring(1000);
  for (int i = 0; i < 37; ++i) ring.Push();
  Rng a(42), b(42);
  for (int k = 0; k < 200; ++k) {
    const long i = ring.Sample(a);
    EXPECT_EQ(i, UniformInt(b, 37));
    EXPECT_GE(i, 0);
    EXPECT_LT(i, 37);
  }
  EXPECT_EQ(a(), b());  // one draw of the stream per sample
}

TEST(ContinuousReplay, BatchesHoldTheSampledTransitionsInDrawOrder) {
  ContinuousReplay replay(/*observation_size=*/2, /*action_size=*/2, /*capacity=*/4);
  for (int t = 0; t < 6; ++t) {  // 0 and 1 are overwritten by 4 and 5
    const float obs[2] = {static_cast<float>(t), 0.5f};
    const float next[2] = {static_cast<float>(t + 1), 0.5f};
    const double action[2] = {0.1 * t, -0.1 * t};
    replay.Add(obs, action, 10.0 * t, next, t % 2 == 1);
  }
  EXPECT_EQ(replay.size(), 4);
  ContinuousReplay::Matrix s, a, s2;
  ContinuousReplay::Vector r, term;
  Rng rng(7), same(7);
  replay.SampleBatch(16, rng, &s, &a, &r, &s2, &term);
  ASSERT_EQ(s.cols(), 16);
  // Slot k holds transition t = k + 4 for k < 2, else t = k.
  for (int j = 0; j < 16; ++j) {
    const int slot = UniformInt(same, 4);
    const int t = slot < 2 ? slot + 4 : slot;
    EXPECT_EQ(s(0, j), static_cast<float>(t));
    EXPECT_EQ(s2(0, j), static_cast<float>(t + 1));
    EXPECT_EQ(a(0, j), static_cast<float>(0.1 * t));
    EXPECT_EQ(a(1, j), static_cast<float>(-0.1 * t));
    EXPECT_EQ(r[j], static_cast<float>(10.0 * t));
    EXPECT_EQ(term[j], t % 2 == 1 ? 1.0f : 0.0f);
  }
}

}  // namespace
}  // namespace planbench::learners
