#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "learners/a3c/shared_network.h"

namespace planbench::learners {
namespace {

using Vector = SharedNetwork::Vector;

nn::OptimizerOptions AdamAt(double rate) { return {nn::OptimizerOptions::Kind::kAdam, rate}; }

// A size that is not a multiple of the stripe, so that the last stripe is short.
constexpr long kSize = 2 * SharedNetwork::kStripe + 333;

Vector Ramp(long n, float scale) {
  Vector v(n);
  for (long i = 0; i < n; ++i) v[i] = scale * static_cast<float>((i * 37) % 101 - 50);
  return v;
}

TEST(A3cSharedNetwork, SteppingStripeByStripeFromAnyStripeIsOneAdamStepOfTheWholeVectorBitForBit) {
  SharedNetwork shared(kSize, AdamAt(1e-2));
  ASSERT_EQ(shared.num_stripes(), 3);
  Vector whole = Ramp(kSize, 0.01f);
  shared.Set(whole);
  auto adam = nn::MakeOptimizer<float>(kSize, AdamAt(1e-2));
  Vector local = Vector::Zero(kSize);
  std::vector<Vector> scratch;
  for (int step = 0; step < 5; ++step) {
    const Vector grads = Ramp(kSize, 0.1f * static_cast<float>(step + 1));
    adam->Step(whole, grads);
    shared.StepAndCopyTo(grads, &local, &scratch, step % shared.num_stripes());
    ASSERT_EQ(local, whole) << "step " << step;
  }
  Vector copied = Vector::Zero(kSize);
  shared.CopyTo(&copied, 2);
  EXPECT_EQ(copied, whole);
}

TEST(A3cSharedNetwork, TwoThreadsSteppingAtOnceLoseNoUpdate) {
  // With one constant gradient every order of the steps gives the same result, so two threads'
  // 200 steps each must equal 400 steps in one thread (a lost or torn update would not).
  SharedNetwork shared(kSize, AdamAt(1e-3));
  const Vector grads = Ramp(kSize, 0.05f);
  auto adam = nn::MakeOptimizer<float>(kSize, AdamAt(1e-3));
  Vector expected = Vector::Zero(kSize);
  for (int i = 0; i < 400; ++i) adam->Step(expected, grads);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      Vector local = Vector::Zero(kSize);
      std::vector<Vector> scratch;
      for (int i = 0; i < 200; ++i) {
        shared.StepAndCopyTo(grads, &local, &scratch, shared.FirstStripe(t, 2));
      }
    });
  }
  for (auto& t : threads) t.join();
  Vector result = Vector::Zero(kSize);
  shared.CopyTo(&result);
  EXPECT_EQ(result, expected);
}

TEST(A3cSharedNetwork, WorkersStartAtStripesSpreadEvenly) {
  const SharedNetwork shared(6 * SharedNetwork::kStripe, AdamAt(1e-3));
  EXPECT_EQ(shared.FirstStripe(0, 2), 0);
  EXPECT_EQ(shared.FirstStripe(1, 2), 3);
  EXPECT_EQ(shared.FirstStripe(2, 3), 4);
  EXPECT_EQ(shared.FirstStripe(0, 1), 0);
}

TEST(A3cSharedNetwork, RefusesAnOptimiserOtherThanAdam) {
  EXPECT_THROW(SharedNetwork(10, {nn::OptimizerOptions::Kind::kSgd, 1e-3}), std::invalid_argument);
}

}  // namespace
}  // namespace planbench::learners
