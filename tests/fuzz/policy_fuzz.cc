// libFuzzer target: the saved-policy readers, the Q-table (planbench-qtable/1) and the
// Q-network (planbench-qnet/1), headers and bodies.
#include "learners/common/q_network_file.h"
#include "learners/tabular/q_table.h"
#include "method/errors.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace learners = planbench::learners;
  const std::string path = planbench::fuzz::WriteFile(
      "policy.txt", std::string(reinterpret_cast<const char*>(data), size));
  try {
    learners::ReadQTableHeader(path);
  } catch (const planbench::method::ConfigError&) {
  }
  try {
    learners::LoadQTable(path, learners::PolicyShape{40, 40, 1, 4, 1}, "q-learning");
  } catch (const planbench::method::ConfigError&) {
  }
  try {
    learners::ReadQNetworkHeader(path);
  } catch (const planbench::method::ConfigError&) {
  }
  try {
    learners::LoadQNetwork(path);
  } catch (const planbench::method::ConfigError&) {
  }
  return 0;
}
