// Moving obstacles: tracking clusters across scans, eq. (20)'s velocity (smoothed), the static /
// moving classification under laser noise, eq. (21)'s predicted distance and the pass-behind rule.
#include <gtest/gtest.h>

#include <cmath>

#include "pioneer_tracking/core/force_field.hpp"
#include "pioneer_tracking/core/validators.hpp"
#include "pioneer_tracking/sim/laser.hpp"
#include "pioneer_tracking/sim/profile.hpp"
#include "scan_fixtures.hpp"

using namespace pioneer_tracking;

namespace {

// A noisy LMS200 scan of `shapes` from a laser at `pose`, as obstacles.
ObstacleSet scanObstacles(const std::vector<Shape>& shapes, const Pose2& pose, double stamp,
                          NoiseSource& noise) {
  return test::obstaclesOf(test::lms200Scan(shapes, pose, &noise), pose, stamp);
}

}  // namespace

TEST(ObstacleTracking, MovingCircleVelocityWithin7cmPerSecond) {
  // A person (r 0.2 m) crossing 2 m ahead at 0.4 m/s, seen at 10 Hz by a laser driving at 0.3 m/s:
  // the odom-frame velocity is the person's own (the robot's motion cancels). The stated error,
  // 0.07 m/s (18 %): the centre of the visible arc, which the track follows, shifts with the
  // viewing angle as the robot drives by (measured: 0.056 m/s at worst).
  ObstacleTracker tr;
  NoiseSource noise(7);
  const Vec2 v(0.0, 0.4);
  double worst = 0.0;
  int moving = 0;
  for (int k = 0; k < 30; ++k) {
    const double t = 0.1 * k;
    const Pose2 laser{0.3 * t, 0.0, 0.0};
    ObstacleSet o = scanObstacles({Shape::circle(Vec2(2.5, -0.6) + v * t, 0.2)}, laser, t, noise);
    tr.update(o);
    ASSERT_EQ(o.clusters.size(), 1u);
    if (k >= 10) {  // after the window has filled
      EXPECT_TRUE(o.clusters[0].moving) << t;
      worst = std::max(worst, (o.clusters[0].velocity - v).norm());
      moving += o.clusters[0].moving;
    }
  }
  EXPECT_LT(worst, 0.07);
  RecordProperty("velocity_error_max_m_s", std::to_string(worst));
  ASSERT_EQ(tr.tracks().size(), 1u);
  EXPECT_NEAR(tr.tracks()[0].heading(), M_PI / 2, 0.05);  // eq. (20): atan2
}

TEST(ObstacleTracking, StaticBoxAndWallStayStaticUnderNoise) {
  // Driving past a box and along a wall for 10 s, 20 seeds: never a moving cluster.
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    ObstacleTracker tr;
    NoiseSource noise(seed);
    for (int k = 0; k < 100; ++k) {
      const double t = 0.1 * k;
      const Pose2 laser{0.3 * t, 0.0, 0.05 * std::sin(t)};
      ObstacleSet o = scanObstacles(
          {Shape::box(Vec2(2.0, 0.8), 0.4, 0.4), Shape::segment(Vec2(-1.0, -0.7), Vec2(8.0, -0.7))},
          laser, t, noise);
      tr.update(o);
      for (const auto& c : o.clusters) {
        ASSERT_FALSE(c.moving) << "seed " << seed << " t " << t << " centre " << c.centre.x()
                               << ", " << c.centre.y() << (c.wall ? " (wall)" : "");
      }
    }
  }
}

TEST(ObstacleTracking, TracksDieAndAreBorn) {
  ObstacleTracker tr;
  NoiseSource noise(3);
  ObstacleSet a = scanObstacles({Shape::circle(Vec2(2.0, 0.0), 0.2)}, Pose2{}, 0.0, noise);
  tr.update(a);
  ASSERT_EQ(tr.tracks().size(), 1u);
  const int id = tr.tracks()[0].id;
  ObstacleSet none = scanObstacles({}, Pose2{}, 1.0, noise);  // gone for 1 s > lost_time
  tr.update(none);
  EXPECT_TRUE(tr.tracks().empty());
  ObstacleSet b = scanObstacles({Shape::circle(Vec2(2.0, 0.0), 0.2)}, Pose2{}, 1.1, noise);
  tr.update(b);
  ASSERT_EQ(tr.tracks().size(), 1u);
  EXPECT_NE(tr.tracks()[0].id, id);
}

