#include "learners/common/exploration.h"

#include <cmath>

namespace planbench::learners {

int ArgMax(const double* q, int n) {
  int best = 0;
  for (int a = 1; a < n; ++a) {
    if (q[a] > q[best]) best = a;
  }
  return best;
}

int ArgMaxRandomTies(const double* q, int n, Rng& rng) {
  int best = 0, ties = 1;
  for (int a = 1; a < n; ++a) {
    if (q[a] > q[best]) {
      best = a;
      ties = 1;
    } else if (q[a] == q[best]) {
      // Reservoir sampling over the maximisers: each is kept with probability 1/ties.
      ++ties;
      if (UniformInt(rng, ties) == 0) best = a;
    }
  }
  return best;
}

int EpsilonGreedyAction(const double* q, int n, double epsilon, Rng& rng) {
  if (epsilon > 0.0 && Uniform01(rng) < epsilon) return UniformInt(rng, n);
  return ArgMaxRandomTies(q, n, rng);
}

void BoltzmannProbabilities(const double* q, int n, double temperature, double* p) {
  double top = q[0];
  for (int a = 1; a < n; ++a) top = std::max(top, q[a]);
  double sum = 0.0;
  if (temperature <= kMinTemperature) {
    for (int a = 0; a < n; ++a) sum += p[a] = q[a] == top ? 1.0 : 0.0;
  } else {
    for (int a = 0; a < n; ++a) sum += p[a] = std::exp((q[a] - top) / temperature);
  }
  for (int a = 0; a < n; ++a) p[a] /= sum;  // sum >= 1: the maximiser contributes exp(0)
}

int BoltzmannAction(const double* q, int n, double temperature, Rng& rng) {
  double p[kMaxActions];
  BoltzmannProbabilities(q, n, temperature, p);
  double u = Uniform01(rng);
  for (int a = 0; a < n - 1; ++a) {
    if (u < p[a]) return a;
    u -= p[a];
  }
  return n - 1;
}

std::string ExplorationOptions::Validate() const {
  std::string bad = epsilon.Validate();
  if (!bad.empty()) return "epsilon schedule: " + bad;
  if (epsilon.start < 0 || epsilon.start > 1 || epsilon.end < 0 || epsilon.end > 1) {
    return "epsilon must stay in [0, 1]";
  }
  bad = temperature.Validate();
  if (!bad.empty()) return "temperature schedule: " + bad;
  if (temperature.start < 0 || temperature.end < 0) return "temperature must be >= 0";
  return "";
}

const char* ToString(ExplorationOptions::Kind kind) {
  return kind == ExplorationOptions::Kind::kEpsilonGreedy ? "epsilon-greedy" : "boltzmann";
}

void ExplorationPolicy::BeginEpisode(long episode) {
  value_ = options_.kind == ExplorationOptions::Kind::kEpsilonGreedy
               ? options_.epsilon.At(episode)
               : options_.temperature.At(episode);
}

}  // namespace planbench::learners
