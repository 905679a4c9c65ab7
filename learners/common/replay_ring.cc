#include "learners/common/replay_ring.h"

#include <stdexcept>

namespace planbench::learners {

ReplayRing::ReplayRing(long capacity) : capacity_(capacity) {
  if (capacity < 1) throw std::invalid_argument("replay ring capacity must be >= 1");
}

long ReplayRing::Push() {
  const long slot = next_;
  next_ = next_ + 1 == capacity_ ? 0 : next_ + 1;
  if (size_ < capacity_) ++size_;
  return slot;
}

ContinuousReplay::ContinuousReplay(int observation_size, int action_size, long capacity)
    : obs_(observation_size), acts_(action_size), ring_(capacity) {
  obs_buf_.resize(obs_, capacity);
  next_buf_.resize(obs_, capacity);
  act_buf_.resize(acts_, capacity);
  rew_buf_.resize(capacity);
  term_buf_.resize(capacity);
}

void ContinuousReplay::Add(const float* obs, const double* action, double reward, const float* next,
                           bool terminal) {
  const long i = ring_.Push();
  obs_buf_.col(i) = Eigen::Map<const Vector>(obs, obs_);
  next_buf_.col(i) = Eigen::Map<const Vector>(next, obs_);
  for (int k = 0; k < acts_; ++k) act_buf_(k, i) = static_cast<float>(action[k]);
  rew_buf_[i] = static_cast<float>(reward);
  term_buf_[i] = terminal ? 1.0f : 0.0f;
}

void ContinuousReplay::SampleBatch(int n, Rng& rng, Matrix* obs, Matrix* action, Vector* reward,
                                   Matrix* next, Vector* terminal) const {
  obs->resize(obs_, n);
  next->resize(obs_, n);
  action->resize(acts_, n);
  reward->resize(n);
  terminal->resize(n);
  for (int j = 0; j < n; ++j) {
    const long i = ring_.Sample(rng);
    obs->col(j) = obs_buf_.col(i);
    next->col(j) = next_buf_.col(i);
    action->col(j) = act_buf_.col(i);
    (*reward)[j] = rew_buf_[i];
    (*terminal)[j] = term_buf_[i];
  }
}

}  // namespace planbench::learners
