// train_scenes / test_scenes through the real binary, with test-transfer (bench/test_methods.cc):
// the trainings' records and policy files, the runs that load them, resume, and the refusals.
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "learners/outcome_cases.h"
#include "test_support.h"

namespace planbench::bench {
namespace {

using nlohmann::json;
using testing::Lines;
using testing::Planbench;
using testing::ReadText;
using testing::Records;
using testing::TempDir;
using testing::WriteText;

bool IsTraining(const json& r) { return r.value("kind", "") == "training"; }

// Two empty train scenes whose goals are 100 and 180 from the start (test-transfer learns their
// mean, 140), two empty held-out test scenes.
const char* kScenes =
    "train_scenes:\n"
    "  - {generate: {seed: 1, num_boxes: 0, num_circles: 0, goal: [105, 5]}, name: near}\n"
    "  - {generate: {seed: 2, num_boxes: 0, num_circles: 0, goal: [5, 185]}, name: far}\n"
    "test_scenes:\n"
    "  - {generate: {seed: 1001, num_boxes: 0, num_circles: 0}, name: q1}\n"
    "  - {generate: {seed: 1002, num_boxes: 0, num_circles: 0, goal: [150, 100]}, name: q2}\n";

std::string Experiment(const TempDir& dir, const std::string& methods, int seeds = 2,
                       const std::string& scenes = kScenes) {
  const std::string file = dir.File("x.yaml");
  WriteText(file, "format: planbench-experiment/1\nname: gen\nseeds: " + std::to_string(seeds) +
                      "\nbudget: {time_limit_s: 5}\n" + scenes + "methods:\n" + methods);
  return file;
}

TEST(TransferRun, EachSeedTrainsOnceFirstAndEveryTestSceneLoadsWhatItSaved) {
  TempDir dir;
  const std::string file =
      Experiment(dir,
                 "  - {method: test-transfer}\n"
                 "  - {method: astar}\n"
                 "  - {method: rrt-star, set: {stop_on_first_solution: on}}\n");
  const std::string out = dir.File("out");
  const auto r = Planbench({"run", file, "--out", out});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("14 runs, 14 run now"), std::string::npos) << r.out;  // 2 + 3 x 2 x 2

  const auto records = Records(out);
  ASSERT_EQ(records.size(), 14u);
  // The trainings come first: the runs on the test scenes need their files.
  for (int seed = 1; seed <= 2; ++seed) {
    const json& t = records[seed - 1];
    ASSERT_TRUE(IsTraining(t)) << t.dump();
    EXPECT_EQ(t["label"], "test-transfer");
    EXPECT_EQ(t["scene"], "gen-train");
    EXPECT_EQ(t["seed"], seed);
    EXPECT_EQ(t["status"], "exact");
    EXPECT_EQ(t["solved"], false);
    EXPECT_EQ(t["episodes"], 2);
    EXPECT_EQ(t["train_scenes"], json::array({"near", "far"}));
    EXPECT_GE(t["train_s"].get<double>(), 0.0);
    const std::string policy =
        out + "/policies/test-transfer/seed-" + std::to_string(seed) + ".policy";
    EXPECT_EQ(t["policy_file"], policy);
    EXPECT_NE(ReadText(policy).find("mean_length 140"), std::string::npos) << ReadText(policy);
  }
  int transfer_runs = 0;
  for (size_t i = 2; i < records.size(); ++i) {
    const json& q = records[i];
    ASSERT_FALSE(IsTraining(q)) << q.dump();
    if (q["label"] != "test-transfer") {
      EXPECT_FALSE(q.contains("training_set")) << "only a transferring method loads a policy";
      continue;
    }
    ++transfer_runs;
    EXPECT_TRUE(q["solved"].get<bool>()) << q.dump();
    EXPECT_EQ(q["training_set"], "gen-train");
    EXPECT_EQ(q["params"]["policy"], out + "/policies/test-transfer/seed-" +
                                         std::to_string(q["seed"].get<int>()) + ".policy");
    EXPECT_EQ(q["extra"]["trained_problems"], 2.0);
    EXPECT_DOUBLE_EQ(q["extra"]["learned_mean_length"].get<double>(), 140.0);
  }
  EXPECT_EQ(transfer_runs, 4);

