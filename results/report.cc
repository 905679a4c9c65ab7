#include "results/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "results/budget_curves.h"
#include "results/paper.h"

namespace planbench::results {
namespace {

using Group = std::vector<const Run*>;

/// Runs by (scene, label).
class Index {
 public:
  explicit Index(const std::vector<Run>& runs) {
    for (const auto& r : runs) groups_[{r.scene, r.label}].push_back(&r);
  }
  const Group& Find(const std::string& scene, const std::string& label) const {
    static const Group empty;
    const auto it = groups_.find({scene, label});
    return it == groups_.end() ? empty : it->second;
  }

 private:
  std::map<std::pair<std::string, std::string>, Group> groups_;
};

std::vector<std::optional<double>> Values(const Group& group, const std::string& key) {
  std::vector<std::optional<double>> out;
  for (const Run* r : group) out.push_back(r->Value(key));
  return out;
}

std::vector<double> Present(const Group& group, const std::string& key) {
  std::vector<double> out;
  for (const Run* r : group) {
    if (const auto v = r->Value(key)) out.push_back(*v);
  }
  return out;
}

int Successes(const Group& group) {
  return static_cast<int>(
      std::count_if(group.begin(), group.end(), [](const Run* r) { return r->solved; }));
}

/// Four significant digits, no exponent for the magnitudes a report shows.
std::string Fmt(double v) {
  if (!std::isfinite(v)) return "nan";
  char buf[64];
  const double a = std::abs(v);
  if (a >= 1e4 && a < 1e9) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
  } else if (a != 0.0 && (a < 1e-4 || a >= 1e9)) {
    std::snprintf(buf, sizeof buf, "%.3e", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.4g", v);
  }
  return buf;
}

/// A relative change as "+12.3%"; from +900% on as the ratio it is ("8828x"), since nobody
/// reads "+882743.6%".
std::string Percent(double fraction) {
  if (!std::isfinite(fraction)) return "nan";
  char buf[64];
  if (fraction >= 9.0) {
    std::snprintf(buf, sizeof buf, "%.4gx", 1.0 + fraction);
  } else {
    std::snprintf(buf, sizeof buf, "%+.1f%%", 100.0 * fraction);
  }
  return buf;
}

/// A change with its interval in one format: all three as ratios when one of them is past
/// the size where Percent switches, so that no interval reads "[+463.3%, 19.32x]".
std::string ChangeText(double estimate, const Interval& ci) {
  const bool ratio = estimate >= 9.0 || ci.low >= 9.0 || ci.high >= 9.0;
  auto one = [ratio](double f) {
    if (!ratio || !std::isfinite(f)) return Percent(f);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.4gx", 1.0 + f);
    return std::string(buf);
  };
  return one(estimate) + " [" + one(ci.low) + ", " + one(ci.high) + "]";
}

/// A ratio of medians as "0.091x".
std::string Ratio(double r) {
  if (!std::isfinite(r)) return "nan";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3gx", r);
  return buf;
}

std::string PValue(double p) {
  if (!std::isfinite(p)) return "nan";
  if (p < 1e-4) return "<0.0001";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", p);
  return buf;
}

/// "mean [low, high]", with "(values/runs)" when some runs had no value; "-" without values.
std::string Cell(const Summary& s) {
  if (s.values == 0) return s.runs == 0 ? "not run" : "- (0/" + std::to_string(s.runs) + ")";
  std::string cell = Fmt(s.mean);
  if (s.values > 1) cell += " [" + Fmt(s.ci.low) + ", " + Fmt(s.ci.high) + "]";
  if (s.missing > 0) cell += " (" + std::to_string(s.values) + "/" + std::to_string(s.runs) + ")";
  return cell;
}

std::string MetricTitle(const MetricInfo& m) {
  return std::string(m.title) + (m.unit[0] ? std::string(", ") + m.unit : std::string());
}

/// A Markdown table.
std::string Table(const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows) {
  auto line = [](const std::vector<std::string>& cells) {
    std::string s = "|";
    for (const auto& c : cells) {
      std::string escaped;
      for (char ch : c) escaped += ch == '|' ? std::string("\\|") : std::string(1, ch);
      s += " " + escaped + " |";
    }
    return s + "\n";
  };
  std::string out = line(header);
  out += "|";
  for (size_t i = 0; i < header.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& r : rows) out += line(r);
  return out + "\n";
}

/// A CSV file, fields quoted when they need it (RFC 4180).
class Csv {
 public:
  Csv(const std::string& path, const std::vector<std::string>& header) : path_(path), out_(path) {
    if (!out_) throw std::runtime_error("cannot write " + path);
    Row(header);
  }
  void Row(const std::vector<std::string>& fields) {
    for (size_t i = 0; i < fields.size(); ++i) {
      const std::string& f = fields[i];
      if (f.find_first_of(",\"\n") != std::string::npos) {
        std::string q = "\"";
        for (char c : f) q += c == '"' ? std::string("\"\"") : std::string(1, c);
        out_ << q << "\"";
      } else {
        out_ << f;
      }
      out_ << (i + 1 == fields.size() ? "\n" : ",");
    }
    if (!out_) throw std::runtime_error("cannot write " + path_);
  }

