#include "learners/nn/optimizer.h"

#include <cmath>

namespace planbench::learners::nn {

std::string OptimizerOptions::Validate() const {
  if (!(learning_rate > 0 && std::isfinite(learning_rate))) return "learning_rate must be > 0";
  if (!(beta1 >= 0 && beta1 < 1)) return "beta1 must be in [0, 1)";
  if (!(beta2 >= 0 && beta2 < 1)) return "beta2 must be in [0, 1)";
  if (!(epsilon > 0)) return "epsilon must be > 0";
  if (!(momentum >= 0 && momentum < 1)) return "momentum must be in [0, 1)";
  if (!(lr_increase >= 1)) return "lr_increase must be >= 1";
  if (!(lr_decrease > 0 && lr_decrease <= 1)) return "lr_decrease must be in (0, 1]";
  if (!(max_loss_increase >= 1)) return "max_loss_increase must be >= 1";
  return "";
}

const char* ToString(OptimizerOptions::Kind kind) {
  return kind == OptimizerOptions::Kind::kAdam ? "adam" : "sgd";
}

template <typename Scalar>
Adam<Scalar>::Adam(long size, const OptimizerOptions& options)
    : lr_(options.learning_rate),
      beta1_(options.beta1),
      beta2_(options.beta2),
      epsilon_(options.epsilon),
      m_(Vector::Zero(size)),
      v_(Vector::Zero(size)) {}

template <typename Scalar>
void Adam<Scalar>::Step(Vector& params, const Vector& grads) {
  ++t_;
  beta1_t_ *= beta1_;
  beta2_t_ *= beta2_;
  const Scalar b1 = static_cast<Scalar>(beta1_), b2 = static_cast<Scalar>(beta2_);
  m_ = b1 * m_ + (Scalar(1) - b1) * grads;
  v_ = b2 * v_ + (Scalar(1) - b2) * grads.cwiseProduct(grads);
  // The bias corrections folded into the step size and epsilon (Kingma & Ba, Sec. 2).
  const Scalar step = static_cast<Scalar>(lr_ * std::sqrt(1.0 - beta2_t_) / (1.0 - beta1_t_));
  const Scalar eps = static_cast<Scalar>(epsilon_ * std::sqrt(1.0 - beta2_t_));
  params.array() -= step * m_.array() / (v_.array().sqrt() + eps);
}

template <typename Scalar>
void Adam<Scalar>::Reset() {
  m_.setZero();
  v_.setZero();
  t_ = 0;
  beta1_t_ = beta2_t_ = 1.0;
}

template <typename Scalar>
SgdMomentum<Scalar>::SgdMomentum(long size, const OptimizerOptions& options)
    : options_(options), lr_(options.learning_rate), velocity_(Vector::Zero(size)) {}

template <typename Scalar>
void SgdMomentum<Scalar>::Step(Vector& params, const Vector& grads) {
  velocity_ = static_cast<Scalar>(options_.momentum) * velocity_ - static_cast<Scalar>(lr_) * grads;
  params += velocity_;
}

template <typename Scalar>
void SgdMomentum<Scalar>::ReportLoss(double loss) {
  if (!options_.adaptive_lr) return;
  if (last_loss_ >= 0) {
    if (loss > last_loss_ * options_.max_loss_increase) {
      lr_ *= options_.lr_decrease;
    } else if (loss < last_loss_) {
      lr_ *= options_.lr_increase;
    }
  }
  last_loss_ = loss;
}

template <typename Scalar>
void SgdMomentum<Scalar>::Reset() {
  velocity_.setZero();
  last_loss_ = -1.0;
}

template <typename Scalar>
std::unique_ptr<Optimizer<Scalar>> MakeOptimizer(long size, const OptimizerOptions& options) {
  if (options.kind == OptimizerOptions::Kind::kAdam) {
    return std::make_unique<Adam<Scalar>>(size, options);
  }
  return std::make_unique<SgdMomentum<Scalar>>(size, options);
}

template <typename Scalar>
double ClipGradientNorm(VectorT<Scalar>& grads, double max_norm) {
  const double norm = static_cast<double>(grads.norm());
  if (max_norm > 0 && norm > max_norm) grads *= static_cast<Scalar>(max_norm / norm);
  return norm;
}

template class Adam<float>;
template class Adam<double>;
template class SgdMomentum<float>;
template class SgdMomentum<double>;
template std::unique_ptr<Optimizer<float>> MakeOptimizer<float>(long, const OptimizerOptions&);
template std::unique_ptr<Optimizer<double>> MakeOptimizer<double>(long, const OptimizerOptions&);
template double ClipGradientNorm<float>(VectorT<float>&, double);
template double ClipGradientNorm<double>(VectorT<double>&, double);

}  // namespace planbench::learners::nn
