#include "learners/a3c/a3c_agent.h"

#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <random>
#include <stdexcept>
#include <thread>

#include "learners/common/exploration.h"

namespace planbench::learners {

namespace {

// Softmax of n logits into p (shifted by the maximum, so that exp cannot overflow); returns
// the entropy -sum p log p.
double Softmax(const double* z, int n, double* p) {
  const double top = *std::max_element(z, z + n);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) sum += p[i] = std::exp(z[i] - top);
  double entropy = 0.0;
  for (int i = 0; i < n; ++i) {
    p[i] /= sum;
    if (p[i] > 0) entropy -= p[i] * std::log(p[i]);
  }
  return entropy;
}

// The actor's logits for `state`, as doubles.
void Logits(A3cAgent::Network& actor, const LatticeFeatures& features, int state, double* z) {
  const auto& out = actor.Predict(features.Of(state));
  for (Eigen::Index i = 0; i < out.rows(); ++i) z[i] = out(i, 0);
}

// The greedy action (highest logit, lowest index among ties); adds the policy's entropy at
// the state to *entropy.
int GreedyAction(A3cAgent::Network& actor, const LatticeFeatures& features, int state,
                 int num_actions, double* entropy) {
  double z[kMaxActions], p[kMaxActions];
  Logits(actor, features, state, z);
  *entropy += Softmax(z, num_actions, p);
  return ArgMax(z, num_actions);
}

// The calling thread's CPU time (its own clock, to the nanosecond: getrusage's is counted in
// scheduler ticks) and voluntary context switches so far (zero where the system has neither).
A3cAgent::WorkerStats ThreadUsage() {
  A3cAgent::WorkerStats w;
  timespec cpu{};
  if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu) == 0) {
    w.cpu_s = static_cast<double>(cpu.tv_sec) + 1e-9 * static_cast<double>(cpu.tv_nsec);
  }
#ifdef RUSAGE_THREAD
  rusage u{};
  if (getrusage(RUSAGE_THREAD, &u) == 0) w.voluntary_switches = u.ru_nvcsw;
#endif
  return w;
}

// The shared optimiser of a network stepped at `rate`. Validates `o` first (the constructor's
// members are made before its body can).
SharedOptimizerOptions SharedOptions(const A3cOptions& o, double rate) {
  const std::string bad = o.Validate();
  if (!bad.empty()) throw std::invalid_argument("A3cOptions: " + bad);
  SharedOptimizerOptions s;
  s.kind = o.optimizer;
  s.learning_rate = rate;
  s.rmsprop_decay = o.rmsprop_decay;
  s.rmsprop_epsilon = o.rmsprop_epsilon;
  s.lock_free = o.lock_free;
  return s;
}

}  // namespace

std::string A3cOptions::Validate() const {
  if (!nn::MlpShape{1, hidden, 1}.Validate().empty()) {
    return "hidden: expects at most 8 widths, each in [1, 4096]";
  }
  if (!(learning_rate > 0)) return "learning_rate must be > 0";
  if (!(critic_learning_rate > 0)) return "critic_learning_rate must be > 0";
  if (n_steps < 1) return "n_steps must be >= 1";
  if (!(entropy_beta >= 0)) return "entropy_beta must be >= 0";
  if (workers < 1) return "workers must be >= 1";
  if (!(max_grad_norm >= 0)) return "max_grad_norm must be >= 0";
  if (!(exploration_bonus >= 0)) return "exploration_bonus must be >= 0";
  if (!(rmsprop_decay >= 0 && rmsprop_decay < 1)) return "rmsprop_decay must be in [0, 1)";
  if (!(rmsprop_epsilon > 0 && std::isfinite(rmsprop_epsilon))) {
    return "rmsprop_epsilon must be > 0";
  }
  return features.Validate();
}

void NStepReturns(const double* rewards, int n, double bootstrap, double gamma, double* returns) {
  double r = bootstrap;
  for (int t = n - 1; t >= 0; --t) returns[t] = r = rewards[t] + gamma * r;
}