 private:
  std::string path_;
  std::ofstream out_;
};

std::string Num(double v) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

/// Labels of the experiment that have planned runs on a scene, in configuration order.
std::vector<const ConfigInfo*> ConfigsOn(const ExperimentInfo& info, const std::string& scene) {
  std::set<std::string> labels;
  for (const auto& r : info.runs) {
    if (r.scene == scene) labels.insert(r.label);
  }
  std::vector<const ConfigInfo*> out;
  for (const auto& c : info.configs) {
    if (labels.count(c.label)) out.push_back(&c);
  }
  return out;
}

int Planned(const ExperimentInfo& info, const std::string& scene, const std::string& label) {
  return static_cast<int>(std::count_if(info.runs.begin(), info.runs.end(), [&](const RunKey& r) {
    return r.scene == scene && r.label == label;
  }));
}

std::string Settings(const ConfigInfo& c) {
  std::string s = c.method;
  for (const auto& [k, v] : c.settings) s += " " + k + "=" + v;
  if (c.smooth) s += " smooth";
  return s;
}

/// Why a label has no runs: missing from this build or not asked for.
std::string Absence(const ExperimentInfo& info, const std::string& label) {
  for (const auto& m : info.missing) {
    if (m.label == label) return "method " + m.method + " not in this build (" + m.where + ")";
  }
  return "not in this experiment";
}

/// Why no run of a group solved: each status with its count, and the first run's note of it
/// ("5 infeasible: the goal is enclosed"), so that a 0/N row explains itself in the report.
std::string WhyUnsolved(const Group& g) {
  std::map<std::string, std::pair<int, std::string>> by_status;
  std::vector<std::string> order;
  for (const Run* r : g) {
    auto& [count, note] = by_status[r->status];
    if (count++ == 0) {
      order.push_back(r->status);
      note = r->note;
    }
  }
  std::string s;
  for (const auto& status : order) {
    const auto& [count, note] = by_status[status];
    std::string one = std::to_string(count) + " " + status;
    if (!note.empty()) {
      std::string n = note.substr(0, note.find('\n'));
      if (n.size() > 120) n = n.substr(0, 117) + "...";
      one += ": " + n;
    }
    s += (s.empty() ? "" : "; ") + one;
  }
  return s;
}

std::string SolvedCell(const ExperimentInfo& info, const Group& g, const std::string& scene,
                       const std::string& label) {
  const int planned = Planned(info, scene, label);
  std::string s = std::to_string(Successes(g)) + "/" + std::to_string(g.size());
  if (static_cast<int>(g.size()) < planned) s += " (of " + std::to_string(planned) + " planned)";
  if (!g.empty() && Successes(g) == 0) s += " (" + WhyUnsolved(g) + ")";
  return s;
}

std::string LatticePoint(const geometry::SceneSpec& s) {
  const long i = std::lround((s.goal.x - s.lattice_origin.x) / s.lattice_spacing);
  const long j = std::lround((s.goal.y - s.lattice_origin.y) / s.lattice_spacing);
  return "(" + std::to_string(i) + ", " + std::to_string(j) + ")";
}

/// A claim's verdict from its tests': the worst of them, an opposite direction first.
const TestResult* Decisive(const std::vector<TestResult>& tests) {
  for (const Verdict v :
       {Verdict::kOppositeDirection, Verdict::kNoSignificantDifference, Verdict::kNotTestable}) {
    for (const auto& t : tests) {
      if (t.verdict == v) return &t;
    }
  }
  return nullptr;
}

Verdict Combine(const std::vector<TestResult>& tests) {
  const TestResult* t = Decisive(tests);
  return t ? t->verdict : Verdict::kHolds;
}

/// "opposite direction, p = 0.013": a verdict with the p-value that makes it.
std::string VerdictText(Verdict v, const TestResult* t) {
  std::string s = ToString(v);
  if (t && v == Verdict::kOppositeDirection) s += ", p = " + PValue(t->test.p);
  return s;
}

/// The effect a verdict is judged on, with its interval: "0.091x [0.08x, 0.1x] (ratio of
/// medians)" or "-53.0% [-55.1%, -50.9%] (change of means)".
std::string EffectText(const TestResult& t) {
  if (t.n_base == 0 || t.n_other == 0) return "-";
  if (t.ratio) {
    return Ratio(t.effect.estimate) + " [" + Ratio(t.effect.ci.low) + ", " +
           Ratio(t.effect.ci.high) + "] (ratio of medians)";
  }
  return ChangeText(t.effect.estimate, t.effect.ci) + " (change of means)";
}

std::vector<std::string> TestRow(const TestResult& t, const paper::Test& pt) {
  const bool tested = t.n_base >= 2 && t.n_other >= 2;
  const std::string means =
      t.n_base > 0 && t.n_other > 0 ? ChangeText(t.change.estimate, t.change.ci) : "-";
  return {std::string(pt.other) + " vs " + pt.base + ", " + Metric(pt.metric).title,
          pt.paper_change ? Percent(*pt.paper_change) : "(direction only)",
          EffectText(t),
          means,
          tested ? Fmt(t.test.cliffs_delta) : "-",
          tested ? PValue(t.test.p) : "-",
          std::to_string(t.n_other) + " / " + std::to_string(t.n_base),
          VerdictText(t.verdict, &t) + (t.why.empty() ? "" : ": " + t.why)};
}

const std::vector<std::string> kTestHeader = {"test",
                                              "paper change",
                                              "ours: effect judged [95% CI]",
                                              "ours: change of means [95% CI]",
                                              "Cliff's delta",
                                              "p (Mann-Whitney)",
                                              "n (other / base)",
                                              "verdict"};

void ClaimCsvRows(Csv& csv, const paper::Claim& claim, const std::vector<TestResult>& results) {
  for (size_t i = 0; i < results.size(); ++i) {
    const auto& t = results[i];
    const auto& pt = claim.tests[i];
    csv.Row({claim.id,
             claim.text,
             t.scene,
             pt.base,
             pt.other,
             pt.metric,
             std::to_string(pt.expected_sign),
             pt.paper_change ? Num(*pt.paper_change) : "",
             Num(t.change.estimate),
             Num(t.change.ci.low),
             Num(t.change.ci.high),
             Num(t.test.cliffs_delta),
             Num(t.test.p),
             std::to_string(t.n_base),
             std::to_string(t.n_other),
             ToString(t.verdict),
             t.why,
             t.ratio ? "ratio_of_medians" : "change_of_means",
             Num(t.effect.estimate),
             Num(t.effect.ci.low),
             Num(t.effect.ci.high)});
  }
}

const std::vector<std::string> kClaimCsvHeader = {"claim",
                                                  "text",
                                                  "scene",
                                                  "base",
                                                  "other",
                                                  "metric",
                                                  "expected_sign",
                                                  "paper_change",
                                                  "our_change",
                                                  "ci_low",
                                                  "ci_high",
                                                  "cliffs_delta",
                                                  "p",
                                                  "n_base",
                                                  "n_other",
                                                  "verdict",
                                                  "why",
                                                  "effect",
                                                  "effect_estimate",
                                                  "effect_ci_low",
                                                  "effect_ci_high"};

/// The family comparison of one scene: per family the fastest, shortest and smoothest label.
struct FamilyPick {
  std::string label;
  double value = 0.0;
};

std::optional<FamilyPick> Best(const std::vector<const ConfigInfo*>& configs, const Index& index,
                               const std::string& scene, const std::string& key, bool median) {
  std::optional<FamilyPick> best;
  for (const ConfigInfo* c : configs) {
    const Group& g = index.Find(scene, c->label);
    // Only configurations that solve at least half of their runs compete.
    if (g.empty() || 2 * Successes(g) < static_cast<int>(g.size())) continue;
    std::vector<double> v;
    for (const Run* r : g) {
      const auto x = r->Value(key);
      if (r->solved && x) v.push_back(*x);
    }
    if (v.empty()) continue;
    const double value = median ? Median(v) : Mean(v);
    if (!best || value < best->value) best = FamilyPick{c->label, value};
  }
  return best;
}

std::vector<double> SolvedValues(const Group& g, const std::string& key) {
  std::vector<double> v;
  for (const Run* r : g) {
    const auto x = r->Value(key);
    if (r->solved && x) v.push_back(*x);
  }
  return v;
}

/// Whether every test of a claim compares two of the paper's learners (claim 6: DDPG-HRL <
/// DDQN < DQN < Q-learning), which the report then reads on the learner comparison's scene
/// rather than on Table 1's.
bool ComparesLearners(const paper::Claim& claim) {
  auto is_learner = [](const char* label) {
    for (const auto& l : paper::Learners())
      if (std::string(label) == l.label) return true;
    return false;
  };
  return !claim.tests.empty() &&
         std::all_of(claim.tests.begin(), claim.tests.end(), [&](const paper::Test& t) {
           return is_learner(t.base) && is_learner(t.other);
         });
}

}  // namespace

std::string ReportOptions::Validate() const {
  const std::string bad = stats.Validate();
  if (!bad.empty()) return "stats: " + bad;
  if (!(alpha > 0.0 && alpha < 1.0)) return "alpha must be in (0, 1)";
  return "";
}

const char* ToString(Verdict v) {
  switch (v) {
    case Verdict::kHolds:
      return "holds";
    case Verdict::kOppositeDirection:
      return "opposite direction";
    case Verdict::kNoSignificantDifference:
      return "no significant difference";
    case Verdict::kNotTestable:
      break;
  }
  return "not testable";
}

bool IsTiming(const std::string& metric) {
  return metric.size() > 2 && metric.compare(metric.size() - 2, 2, "_s") == 0;
}

std::vector<Run> SelectRuns(const ExperimentInfo& info, const std::vector<Run>& records) {
  std::set<std::tuple<std::string, std::string, uint64_t>> planned, seen;
  for (const auto& r : info.runs) planned.insert({r.label, r.scene, r.seed});
  std::vector<Run> out;
  for (const auto& r : records) {
    const auto key = std::make_tuple(r.label, r.scene, r.seed);
    if (r.kind.empty() && planned.count(key) && seen.insert(key).second) out.push_back(r);
  }
  return out;
}

std::vector<Run> SelectTrainings(const ExperimentInfo& info, const std::vector<Run>& records) {
  std::set<std::tuple<std::string, std::string, uint64_t>> planned, seen;
  for (const auto& r : info.trainings) planned.insert({r.label, r.scene, r.seed});
  std::vector<Run> out;
  for (const auto& r : records) {
    const auto key = std::make_tuple(r.label, r.scene, r.seed);
    if (r.kind == "training" && planned.count(key) && seen.insert(key).second) out.push_back(r);
  }
  return out;
}

namespace {
// P1 when some run of `labels` is on P1 (the paper's scene), else the first scene they ran on.
std::string SceneOfLabels(const ExperimentInfo& info, const std::set<std::string>& labels) {
  std::string first;
  for (const auto& r : info.runs) {
    if (!labels.count(r.label)) continue;
    if (r.scene == "P1") return "P1";
    if (first.empty()) first = r.scene;
  }
  return first;
}
}  // namespace

std::string Table1Scene(const ExperimentInfo& info) {
  std::set<std::string> labels;
  for (const auto& row : paper::Table1()) labels.insert(row.label);
  return SceneOfLabels(info, labels);
}

std::string HrlTable1Scene(const ExperimentInfo& info) {
  std::set<std::string> labels;
  for (const auto& row : paper::Table1()) labels.insert(paper::kHrlPrefix + std::string(row.label));
  return SceneOfLabels(info, labels);
}

std::string LearnerScene(const ExperimentInfo& info) {
  std::set<std::string> labels;
  for (const auto& l : paper::Learners()) labels.insert(l.label);
  return SceneOfLabels(info, labels);
}

TestResult EvaluateTest(const std::string& base, const std::string& other,
                        const std::string& metric, int expected_sign, const std::string& scene,
                        const std::vector<Run>& runs, const ExperimentInfo& info,
                        const ReportOptions& options) {
  TestResult t;
  t.base = base;
  t.other = other;
  t.metric = metric;
  t.scene = scene;
  for (const auto& label : {base, other}) {
    if (!info.Config(label) || scene.empty() || Planned(info, scene, label) == 0) {
      t.absent.push_back(label + " (" + Absence(info, label) + ")");
    }
  }
  if (!t.absent.empty()) {
    t.why = "missing " + t.absent.front() + (t.absent.size() > 1 ? ", " + t.absent.back() : "");
    return t;
  }
  Index index(runs);
  const auto a = Present(index.Find(scene, base), metric);
  const auto b = Present(index.Find(scene, other), metric);
  t.n_base = static_cast<int>(a.size());
  t.n_other = static_cast<int>(b.size());
  t.change = RelativeChangeOfMeans(a, b, options.stats);
  t.ratio = IsTiming(metric);
  t.effect = t.ratio ? RatioOfMedians(a, b, options.stats) : Effect{t.change.estimate, t.change.ci};
  if (a.size() < 2 || b.size() < 2) {
    t.why = "too few runs with a " + std::string(Metric(metric).title) + " (" +
            std::to_string(b.size()) + " and " + std::to_string(a.size()) + ")";
    return t;
  }
  t.test = MannWhitneyU(b, a);
  // With few runs no outcome can be significant (3 against 3: the smallest two-sided p is
  // 2 / C(6, 3) = 0.1): that is a claim not yet testable, not one that fails.
  double orderings = 1.0;
  for (int i = 1; i <= t.n_base; ++i) orderings = orderings * (t.n_other + i) / i;
  if (2.0 / orderings >= options.alpha) {
    t.why = "too few runs (" + std::to_string(t.n_other) + " and " + std::to_string(t.n_base) +
            ") for a Mann-Whitney test to reach p < " + Fmt(options.alpha);
    return t;
  }
  // The direction is the effect's: the ratio of medians against 1, the change of the means
  // against 0. The interval must exclude no change on the claimed side, so that a verdict never
  // contradicts the effect printed beside it.
  const double none = t.ratio ? 1.0 : 0.0;
  const double e = t.effect.estimate;
  const int sign = e > none ? 1 : (e < none ? -1 : 0);
  const bool excludes = expected_sign < 0 ? t.effect.ci.high < none : t.effect.ci.low > none;
  const std::string kind = t.ratio ? "ratio of medians" : "change of the means";
  if (t.test.p < options.alpha && sign == expected_sign && excludes) {
    t.verdict = Verdict::kHolds;
  } else if (t.test.p < options.alpha && sign == -expected_sign) {
    t.verdict = Verdict::kOppositeDirection;
    t.why = "the " + kind + " goes against the claim";
  } else if (t.test.p < options.alpha) {
    t.verdict = Verdict::kNoSignificantDifference;
    t.why = "Mann-Whitney p = " + PValue(t.test.p) + ", but the interval of the " + kind +
            " includes no change";
  } else {
    t.verdict = Verdict::kNoSignificantDifference;
    t.why = std::string(sign == expected_sign ? "direction as claimed, but " : "") +
            "Mann-Whitney p = " + PValue(t.test.p) + " >= " + Fmt(options.alpha);
  }
  return t;
}

namespace {

/// Writes report.md one section after the other, and each section's CSV beside it.
class ReportWriter {
 public:
  ReportWriter(const std::string& dir, const ExperimentInfo& info, const std::vector<Run>& runs,
               const ReportOptions& options)
      : dir_(dir),
        info_(info),
        runs_(runs),
        options_(options),
        index_(runs),
        claims_csv_(dir + "/claims.csv", kClaimCsvHeader) {}

