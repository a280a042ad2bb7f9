// Tests of the 2-D geometry: poses, shapes, exact ray casting, overlap and clearance, each
// against hand-computed analytic values.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pioneer_tracking/core/geometry.hpp"

using namespace pioneer_tracking;

namespace {

constexpr double kTol = 1e-12;
const double kSqrt2 = std::sqrt(2.0);

Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

const Vec2 kO(0.0, 0.0);
const Vec2 kX(1.0, 0.0);

}  // namespace

TEST(Pose2, ApplyAndCompose) {
  const Pose2 a{1.0, 2.0, M_PI / 2.0};
  const Vec2 p = a.apply({1.0, 0.0});
  EXPECT_NEAR(p.x(), 1.0, kTol);
  EXPECT_NEAR(p.y(), 3.0, kTol);
  const Pose2 b{3.0, 0.0, M_PI / 4.0};
  const Pose2 ab = a.compose(b);
  EXPECT_NEAR(ab.x, 1.0, kTol);
  EXPECT_NEAR(ab.y, 5.0, kTol);
  EXPECT_NEAR(ab.yaw, 3.0 * M_PI / 4.0, kTol);
}

TEST(Pose2, ComposeApplyRoundTrip) {
  const Pose2 a{0.7, -1.3, 2.1};
  const Pose2 b{-0.4, 2.5, -0.8};
  const Vec2 q(1.7, -0.6);
  const Vec2 lhs = a.compose(b).apply(q);
  const Vec2 rhs = a.apply(b.apply(q));
  EXPECT_NEAR(lhs.x(), rhs.x(), kTol);
  EXPECT_NEAR(lhs.y(), rhs.y(), kTol);
  // The inverse of a, built by hand: (−Rᵀt, −yaw). a ∘ a⁻¹ is the identity.
  const double c = std::cos(a.yaw);
  const double s = std::sin(a.yaw);
  const Pose2 inv{-(c * a.x + s * a.y), -(-s * a.x + c * a.y), -a.yaw};
  const Pose2 id = a.compose(inv);
  EXPECT_NEAR(id.x, 0.0, kTol);
  EXPECT_NEAR(id.y, 0.0, kTol);
  EXPECT_NEAR(id.yaw, 0.0, kTol);
  const Vec2 back = inv.apply(a.apply(q));
  EXPECT_NEAR(back.x(), q.x(), kTol);
  EXPECT_NEAR(back.y(), q.y(), kTol);
}

TEST(Shape, BoxTransformedAndBoundingCircle) {
  const Shape b = Shape::box({5.0, 1.0}, 2.0, 4.0, M_PI / 2.0);
  ASSERT_EQ(b.kind, Shape::Kind::kPolygon);
  ASSERT_EQ(b.points.size(), 4u);
  // Rotated by 90°, the 2 × 4 box spans x ∈ [3, 7], y ∈ [0, 2].
  for (const Vec2& p : b.points) {
    EXPECT_NEAR(std::abs(p.x() - 5.0), 2.0, kTol);
    EXPECT_NEAR(std::abs(p.y() - 1.0), 1.0, kTol);
  }
  Vec2 c;
  double r;
  b.boundingCircle(c, r);
  EXPECT_NEAR(c.x(), 5.0, kTol);
  EXPECT_NEAR(c.y(), 1.0, kTol);
  EXPECT_NEAR(r, std::sqrt(5.0), kTol);

  // A box built in a local frame and moved by a pose equals the box built at the pose.
  const Pose2 pose{1.0, -2.0, 0.6};
  const Shape moved = Shape::box({0.0, 0.0}, 1.0, 3.0).transformed(pose);
  const Shape direct = Shape::box({1.0, -2.0}, 1.0, 3.0, 0.6);
  ASSERT_EQ(moved.points.size(), direct.points.size());
  for (size_t i = 0; i < moved.points.size(); ++i) {
    EXPECT_NEAR((moved.points[i] - direct.points[i]).norm(), 0.0, kTol);
  }

  const Shape s = Shape::segment({1.0, 1.0}, {4.0, 5.0});
  s.boundingCircle(c, r);
  EXPECT_NEAR(c.x(), 2.5, kTol);
  EXPECT_NEAR(c.y(), 3.0, kTol);
  EXPECT_NEAR(r, 2.5, kTol);

  const Shape ci = Shape::circle({-1.0, 2.0}, 0.5).transformed(Pose2{1.0, 0.0, M_PI});
  EXPECT_NEAR(ci.center.x(), 2.0, kTol);
  EXPECT_NEAR(ci.center.y(), -2.0, kTol);
  EXPECT_EQ(ci.radius, 0.5);
}

