// Values transcribed from Yu, Su & Liao (2020), doi:10.3389/fnbot.2020.00063: Table 1, Table 2
// and the text on Figures 8-9 (see shared/PAPER.md and shared/seed/paper.txt). Derived values
// are marked and computed in the comments from the percentages the paper states.
#include "results/paper.h"

#include <algorithm>
#include <deque>
#include <string>

namespace planbench::results::paper {

const std::vector<Table1Row>& Table1() {
  static const std::vector<Table1Row> rows = {
      {"M1", "40x40", 4, 1, false, 1.9254, 682.6, 38.1, 21.677},
      {"M2", "40x40", 8, 1, false, 2.7139, 629.7, 32.7, 10.210},
      {"M3", "40x40", 8, 3, false, 0.8515, 274.6, 34.3, 5.655},
      {"M4", "40x40x8", 4, 3, false, 1.4259, 340.1, 32.8, 4.616},
      {"M5", "40x40", 4, 1, true, 0.9848, 559.8, 38.0, 21.834},
      {"M6", "40x40x8", 4, 3, true, 0.1735, 155.3, 32.1, 4.555},
  };
  return rows;
}

const std::vector<Table2Row>& Table2() {
  static const std::vector<Table2Row> rows = {
      {"P1", 1, 39, 0.1615, 144.5, 32.1, 4.869},
      {"P2", 1, 39, 0.1468, 147.0, 31.6, 4.712},
      {"P3", 39, 39, 0.1724, 147.4, 31.8, 4.641},
  };
  return rows;
}

const std::vector<Learner>& Learners() {
  // The paper's "DDPG" in Figures 8-9 is its winner, "DDPG based on neural networks and
  // hierarchical RL": our hrl-ddpg. Our flat ddpg (wheel speeds from the start to the goal, no
  // high level) is not in the paper; it stands beside hrl-ddpg to show what the high level adds.
  static const std::vector<Learner> learners = {
      {"Q-learning", "q-learning"},
      {"DQN", "dqn"},
      {"PDQN", "pdqn"},
      {"A3C", "a3c"},
      {"DDQN", "ddqn"},
      {"not in the paper: flat DDPG", "ddpg"},
      {"DDPG (HRL)", "hrl-ddpg"},
  };
  return learners;
}

const std::vector<LearnerValue>& LearnerValues() {
  static const std::vector<LearnerValue> values = {
      {"q-learning", "planning_time_s", 78.35, false},
      {"hrl-ddpg", "planning_time_s", 40.7, false},
      {"hrl-ddpg", "path_steps", 63.0, false},
      {"dqn", "path_steps", 63.0 / (1.0 - 0.2025), true},   // "20.25% better than DQN"
      {"ddqn", "path_steps", 63.0 / (1.0 - 0.0869), true},  // "8.69% better than DDQN"
      {"hrl-ddpg", "convergence_time_s", 1.34, false},
      {"ddqn", "convergence_time_s", 1.34 / (1.0 - 0.5552), true},  // "55.52% faster than DDQN"
      // "DDQN 94.44% faster than Q-learning"
      {"q-learning", "convergence_time_s", 1.34 / (1.0 - 0.5552) / (1.0 - 0.9444), true},
  };
  return values;
}

const std::vector<Claim>& FigureComparisons() {
  static const std::vector<Claim> claims = {
      {"F8a",
       "planning time: DDPG (HRL) 40.7 s against Q-learning 78.35 s",
       {{"q-learning", "hrl-ddpg", "planning_time_s", -1, (40.7 - 78.35) / 78.35}}},
      {"F8b",
       "planning time: PDQN is the fastest learner",
       {{"q-learning", "pdqn", "planning_time_s", -1, std::nullopt},
        {"dqn", "pdqn", "planning_time_s", -1, std::nullopt},
        {"a3c", "pdqn", "planning_time_s", -1, std::nullopt},
        {"ddqn", "pdqn", "planning_time_s", -1, std::nullopt},
        {"hrl-ddpg", "pdqn", "planning_time_s", -1, std::nullopt}}},
      {"F8c",
       "path steps: DDPG (HRL) 20.25% fewer than DQN",
       {{"dqn", "hrl-ddpg", "path_steps", -1, -0.2025}}},
      {"F8d",
       "path steps: DDPG (HRL) 8.69% fewer than DDQN",
       {{"ddqn", "hrl-ddpg", "path_steps", -1, -0.0869}}},
      {"F9a",
       "convergence time: DDPG (HRL) 55.52% shorter than DDQN",
       {{"ddqn", "hrl-ddpg", "convergence_time_s", -1, -0.5552}}},
      {"F9b",
       "convergence time: DDQN 94.44% shorter than Q-learning",
       {{"q-learning", "ddqn", "convergence_time_s", -1, -0.9444}}},
      // Rewards are negative: "41.5% better" means 41.5% less negative, a relative change of
      // +41.5% of the mean against |mean|.
      {"F9c",
       "cumulative reward: DDPG (HRL) 41.5% better than DDQN",
       {{"ddqn", "hrl-ddpg", "cumulative_reward", +1, 0.415}}},
      {"F9d",
       "cumulative reward: A3C 29.64% better than Q-learning",
       {{"q-learning", "a3c", "cumulative_reward", +1, 0.2964}}},
  };
  return claims;
}

const std::vector<Claim>& DirectionalClaims() {
  static const std::vector<Claim> claims = {
      {"1",
       "8 actions instead of 4 lower the total corner (M2 vs M1: -53%)",
       {{"M1", "M2", "total_corner_rad", -1, (10.210 - 21.677) / 21.677}}},
      {"2",
       "Action step 3 instead of 1 cuts convergence rounds (M3 vs M2: -56%)",
       {{"M2", "M3", "convergence_episodes", -1, (274.6 - 629.7) / 629.7}}},
      {"3",
       "Heading in the state (40x40x8) lowers the total corner (M4 vs M3: -18%)",
       {{"M3", "M4", "total_corner_rad", -1, (4.616 - 5.655) / 5.655}}},
      {"4",
       "The potential field cuts convergence time (M5 vs M1: -49%)",
       {{"M1", "M5", "convergence_time_s", -1, (0.9848 - 1.9254) / 1.9254}}},
      {"5",
       "All together (M6) cut convergence time by 91% and total corner by 79% vs M1",
       {{"M1", "M6", "convergence_time_s", -1, (0.1735 - 1.9254) / 1.9254},
        {"M1", "M6", "total_corner_rad", -1, (4.555 - 21.677) / 21.677}}},
      {"6",
       "Learned agents: DDPG-HRL < DDQN < DQN < Q-learning in convergence time and path steps",
       {{"ddqn", "hrl-ddpg", "convergence_time_s", -1, -0.5552},
        {"dqn", "ddqn", "convergence_time_s", -1, std::nullopt},
        {"q-learning", "dqn", "convergence_time_s", -1, std::nullopt},
        {"ddqn", "hrl-ddpg", "path_steps", -1, -0.0869},
        {"dqn", "ddqn", "path_steps", -1, (1.0 - 0.2025) / (1.0 - 0.0869) - 1.0},
        {"q-learning", "dqn", "path_steps", -1, std::nullopt}}},
  };
  return claims;
}

const std::vector<Claim>& HrlTable1Claims() {
  // Built once from DirectionalClaims(), so that the two sets cannot drift apart; the deque
  // keeps the prefixed names where the claims' const char* point.
  static std::deque<std::string> names;
  static const std::vector<Claim> claims = [] {
    auto is_row = [](const char* label) {
      return std::any_of(Table1().begin(), Table1().end(),
                         [&](const Table1Row& r) { return std::string(label) == r.label; });
    };
    auto keep = [](const std::string& s) { return names.emplace_back(s).c_str(); };
    std::vector<Claim> out;
    for (const Claim& c : DirectionalClaims()) {
      if (!std::all_of(c.tests.begin(), c.tests.end(),
                       [&](const Test& t) { return is_row(t.base) && is_row(t.other); }))
        continue;
      Claim h{keep(std::string(c.id) + " (hrl-ddpg)"), c.text, c.tests};
      for (Test& t : h.tests) {
        t.base = keep(kHrlPrefix + std::string(t.base));
        t.other = keep(kHrlPrefix + std::string(t.other));
      }
      out.push_back(h);
    }
    return out;
  }();
  return claims;
}

}  // namespace planbench::results::paper
