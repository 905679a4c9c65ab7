#pragma once
/// First-order optimisers over a network's flat parameter vector: Adam (Kingma & Ba 2015), the
/// DQN default, and gradient descent with momentum and an adaptive learning rate, the paper's
/// BPNN training (MATLAB's traingdx: Vogl et al. 1988's rule on top of classical momentum).

#include <memory>
#include <string>

#include "learners/nn/mlp.h"

namespace planbench::learners::nn {

/// Settings of every optimiser (each reads the fields it needs).
struct OptimizerOptions {
  enum class Kind { kAdam, kSgd };
  Kind kind = Kind::kAdam;
  double learning_rate = 1e-3;
  /// Adam's moment decays and its denominator's epsilon.
  double beta1 = 0.9, beta2 = 0.999, epsilon = 1e-8;
  /// SGD: classical momentum, v <- momentum v - lr g, theta <- theta + v.
  double momentum = 0.9;
  /// SGD, traingdx's adaptive rate, applied by ReportLoss: when a loss exceeds the previous one
  /// by more than max_loss_increase (a ratio) the rate is multiplied by lr_decrease, when it is
  /// lower by lr_increase. traingdx also discards the step that made the loss worse; on
  /// mini-batches, whose losses differ by the batch, we only adapt the rate. Off when
  /// adaptive_lr is false.
  bool adaptive_lr = false;
  double lr_increase = 1.05, lr_decrease = 0.7, max_loss_increase = 1.04;
  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
};

/// "adam" or "sgd".
const char* ToString(OptimizerOptions::Kind kind);

/// An optimiser bound to one parameter vector's size.
template <typename Scalar>
class Optimizer {
 public:
  using Vector = VectorT<Scalar>;
  virtual ~Optimizer() = default;
  /// One update of `params` from `grads` (dL/dtheta).
  virtual void Step(Vector& params, const Vector& grads) = 0;
  /// Tells the optimiser the loss of the batch just stepped on (adaptive rates use it).
  virtual void ReportLoss(double loss) { (void)loss; }
  virtual double learning_rate() const = 0;
  virtual void set_learning_rate(double lr) = 0;
  /// Clears the moment estimates, e.g. between pre-training and training.
  virtual void Reset() = 0;
};

/// Adam: m <- b1 m + (1 - b1) g, v <- b2 v + (1 - b2) g^2, theta -= lr m_hat / (sqrt(v_hat) + eps)
/// with the bias corrections m_hat = m / (1 - b1^t), v_hat = v / (1 - b2^t).
template <typename Scalar>
class Adam : public Optimizer<Scalar> {
 public:
  using Vector = VectorT<Scalar>;
  Adam(long size, const OptimizerOptions& options);
  void Step(Vector& params, const Vector& grads) override;
  double learning_rate() const override { return lr_; }
  void set_learning_rate(double lr) override { lr_ = lr; }
  void Reset() override;
  long steps() const { return t_; }

 private:
  double lr_, beta1_, beta2_, epsilon_;
  Vector m_, v_;
  long t_ = 0;
  double beta1_t_ = 1.0, beta2_t_ = 1.0;
};

/// Gradient descent with classical momentum and, optionally, traingdx's adaptive rate.
template <typename Scalar>
class SgdMomentum : public Optimizer<Scalar> {
 public:
  using Vector = VectorT<Scalar>;
  SgdMomentum(long size, const OptimizerOptions& options);
  void Step(Vector& params, const Vector& grads) override;
  void ReportLoss(double loss) override;
  double learning_rate() const override { return lr_; }
  void set_learning_rate(double lr) override { lr_ = lr; }
  void Reset() override;

 private:
  OptimizerOptions options_;
  double lr_;
  Vector velocity_;
  double last_loss_ = -1.0;
};

/// The optimiser `options` names, for a parameter vector of `size`.
template <typename Scalar>
std::unique_ptr<Optimizer<Scalar>> MakeOptimizer(long size, const OptimizerOptions& options);

/// Scales `grads` so that its Euclidean norm is at most max_norm (no-op when max_norm <= 0);
/// returns the norm before scaling (Pascanu et al. 2013).
template <typename Scalar>
double ClipGradientNorm(VectorT<Scalar>& grads, double max_norm);

}  // namespace planbench::learners::nn