TEST(Shape, DegenerateShapesDoNotCrash) {
  const Shape empty = Shape::polygon({});
  EXPECT_EQ(rayCast(kO, kX, empty), kInf);
  EXPECT_EQ(distanceToPoint(empty, kO), kInf);
  EXPECT_FALSE(overlaps(empty, Shape::circle(kO, 1.0)));
  // Two points: the segment between them.
  const Shape two = Shape::polygon({{2.0, -1.0}, {2.0, 1.0}});
  EXPECT_NEAR(rayCast(kO, kX, two), 2.0, kTol);
  // A circle of radius 0 is its centre point.
  const Shape dot = Shape::circle({3.0, 0.0}, 0.0);
  EXPECT_NEAR(rayCast(kO, kX, dot), 3.0, kTol);
  EXPECT_EQ(rayCast(kO, unit(0.1), dot), kInf);
}

TEST(RayCast, SegmentHit) {
  EXPECT_NEAR(rayCast(kO, kX, Shape::segment({3.0, -1.0}, {3.0, 2.0})), 3.0, kTol);
  // 45° onto the wall x = 2: 2 / cos 45°.
  EXPECT_NEAR(rayCast(kO, unit(M_PI / 4.0), Shape::segment({2.0, -5.0}, {2.0, 5.0})), 2.0 * kSqrt2,
              kTol);
  // A slanted segment: y = x − 4 crosses the x axis at 4.
  EXPECT_NEAR(rayCast(kO, kX, Shape::segment({2.0, -2.0}, {6.0, 2.0})), 4.0, kTol);
}

TEST(RayCast, SegmentMiss) {
  EXPECT_EQ(rayCast(kO, kX, Shape::segment({3.0, 1.0}, {3.0, 2.0})), kInf);
  EXPECT_EQ(rayCast(kO, kX, Shape::segment({3.0, 1e-9}, {3.0, 2.0})), kInf);
  EXPECT_EQ(rayCast(kO, unit(M_PI / 2.0), Shape::segment({3.0, -1.0}, {3.0, 2.0})), kInf);
}

TEST(RayCast, SegmentParallelAndCollinear) {
  // Parallel, off the ray's line.
  EXPECT_EQ(rayCast(kO, kX, Shape::segment({1.0, 1.0}, {4.0, 1.0})), kInf);
  // Collinear ahead: the nearest end point, whichever order the end points are given in.
  EXPECT_NEAR(rayCast(kO, kX, Shape::segment({2.0, 0.0}, {5.0, 0.0})), 2.0, kTol);
  EXPECT_NEAR(rayCast(kO, kX, Shape::segment({5.0, 0.0}, {2.0, 0.0})), 2.0, kTol);
  // Collinear, the origin on the segment: 0.
  EXPECT_EQ(rayCast(kO, kX, Shape::segment({-1.0, 0.0}, {1.0, 0.0})), 0.0);
  // Collinear behind.
  EXPECT_EQ(rayCast(kO, kX, Shape::segment({-5.0, 0.0}, {-2.0, 0.0})), kInf);
  // Collinear along a diagonal ray.
  EXPECT_NEAR(rayCast(kO, unit(M_PI / 4.0), Shape::segment({3.0, 3.0}, {1.0, 1.0})), kSqrt2, kTol);
}

TEST(RayCast, SegmentFromBehind) {
  // The segment lies behind the origin: miss.
  EXPECT_EQ(rayCast(kO, kX, Shape::segment({-3.0, -1.0}, {-3.0, 1.0})), kInf);
  // Segments are two-sided: hit from the other side.
  EXPECT_NEAR(rayCast({5.0, 0.0}, {-1.0, 0.0}, Shape::segment({3.0, -1.0}, {3.0, 1.0})), 2.0, kTol);
}

TEST(RayCast, SegmentEndPointHit) {
  EXPECT_NEAR(rayCast(kO, kX, Shape::segment({3.0, 0.0}, {3.0, 2.0})), 3.0, kTol);
  EXPECT_NEAR(rayCast(kO, kX, Shape::segment({3.0, -2.0}, {3.0, 0.0})), 3.0, kTol);
  EXPECT_NEAR(rayCast(kO, unit(M_PI / 4.0), Shape::segment({2.0, 2.0}, {2.0, 7.0})), 2.0 * kSqrt2,
              kTol);
}

