#include "learners/a3c/shared_network.h"

#include <algorithm>
#include <stdexcept>

namespace planbench::learners {

SharedNetwork::SharedNetwork(long size, const nn::OptimizerOptions& adam) : size_(size) {
  if (adam.kind != nn::OptimizerOptions::Kind::kAdam) {
    throw std::invalid_argument("SharedNetwork: Adam only");
  }
  for (long begin = 0; begin < size; begin += kStripe) {
    auto stripe = std::make_unique<Stripe>();
    const long n = std::min(kStripe, size - begin);
    stripe->begin = begin;
    stripe->params = Vector::Zero(n);
    stripe->adam = nn::MakeOptimizer<Real>(n, adam);
    stripes_.push_back(std::move(stripe));
  }
}

void SharedNetwork::Set(const Vector& params) {
  if (params.size() != size_) throw std::invalid_argument("SharedNetwork::Set: wrong size");
  for (auto& s : stripes_) {
    std::lock_guard<std::mutex> lock(s->mutex);
    s->params = params.segment(s->begin, s->params.size());
  }
}

std::unique_lock<std::mutex> SharedNetwork::Lock(std::mutex& mutex) {
  // A few microseconds of tries: the other worker's Adam step of a stripe takes about one; past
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
    const auto lock = Lock(s.mutex);
    out->segment(s.begin, s.params.size()) = s.params;
  }
}

void SharedNetwork::StepAndCopyTo(const Vector& grads, Vector* out, std::vector<Vector>* scratch,
                                  int first) {
  if (scratch->size() != stripes_.size()) {
    scratch->resize(stripes_.size());
    for (size_t i = 0; i < stripes_.size(); ++i) (*scratch)[i].resize(stripes_[i]->params.size());
  }
  const int k = num_stripes();
  for (int j = 0; j < k; ++j) {
    const int i = (first + j) % k;
    Stripe& s = *stripes_[i];
    Vector& g = (*scratch)[i];
    // Outside the lock: the optimiser takes a whole vector, so the stripe's gradient is copied.
    g = grads.segment(s.begin, g.size());
    const auto lock = Lock(s.mutex);
    s.adam->Step(s.params, g);
    out->segment(s.begin, g.size()) = s.params;
  }
}

}  // namespace planbench::learners
