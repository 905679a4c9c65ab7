#pragma once
/// Exploration policies over a row of action values: epsilon-greedy and Boltzmann (softmax,
/// the paper's Eq. 22), each with a schedule over episodes. Every random draw comes from the
/// caller's generator, seeded from the run seed.

#include <cstdint>
#include <random>
#include <string>

#include "learners/common/schedule.h"

namespace planbench::learners {

/// The random stream of a learner: one per run, seeded from the run seed.
using Rng = std::mt19937_64;

/// A uniform double in [0, 1) with 53 random bits (portable, unlike
/// std::uniform_real_distribution).
inline double Uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
/// A uniform integer in [0, n) by Lemire's multiply-shift (no modulo bias worth a mention).
inline int UniformInt(Rng& rng, int n) {
  return static_cast<int>((static_cast<unsigned __int128>(rng()) * static_cast<uint64_t>(n)) >> 64);
}

/// Index of the largest value; the lowest index among ties, so that greedy rollouts are
/// deterministic.
int ArgMax(const double* q, int n);
/// Index of the largest value, ties broken uniformly at random, so that training is not biased
/// toward action 0 while values are still equal.
int ArgMaxRandomTies(const double* q, int n, Rng& rng);
/// With probability epsilon a uniform action, else ArgMaxRandomTies.
int EpsilonGreedyAction(const double* q, int n, double epsilon, Rng& rng);
/// Eq. 22: p(a) = exp(Q(a)/T) / sum_b exp(Q(b)/T), computed with the maximum subtracted so that
/// it never overflows. T <= kMinTemperature is the limit T -> 0: uniform over the maximisers.
void BoltzmannProbabilities(const double* q, int n, double temperature, double* p);
/// Samples an action from BoltzmannProbabilities.
int BoltzmannAction(const double* q, int n, double temperature, Rng& rng);

/// Temperatures at or below this are treated as the greedy limit.
inline constexpr double kMinTemperature = 1e-9;
/// The most actions a row may have (the lattice MDP has at most 8).
inline constexpr int kMaxActions = 64;

/// Which exploration policy and its schedules.
struct ExplorationOptions {
  enum class Kind { kEpsilonGreedy, kBoltzmann };
  Kind kind = Kind::kEpsilonGreedy;
  /// Greedy by default: the lattice learners' optimistic initial values do the exploring
  /// (learners/README.md); the DQN family starts at 0.1 (DqnDefaults).
  Schedule epsilon{Schedule::Shape::kExponential, 0.0, 0.0, 100.0};
  Schedule temperature{Schedule::Shape::kExponential, 0.1, 0.001, 100.0};
  /// Returns "" when valid, else the bad field and why.
  std::string Validate() const;
};

/// "epsilon-greedy" or "boltzmann".
const char* ToString(ExplorationOptions::Kind kind);

/// An exploration policy at a given episode: call BeginEpisode, then Select per step.
class ExplorationPolicy {
 public:
  explicit ExplorationPolicy(ExplorationOptions options) : options_(options) { BeginEpisode(0); }
  /// Sets epsilon or the temperature from its schedule for 0-based episode `episode`.
  void BeginEpisode(long episode);
  /// Chooses an action from the row of values `q` of `n` actions.
  int Select(const double* q, int n, Rng& rng) const {
    return options_.kind == ExplorationOptions::Kind::kEpsilonGreedy
               ? EpsilonGreedyAction(q, n, value_, rng)
               : BoltzmannAction(q, n, value_, rng);
  }
  /// The current epsilon or temperature.
  double value() const { return value_; }

 private:
  ExplorationOptions options_;
  double value_ = 0.0;
};

}  // namespace planbench::learners
