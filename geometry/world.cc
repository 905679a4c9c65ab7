#include "geometry/world.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "geometry/check_count.h"
#include "geometry/planar.h"

namespace planbench::geometry {
namespace {

using planar::PointSegmentDistance;
using planar::PolygonSignedDistance;
using planar::SegmentPolygonDistance;

constexpr double kInf = std::numeric_limits<double>::infinity();

// The plane is embedded in 3D as the slab |z| <= kHalfHeight: obstacles are prisms through it and
// the robot is a sphere centred at z = 0. The point of any prism nearest to the sphere centre then
// has z = 0, so 3D distances equal the planar ones. The slab is far taller than any obstacle is
// wide, so a penetration depth through the top or bottom face is never the smallest one.
double SlabHalfHeight(const Bounds& b, double radius) {
  return 10.0 * (std::max(b.width(), b.height()) + radius) + 1.0;
}

std::shared_ptr<fcl::CollisionGeometryd> MakeGeometry(const Obstacle& obstacle, double h,
                                                      fcl::Transform3d* pose) {
  pose->setIdentity();
  if (const auto* box = std::get_if<Box>(&obstacle)) {
    pose->translation() << 0.5 * (box->x_min + box->x_max), 0.5 * (box->y_min + box->y_max), 0.0;
    return std::make_shared<fcl::Boxd>(box->x_max - box->x_min, box->y_max - box->y_min, 2.0 * h);
  }
  if (const auto* c = std::get_if<Circle>(&obstacle)) {
    pose->translation() << c->cx, c->cy, 0.0;
    return std::make_shared<fcl::Cylinderd>(c->r, 2.0 * h);  // axis along z
  }
  const auto& poly = std::get<Polygon>(obstacle);
  const auto ccw = CounterClockwise(poly.vertices);
  const int n = static_cast<int>(ccw.size());
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
  for (const auto& v : ccw) vertices->emplace_back(v.x, v.y, -h);
  for (const auto& v : ccw) vertices->emplace_back(v.x, v.y, h);
  // Face list: count followed by vertex indices, outward normals by the right-hand rule.
  auto faces = std::make_shared<std::vector<int>>();
  faces->push_back(n);  // bottom, seen from below: clockwise in the plane
  for (int i = n - 1; i >= 0; --i) faces->push_back(i);
  faces->push_back(n);  // top
  for (int i = 0; i < n; ++i) faces->push_back(n + i);
  for (int i = 0; i < n; ++i) {  // sides
    const int j = (i + 1) % n;
    faces->insert(faces->end(), {4, i, j, n + j, n + i});
  }
  return std::make_shared<fcl::Convexd>(vertices, 2 + n, faces, /*throw_if_invalid=*/false);
}

// FCL would treat a polygon's prism as a general convex body through GJK/EPA, whose distances are
// off by up to 1e-6 and whose penetration depths are not the planar ones, so polygons get the exact
// planar narrow phase of geometry/planar.h while FCL's broadphase still culls them; boxes and
// discs use FCL's exact sphere-box and sphere-cylinder primitives.
// Each obstacle's CollisionObject carries a pointer to this as user data.
struct ObstacleTag {
  const std::vector<Vec2>* polygon = nullptr;  // null: FCL's narrow phase is exact for it
  int index = 0;                               // position in World::obstacles()
};

// The query object is the one without a tag.
const ObstacleTag* TagOf(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2,
                         fcl::CollisionObjectd** query) {
  const auto* tag = static_cast<const ObstacleTag*>(o1->getUserData());
  *query = o2;
  if (tag == nullptr) {
    tag = static_cast<const ObstacleTag*>(o2->getUserData());
    *query = o1;
  }
  return tag;
}

struct QueryData {
  Vec2 centre;
  double radius;
};

struct CollideData : QueryData {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  bool done = false;
};

bool CollideCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
  auto* d = static_cast<CollideData*>(data);
  if (d->done) return true;
  fcl::CollisionObjectd* query;
  const ObstacleTag* tag = TagOf(o1, o2, &query);
  if (tag->polygon != nullptr) {
    d->done = PolygonSignedDistance(*tag->polygon, d->centre) <= d->radius;  // touching collides
  } else {
    fcl::collide(o1, o2, d->request, d->result);
    d->done = d->result.isCollision();
  }
  return d->done;
}

struct DistanceData : QueryData {
  fcl::DistanceRequestd request;
  double min_distance = kInf;
  bool penetrating = false;
};

bool DistanceCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data,
                      double& dist) {
  auto* d = static_cast<DistanceData*>(data);
  fcl::CollisionObjectd* query;
  const ObstacleTag* tag = TagOf(o1, o2, &query);
  double distance;
  if (tag->polygon != nullptr) {
    distance = PolygonSignedDistance(*tag->polygon, d->centre) - d->radius;
  } else {
    fcl::DistanceResultd result;
    fcl::distance(o1, o2, d->request, result);
    distance = result.min_distance;  // FCL says -1 when penetrating
  }
  d->min_distance = std::min(d->min_distance, distance);
  // In contact, the depth pass (DepthCallback) measures every overlapping obstacle.
  d->penetrating = d->min_distance <= 0.0;
  dist = std::max(d->min_distance, 0.0);
  return d->penetrating;
}