  void Write() {
    Header();
    Configurations();
    Statuses();
    Scenes();
    PaperTables();
    LearnerComparison();
    Families();
    EqualBudgets();
    Generalisation();
    AmortisedPlanning();
    Claims();
    Files();
    std::ofstream out(dir_ + "/report.md");
    out << md_.str();
    if (!out) throw std::runtime_error("cannot write " + dir_ + "/report.md");
  }

 private:
  /// The title, what ran, what is missing, and how to read a cell.
  void Header() {
    md_ << "# planbench report: " << info_.name << "\n\n";
    md_ << "Experiment `" << info_.file << "`: " << info_.runs.size() << " planned runs, "
        << runs_.size() << " recorded, " << info_.scenes.size() << " scenes, "
        << info_.configs.size() << " configurations";
    if (options_.wall_time_s >= 0) md_ << ", " << Fmt(options_.wall_time_s) << " s wall time";
    md_ << ".\n\n";
    if (runs_.size() < info_.runs.size()) {
      md_ << "**" << info_.runs.size() - runs_.size()
          << " planned runs have no record yet** (an interrupted experiment: `planbench run ... "
             "--resume` finishes it; a partial merge of shards: the shards still to come):";
      std::set<std::tuple<std::string, std::string, uint64_t>> recorded;
      for (const auto& r : runs_) recorded.insert({r.label, r.scene, r.seed});
      int listed = 0;
      for (const auto& r : info_.runs) {
        if (recorded.count({r.label, r.scene, r.seed})) continue;
        if (++listed <= 50)
          md_ << (listed > 1 ? "," : "") << " `" << r.label << "` on " << r.scene << " seed "
              << r.seed;
      }
      if (listed > 50) md_ << " and " << listed - 50 << " more";
      md_ << ".\n\n";
    }
    if (!info_.missing.empty()) {
      md_ << "**Asked for but not in this build** (left out of every table, and the claims that "
             "need them are not testable):\n\n";
      for (const auto& m : info_.missing) {
        md_ << "- `" << m.label << "` (method `" << m.method << "`, " << m.where << ")\n";
      }
      md_ << "\n";
    }
    md_ << "How to read: every cell is the mean over the runs that have a value, with its "
        << Fmt(100 * options_.stats.confidence) << "% percentile-bootstrap confidence interval ("
        << options_.stats.resamples << " resamples, seed " << options_.stats.seed
        << ") in brackets. A run without a value (not solved, not converged, no reward) is "
           "counted, never averaged: the cell then ends with (values/runs). `solved` counts runs "
           "whose path was re-checked from start to goal, collision-free. Path length is given in "
           "world units (the paper's px) and in lattice units (world units / lattice spacing, the "
           "unit of the paper's tables). Planning time of a learner includes its training. "
           "Standard deviations and medians are in `summary.csv`.\n\n";
  }

  /// Every configuration with its method, settings and budget: what each run was given.
  void Configurations() {
    md_ << "## Configurations and their budgets\n\n";
    md_ << "Each run of a configuration had this budget: the time limit (the runner kills a run "
           "at 1.2 times it plus a grace), the learners' training episode cap, and the memory "
           "limit of the run's address space.\n\n";
    std::vector<std::vector<std::string>> rows;
    for (const auto& c : info_.configs) {
      rows.push_back({c.label, Settings(c), c.family, Fmt(c.budget.time_limit_s),
                      std::to_string(c.budget.max_episodes), Fmt(c.budget.memory_limit_mb)});
    }
    md_ << Table({"label", "method and settings", "family", "time limit, s", "episode cap",
                  "memory limit, MB"},
                 rows);
  }

  /// Every configuration's statuses per scene (statuses.csv).
  void Statuses() {
    const std::vector<std::string> statuses = {
        "exact", "approximate", "timeout", "infeasible", "invalid_start", "invalid_goal", "crash"};
    std::vector<std::vector<std::string>> rows;
    Csv csv(dir_ + "/statuses.csv", {"scene", "label", "method", "status", "count"});
    for (const auto& scene : info_.scenes) {
      for (const ConfigInfo* c : ConfigsOn(info_, scene.name)) {
        const Group& g = index_.Find(scene.name, c->label);
        std::vector<std::string> row = {scene.name, c->label, std::to_string(g.size())};
        for (const auto& s : statuses) {
          const int n = static_cast<int>(
              std::count_if(g.begin(), g.end(), [&](const Run* r) { return r->status == s; }));
          row.push_back(n ? std::to_string(n) : "");
          if (n) csv.Row({scene.name, c->label, c->method, s, std::to_string(n)});
        }
        rows.push_back(row);
      }
    }
    md_ << "## Statuses\n\n";
    std::vector<std::string> header = {"scene", "label", "runs"};
    header.insert(header.end(), statuses.begin(), statuses.end());
    md_ << Table(header, rows);
  }

