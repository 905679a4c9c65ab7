#include "learners/nn/optimizer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "learners/nn/loss.h"
#include "learners/nn/mlp.h"

namespace planbench::learners::nn {
namespace {

using VectorD = VectorT<double>;
using MatrixD = MatrixT<double>;

TEST(Adam, FirstStepMovesEveryParameterByTheLearningRate) {
  // With the bias corrections, m_hat = g and v_hat = g^2 at t = 1: the step is lr sign(g).
  OptimizerOptions o;
  o.learning_rate = 0.01;
  Adam<double> adam(3, o);
  VectorD p = VectorD::Zero(3), g(3);
  g << 5.0, -0.001, 100.0;
  adam.Step(p, g);
  EXPECT_NEAR(p[0], -0.01, 1e-9);
  EXPECT_NEAR(p[1], 0.01, 1e-6);
  EXPECT_NEAR(p[2], -0.01, 1e-9);
  EXPECT_EQ(adam.steps(), 1);
}

// Minimises f(p) = 1/2 sum_i c_i (p_i - t_i)^2, an ill-conditioned bowl, from the gradient.
template <class Opt>
double MinimiseBowl(Opt& opt, int steps) {
  VectorD p = VectorD::Zero(2), c(2), t(2);
  c << 1.0, 20.0;
  t << 1.0, -2.0;
  for (int k = 0; k < steps; ++k) {
    const VectorD g = c.cwiseProduct(p - t);
    opt.Step(p, g);
    opt.ReportLoss(0.5 * c.dot((p - t).cwiseAbs2()));
  }
  return (p - t).norm();
}

TEST(Adam, MinimisesAnIllConditionedBowl) {
  OptimizerOptions o;
  o.learning_rate = 0.05;
  Adam<double> adam(2, o);
  EXPECT_LT(MinimiseBowl(adam, 2000), 1e-3);
}

TEST(SgdMomentum, MinimisesAnIllConditionedBowl) {
  OptimizerOptions o;
  o.kind = OptimizerOptions::Kind::kSgd;
  o.learning_rate = 0.02;
  o.momentum = 0.9;
  SgdMomentum<double> sgd(2, o);
  EXPECT_LT(MinimiseBowl(sgd, 1000), 1e-6);
}

TEST(SgdMomentum, OneStepIsMinusLrTimesTheGradientThenMomentumCarries) {
  OptimizerOptions o;
  o.kind = OptimizerOptions::Kind::kSgd;
  o.learning_rate = 0.1;
  o.momentum = 0.5;
  SgdMomentum<double> sgd(1, o);
  VectorD p = VectorD::Zero(1), g = VectorD::Ones(1);
  sgd.Step(p, g);
  EXPECT_DOUBLE_EQ(p[0], -0.1);
  sgd.Step(p, g);  // v = 0.5 (-0.1) - 0.1 = -0.15
  EXPECT_DOUBLE_EQ(p[0], -0.25);
}

TEST(SgdMomentum, TraingdxRuleRaisesTheRateOnImprovementAndCutsItOnAJump) {
  OptimizerOptions o;
  o.kind = OptimizerOptions::Kind::kSgd;
  o.learning_rate = 1.0;
  o.adaptive_lr = true;
  SgdMomentum<double> sgd(1, o);
  sgd.ReportLoss(1.0);
  EXPECT_DOUBLE_EQ(sgd.learning_rate(), 1.0);
  sgd.ReportLoss(0.5);
  EXPECT_DOUBLE_EQ(sgd.learning_rate(), 1.05);
  sgd.ReportLoss(0.51);  // within 4%: unchanged
  EXPECT_DOUBLE_EQ(sgd.learning_rate(), 1.05);
  sgd.ReportLoss(1.0);
  EXPECT_DOUBLE_EQ(sgd.learning_rate(), 1.05 * 0.7);
}

TEST(ClipGradientNorm, ScalesOnlyAboveTheLimit) {
  VectorD g(2);
  g << 3.0, 4.0;
  EXPECT_DOUBLE_EQ(ClipGradientNorm(g, 10.0), 5.0);
  EXPECT_DOUBLE_EQ(g[0], 3.0);
  EXPECT_DOUBLE_EQ(ClipGradientNorm(g, 1.0), 5.0);
  EXPECT_NEAR(g.norm(), 1.0, 1e-15);
}

// The paper's BPNN: a tanh network trained by backpropagation with MSE reaches the goal 1e-4 on
// a smooth function of two inputs (full batch; Adam and traingdx-style SGD).
double FitSurface(const OptimizerOptions& o, int epochs) {
  std::mt19937_64 rng(1);
  Mlp<double> net({2, {16, 16}, 1});
  net.Initialize(rng);
  const int n = 64;
  MatrixD x(2, n), y(1, n);
  for (int i = 0; i < n; ++i) {
    x(0, i) = -1.0 + 2.0 * (i % 8) / 7.0;
    x(1, i) = -1.0 + 2.0 * (i / 8) / 7.0;
    y(0, i) = 0.5 * std::sin(2.0 * x(0, i)) * std::cos(x(1, i));
  }
  auto opt = MakeOptimizer<double>(net.parameters().size(), o);
  const Loss mse({LossOptions::Kind::kMse, 1.0});
  double loss = 0.0;
  MatrixD grad;
  for (int e = 0; e < epochs; ++e) {
    loss = mse.Mean<double>(net.Forward(x), y, &grad);
    net.Backward(grad);
    opt->Step(net.parameters(), net.gradients());
    opt->ReportLoss(loss);
  }
  return 2.0 * loss;  // the mean of e^2, MATLAB's mse
}

TEST(MlpTraining, AdamFitsASmoothSurfaceToThePapersGoal) {
  OptimizerOptions o;
  o.learning_rate = 0.01;
  EXPECT_LT(FitSurface(o, 2000), 1e-4);
}

TEST(MlpTraining, MomentumWithAdaptiveRateFitsIt) {
  OptimizerOptions o;
  o.kind = OptimizerOptions::Kind::kSgd;
  o.learning_rate = 0.05;
  o.momentum = 0.9;
  o.adaptive_lr = true;
  EXPECT_LT(FitSurface(o, 3000), 1e-4);
}

TEST(OptimizerOptions, BadSettingsAreNamed) {
  OptimizerOptions o;
  o.learning_rate = 0;
  EXPECT_NE(o.Validate().find("learning_rate"), std::string::npos);
  o = {};
  o.momentum = 1.0;
  EXPECT_NE(o.Validate().find("momentum"), std::string::npos);
}

}  // namespace
}  // namespace planbench::learners::nn
