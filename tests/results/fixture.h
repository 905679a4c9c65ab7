#pragma once
// A synthetic experiment for the results tests: the paper's scene P1 (and P2, P3 for Table 2),
// the Table 1 rows M1..M6 of a learner, a sampling and a grid planner, two paper learners, and
// records drawn from seeded distributions whose means follow the paper's directions where a
// test needs them to. Test data only: no method produced it.

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "results/experiment_info.h"
#include "results/run.h"

namespace planbench::results::testing {

struct Fixture {
  ExperimentInfo info;
  std::vector<nlohmann::json> records;
  std::vector<Run> runs;
};

inline geometry::SceneSpec PaperScene(const std::string& name) {
  geometry::SceneSpec s;
  s.name = name;
  s.source = "built-in " + name;
  s.bounds = {0, 0, 200, 200};
  s.start = {5, 5, 0};
  s.goal = name == "P3" ? geometry::Vec2{195, 195} : geometry::Vec2{5, 195};
  s.obstacles = {geometry::Box{0, 40, 120, 55}, geometry::Box{80, 90, 200, 105},
                 geometry::Box{20, 135, 60, 165}, geometry::Box{100, 140, 140, 180},
                 geometry::Box{150, 20, 180, 60}};
  return s;
}

inline ConfigInfo Config(const std::string& label, const std::string& method,
                         const std::string& family, bool anytime = false) {
  ConfigInfo c;
  c.label = label;
  c.method = method;
  c.family = family;
  c.anytime = anytime;
  c.params = {{"alpha", "0.1"}};
  c.budget.time_limit_s = 10;
  return c;
}

/// Mean of each metric for a label; the noise is 5% of it.
struct Means {
  double time, conv_time, episodes, length, corner, reward;
};

/// Adds synthetic records to a fixture, each metric drawn around its mean with 5% noise.
class RecordMaker {
 public:
  RecordMaker(Fixture& f, uint64_t seed) : f_(f), rng_(seed) {}

  /// One run's record; `extra` goes into the record's extra (a learner's control steps, ...).
  void Add(const std::string& label, const std::string& method, const std::string& scene, int seed,
           const Means& m, bool learner, bool anytime, bool solved,
           const std::map<std::string, double>& extra = {}) {
    const geometry::Path path = {{5, 5, 0},    {130, 15, 0}, {130, 75, 0}, {70, 80, 0},
                                 {75, 125, 0}, {80, 185, 0}, {5, 195, 0}};
    auto noisy = [&](double mean) {
      return std::normal_distribution<double>(mean, 0.05 * std::abs(mean))(rng_);
    };
    nlohmann::json r;
    r["method"] = method;
    r["label"] = label;
    r["scene"] = scene;
    r["seed"] = seed;
    r["status"] = solved ? "exact" : "timeout";
    r["solved"] = solved;
    r["reaches_goal"] = solved;
    r["path_valid"] = solved ? nlohmann::json(true) : nlohmann::json();
    r["planning_time_s"] = noisy(m.time);
    r["memory_mb"] = noisy(20.0);
    nlohmann::json p = nlohmann::json::array();
    if (solved) {
      for (const auto& q : path) p.push_back({q.x, q.y, q.theta});
    }
    r["path"] = p;
    auto metric = [&](double v) { return solved ? nlohmann::json(noisy(v)) : nlohmann::json(); };
    r["path_length"] = metric(m.length);
    r["path_length_lattice"] =
        solved ? nlohmann::json(r["path_length"].get<double>() / 5.0) : nlohmann::json();
    r["path_steps"] = solved ? nlohmann::json(std::lround(r["path_length"].get<double>() / 5.0))
                             : nlohmann::json();
    r["total_corner_rad"] = metric(m.corner);
    r["min_clearance"] = metric(3.0);
    // A planner's convergence_time_s is the time of its first solution (CONTRACTS.md): the
    // first progress sample of an anytime planner, the planning time of the others.
    r["convergence_time_s"] = !solved   ? nlohmann::json()
                              : learner ? nlohmann::json(noisy(m.conv_time))
                              : anytime ? nlohmann::json(0.1)
                                        : r["planning_time_s"];
    r["convergence_episodes"] =
        learner && solved ? nlohmann::json(std::lround(noisy(m.episodes))) : nlohmann::json();
    r["last_improvement_s"] = anytime ? nlohmann::json(noisy(m.time) * 0.8) : nlohmann::json();
    r["cumulative_reward"] = learner ? nlohmann::json(noisy(m.reward)) : nlohmann::json();
    r["params"] = {{"alpha", "0.1"}};
    if (learner) {
      nlohmann::json curve = nlohmann::json::array();
      for (int e = 1; e <= 40; ++e) {
        curve.push_back({e, 0.01 * e, -100.0 + 2.0 * e + noisy(5.0), 200 - 3 * e, e > 30});
      }
      r["learning_curve"] = curve;
    }
    if (anytime) {
      r["progress"] = {{0.1, 260.0}, {0.5, 230.0}, {0.9, 215.0}};
      r["extra"] = {{"graph states", 1200}, {"order", 3}};
    }
    for (const auto& [key, value] : extra) r["extra"][key] = value;
    if (!solved) r["note"] = "synthetic timeout";
    f_.records.push_back(r);
    f_.info.runs.push_back({label, scene, static_cast<uint64_t>(seed)});
    f_.runs.push_back(RunFromJson(r));
  }

