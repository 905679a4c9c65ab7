#include "learners/nn/mlp.h"

#include <gtest/gtest.h>

#include <cmath>

#include "learners/nn/loss.h"

namespace planbench::learners::nn {
namespace {

using MatrixD = MatrixT<double>;

double RelativeError(double a, double b) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-8});
}

// The loss of network `net` on (x, target), for the finite differences.
double LossOf(Mlp<double>& net, const Loss& loss, const MatrixD& x, const MatrixD& target) {
  return loss.Mean<double>(net.Forward(x), target);
}

// Every analytic dL/dtheta and dL/dx against central differences (h = 1e-5: the truncation
// error h^2 |f'''| and the rounding error eps |f| / h are both ~1e-10, far below 1e-6).
void ExpectGradientsMatchFiniteDifferences(const MlpShape& shape, const LossOptions& loss_options,
                                           double target_scale) {
  std::mt19937_64 rng(7);
  Mlp<double> net(shape);
  net.Initialize(rng);
  // Non-zero biases, so that their gradients are tested away from a special point.
  for (Eigen::Index i = 0; i < net.parameters().size(); ++i) {
    net.parameters()[i] += 0.1 * std::sin(1.0 + i);
  }
  const int batch = 5;
  MatrixD x = MatrixD::Random(shape.inputs, batch);
  MatrixD target = target_scale * MatrixD::Random(shape.outputs, batch);
  const Loss loss(loss_options);

  MatrixD d_output, d_input;
  loss.Mean<double>(net.Forward(x), target, &d_output);
  net.Backward(d_output, &d_input);
  const VectorT<double> analytic = net.gradients();

  const double h = 1e-5;
  double worst = 0.0;
  for (Eigen::Index i = 0; i < net.parameters().size(); ++i) {
    const double saved = net.parameters()[i];
    net.parameters()[i] = saved + h;
    const double up = LossOf(net, loss, x, target);
    net.parameters()[i] = saved - h;
    const double down = LossOf(net, loss, x, target);
    net.parameters()[i] = saved;
    const double numeric = (up - down) / (2 * h);
    worst = std::max(worst, RelativeError(analytic[i], numeric));
    EXPECT_LT(RelativeError(analytic[i], numeric), 1e-6)
        << "parameter " << i << ": analytic " << analytic[i] << " numeric " << numeric;
  }
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    for (Eigen::Index i = 0; i < x.rows(); ++i) {
      MatrixD xp = x, xm = x;
      xp(i, j) += h;
      xm(i, j) -= h;
      const double numeric =
          (LossOf(net, loss, xp, target) - LossOf(net, loss, xm, target)) / (2 * h);
      EXPECT_LT(RelativeError(d_input(i, j), numeric), 1e-6) << "input " << i << "," << j;
    }
  }
  ::testing::Test::RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(MlpGradient, MseGradientsMatchCentralDifferences) {
  ExpectGradientsMatchFiniteDifferences({4, {7, 5}, 3}, {LossOptions::Kind::kMse, 1.0}, 1.0);
}

TEST(MlpGradient, HuberGradientsMatchCentralDifferencesInBothRegimes) {
  // Targets of scale 3 against outputs of scale ~1 put some errors beyond delta = 0.5 (the linear
  // part) and some inside it.
  const LossOptions huber{LossOptions::Kind::kHuber, 0.5};
  ExpectGradientsMatchFiniteDifferences({3, {6}, 4}, huber, 3.0);
}

TEST(MlpGradient, ThreeHiddenLayersAndNoHiddenLayerAlsoMatch) {
  ExpectGradientsMatchFiniteDifferences({5, {4, 6, 3}, 2}, {LossOptions::Kind::kMse, 1.0}, 1.0);
  ExpectGradientsMatchFiniteDifferences({5, {}, 2}, {LossOptions::Kind::kMse, 1.0}, 1.0);
}

TEST(Mlp, ForwardIsTanhHiddenAndLinearOutputByHand) {
  Mlp<double> net({2, {2}, 1});
  // W1 = [[1, 2], [3, 4]] (column-major 1, 3, 2, 4), b1 = [0.5, -0.5], W2 = [2, -1], b2 = 0.25.
  net.parameters() << 1, 3, 2, 4, 0.5, -0.5, 2, -1, 0.25;
  MatrixD x(2, 1);
  x << 0.1, -0.2;
  const double h1 = std::tanh(1 * 0.1 + 2 * -0.2 + 0.5), h2 = std::tanh(3 * 0.1 + 4 * -0.2 - 0.5);
  EXPECT_NEAR(net.Forward(x)(0, 0), 2 * h1 - h2 + 0.25, 1e-15);
  EXPECT_NEAR(net.Predict(x)(0, 0), 2 * h1 - h2 + 0.25, 1e-15);
  EXPECT_EQ(net.shape().num_parameters(), 9);
  EXPECT_EQ(net.shape().ToString(), "2-2-1");
}

TEST(Mlp, PredictLeavesForwardsActivationsForBackward) {
  std::mt19937_64 rng(3);
  Mlp<double> a({3, {5}, 2}), b({3, {5}, 2});
  a.Initialize(rng);
  b.CopyParametersFrom(a);
  const MatrixD x = MatrixD::Random(3, 4), other = MatrixD::Random(3, 4);
  const MatrixD d = MatrixD::Random(2, 4);
  a.Forward(x);
  a.Predict(other);  // between Forward and Backward, as Double DQN does
  a.Backward(d);
  b.Forward(x);
  b.Backward(d);
  EXPECT_EQ(a.gradients(), b.gradients());
}