void SegmentReturns(const double* rewards, const char* ends, const double* end_values, int n,
                    double bootstrap, double gamma, double* returns) {
  double r = bootstrap;
  for (int t = n - 1; t >= 0; --t) {
    if (ends[t]) r = end_values[t];
    returns[t] = r = rewards[t] + gamma * r;
  }
}

double PolicyLoss(const double* logits, int num_actions, int action, double advantage, double beta,
                  double* d_logits) {
  double p[kMaxActions];
  const double entropy = Softmax(logits, num_actions, p);
  // d(-log p_a)/dz_j = p_j - [j = a];  dH/dz_j = -p_j (log p_j + H).
  for (int j = 0; j < num_actions; ++j) {
    const double log_p = p[j] > 0 ? std::log(p[j]) : 0.0;
    d_logits[j] = advantage * (p[j] - (j == action ? 1.0 : 0.0)) + beta * p[j] * (log_p + entropy);
  }
  return -std::log(p[action]) * advantage - beta * entropy;
}

A3cAgent::A3cAgent(const geometry::Problem& problem, const LatticeMdp& mdp,
                   const EpisodeOptions& episodes, A3cOptions options, uint64_t seed)
    : mdp_(mdp),
      features_(problem, mdp, options.features),
      options_(std::move(options)),
      max_steps_(episodes.max_episode_steps > 0 ? episodes.max_episode_steps
                                                : mdp.num_valid_states()),
      seed_(seed),
      actor_({features_.size(), options_.hidden, mdp.num_actions()}),
      critic_({features_.size(), options_.hidden, 1}),
      shared_actor_(actor_.parameters().size(), SharedOptions(options_, options_.learning_rate)),
      shared_critic_(critic_.parameters().size(),
                     SharedOptions(options_, options_.critic_learning_rate)),
      visits_(new std::atomic<uint32_t>[mdp.num_states()]),
      roller_(mdp) {
  for (int i = 0; i < mdp.num_states(); ++i) visits_[i].store(0, std::memory_order_relaxed);
  const std::string bad = options_.Validate();
  if (!bad.empty()) throw std::invalid_argument("A3cOptions: " + bad);
  if (mdp.num_actions() > kMaxActions) throw std::invalid_argument("A3cAgent: too many actions");
  // Glorot weights with the output layers zeroed: the policy starts uniform and V at 0.
  std::mt19937_64 rng(seed);
  actor_.Initialize(rng);
  actor_.ZeroOutputLayer();
  critic_.Initialize(rng);
  critic_.ZeroOutputLayer();
}

void A3cAgent::Train(TrainingLog* log) {
  stop_ = log->Done();
  shared_actor_.Set(actor_.parameters());
  shared_critic_.Set(critic_.parameters());
  worker_stats_.assign(options_.workers, WorkerStats());
  std::vector<std::exception_ptr> errors(options_.workers);
  std::vector<std::thread> threads;
  for (int i = 0; i < options_.workers; ++i) {
    threads.emplace_back([this, i, log, &errors] {
      try {
        RunWorker(i, log);
      } catch (...) {
        errors[i] = std::current_exception();
        stop_ = true;
      }
    });
  }
  for (auto& t : threads) t.join();
  shared_actor_.CopyTo(&actor_.parameters());
  shared_critic_.CopyTo(&critic_.parameters());
  for (const WorkerStats& w : worker_stats_) {
    env_steps_ += w.env_steps;
    updates_ += w.updates;
  }
  for (const auto& e : errors) {
    if (e) std::rethrow_exception(e);
  }
}