TEST(RayCast, CircleTangent) {
  // The ray along x grazes the circle of radius 1 centred at (5, 1) at (5, 0).
  EXPECT_NEAR(rayCast(kO, kX, Shape::circle({5.0, 1.0}, 1.0)), 5.0, 1e-9);
  EXPECT_NEAR(rayCast(kO, kX, Shape::circle({5.0, -1.0}, 1.0)), 5.0, 1e-9);
  EXPECT_EQ(rayCast(kO, kX, Shape::circle({5.0, 1.0 + 1e-9}, 1.0)), kInf);
}

TEST(RayCast, CircleThroughCentre) {
  EXPECT_NEAR(rayCast(kO, kX, Shape::circle({5.0, 0.0}, 1.0)), 4.0, kTol);
  // Centre at distance 5 along (0.6, 0.8): 5 − r.
  EXPECT_NEAR(rayCast(kO, {0.6, 0.8}, Shape::circle({3.0, 4.0}, 1.5)), 3.5, kTol);
  // Off-centre chord: 5 − √(r² − 0.5²).
  EXPECT_NEAR(rayCast(kO, kX, Shape::circle({5.0, 0.5}, 1.0)), 5.0 - std::sqrt(0.75), kTol);
}

TEST(RayCast, CircleMiss) {
  EXPECT_EQ(rayCast(kO, kX, Shape::circle({5.0, 3.0}, 1.0)), kInf);
  EXPECT_EQ(rayCast(kO, kX, Shape::circle({-5.0, 0.0}, 1.0)), kInf);
}

TEST(RayCast, CircleOriginInside) {
  EXPECT_EQ(rayCast(kO, kX, Shape::circle({0.2, 0.0}, 1.0)), 0.0);
  EXPECT_EQ(rayCast(kO, {-1.0, 0.0}, Shape::circle({0.2, 0.0}, 1.0)), 0.0);
  // On the boundary counts as inside.
  EXPECT_EQ(rayCast({1.0, 0.0}, kX, Shape::circle(kO, 1.0)), 0.0);
}

TEST(RayCast, AxisAlignedBox) {
  // x ∈ [4, 6], y ∈ [−2, 2].
  const Shape b = Shape::box({5.0, 0.0}, 2.0, 4.0);
  EXPECT_NEAR(rayCast(kO, kX, b), 4.0, kTol);
  EXPECT_NEAR(rayCast({0.0, 1.5}, kX, b), 4.0, kTol);
  EXPECT_NEAR(rayCast({5.0, -10.0}, {0.0, 1.0}, b), 8.0, kTol);
  EXPECT_NEAR(rayCast({10.0, 0.0}, {-1.0, 0.0}, b), 4.0, kTol);
  EXPECT_NEAR(rayCast({0.0, 2.0}, kX, b), 4.0, kTol);  // along the top face: its corner
  EXPECT_EQ(rayCast({0.0, 2.5}, kX, b), kInf);
  EXPECT_EQ(rayCast(kO, {-1.0, 0.0}, b), kInf);
  // 45° from (0, −4): the line y = x − 4 meets the face x = 4 at y = 0.
  EXPECT_NEAR(rayCast({0.0, -4.0}, unit(M_PI / 4.0), b), 4.0 * kSqrt2, kTol);
}

TEST(RayCast, RotatedBoxAndPolygon) {
  // Square of side 2 rotated by 45° about (5, 0): its left vertex is at (5 − √2, 0).
  const Shape b = Shape::box({5.0, 0.0}, 2.0, 2.0, M_PI / 4.0);
  EXPECT_NEAR(rayCast(kO, kX, b), 5.0 - kSqrt2, kTol);
  // At height 0.5 the upper-left edge x − y = 5 − √2 is met at x = 5 − √2 + 0.5.
  EXPECT_NEAR(rayCast({0.0, 0.5}, kX, b), 5.0 - kSqrt2 + 0.5, kTol);
  EXPECT_EQ(rayCast({0.0, kSqrt2 + 1e-9}, kX, b), kInf);
  // A triangle with its hypotenuse y = x − 4 across the ray, in both windings.
  const std::vector<Vec2> tri = {{2.0, -2.0}, {6.0, -2.0}, {6.0, 2.0}};
  EXPECT_NEAR(rayCast(kO, kX, Shape::polygon(tri)), 4.0, kTol);
  EXPECT_NEAR(rayCast(kO, kX, Shape::polygon({tri[2], tri[1], tri[0]})), 4.0, kTol);
}

