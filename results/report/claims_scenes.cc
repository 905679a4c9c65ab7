#include <algorithm>
#include <string>
#include <vector>

#include "results/paper.h"
#include "results/report/sections.h"
#include "results/report_claims.h"

namespace planbench::results::report {

namespace {

/// One agent's Table 1 claims: q-learning's (claims 1-5 on M1..M6) or hrl-ddpg's (the same
/// on hrl-M1..hrl-M6), with the labels of its rows.
struct Agent {
  std::string name;
  std::vector<const paper::Claim*> claims;
  std::vector<std::string> rows;
};

/// Whether every test of a claim compares two rows of Table 1 (claims 1-5; claim 6 compares
/// learners, which run on one scene only).
bool OnTable1(const paper::Claim& claim) {
  auto is_row = [](const char* label) {
    return std::any_of(paper::Table1().begin(), paper::Table1().end(),
                       [&](const paper::Table1Row& r) { return std::string(label) == r.label; });
  };
  return !claim.tests.empty() &&
         std::all_of(claim.tests.begin(), claim.tests.end(),
                     [&](const paper::Test& t) { return is_row(t.base) && is_row(t.other); });
}

std::vector<Agent> Agents() {
  Agent q{"q-learning", {}, {}}, h{"hrl-ddpg", {}, {}};
  for (const auto& c : paper::DirectionalClaims()) {
    if (OnTable1(c)) q.claims.push_back(&c);
  }
  for (const auto& c : paper::HrlTable1Claims()) h.claims.push_back(&c);
  for (const auto& row : paper::Table1()) {
    q.rows.push_back(row.label);
    h.rows.push_back(paper::kHrlPrefix + std::string(row.label));
  }
  return {q, h};
}

/// The scenes on which the experiment planned runs of every one of `rows`, in its order: a
/// scene where a row is missing would test only some claims, and make every count mean less.
std::vector<std::string> ScenesOfAll(const ExperimentInfo& info,
                                     const std::vector<std::string>& rows) {
  std::vector<std::string> scenes;
  for (const auto& s : info.scenes) {
    if (std::all_of(rows.begin(), rows.end(),
                    [&](const std::string& l) { return Planned(info, s.name, l) > 0; }))
      scenes.push_back(s.name);
  }
  return scenes;
}

/// A verdict in a cell of the wide table; the legend above the table spells each out.
const char* Short(Verdict v) {
  switch (v) {
    case Verdict::kHolds:
      return "holds";
    case Verdict::kOppositeDirection:
      return "opposite";
    case Verdict::kNoSignificantDifference:
      return "n.s.";
    case Verdict::kNotTestable:
      break;
  }
  return "n/t";
}

/// The claim's id without the agent's suffix: "4 (hrl-ddpg)" is claim 4 of hrl-ddpg's row.
std::string ClaimNumber(const paper::Claim& claim) {
  const std::string id = claim.id;
  return id.substr(0, id.find(' '));
}

}  // namespace

void ClaimsAcrossScenes(ReportContext& ctx) {
  std::vector<std::pair<Agent, std::vector<std::string>>> agents;
  size_t widest = 0;
  for (auto& agent : Agents()) {
    auto scenes = ScenesOfAll(ctx.info, agent.rows);
    widest = std::max(widest, scenes.size());
    if (!scenes.empty()) agents.push_back({std::move(agent), std::move(scenes)});
  }
  // One scene is what the claims section already reads: this section adds only the others.
  if (widest < 2) return;
  ctx.md << "## Claims across scenes\n\n";
  ctx.md << "Claims 1-5 of the claims section, each tested with the same tests and verdicts on "
            "every scene where all six Table 1 rows of an agent ran (M1..M6 for q-learning, "
            "hrl-M1..hrl-M6 for hrl-ddpg), rather than on P1 alone: a claim that holds on every "
            "scene is the method's, one that holds on some is the scenes'. A cell is the "
            "claim's verdict on that scene (the worst of its tests): **holds**, **opposite** "
            "(significant against the claim), **n.s.** (no significant difference), **n/t** "
            "(not testable: a row without runs there, or too few runs with a value, e.g. where "
            "no run converged). \"holds on\" counts the scenes where it holds, of those where it "
            "was tested. Every test with its numbers: `claims_scenes.csv` (the columns of "
            "`claims.csv`).\n\n";
  Csv csv(ctx.dir + "/claims_scenes.csv", ClaimCsvHeader());
  for (const auto& [agent, scenes] : agents) {
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> lines;
    for (const paper::Claim* claim : agent.claims) {
      std::vector<std::string> row = {ClaimNumber(*claim), claim->text};
      int holds = 0, opposite = 0, not_significant = 0, not_testable = 0;
      std::vector<std::string> opposite_on;
      for (const auto& scene : scenes) {
        const auto results = EvaluateClaim(*claim, scene, ctx.runs, ctx.info, ctx.options);
        ClaimCsvRows(csv, *claim, results);
        const Verdict v = Combine(results);
        row.push_back(Short(v));
        holds += v == Verdict::kHolds;
        not_significant += v == Verdict::kNoSignificantDifference;
        not_testable += v == Verdict::kNotTestable;
        if (v == Verdict::kOppositeDirection) {
          ++opposite;
          opposite_on.push_back(scene);
        }
      }
      const int tested = static_cast<int>(scenes.size()) - not_testable;
      row.push_back(std::to_string(holds) + " of " + std::to_string(tested));
      rows.push_back(row);
      std::string line = "- **Claim " + ClaimNumber(*claim) + ", " + agent.name + "**: holds on " +
                         std::to_string(holds) + " of " + std::to_string(tested) + " scenes tested";
      if (opposite > 0) {
        line += ", opposite on " + std::to_string(opposite) + " (";
        for (size_t i = 0; i < opposite_on.size(); ++i) line += (i ? ", " : "") + opposite_on[i];
        line += ")";
      }
      if (not_significant > 0)
        line += ", no significant difference on " + std::to_string(not_significant);
      if (not_testable > 0) line += ", not testable on " + std::to_string(not_testable);
      lines.push_back(line + ".");
    }
    ctx.md << "### " << agent.name << " (" << agent.rows.front() << ".." << agent.rows.back()
           << ") on " << scenes.size() << (scenes.size() == 1 ? " scene" : " scenes") << "\n\n";
    for (const auto& l : lines) ctx.md << l << "\n";
    ctx.md << "\n";
    std::vector<std::string> header = {"claim", "text"};
    header.insert(header.end(), scenes.begin(), scenes.end());
    header.push_back("holds on");
    ctx.md << Table(header, rows);
  }
}

}  // namespace planbench::results::report
