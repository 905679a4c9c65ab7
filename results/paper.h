#pragma once
/// The numbers and claims of the paper this suite reproduces, as data for the report:
/// J. Yu, Y. Su, Y. Liao, "The Path Planning of Mobile Robot by Neural Networks and Hierarchical
/// Reinforcement Learning", Frontiers in Neurorobotics 14:63 (2020), doi:10.3389/fnbot.2020.00063
/// (Table 1, Table 2, the text on Figures 8-9, and the directional claims listed in
/// shared/PAPER.md). Nothing here is ever compared as if it were our measurement: the report
/// prints these values beside ours.

#include <optional>
#include <string>
#include <vector>

namespace planbench::results::paper {

/// One row of Table 1 ("the winner under conditions", the mean of 30 runs on one scene).
struct Table1Row {
  const char* label;  ///< M1..M6, the experiment labels of our q-learning configurations
  const char* states;
  int actions;
  int step;
  bool potential_field;
  double convergence_time_s;
  double rounds;        ///< "convergence rounds", our convergence_episodes
  double path_length;   ///< lattice units (the values fit 5 px steps, see PAPER.md)
  double total_corner;  ///< rad
};
const std::vector<Table1Row>& Table1();

/// One row of Table 2 (M6's conditions on the three scenes).
struct Table2Row {
  const char* scene;
  int goal_i, goal_j;  ///< goal as a lattice point
  double convergence_time_s;
  double rounds;
  double path_length;
  double total_corner;
};
const std::vector<Table2Row>& Table2();
/// The label whose runs Table 2 compares on each scene.
inline constexpr const char* kTable2Label = "M6";
/// The paper's tables are of its DDPG-HRL agent: our hrl-ddpg runs their rows under the
/// labels "hrl-" + the row's label (hrl-M1..hrl-M6, experiments/table1-hrl.yaml, table2-hrl.yaml),
/// beside q-learning's M1..M6.
inline constexpr const char* kHrlPrefix = "hrl-";

/// The paper's learners (Figures 8-9) and the labels our experiments give them.
struct Learner {
  const char* paper_name;  ///< as the paper writes it
  const char* label;       ///< our label (the method name)
};
const std::vector<Learner>& Learners();

/// A value the paper states about one learner in the text on Figures 8-9.
struct LearnerValue {
  const char* label;
  const char* metric;  ///< run-record key
  double value;
  bool derived;  ///< computed from a stated percentage, not printed in the paper
};
const std::vector<LearnerValue>& LearnerValues();

/// One test of a directional statement: `other` against `base` on `metric`, expecting the
/// relative change of the means, (other - base) / |base|, to have the sign of `expected_sign`.
struct Test {
  const char* base;
  const char* other;
  const char* metric;
  int expected_sign;                   ///< -1: other lower than base; +1: other higher
  std::optional<double> paper_change;  ///< the paper's relative change, when it gives one
};

/// A statement of the text on Figures 8-9, or a directional claim of PAPER.md; it holds when
/// every one of its tests holds.
struct Claim {
  const char* id;
  const char* text;
  std::vector<Test> tests;
};
/// The statements of the text on Figures 8-9 (pairwise comparisons of learners).
const std::vector<Claim>& FigureComparisons();
/// The six directional claims of PAPER.md; 1-5 on the Table 1 labels, 6 on the learners.
const std::vector<Claim>& DirectionalClaims();
/// Claims 1-5 once more on hrl-ddpg's Table 1 (the agent the paper makes them for): the tests
/// of DirectionalClaims() on Table 1 labels with kHrlPrefix before each label, the id
/// "N (hrl-ddpg)".
const std::vector<Claim>& HrlTable1Claims();

}  // namespace planbench::results::paper
