// Scans to obstacles (clusters, segments, walls), the pose history, and the modified force field
// (eqs. 16–19, the end-of-avoidance test, the distn escape) on synthetic input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "pioneer_tracking/core/force_field.hpp"
#include "pioneer_tracking/core/scan_obstacles.hpp"
#include "pioneer_tracking/core/validators.hpp"
#include "pioneer_tracking/sim/closed_loop.hpp"
#include "pioneer_tracking/sim/laser.hpp"
#include "scan_fixtures.hpp"

using namespace pioneer_tracking;

namespace {

using test::lms200Scan;
using test::obstaclesOf;
ScanInput scanOf(const std::vector<Shape>& shapes, const Pose2& pose = {}) {
  return lms200Scan(shapes, pose);
}

// Obstacle points given directly (odom frame), one cluster and one segment per call of add().
struct Points {
  ObstacleSet set;
  void add(const std::vector<Vec2>& pts) {
    ObstacleCluster c;
    c.begin = set.points.size();
    c.seg_begin = set.segments.size();
    for (const auto& p : pts) {
      set.points.push_back(p);
      set.segment.push_back(set.segments.size());
      set.cluster.push_back(set.clusters.size());
    }
    c.end = set.points.size();
    ObstacleSegment sg;
    sg.first = c.begin;
    sg.last = c.end - 1;
    sg.a = pts.front();
    sg.b = pts.back();
    set.segments.push_back(sg);
    c.seg_end = set.segments.size();
    set.clusters.push_back(c);
  }
};

// Points every 2 cm along a segment.
std::vector<Vec2> along(const Vec2& a, const Vec2& b) {
  std::vector<Vec2> v;
  const int n = std::max(1, static_cast<int>((b - a).norm() / 0.02));
  for (int i = 0; i <= n; ++i) v.push_back(a + (b - a) * (static_cast<double>(i) / n));
  return v;
}

// A robot at the origin heading +x on a line along +x at 0.4 m/s.
struct Drive {
  explicit Drive(FieldVariant v = FieldVariant::kPaced) : ff(withVariant(v)) {}
  static ForceFieldParams withVariant(FieldVariant v) {
    ForceFieldParams p;
    p.variant = v;
    return p;
  }
  ForceField ff;
  double u = 0.4;
  ForceFieldOutput step(double t, const ObstacleSet& obs, const Vec2& at = Vec2::Zero(),
                        double psi = 0.0) {
    const State x{at.x(), at.y(), psi, u, 0.0};
    const ReferencePair ref{Vec2(0.4 * t, 0.0), Vec2(0.4 * (t + 0.1), 0.0)};
    const Vec2 look(0.4 * (t + 2.0), 0.0);
    return ff.step(t, x, ref, look, obs, 0.6, 0.1);
  }
};

}  // namespace

TEST(Obstacles, AWallIsOneStraightWallCluster) {
  const ObstacleSet o = obstaclesOf(scanOf({Shape::segment(Vec2(1.5, -2.0), Vec2(1.5, 2.0))}));
  ASSERT_EQ(o.clusters.size(), 1u);
  EXPECT_TRUE(o.clusters[0].wall);
  ASSERT_EQ(o.segments.size(), 1u);
  // (ranges travel as float32, as in sensor_msgs/LaserScan: ~1e-7 m)
  EXPECT_NEAR(o.segments[0].a.x(), 1.5, 1e-6);
  EXPECT_NEAR(o.segments[0].b.x(), 1.5, 1e-6);
  EXPECT_GT(o.segments[0].length(), 2.5);
}

TEST(Obstacles, TwoBoxesAreTwoCompactClusters) {
  const ObstacleSet o = obstaclesOf(
      scanOf({Shape::box(Vec2(1.5, 0.6), 0.3, 0.3), Shape::box(Vec2(1.5, -0.6), 0.3, 0.3)}));
  ASSERT_EQ(o.clusters.size(), 2u);
  for (const auto& c : o.clusters) {
    EXPECT_FALSE(c.wall);
    EXPECT_LT(c.radius, 0.3);
    EXPECT_NEAR(std::abs(c.centre.y()), 0.6, 0.1);
  }
}