 private:
  Fixture& f_;
  std::mt19937_64 rng_;
};

inline Fixture MakeFixture(int seeds) {
  Fixture f;
  f.info.name = "fixture";
  f.info.file = "fixture.yaml";
  f.info.scenes = {PaperScene("P1"), PaperScene("P2"), PaperScene("P3")};
  const std::vector<std::pair<std::string, Means>> learners = {
      // Directions as the paper's claims 1-3 and 5; M5 equals M1 in convergence time (claim 4
      // must not hold).
      {"M1", {2.0, 1.9, 680, 190, 21.7, -40}},         {"M2", {2.8, 2.7, 630, 165, 10.2, -38}},
      {"M3", {0.9, 0.85, 275, 170, 5.7, -30}},         {"M4", {1.5, 1.4, 340, 165, 4.6, -31}},
      {"M5", {2.0, 1.9, 560, 190, 21.8, -39}},         {"M6", {0.2, 0.17, 155, 160, 4.5, -20}},
      {"q-learning", {3.0, 2.5, 700, 195, 20.0, -45}}, {"ddqn", {1.5, 1.2, 300, 170, 8.0, -25}}};
  for (const auto& [label, m] : learners) {
    f.info.configs.push_back(Config(label, "q-learning", "learner"));
    f.info.configs.back().method = label == "ddqn" ? "ddqn" : "q-learning";
  }
  f.info.configs.push_back(Config("rrt-star", "rrt-star", "sampling", true));
  f.info.configs.push_back(Config("astar", "astar", "grid"));
  f.info.missing = {{"hrl-ddpg", "hrl-ddpg", "paper.yaml:30"}, {"dqn", "dqn", "paper.yaml:27"}};

  RecordMaker maker(f, 7);
  for (int seed = 1; seed <= seeds; ++seed) {
    for (const auto& [label, m] : learners) {
      // One M1 run does not solve: its path metrics must be counted as missing.
      const bool solved = !(label == "M1" && seed == 2);
      maker.Add(label, label == "ddqn" ? "ddqn" : "q-learning", "P1", seed, m, true, false, solved);
    }
    maker.Add("rrt-star", "rrt-star", "P1", seed, {1.0, 0, 0, 180, 3.0, 0}, false, true, true);
    maker.Add("astar", "astar", "P1", seed, {0.01, 0, 0, 200, 2.4, 0}, false, false, true);
    for (const char* scene : {"P2", "P3"})
      maker.Add("M6", "q-learning", scene, seed, learners[5].second, true, false, true);
  }
  return f;
}

/// Adds hrl-ddpg's Table 1 rows hrl-M1..hrl-M6 on P1 (hrl-M6 on P2 and P3 too), whose means
/// follow the directions of claims 1-5, and the learners dqn, ddpg and hrl-ddpg on P1, in the
/// order of claim 6 (hrl-ddpg < ddqn < dqn < q-learning in convergence time and path steps).
/// dqn and hrl-ddpg are then no longer missing from the build.
inline void AddHrlRuns(Fixture& f, int seeds) {
  const std::vector<std::pair<std::string, Means>> rows = {
      {"hrl-M1", {3.0, 1.5, 300, 200, 20.0, -30}}, {"hrl-M2", {3.2, 1.6, 290, 175, 9.0, -29}},
      {"hrl-M3", {1.5, 0.7, 120, 178, 6.0, -25}},  {"hrl-M4", {1.6, 0.75, 130, 176, 4.5, -24}},
      {"hrl-M5", {2.0, 0.8, 260, 200, 20.5, -28}}, {"hrl-M6", {0.5, 0.15, 80, 170, 4.3, -18}}};
  for (const auto& [label, m] : rows)
    f.info.configs.push_back(Config(label, "hrl-ddpg", "learner"));
  const std::vector<std::pair<std::string, Means>> learners = {
      {"dqn", {2.0, 1.8, 400, 182, 10.0, -30}},
      {"ddpg", {6.0, 4.0, 900, 230, 9.0, -50}},
      {"hrl-ddpg", {1.0, 0.5, 150, 120, 4.0, -15}}};
  for (const auto& [label, m] : learners) f.info.configs.push_back(Config(label, label, "learner"));
  f.info.missing.clear();
  RecordMaker maker(f, 11);
  for (int seed = 1; seed <= seeds; ++seed) {
    // A loaded controller: its training happened before the run.
    const std::map<std::string, double> hrl_extra = {
        {"control_steps", 400.0 + seed}, {"controller_train_s", 0.0}, {"options", 14}};
    for (const auto& [label, m] : rows)
      maker.Add(label, "hrl-ddpg", "P1", seed, m, true, false, true, hrl_extra);
    for (const char* scene : {"P2", "P3"})
      maker.Add("hrl-M6", "hrl-ddpg", scene, seed, rows[5].second, true, false, true, hrl_extra);
    maker.Add("dqn", "dqn", "P1", seed, learners[0].second, true, false, true);
    maker.Add("ddpg", "ddpg", "P1", seed, learners[1].second, true, false, true,
              {{"rollout_steps", 300.0 + seed}});
    maker.Add("hrl-ddpg", "hrl-ddpg", "P1", seed, learners[2].second, true, false, true, hrl_extra);
  }
}

/// A fresh directory under /tmp, removed with its contents at the end.
class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/planbench-results-XXXXXX";
    path_ = ::mkdtemp(tmpl);
  }
  ~TempDir() {
    const std::string cmd = "rm -rf '" + path_ + "'";
    [[maybe_unused]] const int rc = std::system(cmd.c_str());
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// Writes the fixture as a run directory holds it: experiment.json and records.jsonl.
inline void WriteRunDirectory(const std::string& dir, const Fixture& f) {
  std::ofstream(dir + "/experiment.json") << ToJson(f.info).dump();
  std::ofstream records(dir + "/records.jsonl");
  for (const auto& r : f.records) records << r.dump() << "\n";
}

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace planbench::results::testing
