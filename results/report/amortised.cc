#include <cmath>

#include "results/report/sections.h"

namespace planbench::results::report {

namespace {

/// Whether a learner plans with a policy it did not learn in the run: one its training saved
/// (train_scenes), or one its policy parameter names (a file, or hrl-ddpg's `controller`
/// builtin; `train` trains one first, and is not amortised).
bool LoadsPolicy(const ConfigInfo& c) {
  if (!c.train_set.empty()) return true;
  if (c.policy_parameter.empty()) return false;
  const auto it = c.params.find(c.policy_parameter);
  return it != c.params.end() && !it->second.empty() && it->second != "train";
}

/// One query (scene) of a configuration against the baseline: the medians of both sides.
struct Query {
  std::string scene;
  int runs = 0, solved = 0, rrt_runs = 0, rrt_found = 0;
  double time = NAN, first = NAN, ratio = NAN;
};

/// The queries of `c`: the scenes where both it and `rrt` had runs planned.
std::vector<Query> Queries(const ReportContext& ctx, const ConfigInfo& c, const ConfigInfo& rrt) {
  std::vector<Query> queries;
  for (const auto& scene : ctx.info.scenes) {
    if (Planned(ctx.info, scene.name, c.label) == 0 ||
        Planned(ctx.info, scene.name, rrt.label) == 0)
      continue;
    Query q;
    q.scene = scene.name;
    const Group& g = ctx.index.Find(scene.name, c.label);
    const Group& b = ctx.index.Find(scene.name, rrt.label);
    q.runs = static_cast<int>(g.size());
    q.solved = Successes(g);
    q.rrt_runs = static_cast<int>(b.size());
    const auto times = SolvedValues(g, "planning_time_s");
    const auto firsts = Present(b, "convergence_time_s");
    q.rrt_found = static_cast<int>(firsts.size());
    if (!times.empty()) q.time = Median(times);
    if (!firsts.empty()) q.first = Median(firsts);
    if (std::isfinite(q.time) && std::isfinite(q.first) && q.first > 0) q.ratio = q.time / q.first;
    queries.push_back(q);
  }
  return queries;
}

/// The line of `c` against `rrt` over its queries, and their rows of amortised.csv.
void QueriesLine(ReportContext& ctx, const ConfigInfo& c, const ConfigInfo& rrt,
                 const std::vector<Query>& queries, Csv& csv) {
  std::vector<double> ratios;
  int solved_queries = 0;
  for (const auto& q : queries) {
    if (std::isfinite(q.ratio)) ratios.push_back(q.ratio);
    if (q.solved > 0) ++solved_queries;
    csv.Row({c.label, rrt.label, q.scene, std::to_string(q.runs), std::to_string(q.solved),
             Num(q.time), std::to_string(q.rrt_runs), std::to_string(q.rrt_found), Num(q.first),
             Num(q.ratio)});
  }
  ctx.md << "- **" << c.label << "** (" << Settings(c) << ") against `" << rrt.label << "` on "
         << queries.size() << " queries: ";
  if (ratios.empty()) {
    ctx.md << "no query has both times (" << solved_queries << " solved by " << c.label << ")";
  } else {
    const Interval ci = BootstrapMedianCi(ratios, ctx.options.stats);
    ctx.md << "median ratio **" << Fmt(Median(ratios)) << "** [" << Fmt(ci.low) << ", "
           << Fmt(ci.high) << "] over " << ratios.size() << " queries";
  }
  ctx.md << "; " << c.label << " solved " << solved_queries << " of " << queries.size()
         << " queries";
  const auto trainings = TrainingsOf(ctx.options, c.label);
  std::vector<double> train_s;
  for (const Run* t : trainings) {
    if (t->train_s) train_s.push_back(*t->train_s);
  }
  if (!train_s.empty()) {
    ctx.md << "; its training, apart: median " << Fmt(Median(train_s)) << " s over "
           << train_s.size() << " seeds";
  }
  ctx.md << ".\n";
}

}  // namespace

void AmortisedPlanning(ReportContext& ctx) {
  const ConfigInfo* rrt = nullptr;
  for (const auto& c : ctx.info.configs) {
    if (c.method == "rrt-star" && !c.smooth && (!rrt || c.label == "rrt-star")) rrt = &c;
  }
  std::vector<const ConfigInfo*> loaded;
  for (const auto& c : ctx.info.configs) {
    if (LoadsPolicy(c)) loaded.push_back(&c);
  }
  if (!rrt || loaded.empty()) return;
  std::vector<std::pair<const ConfigInfo*, std::vector<Query>>> all;
  for (const ConfigInfo* c : loaded) {
    std::vector<Query> queries = Queries(ctx, *c, *rrt);
    if (!queries.empty()) all.push_back({c, std::move(queries)});
  }
  if (all.empty()) return;
  ctx.md << "## Amortised planning\n\n";
  ctx.md << "A learner that loads a policy learned before (its training on the train scenes, a "
            "policy file, or hrl-ddpg's built-in controller, whose high level still learns on "
            "each query) plans a new query without that training. Per query "
            "(scene): its planning time, the median over its solved runs, against `"
         << rrt->label
         << "`'s time to its first solution (`convergence_time_s`, the median over its runs "
            "that found one); the ratio of the two, and its median over the queries with a "
         << Fmt(100 * ctx.options.stats.confidence) << "% percentile-bootstrap interval (queries "
         << "resampled, " << ctx.options.stats.resamples
         << " resamples). A ratio below 1: the loaded policy answers faster than a fresh "
            "search finds its first path. Queries where either side has no time have no ratio "
            "and are counted apart.\n\n";
  Csv csv(ctx.dir + "/amortised.csv",
          {"label", "baseline", "scene", "runs", "solved", "planning_time_median_s",
           "baseline_runs", "baseline_found", "first_solution_median_s", "ratio"});
  for (const auto& [c, queries] : all) {
    QueriesLine(ctx, *c, *rrt, queries, csv);
  }
  ctx.md << "\n";
  for (const auto& [c, queries] : all) {
    std::vector<std::vector<std::string>> rows;
    for (const auto& q : queries) {
      rows.push_back({q.scene, std::to_string(q.solved) + "/" + std::to_string(q.runs),
                      std::isfinite(q.time) ? Fmt(q.time) : "-",
                      std::to_string(q.rrt_found) + "/" + std::to_string(q.rrt_runs),
                      std::isfinite(q.first) ? Fmt(q.first) : "-",
                      std::isfinite(q.ratio) ? Fmt(q.ratio) : "-"});
    }
    ctx.md << "### " << c->label << " against " << rrt->label << "\n\n";
    ctx.md << Table({"query", c->label + " solved", c->label + " planning time, s",
                     rrt->label + " found", rrt->label + " first solution, s", "ratio"},
                    rows);
  }
}

}  // namespace planbench::results::report