TEST(Obstacles, AVIsOneClusterWithTwoSegments) {
  // Vertex at (2, 0), arms back toward the laser at ±40°.
  const Vec2 v(2.0, 0.0);
  const Vec2 l = v + 1.2 * Vec2(std::cos(M_PI - 0.7), std::sin(M_PI - 0.7));
  const Vec2 r = v + 1.2 * Vec2(std::cos(M_PI + 0.7), std::sin(M_PI + 0.7));
  const ObstacleSet o = obstaclesOf(scanOf({Shape::segment(v, l), Shape::segment(v, r)}));
  ASSERT_EQ(o.clusters.size(), 1u);
  EXPECT_TRUE(o.clusters[0].wall);
  ASSERT_EQ(o.segments.size(), 2u);
  // The split is at the vertex.
  EXPECT_LT((o.segments[0].b - v).norm(), 0.05);
  EXPECT_LT((o.segments[1].a - v).norm(), 0.05);
}

TEST(Obstacles, AGapSplitsAWall) {
  const ObstacleSet o = obstaclesOf(scanOf({Shape::segment(Vec2(1.5, -2.0), Vec2(1.5, -0.3)),
                                            Shape::segment(Vec2(1.5, 0.3), Vec2(1.5, 2.0))}));
  EXPECT_EQ(o.clusters.size(), 2u);
}

TEST(Obstacles, InvalidBeamsFollowRep117) {
  ScanInput s = scanOf({Shape::segment(Vec2(1.5, -2.0), Vec2(1.5, 2.0))});
  const std::size_t all = obstaclesOf(s).points.size();
  s.ranges[80] = std::numeric_limits<float>::quiet_NaN();  // erroneous: dropped
  s.ranges[90] = INFINITY;                                 // nothing there: dropped
  s.ranges[100] = -INFINITY;                               // too close: a return at range_min
  const ObstacleSet o = obstaclesOf(s);
  // The wall is still one cluster on both sides of the too-close return, which is its own.
  ASSERT_EQ(o.clusters.size(), 3u);
  EXPECT_EQ(o.points.size(), all - 2);
  int near = 0;
  for (const auto& p : o.points) near += p.norm() < 1e-9;
  EXPECT_EQ(near, 1);
}

TEST(Obstacles, ScansArePlacedWithTheLaserPose) {
  const Pose2 pose{1.0, 2.0, M_PI / 2};
  // The same wall seen from a laser at (1, 2) facing +y, 1.5 m ahead of it.
  const ScanInput s = scanOf({Shape::segment(Vec2(-1.0, 3.5), Vec2(3.0, 3.5))}, pose);
  const ObstacleSet o = obstaclesOf(s, pose);
  ASSERT_FALSE(o.points.empty());
  for (const auto& p : o.points) EXPECT_NEAR(p.y(), 3.5, 1e-6);
}

TEST(PoseHistory, InterpolatesAndBoundsExtrapolation) {
  PoseHistory h(2.0, 0.15);
  h.add(1.0, Pose2{0.0, 0.0, 3.0}, 0.5, 0.0);
  h.add(1.1, Pose2{0.05, 0.0, -3.0}, 0.5, 0.0);
  Pose2 p;
  ASSERT_TRUE(h.at(1.05, p));
  EXPECT_NEAR(p.x, 0.025, 1e-12);
  // The yaw goes the short way across ±π.
  EXPECT_NEAR(std::abs(std::remainder(p.yaw, 2 * M_PI)), M_PI, 1e-9);
  ASSERT_TRUE(h.at(1.2, p));  // 0.1 s ahead: constant twist
  EXPECT_NEAR(p.x, 0.05 + 0.05 * std::cos(-3.0), 1e-9);
  EXPECT_FALSE(h.at(1.3, p));  // beyond max_extrapolation
  EXPECT_FALSE(h.at(0.9, p));  // older than the history
}

