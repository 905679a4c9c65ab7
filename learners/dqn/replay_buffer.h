#pragma once
/// Experience replay (Lin 1992; Mnih et al. 2015): a ring buffer of transitions, sampled
/// uniformly with replacement from the run's random stream (the "replay" role of mlpack's RL
/// layout). States are indices into the lattice MDP, so an entry is 16 bytes; where it goes and
/// which one a draw picks is the ring every replay shares (common/replay_ring.h).

#include <cstdint>
#include <vector>

#include "learners/common/exploration.h"
#include "learners/common/replay_ring.h"

namespace planbench::learners {

/// One transition. `terminal` means the episode ended by the environment (goal or collision):
/// no bootstrap. An episode cut by its step limit stores its last transition as non-terminal,
/// because the state it reached has a future (Pardo et al. 2018).
struct Experience {
  int32_t state = 0;
  int32_t next = 0;
  float reward = 0.0f;
  uint8_t action = 0;
  bool terminal = false;
};

/// A fixed-capacity ring buffer: once full, each Add overwrites the oldest entry.
///
/// Distinct mode, for deterministic environments such as the lattice MDP: a transition is
/// stored once per (state, action), because repeating it adds weight but no information. A
/// greedy learner that circles for 200 moves would otherwise fill the buffer with one loop and
/// sample the few transitions that lead somewhere new once in thousands of draws; with one
/// entry per pair, every known transition is replayed equally often, as a sweep of the known
/// part of the MDP (fitted Q-iteration's view of the data, Ernst et al. 2005; Riedmiller 2005).
class ReplayBuffer {
 public:
  /// `pairs` > 0 turns distinct mode on for keys state * actions + action < pairs.
  explicit ReplayBuffer(size_t capacity, int actions = 1, size_t pairs = 0);
  /// Stores e; in distinct mode only when its (state, action) is not stored yet. Returns
  /// whether it was stored.
  bool Add(const Experience& e);
  size_t size() const { return static_cast<size_t>(ring_.size()); }
  size_t capacity() const { return data_.size(); }
  bool distinct() const { return !slot_of_pair_.empty(); }
  /// Entry i in [0, size()) (storage order, not age).
  const Experience& operator[](size_t i) const { return data_[i]; }
  /// n entry indices drawn uniformly with replacement.
  void Sample(int n, Rng& rng, std::vector<uint32_t>* indices) const;

 private:
  size_t Key(const Experience& e) const {
    return static_cast<size_t>(e.state) * actions_ + e.action;
  }
  std::vector<Experience> data_;
  int actions_;
  std::vector<int32_t> slot_of_pair_;  ///< distinct mode: where a pair is stored, or -1
  ReplayRing ring_;
};

}  // namespace planbench::learners
