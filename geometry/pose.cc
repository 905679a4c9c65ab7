#include "geometry/pose.h"

namespace planbench::geometry {

void AssignSegmentHeadings(Path& path) {
  if (path.size() < 2) return;
  double heading = path.front().theta;
  for (size_t i = 0; i + 1 < path.size(); ++i) {
    const double dx = path[i + 1].x - path[i].x, dy = path[i + 1].y - path[i].y;
    if (dx != 0.0 || dy != 0.0) heading = std::atan2(dy, dx);
    path[i].theta = heading;
  }
  path.back().theta = heading;
}

}  // namespace planbench::geometry
