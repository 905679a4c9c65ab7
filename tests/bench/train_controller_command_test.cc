// `planbench train-controller --out FILE` (bench/train_controller_command.cc): trains and writes
// a hop controller that LoadHopController reads back, says whether the held-out threshold was
// reached (exit 0) or not (exit 1), and refuses bad options with exit 2.
#include <gtest/gtest.h>

#include "learners/hrl/hop_controller.h"
#include "test_support.h"

namespace planbench::bench {
namespace {

using testing::Planbench;
using testing::ReadText;
using testing::TempDir;

TEST(TrainControllerCommand, WritesAControllerThatLoadsAndReportsTheHeldOutRate) {
  TempDir dir;
  const std::string file = dir.File("hop.controller");
  // 100 hops: far from the 99 % threshold, so exit 1, and the file is written all the same.
  const auto r = Planbench({"train-controller", "--out", file, "--max-episodes", "100"});
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("episodes 100\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("held_out_success "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("(500 hops on scenes 101 102 103 104)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("status threshold not reached"), std::string::npos) << r.out;
  EXPECT_EQ(ReadText(file).rfind("planbench-hop-controller/1\n", 0), 0u);
  const auto controller = learners::LoadHopController(file);
  EXPECT_EQ(controller->file().episodes, 100);
}

TEST(TrainControllerCommand, RefusesBadOptionsWithExitTwo) {
  TempDir dir;
  const std::string file = dir.File("hop.controller");
  for (const std::vector<std::string>& bad : {std::vector<std::string>{"--time-limit", "0"},
                                              {"--success-threshold", "2"},
                                              {"--max-episodes", "-1"}}) {
    std::vector<std::string> args{"train-controller", "--out", file};
    args.insert(args.end(), bad.begin(), bad.end());
    const auto r = Planbench(args);
    EXPECT_EQ(r.status, 2) << bad[0] << ": " << r.err;
  }
}

}  // namespace
}  // namespace planbench::bench
