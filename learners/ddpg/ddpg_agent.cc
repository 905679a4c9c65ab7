#include "learners/ddpg/ddpg_agent.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace planbench::learners {

std::string DdpgOptions::Validate() const {
  if (const std::string bad = env.Validate(); !bad.empty()) return bad;
  nn::MlpShape shape{1, hidden, 1};
  if (const std::string bad = shape.Validate(); !bad.empty()) return "hidden: " + bad;
  if (!(actor_learning_rate > 0)) return "actor_learning_rate must be > 0";
  if (!(critic_learning_rate > 0)) return "critic_learning_rate must be > 0";
  if (batch_size < 1) return "batch_size must be >= 1";
  if (buffer_size < batch_size) return "buffer_size must be >= batch_size";
  if (warmup_steps < 0) return "warmup_steps must be >= 0";
  if (!(updates_per_step >= 0)) return "updates_per_step must be >= 0";
  if (!(target_tau > 0 && target_tau <= 1)) return "target_tau must be in (0, 1]";
  if (!(target_noise >= 0) || !(target_noise_clip >= 0)) {
    return "target_noise and target_noise_clip must be >= 0";
  }
  if (policy_delay < 1) return "policy_delay must be >= 1";
  if (!(max_grad_norm >= 0)) return "max_grad_norm must be >= 0";
  if (const std::string bad = noise_sigma.Validate(); !bad.empty()) return "noise: " + bad;
  if (!(ou_theta > 0 && ou_theta <= 1)) return "ou_theta must be in (0, 1]";
  if (const std::string bad = convergence.Validate(); !bad.empty()) return bad;
  if (!save.empty() && !policy.empty()) {
    return "save and policy together: a loaded policy is not trained, so there is nothing new "
           "to save";
  }
  return "";
}

template <typename Scalar>
double ActorObjectiveGradient(nn::Mlp<Scalar>& actor, nn::Mlp<Scalar>& critic,
                              const Eigen::Ref<const nn::MatrixT<Scalar>>& states) {
  using Matrix = nn::MatrixT<Scalar>;
  const Eigen::Index n = states.cols(), obs = states.rows();
  const Eigen::Index acts = actor.shape().outputs;
  const Matrix action = actor.Forward(states).array().tanh().matrix();
  Matrix input(obs + acts, n);
  input.topRows(obs) = states;
  input.bottomRows(acts) = action;
  const Matrix& q = critic.Forward(input);
  const double objective = -static_cast<double>(q.sum()) / static_cast<double>(n);
  // dJ/dQ_j = -1/n; the critic turns it into dJ/d(input), whose last rows are dJ/da.
  Matrix d_input;
  critic.Backward(Matrix::Constant(1, n, Scalar(-1) / static_cast<Scalar>(n)), &d_input);
  // Through a = tanh(y): da/dy = 1 - a^2.
  const Matrix d_y =
      (d_input.bottomRows(acts).array() * (Scalar(1) - action.array().square())).matrix();
  actor.Backward(d_y);
  return objective;
}

template double ActorObjectiveGradient<float>(nn::Mlp<float>&, nn::Mlp<float>&,
                                              const Eigen::Ref<const nn::MatrixT<float>>&);
template double ActorObjectiveGradient<double>(nn::Mlp<double>&, nn::Mlp<double>&,
                                               const Eigen::Ref<const nn::MatrixT<double>>&);

namespace {
nn::OptimizerOptions AdamWith(double lr) {
  nn::OptimizerOptions o;
  o.learning_rate = lr;
  return o;
}
}  // namespace

