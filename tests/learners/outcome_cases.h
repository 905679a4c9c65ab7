#pragma once
// The learner outcome tests of the default suite in one table: the method, its settings, the
// problem, the seeds the default test runs and its budget of episodes. A learner's run is a
// chain of floating-point sums, so another build or processor (the ASan build, another
// -march's vectorisation, -DPLANBENCH_NATIVE=OFF) follows another path from the same seed, and
// its convergence count is in effect that of another seed. A budget that one seed meets in one
// build by a few episodes is therefore no test of the learner but of the build. Every budget
// here is at least twice the largest convergence count over seeds 1-30 in the Release build,
// and outcome_margin_slow_test.cc (`slow`) measures that and fails when a case loses its margin.
// Time is not the budget: the wall-clock limit is a safety net far beyond any run, so that the
// outcome does not depend on the machine's load or the build's speed.

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "geometry/problem.h"
#include "learners/registry.h"
#include "maps/generator.h"
#include "maps/scene.h"
#include "method/method.h"
#include "test_world.h"

namespace planbench::testing {

using Settings = std::vector<std::pair<std::string, std::string>>;

/// The held-out scene of tests/bench/transfer_test.cc's hrl-ddpg test (`generate: {seed: 1001,
/// num_boxes: 0, num_circles: 0, goal: [95, 5]}`).
inline maps::RandomSceneOptions EmptyGeneratedOptions() {
  maps::RandomSceneOptions o;
  o.num_boxes = 0;
  o.num_circles = 0;
  o.goal = {95.0, 5.0};
  return o;
}
constexpr uint64_t kEmptyGeneratedSeed = 1001;

/// One learner outcome of the default tests: `method` with `set` on `problem` converges for each
/// of `seeds` within `max_episodes`, with a collision-free path to the goal.
struct OutcomeCase {
  std::string name;             ///< the key its default test looks it up by
  std::string method;           ///< a registered learner
  Settings set;                 ///< parameters set on it
  std::string problem;          ///< "P1".."P3", "small" (test_world.h), "empty-generated" or
                                ///< tests/resources/scenes/NAME
  std::vector<uint64_t> seeds;  ///< the seeds its default test runs
  long max_episodes;            ///< its budget: at least twice the 30-seed maximum
};

/// Table 1's conditions (PAPER.md), as q-learning's parameters.
inline Settings TableRow(const std::string& row) {
  struct Row {
    const char *name, *actions, *step, *headings, *potential_field;
  };
  static const Row kRows[] = {
      {"M1", "4", "1", "1", "off"},         {"M2", "8", "1", "1", "off"},
      {"M3", "8", "3", "1", "off"},         {"M4", "4", "3", "8", "off"},
      {"M5", "4", "1", "1", "reward+init"}, {"M6", "4", "3", "8", "reward+init"}};
  for (const Row& r : kRows) {
    if (row == r.name) {
      return {{"actions", r.actions},
              {"step", r.step},
              {"headings", r.headings},
              {"potential_field", r.potential_field}};
    }
  }
  throw std::invalid_argument("no Table 1 row " + row);
}

inline std::vector<OutcomeCase> MakeOutcomeCases() {
  std::vector<OutcomeCase> cases;
  for (const char* row : {"M1", "M2", "M3", "M4", "M5", "M6"}) {
    cases.push_back({std::string("q-learning/") + row + "/P1",
                     "q-learning",
                     TableRow(row),
                     "P1",
                     {1, 2},
                     5000});
    for (const char* scene : {"P2", "P3"}) {
      cases.push_back({std::string("q-learning/") + row + "/" + scene,
                       "q-learning",
                       TableRow(row),
                       scene,
                       {3},
                       5000});
    }
  }
  // The step-1 rows pass the corridor that is off the step-3 sub-lattice.
  for (const char* row : {"M1", "M2", "M5"}) {
    cases.push_back({std::string("q-learning/") + row + "/sublattice_corridor",
                     "q-learning",
                     TableRow(row),
                     "sublattice_corridor",
                     {3},
                     5000});
  }
  for (const char* scene : {"P2", "P3"}) {
    cases.push_back(
        {std::string("q-learning/M6-step1/") + scene,
         "q-learning",
         {{"actions", "4"}, {"step", "1"}, {"headings", "8"}, {"potential_field", "reward+init"}},
         scene,
         {5},
         5000});
  }
  cases.push_back({"q-learning/boltzmann/P1",
                   "q-learning",
                   {{"exploration", "boltzmann"},
                    {"temperature_start", "0.5"},
                    {"temperature_end", "0"},
                    {"temperature_decay", "20"},
                    {"step", "3"},
                    {"headings", "8"},
                    {"potential_field", "reward+init"}},
                   "P1",
                   {4},
                   5000});
  cases.push_back({"q-learning/defaults/P1", "q-learning", {}, "P1", {1}, 5000});
  for (const char* name : {"dqn", "ddqn", "pdqn"}) {
    cases.push_back({std::string(name) + "/P1", name, {}, "P1", {1}, 3000});
    cases.push_back({std::string(name) + "/small-M1",
                     name,
                     {{"step", "1"}, {"headings", "1"}, {"hidden", "32,32"}},
                     "small",
                     {2},
                     3000});
  }
  // a3c's count has a long tail: seeds 1-30 converge within 3369 episodes (4048 before its
  // segments ran on across episode ends, when seeds 1-100 reached 4922; the old budget of 4000
  // left seed 2 unconverged in the ASan build).
  cases.push_back({"a3c/P1", "a3c", {{"workers", "1"}}, "P1", {2}, 10000});
  // a3c_slow_test.cc's P2 and P3 (seeds 1-30 within 1811 and 1802; 1971 and 2056 before the
  // segments across episode ends).
  for (const char* scene : {"P2", "P3"}) {
    cases.push_back({std::string("a3c/") + scene, "a3c", {{"workers", "1"}}, scene, {1, 2}, 5000});
  }
  cases.push_back({"a3c/small-M1",
                   "a3c",
                   {{"step", "1"}, {"headings", "1"}, {"hidden", "16,16"}, {"workers", "1"}},
                   "small",
                   {3},
                   3000});
  cases.push_back({"ddpg/small", "ddpg", {}, "small", {1}, 2000});
  cases.push_back({"hrl-ddpg/open_room", "hrl-ddpg", {}, "open_room", {1}, 2000});
  cases.push_back(
      {"hrl-ddpg/scripted/P1", "hrl-ddpg", {{"low_level", "scripted"}}, "P1", {1, 2}, 3000});
  // tests/bench/transfer_test.cc's hrl-scripted entry, on its test scene.
  cases.push_back({"hrl-ddpg/scripted/empty",
                   "hrl-ddpg",
                   {{"low_level", "scripted"}},
                   "empty-generated",
                   {1},
                   1000});
  for (const char* scene : {"P1", "P2", "P3"}) {
    cases.push_back({std::string("hrl-ddpg/") + scene, "hrl-ddpg", {}, scene, {1, 2}, 3000});
  }
  return cases;
}

/// Every case, made once.
inline const std::vector<OutcomeCase>& OutcomeCases() {
  static const std::vector<OutcomeCase> cases = MakeOutcomeCases();
  return cases;
}

/// The case named `name`; throws when there is none (a test that names a missing case fails).
inline const OutcomeCase& FindOutcomeCase(const std::string& name) {
  for (const auto& c : OutcomeCases()) {
    if (c.name == name) return c;
  }
  throw std::invalid_argument("no learner outcome case '" + name + "'");
}

/// The case's budget: its episodes, and a wall-clock safety net that no run of it approaches
/// (the outcome is decided by episodes, not by the machine's speed).
inline method::Budget OutcomeBudget(const OutcomeCase& c, long max_episodes = 0) {
  method::Budget b;
  b.time_limit_s = 600;
  b.max_episodes = max_episodes > 0 ? max_episodes : c.max_episodes;
  return b;
}

/// The case's method, made by the learners' registry with the case's settings and `extra`.
inline std::unique_ptr<method::Method> MakeOutcomeMethod(const OutcomeCase& c,
                                                         const Settings& extra = {}) {
  for (const auto& info : learners::LearnerMethods()) {
    if (info.name != c.method) continue;
    auto m = info.make();
    Settings all = c.set;
    all.insert(all.end(), extra.begin(), extra.end());
    for (const auto& [k, v] : all) {
      const std::string bad = m->params().Set(k, v);
      if (!bad.empty()) throw std::invalid_argument(c.name + ": " + k + "=" + v + ": " + bad);
    }
    return m;
  }
  throw std::invalid_argument(c.name + ": no learner '" + c.method + "'");
}

/// The case's problem (its world holds the bounds and obstacles for the exact checks).
inline geometry::Problem LoadOutcomeProblem(const std::string& name) {
  if (name == "small") return SmallProblem();
  const maps::Scene scene =
      name == "empty-generated"
          ? maps::GenerateRandomScene(kEmptyGeneratedSeed, EmptyGeneratedOptions())
          : maps::LoadScene(name.size() == 2 && name[0] == 'P'
                                ? std::string(PLANBENCH_SHARED_DIR) + "/scenes/" + name + ".yaml"
                                : std::string(PLANBENCH_TEST_RESOURCES) + "/scenes/" + name +
                                      ".yaml");
  return scene.MakeProblem(scene.BuildWorld());
}

}  // namespace planbench::testing
