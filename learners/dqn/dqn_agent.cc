#include "learners/dqn/dqn_agent.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace planbench::learners {
namespace {

const DqnOptions& Checked(const DqnOptions& o) {
  const std::string bad = o.Validate();
  if (!bad.empty()) throw std::invalid_argument("dqn: " + bad);
  return o;
}

nn::MlpShape NetworkShape(const LatticeFeatures& features, const LatticeMdp& mdp,
                          const DqnOptions& o) {
  return {features.size(), o.hidden, mdp.num_actions()};
}

constexpr size_t kLossWindow = 100;

}  // namespace

std::string DqnOptions::Validate() const {
  for (int h : hidden) {
    if (h < 1 || h > 4096) return "hidden layer widths must be in [1, 4096]";
  }
  std::string bad = optimizer.Validate();
  if (!bad.empty()) return bad;
  bad = loss.Validate();
  if (!bad.empty()) return bad;
  if (batch_size < 1) return "batch_size must be >= 1";
  if (buffer_size < batch_size) {
    return "batch_size (" + std::to_string(batch_size) + ") must not exceed buffer_size (" +
           std::to_string(buffer_size) + ")";
  }
  if (warmup_steps < 0) return "warmup_steps must be >= 0";
  if (!(updates_per_step > 0 && updates_per_step <= 64)) {
    return "updates_per_step must be in (0, 64]";
  }
  if (target_update < 0) return "target_update must be >= 0";
  if (target_update == 0 && !(target_tau > 0 && target_tau <= 1)) {
    return "target_tau must be in (0, 1] (or set target_update > 0)";
  }
  if (!(max_grad_norm >= 0)) return "max_grad_norm must be >= 0";
  if (!(greedy_tolerance >= 0)) return "greedy_tolerance must be >= 0";
  if (!(eval_tau >= 0 && eval_tau <= 1)) return "eval_tau must be in [0, 1]";
  if (optimism_visits < 0) return "optimism_visits must be >= 0";
  if (!(optimism_margin >= 0)) return "optimism_margin must be >= 0";
  if (pretrain_epochs < 0) return "pretrain_epochs must be >= 0";
  if (!(pretrain_goal >= 0)) return "pretrain_goal must be >= 0";
  return features.Validate();
}

DqnAgent::DqnAgent(const geometry::Problem& problem, const LatticeMdp& mdp,
                   const EpisodeOptions& episodes, DqnOptions options, uint64_t seed)
    : mdp_(mdp),
      options_(Checked(options)),
      discount_(mdp.options().discount),
      rng_(seed),
      exploration_(episodes.exploration),
      features_(problem, mdp, options_.features),
      online_(NetworkShape(features_, mdp, options_)),
      target_(online_.shape()),
      average_(online_.shape()),
      loss_(options_.loss),
      replay_(
          static_cast<size_t>(options_.buffer_size), mdp.num_actions(),
          options_.distinct_replay ? static_cast<size_t>(mdp.num_states()) * mdp.num_actions() : 0),
      max_steps_(episodes.max_episode_steps > 0 ? episodes.max_episode_steps
                                                : mdp.lattice().num_states()),
      roller_(mdp),
      counts_(static_cast<size_t>(mdp.num_states()) * mdp.num_actions(), 0),
      initial_q_(mdp.InitialQ()) {
  online_.Initialize(rng_);
  if (options_.zero_output_init) online_.ZeroOutputLayer();
  target_.CopyParametersFrom(online_);
  average_.CopyParametersFrom(online_);
  optimizer_ = nn::MakeOptimizer<Real>(online_.parameters().size(), options_.optimizer);
  x_.resize(features_.size(), options_.batch_size);
  x_next_.resize(features_.size(), options_.batch_size);
  d_output_.resize(mdp.num_actions(), options_.batch_size);
}

void DqnAgent::QValues(int state, double* q) {
  const Matrix& out = online_.Predict(features_.Of(state));
  for (int a = 0; a < mdp_.num_actions(); ++a) q[a] = static_cast<double>(out(a, 0));
}

