#include "maps/generator.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <random>

#include "geometry/world.h"
#include "maps/lattice.h"
#include "method/errors.h"

namespace planbench::maps {

std::string RandomSceneOptions::Validate() const {
  if (!(width > 0.0) || !(height > 0.0)) return "width and height must be > 0";
  if (!(lattice_spacing > 0.0)) return "lattice_spacing must be > 0";
  if (num_boxes < 0 || num_circles < 0) return "num_boxes and num_circles must be >= 0";
  if (num_boxes > kMaxGeneratedObstacles || num_circles > kMaxGeneratedObstacles) {
    return "num_boxes and num_circles must be at most " + std::to_string(kMaxGeneratedObstacles);
  }
  if (width > kMaxSceneCoordinate || height > kMaxSceneCoordinate ||
      max_size > kMaxSceneCoordinate) {
    return "width, height and max_size must be at most 1e6";
  }
  if (max_attempts > kMaxGeneratedAttempts) {
    return "max_attempts must be at most " + std::to_string(kMaxGeneratedAttempts);
  }
  if (lattice_spacing > 0.0 &&
      std::ceil(width / lattice_spacing) * std::ceil(height / lattice_spacing) >
          static_cast<double>(kMaxGeneratedLatticePoints)) {
    return "width / lattice_spacing x height / lattice_spacing must be at most " +
           std::to_string(kMaxGeneratedLatticePoints) +
           " lattice points (256 x 256; every draw builds the lattice)";
  }
  if (!(min_size > 0.0) || !(max_size >= min_size)) return "need 0 < min_size <= max_size";
  if (!(goal_tolerance > 0.0)) return "goal_tolerance must be > 0";
  if (max_attempts <= 0) return "max_attempts must be > 0";
  if (num_movers < 0 || num_movers > kMaxGeneratedMovers) {
    return "num_movers must be in [0, " + std::to_string(kMaxGeneratedMovers) + "]";
  }
  if (!(mover_speed_min > 0.0) || !(mover_speed_max >= mover_speed_min) ||
      !(mover_speed_max <= kMaxSceneCoordinate)) {
    return "mover_speed needs 0 < min <= max <= 1e6";
  }
  if (!(mover_radius_min > 0.0) || !(mover_radius_max >= mover_radius_min) ||
      !(2.0 * mover_radius_max < std::min(width, height))) {
    return "mover_radius needs 0 < min <= max, and a disc narrower than the bounds";
  }
  return "";
}

namespace {
bool Connected(const Lattice& lattice) {
  if (lattice.start_cell() < 0 || lattice.goal_cell() < 0) return false;
  std::vector<uint8_t> seen(lattice.num_cells(), 0);
  std::deque<int> queue{lattice.start_cell()};
  seen[lattice.start_cell()] = 1;
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    if (lattice.IsGoal(c)) return true;
    for (int d = 0; d < Lattice::kDirections; ++d) {
      const int n = lattice.Move(c, d);
      if (n >= 0 && !seen[n]) {
        seen[n] = 1;
        queue.push_back(n);
      }
    }
  }
  return false;
}
// A point drawn uniformly on the edge of the bounds.
geometry::Vec2 EdgePoint(std::mt19937_64& rng, double w, double h) {
  double s = std::uniform_real_distribution<double>(0.0, 2.0 * (w + h))(rng);
  if (s < w) return {s, 0.0};
  s -= w;
  if (s < h) return {w, s};
  s -= h;
  if (s < w) return {w - s, h};
  return {0.0, h - (s - w)};
}

geometry::MovingObstacle DrawMover(std::mt19937_64& rng, const RandomSceneOptions& o) {
  std::uniform_real_distribution<double> speed(o.mover_speed_min, o.mover_speed_max);
  std::uniform_real_distribution<double> radius(o.mover_radius_min, o.mover_radius_max);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  geometry::MovingObstacle m;
  const double r = radius(rng), v = speed(rng);
  if (o.mover_pattern == MoverPattern::kBounce) {
    const double x = r + (o.width - 2.0 * r) * unit(rng), y = r + (o.height - 2.0 * r) * unit(rng);
    const double a = 2.0 * geometry::kPi * unit(rng);
    m.shape = geometry::Circle{x, y, r};
    m.velocity = {v * std::cos(a), v * std::sin(a)};
    return m;
  }
  // DynaBARN's: to and fro between two points of the edge, starting part way along.
  geometry::Vec2 a = EdgePoint(rng, o.width, o.height), b = EdgePoint(rng, o.width, o.height);
  while (a.x == b.x && a.y == b.y) b = EdgePoint(rng, o.width, o.height);
  const double f = unit(rng);
  const geometry::Vec2 c{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
  m.shape = geometry::Circle{c.x, c.y, r};
  m.has_waypoints = true;
  m.waypoints = {c, b, a};  // loop: c -> b -> a -> c
  if (c.x == b.x && c.y == b.y) m.waypoints = {b, a};
  if (c.x == a.x && c.y == a.y) m.waypoints = {a, b};
  m.speed = v;
  m.mode = geometry::MoverMode::kLoop;
  return m;
}

// The movers of a generated scene, from their own stream of the scene's seed.
void AddMovers(uint64_t seed, const RandomSceneOptions& o, Scene* s) {
  std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32), 20u};
  std::mt19937_64 rng(seq);
  for (int i = 0; i < o.num_movers; ++i) {
    int attempt = 0;
    for (; attempt < o.max_attempts; ++attempt) {
      const geometry::MovingObstacle m = DrawMover(rng, o);
      const geometry::World one(s->bounds, s->robot.radius, {}, {m});
      const double rate = geometry::MoverPath(m, s->bounds).BreakpointRate();
      if (rate <= geometry::kMaxMoverBreakpointRate &&
          one.MoverHitAt(s->start.position(), 0.0) < 0) {
        s->moving.push_back(m);
        break;
      }
    }
    if (attempt == o.max_attempts) {
      throw method::ConfigError(
          "random scene", 0,
          "no mover " + std::to_string(i + 1) + " that keeps off the start at t = 0 in " +
              std::to_string(attempt) + " draws for seed " + std::to_string(seed));
    }
  }
}

}  // namespace