TEST(ScanObstacles, ScanWaitsForThePoseAtItsStamp) {
  ScanObstacles so;
  so.addPose(0.0, Pose2{0.0, 0.0, 0.0}, 1.0, 0.0);
  // A scan stamped 0.3 s later (no pose yet): not placed by a long extrapolation.
  so.addScan(0.3, {Vec2(1.0, 0.0)}, -M_PI / 2, M_PI / 2, 0.01, Pose2{});
  EXPECT_FALSE(so.update());
  so.addPose(0.2, Pose2{0.2, 0.0, 0.0}, 1.0, 0.0);
  so.addPose(0.4, Pose2{0.4, 0.0, 0.0}, 1.0, 0.0);
  ASSERT_TRUE(so.update());
  ASSERT_EQ(so.current().points.size(), 1u);
  EXPECT_NEAR(so.current().points[0].x(), 1.3, 1e-12);  // the pose at 0.3 s, interpolated
}

TEST(ForceField, NoForceOutsideD) {
  Points p;
  p.add({Vec2(0.75, 0.0)});  // dead ahead, beyond D = 0.7
  Drive d;
  const ForceFieldOutput o = d.step(0.0, p.set);
  EXPECT_EQ(o.mode, AvoidanceMode::kFree);
  EXPECT_EQ(o.force, 0.0);
  EXPECT_EQ(o.alpha, 0.0);
  EXPECT_FALSE(o.excluded);
  EXPECT_NEAR(o.dist, 0.75, 1e-12);
  // The reference passes through unchanged.
  EXPECT_NEAR((o.reference.next - Vec2(0.04, 0.0)).norm(), 0.0, 1e-15);
}

TEST(ForceField, MagnitudeIsEq16WithEq17) {
  // The held variant: σ for the whole avoidance, on the reference's own step (Table I as printed).
  Points p;
  p.add({Vec2(0.6, 0.1)});
  Drive d(FieldVariant::kHeld);
  const ForceFieldOutput o = d.step(0.0, p.set);
  ASSERT_EQ(o.mode, AvoidanceMode::kAvoiding);
  const ForceFieldParams fp;
  const double dist = Vec2(0.6, 0.1).norm();
  EXPECT_NEAR(o.force, fp.c_f * fp.rho * (0.4 / 0.6) / (dist - fp.d), 1e-12);
  EXPECT_EQ(o.sigma, fp.sigma);
  // (18): the reference's displacement, rotated by α and scaled by σ, from the robot.
  const Vec2 step = o.reference.next - o.reference.now;
  EXPECT_NEAR(step.norm(), fp.sigma * 0.04, 1e-12);
  EXPECT_NEAR(std::atan2(step.y(), step.x()), o.alpha, 1e-12);
  EXPECT_EQ(o.reference.now, Vec2::Zero());
}

TEST(ForceField, TurnsAwayFromTheObstacle) {
  for (const double side : {+1.0, -1.0}) {
    Points p;
    p.add({Vec2(0.5, side * 0.2)});  // ahead, on the left (+) or the right (−)
    Drive d;
    const ForceFieldOutput o = d.step(0.0, p.set);
    ASSERT_EQ(o.mode, AvoidanceMode::kAvoiding);
    EXPECT_GT(o.force, 0.0);
    EXPECT_EQ(o.alpha > 0.0 ? +1.0 : -1.0, -side) << "obstacle on side " << side;
    EXPECT_EQ(o.beta > 0.0 ? +1.0 : -1.0, side);
  }
}

TEST(ForceField, DeadAheadTurnsLeftAndKeepsItsSide) {
  Points p;
  p.add({Vec2(0.5, 0.0)});
  Drive d;
  ForceFieldOutput o = d.step(0.0, p.set);
  ASSERT_EQ(o.mode, AvoidanceMode::kAvoiding);
  EXPECT_GT(o.alpha, 0.0);
  // Slightly to the left now, inside the dead-ahead band: still left (no flip-flop).
  Points q;
  q.add({Vec2(0.5, 0.02)});
  o = d.step(0.1, q.set);
  EXPECT_GT(o.alpha, 0.0);
}