  /// Per scene: every metric of every configuration (summary.csv), with the scene's figures.
  void Scenes() {
    Csv csv(dir_ + "/summary.csv",
            {"scene", "label", "method", "family", "metric", "unit", "runs", "values", "missing",
             "solved", "mean", "sd", "median", "ci_low", "ci_high"});
    for (const auto& scene : info_.scenes) {
      const auto configs = ConfigsOn(info_, scene.name);
      md_ << "## Scene " << scene.name << "\n\n";
      md_ << "Source: " << scene.source << "; " << scene.obstacles.size() << " obstacles; start ("
          << Fmt(scene.start.x) << ", " << Fmt(scene.start.y) << "), goal (" << Fmt(scene.goal.x)
          << ", " << Fmt(scene.goal.y) << ") = lattice point " << LatticePoint(scene)
          << ", tolerance " << Fmt(scene.goal_tolerance) << ", lattice spacing "
          << Fmt(scene.lattice_spacing) << ".\n\n";
      const std::string figure = "figures/paths_" + scene.name + ".png";
      if (HasFigure(figure)) {
        md_ << "![paths on " << scene.name << "](" << figure << ")\n\n";
      }
      // Columns for the metrics that some configuration has a value of.
      std::vector<const MetricInfo*> metrics;
      for (const auto& m : Metrics()) {
        for (const ConfigInfo* c : configs) {
          if (!Present(index_.Find(scene.name, c->label), m.key).empty()) {
            metrics.push_back(&m);
            break;
          }
        }
      }
      std::vector<std::string> header = {"label", "method", "solved"};
      for (const MetricInfo* m : metrics) header.push_back(MetricTitle(*m));
      std::vector<std::vector<std::string>> rows;
      for (const ConfigInfo* c : configs) {
        const Group& g = index_.Find(scene.name, c->label);
        std::vector<std::string> row = {c->label, Settings(*c),
                                        SolvedCell(info_, g, scene.name, c->label)};
        for (const MetricInfo* m : metrics)
          row.push_back(Cell(Summarize(Values(g, m->key), options_.stats)));
        rows.push_back(row);
        for (const auto& m : Metrics()) {
          const Summary s = Summarize(Values(g, m.key), options_.stats);
          csv.Row({scene.name, c->label, c->method, c->family, m.key, m.unit,
                   std::to_string(s.runs), std::to_string(s.values), std::to_string(s.missing),
                   std::to_string(Successes(g)), Num(s.mean), Num(s.sd), Num(s.median),
                   Num(s.ci.low), Num(s.ci.high)});
        }
      }
      md_ << Table(header, rows);
      for (const char* kind : {"metrics_", "learning_", "anytime_"}) {
        const std::string f = std::string("figures/") + kind + scene.name + ".png";
        if (HasFigure(f)) {
          md_ << "![" << kind << scene.name << "](" << f << ")\n\n";
        }
      }
    }
  }

  /// One agent's rows in the paper's tables: the labels `prefix` + the paper's row label
  /// (q-learning: M1..M6; hrl-ddpg: hrl-M1..hrl-M6), under the column title `title`.
  struct Agent {
    std::string prefix, title;
  };

  /// The columns of Tables 1 and 2: a record key and its title.
  static const std::vector<std::pair<const char*, const char*>>& PaperColumns() {
    static const std::vector<std::pair<const char*, const char*>> cols = {
        {"convergence_time_s", "convergence time, s"},
        {"convergence_episodes", "rounds"},
        {"path_length_lattice", "path length, lattice units"},
        {"total_corner_rad", "total corner, rad"}};
    return cols;
  }

  /// `first`, then per column of the paper's tables: the paper's value, `agent`'s, `beside`'s.
  static std::vector<std::string> PaperHeader(std::vector<std::string> first, const Agent& agent,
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
  void PaperCells(const double (&paper_values)[4], const Group& g, bool ran,
                  const std::string& scene, const std::string& suffix,
                  const std::vector<Agent>& beside, const std::vector<std::string>& csv_first,
                  std::vector<std::string>& row, Csv& csv) {
    for (size_t i = 0; i < PaperColumns().size(); ++i) {
      const char* key = PaperColumns()[i].first;
      const Summary s = Summarize(Values(g, key), options_.stats);
      row.push_back(Fmt(paper_values[i]));
      row.push_back(ran ? Cell(s) : "not run");
      for (const auto& b : beside) {
        row.push_back(
            Cell(Summarize(Values(index_.Find(scene, b.prefix + suffix), key), options_.stats)));
      }
      std::vector<std::string> line = csv_first;
      line.insert(line.end(), {key, Num(paper_values[i]), Num(s.mean), Num(s.ci.low),
                               Num(s.ci.high), std::to_string(s.values), std::to_string(s.runs)});
      csv.Row(line);
    }
  }

  /// Table 1 on `scene`: per paper row, `agent`'s configuration, solved count and each column
  /// beside the paper's value, then the same cell of every agent of `beside` (a label without
  /// runs there: "not run"). One CSV row per paper row and column, for `agent` only.
  void PaperTable1(const std::string& scene, const Agent& agent, const std::vector<Agent>& beside,
                   Csv& csv) {
    const auto header =
        PaperHeader({"row", "paper: states, actions, step, potential field", agent.title, "solved"},
                    agent, beside);
    std::vector<std::vector<std::string>> rows;
    for (const auto& p : paper::Table1()) {
      const std::string label = agent.prefix + p.label;
      const ConfigInfo* c = info_.Config(label);
      const Group& g = index_.Find(scene, label);
      std::vector<std::string> row = {
          label,
          std::string(p.states) + ", " + std::to_string(p.actions) + ", " + std::to_string(p.step) +
              ", " + (p.potential_field ? "yes" : "no"),
          c ? Settings(*c) : Absence(info_, label), c ? SolvedCell(info_, g, scene, label) : "-"};
      const double paper_values[] = {p.convergence_time_s, p.rounds, p.path_length, p.total_corner};
      PaperCells(paper_values, g, c != nullptr, scene, p.label, beside, {p.label, scene}, row, csv);
      rows.push_back(row);
    }
    md_ << Table(header, rows);
  }

  /// Table 2: the paper's M6 on each of its scenes, `agent`'s M6 and its M6-... variants beside
  /// it, then the same cell of every agent of `beside` (its label with the same suffix).
  void PaperTable2(const Agent& agent, const std::vector<Agent>& beside, Csv& csv) {
    // The paper's row is M6; variants an experiment adds under "M6-..." labels (M6 with
    // another step, say) stand beside it, against the same paper values.
    const std::string base = agent.prefix + paper::kTable2Label;
    std::vector<std::string> labels = {base};
    for (const auto& c : info_.configs) {
      if (c.label.rfind(base + "-", 0) == 0) labels.push_back(c.label);
    }
    if (labels.size() > 1) {
      md_ << "Rows labelled " << base << "-... are variants of " << base
          << " in this experiment, beside the paper's " << paper::kTable2Label << ".\n\n";
    }
    const auto header =
        PaperHeader({"scene", "label", "goal: paper", "ours", "solved"}, agent, beside);
    std::vector<std::vector<std::string>> rows;
    for (const auto& p : paper::Table2()) {
      for (const auto& label : labels) {
        const geometry::SceneSpec* s = info_.Scene(p.scene);
        const Group& g = index_.Find(p.scene, label);
        const bool ran = s && Planned(info_, p.scene, label) > 0;
        if (!ran && label != base) continue;
        std::vector<std::string> row = {
            p.scene, label, "(" + std::to_string(p.goal_i) + ", " + std::to_string(p.goal_j) + ")",
            s ? LatticePoint(*s) : "scene not in this experiment",
            ran ? SolvedCell(info_, g, p.scene, label) : "not run"};
        const double paper_values[] = {p.convergence_time_s, p.rounds, p.path_length,
                                       p.total_corner};
        PaperCells(paper_values, g, ran, p.scene, label.substr(agent.prefix.size()), beside,
                   {p.scene, label}, row, csv);
        rows.push_back(row);
      }
    }
    md_ << Table(header, rows);
  }

  /// Tables 1 and 2 of the paper beside ours: q-learning's (table1.csv, table2.csv), then
  /// hrl-ddpg's beside q-learning's (table1_hrl.csv, table2_hrl.csv).
  void PaperTables() {
    const std::string scene = Table1Scene(info_), hrl_scene = HrlTable1Scene(info_);
    const std::vector<std::string> header1 = {"row",          "scene",     "metric",
                                              "paper",        "ours_mean", "ours_ci_low",
                                              "ours_ci_high", "values",    "runs"};
    const std::vector<std::string> header2 = {"scene",        "label",     "metric",
                                              "paper",        "ours_mean", "ours_ci_low",
                                              "ours_ci_high", "values",    "runs"};
    Csv csv1(dir_ + "/table1.csv", header1), csv2(dir_ + "/table2.csv", header2);
    Csv hrl1(dir_ + "/table1_hrl.csv", header1), hrl2(dir_ + "/table2_hrl.csv", header2);
    if (scene.empty() && hrl_scene.empty()) {
      md_ << "## Tables 1 and 2 of the paper\n\nNot in this experiment: they need the q-learning "
             "configurations labelled M1..M6 (experiments/table1.yaml, table2.yaml). The same "
             "tables with hrl-ddpg, the paper's own agent, need its configurations labelled "
             "hrl-M1..hrl-M6 (experiments/table1-hrl.yaml, table2-hrl.yaml).\n\n";
      return;
    }
    const Agent q{"", "ours"};
    if (!scene.empty()) {
      md_ << "## Table 1: the paper beside ours, scene " << scene << "\n\n";
      md_ << "Paper: Yu, Su & Liao (2020), Table 1, each row the mean of 30 runs of its DDPG-HRL "
             "agent. Ours: mean [95% CI] of our q-learning runs with the row's label, under the "
             "row's conditions (hrl-ddpg's rows are in the table \"Table 1 with hrl-ddpg\" "
             "below); path length in lattice units. The paper's lengths below 38 cannot be "
             "reached from (1, 1) to (1, 39) (PAPER.md), so compare the trends between rows, not "
             "the absolute values.\n\n";
      PaperTable1(scene, q, {}, csv1);
      md_ << "## Table 2: the paper beside ours, " << paper::kTable2Label << " on three scenes\n\n";
      PaperTable2(q, {}, csv2);
    } else {
      md_ << "## Tables 1 and 2 with q-learning\n\nNot run: this experiment has no q-learning "
             "configurations labelled M1..M6 (experiments/table1.yaml, table2.yaml); the "
             "q-learning columns of the hrl-ddpg tables below say \"not run\".\n\n";
    }
    const Agent hrl{paper::kHrlPrefix, "hrl-ddpg"};
    const std::vector<Agent> beside = {{"", "q-learning"}};
    const std::string hrl_on = hrl_scene.empty() ? scene : hrl_scene;
    md_ << "## Table 1 with hrl-ddpg, the paper's agent: the paper beside ours, scene " << hrl_on
        << "\n\n";
    md_ << "The paper's Tables 1 and 2 are of its DDPG-HRL agent (\"DDPG based on neural networks "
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
      if (ScriptedLowLevel(label)) scripted.insert(label);
    }
    if (!scripted.empty()) {
      md_ << "**Low level `scripted`** in ";
      for (auto it = scripted.begin(); it != scripted.end(); ++it)
        md_ << (it == scripted.begin() ? "" : ", ") << *it;
      md_ << ": a geometric turn-then-drive controller on exact arcs, the ablation baseline, "
             "not the paper's DDPG low level; these rows measure the high level alone.\n\n";
    }
    if (hrl_scene.empty()) {
      const bool skipped =
          std::any_of(info_.missing.begin(), info_.missing.end(),
                      [](const MissingConfig& m) { return m.method == "hrl-ddpg"; });
      md_ << "hrl-ddpg's rows did not run in this experiment ("
          << (skipped ? "asked for, but hrl-ddpg is not in this build"
                      : "`planbench run experiments/table1-hrl.yaml` runs them")
          << "): its columns say \"not run\".\n\n";
    }
    PaperTable1(hrl_on, hrl, beside, hrl1);
    md_ << "## Table 2 with hrl-ddpg: the paper beside ours, " << paper::kHrlPrefix
        << paper::kTable2Label << " on three scenes\n\n";
    md_ << "hrl-ddpg's " << paper::kHrlPrefix << paper::kTable2Label
        << " (experiments/table2-hrl.yaml) beside the paper's " << paper::kTable2Label
        << " and our q-learning's " << paper::kTable2Label << ".\n\n";
    PaperTable2(hrl, beside, hrl2);
  }