DdpgAgent::DdpgAgent(DriveEnv& env, const DdpgOptions& options, uint64_t seed)
    : env_(&env),
      options_(options),
      obs_(env.observation_size()),
      rng_(seed),
      actor_({obs_, options.hidden, 2}),
      actor_target_({obs_, options.hidden, 2}),
      critic1_({obs_ + 2, options.hidden, 1}),
      critic1_target_({obs_ + 2, options.hidden, 1}),
      critic2_({obs_ + 2, options.hidden, 1}),
      critic2_target_({obs_ + 2, options.hidden, 1}),
      replay_(obs_, 2, options.buffer_size) {
  actor_.Initialize(rng_);
  critic1_.Initialize(rng_);
  critic2_.Initialize(rng_);
  // A small output layer keeps the first actions near the centre of tanh's range, where its
  // gradient is largest (Lillicrap et al. initialise the last layers to U(-3e-3, 3e-3)).
  const int last_in = options.hidden.empty() ? obs_ : options.hidden.back();
  actor_.parameters().tail(2L * last_in + 2) *= 0.01f;
  actor_target_.CopyParametersFrom(actor_);
  critic1_target_.CopyParametersFrom(critic1_);
  critic2_target_.CopyParametersFrom(critic2_);
  actor_opt_ =
      nn::MakeOptimizer<float>(actor_.parameters().size(), AdamWith(options.actor_learning_rate));
  critic1_opt_ = nn::MakeOptimizer<float>(critic1_.parameters().size(),
                                          AdamWith(options.critic_learning_rate));
  critic2_opt_ = nn::MakeOptimizer<float>(critic2_.parameters().size(),
                                          AdamWith(options.critic_learning_rate));
  obs_now_.resize(obs_);
  obs_next_.resize(obs_);
}

void DdpgAgent::set_env(DriveEnv& env) {
  if (env.observation_size() != obs_) {
    throw std::invalid_argument("DdpgAgent::set_env: an environment of another observation size");
  }
  env_ = &env;
}

double DdpgAgent::Gaussian() {
  // Box-Muller on the run's generator (portable, unlike std::normal_distribution).
  const double u1 = 1.0 - Uniform01(rng_), u2 = Uniform01(rng_);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * geometry::kPi * u2);
}

void DdpgAgent::ActWith(nn::Mlp<float>& actor, const float* obs, double action[2]) {
  const Matrix& y = actor.Predict(Eigen::Map<const Matrix>(obs, obs_, 1));
  action[0] = std::tanh(static_cast<double>(y(0, 0)));
  action[1] = std::tanh(static_cast<double>(y(1, 0)));
}

void DdpgAgent::Store(const float* obs, const double action[2], double reward, const float* next,
                      bool terminal) {
  replay_.Add(obs, action, reward, next, terminal);
}

void DdpgAgent::Update() {
  const int n = options_.batch_size;
  replay_.SampleBatch(n, rng_, &s_, &a_, &r_, &s2_, &term_);
  // Target: y = r + gamma (1 - terminal) Q'(s', a'), a' = tanh(actor'(s')) [+ clipped noise],
  // Q' the target critic, or the smaller of the two (TD3).
  s2a2_.resize(obs_ + 2, n);
  s2a2_.topRows(obs_) = s2_;
  s2a2_.bottomRows(2) = actor_target_.Predict(s2_).array().tanh().matrix();
  if (options_.target_smoothing && options_.target_noise > 0) {
    const double c = options_.target_noise_clip;
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < 2; ++k) {
        const double e = std::clamp(options_.target_noise * Gaussian(), -c, c);
        s2a2_(obs_ + k, j) =
            static_cast<float>(std::clamp(static_cast<double>(s2a2_(obs_ + k, j)) + e, -1.0, 1.0));
      }
    }
  }
  y_ = critic1_target_.Predict(s2a2_);
  if (options_.twin_critics) y_ = y_.cwiseMin(critic2_target_.Predict(s2a2_));
  const float gamma = static_cast<float>(options_.env.discount);
  for (int j = 0; j < n; ++j) y_(0, j) = r_[j] + gamma * (1.0f - term_[j]) * y_(0, j);

  sa_.resize(obs_ + 2, n);
  sa_.topRows(obs_) = s_;
  sa_.bottomRows(2) = a_;
  auto fit = [&](nn::Mlp<float>& critic, nn::Optimizer<float>& opt) {
    // Mean squared error e^2 / 2: dL/dQ_j = (Q_j - y_j) / n.
    d_ = (critic.Forward(sa_) - y_) / static_cast<float>(n);
    critic.Backward(d_);
    nn::ClipGradientNorm(critic.gradients(), options_.max_grad_norm);
    opt.Step(critic.parameters(), critic.gradients());
    return 0.5 * static_cast<double>(d_.squaredNorm()) * n;
  };
  critic_loss_ = fit(critic1_, *critic1_opt_);
  if (options_.twin_critics) fit(critic2_, *critic2_opt_);
  ++critic_updates_;
  ++gradient_steps_;
  if (critic_updates_ % options_.policy_delay != 0) return;
  ActorObjectiveGradient<float>(actor_, critic1_, s_);
  nn::ClipGradientNorm(actor_.gradients(), options_.max_grad_norm);
  actor_opt_->Step(actor_.parameters(), actor_.gradients());
  const float tau = static_cast<float>(options_.target_tau);
  actor_target_.PolyakUpdate(actor_, tau);
  critic1_target_.PolyakUpdate(critic1_, tau);
  if (options_.twin_critics) critic2_target_.PolyakUpdate(critic2_, tau);
}