void A3cAgent::SegmentGradients(int t, int last_state, Network* actor, Network* critic,
                                Segment* seg) const {
  const int num_actions = mdp_.num_actions();
  double z[kMaxActions], dz[kMaxActions];
  const double bootstrap =
      seg->ends[t - 1] ? 0.0 : static_cast<double>(critic->Predict(features_.Of(last_state))(0, 0));
  SegmentReturns(seg->rewards.data(), seg->ends.data(), seg->end_values.data(), t, bootstrap,
                 mdp_.options().discount, seg->returns.data());
  const Matrix& v = critic->Forward(seg->x.leftCols(t));
  for (int j = 0; j < t; ++j) {
    seg->advantage[j] = seg->returns[j] - v(0, j);
    seg->d_value(0, j) = static_cast<Real>(-seg->advantage[j]);
  }
  const Matrix& logits = actor->Forward(seg->x.leftCols(t));
  for (int j = 0; j < t; ++j) {
    for (int i = 0; i < num_actions; ++i) z[i] = logits(i, j);
    PolicyLoss(z, num_actions, seg->actions[j], seg->advantage[j], options_.entropy_beta, dz);
    for (int i = 0; i < num_actions; ++i) seg->d_logits(i, j) = static_cast<Real>(dz[i]);
  }
  actor->Backward(seg->d_logits.leftCols(t));
  critic->Backward(seg->d_value.leftCols(t));
  nn::ClipGradientNorm(actor->gradients(), options_.max_grad_norm);
  nn::ClipGradientNorm(critic->gradients(), options_.max_grad_norm);
}

void A3cAgent::RunWorker(int index, TrainingLog* log) {
  // This thread's CPU time and sleeps, and its moves and updates, counted locally and written
  // to worker_stats_[index] however the worker ends (Train reads them after the join).
  struct Counters {
    WorkerStats* out;
    WorkerStats start = ThreadUsage();
    long env_steps = 0, updates = 0;
    ~Counters() {
      const WorkerStats end = ThreadUsage();
      out->env_steps = env_steps;
      out->updates = updates;
      out->cpu_s = end.cpu_s - start.cpu_s;
      out->voluntary_switches = end.voluntary_switches - start.voluntary_switches;
    }
  } counters{&worker_stats_[index]};
  // Each worker's stream is derived from the run's seed and its index (a seed_seq mixes them,
  // so that neighbouring seeds and workers do not give correlated streams).
  std::seed_seq seq{static_cast<uint32_t>(seed_), static_cast<uint32_t>(seed_ >> 32),
                    static_cast<uint32_t>(index), 0xa3cu};
  std::mt19937_64 rng(seq);
  Network actor(actor_.shape()), critic(critic_.shape());
  std::vector<SharedNetwork::Vector> actor_scratch, critic_scratch;
  GreedyRoller roller(mdp_);
  // Where this worker starts its passes over the shared networks' stripes: the workers spread
  // out, so that two updates at once step different stripes.
  const int first_actor = shared_actor_.FirstStripe(index, options_.workers);
  const int first_critic = shared_critic_.FirstStripe(index, options_.workers);
  const int num_actions = mdp_.num_actions(), n = options_.n_steps;
  Segment seg(features_.size(), num_actions, n);
  std::vector<double>& rewards = seg.rewards;
  double z[kMaxActions], p[kMaxActions];

  // A fresh copy as training starts; each update leaves the copy for the next segment
  // (StepAndCopyTo).
  shared_actor_.CopyTo(&actor.parameters(), first_actor);
  shared_critic_.CopyTo(&critic.parameters(), first_critic);
  int s = mdp_.start_state();
  EpisodeStats stats;
  while (true) {
    // A segment of n moves, sampled from the local copy of the policy, across episode ends.
    for (int t = 0; t < n; ++t) {
      if (stop_ || log->OutOfTime()) {
        stop_ = true;  // the episode is cut short: not recorded
        return;
      }
      if (moves_per_worker_ > 0 && counters.env_steps >= moves_per_worker_) return;
      seg.x.col(t) = features_.Of(s);
      Logits(actor, features_, s, z);
      Softmax(z, num_actions, p);
      const double u = Uniform01(rng);
      int a = 0;
      for (double c = p[0]; a + 1 < num_actions && u >= c; c += p[++a]) {
      }
      const LatticeMdp::Transition& tr = mdp_.Step(s, a);
      ++counters.env_steps;
      seg.actions[t] = a;
      rewards[t] = tr.reward;
      stats.return_ += tr.reward;
      ++stats.steps;
      seg.ends[t] = 0;
      if (tr.outcome == LatticeMdp::kCollision || tr.outcome == LatticeMdp::kGoal) {
        (tr.outcome == LatticeMdp::kGoal ? stats.reached_goal : stats.collided) = true;
        seg.ends[t] = 1;
        seg.end_values[t] = 0.0;
      } else {
        s = tr.next;
        if (options_.exploration_bonus > 0) {
          const uint32_t visits = visits_[s].fetch_add(1, std::memory_order_relaxed) + 1;
          rewards[t] += options_.exploration_bonus / std::sqrt(static_cast<double>(visits));
        }
        // A cut episode is not terminal: its return bootstraps from V(s).
        if (stats.steps >= max_steps_) {
          seg.ends[t] = 1;
          seg.end_values[t] = critic.Predict(features_.Of(s))(0, 0);
        }
      }
      if (seg.ends[t]) {
        if (!RecordEpisode(stats, actor, &roller, log)) return;
        s = mdp_.start_state();
        stats = EpisodeStats();
      }
    }
    SegmentGradients(n, s, &actor, &critic, &seg);
    shared_actor_.StepAndCopyTo(actor.gradients(), &actor.parameters(), &actor_scratch,
                                first_actor);
    shared_critic_.StepAndCopyTo(critic.gradients(), &critic.parameters(), &critic_scratch,
                                 first_critic);
    ++counters.updates;
  }
}

