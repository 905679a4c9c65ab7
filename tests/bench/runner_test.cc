#include "bench/runner.h"

#include <dirent.h>
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>
#include <tuple>

#include "results/tools.h"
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

std::map<std::string, std::vector<json>> ByLabel(const std::vector<json>& records) {
  std::map<std::string, std::vector<json>> out;
  for (const auto& r : records) out[r["label"].get<std::string>()].push_back(r);
  return out;
}

/// Processes whose command line mentions `text` (the run's unique output directory).
int ProcessesMentioning(const std::string& text) {
  int n = 0;
  DIR* proc = ::opendir("/proc");
  while (const dirent* e = ::readdir(proc)) {
    if (e->d_name[0] < '0' || e->d_name[0] > '9') continue;
    std::string cmdline = ReadText(std::string("/proc/") + e->d_name + "/cmdline");
    for (char& c : cmdline) c = c == '\0' ? ' ' : c;
    // A zombie has an empty command line and no longer runs.
    if (cmdline.find(text) != std::string::npos) ++n;
  }
  ::closedir(proc);
  return n;
}

// In an AddressSanitizer build a segfault and an exhausted memory limit end in ASan's report and
// abort (signal 6); the record is the same `crash`, with the report's summary as its note.
const bool kAsan = BuiltWithAddressSanitizer();

const char* kEmptyScene = "{generate: {seed: 1, num_boxes: 0, num_circles: 0}, name: empty}";

TEST(Runner, CrashesHangsAndMemoryHogsAreRecordedAndTheExperimentCompletes) {
  TempDir dir;
  WriteText(dir.File("x.yaml"),
            std::string("format: planbench-experiment/1\nname: isolation\nseeds: 2\n"
                        "budget: {time_limit_s: 0.3, memory_limit_mb: 128}\n"
                        "scenes: [P1, ") +
                kEmptyScene +
                "]\n"
                "methods:\n"
                "  - {method: test-straight}\n"
                "  - {method: test-crash, label: segfault}\n"
                "  - {method: test-crash, label: abort, set: {mode: abort}}\n"
                "  - {method: test-crash, label: throw, set: {mode: throw}}\n"
                "  - {method: test-crash, label: exit, set: {mode: exit}}\n"
                "  - {method: test-hang}\n"
                "  - {method: test-hog, budget: {time_limit_s: 20}}\n");
  const auto r = Planbench(
      {"run", dir.File("x.yaml"), "--out", dir.File("out"), "--jobs", "2", "--grace", "0.2"},
      {false, true});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto records = Records(dir.File("out"));
  ASSERT_EQ(records.size(), 2u * 7u * 2u);
  auto labels = ByLabel(records);
  for (const auto& rec : labels["test-straight"]) {
    EXPECT_EQ(rec["status"], rec["scene"] == "P1" ? "infeasible" : "exact") << rec.dump();
    EXPECT_EQ(rec["solved"], rec["scene"] != "P1");
  }
  const std::map<std::string, std::pair<std::string, std::string>> expected = {
      {"segfault", {"crash", kAsan ? "AddressSanitizer: SEGV" : "signal 11"}},
      {"abort", {"crash", "test-crash: aborting on purpose"}},
      {"throw", {"crash", "the method threw: test-crash: thrown on purpose"}},
      {"exit", {"crash", "exited with status 3"}},
      {"test-hang", {"timeout", "killed by the runner"}},
      {"test-hog", {"crash", "out of memory"}}};  // ASan: "allocator is out of memory"
  for (const auto& [label, want] : expected) {
    ASSERT_EQ(labels[label].size(), 4u) << label;
    for (const auto& rec : labels[label]) {
      EXPECT_EQ(rec["status"], want.first) << rec.dump();
      EXPECT_EQ(rec["solved"], false);
      EXPECT_TRUE(rec["path"].empty());
      EXPECT_NE(rec["note"].get<std::string>().find(want.second), std::string::npos) << rec.dump();
      EXPECT_GT(rec["memory_mb"].get<double>(), 0.0);
    }
  }
  // The hang was killed after 0.3 s x 1.2 + 0.2 s, not much later.
  for (const auto& rec : labels["test-hang"]) EXPECT_LT(rec["planning_time_s"].get<double>(), 2.0);
  // The experiment went on to its report and its OMPL logs.
  const std::string report = ReadText(dir.File("out/report.md"));
  EXPECT_NE(report.find("| P1 | test-hang | 2 |  |  | 2 |"), std::string::npos) << report;
  EXPECT_FALSE(ReadText(dir.File("out/ompl/P1.log")).empty());
  EXPECT_FALSE(ReadText(dir.File("out/ompl/empty.log")).empty());

  // OMPL's own tool turns the logs into a database holding every configuration.
  if (results::FindProgram("ompl_benchmark_statistics").empty() ||
      results::FindProgram("sqlite3").empty()) {
    GTEST_SKIP() << "ompl_benchmark_statistics (ompl-demos) or sqlite3 is not installed";
  }
  EXPECT_FALSE(ReadText(dir.File("out/results.db")).empty()) << "the runner builds results.db";
  const std::string db = dir.File("x.db");
  ASSERT_EQ(std::system(("ompl_benchmark_statistics " + dir.File("out/ompl/*.log") + " -d " + db +
                         " >" + dir.File("stats.log") + " 2>&1")
                            .c_str()),
            0)
      << ReadText(dir.File("stats.log"));
  ASSERT_EQ(std::system(("sqlite3 " + db +
                         " 'SELECT name, (SELECT COUNT(*) FROM runs WHERE plannerid = "
                         "plannerConfigs.id) FROM plannerConfigs ORDER BY id' >" +
                         dir.File("names"))
                            .c_str()),
            0);
  EXPECT_EQ(ReadText(dir.File("names")),
            "geometric_test-straight|4\ngeometric_test-crash segfault|4\n"
            "geometric_test-crash abort|4\ngeometric_test-crash throw|4\n"
            "geometric_test-crash exit|4\ngeometric_test-hang|4\ngeometric_test-hog|4\n");
}

