#include "learners/env/lattice_mdp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>

namespace planbench::learners {
namespace {

// Absolute action sets: indices into the Lattice's compass directions.
constexpr int kAbsolute4[4] = {0, 2, 4, 6};
// Relative action sets: heading offsets in 45-degree units (forward, left, right, ..., reverse).
constexpr int kRelative4[4] = {0, 1, -1, 4};
constexpr int kRelative8[8] = {0, 1, -1, 2, -2, 3, -3, 4};

bool Finite(double v) { return std::isfinite(v); }

const LatticeMdpOptions& Checked(const LatticeMdpOptions& options) {
  const std::string bad = options.Validate();
  if (!bad.empty()) throw std::invalid_argument("lattice MDP: " + bad);
  return options;
}

// The field at each valid cell's intended move in each direction, whether or not it collides
// (the field knows the map only through its repulsive term): the attractive term at the intended
// landing point, the repulsive term at its worst along the move's unit points (walked until the
// goal region, as Lattice::Move does). Indexed cell * kDirections + direction.
std::vector<double> IntendedMoveField(const maps::Lattice& lattice, const PotentialField& field,
                                      int step, const geometry::Problem& problem) {
  const int cells = lattice.num_cells();
  const double spacing = lattice.spacing();
  std::vector<double> intended_u(static_cast<size_t>(cells) * maps::Lattice::kDirections, 0.0);
  for (int c = 0; c < cells; ++c) {
    if (!lattice.IsState(c)) continue;
    const auto p0 = lattice.Point(c);
    for (int d = 0; d < maps::Lattice::kDirections; ++d) {
      geometry::Vec2 p = p0;
      double repulsive = 0.0;
      for (int m = 1; m <= step; ++m) {
        p = {p0.x + m * spacing * maps::Lattice::kDx[d],
             p0.y + m * spacing * maps::Lattice::kDy[d]};
        repulsive = std::max(repulsive, field.Repulsive(p));
        if (geometry::Distance(p, problem.goal) <= problem.goal_tolerance) break;
      }
      intended_u[static_cast<size_t>(c) * maps::Lattice::kDirections + d] =
          field.Attractive(p) + repulsive;
    }
  }
  return intended_u;
}

// Adds the base reward of a move (Eq. 16 progress, Eq. 17 discrete rank, or none) to *r, given
// its progress and the best and worst progress of the state's actions.
void AddBaseReward(const RewardOptions& rw, bool blocked, double progress, double best,
                   double worst, double* r) {
  switch (rw.base) {
    case BaseReward::kSparse:
      break;
    case BaseReward::kProgress:
      if (!blocked) *r += rw.progress_gain * progress;
      break;
    case BaseReward::kDiscrete: {
      // Ties share the rank; a state whose actions all progress alike gets no signal.
      constexpr double kTie = 1e-9;
      if (best - worst > kTie) {
        if (progress >= best - kTie)
          *r += rw.discrete_gain;
        else if (progress <= worst + kTie)
          *r -= rw.discrete_gain;
      }
      break;
    }
  }
}

}  // namespace

const char* ToString(BaseReward reward) {
  switch (reward) {
    case BaseReward::kSparse:
      return "sparse";
    case BaseReward::kDiscrete:
      return "discrete";
    case BaseReward::kProgress:
      return "progress";
  }
  return "?";
}

std::string RewardOptions::Validate() const {
  if (!Finite(progress_gain)) return "progress_gain must be finite";
  if (!Finite(discrete_gain)) return "discrete_gain must be finite";
  if (!Finite(goal_reward)) return "goal_reward must be finite";
  if (!Finite(collision_penalty)) return "collision_penalty must be finite";
  if (!Finite(step_cost)) return "step_cost must be finite";
  if (!Finite(distance_cost)) return "distance_cost must be finite";
  return "";
}

std::string LatticeMdpOptions::Validate() const {
  if (actions != 4 && actions != 8) return "actions must be 4 or 8";
  if (headings != 1 && headings != 8) return "headings must be 1 or 8";
  if (step < 1) return "step must be >= 1";
  if (!(discount >= 0.0 && discount <= 1.0)) return "discount must be in [0, 1]";
  if (!Finite(field_reward_gain)) return "field_reward_gain must be finite";
  if (!Finite(shaping_gain)) return "shaping_gain must be finite";
  if (!Finite(init_gain)) return "init_gain must be finite";
  if (!Finite(q_init)) return "q_init must be finite";
  std::string bad = reward.Validate();
  if (!bad.empty()) return bad;
  bad = field.Validate();
  if (!bad.empty()) return "field: " + bad;
  return "";
}

LatticeMdp::LatticeMdp(const geometry::Problem& problem, LatticeMdpOptions options)
    : options_(Checked(options)),
      lattice_(problem, maps::LatticeOptions{options.step}),
      field_(problem, options.field),
      num_actions_(options.actions),
      num_states_(lattice_.num_cells() * options.headings) {
  BuildTables(problem);
}

int LatticeMdp::NextHeading(int state, int action) const {
  if (options_.headings == 1) return 0;
  const int offset = num_actions_ == 4 ? kRelative4[action] : kRelative8[action];
  return (Heading(state) + offset + 8) % 8;
}

int LatticeMdp::MoveDirection(int state, int action) const {
  if (options_.headings == 1) return num_actions_ == 4 ? kAbsolute4[action] : action;
  return NextHeading(state, action);
}

geometry::Pose2 LatticeMdp::StatePose(int state) const {
  const auto p = lattice_.Point(Cell(state));
  const double theta =
      options_.headings == 8 ? geometry::WrapAngle(Heading(state) * geometry::kPi / 4) : 0.0;
  return {p.x, p.y, theta};
}

double LatticeMdp::Potential(int state) const { return cell_potential_[Cell(state)]; }

std::vector<double> LatticeMdp::InitialQ() const { return init_q_; }

bool LatticeMdp::GoalReachable() const { return ShortestMoves() >= 0; }

int LatticeMdp::ShortestMoves() const {
  if (start_state_ < 0) return -1;
  if (IsGoal(start_state_)) return 0;
  std::vector<int> depth(num_states_, -1);
  std::queue<int> frontier;
  depth[start_state_] = 0;
  frontier.push(start_state_);
  while (!frontier.empty()) {
    const int s = frontier.front();
    frontier.pop();
    for (int a = 0; a < num_actions_; ++a) {
      const Transition& t = Step(s, a);
      if (t.outcome == kCollision || depth[t.next] >= 0) continue;
      if (t.outcome == kGoal) return depth[s] + 1;
      depth[t.next] = depth[s] + 1;
      frontier.push(t.next);
    }
  }
  return -1;
}

void LatticeMdp::BuildTables(const geometry::Problem& problem) {
  const int cells = lattice_.num_cells();
  const int H = options_.headings;
  const int A = num_actions_;
  const double spacing = lattice_.spacing();
  const RewardOptions& rw = options_.reward;
  const FieldUse& use = options_.field_use;

  // The field at every valid lattice point (World::Clearance is a distance query: do it once).
  cell_potential_.assign(cells, 0.0);
  std::vector<double> goal_distance(cells, 0.0);
  for (int c = 0; c < cells; ++c) {
    if (!lattice_.IsState(c)) continue;
    goal_distance[c] = geometry::Distance(lattice_.Point(c), problem.goal) / spacing;
    cell_potential_[c] = field_.U(lattice_.Point(c));
  }

  if (lattice_.start_cell() >= 0) {
    int h0 = 0;
    if (H == 8) {
      h0 = static_cast<int>(std::lround(problem.start.theta / (geometry::kPi / 4)));
      h0 = ((h0 % 8) + 8) % 8;
    }
    start_state_ = State(lattice_.start_cell(), h0);
  }

  table_.assign(static_cast<size_t>(num_states_) * A,
                Transition{-rw.step_cost - rw.collision_penalty, -1, kCollision});
  init_q_.assign(static_cast<size_t>(num_states_) * A, options_.q_init);
  const double kWorst = -std::numeric_limits<double>::infinity();
  std::vector<double> progress(A);
  std::vector<int32_t> landing(A);

  // Field-seeded initial values look at the intended move, whether or not it collides.
  const std::vector<double> intended_u =
      use.init ? IntendedMoveField(lattice_, field_, options_.step, problem)
               : std::vector<double>{};
  // Progress and distance are measured in longest moves, one scale for every action set: with
  // progress_gain <= distance_cost the Euclidean progress never promises more than the moves
  // still to make cost, so zero initial Q-values stay optimistic.
  const bool diagonal = num_actions_ == 8 || H == 8;
  const double move_length = options_.step * (diagonal ? std::sqrt(2.0) : 1.0);

  for (int c = 0; c < cells; ++c) {
    if (!lattice_.IsState(c)) continue;
    for (int h = 0; h < H; ++h) {
      const int s = State(c, h);
      double best = kWorst, worst = std::numeric_limits<double>::infinity();
      for (int a = 0; a < A; ++a) {
        const int dir = MoveDirection(s, a);
        landing[a] = lattice_.Move(c, dir);
        progress[a] = landing[a] == maps::Lattice::kBlocked
                          ? kWorst
                          : (goal_distance[c] - goal_distance[landing[a]]) / move_length;
        best = std::max(best, progress[a]);
        worst = std::min(worst, progress[a]);
        if (use.init) {
          init_q_[static_cast<size_t>(s) * A + a] =
              options_.q_init -
              options_.init_gain *
                  intended_u[static_cast<size_t>(c) * maps::Lattice::kDirections + dir];
        }
      }
      const double phi_s = -options_.shaping_gain * cell_potential_[c];
      for (int a = 0; a < A; ++a) {
        Transition t{0.0, -1, kCollision};
        const bool blocked = landing[a] == maps::Lattice::kBlocked;
        const int next_cell = blocked ? c : landing[a];
        if (!blocked) {
          t.next = State(next_cell, NextHeading(s, a));
          t.outcome = lattice_.IsGoal(next_cell) ? kGoal : kMoved;
        }
        // The distance moved (a move through the goal stops there; a colliding move is charged
        // its intended length), in longest moves.
        const int dir = MoveDirection(s, a);
        const int units = blocked ? options_.step
                                  : std::max(std::abs(lattice_.I(next_cell) - lattice_.I(c)),
                                             std::abs(lattice_.J(next_cell) - lattice_.J(c)));
        const double length =
            units *
            (maps::Lattice::kDx[dir] != 0 && maps::Lattice::kDy[dir] != 0 ? std::sqrt(2.0) : 1.0);
        double r = -rw.step_cost - rw.distance_cost * length / move_length;
        if (t.outcome == kGoal) r += rw.goal_reward;
        if (t.outcome == kCollision) r -= rw.collision_penalty;
        AddBaseReward(rw, blocked, progress[a], best, worst, &r);
        if (use.reward) r += options_.field_reward_gain * cell_potential_[next_cell];
        if (use.shaping) {
          // Terminal states have Phi = 0, which keeps shaping policy-invariant in episodic tasks.
          const double phi_next =
              t.outcome == kMoved ? -options_.shaping_gain * cell_potential_[next_cell] : 0.0;
          r += options_.discount * phi_next - phi_s;
        }
        t.reward = r;
        table_[static_cast<size_t>(s) * A + a] = t;
      }
    }
  }
}

}  // namespace planbench::learners