// Eqs. (16)-(17) against values worked out by hand, and the bounds around them. Defaults: c_f
// 0.99, ρ 0.467, d 0.3 m, D 0.7 m, guard band 0.1 m, alpha_max π. A return straight ahead of the
// controlled point at dist; u = u_max = 0.6 m/s so η = ρ:
//   |F| = c_f ρ / (dist − d) = 0.46233 / (dist − 0.3): 2.311650 at 0.5 m, 1.320943 at 0.65 m;
//   at u = 0.3 m/s η halves: 1.155825 at 0.5 m. Inside d: alpha_max; beyond D: no field.
TEST(ForceField, ForceIsEq16ByHandAndBoundedInsideD) {
  const ForceFieldParams fp;
  ASSERT_DOUBLE_EQ(fp.c_f, 0.99);
  ASSERT_DOUBLE_EQ(fp.rho, 0.467);
  ASSERT_DOUBLE_EQ(fp.d, 0.3);
  ASSERT_DOUBLE_EQ(fp.D, 0.7);
  ASSERT_LE(fp.guard_band, 0.15);
  auto force = [&](double dist, double u) {
    Points p;
    p.add({Vec2(dist, 0.0)});
    ForceField ff(fp);
    const State x{0.0, 0.0, 0.0, u, 0.0};
    return ff.step(0.0, x, {Vec2::Zero(), Vec2(0.06, 0.0)}, Vec2(1.2, 0.0), p.set, 0.6, 0.1);
  };
  const ForceFieldOutput a = force(0.5, 0.6), b = force(0.65, 0.6), c = force(0.5, 0.3);
  ASSERT_EQ(a.mode, AvoidanceMode::kAvoiding);
  EXPECT_NEAR(a.dist, 0.5, 1e-12);
  EXPECT_NEAR(a.force, 2.311650, 1e-6);
  EXPECT_NEAR(b.force, 1.320943, 1e-6);
  EXPECT_NEAR(c.force, 1.155825, 1e-6);
  EXPECT_NEAR(std::abs(a.alpha), a.force, 1e-12);  // eq. (19): |α| = |F| (no escape here)
  // Inside d the deflection is the bound, whatever the speed (the printed formula shrinks there).
  for (double dist : {0.1, 0.2, 0.29}) {
    const ForceFieldOutput o = force(dist, 0.6);
    EXPECT_EQ(o.force, fp.alpha_max) << dist;
    EXPECT_LE(std::abs(o.alpha), fp.alpha_max + 1e-12) << dist;
  }
  // Beyond D the field does not act.
  EXPECT_NE(force(0.9, 0.6).mode, AvoidanceMode::kAvoiding);
}

TEST(ForceField, EndsWhenAvoidedThenReturns) {
  // The held variant: ends on the cosine test alone (the paced one also needs |F| = 0, below).
  Points p;
  p.add({Vec2(0.5, 0.05)});
  Drive d(FieldVariant::kHeld);
  EXPECT_EQ(d.step(0.0, p.set).mode, AvoidanceMode::kAvoiding);
  // Still in the way after a short while: kept.
  EXPECT_EQ(d.step(0.3, p.set, Vec2(0.1, 0.1)).mode, AvoidanceMode::kAvoiding);
  // Beside it (cos φ > 0) but before min_hold: kept (hysteresis in time).
  const Vec2 beside(0.65, 0.45);
  EXPECT_EQ(d.step(0.4, p.set, beside).mode, AvoidanceMode::kAvoiding);
  // After min_hold, beside it: avoided, returning to the reference (which is elsewhere).
  ForceFieldOutput o = d.step(0.6, p.set, beside);
  EXPECT_EQ(o.mode, AvoidanceMode::kReturning);
  EXPECT_TRUE(o.excluded);
  EXPECT_NEAR((o.reference.now - Vec2(0.4 * 0.6, 0.0)).norm(), 0.0, 1e-15);  // the original
  // Back on the reference: still closing in (the error just fell) — returning; on it and no
  // longer closing in — free, and counted again.
  o = d.step(5.0, p.set, Vec2(2.0, 0.0));
  EXPECT_EQ(o.mode, AvoidanceMode::kReturning);
  o = d.step(5.1, p.set, Vec2(2.04, 0.0));
  EXPECT_EQ(o.mode, AvoidanceMode::kFree);
  EXPECT_FALSE(o.excluded);
}