Scene GenerateRandomScene(uint64_t seed, const RandomSceneOptions& o) {
  const std::string bad = o.Validate();
  if (!bad.empty()) throw method::ConfigError("random scene", 0, bad);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> size(o.min_size, o.max_size);
  std::uniform_real_distribution<double> ux(0.0, o.width), uy(0.0, o.height);
  const long obstacles = static_cast<long>(o.num_boxes) + o.num_circles;
  // The lattice's points, as Validate counts them (at most kMaxGeneratedLatticePoints).
  const long lattice_points = static_cast<long>(std::ceil(o.width / o.lattice_spacing)) *
                              static_cast<long>(std::ceil(o.height / o.lattice_spacing));
  long work = 0;
  int attempt = 0;
  for (; attempt < o.max_attempts; ++attempt) {
    // Counted before the draw, as if it built its lattice: a draw is made only when it fits.
    if (work + obstacles + lattice_points > kMaxGeneratedWork) break;
    work += obstacles;
    Scene s;
    s.name = "random-" + std::to_string(seed);
    s.source = s.name;
    s.bounds = {0.0, 0.0, o.width, o.height};
    s.robot = o.robot;
    s.start = {o.start.x, o.start.y, 0.0};
    s.goal = o.goal;
    s.goal_tolerance = o.goal_tolerance;
    s.lattice_spacing = o.lattice_spacing;
    for (int i = 0; i < o.num_boxes; ++i) {
      const double w = size(rng), h = size(rng), x = ux(rng), y = uy(rng);
      s.obstacles.push_back(geometry::Box{x - 0.5 * w, y - 0.5 * h, x + 0.5 * w, y + 0.5 * h});
    }
    for (int i = 0; i < o.num_circles; ++i) {
      const double d = size(rng), x = ux(rng), y = uy(rng);
      s.obstacles.push_back(geometry::Circle{x, y, 0.5 * d});
    }
    const auto world = s.BuildWorld();
    if (!world->IsValid(s.start) || !world->IsValid(s.goal)) continue;
    work += lattice_points;
    const Lattice lattice(s.MakeProblem(world), LatticeOptions{1});
    if (Connected(lattice)) {
      AddMovers(seed, o, &s);
      return s;
    }
  }
  std::string why = "no connected scene in " + std::to_string(attempt) + " draws for seed " +
                    std::to_string(seed);
  if (attempt < o.max_attempts) {
    why += " (of max_attempts " + std::to_string(o.max_attempts) +
           "; the generation's work limit, " + std::to_string(kMaxGeneratedWork) +
           " obstacles and lattice points built over all draws, allows no more with " +
           std::to_string(obstacles) + " obstacles and " + std::to_string(lattice_points) +
           " lattice points a draw: ask for fewer obstacles or a coarser lattice)";
  }
  throw method::ConfigError("random scene", 0, why);
}

}  // namespace planbench::maps
