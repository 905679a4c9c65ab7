// libFuzzer target: the planbench-experiment/1 loader (includes, scenes, methods, budgets,
// generated scenes). It validates every method entry through the registry, as `run` does.
#include "bench/experiment.h"
#include "method/errors.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    planbench::bench::LoadExperiment(planbench::fuzz::WriteFile("experiment.yaml", text));
  } catch (const planbench::method::ConfigError&) {
  }
  return 0;
}
