// libFuzzer target: the ROS map_server importer. The input is the map's YAML, then a line
// `%%pgm` and the image (the seeds' YAML names it map.pgm); loaded without and with a query.
#include "maps/ros_map.h"
#include "maps/scene.h"
#include "method/errors.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace maps = planbench::maps;
  const auto [yaml, pgm] =
      planbench::fuzz::Split(std::string(reinterpret_cast<const char*>(data), size), "\n%%pgm\n");
  planbench::fuzz::WriteFile("map.pgm", pgm);
  const std::string path = planbench::fuzz::WriteFile("map.yaml", yaml);
  try {
    maps::LoadRosScene(path, {});
  } catch (const planbench::method::ConfigError&) {
  }
  try {
    maps::LoadOptions o;
    o.start = planbench::geometry::Pose2{0.5, 0.5, 0.0};
    o.goal = planbench::geometry::Vec2{1.0, 1.0};
    maps::LoadRosScene(path, o);
  } catch (const planbench::method::ConfigError&) {
  }
  return 0;
}