struct DepthData : QueryData {
  fcl::CollisionRequestd request{/*num_max_contacts=*/16, /*enable_contact=*/true};
  double min_signed = kInf;
};

bool DepthCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
  auto* d = static_cast<DepthData*>(data);
  fcl::CollisionObjectd* query;
  const ObstacleTag* tag = TagOf(o1, o2, &query);
  if (tag->polygon != nullptr) {
    d->min_signed =
        std::min(d->min_signed, PolygonSignedDistance(*tag->polygon, d->centre) - d->radius);
    return false;
  }
  fcl::CollisionResultd result;
  fcl::collide(o1, o2, d->request, result);
  for (size_t i = 0; i < result.numContacts(); ++i) {
    d->min_signed = std::min(d->min_signed, -result.getContact(i).penetration_depth);
  }
  return false;
}

}  // namespace

struct World::Impl {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  std::vector<ObstacleTag> tags;
  std::vector<std::vector<Vec2>> polygons;  // counter-clockwise vertices
  // Every obstacle as a convex outline (boxes and polygons, counter-clockwise) or a disc, for the
  // exact swept-disc test of straight motions.
  std::vector<std::vector<Vec2>> outlines;
  std::vector<Circle> discs;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::shared_ptr<fcl::Sphered> robot;

  // The query object lives on the caller's stack, so concurrent queries share nothing mutable.
  fcl::CollisionObjectd RobotAt(const Vec2& p) const {
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() << p.x, p.y, 0.0;
    return fcl::CollisionObjectd(robot, tf);
  }
};

World::World(Bounds bounds, double robot_radius, std::vector<Obstacle> obstacles,
             std::vector<MovingObstacle> movers)
    : bounds_(bounds),
      robot_radius_(robot_radius),
      obstacles_(std::move(obstacles)),
      impl_(std::make_unique<Impl>()),
      movers_(std::move(movers)) {
  InitMovers();
  const double h = SlabHalfHeight(bounds_, robot_radius_);
  impl_->robot = std::make_shared<fcl::Sphered>(robot_radius_);
  std::vector<fcl::CollisionObjectd*> raw;
  impl_->tags.resize(obstacles_.size());
  impl_->polygons.reserve(obstacles_.size());
  impl_->outlines.resize(obstacles_.size());
  impl_->discs.resize(obstacles_.size());
  for (size_t i = 0; i < obstacles_.size(); ++i) {
    if (const auto* box = std::get_if<Box>(&obstacles_[i])) {
      impl_->outlines[i] = {{box->x_min, box->y_min},
                            {box->x_max, box->y_min},
                            {box->x_max, box->y_max},
                            {box->x_min, box->y_max}};
    } else if (const auto* poly = std::get_if<Polygon>(&obstacles_[i])) {
      impl_->outlines[i] = CounterClockwise(poly->vertices);
    } else {
      impl_->discs[i] = std::get<Circle>(obstacles_[i]);
    }
  }
  for (size_t i = 0; i < obstacles_.size(); ++i) {
    fcl::Transform3d tf;
    auto geometry = MakeGeometry(obstacles_[i], h, &tf);
    if (const auto* poly = std::get_if<Polygon>(&obstacles_[i])) {
      impl_->polygons.push_back(CounterClockwise(poly->vertices));
      impl_->tags[i].polygon = &impl_->polygons.back();
    }
    impl_->objects.push_back(std::make_unique<fcl::CollisionObjectd>(geometry, tf));
    impl_->tags[i].index = static_cast<int>(i);
    impl_->objects.back()->setUserData(&impl_->tags[i]);
    impl_->objects.back()->computeAABB();
    raw.push_back(impl_->objects.back().get());
  }
  impl_->manager.registerObjects(raw);
  impl_->manager.setup();
}

