// libFuzzer target: MovingAI map and scenario parsing. The input is a .map, then a line
// `%%scen` and the .scen; the map alone, the scenario alone and the scene they make are read.
#include "maps/movingai.h"
#include "maps/scene.h"
#include "method/errors.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace maps = planbench::maps;
  const auto [map, scen] =
      planbench::fuzz::Split(std::string(reinterpret_cast<const char*>(data), size), "\n%%scen\n");
  const std::string map_path = planbench::fuzz::WriteFile("m.map", map);
  const std::string scen_path = planbench::fuzz::WriteFile("m.map.scen", scen);
  try {
    maps::LoadMovingAiMap(map_path);
  } catch (const planbench::method::ConfigError&) {
  }
  try {
    maps::LoadMovingAiScenarios(scen_path);
  } catch (const planbench::method::ConfigError&) {
  }
  try {
    maps::LoadScene(map_path);
  } catch (const planbench::method::ConfigError&) {
  }
  return 0;
}
