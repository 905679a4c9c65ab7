#include "learners/a3c/shared_network.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace planbench::learners {

std::string SharedOptimizerOptions::Validate() const {
  if (!(learning_rate > 0 && std::isfinite(learning_rate))) return "learning_rate must be > 0";
  if (!(rmsprop_decay >= 0 && rmsprop_decay < 1)) return "rmsprop_decay must be in [0, 1)";
  if (!(rmsprop_epsilon > 0 && std::isfinite(rmsprop_epsilon))) {
    return "rmsprop_epsilon must be > 0";
  }
  if (!(adam_beta1 >= 0 && adam_beta1 < 1)) return "adam_beta1 must be in [0, 1)";
  if (!(adam_beta2 >= 0 && adam_beta2 < 1)) return "adam_beta2 must be in [0, 1)";
  if (!(adam_epsilon > 0)) return "adam_epsilon must be > 0";
  return "";
}

const char* ToString(SharedOptimizerOptions::Kind kind) {
  return kind == SharedOptimizerOptions::Kind::kAdam ? "adam" : "rmsprop";
}

SharedNetwork::SharedNetwork(long size, const SharedOptimizerOptions& options)
    : options_(options), size_(size) {
  const std::string bad = options.Validate();
  if (!bad.empty()) throw std::invalid_argument("SharedOptimizerOptions: " + bad);
  const bool adam = options.kind == SharedOptimizerOptions::Kind::kAdam;
  nn::OptimizerOptions adam_options;
  adam_options.learning_rate = options.learning_rate;
  adam_options.beta1 = options.adam_beta1;
  adam_options.beta2 = options.adam_beta2;
  adam_options.epsilon = options.adam_epsilon;
  for (long begin = 0; begin < size; begin += kStripe) {
    auto s = std::make_unique<Stripe>();
    const long n = s->n = std::min(kStripe, size - begin);
    s->begin = begin;
    if (options.lock_free) {
      s->a_params.reset(new std::atomic<Real>[n]);
      s->a_m.reset(new std::atomic<Real>[n]);
      if (adam) s->a_v.reset(new std::atomic<Real>[n]);
      for (long i = 0; i < n; ++i) {
        s->a_params[i].store(0, std::memory_order_relaxed);
        s->a_m[i].store(0, std::memory_order_relaxed);
        if (adam) s->a_v[i].store(0, std::memory_order_relaxed);
      }
    } else {
      s->params = Vector::Zero(n);
      if (adam) {
        s->adam = nn::MakeOptimizer<Real>(n, adam_options);
      } else {
        s->mean_square = Vector::Zero(n);
      }
    }
    stripes_.push_back(std::move(s));
  }
}

void SharedNetwork::Set(const Vector& params) {
  if (params.size() != size_) throw std::invalid_argument("SharedNetwork::Set: wrong size");
  for (auto& s : stripes_) {
    if (options_.lock_free) {
      for (long i = 0; i < s->n; ++i) {
        s->a_params[i].store(params[s->begin + i], std::memory_order_relaxed);
      }
    } else {
      std::lock_guard<std::mutex> lock(s->mutex);
      s->params = params.segment(s->begin, s->n);
    }
  }
}

