#include "pioneer_tracking/core/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace pioneer_tracking {

namespace {

// Touching tolerance [m]: distances at or below it count as contact.
constexpr double kEps = 1e-12;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Calls f(a, b) for every edge of a polygon or segment. Degenerate inputs are handled without
// crashing: a polygon with fewer than 3 points is treated as the open polyline through them, a
// single point as a zero-length edge, no points as no edges.
template <class F>
void forEachEdge(const Shape& s, F&& f) {
  const std::vector<Vec2>& p = s.points;
  const size_t n = p.size();
  if (n == 0) return;
  if (n == 1) {
    f(p[0], p[0]);
    return;
  }
  if (s.kind == Shape::Kind::kSegment || n == 2) {
    for (size_t i = 0; i + 1 < n; ++i) f(p[i], p[i + 1]);
    return;
  }
  for (size_t i = 0; i < n; ++i) f(p[i], p[(i + 1) % n]);
}

// True for a polygon with an interior (≥ 3 vertices).
bool isSolidPolygon(const Shape& s) {
  return s.kind == Shape::Kind::kPolygon && s.points.size() >= 3;
}

// Crossing-number test (even-odd; equal to the winding rule for simple polygons). Points on the
// boundary may go either way: callers treat the boundary through the edge distances.
bool insidePolygon(const std::vector<Vec2>& pts, const Vec2& q) {
  bool inside = false;
  const size_t n = pts.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = pts[i];
    const Vec2& b = pts[j];
    if ((a.y() > q.y()) != (b.y() > q.y())) {
      const double x = a.x() + (q.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (q.x() < x) inside = !inside;
    }
  }
  return inside;
}

Vec2 closestOnSegment(const Vec2& a, const Vec2& b, const Vec2& q) {
  const Vec2 e = b - a;
  const double ee = e.squaredNorm();
  if (ee == 0.0) return a;
  const double s = std::clamp((q - a).dot(e) / ee, 0.0, 1.0);
  return a + s * e;
}

// Exact distance between segments [a, b] and [c, d]: 0 when they cross, otherwise the smallest
// of the four end-point-to-segment distances (the minimum of two disjoint segments is always
// attained at an end point of one of them).
double segmentSegmentDistance(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a);
  const double d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c);
  const double d4 = cross(d - c, b - c);
  if (((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) &&
      ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))) {
    return 0.0;
  }
  return std::min({pointSegmentDistance(c, d, a), pointSegmentDistance(c, d, b),
                   pointSegmentDistance(a, b, c), pointSegmentDistance(a, b, d)});
}

double raySegment(const Vec2& o, const Vec2& d, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const Vec2 w = a - o;
  const double ee = e.squaredNorm();
  const double denom = cross(d, e);
  if (denom * denom > kEps * kEps * ee) {
    // o + t·d = a + s·e, solved with 2-D cross products.
    const double t = cross(w, e) / denom;
    if (t < -kEps) return kInf;
    const double s = cross(w, d) / denom;
    // Off the segment by more than kEps [m] beyond an end point: (s or s − 1)² · |e|² > kEps².
    if (s < 0.0 && s * s * ee > kEps * kEps) return kInf;
    if (s > 1.0 && (s - 1.0) * (s - 1.0) * ee > kEps * kEps) return kInf;
    return std::max(t, 0.0);
  }
  // Parallel (or a zero-length segment): only a collinear segment can be hit, at its end point
  // nearest along the ray (0 when the origin lies on it).
  if (std::abs(cross(w, d)) > kEps) return kInf;
  const double ta = w.dot(d);
  const double tb = (b - o).dot(d);
  const double lo = std::min(ta, tb);
  const double hi = std::max(ta, tb);
  if (hi < -kEps) return kInf;
  return std::max(lo, 0.0);
}

double rayCircle(const Vec2& o, const Vec2& d, const Vec2& c, double r) {
  const Vec2 f = o - c;
  const double fn = f.norm();
  if (fn <= r) return 0.0;
  const double b = f.dot(d);
  if (b >= 0.0) return kInf;     // outside and heading away
  const double h = cross(f, d);  // signed distance from the centre to the ray's line
  const double ah = std::abs(h);
  if (ah > r + kEps) return kInf;
  const double disc = ah >= r ? 0.0 : (r - ah) * (r + ah);
  // Nearer root of t² + 2bt + (|f|² − r²) = 0 in the cancellation-free form c / (−b + √disc).
  return (fn - r) * (fn + r) / (-b + std::sqrt(disc));
}

double circleEdgesDistance(const Vec2& c, double r, const Shape& s) {
  if (isSolidPolygon(s) && insidePolygon(s.points, c)) return 0.0;
  double best = kInf;
  forEachEdge(s, [&](const Vec2& a, const Vec2& b) {
    best = std::min(best, pointSegmentDistance(a, b, c));
  });
  return std::max(best - r, 0.0);
}

