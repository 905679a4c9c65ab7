#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "results/report/sections.h"

namespace planbench::results::report {

namespace {

/// "8 exact, 2 timeout" for the statuses of some runs.
std::string StatusCounts(const std::vector<const Run*>& runs) {
  std::map<std::string, int> counts;
  for (const Run* r : runs) ++counts[r->status];
  std::string s;
  for (const auto& [status, n] : counts)
    s += (s.empty() ? "" : ", ") + std::to_string(n) + " " + status;
  return s;
}

/// The test scenes: those where a configuration that trains on a train set ran.
std::vector<std::string> TestScenes(const ExperimentInfo& info) {
  std::set<std::string> trained;
  for (const auto& c : info.configs) {
    if (!c.train_set.empty()) trained.insert(c.label);
  }
  std::vector<std::string> scenes;
  for (const auto& scene : info.scenes) {
    for (const ConfigInfo* c : ConfigsOn(info, scene.name)) {
      if (trained.count(c->label)) {
        scenes.push_back(scene.name);
        break;
      }
    }
  }
  return scenes;
}

/// The A* optimum of each test scene that has one: the median length of astar's solved runs
/// there (astar is deterministic: every seed has the same path).
std::map<std::string, double> Optima(const ReportContext& ctx,
                                     const std::vector<std::string>& scenes) {
  std::map<std::string, double> optimum;
  for (const auto& scene : scenes) {
    for (const ConfigInfo* c : ConfigsOn(ctx.info, scene)) {
      if (c->method != "astar" || c->smooth) continue;
      const auto lengths = SolvedValues(ctx.index.Find(scene, c->label), "path_length");
      if (!lengths.empty()) {
        optimum[scene] = Median(lengths);
        break;
      }
    }
  }
  return optimum;
}

/// One configuration's row of the table and of generalisation.csv, over the test scenes.
void AddRow(const ReportContext& ctx, const ConfigInfo& c, const std::vector<std::string>& scenes,
            const std::map<std::string, double>& optimum,
            std::vector<std::vector<std::string>>& rows, Csv& csv) {
  int runs = 0, solved = 0, collisions = 0;
  std::vector<double> ratios, times;
  for (const auto& scene : scenes) {
    for (const Run* r : ctx.index.Find(scene, c.label)) {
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
  const auto trainings = TrainingsOf(ctx.options, c.label);
  std::vector<double> train_s, episodes;
  for (const Run* t : trainings) {
    if (t->train_s) train_s.push_back(*t->train_s);
    if (t->episodes) episodes.push_back(*t->episodes);
  }
  std::string training = "-";
  if (!c.train_set.empty()) {
    training = train_s.empty() ? "no record (" + std::to_string(trainings.size()) + ")"
                               : Fmt(Median(train_s)) + " [" +
                                     Fmt(*std::min_element(train_s.begin(), train_s.end())) + ", " +
                                     Fmt(*std::max_element(train_s.begin(), train_s.end())) +
                                     "] (" + StatusCounts(trainings) + ")";
  }
  std::vector<double> sorted = ratios;
  std::sort(sorted.begin(), sorted.end());
  rows.push_back({c.label, Settings(c), c.train_set.empty() ? "-" : c.train_set,
                  std::to_string(solved) + "/" + std::to_string(runs), std::to_string(collisions),
                  MedianCell(ratios), times.empty() ? "-" : Fmt(Median(times)), training,
                  episodes.empty() ? "-" : Fmt(Median(episodes))});
  csv.Row({c.label, c.method, c.train_set, std::to_string(scenes.size()), std::to_string(runs),
           std::to_string(solved), std::to_string(collisions),
           Num(sorted.empty() ? NAN : QuantileSorted(sorted, 0.5)),
           Num(sorted.empty() ? NAN : QuantileSorted(sorted, 0.25)),
           Num(sorted.empty() ? NAN : QuantileSorted(sorted, 0.75)), std::to_string(sorted.size()),
           Num(times.empty() ? NAN : Median(times)), std::to_string(trainings.size()),
           StatusCounts(trainings), Num(train_s.empty() ? NAN : Median(train_s)),
           Num(train_s.empty() ? NAN : *std::min_element(train_s.begin(), train_s.end())),
           Num(train_s.empty() ? NAN : *std::max_element(train_s.begin(), train_s.end())),
           Num(episodes.empty() ? NAN : Median(episodes))});
}

}  // namespace

void Generalisation(ReportContext& ctx) {
  if (ctx.info.train_sets.empty()) return;
  const std::vector<std::string> scenes = TestScenes(ctx.info);
  if (scenes.empty()) return;
  const std::map<std::string, double> optimum = Optima(ctx, scenes);
  std::vector<const ConfigInfo*> configs;
  for (const auto& c : ctx.info.configs) {
    for (const auto& scene : scenes) {
      if (Planned(ctx.info, scene, c.label) > 0) {
        configs.push_back(&c);
        break;
      }
    }
  }
  ctx.md << "## Generalisation\n\n";
  ctx.md << "Trained on one set of scenes, tested unchanged on " << scenes.size()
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
  for (const auto& t : ctx.info.train_sets) {
    ctx.md << "- train set `" << t.name << "`: " << t.scenes.size() << " scenes (";
    for (size_t i = 0; i < t.scenes.size(); ++i) ctx.md << (i ? ", " : "") << t.scenes[i];
    ctx.md << ")\n";
  }
  ctx.md << "\n";
  Csv csv(ctx.dir + "/generalisation.csv",
          {"label", "method", "train_set", "test_scenes", "runs", "solved", "collisions",
           "length_ratio_median", "length_ratio_q1", "length_ratio_q3", "length_ratio_values",
           "query_time_median_s", "trainings", "training_statuses", "train_s_median", "train_s_min",
           "train_s_max", "train_episodes_median"});
  std::vector<std::vector<std::string>> rows;
  for (const ConfigInfo* c : configs) {
    AddRow(ctx, *c, scenes, optimum, rows, csv);
  }
  ctx.md << Table({"label", "method and settings", "trained on", "solved", "collisions",
                   "length / A*: median [q1, q3] (n)", "query time, s (median)",
                   "training time, s: median [min, max] (statuses)", "training episodes (median)"},
                  rows);
}

}  // namespace planbench::results::report
