#include <algorithm>
#include <set>

#include "results/paper.h"
#include "results/report/sections.h"

namespace planbench::results::report {

namespace {

/// One agent's rows in the paper's tables: the labels `prefix` + the paper's row label
/// (q-learning: M1..M6; hrl-ddpg: hrl-M1..hrl-M6), under the column title `title`.
struct Agent {
  std::string prefix, title;
};

/// The columns of Tables 1 and 2: a record key and its title.
const std::vector<std::pair<const char*, const char*>>& PaperColumns() {
  static const std::vector<std::pair<const char*, const char*>> cols = {
      {"convergence_time_s", "convergence time, s"},
      {"convergence_episodes", "rounds"},
      {"path_length_lattice", "path length, lattice units"},
      {"total_corner_rad", "total corner, rad"}};
  return cols;
}

/// `first`, then per column of the paper's tables: the paper's value, `agent`'s, `beside`'s.
std::vector<std::string> PaperHeader(std::vector<std::string> first, const Agent& agent,
                                     const std::vector<Agent>& beside) {
  for (const auto& [key, title] : PaperColumns()) {
    first.push_back(std::string(title) + ": paper");
    first.push_back(agent.title);
    for (const auto& b : beside) first.push_back(b.title);
  }
  return first;
}

/// Appends per column the paper's value, the cell of `g` (`agent`'s runs; "not run" unless
/// `ran`) and of each agent of `beside` (its label: its prefix + `suffix`, on `scene`; "not
/// run" without runs there); one CSV row per column: `csv_first`, then `g`'s numbers.
void PaperCells(const ReportContext& ctx, const double (&paper_values)[4], const Group& g, bool ran,
                const std::string& scene, const std::string& suffix,
                const std::vector<Agent>& beside, const std::vector<std::string>& csv_first,
                std::vector<std::string>& row, Csv& csv) {
  for (size_t i = 0; i < PaperColumns().size(); ++i) {
    const char* key = PaperColumns()[i].first;
    const Summary s = Summarize(Values(g, key), ctx.options.stats);
    row.push_back(Fmt(paper_values[i]));
    row.push_back(ran ? Cell(s) : "not run");
    for (const auto& b : beside) {
      row.push_back(Cell(
          Summarize(Values(ctx.index.Find(scene, b.prefix + suffix), key), ctx.options.stats)));
    }
    std::vector<std::string> line = csv_first;
    line.insert(line.end(), {key, Num(paper_values[i]), Num(s.mean), Num(s.ci.low), Num(s.ci.high),
                             std::to_string(s.values), std::to_string(s.runs)});
    csv.Row(line);
  }
}

/// Table 1 on `scene`: per paper row, `agent`'s configuration, solved count and each column
/// beside the paper's value, then the same cell of every agent of `beside` (a label without
/// runs there: "not run"). One CSV row per paper row and column, for `agent` only.
void PaperTable1(ReportContext& ctx, const std::string& scene, const Agent& agent,
                 const std::vector<Agent>& beside, Csv& csv) {
  const auto header =
      PaperHeader({"row", "paper: states, actions, step, potential field", agent.title, "solved"},
                  agent, beside);
  std::vector<std::vector<std::string>> rows;
  for (const auto& p : paper::Table1()) {
    const std::string label = agent.prefix + p.label;
    const ConfigInfo* c = ctx.info.Config(label);
    const Group& g = ctx.index.Find(scene, label);
    std::vector<std::string> row = {label,
                                    std::string(p.states) + ", " + std::to_string(p.actions) +
                                        ", " + std::to_string(p.step) + ", " +
                                        (p.potential_field ? "yes" : "no"),
                                    c ? Settings(*c) : Absence(ctx.info, label),
                                    c ? SolvedCell(ctx.info, g, scene, label) : "-"};
    const double paper_values[] = {p.convergence_time_s, p.rounds, p.path_length, p.total_corner};
    PaperCells(ctx, paper_values, g, c != nullptr, scene, p.label, beside, {p.label, scene}, row,
               csv);
    rows.push_back(row);
  }
  ctx.md << Table(header, rows);
}

/// Table 2: the paper's M6 on each of its scenes, `agent`'s M6 and its M6-... variants beside
/// it, then the same cell of every agent of `beside` (its label with the same suffix).
void PaperTable2(ReportContext& ctx, const Agent& agent, const std::vector<Agent>& beside,
                 Csv& csv) {
  // The paper's row is M6; variants an experiment adds under "M6-..." labels (M6 with
  // another step, say) stand beside it, against the same paper values.
  const std::string base = agent.prefix + paper::kTable2Label;
  std::vector<std::string> labels = {base};
  for (const auto& c : ctx.info.configs) {
    if (c.label.rfind(base + "-", 0) == 0) labels.push_back(c.label);
  }
  if (labels.size() > 1) {
    ctx.md << "Rows labelled " << base << "-... are variants of " << base
           << " in this experiment, beside the paper's " << paper::kTable2Label << ".\n\n";
  }
  const auto header =
      PaperHeader({"scene", "label", "goal: paper", "ours", "solved"}, agent, beside);
  std::vector<std::vector<std::string>> rows;
  for (const auto& p : paper::Table2()) {
    for (const auto& label : labels) {
      const geometry::SceneSpec* s = ctx.info.Scene(p.scene);
      const Group& g = ctx.index.Find(p.scene, label);
      const bool ran = s && Planned(ctx.info, p.scene, label) > 0;
      if (!ran && label != base) continue;
      std::vector<std::string> row = {
          p.scene, label, "(" + std::to_string(p.goal_i) + ", " + std::to_string(p.goal_j) + ")",
          s ? LatticePoint(*s) : "scene not in this experiment",
          ran ? SolvedCell(ctx.info, g, p.scene, label) : "not run"};
      const double paper_values[] = {p.convergence_time_s, p.rounds, p.path_length, p.total_corner};
      PaperCells(ctx, paper_values, g, ran, p.scene, label.substr(agent.prefix.size()), beside,
                 {p.scene, label}, row, csv);
      rows.push_back(row);
    }
  }
  ctx.md << Table(header, rows);
}

}  // namespace

void PaperTables(ReportContext& ctx) {
  const std::string scene = Table1Scene(ctx.info), hrl_scene = HrlTable1Scene(ctx.info);
  const std::vector<std::string> header1 = {"row",          "scene",     "metric",
                                            "paper",        "ours_mean", "ours_ci_low",
                                            "ours_ci_high", "values",    "runs"};
  const std::vector<std::string> header2 = {"scene",        "label",     "metric",
                                            "paper",        "ours_mean", "ours_ci_low",
                                            "ours_ci_high", "values",    "runs"};
  Csv csv1(ctx.dir + "/table1.csv", header1), csv2(ctx.dir + "/table2.csv", header2);
  Csv hrl1(ctx.dir + "/table1_hrl.csv", header1), hrl2(ctx.dir + "/table2_hrl.csv", header2);
  if (scene.empty() && hrl_scene.empty()) {
    ctx.md << "## Tables 1 and 2 of the paper\n\nNot in this experiment: they need the q-learning "
              "configurations labelled M1..M6 (experiments/table1.yaml, table2.yaml). The same "
              "tables with hrl-ddpg, the paper's own agent, need its configurations labelled "
              "hrl-M1..hrl-M6 (experiments/table1-hrl.yaml, table2-hrl.yaml).\n\n";
    return;
  }
  const Agent q{"", "ours"};
  if (!scene.empty()) {
    ctx.md << "## Table 1: the paper beside ours, scene " << scene << "\n\n";
    ctx.md << "Paper: Yu, Su & Liao (2020), Table 1, each row the mean of 30 runs of its DDPG-HRL "
              "agent. Ours: mean [95% CI] of our q-learning runs with the row's label, under the "
              "row's conditions (hrl-ddpg's rows are in the table \"Table 1 with hrl-ddpg\" "
              "below); path length in lattice units. The paper's lengths below 38 cannot be "
              "reached from (1, 1) to (1, 39) (PAPER.md), so compare the trends between rows, not "
              "the absolute values.\n\n";
    PaperTable1(ctx, scene, q, {}, csv1);
    ctx.md << "## Table 2: the paper beside ours, " << paper::kTable2Label
           << " on three scenes\n\n";
    PaperTable2(ctx, q, {}, csv2);
  } else {
    ctx.md << "## Tables 1 and 2 with q-learning\n\nNot run: this experiment has no q-learning "
              "configurations labelled M1..M6 (experiments/table1.yaml, table2.yaml); the "
              "q-learning columns of the hrl-ddpg tables below say \"not run\".\n\n";
  }
  const Agent hrl{paper::kHrlPrefix, "hrl-ddpg"};
  const std::vector<Agent> beside = {{"", "q-learning"}};
  const std::string hrl_on = hrl_scene.empty() ? scene : hrl_scene;
  ctx.md << "## Table 1 with hrl-ddpg, the paper's agent: the paper beside ours, scene " << hrl_on
         << "\n\n";
  ctx.md
      << "The paper's Tables 1 and 2 are of its DDPG-HRL agent (\"DDPG based on neural networks "
         "and hierarchical RL\"), which is our hrl-ddpg: a high level that chooses lattice "
         "waypoints (options) under the row's conditions, and a low level that drives the "
         "robot to each (`low_level=ddpg`, the paper's reading: a goal-conditioned ddpg "
         "controller). Its rows are labelled hrl-M1..hrl-M6 (experiments/table1-hrl.yaml), "
         "each beside the paper's value and beside our q-learning row under the same conditions "
         "(M1..M6, the table above); mean [95% CI]. Its rounds and convergence time are the high "
         "level's (the common convergence rule on its waypoint sequence); its path length is "
         "that of the driven trajectory, in lattice units.\n\n";
  // The scripted low level is an ablation: a reader must not take its rows for the paper's.
  std::set<std::string> scripted;
  for (const auto& p : paper::Table1()) {
    const std::string label = paper::kHrlPrefix + std::string(p.label);
    if (ScriptedLowLevel(ctx.info, label)) scripted.insert(label);
  }
  if (!scripted.empty()) {
    ctx.md << "**Low level `scripted`** in ";
    for (auto it = scripted.begin(); it != scripted.end(); ++it)
      ctx.md << (it == scripted.begin() ? "" : ", ") << *it;
    ctx.md << ": a geometric turn-then-drive controller on exact arcs, the ablation baseline, "
              "not the paper's DDPG low level; these rows measure the high level alone.\n\n";
  }
  if (hrl_scene.empty()) {
    const bool skipped = std::any_of(ctx.info.missing.begin(), ctx.info.missing.end(),
                                     [](const MissingConfig& m) { return m.method == "hrl-ddpg"; });
    ctx.md << "hrl-ddpg's rows did not run in this experiment ("
           << (skipped ? "asked for, but hrl-ddpg is not in this build"
                       : "`planbench run experiments/table1-hrl.yaml` runs them")
           << "): its columns say \"not run\".\n\n";
  }
  PaperTable1(ctx, hrl_on, hrl, beside, hrl1);
  ctx.md << "## Table 2 with hrl-ddpg: the paper beside ours, " << paper::kHrlPrefix
         << paper::kTable2Label << " on three scenes\n\n";
  ctx.md << "hrl-ddpg's " << paper::kHrlPrefix << paper::kTable2Label
         << " (experiments/table2-hrl.yaml) beside the paper's " << paper::kTable2Label
         << " and our q-learning's " << paper::kTable2Label << ".\n\n";
  PaperTable2(ctx, hrl, beside, hrl2);
}

}  // namespace planbench::results::report