DriveEpisode DdpgAgent::TrainEpisode(long episode, std::chrono::steady_clock::time_point deadline) {
  DriveEpisode stats;
  (void)episode;
  ou_[0] = ou_[1] = 0.0;
  env_->Reset();
  env_->Observe(obs_now_.data());
  while (true) {
    double action[2];
    if (env_steps_ < options_.warmup_steps) {
      action[0] = 2.0 * Uniform01(rng_) - 1.0;
      action[1] = 2.0 * Uniform01(rng_) - 1.0;
    } else {
      sigma_ = options_.noise_sigma.At(env_steps_ - options_.warmup_steps);
      Act(obs_now_.data(), action);
      for (int k = 0; k < 2; ++k) {
        double e;
        if (options_.noise == NoiseKind::kGaussian) {
          e = sigma_ * Gaussian();
        } else {
          // Discretised OU with unit step: x <- x - theta x + sigma N(0, 1).
          ou_[k] += -options_.ou_theta * ou_[k] + sigma_ * Gaussian();
          e = ou_[k];
        }
        action[k] = std::clamp(action[k] + e, -1.0, 1.0);
      }
    }
    const DriveStep step = env_->Step(action);
    ++env_steps_;
    ++stats.steps;
    stats.return_ += step.reward;
    env_->Observe(obs_next_.data());
    Store(obs_now_.data(), action, step.reward, obs_next_.data(), step.terminal());
    if (env_steps_ >= options_.warmup_steps && replay_.size() >= options_.batch_size) {
      update_credit_ += options_.updates_per_step;
      while (update_credit_ >= 1.0) {
        Update();
        update_credit_ -= 1.0;
      }
    }
    if (step.done()) {
      stats.reached_goal = step.outcome == DriveOutcome::kGoal;
      stats.collided = step.outcome == DriveOutcome::kCollision;
      break;
    }
    if ((stats.steps & 15) == 0 && std::chrono::steady_clock::now() > deadline) break;
    std::swap(obs_now_, obs_next_);
  }
  return stats;
}

DriveRollout DdpgAgent::Rollout() {
  DriveRollout r;
  env_->Reset();
  r.path.push_back(env_->pose());
  while (true) {
    env_->Observe(obs_now_.data());
    double action[2];
    ActForEvaluation(obs_now_.data(), action);
    const DriveStep step = env_->Step(action, &r.path);
    ++r.steps;
    r.return_ += step.reward;
    if (step.done()) {
      r.reached_goal = step.outcome == DriveOutcome::kGoal;
      r.collided = step.outcome == DriveOutcome::kCollision;
      break;
    }
  }
  r.end = env_->pose();
  for (size_t i = 1; i < r.path.size(); ++i)
    r.length += geometry::Distance(r.path[i - 1], r.path[i]);
  return r;
}

void DdpgAgent::LoadParameters(const Vector& actor, const Vector& critic1, const Vector& critic2) {
  actor_.parameters() = actor;
  critic1_.parameters() = critic1;
  critic2_.parameters() = critic2;
  actor_target_.CopyParametersFrom(actor_);
  critic1_target_.CopyParametersFrom(critic1_);
  critic2_target_.CopyParametersFrom(critic2_);
}

}  // namespace planbench::learners
