#include <gtest/gtest.h>

#include <cmath>
#include <thread>
#include <vector>

#include "learners/a3c/shared_network.h"

namespace planbench::learners {
namespace {

using Vector = SharedNetwork::Vector;
using Kind = SharedOptimizerOptions::Kind;

SharedOptimizerOptions At(Kind kind, double rate, bool lock_free = false) {
  SharedOptimizerOptions o;
  o.kind = kind;
  o.learning_rate = rate;
  o.lock_free = lock_free;
  return o;
}
nn::OptimizerOptions AdamAt(double rate) { return {nn::OptimizerOptions::Kind::kAdam, rate}; }

// A size that is not a multiple of the stripe, so that the last stripe is short.
constexpr long kSize = 2 * SharedNetwork::kStripe + 333;

Vector Ramp(long n, float scale) {
  Vector v(n);
  for (long i = 0; i < n; ++i) v[i] = scale * static_cast<float>((i * 37) % 101 - 50);
  return v;
}

// Mnih et al.'s shared RMSProp on the whole vector, the reference of the stripes.
void RmsPropStep(const SharedOptimizerOptions& o, Vector* params, Vector* ms, const Vector& g) {
  const float alpha = static_cast<float>(o.rmsprop_decay);
  *ms = alpha * *ms + (1.0f - alpha) * g.cwiseProduct(g);
  params->array() -= static_cast<float>(o.learning_rate) * g.array() /
                     (ms->array() + static_cast<float>(o.rmsprop_epsilon)).sqrt();
}

TEST(A3cSharedNetwork, SteppingStripeByStripeFromAnyStripeIsOneAdamStepOfTheWholeVectorBitForBit) {
  SharedNetwork shared(kSize, At(Kind::kAdam, 1e-2));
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

TEST(A3cSharedNetwork, SteppingStripeByStripeIsOneRmsPropStepOfTheWholeVectorBitForBit) {
  const SharedOptimizerOptions o = At(Kind::kRmsProp, 1e-2);
  SharedNetwork shared(kSize, o);
  Vector whole = Ramp(kSize, 0.01f), ms = Vector::Zero(kSize);
  shared.Set(whole);
  Vector local = Vector::Zero(kSize);
  std::vector<Vector> scratch;
  for (int step = 0; step < 5; ++step) {
    const Vector grads = Ramp(kSize, 0.1f * static_cast<float>(step + 1));
    RmsPropStep(o, &whole, &ms, grads);
    shared.StepAndCopyTo(grads, &local, &scratch, step % shared.num_stripes());
    ASSERT_EQ(local, whole) << "step " << step;
  }
}

// The lock-free steps are a scalar loop, the locked ones Eigen's vectorised expressions: the same
// update up to the rounding of fused multiply-adds.
TEST(A3cSharedNetwork, LockFreeStepsInOneThreadAreTheLockedSteps) {
  for (const Kind kind : {Kind::kRmsProp, Kind::kAdam}) {
    SharedNetwork locked(kSize, At(kind, 1e-2)), free(kSize, At(kind, 1e-2, true));
    ASSERT_TRUE(free.lock_free());
    locked.Set(Ramp(kSize, 0.01f));
    free.Set(Ramp(kSize, 0.01f));
    Vector a = Vector::Zero(kSize), b = Vector::Zero(kSize);
    std::vector<Vector> scratch;
    for (int step = 0; step < 5; ++step) {
      const Vector grads = Ramp(kSize, 0.1f * static_cast<float>(step + 1));
      locked.StepAndCopyTo(grads, &a, &scratch, step % 3);
      free.StepAndCopyTo(grads, &b, &scratch, (step + 1) % 3);
    }
    EXPECT_LE((a - b).cwiseAbs().maxCoeff(), 1e-6f) << ToString(kind);
    Vector copied = Vector::Zero(kSize);
    free.CopyTo(&copied, 1);
    EXPECT_EQ(copied, b);
  }
}

TEST(A3cSharedNetwork, TwoThreadsSteppingAtOnceLoseNoUpdate) {
  // With one constant gradient every order of the steps gives the same result, so two threads'
  // 200 steps each must equal 400 steps in one thread (a lost or torn update would not).
  for (const Kind kind : {Kind::kRmsProp, Kind::kAdam}) {
    SharedNetwork shared(kSize, At(kind, 1e-3));
    const Vector grads = Ramp(kSize, 0.05f);
    SharedNetwork alone(kSize, At(kind, 1e-3));
    Vector expected = Vector::Zero(kSize);
    std::vector<Vector> scratch;
    for (int i = 0; i < 400; ++i) alone.StepAndCopyTo(grads, &expected, &scratch);
    std::vector<std::thread> threads;
    for (int t = 0; t < 2; ++t) {
      threads.emplace_back([&, t] {
        Vector local = Vector::Zero(kSize);
        std::vector<Vector> mine;
        for (int i = 0; i < 200; ++i) {
          shared.StepAndCopyTo(grads, &local, &mine, shared.FirstStripe(t, 2));
        }
      });
    }
    for (auto& t : threads) t.join();
    Vector result = Vector::Zero(kSize);
    shared.CopyTo(&result);
    EXPECT_EQ(result, expected) << ToString(kind);
  }
}

// Hogwild may lose an element's update to the other thread's, by design; what it must not do is
// tear a float or leave the range that 200 to 400 steps reach. Under ThreadSanitizer this is the
// test that the relaxed atomics leave no data race.
TEST(A3cSharedNetwork, TwoLockFreeThreadsSteppingAtOnceStayWithinTheirStepsBounds) {
  const SharedOptimizerOptions o = At(Kind::kRmsProp, 1e-3, true);
  SharedNetwork shared(kSize, o);
  const Vector grads = Ramp(kSize, 0.05f);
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
  // Each RMSProp step moves an element by lr g / sqrt(g^2 (1 - alpha^k) + eps): at most
  // lr / sqrt(1 - alpha) a step in magnitude, and always against the gradient.
  for (long i = 0; i < kSize; ++i) {
    ASSERT_TRUE(std::isfinite(result[i])) << i;
    if (grads[i] == 0) {
      EXPECT_EQ(result[i], 0.0f) << i;
    } else {
      EXPECT_LT(result[i] * grads[i], 0.0f) << i;
      EXPECT_LE(std::abs(result[i]), 400 * 1e-3 / std::sqrt(1 - 0.99) + 1e-3) << i;
    }
  }
}

TEST(A3cSharedNetwork, WorkersStartAtStripesSpreadEvenly) {
  const SharedNetwork shared(6 * SharedNetwork::kStripe, At(Kind::kRmsProp, 1e-3));
  EXPECT_EQ(shared.FirstStripe(0, 2), 0);
  EXPECT_EQ(shared.FirstStripe(1, 2), 3);
  EXPECT_EQ(shared.FirstStripe(2, 3), 4);
  EXPECT_EQ(shared.FirstStripe(0, 1), 0);
}

TEST(A3cSharedNetwork, RefusesInvalidOptimiserSettingsNamingTheField) {
  SharedOptimizerOptions o = At(Kind::kRmsProp, 1e-3);
  o.rmsprop_decay = 1.0;
  EXPECT_NE(o.Validate().find("rmsprop_decay"), std::string::npos);
  EXPECT_THROW(SharedNetwork(10, o), std::invalid_argument);
  o = At(Kind::kRmsProp, 1e-3);
  o.rmsprop_epsilon = 0.0;
  EXPECT_NE(o.Validate().find("rmsprop_epsilon"), std::string::npos);
  EXPECT_THROW(SharedNetwork(10, At(Kind::kAdam, 0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace planbench::learners
