// `cmake --install`: the installed binary knows the built-in scenes and its figure script from
// any folder, without the checkout or shared/ (issue 8).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "support/run_command.h"

namespace planbench::bench {
namespace {

using testing::RunCommand;

TEST(Install, TheInstalledBinaryPlansP1FromAnotherFolder) {
  // The process id in the names: checkouts side by side may run this test at the same time.
  const std::string tag = std::to_string(getpid());
  const std::string prefix = ::testing::TempDir() + "planbench-install-test-" + tag;
  const std::string elsewhere = ::testing::TempDir() + "planbench-elsewhere-" + tag;
  ASSERT_EQ(
      RunCommand("rm -rf " + prefix + " " + elsewhere + " && mkdir -p " + elsewhere).exit_code, 0);
  const auto install =
      RunCommand("cmake --install " + std::string(PLANBENCH_BUILD_DIR) + " --prefix " + prefix);
  ASSERT_EQ(install.exit_code, 0) << install.output;
  for (const char* file : {"/bin/planbench", "/bin/planbench-micro", "/share/planbench/figures.py",
                           "/share/planbench/scenes/P1.yaml"}) {
    EXPECT_EQ(RunCommand("test -f " + prefix + file).exit_code, 0) << file;
  }
  // From a folder with no shared/ beside it, with the variables that point at the checkout unset.
  const auto plan = RunCommand("cd " + elsewhere +
                               " && env -u PLANBENCH_SHARED_DIR -u PLANBENCH_FIGURES_SCRIPT " +
                               prefix + "/bin/planbench plan P1 --method astar");
  EXPECT_EQ(plan.exit_code, 0) << plan.output;
  EXPECT_NE(plan.output.find("astar on P1: exact, solved"), std::string::npos) << plan.output;
  const auto list = RunCommand("cd " + elsewhere + " && " + prefix + "/bin/planbench list");
  for (const char* scene : {"scene P1", "scene P2", "scene P3"})
    EXPECT_NE(list.output.find(scene), std::string::npos) << list.output;
  RunCommand("rm -rf " + prefix + " " + elsewhere);
}

}  // namespace
}  // namespace planbench::bench