TEST(RayCast, PolygonOriginInside) {
  const Shape b = Shape::box({5.0, 0.0}, 2.0, 2.0, 0.3);
  EXPECT_EQ(rayCast({5.0, 0.0}, kX, b), 0.0);
  EXPECT_EQ(rayCast({5.2, -0.3}, unit(2.0), b), 0.0);
  // A non-convex polygon (an L): inside the notch is outside.
  const Shape l =
      Shape::polygon({{0.0, 0.0}, {4.0, 0.0}, {4.0, 1.0}, {1.0, 1.0}, {1.0, 4.0}, {0.0, 4.0}});
  EXPECT_EQ(rayCast({0.5, 3.0}, kX, l), 0.0);
  EXPECT_NEAR(rayCast({3.0, 3.0}, {-1.0, 0.0}, l), 2.0, kTol);
}

// The caller moves the shape between two instants; the range follows the analytic distance.
TEST(RayCast, MovingCircleAtTwoTimes) {
  const Shape local = Shape::circle(kO, 0.5);
  auto poseAt = [](double t) { return Pose2{3.0 + 0.4 * t, 0.1 * t, 0.3 * t}; };
  // Ray along x from the origin, centre (cx, cy): cx − √(r² − cy²).
  const double r0 = rayCast(kO, kX, local.transformed(poseAt(0.0)));
  EXPECT_NEAR(r0, 2.5, kTol);
  const double r2 = rayCast(kO, kX, local.transformed(poseAt(2.0)));
  EXPECT_NEAR(r2, 3.8 - std::sqrt(0.25 - 0.04), kTol);
  EXPECT_NEAR(r2 - r0, (3.8 - std::sqrt(0.21)) - 2.5, kTol);
  // Gone out of the ray's line at t = 6 (cy = 0.6 > r).
  EXPECT_EQ(rayCast(kO, kX, local.transformed(poseAt(6.0))), kInf);
}

TEST(Overlaps, CircleCircle) {
  const Shape a = Shape::circle(kO, 1.0);
  EXPECT_TRUE(overlaps(a, Shape::circle({3.0, 0.0}, 2.0)));     // touching
  EXPECT_TRUE(overlaps(a, Shape::circle({1.8, 2.4}, 2.0)));     // touching on a diagonal
  EXPECT_FALSE(overlaps(a, Shape::circle({3.001, 0.0}, 2.0)));  // separate
  EXPECT_TRUE(overlaps(a, Shape::circle({0.1, 0.0}, 0.2)));     // inside
  EXPECT_TRUE(overlaps(a, Shape::circle({1.5, 0.0}, 1.0)));     // crossing
}

TEST(Overlaps, CirclePolygon) {
  const Shape b = Shape::box(kO, 2.0, 2.0);
  EXPECT_TRUE(overlaps(Shape::circle({2.0, 0.0}, 1.0), b));     // touching a face
  EXPECT_TRUE(overlaps(b, Shape::circle({1.6, 1.8}, 1.0)));     // grazing the corner
  EXPECT_FALSE(overlaps(Shape::circle({1.6, 1.8}, 0.999), b));  // separate
  EXPECT_FALSE(overlaps(b, Shape::circle({2.1, 0.0}, 1.0)));    // separate
  EXPECT_TRUE(overlaps(Shape::circle({0.1, 0.0}, 0.5), b));     // circle inside
  EXPECT_TRUE(overlaps(b, Shape::circle(kO, 10.0)));            // polygon inside
}

TEST(Overlaps, CircleSegment) {
  const Shape s = Shape::segment(kO, {4.0, 0.0});
  EXPECT_TRUE(overlaps(Shape::circle({2.0, 1.0}, 1.0), s));   // touching
  EXPECT_TRUE(overlaps(s, Shape::circle({5.0, 0.0}, 1.0)));   // grazing the end point
  EXPECT_FALSE(overlaps(Shape::circle({2.0, 1.5}, 1.0), s));  // separate
  EXPECT_FALSE(overlaps(s, Shape::circle({5.0, 0.5}, 1.0)));  // separate, past the end
  EXPECT_TRUE(overlaps(Shape::circle({2.0, 0.5}, 1.0), s));   // crossing
  EXPECT_TRUE(overlaps(s, Shape::circle({2.0, 0.0}, 5.0)));   // segment inside
}