TEST(Mlp, FloatAndDoubleNetworksAgree) {
  std::mt19937_64 rng(5);
  Mlp<double> d({4, {16, 16}, 3});
  d.Initialize(rng);
  Mlp<float> f({4, {16, 16}, 3});
  f.parameters() = d.parameters().cast<float>();
  const MatrixD x = MatrixD::Random(4, 8);
  const MatrixD yd = d.Forward(x);
  const MatrixT<float> yf = f.Forward(x.cast<float>());
  EXPECT_LT((yd - yf.cast<double>()).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(Mlp, GlorotInitialisationIsBoundedAndSeeded) {
  std::mt19937_64 r1(11), r2(11);
  Mlp<double> a({10, {30}, 4}), b({10, {30}, 4});
  a.Initialize(r1);
  b.Initialize(r2);
  EXPECT_EQ(a.parameters(), b.parameters());
  const double bound = std::sqrt(6.0 / 40.0);
  EXPECT_LE(a.weights(0).cwiseAbs().maxCoeff(), bound);
  EXPECT_GT(a.weights(0).cwiseAbs().maxCoeff(), 0.8 * bound);
  EXPECT_EQ(a.bias(0).cwiseAbs().maxCoeff(), 0.0);
}

TEST(Mlp, AZeroedOutputLayerOutputsZeroAndStillLearns) {
  std::mt19937_64 rng(2);
  Mlp<double> net({3, {4}, 2});
  net.Initialize(rng);
  net.ZeroOutputLayer();
  const MatrixD x = MatrixD::Random(3, 5);
  EXPECT_EQ(net.Forward(x).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(net.weights(0).cwiseAbs().maxCoeff(), 0.0);  // the hidden layer keeps Glorot's
  net.Backward(MatrixD::Ones(2, 5));
  EXPECT_GT(net.gradients().cwiseAbs().maxCoeff(), 0.0);  // the output layer's gradient
}

TEST(Mlp, PolyakUpdateAveragesAndCopyCopies) {
  Mlp<double> a({1, {}, 1}), b({1, {}, 1});
  a.parameters() << 1.0, 2.0;
  b.parameters() << 3.0, 6.0;
  a.PolyakUpdate(b, 0.25);
  EXPECT_DOUBLE_EQ(a.parameters()[0], 1.5);
  EXPECT_DOUBLE_EQ(a.parameters()[1], 3.0);
  a.CopyParametersFrom(b);
  EXPECT_EQ(a.parameters(), b.parameters());
  Mlp<double> c({2, {}, 1});
  EXPECT_THROW(c.CopyParametersFrom(a), std::invalid_argument);
}

TEST(Mlp, BadShapesAndInputsAreRefused) {
  EXPECT_THROW(Mlp<double>({0, {4}, 1}), std::invalid_argument);
  EXPECT_THROW(Mlp<double>({2, {0}, 1}), std::invalid_argument);
  Mlp<double> net({2, {3}, 1});
  EXPECT_THROW(net.Forward(MatrixD::Zero(3, 1)), std::invalid_argument);
}

TEST(Mlp, LayerListsParse) {
  std::vector<int> layers;
  EXPECT_TRUE(ParseLayers("64,64", &layers));
  EXPECT_EQ(layers, (std::vector<int>{64, 64}));
  EXPECT_TRUE(ParseLayers("32x16", &layers));
  EXPECT_EQ(layers, (std::vector<int>{32, 16}));
  EXPECT_TRUE(ParseLayers("", &layers));
  EXPECT_TRUE(layers.empty());
  EXPECT_FALSE(ParseLayers("64,", &layers));
  EXPECT_FALSE(ParseLayers("a", &layers));
  EXPECT_FALSE(ParseLayers("0", &layers));
}

TEST(Loss, HuberIsQuadraticThenLinearAndMseIsHalfTheSquare) {
  const Loss mse({LossOptions::Kind::kMse, 1.0});
  const Loss huber({LossOptions::Kind::kHuber, 2.0});
  EXPECT_DOUBLE_EQ(mse.Value(3.0), 4.5);
  EXPECT_DOUBLE_EQ(mse.Derivative(-3.0), -3.0);
  EXPECT_DOUBLE_EQ(huber.Value(1.0), 0.5);
  EXPECT_DOUBLE_EQ(huber.Value(-5.0), 2.0 * (5.0 - 1.0));
  EXPECT_DOUBLE_EQ(huber.Derivative(5.0), 2.0);
  EXPECT_DOUBLE_EQ(huber.Derivative(-1.5), -1.5);
  MatrixD p(1, 2), t(1, 2), g;
  p << 1.0, 4.0;
  t << 0.0, 0.0;
  EXPECT_DOUBLE_EQ(huber.Mean<double>(p, t, &g), (0.5 + 2.0 * 3.0) / 2);
  EXPECT_DOUBLE_EQ(g(0, 1), 1.0);  // 2 (clipped) / 2 elements
  EXPECT_NE(LossOptions({LossOptions::Kind::kHuber, 0.0}).Validate(), "");
}

}  // namespace
}  // namespace planbench::learners::nn