std::unique_lock<std::mutex> SharedNetwork::Lock(std::mutex& mutex) {
  // A few microseconds of tries: the other worker's step of a stripe takes about one; past
  // that the holder has likely been preempted, and sleeping is better than spinning.
  constexpr int kTries = 128;
  for (int i = 0; i < kTries; ++i) {
    if (mutex.try_lock()) return std::unique_lock<std::mutex>(mutex, std::adopt_lock);
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  return std::unique_lock<std::mutex>(mutex);
}

void SharedNetwork::CopyTo(Vector* out, int first) const {
  const int k = num_stripes();
  for (int j = 0; j < k; ++j) {
    const Stripe& s = *stripes_[(first + j) % k];
    Real* o = out->data() + s.begin;
    if (options_.lock_free) {
      for (long i = 0; i < s.n; ++i) o[i] = s.a_params[i].load(std::memory_order_relaxed);
    } else {
      const auto lock = Lock(s.mutex);
      out->segment(s.begin, s.n) = s.params;
    }
  }
}

void SharedNetwork::StepLocked(Stripe& s, const Vector& g, Vector* out) {
  const auto lock = Lock(s.mutex);
  if (s.adam) {
    s.adam->Step(s.params, g);
  } else {
    const Real alpha = static_cast<Real>(options_.rmsprop_decay);
    const Real lr = static_cast<Real>(options_.learning_rate);
    const Real eps = static_cast<Real>(options_.rmsprop_epsilon);
    s.mean_square = alpha * s.mean_square + (Real(1) - alpha) * g.cwiseProduct(g);
    s.params.array() -= lr * g.array() / (s.mean_square.array() + eps).sqrt();
  }
  out->segment(s.begin, s.n) = s.params;
}

void SharedNetwork::StepLockFree(Stripe& s, const Real* grads, Vector* out,
                                 std::vector<Vector>* scratch) {
  constexpr auto kRelaxed = std::memory_order_relaxed;
  // The stripe is read into the caller's buffers with relaxed loads, stepped there with Eigen's
  // vectorised expressions (a loop over the atomics themselves does not vectorise: 2.5 times
  // the CPU an env step), and written back with relaxed stores. Between the two another worker
  // may step the same elements, and one of the two updates is then lost: Hogwild's race.
  const long n = s.n;
  Eigen::Map<Vector> p(out->data() + s.begin, n);
  const Eigen::Map<const Vector> g(grads, n);
  auto m = (*scratch)[0].head(n), v = (*scratch)[1].head(n);
  for (long i = 0; i < n; ++i) {
    p[i] = s.a_params[i].load(kRelaxed);
    m[i] = s.a_m[i].load(kRelaxed);
  }
  if (options_.kind == SharedOptimizerOptions::Kind::kAdam) {
    // The step count is the one read-modify-write: each update has its own t.
    const double t = static_cast<double>(s.a_steps.fetch_add(1, kRelaxed) + 1);
    const double b2t = std::pow(options_.adam_beta2, t);
    const Real b1 = static_cast<Real>(options_.adam_beta1);
    const Real b2 = static_cast<Real>(options_.adam_beta2);
    // nn::Adam's step, its bias corrections folded into the step size and epsilon.
    const Real step = static_cast<Real>(options_.learning_rate * std::sqrt(1.0 - b2t) /
                                        (1.0 - std::pow(options_.adam_beta1, t)));
    const Real eps = static_cast<Real>(options_.adam_epsilon * std::sqrt(1.0 - b2t));
    for (long i = 0; i < n; ++i) v[i] = s.a_v[i].load(kRelaxed);
    m = b1 * m + (Real(1) - b1) * g;
    v = b2 * v + (Real(1) - b2) * g.cwiseProduct(g);
    p.array() -= step * m.array() / (v.array().sqrt() + eps);
    for (long i = 0; i < n; ++i) s.a_v[i].store(v[i], kRelaxed);
  } else {
    const Real alpha = static_cast<Real>(options_.rmsprop_decay);
    const Real lr = static_cast<Real>(options_.learning_rate);
    const Real eps = static_cast<Real>(options_.rmsprop_epsilon);
    m = alpha * m + (Real(1) - alpha) * g.cwiseProduct(g);
    p.array() -= lr * g.array() / (m.array() + eps).sqrt();
  }
  for (long i = 0; i < n; ++i) {
    s.a_m[i].store(m[i], kRelaxed);
    s.a_params[i].store(p[i], kRelaxed);
  }
}

void SharedNetwork::StepAndCopyTo(const Vector& grads, Vector* out, std::vector<Vector>* scratch,
                                  int first) {
  const int k = num_stripes();
  if (options_.lock_free) {
    // Buffers for a stripe's first and second moments.
    if (scratch->size() != 2) scratch->assign(2, Vector(kStripe));
    for (int j = 0; j < k; ++j) {
      Stripe& s = *stripes_[(first + j) % k];
      StepLockFree(s, grads.data() + s.begin, out, scratch);
    }
    return;
  }
  if (scratch->size() != stripes_.size()) {
    scratch->resize(stripes_.size());
    for (size_t i = 0; i < stripes_.size(); ++i) (*scratch)[i].resize(stripes_[i]->n);
  }
  for (int j = 0; j < k; ++j) {
    const int i = (first + j) % k;
    Stripe& s = *stripes_[i];
    Vector& g = (*scratch)[i];
    // Outside the lock: the optimiser takes a whole vector, so the stripe's gradient is copied.
    g = grads.segment(s.begin, s.n);
    StepLocked(s, g, out);
  }
}

}  // namespace planbench::learners