TEST(Overlaps, PolygonPolygon) {
  const Shape a = Shape::box(kO, 2.0, 2.0);
  EXPECT_TRUE(overlaps(a, Shape::box({2.0, 0.0}, 2.0, 2.0)));  // sharing a face
  EXPECT_TRUE(overlaps(a, Shape::box({2.0, 2.0}, 2.0, 2.0)));  // sharing a corner only
  // A 45° square whose left vertex touches the face x = 1 at a single point.
  EXPECT_TRUE(overlaps(Shape::box({1.0 + kSqrt2, 0.0}, 2.0, 2.0, M_PI / 4.0), a));
  EXPECT_FALSE(overlaps(Shape::box({1.0 + kSqrt2 + 1e-6, 0.0}, 2.0, 2.0, M_PI / 4.0), a));
  EXPECT_FALSE(overlaps(a, Shape::box({2.01, 0.0}, 2.0, 2.0)));     // separate
  EXPECT_TRUE(overlaps(a, Shape::box({0.1, 0.0}, 0.5, 0.5, 0.7)));  // inside
  EXPECT_TRUE(overlaps(Shape::box({0.1, 0.0}, 0.5, 0.5, 0.7), a));  // containing
  EXPECT_TRUE(overlaps(a, Shape::box({1.5, 0.5}, 2.0, 2.0, 0.2)));  // crossing
}

TEST(Overlaps, PolygonSegment) {
  const Shape b = Shape::box(kO, 2.0, 2.0);
  EXPECT_TRUE(overlaps(b, Shape::segment({-3.0, 0.0}, {3.0, 0.0})));   // crossing
  EXPECT_TRUE(overlaps(Shape::segment({1.0, -3.0}, {1.0, 3.0}), b));   // along a face
  EXPECT_TRUE(overlaps(b, Shape::segment({1.0, 1.0}, {3.0, 3.0})));    // end point on a corner
  EXPECT_TRUE(overlaps(Shape::segment({0.0, 2.0}, {2.0, 0.0}), b));    // grazing the corner
  EXPECT_FALSE(overlaps(b, Shape::segment({1.1, -3.0}, {1.1, 3.0})));  // separate
  EXPECT_FALSE(overlaps(Shape::segment({0.0, 2.1}, {2.1, 0.0}), b));   // separate, diagonal
  EXPECT_TRUE(overlaps(b, Shape::segment({-0.5, 0.0}, {0.5, 0.2})));   // inside
}

TEST(Overlaps, SegmentSegment) {
  const Shape s = Shape::segment(kO, {2.0, 0.0});
  EXPECT_TRUE(overlaps(Shape::segment(kO, {2.0, 2.0}), Shape::segment({0.0, 2.0}, {2.0, 0.0})));
  EXPECT_TRUE(overlaps(s, Shape::segment({1.0, 0.0}, {1.0, 1.0})));    // T: touching
  EXPECT_TRUE(overlaps(s, Shape::segment({2.0, 0.0}, {2.0, 1.0})));    // end to end
  EXPECT_TRUE(overlaps(s, Shape::segment({1.0, 0.0}, {3.0, 0.0})));    // collinear overlap
  EXPECT_TRUE(overlaps(s, Shape::segment({0.5, 0.0}, {1.5, 0.0})));    // one inside the other
  EXPECT_FALSE(overlaps(s, Shape::segment({2.5, 0.0}, {3.0, 0.0})));   // collinear, apart
  EXPECT_FALSE(overlaps(s, Shape::segment({0.0, 1.0}, {2.0, 1.0})));   // parallel
  EXPECT_FALSE(overlaps(s, Shape::segment({1.0, 1e-6}, {1.0, 1.0})));  // almost a T
}

TEST(Clearance, CircleCircle) {
  EXPECT_NEAR(clearance(Shape::circle(kO, 1.0), Shape::circle({3.0, 4.0}, 1.5)), 2.5, kTol);
  EXPECT_EQ(clearance(Shape::circle(kO, 1.0), Shape::circle({1.0, 1.0}, 1.0)), 0.0);
  EXPECT_EQ(clearance(Shape::circle(kO, 1.0), Shape::circle({3.0, 0.0}, 2.0)), 0.0);
}