World::~World() = default;

double World::BoundsClearance(const Vec2& p) const {
  return std::min(
             {p.x - bounds_.x_min, bounds_.x_max - p.x, p.y - bounds_.y_min, bounds_.y_max - p.y}) -
         robot_radius_;
}

bool World::IsValid(const Vec2& p) const {
  internal::CountCollisionCheck();
  return Free(p);
}

bool World::Free(const Vec2& p) const {
  if (!(BoundsClearance(p) >= 0.0)) return false;  // also rejects NaN
  if (impl_->objects.empty()) return true;
  auto query = impl_->RobotAt(p);
  CollideData data;
  data.centre = p;
  data.radius = robot_radius_;
  impl_->manager.collide(&query, &data, CollideCallback);
  return !data.done;
}

double World::ObstacleClearance(const Vec2& p) const {
  if (impl_->objects.empty()) return kInf;
  auto query = impl_->RobotAt(p);
  DistanceData data;
  data.centre = p;
  data.radius = robot_radius_;
  impl_->manager.distance(&query, &data, DistanceCallback);
  if (!data.penetrating) return data.min_distance;
  // FCL reports -1 for penetrating pairs; the contacts carry the penetration depth.
  DepthData depth;
  depth.centre = p;
  depth.radius = robot_radius_;
  impl_->manager.collide(&query, &depth, DepthCallback);
  return depth.min_signed;
}

double World::Clearance(const Vec2& p) const {
  return std::min(ObstacleClearance(p), BoundsClearance(p));
}

namespace {
struct CandidateData {
  std::vector<int> indices;
};

bool CandidateCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
  fcl::CollisionObjectd* query;
  const ObstacleTag* tag = TagOf(o1, o2, &query);
  static_cast<CandidateData*>(data)->indices.push_back(tag->index);
  return false;  // every overlapping leaf
}
}  // namespace

// The swept disc of a straight motion a -> b is the set of points within `radius` of the
// segment ab, so the motion is free exactly when the segment keeps a distance greater than
// `radius` from every obstacle. FCL's broadphase returns the obstacles whose boxes overlap the
// segment's box grown by the radius (the only ones that can be that close); their distances to
// the segment are computed in closed form. Nothing is sampled, so no collision can slip between
// two checks, and grazing motions cost no more than any other.
bool World::SegmentClear(const Vec2& a, const Vec2& b, double radius) const {
  if (impl_->objects.empty()) return true;
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() << 0.5 * (a.x + b.x), 0.5 * (a.y + b.y), 0.0;
  const double h = SlabHalfHeight(bounds_, robot_radius_);
  fcl::CollisionObjectd query(std::make_shared<fcl::Boxd>(std::abs(b.x - a.x) + 2.0 * radius,
                                                          std::abs(b.y - a.y) + 2.0 * radius, h),
                              tf);
  CandidateData data;
  impl_->manager.collide(&query, &data, CandidateCallback);
  for (const int i : data.indices) {
    const auto& outline = impl_->outlines[i];
    const double d = outline.empty()
                         ? PointSegmentDistance({impl_->discs[i].cx, impl_->discs[i].cy}, a, b) -
                               impl_->discs[i].r
                         : SegmentPolygonDistance(a, b, outline);
    if (!(d > radius)) return false;  // touching is a collision
  }
  return true;
}

bool World::IsMotionValid(const Pose2& a, const Pose2& b) const {
  internal::CountCollisionCheck();
  // The bounds are convex: both discs inside means every disc between is inside.
  if (!Free(a.position()) || !Free(b.position())) return false;
  return SegmentClear(a.position(), b.position(), robot_radius_);
}

