#include "geometry/moving.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace planbench::geometry {

const char* MoverModeName(MoverMode mode) {
  switch (mode) {
    case MoverMode::kLoop:
      return "loop";
    case MoverMode::kYoyo:
      return "yoyo";
    case MoverMode::kOnce:
      return "once";
  }
  return "loop";
}

Vec2 ShapeCentre(const Obstacle& shape) {
  if (const auto* b = std::get_if<Box>(&shape))
    return {0.5 * (b->x_min + b->x_max), 0.5 * (b->y_min + b->y_max)};
  if (const auto* c = std::get_if<Circle>(&shape)) return {c->cx, c->cy};
  const auto& v = std::get<Polygon>(shape).vertices;
  Vec2 sum{0.0, 0.0};
  for (const auto& p : v) sum = {sum.x + p.x, sum.y + p.y};
  const double n = static_cast<double>(std::max<size_t>(v.size(), 1));
  return {sum.x / n, sum.y / n};
}

Obstacle Translated(const Obstacle& shape, const Vec2& d) {
  if (const auto* b = std::get_if<Box>(&shape))
    return Box{b->x_min + d.x, b->y_min + d.y, b->x_max + d.x, b->y_max + d.y};
  if (const auto* c = std::get_if<Circle>(&shape)) return Circle{c->cx + d.x, c->cy + d.y, c->r};
  Polygon p = std::get<Polygon>(shape);
  for (auto& v : p.vertices) v = {v.x + d.x, v.y + d.y};
  return p;
}

Bounds ShapeExtent(const Obstacle& shape) {
  if (const auto* b = std::get_if<Box>(&shape)) return {b->x_min, b->y_min, b->x_max, b->y_max};
  if (const auto* c = std::get_if<Circle>(&shape))
    return {c->cx - c->r, c->cy - c->r, c->cx + c->r, c->cy + c->r};
  const auto& v = std::get<Polygon>(shape).vertices;
  Bounds e{v[0].x, v[0].y, v[0].x, v[0].y};
  for (const auto& p : v) {
    e.x_min = std::min(e.x_min, p.x);
    e.y_min = std::min(e.y_min, p.y);
    e.x_max = std::max(e.x_max, p.x);
    e.y_max = std::max(e.y_max, p.y);
  }
  return e;
}

std::string DescribeShape(const Obstacle& shape) {
  std::ostringstream s;
  const Vec2 c = ShapeCentre(shape);
  if (const auto* b = std::get_if<Box>(&shape)) {
    s << "box " << b->x_max - b->x_min << " x " << b->y_max - b->y_min;
  } else if (const auto* d = std::get_if<Circle>(&shape)) {
    s << "circle r " << d->r;
  } else {
    s << "polygon of " << std::get<Polygon>(shape).vertices.size() << " vertices";
  }
  s << " at (" << c.x << ", " << c.y << ")";
  return s.str();
}

std::string DescribeMotion(const MovingObstacle& m) {
  std::ostringstream s;
  if (m.has_waypoints) {
    s << "waypoints x" << m.waypoints.size() << " at speed " << m.speed << ", "
      << MoverModeName(m.mode);
  } else {
    s << "velocity (" << m.velocity.x << ", " << m.velocity.y << "), speed "
      << std::hypot(m.velocity.x, m.velocity.y) << (m.bounce ? ", bouncing" : ", not bouncing");
  }
  return s.str();
}

MoverPath::MoverPath(const MovingObstacle& m, const Bounds& bounds)
    : waypoints_(m.has_waypoints), bounce_(m.bounce), centre_(ShapeCentre(m.shape)) {
  if (!waypoints_) {
    // The centre may range over the bounds shrunk by the shape's reach on either side of it.
    const Bounds e = ShapeExtent(m.shape);
    const double c[2] = {centre_.x, centre_.y};
    const double reach_lo[2] = {c[0] - e.x_min, c[1] - e.y_min};
    const double reach_hi[2] = {e.x_max - c[0], e.y_max - c[1]};
    const double b_lo[2] = {bounds.x_min, bounds.y_min}, b_hi[2] = {bounds.x_max, bounds.y_max};
    v_[0] = m.velocity.x;
    v_[1] = m.velocity.y;
    for (int k = 0; k < 2; ++k) {
      lo_[k] = b_lo[k] + reach_lo[k];
      span_[k] = std::max(0.0, b_hi[k] - reach_hi[k] - lo_[k]);
      u0_[k] = std::clamp(c[k] - lo_[k], 0.0, span_[k]);
    }
    return;
  }
  speed_ = m.speed;
  periodic_ = m.mode != MoverMode::kOnce;
  points_ = m.waypoints;
  if (m.mode == MoverMode::kLoop) {
    const Vec2& a = points_.back();
    const Vec2& b = points_.front();
    if (a.x != b.x || a.y != b.y) points_.push_back(b);
  } else if (m.mode == MoverMode::kYoyo) {
    for (int i = static_cast<int>(m.waypoints.size()) - 2; i >= 0; --i)
      points_.push_back(m.waypoints[i]);
  }
  arc_.assign(1, 0.0);
  for (size_t i = 1; i < points_.size(); ++i) {
    arc_.push_back(arc_.back() +
                   std::hypot(points_[i].x - points_[i - 1].x, points_[i].y - points_[i - 1].y));
  }
}

