// libFuzzer target: the planbench-scene/1 loader (YAML, limits, start and goal checks), and for a
// scene with moving obstacles the World's checks in space and time over ten seconds.
#include "geometry/world.h"
#include "maps/scene.h"
#include "method/errors.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto scene = planbench::maps::LoadScene(planbench::fuzz::WriteFile("scene.yaml", text));
    if (!scene.moving.empty()) {
      const auto world = scene.BuildWorld();
      const planbench::geometry::Pose2 goal{scene.goal.x, scene.goal.y, 0.0};
      world->IsMotionValidAt(scene.start, 0.0, scene.start, 10.0);
      world->FirstMoverContact(scene.start, 0.0, goal, 10.0);
      world->Separation(scene.goal, 10.0);
    }
  } catch (const planbench::method::ConfigError&) {
  }
  return 0;
}