namespace {
// One moving obstacle point (a cluster flagged moving with velocity v) for the force field.
ObstacleSet mover(const Vec2& at, const Vec2& v) {
  ObstacleSet s;
  s.points = {at};
  s.segment = {0};
  s.cluster = {0};
  s.seen = {0.0};
  ObstacleSegment sg;
  sg.a = sg.b = at;
  s.segments = {sg};
  ObstacleCluster c;
  c.end = 1;
  c.seg_end = 1;
  c.centre = at;
  c.moving = true;
  c.velocity = v;
  s.clusters = {c};
  return s;
}

ForceFieldOutput stepWith(const ObstacleSet& o, double u = 0.4) {
  ForceField ff{ForceFieldParams{}};
  const State x{0.0, 0.0, 0.0, u, 0.0};
  return ff.step(0.0, x, {Vec2::Zero(), Vec2(0.04, 0.0)}, Vec2(0.8, 0.0), o, 0.6, 0.1);
}
}  // namespace

TEST(ForceFieldDynamic, PassesBehindACrossingObstacle) {
  // Crossing from the right to the left (moving +y) ahead: pass behind it = turn right (α < 0),
  // although it is on the left now (the static rule would turn right too: make it on the right).
  const ForceFieldOutput r2l = stepWith(mover(Vec2(0.55, -0.15), Vec2(0.0, 0.3)));
  ASSERT_EQ(r2l.mode, AvoidanceMode::kAvoiding);
  EXPECT_TRUE(r2l.moving);
  EXPECT_LT(r2l.alpha,
            0.0);  // the static rule would turn left (away from an obstacle on the right)
  // Left to right (moving −y), now on the left: pass behind = turn left (α > 0).
  const ForceFieldOutput l2r = stepWith(mover(Vec2(0.55, 0.15), Vec2(0.0, -0.3)));
  ASSERT_EQ(l2r.mode, AvoidanceMode::kAvoiding);
  EXPECT_GT(l2r.alpha, 0.0);
}

ForceFieldParams giveWay() {
  ForceFieldParams p;
  p.give_way = true;
  return p;
}

// A person 2 m ahead walking at the robot (or crossing), between two walls ±1.2 m off the path.
ObstacleSet corridorWith(const Vec2& at, const Vec2& v) {
  ObstacleSet s = mover(at, v);
  s.clusters[0].radius = 0.15;
  s.clusters[0].track = 7;
  for (const double y : {-1.2, 1.2}) {
    ObstacleCluster w;
    w.begin = s.points.size();
    w.seg_begin = s.segments.size();
    for (double x = 0.0; x <= 3.0 + 1e-9; x += 0.05) {
      s.points.push_back(Vec2(x, y));
      s.segment.push_back(s.segments.size());
      s.cluster.push_back(s.clusters.size());
      s.seen.push_back(0.0);
    }
    w.end = s.points.size();
    ObstacleSegment sg;
    sg.first = w.begin;
    sg.last = w.end - 1;
    sg.a = Vec2(0.0, y);
    sg.b = Vec2(3.0, y);
    s.segments.push_back(sg);
    w.seg_end = s.segments.size();
    w.wall = true;
    w.centre = Vec2(1.5, y);
    s.clusters.push_back(w);
  }
  return s;
}

