#include <algorithm>
#include <cmath>
#include <map>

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

/// The median of some values, NAN for none.
double MedianOr(const std::vector<double>& v) { return v.empty() ? NAN : Median(v); }

/// One query (scene) of a configuration against the baselines: the medians of each side.
struct Query {
  std::string scene;
  int runs = 0, solved = 0, collided = 0, rrt_runs = 0, rrt_found = 0, astar_runs = 0,
      astar_solved = 0;
  double time = NAN;      ///< median planning time of the solved runs
  double time_all = NAN;  ///< median planning time of all runs: a wrong answer costs its time
  double first = NAN;     ///< rrt-star's median time to its first solution
  double astar = NAN;     ///< astar's median planning time (solved runs)
  double ratio = NAN, ratio_astar = NAN;
};

/// The queries of `c`: the scenes where both it and `rrt` had runs planned, in the
/// experiment's order; `astar` (may be null) beside them where it ran.
std::vector<Query> Queries(const ReportContext& ctx, const ConfigInfo& c, const ConfigInfo& rrt,
                           const ConfigInfo* astar) {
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
    q.collided = static_cast<int>(
        std::count_if(g.begin(), g.end(), [](const Run* r) { return Collided(*r); }));
    q.rrt_runs = static_cast<int>(b.size());
    const auto firsts = Present(b, "convergence_time_s");
    q.rrt_found = static_cast<int>(firsts.size());
    q.time = MedianOr(SolvedValues(g, "planning_time_s"));
    q.time_all = MedianOr(Present(g, "planning_time_s"));
    q.first = MedianOr(firsts);
    if (std::isfinite(q.time) && std::isfinite(q.first) && q.first > 0) q.ratio = q.time / q.first;
    if (astar && Planned(ctx.info, scene.name, astar->label) > 0) {
      const Group& a = ctx.index.Find(scene.name, astar->label);
      q.astar_runs = static_cast<int>(a.size());
      q.astar_solved = Successes(a);
      q.astar = MedianOr(SolvedValues(a, "planning_time_s"));
      if (std::isfinite(q.time) && std::isfinite(q.astar) && q.astar > 0)
        q.ratio_astar = q.time / q.astar;
    }
    queries.push_back(q);
  }
  return queries;
}

/// The scenes of some queries: what names a query set.
std::vector<std::string> SceneNames(const std::vector<Query>& queries) {
  std::vector<std::string> names;
  for (const auto& q : queries) names.push_back(q.scene);
  return names;
}

/// "1 query (P1)", "3 queries (P1, P2, P3)", or the first and last of a longer set.
std::string QuerySetName(const std::vector<std::string>& scenes) {
  std::string s = std::to_string(scenes.size()) + (scenes.size() == 1 ? " query (" : " queries (");
  if (scenes.size() <= 5) {
    for (size_t i = 0; i < scenes.size(); ++i) s += (i ? ", " : "") + scenes[i];
  } else {
    s += scenes.front() + " ... " + scenes.back();
  }
  return s + ")";
}

/// "0.04 [0.03, 0.05] over 28 queries" for the per-query ratios, or "-".
std::string RatioCell(const ReportContext& ctx, const std::vector<double>& ratios) {
  if (ratios.empty()) return "-";
  const Interval ci = BootstrapMedianCi(ratios, ctx.options.stats);
  return Fmt(Median(ratios)) + " [" + Fmt(ci.low) + ", " + Fmt(ci.high) + "] over " +
         std::to_string(ratios.size()) + (ratios.size() == 1 ? " query" : " queries");
}

/// A configuration on its query set: what its line and its row of the table say.
struct Summary {
  int runs = 0, solved = 0, collided = 0, solved_queries = 0;
  std::vector<double> ratios, ratios_astar, train_s;
  double time = NAN;   ///< median planning time over the set's solved runs
  double all = NAN;    ///< median planning time over all the set's runs
  double first = NAN;  ///< median over the queries of rrt-star's median first-solution time
  std::string break_even;
};

/// How many queries a trained policy must answer before its training has paid for itself:
/// training time / (rrt-star's first-solution time - its own query time), on the medians; every
/// query costs a fresh rrt-star its first solution, and the policy its query time. Time alone:
/// the line beside it says how many of those answers were right.
std::string BreakEven(const Summary& s) {
  if (s.train_s.empty()) return "-";
  const double train = Median(s.train_s);
  if (!std::isfinite(s.all) || !std::isfinite(s.first)) return "no query times";
  const double saved = s.first - s.all;
  if (saved <= 0) return "never (a query takes longer than rrt-star's first solution)";
  return std::to_string(static_cast<long long>(std::ceil(train / saved))) + " queries";
}