bool A3cAgent::RecordEpisode(const EpisodeStats& stats, Network& actor, GreedyRoller* roller,
                             TrainingLog* log) {
  // The convergence rule's greedy rollout of the shared policy as this episode ends, on this
  // worker's copy (taken as its last update was applied), in parallel with the other workers
  // and without any lock; then recorded under the log's lock. Two workers' records may be in
  // the other order than their copies, by the time one rollout takes: that only decides which
  // of two nearly simultaneous episodes counts first.
  const int num_actions = mdp_.num_actions();
  double entropy = 0.0;
  const Rollout& rollout = roller->Run(
      [&](int state) { return GreedyAction(actor, features_, state, num_actions, &entropy); });
  std::lock_guard<std::mutex> log_lock(log_mutex_);
  if (stop_) return false;  // another worker has ended training meanwhile
  greedy_entropy_ = entropy / static_cast<double>(rollout.states.size());
  // The time is taken under the lock, so that the curve is in time order: it includes this
  // worker's rollout (the other worker trains meanwhile).
  log->Record(stats, log->Elapsed(), rollout);
  if (log->Done()) stop_ = true;
  return !stop_;
}

const Rollout& A3cAgent::GreedyRollout() {
  const int num_actions = mdp_.num_actions();
  double entropy = 0.0;
  return roller_.Run(
      [&](int state) { return GreedyAction(actor_, features_, state, num_actions, &entropy); });
}

void A3cAgent::LoadParameters(const std::vector<float>& actor_then_critic) {
  const long na = actor_.parameters().size(), nc = critic_.parameters().size();
  if (static_cast<long>(actor_then_critic.size()) != na + nc) {
    throw std::invalid_argument("A3cAgent::LoadParameters: wrong number of parameters");
  }
  actor_.parameters() = Eigen::Map<const nn::VectorT<Real>>(actor_then_critic.data(), na);
  critic_.parameters() = Eigen::Map<const nn::VectorT<Real>>(actor_then_critic.data() + na, nc);
}

std::vector<float> A3cAgent::Parameters() const {
  std::vector<float> v(actor_.parameters().data(),
                       actor_.parameters().data() + actor_.parameters().size());
  v.insert(v.end(), critic_.parameters().data(),
           critic_.parameters().data() + critic_.parameters().size());
  return v;
}

std::string A3cAgent::NetworkShapes() const {
  return actor_.shape().ToString() + "+" + critic_.shape().ToString();
}

}  // namespace planbench::learners
