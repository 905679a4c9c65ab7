#include "learners/nn/mlp.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace planbench::learners::nn {

long MlpShape::num_parameters() const {
  long n = 0;
  int in = inputs;
  for (int h : hidden) {
    n += static_cast<long>(h) * in + h;
    in = h;
  }
  return n + static_cast<long>(outputs) * in + outputs;
}

std::string MlpShape::Validate() const {
  if (inputs < 1) return "inputs must be >= 1";
  if (outputs < 1) return "outputs must be >= 1";
  for (int h : hidden) {
    if (h < 1 || h > 4096) return "hidden layer widths must be in [1, 4096]";
  }
  if (hidden.size() > 8) return "at most 8 hidden layers";
  return "";
}

std::string MlpShape::ToString() const {
  std::ostringstream ss;
  ss << inputs;
  for (int h : hidden) ss << "-" << h;
  ss << "-" << outputs;
  return ss.str();
}

bool ParseLayers(const std::string& text, std::vector<int>* layers) {
  layers->clear();
  std::string token;
  for (size_t i = 0; i <= text.size(); ++i) {
    const char c = i < text.size() ? text[i] : ',';
    if (c == ',' || c == 'x') {
      if (token.empty()) {
        if (i == text.size() && layers->empty()) return true;  // "" = no hidden layer
        return false;
      }
      size_t used = 0;
      int v = 0;
      try {
        v = std::stoi(token, &used);
      } catch (...) {
        return false;
      }
      if (used != token.size() || v < 1) return false;
      layers->push_back(v);
      token.clear();
    } else if (c != ' ') {
      token += c;
    }
  }
  return true;
}

template <typename Scalar>
Mlp<Scalar>::Mlp(MlpShape shape) : shape_(std::move(shape)) {
  const std::string bad = shape_.Validate();
  if (!bad.empty()) throw std::invalid_argument("network shape: " + bad);
  sizes_.push_back(shape_.inputs);
  for (int h : shape_.hidden) sizes_.push_back(h);
  sizes_.push_back(shape_.outputs);
  long offset = 0;
  for (int l = 0; l < num_layers(); ++l) {
    w_offset_.push_back(offset);
    offset += static_cast<long>(sizes_[l + 1]) * sizes_[l];
    b_offset_.push_back(offset);
    offset += sizes_[l + 1];
  }
  params_ = Vector::Zero(offset);
  grads_ = Vector::Zero(offset);
  acts_.resize(sizes_.size());
  predict_acts_.resize(sizes_.size());
}

template <typename Scalar>
void Mlp<Scalar>::Initialize(std::mt19937_64& rng) {
  params_.setZero();
  for (int l = 0; l < num_layers(); ++l) {
    const double a = std::sqrt(6.0 / (sizes_[l] + sizes_[l + 1]));
    const long n = static_cast<long>(sizes_[l + 1]) * sizes_[l];
    for (long i = 0; i < n; ++i) {
      // 53 random bits -> [0, 1) -> [-a, a): portable across standard libraries.
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
      params_[w_offset_[l] + i] = static_cast<Scalar>((2.0 * u - 1.0) * a);
    }
  }
}

template <typename Scalar>
void Mlp<Scalar>::ZeroOutputLayer() {
  const int l = num_layers() - 1;
  params_.segment(w_offset_[l], params_.size() - w_offset_[l]).setZero();
}

template <typename Scalar>
Eigen::Map<const typename Mlp<Scalar>::Matrix> Mlp<Scalar>::weights(int l) const {
  return {params_.data() + w_offset_[l], sizes_[l + 1], sizes_[l]};
}

template <typename Scalar>
Eigen::Map<const typename Mlp<Scalar>::Vector> Mlp<Scalar>::bias(int l) const {
  return {params_.data() + b_offset_[l], sizes_[l + 1]};
}

template <typename Scalar>
void Mlp<Scalar>::Run(const Eigen::Ref<const Matrix>& x, std::vector<Matrix>* acts) const {
  if (x.rows() != shape_.inputs) throw std::invalid_argument("network input of the wrong size");
  std::vector<Matrix>& a = *acts;
  a[0] = x;
  const int layers = num_layers();
  for (int l = 0; l < layers; ++l) {
    Matrix& z = a[l + 1];
    z.noalias() = weights(l) * a[l];
    z.colwise() += bias(l);
    // Eigen vectorises tanh for float (a rational approximation accurate to float precision).
    if (l + 1 < layers) z = z.array().tanh().matrix();
  }
}

template <typename Scalar>
const typename Mlp<Scalar>::Matrix& Mlp<Scalar>::Forward(const Eigen::Ref<const Matrix>& x) {
  Run(x, &acts_);
  return acts_.back();
}

template <typename Scalar>
const typename Mlp<Scalar>::Matrix& Mlp<Scalar>::Predict(const Eigen::Ref<const Matrix>& x) {
  Run(x, &predict_acts_);
  return predict_acts_.back();
}

template <typename Scalar>
typename Mlp<Scalar>::Matrix Mlp<Scalar>::Evaluate(const Eigen::Ref<const Matrix>& x) const {
  std::vector<Matrix> acts(sizes_.size());
  Run(x, &acts);
  return std::move(acts.back());
}

template <typename Scalar>
void Mlp<Scalar>::Backward(const Eigen::Ref<const Matrix>& d_output, Matrix* d_input) {
  if (d_output.rows() != shape_.outputs || d_output.cols() != acts_.back().cols()) {
    throw std::invalid_argument("network output gradient of the wrong shape");
  }
  // delta = dL/dz of the current layer; the output layer is linear, so it starts as dL/dy.
  delta_ = d_output;
  for (int l = num_layers() - 1; l >= 0; --l) {
    Eigen::Map<Matrix> gw(grads_.data() + w_offset_[l], sizes_[l + 1], sizes_[l]);
    Eigen::Map<Vector> gb(grads_.data() + b_offset_[l], sizes_[l + 1]);
    gw.noalias() = delta_ * acts_[l].transpose();
    gb = delta_.rowwise().sum();
    if (l > 0) {
      // Through tanh: d tanh(z)/dz = 1 - tanh(z)^2, and acts_[l] holds tanh(z).
      delta_prev_.noalias() = weights(l).transpose() * delta_;
      delta_prev_.array() *= Scalar(1) - acts_[l].array().square();
      delta_.swap(delta_prev_);
    } else if (d_input != nullptr) {
      d_input->noalias() = weights(0).transpose() * delta_;
    }
  }
}

template <typename Scalar>
void Mlp<Scalar>::CopyParametersFrom(const Mlp& other) {
  if (other.params_.size() != params_.size()) throw std::invalid_argument("network shapes differ");
  params_ = other.params_;
}

template <typename Scalar>
void Mlp<Scalar>::PolyakUpdate(const Mlp& other, Scalar tau) {
  if (other.params_.size() != params_.size()) throw std::invalid_argument("network shapes differ");
  params_ = tau * other.params_ + (Scalar(1) - tau) * params_;
}

template class Mlp<float>;
template class Mlp<double>;

}  // namespace planbench::learners::nn