TEST(ForceField, PacedSigmaIsAFunctionOfTheForce) {
  // σ_k = 1 − (1 − σ) min(1, |F_k| / sigma_force): eq. (18)'s σ_k with σ_k = 1 at |F_k| = 0.
  const ForceFieldParams fp;
  ASSERT_EQ(fp.variant, FieldVariant::kPaced);  // the default
  Points p;
  p.add({Vec2(0.6, 0.1)});
  Drive d;
  ForceFieldOutput o = d.step(0.0, p.set);
  ASSERT_EQ(o.mode, AvoidanceMode::kAvoiding);
  const double dist = Vec2(0.6, 0.1).norm();
  EXPECT_NEAR(o.force, fp.c_f * fp.rho * (0.4 / 0.6) / (dist - fp.d), 1e-12);
  EXPECT_NEAR(o.sigma, 1.0 - (1.0 - fp.sigma) * std::min(1.0, o.force / fp.sigma_force), 1e-12);
  EXPECT_GT(o.sigma, fp.sigma);
  EXPECT_LT(o.sigma, 1.0);
  // Within d: the full deflection, and σ_k = σ.
  Points q;
  q.add({Vec2(0.25, 0.02)});
  Drive e;
  o = e.step(0.0, q.set);
  ASSERT_EQ(o.mode, AvoidanceMode::kAvoiding);
  EXPECT_EQ(o.force, fp.alpha_max);
  EXPECT_NEAR(o.sigma, fp.sigma, 1e-12);
  // Still avoiding (the return within D + hysteresis, in the way) but |F| = 0: σ_k = 1.
  Points far;
  far.add({Vec2(0.75, 0.0)});
  o = d.step(0.1, far.set);
  ASSERT_EQ(o.mode, AvoidanceMode::kAvoiding);
  EXPECT_EQ(o.force, 0.0);
  EXPECT_EQ(o.sigma, 1.0);
}

TEST(ForceField, PacedEndsOnlyOnceTheForceIsZero) {
  Points p;
  p.add({Vec2(0.5, 0.05)});
  Drive d;
  EXPECT_EQ(d.step(0.0, p.set).mode, AvoidanceMode::kAvoiding);
  // Beside it after min_hold: the cosine test passes, but it is within D (|F| > 0): kept.
  ForceFieldOutput o = d.step(0.6, p.set, Vec2(0.65, 0.45));
  EXPECT_EQ(o.mode, AvoidanceMode::kAvoiding);
  EXPECT_GT(o.force, 0.0);
  // Past it and beyond D: |F| = 0 and cos φ > 0 — avoided, returning to the original reference.
  o = d.step(0.7, p.set, Vec2(1.4, 0.5));
  EXPECT_EQ(o.mode, AvoidanceMode::kReturning);
  EXPECT_NEAR((o.reference.now - Vec2(0.4 * 0.7, 0.0)).norm(), 0.0, 1e-15);
}

TEST(ForceField, PacedCatchesUpAtUpToUmax) {
  // The modified point lags the reference (the avoidance began at the robot, which is behind):
  // with |F| = 0 it makes up the lag at catch_up·u_max·To per step (Remark 8); held moves at
  // σ times the reference's step.
  for (const FieldVariant v : {FieldVariant::kPaced, FieldVariant::kHeld}) {
    Points start, far;
    start.add({Vec2(0.5, 0.0)});
    far.add({Vec2(0.75, 0.0)});  // in the way within D + hysteresis, beyond D: |F| = 0
    Drive d(v);
    ASSERT_EQ(d.step(0.0, start.set).mode, AvoidanceMode::kAvoiding);
    const ForceFieldOutput o = d.step(2.0, far.set);  // x_ref(2 s) = 0.8 m: far ahead
    ASSERT_EQ(o.mode, AvoidanceMode::kAvoiding);
    const double step = (o.reference.next - o.reference.now).norm();
    if (v == FieldVariant::kPaced) {
      // catch_up · u_max · To, more than the reference's 0.04 m
      EXPECT_NEAR(step, ForceFieldParams{}.catch_up * 0.6 * 0.1, 1e-12);
      EXPECT_GT(step, 0.04);
    } else {
      const ForceFieldParams fp;
      EXPECT_NEAR(step, fp.sigma * 0.04, 1e-12);
    }
  }
}

