#pragma once
/// Experience replay's ring (Lin 1992; Mnih et al. 2015), as Stable-Baselines3's ReplayBuffer
/// serves every off-policy algorithm: the slot arithmetic of a fixed-capacity ring (each push
/// overwrites the oldest slot once full) and the uniform draw with replacement from the run's
/// random stream. The storage stays its owner's: dqn's ReplayBuffer keeps 16-byte lattice
/// transitions (dqn/replay_buffer.h), ContinuousReplay below keeps float columns for ddpg and
/// the hop trainer (both DdpgAgent's).

#include <cstdint>

#include "learners/common/exploration.h"
#include "learners/nn/mlp.h"

namespace planbench::learners {

/// Where a fixed-capacity ring writes next and which slot a draw picks.
class ReplayRing {
 public:
  /// Throws std::invalid_argument when `capacity` < 1.
  explicit ReplayRing(long capacity);
  /// The slot the next transition is written to: 0, 1, ..., capacity - 1, then 0 again (the
  /// oldest); advances the ring.
  long Push();
  /// The slot Push returns next (once full: the oldest entry, which it overwrites).
  long next() const { return next_; }
  long size() const { return size_; }
  long capacity() const { return capacity_; }
  bool full() const { return size_ == capacity_; }
  /// A slot in [0, size()) drawn uniformly by Lemire's multiply-shift on one draw of `rng`
  /// (UniformInt's arithmetic). Needs size() >= 1.
  long Sample(Rng& rng) const {
    return static_cast<long>(
        (static_cast<unsigned __int128>(rng()) * static_cast<uint64_t>(size_)) >> 64);
  }

 private:
  long capacity_;
  long next_ = 0, size_ = 0;
};

/// The replay of a continuous learner: one column per transition of the observation, the
/// action (float), the reward and whether the episode ended there (no bootstrap).
class ContinuousReplay {
 public:
  using Matrix = nn::MatrixT<float>;
  using Vector = nn::VectorT<float>;

  ContinuousReplay(int observation_size, int action_size, long capacity);
  /// Stores one transition (overwriting the oldest once full).
  void Add(const float* obs, const double* action, double reward, const float* next, bool terminal);
  /// `n` transitions drawn uniformly with replacement, one draw of `rng` each, into the columns
  /// of the batch (resized). Needs size() >= 1.
  void SampleBatch(int n, Rng& rng, Matrix* obs, Matrix* action, Vector* reward, Matrix* next,
                   Vector* terminal) const;
  long size() const { return ring_.size(); }
  long capacity() const { return ring_.capacity(); }

 private:
  int obs_, acts_;
  ReplayRing ring_;
  Matrix obs_buf_, next_buf_, act_buf_;
  Vector rew_buf_, term_buf_;
};

}  // namespace planbench::learners