// An arc piece between parameters t1 and t2 stays within its sagitta s = R (1 - cos(d/2)) of
// its chord (R the turning radius, d the heading change) and the chord within s of the arc. So
// the piece is free when the chord is free for a disc of radius r + s, and collides when the
// chord collides for a disc of radius r - s; otherwise it is halved, which divides s by about 4.
// Pieces whose sagitta falls below 1e-9 without a decision graze an obstacle to within 1e-9 and
// are reported as colliding (conservative; touching is a collision anyway). The bounds are not
// convex along an arc, so the arc's extreme points are checked against them.
bool World::IsArcValid(const Pose2& start, WheelSpeeds u, double dt,
                       const DiffDriveModel& model) const {
  internal::CountCollisionCheck();
  if (!Free(start.position())) return false;
  const double speed = std::abs(DiffDriveModel::LinearSpeed(u));
  const double omega = model.AngularSpeed(u);
  const Pose2 end = model.Propagate(start, u, dt);
  if (!Free(end.position())) return false;
  if (speed * dt == 0.0) return true;  // rotation in place: the disc does not move
  // Extremes of x and y on the arc occur where the heading crosses a multiple of pi/2.
  if (omega != 0.0) {
    const double t0 = start.theta, t1 = start.theta + omega * dt;
    const double lo = std::min(t0, t1), hi = std::max(t0, t1);
    for (double k = std::ceil(lo / (kPi / 2)); k * (kPi / 2) <= hi; k += 1.0) {
      const double t = (k * (kPi / 2) - t0) / omega;
      if (t > 0.0 && t < dt && !(BoundsClearance(model.Propagate(start, u, t).position()) >= 0.0))
        return false;
    }
  }
  if (impl_->objects.empty()) return true;
  const double turn_radius = omega == 0.0 ? 0.0 : speed / std::abs(omega);
  struct Piece {
    double t1, t2;
    Vec2 p1, p2;
  };
  std::vector<Piece> stack;
  // Start from pieces that turn by at most a quarter circle, where the sagitta bound is tight.
  const int pieces = std::max(1, static_cast<int>(std::ceil(std::abs(omega * dt) / (kPi / 2))));
  Vec2 prev = start.position();
  for (int k = 1; k <= pieces; ++k) {
    const double t = dt * k / pieces;
    const Vec2 next = k == pieces ? end.position() : model.Propagate(start, u, t).position();
    stack.push_back({dt * (k - 1) / pieces, t, prev, next});
    prev = next;
  }
  while (!stack.empty()) {
    const Piece s = stack.back();
    stack.pop_back();
    const double half_turn = 0.25 * std::abs(omega) * (s.t2 - s.t1);
    const double sagitta = 2.0 * turn_radius * std::sin(half_turn) * std::sin(half_turn);
    if (SegmentClear(s.p1, s.p2, robot_radius_ + sagitta)) continue;
    if (sagitta < 1e-9) return false;
    if (sagitta < robot_radius_ && !SegmentClear(s.p1, s.p2, robot_radius_ - sagitta)) return false;
    const double tm = 0.5 * (s.t1 + s.t2);
    const Vec2 m = model.Propagate(start, u, tm).position();
    stack.push_back({s.t1, tm, s.p1, m});
    stack.push_back({tm, s.t2, m, s.p2});
  }
  return true;
}