TEST(ForceField, PacedForceComesFromTheCurrentScan) {
  // A return remembered from an earlier scan (out of view now) is nearer than the current one:
  // paced, |F| is the current scan's (as the paper's laser sees it); held, the nearest of all.
  Points p;
  p.add({Vec2(0.6, 0.1)});     // current
  p.add({Vec2(0.35, -0.45)});  // remembered
  p.set.stamp = 1.0;
  p.set.seen = {1.0, 0.5};
  Drive paced, held(FieldVariant::kHeld);
  const ForceFieldOutput a = paced.step(0.0, p.set), b = held.step(0.0, p.set);
  EXPECT_NEAR(a.dist, Vec2(0.6, 0.1).norm(), 1e-12);
  EXPECT_NEAR(b.dist, Vec2(0.35, -0.45).norm(), 1e-12);
  // With force_memory the remembered return counts again.
  ForceFieldParams fp;
  fp.force_memory = true;
  Drive m;
  m.ff = ForceField(fp);
  EXPECT_NEAR(m.step(0.0, p.set).dist, Vec2(0.35, -0.45).norm(), 1e-12);
}

TEST(ForceField, AWallAlongsideNeverStartsAvoidance) {
  // A wall parallel to the path, 0.5 m to the left, seen all along as the robot drives by.
  Points p;
  p.add(along(Vec2(-1.0, 0.5), Vec2(6.0, 0.5)));
  Drive d;
  for (int k = 0; k < 100; ++k) {
    const double t = 0.1 * k;
    const ForceFieldOutput o = d.step(t, p.set, Vec2(0.4 * t, 0.0));
    EXPECT_EQ(o.mode, AvoidanceMode::kFree) << t;
    EXPECT_TRUE(o.have_obstacle);
  }
}

TEST(ForceField, EscapeDeepensTheTurnInAPocket) {
  // The principal obstacle front-left (turn right, away); another on the right within D: the turn
  // away leads into it, so −π/2 is added (further right), not +π/2 (which would cancel it).
  Points p;
  p.add(along(Vec2(0.45, 0.15), Vec2(0.45, 0.5)));   // principal: nearest, front-left
  p.add(along(Vec2(0.0, -0.55), Vec2(0.3, -0.55)));  // the other: right
  Drive d;
  const ForceFieldOutput o = d.step(0.0, p.set);
  ASSERT_EQ(o.mode, AvoidanceMode::kAvoiding);
  EXPECT_GT(o.beta, 0.0);
  EXPECT_EQ(o.escape, -1);
  EXPECT_LE(o.alpha, -M_PI / 2);
  EXPECT_LT(o.distn, 0.7);
  // Without the other obstacle: no escape.
  Points q;
  q.add(along(Vec2(0.45, 0.15), Vec2(0.45, 0.5)));
  Drive e;
  const ForceFieldOutput o2 = e.step(0.0, q.set);
  EXPECT_EQ(o2.escape, 0);
  EXPECT_LT(o2.alpha, 0.0);
  EXPECT_EQ(o2.alpha, -o2.force);
}

