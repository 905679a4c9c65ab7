#pragma once
/// The shared parameters of one of a3c's networks and their shared Adam statistics, cut into
/// stripes with a mutex each, so that two workers' updates of one network run side by side on
/// different stripes instead of one waiting for the other's whole Adam step.
///
/// Why stripes: the Adam steps and copies of the two networks (a square root and a division a
/// parameter) are about a quarter of a worker's time on P1 (learners/README.md); under one mutex
/// a network the second worker waited for the other's whole step (2 workers did 0.78 times the
/// work of 1 on a quiet machine). Adam is elementwise,
/// so stepping stripe by stripe is the same update; each stripe has its own moments and its own
/// step count, which stay equal to the whole vector's because every update steps every stripe.
/// Every access to a stripe's parameters and moments is under that stripe's mutex, so there is
/// no data race (ThreadSanitizer reports none). What a worker copies is therefore not one
/// consistent version of the network: a stripe may already hold the other worker's update and
/// the next one not yet. Mnih et al. (2016) read and write the shared parameters with no lock at
/// all (Hogwild, Recht et al. 2011), so this is within the algorithm; the stripes only rule out
/// reading a half-written float, which in C++ would be undefined behaviour.

#include <memory>
#include <mutex>
#include <vector>

#include "learners/nn/mlp.h"
#include "learners/nn/optimizer.h"

namespace planbench::learners {

/// A network's parameter vector and its Adam statistics, shared by a3c's workers.
class SharedNetwork {
 public:
  using Real = float;
  using Vector = nn::VectorT<Real>;

  /// Floats a stripe: a multiple of Eigen's packet and of a cache line, so that the stripes
  /// vectorise as the whole vector does (the same results, bit for bit) and no two stripes share
  /// a cache line. 2048 (8 KiB): 3 stripes for each of a3c's networks, enough for two workers to
  /// step different stripes at once, few enough that the lock operations cost little (with 1024,
  /// locking and unlocking were 6% of a worker's time).
  static constexpr long kStripe = 2048;

  /// `size` parameters (zero) with Adam at `adam` (kind kAdam). Throws std::invalid_argument on
  /// another kind.
  SharedNetwork(long size, const nn::OptimizerOptions& adam);

  long size() const { return size_; }
  int num_stripes() const { return static_cast<int>(stripes_.size()); }

  /// Sets the parameters (not while workers run).
  void Set(const Vector& params);
  /// Copies the parameters into `out` (size()), stripe by stripe under each stripe's mutex,
  /// starting at stripe `first` (mod num_stripes()) and wrapping around.
  void CopyTo(Vector* out, int first = 0) const;
  /// One Adam step from `grads` (dL/dtheta, size()), stripe by stripe from stripe `first`, and
  /// copies each stripe as stepped into `out` (the worker's local network: the copy for its next
  /// segment, taken while the stripe is in this core's cache). Workers that start at different
  /// stripes (FirstStripe) go through different stripes at the same time instead of queueing
  /// behind each other. `scratch` is the caller's buffer, kept between calls so that nothing is
  /// allocated per step.
  void StepAndCopyTo(const Vector& grads, Vector* out, std::vector<Vector>* scratch, int first = 0);
  /// Where worker `index` of `workers` starts: spread evenly over the stripes.
  int FirstStripe(int index, int workers) const {
    return static_cast<int>(static_cast<long>(index) * num_stripes() / workers);
  }

 private:
  // alignas: a stripe's mutex and header on lines of their own (C++17 aligned new).
  struct alignas(64) Stripe {
    long begin = 0;
    mutable std::mutex mutex;
    Vector params;
    std::unique_ptr<nn::Optimizer<Real>> adam;
  };
  /// Locks a stripe: a few tries before sleeping, as a stripe is held for about a microsecond,
  /// less than the wake-up of a sleeping thread costs (std::mutex sleeps at once).
  static std::unique_lock<std::mutex> Lock(std::mutex& mutex);

  long size_;
  std::vector<std::unique_ptr<Stripe>> stripes_;
};

}  // namespace planbench::learners