// The unbounded coordinate u0 + v t folded into [0, span]: reflection off both ends, the
// triangle wave of period 2 span.
double MoverPath::FoldAxis(int k, double t) const {
  if (span_[k] <= 0.0 || v_[k] == 0.0) return lo_[k] + u0_[k];
  const double period = 2.0 * span_[k];
  double m = std::fmod(u0_[k] + v_[k] * t, period);
  if (m < 0.0) m += period;
  return lo_[k] + (m <= span_[k] ? m : period - m);
}

Vec2 MoverPath::Offset(double t) const {
  if (t <= 0.0) return {0.0, 0.0};
  if (waypoints_) return OffsetAlongWaypoints(t);
  if (!bounce_) return {v_[0] * t, v_[1] * t};
  return {FoldAxis(0, t) - centre_.x, FoldAxis(1, t) - centre_.y};
}

Vec2 MoverPath::OffsetAlongWaypoints(double t) const {
  const double period = arc_.back();
  double s = speed_ * t;
  if (periodic_) {
    s = period > 0.0 ? std::fmod(s, period) : 0.0;
  } else if (s >= period) {
    return {points_.back().x - centre_.x, points_.back().y - centre_.y};
  }
  const size_t n = points_.size();
  size_t k = static_cast<size_t>(std::upper_bound(arc_.begin(), arc_.end(), s) - arc_.begin());
  k = std::clamp<size_t>(k, 1, n - 1) - 1;
  const double len = arc_[k + 1] - arc_[k];
  const double f = len > 0.0 ? std::clamp((s - arc_[k]) / len, 0.0, 1.0) : 0.0;
  const Vec2& a = points_[k];
  const Vec2& b = points_[k + 1];
  return {a.x + f * (b.x - a.x) - centre_.x, a.y + f * (b.y - a.y) - centre_.y};
}

double MoverPath::BreakpointRate() const {
  if (waypoints_) {
    const double period = arc_.back();
    if (!periodic_ || !(period > 0.0)) return 0.0;
    return static_cast<double>(arc_.size() - 1) * speed_ / period;
  }
  if (!bounce_) return 0.0;
  double rate = 0.0;
  for (int k = 0; k < 2; ++k) {
    if (span_[k] > 0.0 && v_[k] != 0.0) rate += std::abs(v_[k]) / span_[k];
  }
  return rate;
}

void MoverPath::Breakpoints(double t0, double t1, std::vector<double>* out) const {
  if (!(t1 > t0)) return;
  const size_t first = out->size();
  auto add = [&](double t) {
    if (t > t0 && t < t1) out->push_back(t);
  };
  if (waypoints_) {
    const double period = arc_.back();
    if (!(period > 0.0)) return;
    if (!periodic_) {
      for (size_t k = 1; k < arc_.size(); ++k) add(arc_[k] / speed_);
      return;
    }
    const double n0 = std::floor(std::max(t0, 0.0) * speed_ / period);
    const double n1 = std::floor(t1 * speed_ / period);
    for (double n = n0; n <= n1; n += 1.0) {
      for (size_t k = 0; k + 1 < arc_.size(); ++k) add((n * period + arc_[k]) / speed_);
    }
    return;
  }
  if (!bounce_) return;
  for (int k = 0; k < 2; ++k) {
    if (span_[k] <= 0.0 || v_[k] == 0.0) continue;
    // u(t) = u0 + v t reflects where it crosses a multiple of span.
    const double ua = u0_[k] + v_[k] * t0, ub = u0_[k] + v_[k] * t1;
    const double lo = std::min(ua, ub), hi = std::max(ua, ub);
    for (double j = std::floor(lo / span_[k]) + 1.0; j * span_[k] < hi; j += 1.0)
      add((j * span_[k] - u0_[k]) / v_[k]);
  }
  std::sort(out->begin() + first, out->end());
}

}  // namespace planbench::geometry