  /// Whether the configuration `label` is hrl-ddpg with its scripted low level (the ablation).
  bool ScriptedLowLevel(const std::string& label) const {
    const ConfigInfo* c = info_.Config(label);
    if (!c) return false;
    const auto it = c->params.find("low_level");
    return it != c->params.end() && it->second == "scripted";
  }

  /// What path steps and convergence mean for each family of the learner table, with the
  /// medians of the extra keys that say the rest (control steps, the controller's training).
  void LearnerNotes(const std::string& scene) {
    auto median_extra = [&](const std::string& label, const std::string& key) {
      std::vector<double> v;
      for (const Run* r : index_.Find(scene, label)) {
        const auto it = r->extra.find(key);
        if (it != r->extra.end()) v.push_back(it->second);
      }
      return v.empty() ? std::string()
                       : " (here: median " + Fmt(Median(v)) + " over " + std::to_string(v.size()) +
                             " runs)";
    };
    md_ << "What the columns count differs by family. `path_steps`: for the lattice learners "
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
        << (ScriptedLowLevel("hrl-ddpg")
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

  /// Figures 8-9: the learners compared, and the paper's statements on them (learners.csv).
  void LearnerComparison() {
    {
      const std::string scene = LearnerScene(info_);
      Csv csv(dir_ + "/learners.csv",
              {"learner", "label", "scene", "metric", "paper", "paper_derived", "ours_mean",
               "ours_ci_low", "ours_ci_high", "values", "runs"});
      md_ << "## Figures 8-9: the learners compared";
      if (!scene.empty()) md_ << ", scene " << scene;
      md_ << "\n\n";
      if (scene.empty()) {
        md_ << "No learner of the paper's comparison (";
        for (const auto& l : paper::Learners())
          md_ << l.label << (&l == &paper::Learners().back() ? "" : ", ");
        md_ << ") ran in this experiment under its own label, so this section compares "
               "nothing.";
        // A learner that ran only under other labels (q-learning as Table 1's M1..M6) is not
        // in this comparison, which reads the label that is the method's name.
        for (const auto& l : paper::Learners()) {
          std::vector<std::string> as;
          for (const auto& c : info_.configs) {
            if (c.method == l.label && c.label != l.label) as.push_back(c.label);
          }
          if (as.empty()) continue;
          md_ << " " << l.label << " ran only as ";
          for (size_t i = 0; i < as.size(); ++i) md_ << (i ? ", " : "") << as[i];
          md_ << " (other configurations); give it a configuration labelled `" << l.label
              << "` to compare it here.";
        }
        md_ << "\n\n";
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
            !scene.empty() && info_.Config(l.label) && Planned(info_, scene, l.label) > 0;
        if (!ran) absent.push_back(std::string(l.label) + " (" + Absence(info_, l.label) + ")");
        const Group& g = index_.Find(scene, l.label);
        std::vector<std::string> row = {l.paper_name, l.label,
                                        ran ? SolvedCell(info_, g, scene, l.label) : "not run"};
        for (const auto& k : keys) {
          std::string paper_cell = "-";
          const paper::LearnerValue* pv = nullptr;
          for (const auto& v : paper::LearnerValues()) {
            if (v.label == std::string(l.label) && v.metric == k) pv = &v;
          }
          if (pv) paper_cell = (pv->derived ? "~" : "") + Fmt(pv->value);
          const Summary s = Summarize(Values(g, k), options_.stats);
          row.push_back(paper_cell);
          row.push_back(ran ? Cell(s) : "not run");
          csv.Row({l.paper_name, l.label, scene, k, pv ? Num(pv->value) : "",
                   pv ? (pv->derived ? "1" : "0") : "", Num(s.mean), Num(s.ci.low), Num(s.ci.high),
                   std::to_string(s.values), std::to_string(s.runs)});
        }
        rows.push_back(row);
      }
      md_ << Table(header, rows);
      md_ << "Paper values read from the text on Figures 8-9; ~ marks a value derived from a "
             "stated "
             "percentage. PDQN is stated to be the fastest without a value.\n\n";
      LearnerNotes(scene);
      if (!absent.empty()) {
        md_ << "Missing from this comparison: ";
        for (size_t i = 0; i < absent.size(); ++i) md_ << (i ? "; " : "") << absent[i];
        md_ << ".\n\n";
      }
      header = kTestHeader;
      header.insert(header.begin(), "statement");
      rows.clear();
      for (const auto& claim : paper::FigureComparisons()) {
        std::vector<TestResult> results;
        for (const auto& pt : claim.tests) {
          results.push_back(EvaluateTest(pt.base, pt.other, pt.metric, pt.expected_sign, scene,
                                         runs_, info_, options_));
          auto row = TestRow(results.back(), pt);
          row.insert(row.begin(), std::string(claim.id) + ": " + claim.text);
          rows.push_back(row);
        }
        ClaimCsvRows(claims_csv_, claim, results);
      }
      md_ << Table(header, rows);
    }
  }

  /// Sampling planners against learners, per scene (families.csv).
  void Families() {
    Csv csv(dir_ + "/families.csv", {"scene", "family", "configurations", "runs", "solved",
                                     "fastest", "median_time_to_solution_s", "shortest",
                                     "mean_path_length", "smoothest", "mean_total_corner_rad"});
    md_ << "## Sampling planners against learners\n\n";
    md_ << "Per scene and family: the configurations that solve at least half of their runs "
           "compete for fastest, shortest (mean path length, world units) and smoothest (mean "
           "total corner). Fastest is the median over solved runs of `convergence_time_s`: for a "
           "planner the time to its first solution, for a learner the time until its "
           "convergence rule held (training included). Planning time would mislead here: an "
           "anytime planner spends its whole budget improving a path it already has. "
           "Head-to-head lines compare the winners of two families with a Mann-Whitney U test "
           "on their solved runs (Cliff's delta < 0: the first is lower).\n\n";
    for (const auto& scene : info_.scenes) {
      std::map<std::string, std::vector<const ConfigInfo*>> families;
      for (const ConfigInfo* c : ConfigsOn(info_, scene.name)) families[c->family].push_back(c);
      std::vector<std::vector<std::string>> rows;
      std::map<std::string, std::optional<FamilyPick>> fastest, shortest;
      for (const auto& [family, configs] : families) {
        int total = 0, solved = 0;
        for (const ConfigInfo* c : configs) {
          const Group& g = index_.Find(scene.name, c->label);
          total += static_cast<int>(g.size());
          solved += Successes(g);
        }
        fastest[family] = Best(configs, index_, scene.name, "convergence_time_s", true);
        shortest[family] = Best(configs, index_, scene.name, "path_length", false);
        const auto smoothest = Best(configs, index_, scene.name, "total_corner_rad", false);
        auto show = [](const std::optional<FamilyPick>& p) {
          return p ? p->label + " (" + Fmt(p->value) + ")" : std::string("-");
        };
        rows.push_back({family, std::to_string(configs.size()),
                        std::to_string(solved) + "/" + std::to_string(total), show(fastest[family]),
                        show(shortest[family]), show(smoothest)});
        csv.Row({scene.name, family, std::to_string(configs.size()), std::to_string(total),
                 std::to_string(solved), fastest[family] ? fastest[family]->label : "",
                 fastest[family] ? Num(fastest[family]->value) : "",
                 shortest[family] ? shortest[family]->label : "",
                 shortest[family] ? Num(shortest[family]->value) : "",
                 smoothest ? smoothest->label : "", smoothest ? Num(smoothest->value) : ""});
      }
      md_ << "### " << scene.name << "\n\n";
      md_ << Table({"family", "configurations", "solved",
                    "fastest (median s: planners to first solution, learners to convergence)",
                    "shortest (mean length)", "smoothest (mean corner rad)"},
                   rows);
      bool compared = false;
      for (const char* planner_family : {"grid", "sampling"}) {
        if (!families.count(planner_family) || !families.count("learner")) continue;
        for (const auto& [what, picks, key] :
             {std::make_tuple("time to first solution (planner) against time to convergence "
                              "(learner)",
                              &fastest, "convergence_time_s"),
              std::make_tuple("path length", &shortest, "path_length")}) {
          const auto& p = (*picks)[planner_family];
          const auto& l = (*picks)["learner"];
          if (!p || !l) continue;
          const auto a = SolvedValues(index_.Find(scene.name, p->label), key);
          const auto b = SolvedValues(index_.Find(scene.name, l->label), key);
          const MannWhitney mw = MannWhitneyU(a, b);
          md_ << "- " << what << ": " << planner_family << " `" << p->label << "` against learner `"
              << l->label << "`: ";
          if (IsTiming(key)) {  // timings by their medians, as the claims
            const Effect r = RatioOfMedians(b, a, options_.stats);
            md_ << "median " << Fmt(Median(a)) << " vs " << Fmt(Median(b)) << " (ratio of medians "
                << Ratio(r.estimate) << " [" << Ratio(r.ci.low) << ", " << Ratio(r.ci.high)
                << "], planner over learner)";
          } else {
            const RelativeChange ch = RelativeChangeOfMeans(b, a, options_.stats);
            md_ << "mean " << Fmt(Mean(a)) << " vs " << Fmt(Mean(b)) << " ("
                << ChangeText(ch.estimate, ch.ci) << " relative to the learner)";
          }
          md_ << ", Cliff's delta " << Fmt(mw.cliffs_delta) << ", p " << PValue(mw.p) << ", n "
              << a.size() << " / " << b.size() << "\n";
          compared = true;
        }
      }
      if (!compared) {
        md_ << "No head-to-head on this scene: it needs a learner and a grid or sampling planner "
               "that each solve at least half of their runs.\n";
      }
      md_ << "\n";
    }
    const std::string fig = "figures/learners.png";
    if (HasFigure(fig)) {
      md_ << "![learners compared](" << fig << ")\n\n";
    }
  }

  /// The paper's directional claims, each on the scene of what it compares (claims.csv).
  void Claims() {
    md_ << "## The paper's directional claims\n\n";
    md_ << "A test **holds** when a two-sided Mann-Whitney U test finds the difference "
           "significant at "
        << Fmt(options_.alpha) << " and the effect's " << Fmt(100 * options_.stats.confidence)
        << "% bootstrap interval lies wholly on the claimed side of no change. The effect of a "
           "timing is the ratio of medians, median(other) / median(base), since a few slow runs "
           "on a loaded machine dominate a mean of milliseconds; the effect of any other metric "
           "is the relative change of the means, (other - base) / |base|. A test goes in the "
           "**opposite direction** when the difference is significant against the claim, shows "
           "**no significant difference** when p >= "
        << Fmt(options_.alpha)
        << " or the interval includes no change, and is **not testable** when a configuration "
           "is missing or too few runs exist for any outcome to reach p < "
        << Fmt(options_.alpha)
        << ". A claim takes the worst verdict of its tests. Cliff's delta is P(other > base) - "
           "P(other < base). The paper makes claims 1-5 for its DDPG-HRL agent: each is tested "
           "on our q-learning's Table 1 (M1..M6) and, as \"Claim N (hrl-ddpg)\", on hrl-ddpg's "
           "(hrl-M1..hrl-M6); claim 6 on the learner comparison.\n\n";
    const std::string t1 = Table1Scene(info_), learners = LearnerScene(info_),
                      hrl_t1 = HrlTable1Scene(info_);
    // Each claim, then its hrl-ddpg twin (claims 1-5), so that the two verdicts read together.
    std::vector<std::pair<const paper::Claim*, std::string>> order;
    for (const auto& claim : paper::DirectionalClaims()) {
      order.push_back({&claim, ComparesLearners(claim) ? learners : t1});
      for (const auto& h : paper::HrlTable1Claims()) {
        if (std::string(h.id) == std::string(claim.id) + " (hrl-ddpg)")
          order.push_back({&h, hrl_t1});
      }
    }
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> verdicts;
    for (const auto& [claim_ptr, scene] : order) {
      const paper::Claim& claim = *claim_ptr;
      std::vector<TestResult> results;
      for (const auto& pt : claim.tests) {
        results.push_back(EvaluateTest(pt.base, pt.other, pt.metric, pt.expected_sign, scene, runs_,
                                       info_, options_));
        auto row = TestRow(results.back(), pt);
        row.insert(row.begin(), claim.id);
        rows.push_back(row);
      }
      ClaimCsvRows(claims_csv_, claim, results);
      const Verdict v = Combine(results);
      std::string line = "- **Claim " + std::string(claim.id) + "** (" + claim.text + "): **" +
                         VerdictText(v, Decisive(results)) + "**";
      if (v == Verdict::kNotTestable) {
        // Name each missing label once, in the order the tests meet them.
        std::vector<std::string> missing, other;
        for (const auto& r : results) {
          if (r.verdict != Verdict::kNotTestable) continue;
          for (const auto& a : r.absent) {
            if (std::find(missing.begin(), missing.end(), a) == missing.end()) missing.push_back(a);
          }
          if (r.absent.empty() && std::find(other.begin(), other.end(), r.why) == other.end())
            other.push_back(r.why);
        }
        line += ": ";
        if (!missing.empty()) line += "missing ";
        for (size_t i = 0; i < missing.size(); ++i) line += (i ? ", " : "") + missing[i];
        for (size_t i = 0; i < other.size(); ++i)
          line += (i || !missing.empty() ? "; " : "") + other[i];
      } else {
        for (const auto& r : results) {
          if (r.verdict == Verdict::kNotTestable) {  // no numbers to show: say why
            line += "; " + r.other + " vs " + r.base + " " + Metric(r.metric).title +
                    " not testable (" + r.why + ")";
            continue;
          }
          line += "; " + r.other + " vs " + r.base + " " + Metric(r.metric).title + " " +
                  EffectText(r) + ", p " + PValue(r.test.p) +
                  (r.verdict != Verdict::kHolds
                       ? " (" + std::string(ToString(r.verdict)) + ": " + r.why + ")"
                       : "");
        }
        if (!scene.empty()) line += " (scene " + scene + ")";
      }
      verdicts.push_back(line);
    }
    for (const auto& v : verdicts) md_ << v << "\n";
    md_ << "\n";
    std::vector<std::string> header = kTestHeader;
    header.insert(header.begin(), "claim");
    md_ << Table(header, rows);
  }

  /// Sampling and learning on one time axis (results/budget_curves.h; budget_*.csv).
  void EqualBudgets() { md_ << WriteBudgetSection(dir_, info_, runs_, options_.figures); }

  /// Whether a query run collided: its returned path collides, or the method says that its
  /// rollout does (ddpg's note "... rollout collides"; extra `rollout_collided` > 0).
  static bool Collided(const Run& r) {
    if (r.path_valid && !*r.path_valid) return true;
    const auto it = r.extra.find("rollout_collided");
    if (it != r.extra.end() && it->second > 0) return true;
    return r.note.find("rollout collides") != std::string::npos;
  }

  /// "median [q1, q3] (n)" of some values; "-" for none.
  static std::string MedianCell(std::vector<double> v) {
    if (v.empty()) return "-";
    std::sort(v.begin(), v.end());
    return Fmt(QuantileSorted(v, 0.5)) + " [" + Fmt(QuantileSorted(v, 0.25)) + ", " +
           Fmt(QuantileSorted(v, 0.75)) + "] (" + std::to_string(v.size()) + ")";
  }

  /// The training records of a label.
  std::vector<const Run*> TrainingsOf(const std::string& label) const {
    std::vector<const Run*> out;
    for (const auto& t : options_.trainings) {
      if (t.label == label) out.push_back(&t);
    }
    return out;
  }

  /// "8 exact, 2 timeout" for the statuses of some runs.
  static std::string StatusCounts(const std::vector<const Run*>& runs) {
    std::map<std::string, int> counts;
    for (const Run* r : runs) ++counts[r->status];
    std::string s;
    for (const auto& [status, n] : counts)
      s += (s.empty() ? "" : ", ") + std::to_string(n) + " " + status;
    return s;
  }

  /// Train on some scenes, test on held-out ones (`train_scenes:` / `test_scenes:`): per label,
  /// on the test scenes, success, collisions and path length over each scene's A* optimum, with
  /// the training time apart from the queries' (generalisation.csv).
  void Generalisation() {
    if (info_.train_sets.empty()) return;
    std::set<std::string> trained;
    for (const auto& c : info_.configs) {
      if (!c.train_set.empty()) trained.insert(c.label);
    }
    std::vector<std::string> scenes;  // the test scenes: where a trained configuration ran
    for (const auto& scene : info_.scenes) {
      for (const ConfigInfo* c : ConfigsOn(info_, scene.name)) {
        if (trained.count(c->label)) {
          scenes.push_back(scene.name);
          break;
        }
      }
    }
    if (scenes.empty()) return;
    // The A* optimum of a test scene: the median length of astar's solved runs there (astar is
    // deterministic: every seed has the same path).
    std::map<std::string, double> optimum;
    for (const auto& scene : scenes) {
      for (const ConfigInfo* c : ConfigsOn(info_, scene)) {
        if (c->method != "astar" || c->smooth) continue;
        const auto lengths = SolvedValues(index_.Find(scene, c->label), "path_length");
        if (!lengths.empty()) {
          optimum[scene] = Median(lengths);
          break;
        }
      }
    }
    std::vector<const ConfigInfo*> configs;
    for (const auto& c : info_.configs) {
      for (const auto& scene : scenes) {
        if (Planned(info_, scene, c.label) > 0) {
          configs.push_back(&c);
          break;
        }
      }
    }
    md_ << "## Generalisation\n\n";
    md_ << "Trained on one set of scenes, tested unchanged on " << scenes.size()
        << " held-out test scenes. A configuration that transfers trains once per seed on its "
           "train set (its training record, `\"kind\": \"training\"` in `records.jsonl`), "
           "then every test scene loads what that training saved; the others run on the test "
           "scenes as usual. *Solved* counts runs over all test scenes; *collisions*, runs whose "
           "returned path collides or whose rollout collided (its note says `rollout collides`); "
           "*length / A** "
           "is a solved run's path length over the median A* length of its scene (median, "
           "quartiles and count over the runs that have one; "
        << optimum.size() << " of " << scenes.size()
        << " test scenes have an A* optimum). The query time is a run's planning time (with a "
           "loaded policy: no training in it); the training time is apart, the median over the "
           "seeds' trainings with its range.\n\n";
    for (const auto& t : info_.train_sets) {
      md_ << "- train set `" << t.name << "`: " << t.scenes.size() << " scenes (";
      for (size_t i = 0; i < t.scenes.size(); ++i) md_ << (i ? ", " : "") << t.scenes[i];
      md_ << ")\n";
    }
    md_ << "\n";
    Csv csv(dir_ + "/generalisation.csv",
            {"label", "method", "train_set", "test_scenes", "runs", "solved", "collisions",
             "length_ratio_median", "length_ratio_q1", "length_ratio_q3", "length_ratio_values",
             "query_time_median_s", "trainings", "training_statuses", "train_s_median",
             "train_s_min", "train_s_max", "train_episodes_median"});
    std::vector<std::vector<std::string>> rows;
    for (const ConfigInfo* c : configs) {
      int runs = 0, solved = 0, collisions = 0;
      std::vector<double> ratios, times;
      for (const auto& scene : scenes) {
        for (const Run* r : index_.Find(scene, c->label)) {
          ++runs;
          solved += r->solved;
          collisions += Collided(*r);
          if (const auto t = r->Value("planning_time_s")) times.push_back(*t);
          const auto it = optimum.find(scene);
          const auto length = r->Value("path_length");
          if (r->solved && length && it != optimum.end() && it->second > 0)
            ratios.push_back(*length / it->second);
        }
      }
      const auto trainings = TrainingsOf(c->label);
      std::vector<double> train_s, episodes;
      for (const Run* t : trainings) {
        if (t->train_s) train_s.push_back(*t->train_s);
        if (t->episodes) episodes.push_back(*t->episodes);
      }
      std::string training = "-";
      if (!c->train_set.empty()) {
        training = train_s.empty()
                       ? "no record (" + std::to_string(trainings.size()) + ")"
                       : Fmt(Median(train_s)) + " [" +
                             Fmt(*std::min_element(train_s.begin(), train_s.end())) + ", " +
                             Fmt(*std::max_element(train_s.begin(), train_s.end())) + "] (" +
                             StatusCounts(trainings) + ")";
      }
      std::vector<double> sorted = ratios;
      std::sort(sorted.begin(), sorted.end());
      rows.push_back({c->label, Settings(*c), c->train_set.empty() ? "-" : c->train_set,
                      std::to_string(solved) + "/" + std::to_string(runs),
                      std::to_string(collisions), MedianCell(ratios),
                      times.empty() ? "-" : Fmt(Median(times)), training,
                      episodes.empty() ? "-" : Fmt(Median(episodes))});
      csv.Row({c->label, c->method, c->train_set, std::to_string(scenes.size()),
               std::to_string(runs), std::to_string(solved), std::to_string(collisions),
               Num(sorted.empty() ? NAN : QuantileSorted(sorted, 0.5)),
               Num(sorted.empty() ? NAN : QuantileSorted(sorted, 0.25)),
               Num(sorted.empty() ? NAN : QuantileSorted(sorted, 0.75)),
               std::to_string(sorted.size()), Num(times.empty() ? NAN : Median(times)),
               std::to_string(trainings.size()), StatusCounts(trainings),
               Num(train_s.empty() ? NAN : Median(train_s)),
               Num(train_s.empty() ? NAN : *std::min_element(train_s.begin(), train_s.end())),
               Num(train_s.empty() ? NAN : *std::max_element(train_s.begin(), train_s.end())),
               Num(episodes.empty() ? NAN : Median(episodes))});
    }
    md_ << Table({"label", "method and settings", "trained on", "solved", "collisions",
                  "length / A*: median [q1, q3] (n)", "query time, s (median)",
                  "training time, s: median [min, max] (statuses)", "training episodes (median)"},
                 rows);
  }

  /// Whether a learner plans with a policy it did not learn in the run: one its training saved
  /// (train_scenes), or one its policy parameter names (a file, or hrl-ddpg's `controller`
  /// builtin; `train` trains one first, and is not amortised).
  static bool LoadsPolicy(const ConfigInfo& c) {
    if (!c.train_set.empty()) return true;
    if (c.policy_parameter.empty()) return false;
    const auto it = c.params.find(c.policy_parameter);
    return it != c.params.end() && !it->second.empty() && it->second != "train";
  }

  /// Planning again with what was learned: per query, a transferring method's planning time
  /// with its loaded policy against rrt-star's time to its first solution on the same query, and
  /// the median ratio over the queries with a bootstrap interval (amortised.csv).
  void AmortisedPlanning() {
    const ConfigInfo* rrt = nullptr;
    for (const auto& c : info_.configs) {
      if (c.method == "rrt-star" && !c.smooth && (!rrt || c.label == "rrt-star")) rrt = &c;
    }
    std::vector<const ConfigInfo*> loaded;
    for (const auto& c : info_.configs) {
      if (LoadsPolicy(c)) loaded.push_back(&c);
    }
    if (!rrt || loaded.empty()) return;
    struct Query {
      std::string scene;
      int runs = 0, solved = 0, rrt_runs = 0, rrt_found = 0;
      double time = NAN, first = NAN, ratio = NAN;
    };
    std::vector<std::pair<const ConfigInfo*, std::vector<Query>>> all;
    for (const ConfigInfo* c : loaded) {
      std::vector<Query> queries;
      for (const auto& scene : info_.scenes) {
        if (Planned(info_, scene.name, c->label) == 0 ||
            Planned(info_, scene.name, rrt->label) == 0)
          continue;
        Query q;
        q.scene = scene.name;
        const Group& g = index_.Find(scene.name, c->label);
        const Group& b = index_.Find(scene.name, rrt->label);
        q.runs = static_cast<int>(g.size());
        q.solved = Successes(g);
        q.rrt_runs = static_cast<int>(b.size());
        const auto times = SolvedValues(g, "planning_time_s");
        const auto firsts = Present(b, "convergence_time_s");
        q.rrt_found = static_cast<int>(firsts.size());
        if (!times.empty()) q.time = Median(times);
        if (!firsts.empty()) q.first = Median(firsts);
        if (std::isfinite(q.time) && std::isfinite(q.first) && q.first > 0)
          q.ratio = q.time / q.first;
        queries.push_back(q);
      }
      if (!queries.empty()) all.push_back({c, std::move(queries)});
    }
    if (all.empty()) return;
    md_ << "## Amortised planning\n\n";
    md_ << "A learner that loads a policy learned before (its training on the train scenes, a "
           "policy file, or hrl-ddpg's built-in controller, whose high level still learns on "
           "each query) plans a new query without that training. Per query "
           "(scene): its planning time, the median over its solved runs, against `"
        << rrt->label
        << "`'s time to its first solution (`convergence_time_s`, the median over its runs "
           "that found one); the ratio of the two, and its median over the queries with a "
        << Fmt(100 * options_.stats.confidence) << "% percentile-bootstrap interval (queries "
        << "resampled, " << options_.stats.resamples
        << " resamples). A ratio below 1: the loaded policy answers faster than a fresh "
           "search finds its first path. Queries where either side has no time have no ratio "
           "and are counted apart.\n\n";
    Csv csv(dir_ + "/amortised.csv",
            {"label", "baseline", "scene", "runs", "solved", "planning_time_median_s",
             "baseline_runs", "baseline_found", "first_solution_median_s", "ratio"});
    for (const auto& [c, queries] : all) {
      std::vector<double> ratios;
      int solved_queries = 0;
      for (const auto& q : queries) {
        if (std::isfinite(q.ratio)) ratios.push_back(q.ratio);
        if (q.solved > 0) ++solved_queries;
        csv.Row({c->label, rrt->label, q.scene, std::to_string(q.runs), std::to_string(q.solved),
                 Num(q.time), std::to_string(q.rrt_runs), std::to_string(q.rrt_found), Num(q.first),
                 Num(q.ratio)});
      }
      md_ << "- **" << c->label << "** (" << Settings(*c) << ") against `" << rrt->label << "` on "
          << queries.size() << " queries: ";
      if (ratios.empty()) {
        md_ << "no query has both times (" << solved_queries << " solved by " << c->label << ")";
      } else {
        const Interval ci = BootstrapMedianCi(ratios, options_.stats);
        md_ << "median ratio **" << Fmt(Median(ratios)) << "** [" << Fmt(ci.low) << ", "
            << Fmt(ci.high) << "] over " << ratios.size() << " queries";
      }
      md_ << "; " << c->label << " solved " << solved_queries << " of " << queries.size()
          << " queries";
      const auto trainings = TrainingsOf(c->label);
      std::vector<double> train_s;
      for (const Run* t : trainings) {
        if (t->train_s) train_s.push_back(*t->train_s);
      }
      if (!train_s.empty()) {
        md_ << "; its training, apart: median " << Fmt(Median(train_s)) << " s over "
            << train_s.size() << " seeds";
      }
      md_ << ".\n";
    }
    md_ << "\n";
    for (const auto& [c, queries] : all) {
      std::vector<std::vector<std::string>> rows;
      for (const auto& q : queries) {
        rows.push_back({q.scene, std::to_string(q.solved) + "/" + std::to_string(q.runs),
                        std::isfinite(q.time) ? Fmt(q.time) : "-",
                        std::to_string(q.rrt_found) + "/" + std::to_string(q.rrt_runs),
                        std::isfinite(q.first) ? Fmt(q.first) : "-",
                        std::isfinite(q.ratio) ? Fmt(q.ratio) : "-"});
      }
      md_ << "### " << c->label << " against " << rrt->label << "\n\n";
      md_ << Table({"query", c->label + " solved", c->label + " planning time, s",
                    rrt->label + " found", rrt->label + " first solution, s", "ratio"},
                   rows);
    }
  }

  /// The files of the run directory.
  void Files() {
    md_ << "## Files\n\n";
    md_ << "- `records.jsonl`: one run record a line (CONTRACTS.md)\n";
    md_ << "- `summary.csv` (every metric: runs, values, missing, mean, sd, median, CI), "
           "`statuses.csv`, `table1.csv`, `table2.csv`, `table1_hrl.csv`, `table2_hrl.csv`, "
           "`learners.csv`, `families.csv`, `claims.csv`\n";
    md_ << "- `ompl/*.log`: OMPL benchmark logs, one a scene\n";
    for (const auto& n : options_.notes) md_ << "- " << n << "\n";
    if (!options_.figures.empty()) {
      md_ << "- figures:";
      for (const auto& f : options_.figures) md_ << " `" << f << "`";
      md_ << "\n";
    }
  }

  bool HasFigure(const std::string& file) const {
    return std::find(options_.figures.begin(), options_.figures.end(), file) !=
           options_.figures.end();
  }

  const std::string& dir_;
  const ExperimentInfo& info_;
  const std::vector<Run>& runs_;
  const ReportOptions& options_;
  const Index index_;
  Csv claims_csv_;  ///< the Figures 8-9 statements and the directional claims share it
  std::ostringstream md_;
};

}  // namespace

void WriteReport(const std::string& dir, const ExperimentInfo& info, const std::vector<Run>& runs,
                 const ReportOptions& options) {
  const std::string bad = options.Validate();
  if (!bad.empty()) throw std::runtime_error("report options: " + bad);
  ReportWriter(dir, info, runs, options).Write();
}

}  // namespace planbench::results
