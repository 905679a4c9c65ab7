// libFuzzer target: the planbench-scene/1 loader (YAML, limits, start and goal checks).
#include "maps/scene.h"
#include "method/errors.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    planbench::maps::LoadScene(planbench::fuzz::WriteFile("scene.yaml", text));
  } catch (const planbench::method::ConfigError&) {
  }
  return 0;
}
