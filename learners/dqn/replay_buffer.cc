#include "learners/dqn/replay_buffer.h"

#include <stdexcept>

namespace planbench::learners {

ReplayBuffer::ReplayBuffer(size_t capacity, int actions, size_t pairs)
    : data_(capacity), actions_(actions), slot_of_pair_(pairs, -1) {
  if (capacity == 0) throw std::invalid_argument("replay buffer capacity must be > 0");
  if (actions < 1) throw std::invalid_argument("replay buffer needs actions >= 1");
}

bool ReplayBuffer::Add(const Experience& e) {
  if (distinct()) {
    const size_t key = Key(e);
    if (key >= slot_of_pair_.size()) throw std::out_of_range("replay buffer: pair out of range");
    if (slot_of_pair_[key] >= 0) return false;
    if (size_ == data_.size()) slot_of_pair_[Key(data_[next_])] = -1;  // overwritten
    slot_of_pair_[key] = static_cast<int32_t>(next_);
  }
  data_[next_] = e;
  next_ = next_ + 1 == data_.size() ? 0 : next_ + 1;
  if (size_ < data_.size()) ++size_;
  return true;
}

void ReplayBuffer::Sample(int n, Rng& rng, std::vector<uint32_t>* indices) const {
  indices->resize(n);
  const int size = static_cast<int>(size_);
  for (int i = 0; i < n; ++i) (*indices)[i] = static_cast<uint32_t>(UniformInt(rng, size));
}

}  // namespace planbench::learners