TEST(Clearance, BoxBox) {
  const Shape a = Shape::box(kO, 2.0, 2.0);
  // Separated along x: 5 − 1 − 1.
  EXPECT_NEAR(clearance(a, Shape::box({5.0, 0.5}, 2.0, 4.0)), 3.0, kTol);
  // Diagonally: corner (1, 1) to corner (3, 4).
  EXPECT_NEAR(clearance(a, Shape::box({4.0, 5.0}, 2.0, 2.0)), std::sqrt(13.0), kTol);
  EXPECT_NEAR(clearance(Shape::box({4.0, 5.0}, 2.0, 2.0), a), std::sqrt(13.0), kTol);
  // A 45° square: its vertex (5 − √2, 0) to the face x = 1.
  EXPECT_NEAR(clearance(a, Shape::box({5.0, 0.0}, 2.0, 2.0, M_PI / 4.0)), 4.0 - kSqrt2, kTol);
  EXPECT_EQ(clearance(a, Shape::box({1.5, 0.0}, 2.0, 2.0)), 0.0);
  EXPECT_EQ(clearance(a, Shape::box(kO, 0.5, 0.5)), 0.0);
}

TEST(Clearance, SegmentCircleAndMixed) {
  const Shape s = Shape::segment(kO, {4.0, 0.0});
  EXPECT_NEAR(clearance(s, Shape::circle({2.0, 3.0}, 1.0)), 2.0, kTol);
  EXPECT_NEAR(clearance(Shape::circle({7.0, 4.0}, 1.0), s), 4.0, kTol);  // past the end: 5 − 1
  EXPECT_EQ(clearance(s, Shape::circle({2.0, 0.5}, 1.0)), 0.0);
  // Segment to segment.
  EXPECT_NEAR(clearance(Shape::segment(kO, {1.0, 0.0}), Shape::segment({2.0, 1.0}, {2.0, 5.0})),
              kSqrt2, kTol);
  EXPECT_NEAR(clearance(s, Shape::segment({1.0, 1.0}, {3.0, 2.0})), 1.0, kTol);
  // Box to segment and box to circle.
  const Shape b = Shape::box(kO, 2.0, 2.0);
  EXPECT_NEAR(clearance(b, Shape::segment({3.0, -1.0}, {3.0, 1.0})), 2.0, kTol);
  EXPECT_NEAR(clearance(Shape::circle({4.0, 5.0}, 1.0), b), 4.0, kTol);  // √(3² + 4²) − 1
}

TEST(DistanceToPoint, AllKinds) {
  const Shape c = Shape::circle({1.0, 1.0}, 1.0);
  EXPECT_NEAR(distanceToPoint(c, {4.0, 5.0}), 4.0, kTol);
  EXPECT_EQ(distanceToPoint(c, {1.2, 1.0}), 0.0);
  const Shape b = Shape::box(kO, 2.0, 2.0);
  EXPECT_NEAR(distanceToPoint(b, {3.0, 0.0}), 2.0, kTol);
  EXPECT_NEAR(distanceToPoint(b, {3.0, 4.0}), std::sqrt(13.0), kTol);
  EXPECT_EQ(distanceToPoint(b, {0.5, 0.2}), 0.0);
  const Shape s = Shape::segment(kO, {4.0, 0.0});
  EXPECT_NEAR(distanceToPoint(s, {2.0, 3.0}), 3.0, kTol);
  EXPECT_NEAR(distanceToPoint(s, {-3.0, 4.0}), 5.0, kTol);
}

TEST(ClosestPoint, AllKinds) {
  auto expectPoint = [](const Vec2& got, double x, double y) {
    EXPECT_NEAR(got.x(), x, kTol);
    EXPECT_NEAR(got.y(), y, kTol);
  };
  const Shape c = Shape::circle({1.0, 1.0}, 1.0);
  expectPoint(closestPoint(c, {4.0, 5.0}), 1.6, 1.8);
  expectPoint(closestPoint(c, {1.2, 1.0}), 1.2, 1.0);
  const Shape b = Shape::box(kO, 2.0, 2.0);
  expectPoint(closestPoint(b, {3.0, 0.0}), 1.0, 0.0);
  expectPoint(closestPoint(b, {3.0, 4.0}), 1.0, 1.0);
  expectPoint(closestPoint(b, {0.5, 0.2}), 0.5, 0.2);
  const Shape s = Shape::segment(kO, {4.0, 0.0});
  expectPoint(closestPoint(s, {2.0, 3.0}), 2.0, 0.0);
  expectPoint(closestPoint(s, {-3.0, 4.0}), 0.0, 0.0);
  // The closest point is at distanceToPoint from p.
  const Vec2 p(-2.0, 3.5);
  for (const Shape& sh : {c, b, s}) {
    EXPECT_NEAR((closestPoint(sh, p) - p).norm(), distanceToPoint(sh, p), kTol);
  }
}