TEST(ForceFieldDynamic, GivesWayToAPersonWalkingAtTheRobot) {
  // 2 m ahead, 5 cm left of the path, coming at 0.5 m/s: beyond D (and dpred) — the printed
  // field would not act yet; paced gives way early, to the side with more room (right: the
  // left leaves 0.10 m to spare, the right 0.20 m), and its point heads there.
  const ObstacleSet s = corridorWith(Vec2(2.0, 0.05), Vec2(-0.5, 0.0));
  const State x{0.0, 0.0, 0.0, 0.3, 0.0};
  const ReferencePair ref{Vec2::Zero(), Vec2(0.03, 0.0)};
  ForceField ff{giveWay()};
  ForceFieldOutput o;
  for (int k = 0; k < 5; ++k) o = ff.step(0.1 * k, x, ref, Vec2(0.6, 0.0), s, 0.6, 0.1, 0.2);
  ASSERT_EQ(o.mode, AvoidanceMode::kAvoiding);
  EXPECT_LT(o.give_way, -0.5);  // the place: at least give_way_width + its radius from it
  EXPECT_GT(o.give_way, -(1.2 - ForceFieldParams{}.wall_margin) - 1e-9);  // room kept to the wall
  EXPECT_FALSE(o.yield);
  EXPECT_LT(o.reference.next.y(), o.reference.now.y());  // moving right
  // The lane change is at most lane_angle off the way.
  const Vec2 st = o.reference.next - o.reference.now;
  EXPECT_LE(std::abs(std::atan2(st.y(), st.x())), ForceFieldParams{}.lane_angle + 1e-9);
  // Without give_way, held, or for a person crossing the path: no giving way.
  ForceFieldParams off;
  off.give_way = false;
  ForceFieldParams held;
  held.variant = FieldVariant::kHeld;
  for (const ForceFieldParams& fp : {off, held}) {
    ForceField f2{fp};
    const ForceFieldOutput q = f2.step(0.0, x, ref, Vec2(0.6, 0.0), s, 0.6, 0.1, 0.2);
    EXPECT_EQ(q.mode, AvoidanceMode::kFree);
    EXPECT_EQ(q.give_way, 0.0);
  }
  ForceField f3{giveWay()};
  const ForceFieldOutput c = f3.step(0.0, x, ref, Vec2(0.6, 0.0),
                                     corridorWith(Vec2(2.0, -0.8), Vec2(0.0, 0.5)), 0.6, 0.1, 0.2);
  EXPECT_EQ(c.give_way, 0.0);
}

TEST(ForceFieldDynamic, NoRoomToGiveWayYieldsSlowly) {
  // The walls at ±0.6 m: no place keeps give_way_width from the person and wall_margin from a
  // wall. By default that is left to the force field (no giving way, the person still beyond
  // D); with `yield`, as far aside as the room allows, and the point slows to yield_speed.
  ObstacleSet s = corridorWith(Vec2(2.0, 0.0), Vec2(-0.5, 0.0));
  for (std::size_t i = 1; i < s.points.size(); ++i) s.points[i].y() *= 0.5;
  const State x{0.0, 0.0, 0.0, 0.3, 0.0};
  const ReferencePair ref{Vec2::Zero(), Vec2(0.03, 0.0)};
  ForceField dflt{giveWay()};
  const ForceFieldOutput q = dflt.step(0.0, x, ref, Vec2(0.6, 0.0), s, 0.6, 0.1, 0.2);
  EXPECT_EQ(q.mode, AvoidanceMode::kFree);
  EXPECT_EQ(q.give_way, 0.0);
  ForceFieldParams yp = giveWay();
  yp.yield = true;
  ForceField ff{yp};
  const ForceFieldOutput o = ff.step(0.0, x, ref, Vec2(0.6, 0.0), s, 0.6, 0.1, 0.2);
  ASSERT_EQ(o.mode, AvoidanceMode::kAvoiding);
  EXPECT_TRUE(o.yield);
  EXPECT_NEAR(std::abs(o.give_way), 0.6 - ForceFieldParams{}.wall_margin, 1e-9);
}