double edgesEdgesDistance(const Shape& a, const Shape& b) {
  if (isSolidPolygon(a)) {
    for (const Vec2& p : b.points) {
      if (insidePolygon(a.points, p)) return 0.0;
    }
  }
  if (isSolidPolygon(b)) {
    for (const Vec2& p : a.points) {
      if (insidePolygon(b.points, p)) return 0.0;
    }
  }
  double best = kInf;
  forEachEdge(a, [&](const Vec2& p0, const Vec2& p1) {
    forEachEdge(b, [&](const Vec2& q0, const Vec2& q1) {
      best = std::min(best, segmentSegmentDistance(p0, p1, q0, q1));
    });
  });
  return best;
}

// Distance before the touching tolerance is applied.
double rawClearance(const Shape& a, const Shape& b) {
  const bool ca = a.kind == Shape::Kind::kCircle;
  const bool cb = b.kind == Shape::Kind::kCircle;
  if (ca && cb) return std::max((a.center - b.center).norm() - a.radius - b.radius, 0.0);
  if (ca) return circleEdgesDistance(a.center, a.radius, b);
  if (cb) return circleEdgesDistance(b.center, b.radius, a);
  return edgesEdgesDistance(a, b);
}

}  // namespace

double pointSegmentDistance(const Vec2& a, const Vec2& b, const Vec2& q) {
  return (q - closestOnSegment(a, b, q)).norm();
}

PoseTransform::PoseTransform(const Pose2& p)
    : x(p.x), y(p.y), c(std::cos(p.yaw)), s(std::sin(p.yaw)) {}

Vec2 Pose2::apply(const Vec2& local) const { return PoseTransform(*this).apply(local); }

Pose2 Pose2::compose(const Pose2& other) const {
  const Vec2 p = apply(other.position());
  return {p.x(), p.y(), yaw + other.yaw};
}

Shape Shape::circle(const Vec2& c, double r) {
  Shape s;
  s.kind = Kind::kCircle;
  s.center = c;
  s.radius = r;
  return s;
}

Shape Shape::polygon(std::vector<Vec2> pts) {
  Shape s;
  s.kind = Kind::kPolygon;
  s.points = std::move(pts);
  return s;
}

Shape Shape::segment(const Vec2& a, const Vec2& b) {
  Shape s;
  s.kind = Kind::kSegment;
  s.points = {a, b};
  return s;
}

Shape Shape::box(const Vec2& c, double sx, double sy, double yaw) {
  const Pose2 pose{c.x(), c.y(), yaw};
  const double hx = 0.5 * sx;
  const double hy = 0.5 * sy;
  return polygon(
      {pose.apply({-hx, -hy}), pose.apply({hx, -hy}), pose.apply({hx, hy}), pose.apply({-hx, hy})});
}

Shape Shape::transformed(const Pose2& pose) const {
  Shape s = *this;
  s.center = pose.apply(center);
  for (Vec2& p : s.points) p = pose.apply(p);
  return s;
}

void Shape::boundingCircle(Vec2& c, double& r) const {
  if (kind == Kind::kCircle) {
    c = center;
    r = std::max(radius, 0.0);
    return;
  }
  c = Vec2::Zero();
  r = 0.0;
  if (points.empty()) return;
  for (const Vec2& p : points) c += p;
  c /= static_cast<double>(points.size());
  for (const Vec2& p : points) r = std::max(r, (p - c).norm());
}

double rayCast(const Vec2& o, const Vec2& d, const Shape& s) {
  if (s.kind == Shape::Kind::kCircle) return rayCircle(o, d, s.center, s.radius);
  if (isSolidPolygon(s) && insidePolygon(s.points, o)) return 0.0;
  double best = kInf;
  forEachEdge(s,
              [&](const Vec2& a, const Vec2& b) { best = std::min(best, raySegment(o, d, a, b)); });
  return best;
}

bool overlaps(const Shape& a, const Shape& b) { return rawClearance(a, b) <= kEps; }

double clearance(const Shape& a, const Shape& b) {
  const double c = rawClearance(a, b);
  return c <= kEps ? 0.0 : c;
}

double distanceToPoint(const Shape& s, const Vec2& p) {
  if (s.kind == Shape::Kind::kCircle) return std::max((p - s.center).norm() - s.radius, 0.0);
  return circleEdgesDistance(p, 0.0, s);
}

Vec2 closestPoint(const Shape& s, const Vec2& p) {
  if (s.kind == Shape::Kind::kCircle) {
    const Vec2 v = p - s.center;
    const double n = v.norm();
    if (n <= s.radius) return p;
    return s.center + (s.radius / n) * v;
  }
  if (isSolidPolygon(s) && insidePolygon(s.points, p)) return p;
  Vec2 best = p;  // an empty shape has no point: p is returned unchanged
  double best_d = kInf;
  forEachEdge(s, [&](const Vec2& a, const Vec2& b) {
    const Vec2 q = closestOnSegment(a, b, p);
    const double dq = (q - p).norm();
    if (dq < best_d) {
      best_d = dq;
      best = q;
    }
  });
  return best;
}

}  // namespace pioneer_tracking
