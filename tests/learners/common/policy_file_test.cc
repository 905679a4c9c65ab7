#include "learners/common/policy_file.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "method/errors.h"

namespace planbench::learners {
namespace {

const PolicyFormat kFormat{"planbench-test/1", "test policy", "numbers", {"network"}, {"network"}};

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(PolicyFile, WritesAndReadsBackTheHeaderAndTheNumbersExactly) {
  const std::string path = ::testing::TempDir() + "/policy_roundtrip.txt";
  PolicyHeader h;
  h.method = "dqn";
  h.shape = {3, 2, 8, 4, 3};
  h.keys = {{"network", "3-2-1"}};
  h.settings = PolicySettings({{"step", "3"}, {"save", path}, {"policy", ""}, {"bad key", "x"}});
  const std::vector<double> numbers = {0.1, -1.0 / 3.0, 1e-300, 7.0, 2.5};
  WritePolicyFile(path, kFormat, h, numbers, 2);
  std::ifstream in;
  int line = 0;
  const PolicyHeader r = OpenPolicyFile(path, kFormat, &in, &line);
  EXPECT_EQ(r.method, "dqn");
  EXPECT_EQ(r.scene, "") << "no scene is written as -";
  EXPECT_EQ(r.shape, h.shape);
  EXPECT_EQ(r.keys.at("network"), "3-2-1");
  EXPECT_EQ(r.settings.size(), 1u) << "save, policy and a key with a space are left out";
  EXPECT_EQ(r.count, 5);
  EXPECT_EQ(ReadPolicyNumbers<double>(in, path, r, 0, &line), numbers);
  std::remove(path.c_str());
}

TEST(PolicyFile, AMalformedHeaderIsRefusedWithItsFileAndLine) {
  const auto refused_at = [](const std::string& path) {
    try {
      ReadPolicyHeader(path, kFormat);
    } catch (const method::ConfigError& e) {
      std::remove(path.c_str());
      return e.line();
    }
    std::remove(path.c_str());
    return -1;
  };
  EXPECT_EQ(refused_at(Write("p1.txt", "planbench-qtable/1\n")), 1);
  EXPECT_EQ(refused_at(Write("p2.txt", "planbench-test/1\nshape 1 1 0 4 1\n")), 2);
  EXPECT_EQ(refused_at(Write("p3.txt", "planbench-test/1\nshape 1 1 1 4 1\nnumbers 3\n")), 3)
      << "the format's required key comes first";
  EXPECT_EQ(refused_at(Write("p4.txt", "planbench-test/1\ncolour red\n")), 2);
  EXPECT_EQ(refused_at(Write("p5.txt", "planbench-test/1\nmethod x\n")), 2)
      << "an end of file before the count line is reported at the last line";
  EXPECT_EQ(refused_at(::testing::TempDir() + "/no_such_policy.txt"), 0);
}

TEST(PolicyFile, NumbersMustFillTheirLinesAndStayFinite) {
  const std::string text = "planbench-test/1\nshape 1 1 1 2 1\nnetwork 1-2\nnumbers 4\n";
  for (const auto& [body, line] : std::vector<std::pair<std::string, int>>{
           {"1 2\n3\n", 6}, {"1 2\n3 nan\n", 6}, {"1 2\n", 5}, {"1 2 3 4 5\n", 5}}) {
    const std::string path = Write("numbers.txt", text + body);
    std::ifstream in;
    int at = 0;
    const PolicyHeader h = OpenPolicyFile(path, kFormat, &in, &at);
    try {
      ReadPolicyNumbers<float>(in, path, h, 2, &at);
      ADD_FAILURE() << "accepted: " << body;
    } catch (const method::ConfigError& e) {
      EXPECT_EQ(e.line(), line) << body;
    }
    std::remove(path.c_str());
  }
}

}  // namespace
}  // namespace planbench::learners