TEST(ForceFieldDynamic, ANarrowCorridorIsSharedByTheBodysEdges) {
  // Walls at ±0.9 m, the person (radius 0.15) on the path: beside it 0.75 m to either wall,
  // less than give_way_width + wall_margin (0.9 m) but room for the Pioneer's 0.425 m body with
  // 0.325 m to spare. The free width is shared in the proportion of the two wanted clearances
  // (give_way_width − half-width : wall_margin − half-width), computed here by hand.
  ObstacleSet s = corridorWith(Vec2(2.0, 0.0), Vec2(-0.5, 0.0));
  for (std::size_t i = 1; i < s.points.size(); ++i) s.points[i].y() *= 0.75;
  const State x{0.0, 0.0, 0.0, 0.3, 0.0};
  const ReferencePair ref{Vec2::Zero(), Vec2(0.03, 0.0)};
  const ForceFieldParams p = giveWay();
  const double hw = 0.2125;  // RobotGeometry's footprint: 0.425 m wide
  EXPECT_DOUBLE_EQ(RobotGeometry{}.halfWidth(), hw);
  ForceField ff{p};
  const ForceFieldOutput o = ff.step(0.0, x, ref, Vec2(0.6, 0.0), s, 0.6, 0.1, 0.2);
  ASSERT_EQ(o.mode, AvoidanceMode::kAvoiding);
  EXPECT_FALSE(o.yield);
  const double free_width = 0.9 - 0.15 - 2.0 * hw;  // 0.325
  const double want_m = p.give_way_width - hw, want_w = p.wall_margin - hw;
  const double gap_m = free_width * want_m / (want_m + want_w);
  EXPECT_NEAR(std::abs(o.give_way), 0.15 + hw + gap_m, 1e-12);
  EXPECT_GE(0.9 - std::abs(o.give_way) - hw, p.give_way_clearance);  // the wall's side
  // A body 0.3 m wider does not fit with give_way_clearance at both edges: no giving way.
  ForceField wide{p};
  wide.setBodyHalfWidth(hw + 0.15);
  const ForceFieldOutput q = wide.step(0.0, x, ref, Vec2(0.6, 0.0), s, 0.6, 0.1, 0.2);
  EXPECT_EQ(q.mode, AvoidanceMode::kFree);
  EXPECT_EQ(q.give_way, 0.0);
}

TEST(ForceFieldDynamic, WaitsShortOfACrossingMoversBand) {
  // A person (radius 0.2 m) 1.5 m ahead and 1.5 m to the right, walking straight across the
  // way at 0.4 m/s; the robot at 0.3 m/s. The person is in the robot's way while its centre is
  // within its radius + the body's half-width + cross_margin of the way: from (1.5 − 0.5125) /
  // 0.4 = 2.5 s on, long before the robot's rear could be past its path (2.1 m at 0.3 m/s). So
  // the modified point waits short of its path by its radius + cross_margin: by hand 1.2 m ahead.
  ObstacleSet s = mover(Vec2(1.5, -1.5), Vec2(0.0, 0.4));
  s.clusters[0].radius = 0.2;
  const State x{0.0, 0.0, 0.0, 0.3, 0.0};
  const ReferencePair ref{Vec2::Zero(), Vec2(0.03, 0.0)};
  ForceFieldParams p;
  p.cross_hold = true;
  const double entry = 1.5 - (0.2 + p.cross_margin);
  ForceField ff{p};
  double furthest = 0.0;
  ForceFieldOutput o;
  for (int k = 0; k < 60; ++k) {  // (the scene held still: the same prediction every step)
    o = ff.step(0.1 * k, x,
                ReferencePair{ref.now + Vec2(0.03 * k, 0.0), ref.next + Vec2(0.03 * k, 0.0)},
                Vec2(0.6 + 0.03 * k, 0.0), s, 0.6, 0.1, 0.2);
    ASSERT_EQ(o.mode, AvoidanceMode::kAvoiding);
    furthest = std::max(furthest, o.reference.next.x());
  }
  EXPECT_TRUE(o.cross_hold);
  EXPECT_NEAR(furthest, entry, 1e-9);  // the reference itself is 1.8 m along by now
  // Without cross_hold the field does not act (the person is beyond D, also predicted).
  ForceFieldParams off = p;
  off.cross_hold = false;
  ForceField f2{off};
  EXPECT_EQ(f2.step(0.0, x, ref, Vec2(0.6, 0.0), s, 0.6, 0.1, 0.2).mode, AvoidanceMode::kFree);
  // Far enough away that the robot, at 0.6 m/s, is through before the person comes: no wait.
  ObstacleSet far = mover(Vec2(1.5, -4.0), Vec2(0.0, 0.4));
  far.clusters[0].radius = 0.2;
  ForceField f3{p};
  const State fast{0.0, 0.0, 0.0, 0.6, 0.0};
  const ForceFieldOutput q = f3.step(0.0, fast, ref, Vec2(0.6, 0.0), far, 0.6, 0.1, 0.2);
  EXPECT_EQ(q.mode, AvoidanceMode::kFree);
  EXPECT_FALSE(q.cross_hold);
}