void DqnAgent::GreedyValues(int state, double* q) {
  if (options_.eval_tau <= 0) {
    QValues(state, q);
  } else {
    const Matrix& out = average_.Predict(features_.Of(state));
    for (int a = 0; a < mdp_.num_actions(); ++a) q[a] = static_cast<double>(out(a, 0));
  }
  if (!options_.greedy_optimism || !counts_valid_) return;
  for (int a = 0; a < mdp_.num_actions(); ++a) {
    if (Unknown(state, a)) q[a] = Optimistic(state, a, static_cast<Real>(q[a]));
  }
}

void DqnAgent::LoadParameters(const nn::VectorT<Real>& parameters) {
  if (parameters.size() != online_.parameters().size()) {
    throw std::invalid_argument("dqn: loaded parameters of the wrong size");
  }
  online_.parameters() = parameters;
  target_.parameters() = parameters;
  average_.parameters() = parameters;
  counts_valid_ = false;  // a loaded network comes without the visits it was trained with
}

double DqnAgent::recent_loss() const {
  if (losses_.empty()) return 0.0;
  double sum = 0.0;
  for (double l : losses_) sum += l;
  return sum / static_cast<double>(losses_.size());
}

void DqnAgent::UpdateTarget() {
  if (options_.target_update > 0) {
    if (gradient_steps_ % options_.target_update == 0) target_.CopyParametersFrom(online_);
  } else {
    target_.PolyakUpdate(online_, static_cast<Real>(options_.target_tau));
  }
}

void DqnAgent::Remember(const Experience& e) {
  replay_.Add(e);
  ++counts_[static_cast<size_t>(e.state) * mdp_.num_actions() + e.action];
}

double DqnAgent::TrainStep() {
  if (replay_.size() == 0) throw std::logic_error("dqn: TrainStep on an empty replay buffer");
  const int n = options_.batch_size;
  const int num_actions = mdp_.num_actions();
  replay_.Sample(n, rng_, &batch_);
  for (int i = 0; i < n; ++i) {
    const Experience& e = replay_[batch_[i]];
    x_.col(i) = features_.Of(e.state);
    // A terminal's next state is never bootstrapped from; any valid column will do.
    x_next_.col(i) = features_.Of(e.terminal ? e.state : e.next);
  }
  // Targets first: Predict keeps its own scratch, but the online network's Forward below must be
  // the last pass before Backward.
  const Matrix& next_target = target_.Predict(x_next_);
  const Matrix& next_online = options_.double_q ? online_.Predict(x_next_) : next_target;
  const Matrix& q = online_.Forward(x_);
  const Real gamma = static_cast<Real>(discount_);
  d_output_.setZero();
  double loss = 0.0;
  for (int i = 0; i < n; ++i) {
    const Experience& e = replay_[batch_[i]];
    Real y = e.reward;
    if (!e.terminal) {
      // Q^ of the next state: the target network's values, optimistic for unknown pairs.
      Real value[kMaxActions] = {};
      for (int a = 0; a < num_actions; ++a) {
        value[a] =
            Unknown(e.next, a) ? Optimistic(e.next, a, next_target(a, i)) : next_target(a, i);
      }
      Real bootstrap;
      if (options_.double_q) {
        // Eq. 27: the online network chooses, the target network evaluates.
        int best = 0;
        Real best_online =
            Unknown(e.next, 0) ? Optimistic(e.next, 0, next_online(0, i)) : next_online(0, i);
        for (int a = 1; a < num_actions; ++a) {
          const Real online =
              Unknown(e.next, a) ? Optimistic(e.next, a, next_online(a, i)) : next_online(a, i);
          if (online > best_online) {
            best = a;
            best_online = online;
          }
        }
        bootstrap = value[best];
      } else {
        // Eq. 23: the target network both chooses and evaluates.
        bootstrap = value[0];
        for (int a = 1; a < num_actions; ++a) bootstrap = std::max(bootstrap, value[a]);
      }
      y += gamma * bootstrap;
    }
    const double error = static_cast<double>(q(e.action, i)) - static_cast<double>(y);
    loss += loss_.Value(error);
    d_output_(e.action, i) = static_cast<Real>(loss_.Derivative(error) / n);
  }
  loss /= n;
  online_.Backward(d_output_);
  nn::ClipGradientNorm(online_.gradients(), options_.max_grad_norm);
  optimizer_->Step(online_.parameters(), online_.gradients());
  optimizer_->ReportLoss(loss);
  ++gradient_steps_;
  UpdateTarget();
  if (options_.eval_tau > 0) average_.PolyakUpdate(online_, static_cast<Real>(options_.eval_tau));
  if (losses_.size() < kLossWindow) {
    losses_.push_back(loss);
  } else {
    losses_[loss_next_] = loss;
    loss_next_ = (loss_next_ + 1) % kLossWindow;
  }
  return loss;
}

