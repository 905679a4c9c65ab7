#pragma once
/// Regression losses of the Q-networks, per element e = prediction - target: the paper's mean
/// squared error and the Huber loss (Huber 1964) that DQN uses to bound the gradient of large
/// TD errors (Mnih et al. 2015 clip the error term to [-1, 1], which is the Huber gradient).

#include <Eigen/Core>
#include <string>

#include "learners/nn/mlp.h"

namespace planbench::learners::nn {

/// Which loss, and the Huber threshold.
struct LossOptions {
  enum class Kind { kMse, kHuber };
  Kind kind = Kind::kHuber;
  double delta = 1.0;  ///< Huber: quadratic for |e| <= delta, linear beyond
  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
};

/// "mse" or "huber".
const char* ToString(LossOptions::Kind kind);

/// The per-element loss. MSE is written e^2 / 2 so that it is the Huber loss with delta -> inf
/// (one learning rate means the same for both); its gradient is e.
class Loss {
 public:
  explicit Loss(LossOptions options = {}) : options_(options) {}
  /// l(e): e^2 / 2 (MSE); e^2 / 2 for |e| <= delta, else delta (|e| - delta / 2) (Huber).
  double Value(double e) const {
    if (options_.kind == LossOptions::Kind::kMse) return 0.5 * e * e;
    const double a = e < 0 ? -e : e;
    return a <= options_.delta ? 0.5 * e * e : options_.delta * (a - 0.5 * options_.delta);
  }
  /// l'(e): e (MSE); e clipped to [-delta, delta] (Huber).
  double Derivative(double e) const {
    if (options_.kind == LossOptions::Kind::kMse) return e;
    return e > options_.delta ? options_.delta : e < -options_.delta ? -options_.delta : e;
  }
  /// Mean of l over every element of prediction - target; writes d(mean)/d(prediction) into
  /// `gradient` when given.
  template <typename Scalar>
  double Mean(const Eigen::Ref<const MatrixT<Scalar>>& prediction,
              const Eigen::Ref<const MatrixT<Scalar>>& target,
              MatrixT<Scalar>* gradient = nullptr) const {
    const double n = static_cast<double>(prediction.size());
    if (gradient != nullptr) gradient->resize(prediction.rows(), prediction.cols());
    double sum = 0.0;
    for (Eigen::Index j = 0; j < prediction.cols(); ++j) {
      for (Eigen::Index i = 0; i < prediction.rows(); ++i) {
        const double e = static_cast<double>(prediction(i, j)) - static_cast<double>(target(i, j));
        sum += Value(e);
        if (gradient != nullptr) (*gradient)(i, j) = static_cast<Scalar>(Derivative(e) / n);
      }
    }
    return sum / n;
  }
  const LossOptions& options() const { return options_; }

 private:
  LossOptions options_;
};

}  // namespace planbench::learners::nn
