// 2-D geometry for the simulator and the laser: shapes, poses, exact ray casting, overlap and
// clearance. Eigen + std only (part of the ROS-free core). SI units, REP 103 (x forward, yaw
// counter-clockwise).
#pragma once

#include <limits>
#include <vector>

#include "pioneer_tracking/core/types.hpp"

namespace pioneer_tracking {

/// A planar pose: position [m] and yaw [rad].
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  Vec2 position() const { return {x, y}; }
  /// Maps a point from this pose's frame to the parent frame.
  Vec2 apply(const Vec2& local) const;
  /// Composition: (this ∘ other), i.e. `other` expressed in this pose's frame, to the parent.
  Pose2 compose(const Pose2& other) const;
};

/// A pose's transform with its cosine and sine computed once, for mapping many points: apply()
/// gives bit for bit what Pose2::apply gives (the same operations), without a sin/cos per point.
struct PoseTransform {
  double x, y, c, s;
  explicit PoseTransform(const Pose2& p);
  Vec2 apply(const Vec2& local) const {
    return {x + c * local.x() - s * local.y(), y + s * local.x() + c * local.y()};
  }
};

/// A shape in the plane: a circle, a closed polygon, or a segment (an open, zero-thickness wall).
struct Shape {
  enum class Kind { kCircle, kPolygon, kSegment };
  Kind kind = Kind::kCircle;
  Vec2 center = Vec2::Zero();  ///< circle centre [m]
  double radius = 0.0;         ///< circle radius [m], > 0
  std::vector<Vec2> points;    ///< polygon vertices (≥ 3, either winding, simple) or the 2
                               ///< end points of a segment [m]

  /// Factories. They do not check their input (r > 0, ≥ 3 polygon points); degenerate shapes
  /// never crash the functions below: a circle of radius ≤ 0 acts as its centre point, a polygon
  /// of 1 or 2 points as the point or segment through them, a shape without points as nothing.
  static Shape circle(const Vec2& c, double r);
  static Shape polygon(std::vector<Vec2> pts);
  static Shape segment(const Vec2& a, const Vec2& b);
  /// Axis-aligned box centred at `c` with full sizes (sx, sy), rotated by `yaw` about `c`.
  static Shape box(const Vec2& c, double sx, double sy, double yaw = 0.0);

  /// The same shape moved by `pose` (shape coordinates are in the pose's frame).
  Shape transformed(const Pose2& pose) const;
  /// Centre and radius of a circle enclosing the shape (not necessarily the smallest).
  void boundingCircle(Vec2& center, double& radius) const;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Distance t ≥ 0 along the ray o + t·d (d a unit vector) to the first point of the shape, or
/// +inf when the ray misses. A ray starting inside a circle or polygon (or on a segment) returns 0:
/// the sensor is inside an obstacle.
double rayCast(const Vec2& o, const Vec2& d, const Shape& s);

/// True when the two shapes share at least one point (touching counts).
bool overlaps(const Shape& a, const Shape& b);

/// Smallest distance between the two shapes [m]; 0 when they overlap.
double clearance(const Shape& a, const Shape& b);

/// Smallest distance from point p to the shape's boundary or interior [m]; 0 inside.
double distanceToPoint(const Shape& s, const Vec2& p);

/// The point of shape `s` closest to point p (p itself when p is inside).
Vec2 closestPoint(const Shape& s, const Vec2& p);

/// Distance from point q to the segment [a, b] [m] (to a when a = b).
double pointSegmentDistance(const Vec2& a, const Vec2& b, const Vec2& q);

}  // namespace pioneer_tracking
