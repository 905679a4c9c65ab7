#pragma once
/// The shared parameters of one of a3c's networks and their shared optimiser statistics: the
/// paper's shared RMSProp (Mnih et al. 2016, Sec. 4 and S2: one moment, g <- alpha g + (1 -
/// alpha) dtheta^2, theta <- theta - lr dtheta / sqrt(g + eps), shared by the workers) or Adam
/// (two moments). Cut into stripes with a mutex each, so that two workers' updates of one
/// network run side by side on different stripes; or, with `lock_free`, stepped with no lock at
/// all (Hogwild, Recht et al. 2011, as Mnih et al. do).
///
/// Why stripes: under one mutex a network the second worker waited for the other's whole step.
/// The optimisers are elementwise, so stepping stripe by stripe is the same update; each stripe
/// has its own moments and (Adam) its own step count, which stay equal to the whole vector's
/// because every update steps every stripe. With locks, every access to a stripe's parameters
/// and moments is under that stripe's mutex, so there is no data race (ThreadSanitizer reports
/// none). What a worker copies is therefore not one consistent version of the network: a stripe
/// may already hold the other worker's update and the next one not yet; Mnih et al. read with
/// no lock at all, so this is within the algorithm.
///
/// Lock-free: the parameters and moments are std::atomic<float>, read and written element by
/// element with relaxed loads and stores (on x86 plain moves), never a read-modify-write. Two
/// workers stepping one element at once may lose one of the two updates of that element, and a
/// copy may mix elements of different updates: Hogwild's races, benign for SGD-like updates by
/// design (Recht et al.). Plain floats would make them undefined behaviour in C++ and would hide
/// real races from ThreadSanitizer; relaxed atomics make them defined, so TSan needs no
/// suppression. Atomics do not vectorise, so a lock-free step reads a stripe into the worker's
/// buffers element by element, steps it there with Eigen and writes it back.

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "learners/nn/mlp.h"
#include "learners/nn/optimizer.h"

namespace planbench::learners {

/// How a3c's workers step a shared network.
struct SharedOptimizerOptions {
  enum class Kind { kRmsProp, kAdam };
  Kind kind = Kind::kRmsProp;
  double learning_rate = 1e-3;
  /// RMSProp's alpha and the epsilon under its square root (Mnih et al.'s form).
  double rmsprop_decay = 0.99, rmsprop_epsilon = 1e-2;
  /// Adam's (nn::Adam's defaults: 0.9, 0.999, 1e-8).
  double adam_beta1 = 0.9, adam_beta2 = 0.999, adam_epsilon = 1e-8;
  bool lock_free = false;  ///< Hogwild: relaxed atomics, no lock (see the file comment)
  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
};

/// "rmsprop" or "adam".
const char* ToString(SharedOptimizerOptions::Kind kind);

/// A network's parameter vector and its optimiser statistics, shared by a3c's workers.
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

  /// `size` parameters (zero) stepped as `options` says. Throws std::invalid_argument on
  /// invalid options.
  SharedNetwork(long size, const SharedOptimizerOptions& options);

  long size() const { return size_; }
  int num_stripes() const { return static_cast<int>(stripes_.size()); }
  bool lock_free() const { return options_.lock_free; }

  /// Sets the parameters (not while workers run); the moments stay.
  void Set(const Vector& params);
  /// Copies the parameters into `out` (size()), stripe by stripe (under each stripe's mutex
  /// unless lock-free), starting at stripe `first` (mod num_stripes()) and wrapping around.
  void CopyTo(Vector* out, int first = 0) const;
  /// One optimiser step from `grads` (dL/dtheta, size()), stripe by stripe from stripe `first`,
  /// and copies each stripe as stepped into `out` (the worker's local network: the copy for its
  /// next segment, taken while the stripe is in this core's cache). Workers that start at
  /// different stripes (FirstStripe) go through different stripes at the same time instead of
  /// queueing behind each other. `scratch` is the caller's buffer, kept between calls so that
  /// nothing is allocated per step.
  void StepAndCopyTo(const Vector& grads, Vector* out, std::vector<Vector>* scratch, int first = 0);
  /// Where worker `index` of `workers` starts: spread evenly over the stripes.
  int FirstStripe(int index, int workers) const {
    return static_cast<int>(static_cast<long>(index) * num_stripes() / workers);
  }

 private:
  using Atomics = std::unique_ptr<std::atomic<Real>[]>;
  // alignas: a stripe's mutex and header on lines of their own (C++17 aligned new).
  struct alignas(64) Stripe {
    long begin = 0, n = 0;
    mutable std::mutex mutex;
    // With locks: the parameters, RMSProp's moment or Adam (its moments and step count).
    Vector params, mean_square;
    std::unique_ptr<nn::Optimizer<Real>> adam;
    // Lock-free: the same as atomics (Adam's second moment in `v`), and Adam's step count.
    Atomics a_params, a_m, a_v;
    std::atomic<long> a_steps{0};
  };
  /// Locks a stripe: a few tries before sleeping, as a stripe is held for about a microsecond,
  /// less than the wake-up of a sleeping thread costs (std::mutex sleeps at once).
  static std::unique_lock<std::mutex> Lock(std::mutex& mutex);
  /// One step of a stripe under its lock (Eigen, vectorised).
  void StepLocked(Stripe& s, const Vector& g, Vector* out);
  /// One step of a stripe with relaxed atomics and no lock; `scratch` holds 2 vectors of kStripe.
  void StepLockFree(Stripe& s, const Real* grads, Vector* out, std::vector<Vector>* scratch);

  SharedOptimizerOptions options_;
  long size_;
  std::vector<std::unique_ptr<Stripe>> stripes_;
};

}  // namespace planbench::learners
