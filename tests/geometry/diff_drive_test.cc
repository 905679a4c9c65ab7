#include "geometry/diff_drive.h"

#include <gtest/gtest.h>

#include <cmath>

namespace planbench::geometry {
namespace {

// Reference: RK4 on x' = v cos(theta), y' = v sin(theta), theta' = omega with 10,000 sub-steps.
Pose2 Rk4(const Pose2& s, double v, double w, double dt) {
  const int n = 10000;
  const double h = dt / n;
  double x = s.x, y = s.y, t = s.theta;
  for (int i = 0; i < n; ++i) {
    const double k1x = v * std::cos(t), k1y = v * std::sin(t);
    const double t2 = t + 0.5 * h * w;
    const double k2x = v * std::cos(t2), k2y = v * std::sin(t2);
    const double k3x = k2x, k3y = k2y;
    const double t4 = t + h * w;
    const double k4x = v * std::cos(t4), k4y = v * std::sin(t4);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    y += h / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
    t += h * w;
  }
  return {x, y, t};
}

void ExpectNear(const Pose2& a, const Pose2& b, double scale) {
  const double tol = 1e-9 * std::max(1.0, scale);
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.theta, b.theta, tol);
}

TEST(DiffDrive, ArcMatchesFineNumericalIntegration) {
  const DiffDriveModel model(8.0);
  const Pose2 start{10.0, -3.0, 0.7};
  for (const auto& u : {WheelSpeeds{3.0, 7.0}, WheelSpeeds{10.0, -2.0}, WheelSpeeds{-4.0, -9.0},
                        WheelSpeeds{5.0, 5.000001}, WheelSpeeds{0.1, 10.0}}) {
    for (double dt : {0.01, 0.5, 2.0, 7.0}) {
      const Pose2 exact = model.Propagate(start, u, dt);
      const Pose2 ref = Rk4(start, DiffDriveModel::LinearSpeed(u), model.AngularSpeed(u), dt);
      ExpectNear(exact, ref, std::abs(DiffDriveModel::LinearSpeed(u)) * dt);
    }
  }
}

TEST(DiffDrive, EqualWheelSpeedsMoveStraight) {
  const DiffDriveModel model(8.0);
  const Pose2 p = model.Propagate({1.0, 2.0, 0.5}, {4.0, 4.0}, 2.5);
  EXPECT_DOUBLE_EQ(p.theta, 0.5);
  EXPECT_NEAR(p.x, 1.0 + 10.0 * std::cos(0.5), 1e-12);
  EXPECT_NEAR(p.y, 2.0 + 10.0 * std::sin(0.5), 1e-12);
}

TEST(DiffDrive, OppositeWheelSpeedsRotateInPlace) {
  const DiffDriveModel model(8.0);
  const Pose2 p = model.Propagate({3.0, 4.0, 0.0}, {-2.0, 2.0}, 1.0);
  EXPECT_DOUBLE_EQ(p.x, 3.0);
  EXPECT_DOUBLE_EQ(p.y, 4.0);
  EXPECT_NEAR(p.theta, 0.5, 1e-15);  // omega = (v_r - v_l) / L = 4 / 8
}

TEST(DiffDrive, RightWheelFasterTurnsCounterClockwise) {
  const DiffDriveModel model(8.0);
  const Pose2 p = model.Propagate({0.0, 0.0, 0.0}, {4.0, 6.0}, 1.0);
  EXPECT_GT(p.theta, 0.0);
  EXPECT_GT(p.y, 0.0);  // the paper's printed "+" for y would send it the wrong way
}

TEST(DiffDrive, QuarterCircleEndsWhereGeometrySays) {
  const DiffDriveModel model(2.0);
  // v = 1, omega = 1: radius 1, after pi/2 s from the origin facing +x the robot is at (1, 1).
  const Pose2 p = model.Propagate({0.0, 0.0, 0.0}, {0.0, 2.0}, kPi / 2);
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 1.0, 1e-12);
  EXPECT_NEAR(p.theta, kPi / 2, 1e-12);
}

TEST(DiffDrive, TwistRoundTrips) {
  const DiffDriveModel model(8.0);
  const WheelSpeeds u = model.FromTwist(3.0, 0.25);
  EXPECT_DOUBLE_EQ(DiffDriveModel::LinearSpeed(u), 3.0);
  EXPECT_DOUBLE_EQ(model.AngularSpeed(u), 0.25);
}

}  // namespace
}  // namespace planbench::geometry