TEST(ForceFieldDynamic, PredictedDistanceIsEq21) {
  // An obstacle 1.0 m ahead coming straight at the robot at 0.3 m/s, robot at 0.4 m/s, Tp 1 s:
  // dpred = |(1.0 − 0.3) − 0.4| = 0.3 m, inside D although it is beyond it now.
  const ForceFieldOutput o = stepWith(mover(Vec2(1.0, 0.02), Vec2(-0.3, 0.0)));
  EXPECT_NEAR(o.dist, std::hypot(1.0 - 0.3 - 0.4, 0.02), 1e-12);
  EXPECT_NEAR(o.dist_now, std::hypot(1.0, 0.02), 1e-12);
  EXPECT_EQ(o.mode, AvoidanceMode::kAvoiding);
  // The same point, static: beyond D, no avoidance.
  ObstacleSet s = mover(Vec2(1.0, 0.02), Vec2::Zero());
  s.clusters[0].moving = false;
  EXPECT_EQ(stepWith(s).mode, AvoidanceMode::kFree);
  // With the dynamic rule off the mover is treated as static.
  ForceFieldParams fp;
  fp.dynamic = false;
  ForceField ff(fp);
  const State x{0.0, 0.0, 0.0, 0.4, 0.0};
  const ForceFieldOutput off = ff.step(0.0, x, {Vec2::Zero(), Vec2(0.04, 0.0)}, Vec2(0.8, 0.0),
                                       mover(Vec2(1.0, 0.02), Vec2(-0.3, 0.0)), 0.6, 0.1);
  EXPECT_EQ(off.mode, AvoidanceMode::kFree);
  EXPECT_FALSE(off.moving);
}

TEST(ForceFieldDynamic, AMeetingMustBePredictedInConsecutiveCyclesWithGiveWayConfirm) {
  // The person of GivesWayToAPersonWalkingAtTheRobot (giving way from the first cycle by
  // default): with give_way_confirm 3 the robot gives way only at the third cycle in a row that
  // predicts the meeting; one cycle without the prediction (its velocity glitched away: the
  // person standing still) starts the count again.
  const ObstacleSet coming = corridorWith(Vec2(2.0, 0.05), Vec2(-0.5, 0.0));
  const ObstacleSet still = corridorWith(Vec2(2.0, 0.05), Vec2(0.0, 0.0));
  const State x{0.0, 0.0, 0.0, 0.3, 0.0};
  const ReferencePair ref{Vec2::Zero(), Vec2(0.03, 0.0)};
  ForceField at_once{giveWay()};
  EXPECT_LT(at_once.step(0.0, x, ref, Vec2(0.6, 0.0), coming, 0.6, 0.1, 0.2).give_way, -0.5);
  ForceFieldParams p = giveWay();
  p.give_way_confirm = 3;
  ForceField ff{p};
  const std::vector<const ObstacleSet*> seq{&coming, &coming, &still, &coming, &coming, &coming};
  const std::vector<bool> giving{false, false, false, false, false, true};
  for (std::size_t k = 0; k < seq.size(); ++k) {
    const ForceFieldOutput o = ff.step(0.1 * k, x, ref, Vec2(0.6, 0.0), *seq[k], 0.6, 0.1, 0.2);
    EXPECT_EQ(o.give_way != 0.0, giving[k]) << "cycle " << k;
  }
}