TEST(ForceField, ParametersAreValidated) {
  ForceFieldParams fp;
  fp.d = 0.8;  // not below D
  EXPECT_FALSE(fp.validate().empty());
  EXPECT_THROW(ForceField{fp}, InvalidParameter);
  ForceField ff{ForceFieldParams{}};
  EXPECT_FALSE(ff.setParams(fp).empty());
  EXPECT_EQ(ff.params().d, 0.3);
  fp = ForceFieldParams{};
  fp.rho = 0.0;
  EXPECT_FALSE(fp.validate().empty());
}

TEST(ForceField, NonFiniteInputPassesTheReferenceThrough) {
  Points p;
  p.add({Vec2(0.5, 0.0)});
  ForceField ff{ForceFieldParams{}};
  const State x{std::nan(""), 0.0, 0.0, 0.4, 0.0};
  const ReferencePair ref{Vec2::Zero(), Vec2(0.04, 0.0)};
  const ForceFieldOutput o = ff.step(0.0, x, ref, Vec2(0.8, 0.0), p.set, 0.6, 0.1);
  EXPECT_EQ(o.reference.next, ref.next);
  EXPECT_EQ(o.mode, AvoidanceMode::kFree);
}

TEST(ForceFieldLoop, ADrivenWallAlongsideIsNeverAvoided) {
  // The closed loop with the laser: a line 0.6 m from a wall, 15 m long.
  LineSpec ls;
  ls.start = Vec2(0.0, 0.0);
  ls.end = Vec2(6.0, 0.0);
  ls.speed = 0.4;
  const TrajectoryPtr tr = makeLine(ls);
  ClosedLoopConfig c;
  c.laser = true;
  c.world.obstacles.push_back(
      {"wall", Shape::segment(Vec2(-2.0, 0.6), Vec2(10.0, 0.6)), false, {}});
  LinearAlgebraController ctl(ControllerParams::defaults());
  const ClosedLoopResult r = runClosedLoop(*tr, ctl, c);
  int near = 0;
  for (const auto& s : r.log) {
    EXPECT_NE(s.avoidance.mode, AvoidanceMode::kAvoiding) << s.t;
    near += s.avoidance.have_obstacle;
  }
  EXPECT_GT(near, 50);  // the wall was within the zone most of the time
  EXPECT_TRUE(r.collisions.empty());
  EXPECT_EQ(r.summary.excluded_time, 0.0);
}

namespace {
// A 20 m line at 0.4 m/s with a bin on it at 2.5 m, 60 s of the loop with the laser (50 s of
// trajectory: σ = 0.2 in the held reading left the robot ~5 m behind).
struct BinOnTheLine {
  LineSpec ls;
  TrajectoryPtr tr;
  ClosedLoopConfig c;
  BinOnTheLine() {
    ls.start = Vec2(0.0, 0.0);
    ls.end = Vec2(20.0, 0.0);
    ls.speed = 0.4;
    tr = makeLine(ls);
    c.laser = true;
    c.duration = 60.0;
    c.world.obstacles.push_back({"bin", Shape::circle(Vec2(2.5, 0.05), 0.15), false, {}});
  }
  /// The index of the last avoiding sample (0: none) and of the first "free" one after it
  /// (r.log.size(): never).
  static std::pair<std::size_t, std::size_t> lastAvoidingAndBack(const ClosedLoopResult& r) {
    std::size_t last = 0;
    for (std::size_t i = 0; i < r.log.size(); ++i)
      if (r.log[i].avoidance.mode == AvoidanceMode::kAvoiding) last = i;
    std::size_t back = last;
    while (back < r.log.size() && r.log[back].avoidance.mode != AvoidanceMode::kFree) ++back;
    return {last, back};
  }
};
}  // namespace

// Behind one sample of actuation latency, with the latency compensated (the law runs on the state
// one sample ahead): the field still sees the robot back on the trajectory after the avoidance.
// (It was handed the reference one latency ahead and compared the robot of now with it: 4 cm
// at 0.4 m/s, never below return_distance, "returning" until the end.)
TEST(ForceFieldLoop, BackOnTheLineWithLatencyCompensation) {
  BinOnTheLine b;
  b.c.profile.latency_samples = 1;
  ControllerParams cp = ControllerParams::defaults();
  cp.latency = 0.1;
  cp.estimate_latency = false;
  LinearAlgebraController ctl(cp);
  const ClosedLoopResult r = runClosedLoop(*b.tr, ctl, b.c);
  EXPECT_TRUE(r.collisions.empty());
  const auto [last_avoiding, back] = BinOnTheLine::lastAvoidingAndBack(r);
  ASSERT_GT(last_avoiding, 0u);
  ASSERT_LT(back, r.log.size()) << "never back on the line";
  EXPECT_LT(r.log[back].t, b.tr->duration() - 2.0);
}