  const std::string report = ReadText(out + "/report.md");
  EXPECT_NE(report.find("## Generalisation"), std::string::npos);
  EXPECT_NE(report.find("train set `gen-train`: 2 scenes (near, far)"), std::string::npos);
  // The straight line is A*'s optimum on an empty scene to within the lattice's 8 directions.
  EXPECT_NE(report.find("| test-transfer | test-transfer | gen-train | 4/4 | 0 |"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("(2 exact)"), std::string::npos) << "the training time, apart";
  EXPECT_NE(report.find("## Amortised planning"), std::string::npos);
  // One line per query set, named by its queries, with success and collisions beside the times.
  EXPECT_NE(report.find("### 2 queries (q1, q2)\n"), std::string::npos) << report;
  EXPECT_NE(report.find("- **test-transfer** (test-transfer; trained on gen-train): solved 4 of 4 "
                        "runs (2 of 2 queries), 0 colliding; median query time "),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("against `rrt-star`'s first solution median ratio **"), std::string::npos)
      << report;
  EXPECT_NE(report.find("break-even against `rrt-star`: "), std::string::npos) << report;
  const auto csv = Lines(ReadText(out + "/amortised.csv"));
  ASSERT_EQ(csv.size(), 3u);
  EXPECT_EQ(csv[1].rfind("test-transfer,rrt-star,\"2 queries (q1, q2)\",q1,2,2,0,", 0), 0u)
      << csv[1];
  const auto gen = Lines(ReadText(out + "/generalisation.csv"));
  ASSERT_EQ(gen.size(), 4u);
  EXPECT_EQ(gen[1].rfind("test-transfer,test-transfer,gen-train,2,4,4,0,", 0), 0u) << gen[1];

  // The other commands read past the training records.
  EXPECT_EQ(Planbench({"verify", out}).status, 0);
  EXPECT_EQ(Planbench({"compare", out, out}).status, 0);
}

TEST(TransferRun, ResumeRetrainsOnlyTheSeedWhoseTrainingIsNotRecorded) {
  TempDir dir;
  const std::string file = Experiment(dir, "  - {method: test-transfer}\n");
  const std::string out = dir.File("out");
  ASSERT_EQ(Planbench({"run", file, "--out", out, "--no-report"}).status, 0);
  // Keep seed 1 (training and runs); drop everything of seed 2, as a kill after seed 1 would.
  std::string kept;
  for (const auto& r : Records(out)) {
    if (r["seed"] == 1) kept += r.dump() + "\n";
  }
  WriteText(out + "/records.jsonl", kept);

  const auto resumed = Planbench({"run", file, "--out", out, "--resume", "--no-report"});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("6 runs, 3 run now, 3 already recorded"), std::string::npos)
      << resumed.out;
  std::map<uint64_t, int> trainings;
  std::set<std::pair<std::string, uint64_t>> runs;
  for (const auto& r : Records(out)) {
    if (IsTraining(r)) {
      ++trainings[r["seed"].get<uint64_t>()];
    } else {
      EXPECT_TRUE(runs.insert({r["scene"], r["seed"].get<uint64_t>()}).second) << r.dump();
    }
  }
  EXPECT_EQ(trainings, (std::map<uint64_t, int>{{1, 1}, {2, 1}}));
  EXPECT_EQ(runs.size(), 4u);
}

TEST(TransferRun, ARecordedTrainingWhosePolicyFileIsGoneIsRefusedOnResume) {
  TempDir dir;
  const std::string file = Experiment(dir, "  - {method: test-transfer}\n", 1);
  const std::string out = dir.File("out");
  ASSERT_EQ(Planbench({"run", file, "--out", out, "--no-report"}).status, 0);
  std::remove((out + "/policies/test-transfer/seed-1.policy").c_str());
  const auto r = Planbench({"run", file, "--out", out, "--resume", "--no-report"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(out + "/records.jsonl:1: the training of test-transfer seed 1 is "
                             "recorded, but policy file"),
            std::string::npos)
      << r.err;
}

TEST(TransferRun, ATrainingThatSavesNothingLeavesItsRunsRecordedAsNotRun) {
  TempDir dir;
  const std::string file = Experiment(dir, "  - {method: test-transfer, set: {failed_seeds: 2}}\n");
  const std::string out = dir.File("out");
  const auto r = Planbench({"run", file, "--out", out, "--no-report"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& rec : Records(out)) {
    if (IsTraining(rec)) {
      EXPECT_EQ(rec["status"], rec["seed"] == 1 ? "infeasible" : "exact");
      EXPECT_EQ(rec["policy_file"].is_null(), rec["seed"] == 1);
    } else if (rec["seed"] == 1) {
      EXPECT_EQ(rec["status"], "crash");
      EXPECT_EQ(
          rec["note"].get<std::string>().rfind(
              "not run: the training of test-transfer seed 1 on gen-train saved no policy", 0),
          0u)
          << rec.dump();
    } else {
      EXPECT_TRUE(rec["solved"].get<bool>()) << rec.dump();
    }
  }
}

TEST(TransferRun, ATrainingKilledAtItsLimitIsATimeoutWithoutAPolicy) {
  TempDir dir;
  const std::string file = Experiment(
      dir, "  - {method: test-transfer, set: {train_delay_s: 30}, budget: {time_limit_s: 0.2}}\n",
      1);
  const std::string out = dir.File("out");
  ASSERT_EQ(Planbench({"run", file, "--out", out, "--no-report", "--grace", "0.1"}).status, 0);
  const auto records = Records(out);
  ASSERT_EQ(records.size(), 3u);
  EXPECT_TRUE(IsTraining(records[0]));
  EXPECT_EQ(records[0]["status"], "timeout");
  EXPECT_TRUE(records[0]["policy_file"].is_null());
  EXPECT_NE(records[0]["note"].get<std::string>().find("killed by the runner"), std::string::npos);
  EXPECT_EQ(records[1]["status"], "crash");
}

struct Refusal {
  std::string methods, scenes, why;
  int line;
};

TEST(TransferRun, WhatCannotWorkIsRefusedWithFileAndLineBeforeAnyRun) {
  const std::string test_only =
      "test_scenes: [{generate: {seed: 1001, num_boxes: 0, num_circles: 0}}]\n";
  const std::vector<Refusal> cases = {
      {"  - {method: test-transfer}\n",
       "train_scenes: [{generate: {seed: 1, num_boxes: 0, num_circles: 0}}]\n"
       "scenes: [P1]\n",
       "train_scenes needs test_scenes", 5},
      {"  - {method: test-transfer}\n", "scenes: [P1]\n" + test_only,
       "give scenes or test_scenes, not both", 6},
      {"  - {method: test-transfer, set: {policy: mine.policy}}\n", kScenes,
       "set: policy is what each training of test-transfer saves", 12},
      {"  - {method: test-transfer}\n",
       "train_scenes: [{generate: {seed: 1001, num_boxes: 0, num_circles: 0}}]\n" + test_only,
       "test scene 'random-1001' is also a train scene", 6},
  };
  for (const auto& c : cases) {
    TempDir dir;
    const std::string file = Experiment(dir, c.methods, 1, c.scenes);
    const auto r = Planbench({"run", file, "--out", dir.File("out")});
    EXPECT_EQ(r.status, 2) << c.why;
    EXPECT_NE(r.err.find(file + ":" + std::to_string(c.line) + ": " + c.why), std::string::npos)
        << r.err;
    EXPECT_TRUE(ReadText(dir.File("out/records.jsonl")).empty()) << c.why;
  }
}

TEST(TransferRun, ShardsAndSlurmAreRefusedForAnExperimentThatTrains) {
  TempDir dir;
  const std::string file = Experiment(dir, "  - {method: test-transfer}\n", 1);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", file, "--shard", "0/2", "--out", dir.File("s0")},
        std::vector<std::string>{"slurm", file, "--shards", "2", "--out", dir.File("sl")}}) {
    const auto r = Planbench(args);
    EXPECT_EQ(r.status, 2) << args[0];
    EXPECT_NE(r.err.find(file + ":6: train_scenes cannot be sharded"), std::string::npos) << r.err;
  }
}

TEST(TransferRun, AMethodThatDoesNotTransferRunsOnTheTestScenesAsUsual) {
  TempDir dir;
  const std::string file = Experiment(dir, "  - {method: test-straight}\n", 1);
  const std::string out = dir.File("out");
  const auto r = Planbench({"run", file, "--out", out, "--no-report"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto records = Records(out);
  ASSERT_EQ(records.size(), 2u);
  for (const auto& rec : records) {
    EXPECT_FALSE(IsTraining(rec));
    EXPECT_TRUE(rec["solved"].get<bool>());
  }
}

// hrl-ddpg through the binary: each seed trains its hop controller once on the train scenes (a
// budget of 500 hops: cheap, far short of the held-out threshold, so a timeout that still
// saves), and its run on the test scene loads it as controller=FILE; with the scripted low
// level it has nothing to carry and runs untrained, as any method that does not transfer.
TEST(TransferRun, HrlDdpgTrainsItsControllerOnceAndItsTestRunsLoadItAsControllerFile) {
  TempDir dir;
  // The scripted run must solve: an episode budget (the learners' outcome table's), not a clock.
  const auto& scripted = planbench::testing::FindOutcomeCase("hrl-ddpg/scripted/empty");
  const std::string file = Experiment(
      dir,
      "  - {method: hrl-ddpg, budget: {time_limit_s: 60, max_episodes: 500}}\n"
      "  - {method: hrl-ddpg, label: hrl-scripted, set: {low_level: scripted}, budget: "
      "{time_limit_s: 600, max_episodes: " +
          std::to_string(scripted.max_episodes) + "}}\n",
      1,
      "train_scenes:\n"
      "  - {generate: {seed: 1}, name: t1}\n"
      "  - {generate: {seed: 2}, name: t2}\n"
      "test_scenes:\n"
      "  - {generate: {seed: 1001, num_boxes: 0, num_circles: 0, goal: [95, 5]}, name: q}\n");
  const std::string out = dir.File("out");
  const auto r = Planbench({"run", file, "--out", out, "--no-report"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto records = Records(out);
  ASSERT_EQ(records.size(), 3u);
  const json& t = records[0];
  ASSERT_TRUE(IsTraining(t)) << t.dump();
  EXPECT_EQ(t["label"], "hrl-ddpg");
  EXPECT_EQ(t["status"], "timeout") << t.dump();
  EXPECT_EQ(t["episodes"], 500);
  EXPECT_EQ(t["train_scenes"], json::array({"t1", "t2"}));
  const std::string controller = out + "/policies/hrl-ddpg/seed-1.controller";
  EXPECT_EQ(t["policy_file"], controller);
  EXPECT_NE(ReadText(controller).find("train_scenes t1+t2\n"), std::string::npos);
  for (size_t i = 1; i < records.size(); ++i) {
    const json& q = records[i];
    ASSERT_FALSE(IsTraining(q)) << q.dump();
    EXPECT_NE(q["status"], "crash") << q.dump();
    if (q["label"] == "hrl-scripted") {
      EXPECT_FALSE(q.contains("training_set"));
      EXPECT_EQ(q["params"]["controller"], "builtin");
      EXPECT_TRUE(q["solved"].get<bool>()) << q.dump();
      continue;
    }
    EXPECT_EQ(q["training_set"], "gen-train");
    EXPECT_EQ(q["params"]["controller"], controller);
    EXPECT_NE(q["note"].get<std::string>().find("hop controller from " + controller),
              std::string::npos)
        << q.dump();
    EXPECT_EQ(q["extra"]["controller_train_s"], 0.0);
  }
}

}  // namespace
}  // namespace planbench::bench
