#include <algorithm>

#include "results/paper.h"
#include "results/report/sections.h"
#include "results/report_claims.h"

namespace planbench::results::report {

namespace {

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

void Claims(ReportContext& ctx) {
  ctx.md << "## The paper's directional claims\n\n";
  ctx.md << "A test **holds** when a two-sided Mann-Whitney U test finds the difference "
            "significant at "
         << Fmt(ctx.options.alpha) << " and the effect's "
         << Fmt(100 * ctx.options.stats.confidence)
         << "% bootstrap interval lies wholly on the claimed side of no change. The effect of a "
            "timing is the ratio of medians, median(other) / median(base), since a few slow runs "
            "on a loaded machine dominate a mean of milliseconds; the effect of any other metric "
            "is the relative change of the means, (other - base) / |base|. A test goes in the "
            "**opposite direction** when the difference is significant against the claim, shows "
            "**no significant difference** when p >= "
         << Fmt(ctx.options.alpha)
         << " or the interval includes no change, and is **not testable** when a configuration "
            "is missing or too few runs exist for any outcome to reach p < "
         << Fmt(ctx.options.alpha)
         << ". A claim takes the worst verdict of its tests. Cliff's delta is P(other > base) - "
            "P(other < base). The paper makes claims 1-5 for its DDPG-HRL agent: each is tested "
            "on our q-learning's Table 1 (M1..M6) and, as \"Claim N (hrl-ddpg)\", on hrl-ddpg's "
            "(hrl-M1..hrl-M6); claim 6 on the learner comparison.\n\n";
  const std::string t1 = Table1Scene(ctx.info), learners = LearnerScene(ctx.info),
                    hrl_t1 = HrlTable1Scene(ctx.info);
  // Each claim, then its hrl-ddpg twin (claims 1-5), so that the two verdicts read together.
  std::vector<std::pair<const paper::Claim*, std::string>> order;
  for (const auto& claim : paper::DirectionalClaims()) {
    order.push_back({&claim, ComparesLearners(claim) ? learners : t1});
    for (const auto& h : paper::HrlTable1Claims()) {
      if (std::string(h.id) == std::string(claim.id) + " (hrl-ddpg)") order.push_back({&h, hrl_t1});
    }
  }
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> verdicts;
  for (const auto& [claim_ptr, scene] : order) {
    const paper::Claim& claim = *claim_ptr;
    const std::vector<TestResult> results =
        EvaluateClaim(claim, scene, ctx.runs, ctx.info, ctx.options);
    for (size_t i = 0; i < results.size(); ++i) {
      auto row = TestRow(results[i], claim.tests[i]);
      row.insert(row.begin(), claim.id);
      rows.push_back(row);
    }
    ClaimCsvRows(ctx.claims_csv, claim, results);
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
  for (const auto& v : verdicts) ctx.md << v << "\n";
  ctx.md << "\n";
  std::vector<std::string> header = TestHeader();
  header.insert(header.begin(), "claim");
  ctx.md << Table(header, rows);
}

}  // namespace planbench::results::report