TEST(ForceFieldLoop, AnObstacleOnTheLineIsAvoidedAndTheLineRegained) {
  BinOnTheLine b;
  const LineSpec& ls = b.ls;
  const TrajectoryPtr& tr = b.tr;
  LinearAlgebraController ctl(ControllerParams::defaults());
  const ClosedLoopResult r = runClosedLoop(*tr, ctl, b.c);
  EXPECT_TRUE(r.collisions.empty());
  EXPECT_GT(r.min_clearance, 0.05);
  double max_lateral = 0.0;
  for (const auto& smp : r.log) max_lateral = std::max(max_lateral, std::abs(smp.state.y));
  EXPECT_GT(max_lateral, 0.3);  // it left the line to pass the bin …
  const auto [last_avoiding, back] = BinOnTheLine::lastAvoidingAndBack(r);
  ASSERT_GT(last_avoiding, 0u);
  // … caught up with the reference (which never waited) before the line's end, and tracked it
  // from then on.
  ASSERT_LT(back, r.log.size());
  EXPECT_LT(r.log[back].t, tr->duration() - 2.0);
  for (std::size_t i = back; i < r.log.size() && r.log[i].t <= tr->duration(); ++i)
    EXPECT_LT(r.log[i].error, 0.06) << r.log[i].t;
  EXPECT_GT(r.summary.excluded_time, 1.0);
  EXPECT_LT((r.log.back().state.position() - ls.end).norm(), 0.1);
}

TEST(Obstacles, ReturnsLeavingTheFieldOfViewAreRemembered) {
  ObstacleParams p;
  // Before: a box 0.8 m ahead of a laser at the origin facing +x.
  ObstacleSet before = obstaclesOf(scanOf({Shape::box(Vec2(0.8, 0.0), 0.2, 0.2)}));
  ASSERT_EQ(before.clusters.size(), 1u);
  before.stamp = 0.0;
  before.seen.assign(before.points.size(), 0.0);
  // Now the laser has turned to face −y (the box is on its left, outside ±90°): nothing in view.
  ObstacleSet now;
  now.stamp = 1.0;
  now.laser_pose = Pose2{0.0, 0.0, -M_PI};
  rememberObstacles(before, -M_PI / 2, M_PI / 2, p, now);
  EXPECT_EQ(now.points.size(), before.points.size());
  ASSERT_EQ(now.clusters.size(), 1u);
  EXPECT_NEAR(now.clusters[0].centre.x(), before.clusters[0].centre.x(), 1e-12);
  EXPECT_EQ(now.seen.front(), 0.0);  // remembered with the stamp it was seen at
  // In view again: the new scan has it, the memory adds nothing.
  ObstacleSet again;
  again.stamp = 1.0;
  again.laser_pose = Pose2{};
  rememberObstacles(before, -M_PI / 2, M_PI / 2, p, again);
  EXPECT_TRUE(again.points.empty());
  // Too old, or too far: forgotten.
  ObstacleSet late;
  late.stamp = p.memory_time + 0.1;
  late.laser_pose = Pose2{0.0, 0.0, -M_PI};
  rememberObstacles(before, -M_PI / 2, M_PI / 2, p, late);
  EXPECT_TRUE(late.points.empty());
  ObstacleSet far;
  far.stamp = 1.0;
  far.laser_pose = Pose2{-2.0, 0.0, -M_PI};
  rememberObstacles(before, -M_PI / 2, M_PI / 2, p, far);
  EXPECT_TRUE(far.points.empty());
}