std::string SlowExperiment(const TempDir& dir, int seeds) {
  const std::string file = dir.File("slow.yaml");
  WriteText(file, "format: planbench-experiment/1\nname: slow\nseeds: " + std::to_string(seeds) +
                      "\nscenes: [" + kEmptyScene +
                      "]\n"
                      "methods:\n  - {method: test-straight, set: {delay_s: 0.15}}\n");
  return file;
}

TEST(Runner, AnExperimentKilledMidwayResumesWithNothingLostOrDuplicated) {
  TempDir dir;
  const std::string file = SlowExperiment(dir, 12);
  const std::string out = dir.File("out");
  const pid_t pid = testing::Spawn({"run", file, "--out", out}, dir.File("o1"), dir.File("e1"));
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (Lines(ReadText(out + "/records.jsonl")).size() < 4 &&
         std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  EXPECT_EQ(testing::Wait(pid), 128 + SIGKILL);
  const std::string before = ReadText(out + "/records.jsonl");
  const size_t kept = Lines(before).size();
  ASSERT_GE(kept, 4u);
  ASSERT_LT(kept, 12u) << "the experiment finished before it was killed";

  // Without --resume the records are not touched.
  const auto refused = Planbench({"run", file, "--out", out});
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("--resume"), std::string::npos) << refused.err;

  const auto resumed = Planbench({"run", file, "--out", out, "--resume"});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.out.find(std::to_string(12 - kept) + " run now, " + std::to_string(kept) +
                             " already recorded"),
            std::string::npos)
      << resumed.out;
  const std::string after = ReadText(out + "/records.jsonl");
  EXPECT_EQ(after.substr(0, before.size()), before) << "finished records were rewritten";
  std::set<uint64_t> seeds;
  for (const auto& r : Records(out))
    EXPECT_TRUE(seeds.insert(r["seed"].get<uint64_t>()).second) << "duplicate " << r["seed"];
  EXPECT_EQ(seeds.size(), 12u);
  EXPECT_EQ(*seeds.begin(), 1u);
  EXPECT_EQ(*seeds.rbegin(), 12u);

  // Resuming a finished experiment runs nothing.
  const auto again = Planbench({"run", file, "--out", out, "--resume"});
  EXPECT_EQ(again.status, 0);
  EXPECT_NE(again.out.find("0 run now, 12 already recorded"), std::string::npos) << again.out;
}

