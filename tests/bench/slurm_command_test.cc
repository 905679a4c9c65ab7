// `planbench slurm` (bench/slurm_command.cc) without a cluster: the scripts it writes. The real
// submission is tests/bench/cluster/cluster_test.cc (label `cluster`).
#include <gtest/gtest.h>

#include "test_support.h"

namespace planbench::bench {
namespace {

using testing::Planbench;
using testing::ReadText;
using testing::TempDir;

TEST(Slurm, WritesAnArrayOfShardsAndAMergeThatWaitsForIt) {
  TempDir dir;
  const std::string exp = std::string(PLANBENCH_TEST_RESOURCES) + "/../../experiments/ci.yaml";
  const auto r = Planbench({"slurm", exp, "--out", dir.File("out"), "--shards", "3", "--partition",
                            "long", "--time", "1:00:00"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string shards = ReadText(dir.File("out/slurm/shards.sbatch"));
  const std::string merge = ReadText(dir.File("out/slurm/merge.sbatch"));
  for (const char* line : {"#SBATCH --array=0-2\n", "#SBATCH --partition=long\n",
                           "#SBATCH --time=1:00:00\n", "#SBATCH --cpus-per-task=1\n",
                           "--shard \"$SLURM_ARRAY_TASK_ID/3\"", "--resume --no-report"})
    EXPECT_NE(shards.find(line), std::string::npos) << line << " in\n" << shards;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NE(merge.find(dir.File("out/shard-" + std::to_string(k))), std::string::npos) << merge;
  }
  EXPECT_NE(merge.find(" merge "), std::string::npos);
  EXPECT_NE(r.out.find("--dependency=afterok:"), std::string::npos) << r.out;
}

TEST(Slurm, BadInputIsRefusedBeforeAnythingIsWritten) {
  TempDir dir;
  const std::string exp = std::string(PLANBENCH_TEST_RESOURCES) + "/../../experiments/ci.yaml";
  EXPECT_EQ(Planbench({"slurm", exp, "--out", dir.File("a"), "--shards", "0"}).status, 2);
  EXPECT_EQ(
      Planbench({"slurm", dir.File("none.yaml"), "--out", dir.File("b"), "--shards", "2"}).status,
      2);
  EXPECT_TRUE(ReadText(dir.File("b/slurm/shards.sbatch")).empty());
}

}  // namespace
}  // namespace planbench::bench
