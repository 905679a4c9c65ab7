#pragma once
/// A small fully connected network on Eigen, the paper's "BPNN" (Yu, Su & Liao 2020, Sec. 2.2):
/// dense layers, tanh hidden units, a linear output, trained by backpropagation (Rumelhart,
/// Hinton & Williams 1986) written out by hand. Small on purpose: the Q-networks of the lattice
/// learners have a few thousand weights, so the cost is in the per-call overhead, not in FLOPs.

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

namespace planbench::learners::nn {

template <typename Scalar>
using MatrixT = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
template <typename Scalar>
using VectorT = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

/// Layer sizes: inputs, hidden layers (tanh), outputs (linear).
struct MlpShape {
  int inputs = 1;
  std::vector<int> hidden;
  int outputs = 1;
  /// Number of weights and biases.
  long num_parameters() const;
  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
  /// "inputs-hidden-...-outputs", e.g. "19-64-64-4".
  std::string ToString() const;
};

/// Parses "64,64" (or "64x64", "" for no hidden layer) into layer widths; false on bad text.
bool ParseLayers(const std::string& text, std::vector<int>* layers);

/// A multilayer perceptron y = W_L tanh(... tanh(W_1 x + b_1) ...) + b_L. Samples are columns.
///
/// All weights and biases live in one contiguous vector (layer by layer: W column-major, then
/// b) and the gradients in another of the same layout, so an optimiser step, a target-network
/// copy or a Polyak average is one vector operation, and the gradient check can perturb any
/// parameter by index. Forward() keeps the activations that Backward() needs; Predict() uses
/// its own scratch, so it can run between a Forward and its Backward (Double DQN does).
template <typename Scalar>
class Mlp {
 public:
  using Matrix = MatrixT<Scalar>;
  using Vector = VectorT<Scalar>;

  /// Zero parameters; call Initialize. Throws std::invalid_argument on an invalid shape.
  explicit Mlp(MlpShape shape);

  /// Glorot-uniform weights, U(-a, a) with a = sqrt(6 / (fan_in + fan_out)) (Glorot & Bengio
  /// 2010: the scale that keeps tanh units out of saturation), zero biases.
  void Initialize(std::mt19937_64& rng);
  /// Zeroes the output layer's weights and bias, so that the network starts at y = 0 for every
  /// input (a Q-network then starts as q-learning's zero table; the hidden layers' gradients
  /// become non-zero from the second step on).
  void ZeroOutputLayer();

  /// Forward pass of a batch x (inputs x batch), keeping the activations for Backward.
  const Matrix& Forward(const Eigen::Ref<const Matrix>& x);
  /// Backpropagates dL/dy (outputs x batch, y the last Forward's output): writes dL/dtheta into
  /// gradients() (overwriting it) and, when d_input is given, dL/dx.
  void Backward(const Eigen::Ref<const Matrix>& d_output, Matrix* d_input = nullptr);
  /// The output for a batch, without touching Forward's activations.
  const Matrix& Predict(const Eigen::Ref<const Matrix>& x);
  /// The output for a batch with scratch of its own: const, so several threads may evaluate
  /// one network at once (a controller shared by parallel callers).
  Matrix Evaluate(const Eigen::Ref<const Matrix>& x) const;

  /// The parameters, in the layout described above.
  Vector& parameters() { return params_; }
  const Vector& parameters() const { return params_; }
  /// dL/dtheta of the last Backward, same layout.
  Vector& gradients() { return grads_; }
  const Vector& gradients() const { return grads_; }

  /// Hard target update: theta <- other's theta (same shape).
  void CopyParametersFrom(const Mlp& other);
  /// Polyak (soft) target update: theta <- tau other + (1 - tau) theta (Lillicrap et al. 2016).
  void PolyakUpdate(const Mlp& other, Scalar tau);

  const MlpShape& shape() const { return shape_; }
  int num_layers() const { return static_cast<int>(sizes_.size()) - 1; }
  /// Layer l's weight matrix (outputs x inputs) and bias, views into parameters().
  Eigen::Map<const Matrix> weights(int l) const;
  Eigen::Map<const Vector> bias(int l) const;

 private:
  void Run(const Eigen::Ref<const Matrix>& x, std::vector<Matrix>* acts) const;

  MlpShape shape_;
  std::vector<int> sizes_;  ///< inputs, hidden..., outputs
  std::vector<long> w_offset_, b_offset_;
  Vector params_, grads_;
  std::vector<Matrix> acts_;          ///< Forward: input, then each layer's output
  std::vector<Matrix> predict_acts_;  ///< Predict's scratch
  Matrix delta_, delta_prev_;
};

extern template class Mlp<float>;
extern template class Mlp<double>;

}  // namespace planbench::learners::nn