namespace {

// Distance along the ray o + t d (|d| = 1, t >= 0) to a box; 0 when o is inside or on it,
// +infinity when the ray misses. Slab method (Kay & Kajiya 1986).
double RayBox(const Vec2& o, const Vec2& d, const Box& b) {
  if (o.x >= b.x_min && o.x <= b.x_max && o.y >= b.y_min && o.y <= b.y_max) return 0.0;
  double t_in = 0.0, t_out = kInf;
  const double lo[2] = {b.x_min, b.y_min}, hi[2] = {b.x_max, b.y_max};
  const double oo[2] = {o.x, o.y}, dd[2] = {d.x, d.y};
  for (int k = 0; k < 2; ++k) {
    if (dd[k] == 0.0) {
      if (oo[k] < lo[k] || oo[k] > hi[k]) return kInf;
      continue;
    }
    double t1 = (lo[k] - oo[k]) / dd[k], t2 = (hi[k] - oo[k]) / dd[k];
    if (t1 > t2) std::swap(t1, t2);
    t_in = std::max(t_in, t1);
    t_out = std::min(t_out, t2);
  }
  return t_in <= t_out ? t_in : kInf;
}

// To a disc: the smaller root of |o + t d - c|^2 = r^2.
double RayCircle(const Vec2& o, const Vec2& d, const Circle& c) {
  const double px = o.x - c.cx, py = o.y - c.cy;
  const double cc = px * px + py * py - c.r * c.r;
  if (cc <= 0.0) return 0.0;
  const double b = px * d.x + py * d.y;
  if (b >= 0.0) return kInf;  // pointing away from an outside origin
  const double disc = b * b - cc;
  if (disc < 0.0) return kInf;
  // cc / (-b + sqrt(disc)) is the smaller root without cancellation.
  return cc / (-b + std::sqrt(disc));
}

// To a counter-clockwise convex polygon: Cyrus-Beck clipping of the ray by each edge's
// half-plane.
double RayPolygon(const Vec2& o, const Vec2& d, const std::vector<Vec2>& v) {
  double t_in = 0.0, t_out = kInf;
  for (size_t i = 0; i < v.size(); ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % v.size()];
    // Inside is to the left of a -> b: n . (p - a) >= 0 with n = (-(b.y - a.y), b.x - a.x).
    const double nx = -(b.y - a.y), ny = b.x - a.x;
    const double num = nx * (o.x - a.x) + ny * (o.y - a.y);  // >= 0: o on the inner side
    const double den = nx * d.x + ny * d.y;
    if (den == 0.0) {
      if (num < 0.0) return kInf;
      continue;
    }
    const double t = -num / den;
    if (den > 0.0) {
      t_in = std::max(t_in, t);  // entering this half-plane
    } else {
      t_out = std::min(t_out, t);
    }
    if (t_in > t_out) return kInf;
  }
  return t_in;
}

// To the bounds' edge from inside; 0 from outside or on the edge.
double RayBoundsExit(const Vec2& o, const Vec2& d, const Bounds& b) {
  if (!(o.x > b.x_min && o.x < b.x_max && o.y > b.y_min && o.y < b.y_max)) return 0.0;
  double t = kInf;
  if (d.x > 0.0) t = std::min(t, (b.x_max - o.x) / d.x);
  if (d.x < 0.0) t = std::min(t, (b.x_min - o.x) / d.x);
  if (d.y > 0.0) t = std::min(t, (b.y_max - o.y) / d.y);
  if (d.y < 0.0) t = std::min(t, (b.y_min - o.y) / d.y);
  return t;
}

}  // namespace

void World::RayFan(const Vec2& origin, const double* angles, int n, double max_range,
                   double* ranges) const {
  // From inside the bounds every ray leaves them within the diagonal (and from outside reads 0),
  // which also keeps the broadphase box finite for max_range = infinity.
  max_range = std::min(max_range, std::hypot(bounds_.width(), bounds_.height()));
  CandidateData data;
  if (!impl_->objects.empty() && n > 0 && max_range > 0.0) {
    // Every obstacle a ray of the fan can hit overlaps the square of half-side max_range.
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() << origin.x, origin.y, 0.0;
    const double h = SlabHalfHeight(bounds_, robot_radius_);
    fcl::CollisionObjectd query(std::make_shared<fcl::Boxd>(2.0 * max_range, 2.0 * max_range, h),
                                tf);
    impl_->manager.collide(&query, &data, CandidateCallback);
  }
  for (int k = 0; k < n; ++k) {
    const Vec2 d{std::cos(angles[k]), std::sin(angles[k])};
    double t = std::min(max_range, RayBoundsExit(origin, d, bounds_));
    for (const int i : data.indices) {
      if (t <= 0.0) break;
      const auto& outline = impl_->outlines[i];
      double hit;
      if (outline.empty()) {
        hit = RayCircle(origin, d, impl_->discs[i]);
      } else if (const auto* box = std::get_if<Box>(&obstacles_[i])) {
        hit = RayBox(origin, d, *box);
      } else {
        hit = RayPolygon(origin, d, outline);
      }
      t = std::min(t, hit);
    }
    ranges[k] = std::max(t, 0.0);
  }
}

double World::RayCast(const Vec2& origin, double angle, double max_range) const {
  double range = 0.0;
  RayFan(origin, &angle, 1, max_range, &range);
  return range;
}

}  // namespace planbench::geometry