Summary Summarise(const ReportContext& ctx, const ConfigInfo& c,
                  const std::vector<Query>& queries) {
  Summary s;
  std::vector<double> solved_times, all_times, firsts;
  for (const auto& q : queries) {
    s.runs += q.runs;
    s.solved += q.solved;
    s.collided += q.collided;
    if (q.solved > 0) ++s.solved_queries;
    if (std::isfinite(q.ratio)) s.ratios.push_back(q.ratio);
    if (std::isfinite(q.ratio_astar)) s.ratios_astar.push_back(q.ratio_astar);
    if (std::isfinite(q.first)) firsts.push_back(q.first);
    for (const Run* r : ctx.index.Find(q.scene, c.label)) {
      const auto t = r->Value("planning_time_s");
      if (!t) continue;
      all_times.push_back(*t);
      if (r->solved) solved_times.push_back(*t);
    }
  }
  s.time = MedianOr(solved_times);
  s.all = MedianOr(all_times);
  s.first = MedianOr(firsts);
  for (const Run* t : TrainingsOf(ctx.options, c.label)) {
    if (t->train_s) s.train_s.push_back(*t->train_s);
  }
  s.break_even = BreakEven(s);
  return s;
}

/// Where a configuration's policy came from, for its row.
std::string PolicySource(const ConfigInfo& c) {
  if (!c.train_set.empty()) return "trained on " + c.train_set;
  const auto it = c.params.find(c.policy_parameter);
  return c.policy_parameter + "=" + (it == c.params.end() ? "" : it->second);
}

/// The line of `c` on its query set.
std::string Line(const ReportContext& ctx, const ConfigInfo& c, const ConfigInfo& rrt,
                 const ConfigInfo* astar, const std::vector<Query>& queries, const Summary& s) {
  std::string line = "- **" + c.label + "** (" + Settings(c) + "; " + PolicySource(c) +
                     "): solved " + std::to_string(s.solved) + " of " + std::to_string(s.runs) +
                     " runs (" + std::to_string(s.solved_queries) + " of " +
                     std::to_string(queries.size()) + " queries), " + std::to_string(s.collided) +
                     " colliding; median query time " +
                     (std::isfinite(s.time) ? Fmt(s.time) + " s over the solved runs" : "-") +
                     (std::isfinite(s.all) ? " (" + Fmt(s.all) + " s over all runs)" : "") +
                     "; per query against `" + rrt.label + "`'s first solution ";
  line += s.ratios.empty() ? "no query has both times"
                           : "median ratio **" + RatioCell(ctx, s.ratios) + "**";
  if (astar) {
    line += ", against `" + astar->label + "` ";
    line += s.ratios_astar.empty() ? "no query has both times"
                                   : "median ratio " + RatioCell(ctx, s.ratios_astar);
  }
  if (!s.train_s.empty()) {
    line += "; its training, apart: median " + Fmt(Median(s.train_s)) + " s over " +
            std::to_string(s.train_s.size()) + " seeds; break-even against `" + rrt.label +
            "`: " + s.break_even;
  }
  return line + ".";
}

}  // namespace

