#include "results/paper.h"
#include "results/report/sections.h"
#include "results/report_claims.h"

namespace planbench::results::report {

namespace {

/// What path steps and convergence mean for each family of the learner table, with the
/// medians of the extra keys that say the rest (control steps, the controller's training).
void LearnerNotes(ReportContext& ctx, const std::string& scene) {
  auto median_extra = [&](const std::string& label, const std::string& key) {
    std::vector<double> v;
    for (const Run* r : ctx.index.Find(scene, label)) {
      const auto it = r->extra.find(key);
      if (it != r->extra.end()) v.push_back(it->second);
    }
    return v.empty() ? std::string()
                     : " (here: median " + Fmt(Median(v)) + " over " + std::to_string(v.size()) +
                           " runs)";
  };
  ctx.md
      << "What the columns count differs by family. `path_steps`: for the lattice learners "
         "(q-learning, dqn, ddqn, pdqn, a3c) the lattice moves of the greedy path; for "
         "hrl-ddpg the high level's decisions (options, one waypoint each) of the returned "
         "rollout, its control steps in `extra.control_steps`"
      << median_extra("hrl-ddpg", "control_steps")
      << "; for ddpg the points of its driven trajectory (at most 1 world unit apart), its "
         "control steps in `extra.rollout_steps`"
      << median_extra("ddpg", "rollout_steps")
      << ". hrl-ddpg's convergence (time and episodes) is its high level's, the common rule on "
         "the waypoint sequence; when a trained controller was loaded (the default, "
         "`controller=builtin`, or a file) it excludes the controller's training, which "
         "happened before the run (`extra.controller_train_s` is then 0), while "
         "`controller=train` trains one in the run, and its planning and convergence times "
         "(both counted from the query) include that training, `extra.controller_train_s`"
      << median_extra("hrl-ddpg", "controller_train_s")
      << " (`low_level=scripted` has no controller to train)."
      << (ScriptedLowLevel(ctx.info, "hrl-ddpg")
              ? " Here hrl-ddpg ran with `low_level=scripted`, the turn-then-drive ablation, not "
                "the paper's DDPG low level."
              : "")
      << " ddpg is our flat continuous "
         "learner (wheel speeds from start to goal, no high "
         "level): it is not the paper's DDPG-HRL, which is hrl-ddpg, and the paper's values "
         "are not set beside it. Its convergence is the continuous form of the common rule: "
         "K consecutive noise-free rollouts (every `eval_interval` episodes) reach the goal "
         "with lengths within `convergence_tolerance` (learners/README.md).\n\n";
}

}  // namespace

void LearnerComparison(ReportContext& ctx) {
  const std::string scene = LearnerScene(ctx.info);
  Csv csv(ctx.dir + "/learners.csv",
          {"learner", "label", "scene", "metric", "paper", "paper_derived", "ours_mean",
           "ours_ci_low", "ours_ci_high", "values", "runs"});
  ctx.md << "## Figures 8-9: the learners compared";
  if (!scene.empty()) ctx.md << ", scene " << scene;
  ctx.md << "\n\n";
  if (scene.empty()) {
    ctx.md << "No learner of the paper's comparison (";
    for (const auto& l : paper::Learners())
      ctx.md << l.label << (&l == &paper::Learners().back() ? "" : ", ");
    ctx.md << ") ran in this experiment under its own label on a static scene (a drive among "
              "moving obstacles is compared in the Moving obstacles section), so this section "
              "compares nothing.";
    // A learner that ran only under other labels (q-learning as Table 1's M1..M6) is not
    // in this comparison, which reads the label that is the method's name.
    for (const auto& l : paper::Learners()) {
      std::vector<std::string> as;
      for (const auto& c : ctx.info.configs) {
        if (c.method == l.label && c.label != l.label) as.push_back(c.label);
      }
      if (as.empty()) continue;
      ctx.md << " " << l.label << " ran only as ";
      for (size_t i = 0; i < as.size(); ++i) ctx.md << (i ? ", " : "") << as[i];
      ctx.md << " (other configurations); give it a configuration labelled `" << l.label
             << "` to compare it here.";
    }
    ctx.md << "\n\n";
  }
  const std::vector<std::string> keys = {"planning_time_s", "path_steps", "convergence_time_s",
                                         "cumulative_reward"};
  std::vector<std::string> header = {"learner (paper)", "label", "solved"};
  for (const auto& k : keys) {
    header.push_back(MetricTitle(Metric(k)) + ": paper");
    header.push_back("ours");
  }
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> absent;
  for (const auto& l : paper::Learners()) {
    const bool ran =
        !scene.empty() && ctx.info.Config(l.label) && Planned(ctx.info, scene, l.label) > 0;
    if (!ran) absent.push_back(std::string(l.label) + " (" + Absence(ctx.info, l.label) + ")");
    const Group& g = ctx.index.Find(scene, l.label);
    std::vector<std::string> row = {l.paper_name, l.label,
                                    ran ? SolvedCell(ctx.info, g, scene, l.label) : "not run"};
    for (const auto& k : keys) {
      std::string paper_cell = "-";
      const paper::LearnerValue* pv = nullptr;
      for (const auto& v : paper::LearnerValues()) {
        if (v.label == std::string(l.label) && v.metric == k) pv = &v;
      }
      if (pv) paper_cell = (pv->derived ? "~" : "") + Fmt(pv->value);
      const Summary s = Summarize(Values(g, k), ctx.options.stats);
      row.push_back(paper_cell);
      row.push_back(ran ? Cell(s) : "not run");
      csv.Row({l.paper_name, l.label, scene, k, pv ? Num(pv->value) : "",
               pv ? (pv->derived ? "1" : "0") : "", Num(s.mean), Num(s.ci.low), Num(s.ci.high),
               std::to_string(s.values), std::to_string(s.runs)});
    }
    rows.push_back(row);
  }
  ctx.md << Table(header, rows);
  ctx.md << "Paper values read from the text on Figures 8-9; ~ marks a value derived from a "
            "stated "
            "percentage. PDQN is stated to be the fastest without a value.\n\n";
  LearnerNotes(ctx, scene);
  if (!absent.empty()) {
    ctx.md << "Missing from this comparison: ";
    for (size_t i = 0; i < absent.size(); ++i) ctx.md << (i ? "; " : "") << absent[i];
    ctx.md << ".\n\n";
  }
  header = TestHeader();
  header.insert(header.begin(), "statement");
  rows.clear();
  for (const auto& claim : paper::FigureComparisons()) {
    std::vector<TestResult> results;
    for (const auto& pt : claim.tests) {
      results.push_back(EvaluateTest(pt.base, pt.other, pt.metric, pt.expected_sign, scene,
                                     ctx.runs, ctx.info, ctx.options));
      auto row = TestRow(results.back(), pt);
      row.insert(row.begin(), std::string(claim.id) + ": " + claim.text);
      rows.push_back(row);
    }
    ClaimCsvRows(ctx.claims_csv, claim, results);
  }
  ctx.md << Table(header, rows);
}

}  // namespace planbench::results::report
