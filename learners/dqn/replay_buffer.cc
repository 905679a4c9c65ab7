#include "learners/dqn/replay_buffer.h"

#include <stdexcept>

namespace planbench::learners {
namespace {
long ValidCapacity(size_t capacity) {
  if (capacity == 0) throw std::invalid_argument("replay buffer capacity must be > 0");
  return static_cast<long>(capacity);
}
}  // namespace

ReplayBuffer::ReplayBuffer(size_t capacity, int actions, size_t pairs)
    : data_(capacity), actions_(actions), slot_of_pair_(pairs, -1), ring_(ValidCapacity(capacity)) {
  if (actions < 1) throw std::invalid_argument("replay buffer needs actions >= 1");
}

bool ReplayBuffer::Add(const Experience& e) {
  if (distinct()) {
    const size_t key = Key(e);
    if (key >= slot_of_pair_.size()) throw std::out_of_range("replay buffer: pair out of range");
    if (slot_of_pair_[key] >= 0) return false;
    if (ring_.full()) slot_of_pair_[Key(data_[ring_.next()])] = -1;  // overwritten
    slot_of_pair_[key] = static_cast<int32_t>(ring_.next());
  }
  data_[ring_.Push()] = e;
  return true;
}

void ReplayBuffer::Sample(int n, Rng& rng, std::vector<uint32_t>* indices) const {
  indices->resize(n);
  for (int i = 0; i < n; ++i) (*indices)[i] = static_cast<uint32_t>(ring_.Sample(rng));
}

}  // namespace planbench::learners