void AmortisedPlanning(ReportContext& ctx) {
  const ConfigInfo* rrt = nullptr;
  const ConfigInfo* astar = nullptr;
  for (const auto& c : ctx.info.configs) {
    if (c.method == "rrt-star" && !c.smooth && (!rrt || c.label == "rrt-star")) rrt = &c;
    if (c.method == "astar" && !c.smooth && (!astar || c.label == "astar")) astar = &c;
  }
  std::vector<const ConfigInfo*> loaded;
  for (const auto& c : ctx.info.configs) {
    if (LoadsPolicy(c)) loaded.push_back(&c);
  }
  if (!rrt || loaded.empty()) return;
  // The configurations grouped by the queries they answered (with rrt-star beside), in the
  // order the sets first appear: one set's lines and table read together.
  std::vector<std::vector<std::string>> sets;
  std::map<std::vector<std::string>, std::vector<std::pair<const ConfigInfo*, std::vector<Query>>>>
      by_set;
  for (const ConfigInfo* c : loaded) {
    std::vector<Query> queries = Queries(ctx, *c, *rrt, astar);
    if (queries.empty()) continue;
    const auto names = SceneNames(queries);
    if (!by_set.count(names)) sets.push_back(names);
    by_set[names].push_back({c, std::move(queries)});
  }
  if (sets.empty()) return;
  ctx.md << "## Amortised planning\n\n";
  ctx.md << "A learner that loads a policy learned before (its training on the train scenes, a "
            "policy file, or hrl-ddpg's built-in controller, whose high level still learns on "
            "each query) plans a new query without that training. The configurations are "
            "grouped by their query set, the scenes they answered with `"
         << rrt->label
         << "` beside. Per query: the configuration's planning time, the median over its solved "
            "runs, against `"
         << rrt->label
         << "`'s time to its first solution (`convergence_time_s`, the median over its runs "
            "that found one)"
         << (astar ? " and against `" + astar->label + "`'s planning time (its solved runs)"
                   : std::string())
         << "; the ratio, and its median over the queries with a "
         << Fmt(100 * ctx.options.stats.confidence) << "% percentile-bootstrap interval (queries "
         << "resampled, " << ctx.options.stats.resamples
         << " resamples). A ratio below 1: the loaded policy answers faster. A fast wrong answer "
            "is no win: each line gives the runs solved and those whose path or rollout "
            "collides beside the times. The training time stays apart; the break-even count is "
            "how many queries the policy must answer before its training has paid for itself "
            "against `"
         << rrt->label
         << "`: median training time / (median first-solution time - median query time over "
            "all runs), rounded up, on time alone.\n\n";
  Csv csv(ctx.dir + "/amortised.csv",
          {"label", "baseline", "query_set", "scene", "runs", "solved", "collided",
           "planning_time_median_s", "planning_time_all_median_s", "baseline_runs",
           "baseline_found", "first_solution_median_s", "ratio", "astar_runs", "astar_solved",
           "astar_time_median_s", "ratio_astar"});
  for (const auto& names : sets) {
    const auto& configs = by_set[names];
    const std::string set_name = QuerySetName(names);
    ctx.md << "### " << set_name << "\n\n";
    for (const auto& [c, queries] : configs) {
      const Summary s = Summarise(ctx, *c, queries);
      ctx.md << Line(ctx, *c, *rrt, astar, queries, s) << "\n";
      for (const auto& q : queries) {
        csv.Row({c->label, rrt->label, set_name, q.scene, std::to_string(q.runs),
                 std::to_string(q.solved), std::to_string(q.collided), Num(q.time), Num(q.time_all),
                 std::to_string(q.rrt_runs), std::to_string(q.rrt_found), Num(q.first),
                 Num(q.ratio), std::to_string(q.astar_runs), std::to_string(q.astar_solved),
                 Num(q.astar), Num(q.ratio_astar)});
      }
    }
    ctx.md << "\n";
    // Per query: the baselines once, then each configuration's solved runs and time.
    std::vector<std::string> header = {"query", rrt->label + " found",
                                       rrt->label + " first solution, s"};
    if (astar) header.insert(header.end(), {astar->label + " solved", astar->label + " time, s"});
    for (const auto& [c, queries] : configs) {
      header.insert(header.end(), {c->label + " solved (collided)", c->label + " time, s",
                                   c->label + " / " + rrt->label});
    }
    std::vector<std::vector<std::string>> rows;
    for (size_t i = 0; i < names.size(); ++i) {
      const Query& base = configs.front().second[i];
      std::vector<std::string> row = {
          base.scene, std::to_string(base.rrt_found) + "/" + std::to_string(base.rrt_runs),
          std::isfinite(base.first) ? Fmt(base.first) : "-"};
      if (astar) {
        row.push_back(std::to_string(base.astar_solved) + "/" + std::to_string(base.astar_runs));
        row.push_back(std::isfinite(base.astar) ? Fmt(base.astar) : "-");
      }
      for (const auto& [c, queries] : configs) {
        const Query& q = queries[i];
        row.push_back(std::to_string(q.solved) + "/" + std::to_string(q.runs) + " (" +
                      std::to_string(q.collided) + ")");
        row.push_back(std::isfinite(q.time) ? Fmt(q.time) : "-");
        row.push_back(std::isfinite(q.ratio) ? Fmt(q.ratio) : "-");
      }
      rows.push_back(row);
    }
    ctx.md << Table(header, rows);
  }
}

}  // namespace planbench::results::report
