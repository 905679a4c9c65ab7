#include <algorithm>
#include <map>
#include <optional>
#include <tuple>

#include "results/report/sections.h"

namespace planbench::results::report {

namespace {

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

}  // namespace

void Families(ReportContext& ctx) {
  Csv csv(ctx.dir + "/families.csv", {"scene", "family", "configurations", "runs", "solved",
                                      "fastest", "median_time_to_solution_s", "shortest",
                                      "mean_path_length", "smoothest", "mean_total_corner_rad"});
  ctx.md << "## Sampling planners against learners\n\n";
  // Closed-loop drives among movers are compared in the Moving obstacles section.
  if (std::all_of(ctx.info.scenes.begin(), ctx.info.scenes.end(),
                  [](const geometry::SceneSpec& s) { return !s.moving.empty(); })) {
    ctx.md << "Every scene of this experiment has moving obstacles: its closed-loop drives are "
              "compared in the Moving obstacles section, not here.\n\n";
    return;
  }
  ctx.md << "Per scene and family: the configurations that solve at least half of their runs "
            "compete for fastest, shortest (mean path length, world units) and smoothest (mean "
            "total corner). Fastest is the median over solved runs of `convergence_time_s`: for a "
            "planner the time to its first solution, for a learner the time until its "
            "convergence rule held (training included). Planning time would mislead here: an "
            "anytime planner spends its whole budget improving a path it already has. "
            "Head-to-head lines compare the winners of two families with a Mann-Whitney U test "
            "on their solved runs (Cliff's delta < 0: the first is lower).\n\n";
  for (const auto& scene : ctx.info.scenes) {
    if (!scene.moving.empty()) continue;  // closed-loop drives: the Moving obstacles section
    std::map<std::string, std::vector<const ConfigInfo*>> families;
    for (const ConfigInfo* c : ConfigsOn(ctx.info, scene.name)) families[c->family].push_back(c);
    std::vector<std::vector<std::string>> rows;
    std::map<std::string, std::optional<FamilyPick>> fastest, shortest;
    for (const auto& [family, configs] : families) {
      int total = 0, solved = 0;
      for (const ConfigInfo* c : configs) {
        const Group& g = ctx.index.Find(scene.name, c->label);
        total += static_cast<int>(g.size());
        solved += Successes(g);
      }
      fastest[family] = Best(configs, ctx.index, scene.name, "convergence_time_s", true);
      shortest[family] = Best(configs, ctx.index, scene.name, "path_length", false);
      const auto smoothest = Best(configs, ctx.index, scene.name, "total_corner_rad", false);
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
    ctx.md << "### " << scene.name << "\n\n";
    ctx.md << Table({"family", "configurations", "solved",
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
        const auto a = SolvedValues(ctx.index.Find(scene.name, p->label), key);
        const auto b = SolvedValues(ctx.index.Find(scene.name, l->label), key);
        const MannWhitney mw = MannWhitneyU(a, b);
        ctx.md << "- " << what << ": " << planner_family << " `" << p->label
               << "` against learner `" << l->label << "`: ";
        if (IsTiming(key)) {  // timings by their medians, as the claims
          const Effect r = RatioOfMedians(b, a, ctx.options.stats);
          ctx.md << "median " << Fmt(Median(a)) << " vs " << Fmt(Median(b)) << " (ratio of medians "
                 << Ratio(r.estimate) << " [" << Ratio(r.ci.low) << ", " << Ratio(r.ci.high)
                 << "], planner over learner)";
        } else {
          const RelativeChange ch = RelativeChangeOfMeans(b, a, ctx.options.stats);
          ctx.md << "mean " << Fmt(Mean(a)) << " vs " << Fmt(Mean(b)) << " ("
                 << ChangeText(ch.estimate, ch.ci) << " relative to the learner)";
        }
        ctx.md << ", Cliff's delta " << Fmt(mw.cliffs_delta) << ", p " << PValue(mw.p) << ", n "
               << a.size() << " / " << b.size() << "\n";
        compared = true;
      }
    }
    if (!compared) {
      ctx.md << "No head-to-head on this scene: it needs a learner and a grid or sampling planner "
                "that each solve at least half of their runs.\n";
    }
    ctx.md << "\n";
  }
  const std::string fig = "figures/learners.png";
  if (HasFigure(ctx.options, fig)) {
    ctx.md << "![learners compared](" << fig << ")\n\n";
  }
}

}  // namespace planbench::results::report