TEST(Runner, ResumeDropsARecordCutShortByAKill) {
  TempDir dir;
  const std::string file = SlowExperiment(dir, 3);
  const std::string out = dir.File("out");
  ASSERT_EQ(Planbench({"run", file, "--out", out}).status, 0);
  const auto lines = Lines(ReadText(out + "/records.jsonl"));
  ASSERT_EQ(lines.size(), 3u);
  // Two complete records and the first half of the third, as a kill inside write() leaves it.
  WriteText(out + "/records.jsonl",
            lines[0] + "\n" + lines[1] + "\n" + lines[2].substr(0, lines[2].size() / 2));
  const auto r = Planbench({"run", file, "--out", out, "--resume", "--progress", "bar"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("dropped an incomplete last record"), std::string::npos) << r.err;
  // The bar redraws one line: runs done, failures, elapsed time and ETA.
  EXPECT_NE(r.err.find("\r[##############################] 1/1 runs, 0 failed, 0 unsolved, elapsed "
                       "00:00, ETA 00:00"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(Records(out).size(), 3u);
}

TEST(Runner, AKilledRunnerLeavesNoRunningChildBehind) {
  TempDir dir;
  WriteText(dir.File("hang.yaml"),
            "format: planbench-experiment/1\nname: hang\nseeds: 1\n"
            "budget: {time_limit_s: 60}\nscenes: [P1]\nmethods: [{method: test-hang}]\n");
  const std::string out = dir.File("out");
  const pid_t pid =
      testing::Spawn({"run", dir.File("hang.yaml"), "--out", out}, dir.File("o"), dir.File("e"));
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (ProcessesMentioning(out) < 2 && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(ProcessesMentioning(out), 2) << "the runner and its child";
  ::kill(pid, SIGKILL);
  testing::Wait(pid);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (ProcessesMentioning(out) > 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(ProcessesMentioning(out), 0) << "the child of the killed runner still runs";
}

TEST(Runner, SmoothTrueInAMethodEntrySmoothsInTheChildAndTheRecordSaysSo) {
  TempDir dir;
  WriteText(
      dir.File("smooth.yaml"),
      "format: planbench-experiment/1\nname: smooth\nseeds: 2\n"
      "budget: {time_limit_s: 2}\nscenes: [P1]\n"
      "methods:\n  - {method: astar}\n  - {method: astar, label: astar-smooth, smooth: true}\n");
  const std::string out = dir.File("out");
  const auto r = Planbench({"run", dir.File("smooth.yaml"), "--out", out, "--no-report"});
  ASSERT_EQ(r.status, 0) << r.err;
  auto labels = ByLabel(Records(out));
  ASSERT_EQ(labels["astar-smooth"].size(), 2u);
  ASSERT_EQ(labels["astar"].size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const json& plain = labels["astar"][i];
    const json& smooth = labels["astar-smooth"][i];
    EXPECT_EQ(smooth["status"], "exact") << smooth.dump();
    EXPECT_TRUE(smooth["solved"].get<bool>());
    EXPECT_EQ(smooth["params"]["smooth"], "true");
    EXPECT_FALSE(plain["params"].contains("smooth"));
    EXPECT_TRUE(smooth["extra"].contains("smoothing_time_s")) << smooth.dump();
    // The elastic band shortens the lattice path.
    EXPECT_LT(smooth["path_length"].get<double>(), plain["path_length"].get<double>());
  }
}

TEST(Runner, AMisconfiguredMethodRefusesTheExperimentBeforeAnyRun) {
  TempDir dir;
  WriteText(dir.File("bad.yaml"),
            "format: planbench-experiment/1\nname: bad\nseeds: 2\n"
            "scenes: [P1]\n"
            "methods:\n"
            "  - {method: astar}\n"
            "  - {method: q-learning, set: {learning_rat: 0.5}}\n");
  const std::string out = dir.File("out");
  const auto r = Planbench({"run", dir.File("bad.yaml"), "--out", out});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(dir.File("bad.yaml") +
                       ":7: q-learning: unknown parameter 'learning_rat'; did you mean "
                       "'learning_rate'?"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(ReadText(out + "/records.jsonl").empty());
}

}  // namespace
}  // namespace planbench::bench
