#include "results/report_claims.h"

#include <set>

#include "results/report_context.h"

namespace planbench::results {
namespace report {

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

std::string VerdictText(Verdict v, const TestResult* t) {
  std::string s = ToString(v);
  if (t && v == Verdict::kOppositeDirection) s += ", p = " + PValue(t->test.p);
  return s;
}

std::string EffectText(const TestResult& t) {
  if (t.n_base == 0 || t.n_other == 0) return "-";
  if (t.ratio) {
    return Ratio(t.effect.estimate) + " [" + Ratio(t.effect.ci.low) + ", " +
           Ratio(t.effect.ci.high) + "] (ratio of medians)";
  }
  return ChangeText(t.effect.estimate, t.effect.ci) + " (change of means)";
}

std::vector<TestResult> EvaluateClaim(const paper::Claim& claim, const std::string& scene,
                                      const std::vector<Run>& runs, const ExperimentInfo& info,
                                      const ReportOptions& options) {
  std::vector<TestResult> results;
  for (const auto& pt : claim.tests) {
    results.push_back(
        EvaluateTest(pt.base, pt.other, pt.metric, pt.expected_sign, scene, runs, info, options));
  }
  return results;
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

const std::vector<std::string>& TestHeader() {
  static const std::vector<std::string> header = {"test",
                                                  "paper change",
                                                  "ours: effect judged [95% CI]",
                                                  "ours: change of means [95% CI]",
                                                  "Cliff's delta",
                                                  "p (Mann-Whitney)",
                                                  "n (other / base)",
                                                  "verdict"};
  return header;
}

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

const std::vector<std::string>& ClaimCsvHeader() {
  static const std::vector<std::string> header = {"claim",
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
  return header;
}

}  // namespace report

using report::Absence;
using report::Fmt;
using report::Index;
using report::Planned;
using report::Present;
using report::PValue;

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

namespace {

// P1 when some run of `labels` is on P1 (the paper's scene), else the first scene they ran on.
std::string SceneOfLabels(const ExperimentInfo& info, const std::set<std::string>& labels) {
  std::string first;
  for (const auto& r : info.runs) {
    if (!labels.count(r.label)) continue;
    // The paper's comparisons are of static queries: a closed-loop drive among movers is not one.
    const geometry::SceneSpec* spec = info.Scene(r.scene);
    if (spec && !spec->moving.empty()) continue;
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

}  // namespace planbench::results