EpisodeStats DqnAgent::TrainEpisode(long episode) {
  exploration_.BeginEpisode(episode);
  EpisodeStats stats;
  const int num_actions = mdp_.num_actions();
  double q[kMaxActions];
  int s = mdp_.start_state();
  for (long t = 0; t < max_steps_; ++t) {
    QValues(s, q);
    for (int b = 0; b < num_actions; ++b) {
      if (Unknown(s, b)) q[b] = Optimistic(s, b, static_cast<Real>(q[b]));
    }
    const int a = exploration_.Select(q, num_actions, rng_);
    const LatticeMdp::Transition& tr = mdp_.Step(s, a);
    const bool terminal = tr.outcome != LatticeMdp::kMoved;
    Remember({s, terminal ? s : tr.next, static_cast<float>(tr.reward), static_cast<uint8_t>(a),
              terminal});
    ++env_steps_;
    if (env_steps_ >= options_.warmup_steps) {
      for (update_credit_ += options_.updates_per_step; update_credit_ >= 1.0;
           update_credit_ -= 1.0) {
        TrainStep();
      }
    }
    stats.return_ += tr.reward;
    ++stats.steps;
    if (terminal) {
      stats.reached_goal = tr.outcome == LatticeMdp::kGoal;
      stats.collided = tr.outcome == LatticeMdp::kCollision;
      break;
    }
    s = tr.next;
  }
  return stats;
}

const Rollout& DqnAgent::GreedyRollout() {
  double q[kMaxActions];
  const int num_actions = mdp_.num_actions();
  const double tolerance = options_.greedy_tolerance;
  return roller_.Run([&](int s) {
    GreedyValues(s, q);
    const double best = q[ArgMax(q, num_actions)];
    int a = 0;
    while (q[a] < best - tolerance) ++a;  // the lowest index within the tolerance
    return a;
  });
}

double DqnAgent::Pretrain(int epochs, double goal, Clock::time_point deadline) {
  const std::vector<double>& q0 = initial_q_;
  // The states the robot can stand on: reachable from the start (with step k a fraction of the
  // valid lattice points), found by breadth-first search over the MDP's table.
  std::vector<int> states{mdp_.start_state()};
  std::vector<uint8_t> seen(mdp_.num_states(), 0);
  seen[mdp_.start_state()] = 1;
  for (size_t i = 0; i < states.size(); ++i) {
    for (int a = 0; a < mdp_.num_actions(); ++a) {
      const LatticeMdp::Transition& t = mdp_.Step(states[i], a);
      if (t.outcome == LatticeMdp::kMoved && !seen[t.next]) {
        seen[t.next] = 1;
        states.push_back(t.next);
      }
    }
  }
  const int num_actions = mdp_.num_actions();
  const Eigen::Index n = static_cast<Eigen::Index>(states.size());
  Matrix x(features_.size(), n), y(num_actions, n), grad;
  for (Eigen::Index i = 0; i < n; ++i) {
    x.col(i) = features_.Of(states[i]);
    for (int a = 0; a < num_actions; ++a) {
      y(a, i) = static_cast<Real>(q0[static_cast<size_t>(states[i]) * num_actions + a]);
    }
  }
  const nn::Loss mse({nn::LossOptions::Kind::kMse, 1.0});
  auto optimizer = nn::MakeOptimizer<Real>(online_.parameters().size(), options_.optimizer);
  double mean_squared = 0.0;
  for (int epoch = 0; epoch < epochs && Clock::now() < deadline; ++epoch) {
    // Loss::Mean is e^2 / 2 per element; MATLAB's mse (the paper's goal) is the mean of e^2.
    mean_squared = 2.0 * mse.Mean<Real>(online_.Forward(x), y, &grad);
    if (mean_squared < goal) break;
    online_.Backward(grad);
    optimizer->Step(online_.parameters(), online_.gradients());
    optimizer->ReportLoss(mean_squared);
  }
  target_.CopyParametersFrom(online_);
  average_.CopyParametersFrom(online_);
  return mean_squared;
}

}  // namespace planbench::learners
