// `planbench compare BASE_DIR NEW_DIR` (CONTRACTS.md): per scene, label and metric, the change
// from one run directory to another, its Mann-Whitney p and Cliff's delta, and the regressions
// that CI fails on.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <tuple>

#include "bench/commands.h"
#include "bench/record.h"
#include "bench/record_file.h"
#include "bench/registry.h"
#include "method/errors.h"
#include "results/run.h"
#include "results/stats.h"

namespace planbench::bench {
namespace {

using method::ConfigError;

/// What counts as a regression (the rule: a success-rate drop, or a metric that is
/// significantly worse with a large effect).
struct CompareOptions {
  double alpha = 0.01;            ///< a metric is worse only when p < alpha
  double min_delta = 0.3;         ///< ... and |Cliff's delta| > min_delta
  double max_success_drop = 0.0;  ///< a success rate may fall by this much (a fraction)
  bool timings = false;           ///< a timing regression fails too
  std::string markdown;           ///< also write the Markdown here

  std::string Validate() const {
    if (!(alpha > 0.0 && alpha <= 1.0)) return "--alpha must be in (0, 1]";
    if (!(min_delta >= 0.0 && min_delta < 1.0)) return "--min-delta must be in [0, 1)";
    if (!(max_success_drop >= 0.0 && max_success_drop <= 1.0))
      return "--max-success-drop must be in [0, 1]";
    return "";
  }
};

struct CompareArgs {
  std::string base, fresh;
  CompareOptions options;
};

/// Metrics that measure the machine as much as the method: flagged, but failing only with
/// --timings, because shared machines are noisy. Peak memory counts among them: it moves with
/// the allocator and the libraries of the machine.
bool IsTiming(const std::string& key) {
  return key == "planning_time_s" || key == "convergence_time_s" || key == "last_improvement_s" ||
         key == "memory_mb";
}

using Group = std::vector<results::Run>;
using GroupKey = std::pair<std::string, std::string>;  // scene, label

/// The runs of a run directory by (scene, label), the first record of each run.
std::map<GroupKey, Group> ReadRuns(const std::string& dir, std::vector<std::string>* scene_order) {
  const std::string path = dir + "/records.jsonl";
  std::ifstream probe(path);
  if (!probe)
    throw ConfigError(path, 0, "cannot open file (is this the --out of a planbench run?)");
  std::string warning;
  std::map<GroupKey, Group> groups;
  std::set<std::tuple<std::string, std::string, uint64_t>> seen;
  int line = 0;
  for (const auto& r : ReadRecordFile(path, false, &warning)) {
    ++line;
    if (IsTrainingRecord(r)) continue;  // a training answers no query: nothing to compare
    results::Run run;
    try {
      run = results::RunFromJson(r);
    } catch (const std::exception& e) {
      throw ConfigError(path, line, e.what());
    }
    if (!seen.insert({run.label, run.scene, run.seed}).second) continue;
    if (std::find(scene_order->begin(), scene_order->end(), run.scene) == scene_order->end())
      scene_order->push_back(run.scene);
    groups[{run.scene, run.label}].push_back(std::move(run));
  }
  if (!warning.empty()) std::cerr << "planbench compare: " << warning << "\n";
  return groups;
}

std::string Num(double v) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

struct Row {
  std::string scene, label, metric;
  double base_mean = NAN, new_mean = NAN, change = NAN, p = 1.0, delta = 0.0;
  int base_values = 0, new_values = 0, base_solved = 0, base_runs = 0, new_solved = 0, new_runs = 0;
  std::string flag;  ///< "", "regression", "timing regression", "improvement"
  std::string why;
};

std::string RowText(const Row& r) {
  return "| " + r.scene + " | " + r.label + " | " + r.metric + " | " + Num(r.base_mean) + " (" +
         std::to_string(r.base_values) + ") | " + Num(r.new_mean) + " (" +
         std::to_string(r.new_values) + ") | " +
         (std::isfinite(r.change) ? Num(100.0 * r.change) + "%" : "-") + " | " + Num(r.p) + " | " +
         Num(r.delta) + " | " + std::to_string(r.base_solved) + "/" + std::to_string(r.base_runs) +
         " | " + std::to_string(r.new_solved) + "/" + std::to_string(r.new_runs) + " | " +
         (r.flag.empty() ? "" : "**" + r.flag + "**" + (r.why.empty() ? "" : ": " + r.why)) +
         " |\n";
}

constexpr const char* kTableHead =
    "| scene | label | metric | base mean (values) | new mean (values) | change | "
    "Mann-Whitney p | Cliff's delta | base solved | new solved | flag |\n"
    "|---|---|---|---|---|---|---|---|---|---|---|\n";

/// How many runs of `g` solved their query.
int Solved(const Group& g) {
  return static_cast<int>(
      std::count_if(g.begin(), g.end(), [](const auto& r) { return r.solved; }));
}

/// Whether every run of both groups had the same budget of work (Budget::iterations) and none of
/// them was ended by the clock (its safety net): what they found is then the machine's no more.
/// Not for a method whose threads race (Capabilities::scheduler_dependent, prm-star): its budget
/// of work is shared out by the scheduler.
bool OnOneWorkBudget(const Group& a, const Group& b) {
  if (a.empty() || b.empty()) return false;
  const method::MethodInfo* info = FindMethod(a.front().method);
  if (!info || info->make()->capabilities().scheduler_dependent) return false;
  const long work = a.front().iterations;
  const auto same = [work](const results::Run& r) {
    return r.iterations == work && r.stopped_by != "time_limit";
  };
  return work > 0 && std::all_of(a.begin(), a.end(), same) && std::all_of(b.begin(), b.end(), same);
}

/// Whether what a configuration finds depends on the iterations its wall-clock budget allowed:
/// an anytime planner (its method's capabilities, or records that improved their cost) or a
/// control planner (kinematic, not a learner: it propagates controls for as long as it may).
bool Iterates(const Group& a, const Group& b) {
  if (OnOneWorkBudget(a, b)) return false;  // the same iterations whatever the machine
  const auto improves = [](const results::Run& r) { return r.progress.size() > 1; };
  if (std::any_of(a.begin(), a.end(), improves) || std::any_of(b.begin(), b.end(), improves))
    return true;
  const results::Run& any = a.empty() ? b.front() : a.front();
  const method::MethodInfo* info = FindMethod(any.method);
  if (!info) return true;  // a method this build lacks: nothing says its clock does not matter
  const method::Capabilities c = info->make()->capabilities();
  return c.anytime || (c.kinematic && !c.learns);
}

/// Whether a run that stopped at its time limit may have lost its seed to the clock: a run of a
/// configuration that iterates (Iterates), or a learner that the clock stopped before its
/// budget of episodes. A planner that does not iterate (astar, theta-star, rrt-connect) or a
/// learner that spent its episodes has failed whatever the machine: its timeout is the
/// method's.
bool LostToTheClock(const results::Run& r, bool iterates) {
  if (r.status != "timeout") return false;
  if (iterates) return true;
  const auto episodes = r.extra.find("episodes");
  return episodes != r.extra.end() && r.max_episodes && episodes->second < *r.max_episodes;
}

/// The success-rate row of configuration `label` on `scene`: base runs `a`, new runs `b`.
Row SuccessRow(const std::string& scene, const std::string& label, const Group& a, const Group& b,
               const CompareOptions& o) {
  Row success;
  success.scene = scene;
  success.label = label;
  success.metric = "success rate";
  success.base_runs = static_cast<int>(a.size());
  success.new_runs = static_cast<int>(b.size());
  success.base_solved = Solved(a);
  success.new_solved = Solved(b);
  success.base_mean = static_cast<double>(success.base_solved) / a.size();
  success.new_mean = static_cast<double>(success.new_solved) / b.size();
  success.base_values = success.base_runs;
  success.new_values = success.new_runs;
  success.change = success.new_mean - success.base_mean;  // in points, not relative
  success.p = NAN;                                        // counts, not a sample: no rank test
  success.delta = NAN;
  if (success.new_mean < success.base_mean - o.max_success_drop - 1e-12) {
    // Seed by seed: a run that now stops at its time limit lost to the clock when a loaded
    // machine could have caused it (LostToTheClock); any other loss (infeasible, approximate,
    // crash, a seed missing, a grid search that timed out) is the method's.
    const bool iterates = Iterates(a, b);
    int lost_to_time = 0, lost_otherwise = 0, timed_out = 0;
    for (const auto& ra : a) {
      if (!ra.solved) continue;
      const auto rb =
          std::find_if(b.begin(), b.end(), [&](const auto& r) { return r.seed == ra.seed; });
      if (rb != b.end() && rb->solved) continue;
      const bool clock = rb != b.end() && LostToTheClock(*rb, iterates);
      ++(clock ? lost_to_time : lost_otherwise);
      timed_out += !clock && rb != b.end() && rb->status == "timeout";
    }
    const bool clock = lost_otherwise == 0 && lost_to_time > 0;
    success.flag = clock ? "timing regression" : "regression";
    success.why = "success rate fell";
    if (clock) {
      success.why += " (" + std::to_string(lost_to_time) + " seeds now stop at their time limit)";
    } else if (timed_out > 0) {
      success.why += " (" + std::to_string(timed_out) +
                     " seeds now time out, which a method that does not iterate, or a learner "
                     "that spent its episodes, does not do for want of time)";
    }
  } else if (success.new_mean > success.base_mean + 1e-12) {
    success.flag = "improvement";
  }
  return success;
}

/// Appends a row per metric that base runs `a` or new runs `b` have values of; `success` (the
/// configuration's success-rate row) gives the scene, label and solved counts.
void AddMetricRows(const Row& success, const Group& a, const Group& b, const CompareOptions& o,
                   std::vector<Row>* rows) {
  // An anytime planner's path at a wall-clock budget is as good as the iterations that
  // fitted in it: on a slower or busier machine it is longer, so its path metrics measure
  // the machine as its timings do (flagged, failing only with --timings).
  const auto improves = [](const results::Run& r) { return r.progress.size() > 1; };
  const bool anytime = !OnOneWorkBudget(a, b) && (std::any_of(a.begin(), a.end(), improves) ||
                                                  std::any_of(b.begin(), b.end(), improves));
  for (const auto& m : results::Metrics()) {
    std::vector<double> va, vb;
    for (const auto& r : a)
      if (const auto v = r.Value(m.key)) va.push_back(*v);
    for (const auto& r : b)
      if (const auto v = r.Value(m.key)) vb.push_back(*v);
    if (va.empty() && vb.empty()) continue;
    Row row = success;
    row.p = 1.0;
    row.delta = 0.0;
    row.metric = m.key;
    row.flag.clear();
    row.why.clear();
    row.base_values = static_cast<int>(va.size());
    row.new_values = static_cast<int>(vb.size());
    row.base_mean = results::Mean(va);
    row.new_mean = results::Mean(vb);
    row.change = std::isfinite(row.base_mean) && row.base_mean != 0.0
                     ? (row.new_mean - row.base_mean) / std::fabs(row.base_mean)
                     : NAN;
    // Cliff's delta of new against base: > 0 when the new values tend to be larger.
    const results::MannWhitney t = results::MannWhitneyU(vb, va);
    row.p = t.p;
    row.delta = t.cliffs_delta;
    const bool worse = m.higher_is_better ? row.delta < 0 : row.delta > 0;
    if (row.p < o.alpha && std::fabs(row.delta) > o.min_delta) {
      if (worse) {
        row.flag = IsTiming(m.key) || anytime ? "timing regression" : "regression";
        row.why = "significantly " + std::string(m.higher_is_better ? "lower" : "higher") +
                  (anytime && !IsTiming(m.key) ? " (an anytime planner: its path depends on "
                                                 "the iterations its budget allowed)"
                                               : "");
      } else {
        row.flag = "improvement";
      }
    }
    rows->push_back(row);
  }
}

/// Writes the comparison's Markdown to `md`; returns whether it fails.
bool WriteComparison(const CompareArgs& args, const std::vector<Row>& rows,
                     const std::vector<std::string>& only_base,
                     const std::vector<std::string>& only_new, std::ostream& md) {
  const CompareOptions& o = args.options;
  int regressions = 0, timing = 0;
  for (const auto& r : rows) {
    regressions += r.flag == "regression";
    timing += r.flag == "timing regression";
  }
  regressions += static_cast<int>(only_base.size());
  const bool fail = regressions > 0 || (o.timings && timing > 0);
  md << "# planbench compare\n\n";
  md << "Base `" << args.base << "`, new `" << args.fresh << "`. A regression: a success rate "
     << "that fell" << (o.max_success_drop > 0 ? " by more than " + Num(o.max_success_drop) : "")
     << ", or a metric that is worse with Mann-Whitney p < " << Num(o.alpha)
     << " and |Cliff's delta| > " << Num(o.min_delta)
     << ", or a configuration that the new run lacks. Timings (planning, convergence and "
        "last-improvement time, peak memory, an anytime planner's path metrics, and a success "
        "rate that fell only because seeds now stop at their time limit) are flagged but fail "
        "only with --timings.\n\n";
  md << "**" << (fail ? "FAIL" : "PASS") << "**: " << regressions << " regression"
     << (regressions == 1 ? "" : "s") << ", " << timing << " timing regression"
     << (timing == 1 ? "" : "s") << (o.timings ? "" : " (not failing without --timings)") << ", "
     << rows.size() << " comparisons.\n\n";
  for (const auto& l : only_base) md << "- **regression**: `" << l << "` is not in the new run\n";
  for (const auto& l : only_new) md << "- new configuration `" << l << "` (nothing to compare)\n";
  if (!only_base.empty() || !only_new.empty()) md << "\n";
  if (regressions + timing > static_cast<int>(only_base.size())) {
    md << "## Regressions\n\n" << kTableHead;
    for (const auto& r : rows)
      if (r.flag == "regression" || r.flag == "timing regression") md << RowText(r);
    md << "\n";
  }
  md << "## Every comparison\n\nThe change of a success rate is in points (0.2 = 20 points); "
        "of a metric, relative to the base mean.\n\n"
     << kTableHead;
  for (const auto& r : rows) md << RowText(r);
  return fail;
}

/// Compares; writes the Markdown to `md`; returns the exit status (0, or 1 on a regression).
int Compare(const CompareArgs& args, std::ostream& md) {
  const CompareOptions& o = args.options;
  const std::string bad = o.Validate();
  if (!bad.empty()) throw ConfigError("planbench compare", 0, bad);
  std::vector<std::string> scenes;
  const auto base = ReadRuns(args.base, &scenes);
  const auto fresh = ReadRuns(args.fresh, &scenes);
  std::vector<Row> rows;
  std::vector<std::string> only_base, only_new;
  for (const auto& [key, b] : fresh) {
    if (!base.count(key)) only_new.push_back(key.second + " on " + key.first);
  }
  for (const auto& scene : scenes) {
    for (const auto& [key, a] : base) {
      if (key.first != scene) continue;
      const auto it = fresh.find(key);
      if (it == fresh.end()) {
        only_base.push_back(key.second + " on " + key.first);
        continue;
      }
      const Row success = SuccessRow(scene, key.second, a, it->second, o);
      rows.push_back(success);
      AddMetricRows(success, a, it->second, o, &rows);
    }
  }
  return WriteComparison(args, rows, only_base, only_new, md) ? 1 : 0;
}

}  // namespace

void AddCompareCommand(CLI::App* app) {
  auto args = std::make_shared<CompareArgs>();
  auto* cmd = app->add_subcommand(
      "compare",
      "compare two run directories: per scene, label and metric the change, Mann-Whitney p, "
      "Cliff's delta and success counts, as Markdown. Exit 0 no regression, 1 a regression that "
      "is not a timing (or any with --timings), 2 bad input");
  cmd->add_option("base", args->base, "the baseline's run directory")->required();
  cmd->add_option("new", args->fresh, "the run directory to check")->required();
  auto& o = args->options;
  cmd->add_option("--alpha", o.alpha, "a worse metric is a regression when p < alpha (0.01)");
  cmd->add_option("--min-delta", o.min_delta,
                  "... and |Cliff's delta| > this (0.3, a medium effect)");
  cmd->add_option("--max-success-drop", o.max_success_drop,
                  "a success rate may fall by this fraction before it is a regression (0)");
  cmd->add_flag("--timings", o.timings, "a timing regression fails too (exit 1)");
  cmd->add_option("--markdown", o.markdown, "also write the Markdown to this file");
  cmd->callback([args] {
    try {
      std::ostringstream md;
      const int code = Compare(*args, md);
      std::cout << md.str();
      if (!args->options.markdown.empty()) {
        std::ofstream out(args->options.markdown);
        out << md.str();
        if (!out) throw method::SystemError(args->options.markdown + ": cannot write the file");
      }
      SetExitCode(code);
    } catch (...) {
      SetExitCode(ReportException("compare"));
    }
  });
}

}  // namespace planbench::bench
