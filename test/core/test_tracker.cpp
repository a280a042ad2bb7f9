// The tracker's logic without ROS: input validation and TrackerCore's behaviour.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "pioneer_tracking/core/tracker.hpp"

using namespace pioneer_tracking;

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();

OdometryInput odom(double t, double x, double y, double yaw, double u = 0.0, double w = 0.0) {
  OdometryInput o;
  o.stamp = t;
  o.x = x;
  o.y = y;
  o.qz = std::sin(yaw / 2);
  o.qw = std::cos(yaw / 2);
  o.u = u;
  o.omega = w;
  return o;
}

ScanInput freeScan(double t, float range = INFINITY) {
  ScanInput s;
  s.stamp = t;
  s.angle_min = -M_PI / 2;
  s.angle_max = M_PI / 2;
  s.angle_increment = M_PI / 180;
  s.range_min = 0.0;
  s.range_max = 8.1;
  s.ranges.assign(181, range);
  return s;
}

TrackerCore makeTracker(TrackerParams tp = {}, ControllerParams cp = ControllerParams::defaults(),
                        ForceFieldParams ap = {}) {
  LineSpec l;
  l.start = Vec2(0.2, 0.0);
  l.end = Vec2(5.0, 0.0);
  l.speed = 0.3;
  return TrackerCore(cp, tp, makeLine(l), RobotGeometry{}, ap);
}
}  // namespace

TEST(OdometryValidator, RejectsEveryBadField) {
  OdometryValidator v;
  double yaw;
  EXPECT_EQ(v.check(odom(0.0, 0, 0, 0.5), yaw), Reject::kNone);
  EXPECT_NEAR(yaw, 0.5, 1e-12);
  OdometryInput o = odom(0.1, 0, 0, 0);
  o.x = kNaN;
  EXPECT_EQ(v.check(o, yaw), Reject::kNonFinite);
  o = odom(0.1, 0, 0, 0);
  o.omega = INFINITY;
  EXPECT_EQ(v.check(o, yaw), Reject::kNonFinite);
  o = odom(0.1, 0, 0, 0);
  o.qx = o.qy = o.qz = o.qw = 1e-4;  // ‖q‖² = 4e-8 < 1e-6
  EXPECT_EQ(v.check(o, yaw), Reject::kBadQuaternion);
  o = odom(0.1, 0, 0, 0);
  o.qx = 0.3;  // tilted axis
  EXPECT_EQ(v.check(o, yaw), Reject::kBadQuaternion);
  EXPECT_EQ(v.check(odom(0.0, 0, 0, 0), yaw), Reject::kStampNotIncreasing);
  // 1 m in 0.1 s (10 m/s) is impossible; the next message starts afresh.
  EXPECT_EQ(v.check(odom(0.1, 1.0, 0, 0), yaw), Reject::kImpossibleJump);
  EXPECT_EQ(v.check(odom(0.2, 1.0, 0, 0), yaw), Reject::kNone);
  EXPECT_EQ(v.check(odom(0.3, 1.1, 0, 0), yaw), Reject::kNone);  // 1 m/s: fine
  // An unnormalised quaternion is fine (normalised for the yaw).
  o = odom(0.4, 1.1, 0, 1.0);
  o.qz *= 3.0;
  o.qw *= 3.0;
  EXPECT_EQ(v.check(o, yaw), Reject::kNone);
  EXPECT_NEAR(yaw, 1.0, 1e-12);
}

TEST(ScanValidator, RejectsBadHeadersAndClassifiesBeams) {
  std::vector<Vec2> pts;
  ScanInput s = freeScan(0.0);
  EXPECT_EQ(checkScan(s, pts), Reject::kNone);
  EXPECT_TRUE(pts.empty());  // +inf everywhere: free
  ScanInput e = s;
  e.ranges.clear();
  EXPECT_EQ(checkScan(e, pts), Reject::kEmptyScan);
  for (double inc : {0.0, kNaN, double(INFINITY)}) {
    ScanInput b = s;
    b.angle_increment = inc;
    EXPECT_EQ(checkScan(b, pts), Reject::kBadAngles) << inc;
  }
  ScanInput count = s;
  count.ranges.resize(150);
  EXPECT_EQ(checkScan(count, pts), Reject::kBadAngles);
  ScanInput lim = s;
  lim.range_min = 9.0;
  EXPECT_EQ(checkScan(lim, pts), Reject::kBadRangeLimits);
  ScanInput inten = s;
  inten.intensities = 3;
  EXPECT_EQ(checkScan(inten, pts), Reject::kBadIntensities);
  ScanInput huge = s;
  huge.ranges.assign(20000, 1.0f);
  EXPECT_EQ(checkScan(huge, pts), Reject::kTooManyBeams);
  // Beam values (REP 117): NaN ignored, +inf free, -inf / 0 too close, negative and > max dropped.
  ScanInput v = s;
  v.ranges[0] = NAN;
  v.ranges[10] = -INFINITY;
  v.ranges[20] = 0.0f;
  v.ranges[30] = -1.0f;
  v.ranges[40] = 9.0f;
  v.ranges[90] = 2.0f;
  ASSERT_EQ(checkScan(v, pts), Reject::kNone);
  ASSERT_EQ(pts.size(), 3u);
  EXPECT_NEAR(pts[2].x(), 2.0, 1e-6);  // beam 90: straight ahead
  EXPECT_NEAR(pts[2].y(), 0.0, 1e-6);
  // A negative increment is legal.
  ScanInput neg = s;
  std::swap(neg.angle_min, neg.angle_max);
  neg.angle_increment = -neg.angle_increment;
  EXPECT_EQ(checkScan(neg, pts), Reject::kNone);
}

TEST(TrackerCore, NothingMovesBeforeAScanThenTracksAndFinishes) {
  TrackerCore tr = makeTracker();
  TrackerStep s = tr.onOdometry(odom(0.0, 0.0, 0.0, 0.0));
  EXPECT_TRUE(s.publish);
  EXPECT_EQ(s.command.u, 0.0);
  EXPECT_EQ(tr.mode(), TrackerMode::kWaiting);  // blind: not started
  ASSERT_EQ(tr.onScan(freeScan(0.1), Pose2{0.02, 0, 0}), Reject::kNone);
  s = tr.onOdometry(odom(0.1, 0.0, 0.0, 0.0));
  EXPECT_EQ(tr.mode(), TrackerMode::kTracking);
  EXPECT_GT(s.command.u, 0.0);
  EXPECT_DOUBLE_EQ(s.t_trajectory, 0.0);  // the clock started here
  // Past the trajectory's end: finished, zero.
  tr.onScan(freeScan(100.0), Pose2{0.02, 0, 0});
  s = tr.onOdometry(odom(100.0, 0.1, 0.0, 0.0));
  EXPECT_EQ(tr.mode(), TrackerMode::kFinished);
  EXPECT_EQ(s.command.u, 0.0);
  EXPECT_EQ(s.command.omega, 0.0);
}

// After the trajectory's end a robot that hunts the end point (a limit cycle: back and forth
// through it at 0.4 m/s) is stopped once its error has not fallen for finish_stall_time — not
// after finish_timeout (60 s); a robot held up and still closing in steadily is not.
TEST(TrackerCore, HuntingTheEndStopsAfterTheStallTime) {
  for (const bool hunting : {true, false}) {
    TrackerCore tr = makeTracker();
    tr.onScan(freeScan(0.0), Pose2{0.02, 0, 0});
    tr.onOdometry(odom(0.0, 0.0, 0.0, 0.0));  // starts: the line ends at t = 16 s (4.8 m, 0.3 m/s)
    double finished_at = -1.0;
    for (int k = 1; k <= 400 && finished_at < 0.0; ++k) {
      const double t = 0.1 * k;
      // The controlled point (0.2 m ahead of base_link): on the line until the end, then
      // through the end point and back (±0.3 m, 0.4 m/s), or closing in from 1.5 m at 0.1 m/s.
      double cp = std::min(0.2 + 0.3 * t, 5.0);
      double u = 0.3;
      if (hunting && t > 16.0) {
        cp = 5.0 + 0.3 * std::sin(4.0 / 3.0 * (t - 16.0));
        u = 0.4;
      } else if (!hunting && t > 10.0) {  // held up from 10 s on: 1.2 m behind at the end
        cp = 3.2 + 0.1 * (t - 10.0);
        u = 0.1;
      }
      tr.onScan(freeScan(t), Pose2{0.02, 0, 0});
      tr.onOdometry(odom(t, cp - 0.2, 0.0, 0.0, u));
      if (tr.mode() == TrackerMode::kFinished) finished_at = t;
    }
    if (hunting) {
      EXPECT_EQ(tr.finishReason(), "stalled");
      const double stall = TrackerParams{}.finish_stall_time;
      EXPECT_GT(finished_at, 16.0 + stall - 1e-9);
      EXPECT_LT(finished_at, 16.0 + stall + 0.5);
    } else {
      EXPECT_TRUE(finished_at < 0.0 || finished_at > 28.0)  // it reaches the end at 28 s
          << tr.finishReason() << " at " << finished_at;
    }
  }
}

TEST(TrackerCore, StopAndStart) {
  TrackerCore tr = makeTracker();
  tr.onScan(freeScan(0.0), Pose2{});
  EXPECT_GT(tr.onOdometry(odom(0.0, 0, 0, 0)).command.u, 0.0);
  tr.stop();
  EXPECT_EQ(tr.onOdometry(odom(0.1, 0, 0, 0)).command.u, 0.0);
  EXPECT_EQ(tr.mode(), TrackerMode::kStopped);
  tr.start();
  const TrackerStep s = tr.onOdometry(odom(0.2, 0, 0, 0));
  EXPECT_EQ(tr.mode(), TrackerMode::kTracking);
  EXPECT_DOUBLE_EQ(s.t_trajectory, 0.0);  // restarted at this odometry
}

TEST(TrackerCore, ReturnInTheStopZoneCapsForwardSpeed) {
  // The stop zone alone (the force field would turn away from the return before it).
  ForceFieldParams off;
  off.enabled = false;
  TrackerCore tr = makeTracker({}, ControllerParams::defaults(), off);
  // A return 0.25 m ahead of the laser (0.02 m ahead of the axle): 0.06 m beyond the front edge,
  // inside stop_distance (0.1 m).
  ScanInput s = freeScan(0.0);
  s.ranges[90] = 0.25f;
  tr.onScan(s, Pose2{0.02, 0, 0});
  const TrackerStep st = tr.onOdometry(odom(0.0, 0, 0, 0));
  EXPECT_TRUE(st.obstacle_ahead);
  EXPECT_EQ(st.command.u, 0.0);
  // The same return off to the side (beam 0, to the right) does not stop it.
  ScanInput side = freeScan(0.1);
  side.ranges[0] = 0.4f;
  tr.onScan(side, Pose2{0.02, 0, 0});
  EXPECT_GT(tr.onOdometry(odom(0.1, 0, 0, 0)).command.u, 0.0);
}

TEST(ScanValidator, NearestIsTheSmallestRangeOfThePoints) {
  // checkScan's `nearest`: the smallest range of the points it keeps (range_min for a "too close"
  // beam), +Inf without points; the same with and without the beam table.
  std::vector<Vec2> pts;
  BeamTable table;
  double nearest = 0.0;
  ScanInput s = freeScan(0.0);
  s.range_min = 0.05;
  ASSERT_EQ(checkScan(s, pts, &table, &nearest), Reject::kNone);
  EXPECT_EQ(nearest, kInf);  // free everywhere
  s.ranges[5] = NAN;
  s.ranges[6] = -1.0f;  // dropped
  s.ranges[7] = 9.0f;   // beyond range_max: dropped
  s.ranges[50] = 3.0f;
  s.ranges[60] = 1.25f;
  ASSERT_EQ(checkScan(s, pts, &table, &nearest), Reject::kNone);
  EXPECT_EQ(nearest, 1.25);
  s.ranges[70] = 0.02f;  // too close: a point at range_min
  for (BeamTable* t : {&table, static_cast<BeamTable*>(nullptr)}) {
    ASSERT_EQ(checkScan(s, pts, t, &nearest), Reject::kNone);
    EXPECT_EQ(nearest, s.range_min);
    EXPECT_EQ(pts.size(), 3u);
  }
}

TEST(TrackerCore, StopZoneSeesAReturnJustInsideItsFarCorner) {
  // The per-point test is skipped only when the nearest range is beyond the zone's reach: a return
  // just inside the zone's far edge, near its corner (nearly at that reach), still stops it; just
  // beyond the edge it does not.
  ForceFieldParams off;
  off.enabled = false;
  const RobotGeometry g;
  double front = -1e9, half = 0.0;
  for (const auto& p : g.footprint.points) {
    front = std::max(front, p.x());
    half = std::max(half, std::abs(p.y()));
  }
  const TrackerParams tp;
  const double x_far = front + tp.stop_distance, y_edge = half + tp.stop_margin;
  const Pose2 mount{0.02, 0, 0};
  // The beam whose ray meets the far edge closest to the corner, still inside the zone.
  const ScanInput base = freeScan(0.0);
  int beam = -1;
  for (int i = 0; i < static_cast<int>(base.ranges.size()); ++i) {
    const double a = base.angle_min + i * base.angle_increment;
    if (std::cos(a) <= 0.0) continue;
    const double y = (x_far - mount.x) * std::tan(a);
    if (std::abs(y) < y_edge - 1e-3) beam = i;  // (the last: the leftmost inside)
  }
  ASSERT_GE(beam, 0);
  const double a = base.angle_min + beam * base.angle_increment;
  ASSERT_GT(std::abs((x_far - mount.x) * std::tan(a)), 0.5 * y_edge);  // near the corner
  for (const double dx : {-2e-3, 2e-3}) {
    TrackerCore tr = makeTracker(tp, ControllerParams::defaults(), off);
    ScanInput s = base;
    s.ranges[beam] = static_cast<float>((x_far + dx - mount.x) / std::cos(a));
    tr.onScan(s, mount);
    EXPECT_EQ(tr.onOdometry(odom(0.0, 0, 0, 0)).obstacle_ahead, dx < 0.0) << dx;
  }
}

TEST(TrackerCore, StaleOdometryDeceleratesToZero) {
  TrackerCore tr = makeTracker();
  tr.onScan(freeScan(0.0), Pose2{});
  double u = tr.onOdometry(odom(0.0, 0, 0, 0)).command.u;
  ASSERT_GT(u, 0.0);
  EXPECT_FALSE(tr.onTimer(0.2).publish);  // not stale yet (0.3 s)
  double t = 0.35, last = u;
  for (; t < 0.8; t += 0.05) {
    const TrackerStep s = tr.onTimer(t);
    ASSERT_TRUE(s.publish);
    EXPECT_EQ(s.fault, "stale_odometry");
    EXPECT_LE(s.command.u, last);
    last = s.command.u;
  }
  EXPECT_EQ(last, 0.0);  // zero within 0.5 s of the last odometry
  // A timer step measured nothing: no point for the travelled path (it once drew strokes to 0, 0).
  EXPECT_FALSE(tr.onTimer(0.9).has_point);
  EXPECT_TRUE(tr.onOdometry(odom(1.0, 0, 0, 0)).has_point);
  EXPECT_EQ(tr.mode(), TrackerMode::kStopping);
}

TEST(TrackerCore, StaleScanStopsAndRejectedOdometryAnswersSafely) {
  TrackerCore tr = makeTracker();
  tr.onScan(freeScan(0.0), Pose2{});
  ASSERT_GT(tr.onOdometry(odom(0.0, 0, 0, 0)).command.u, 0.0);
  OdometryInput bad = odom(0.1, 0, 0, 0);
  bad.y = kNaN;
  const TrackerStep r = tr.onOdometry(bad);
  EXPECT_TRUE(r.publish);
  EXPECT_EQ(r.rejected, Reject::kNonFinite);
  EXPECT_TRUE(r.command.isFinite());
  EXPECT_EQ(tr.rejectedOdometry().get(Reject::kNonFinite), 1u);
  // No scan since t = 0: at t = 0.6 the scan is stale: stopping.
  const TrackerStep s = tr.onOdometry(odom(0.6, 0.05, 0, 0));
  EXPECT_EQ(s.fault, "stale_scan");
  EXPECT_EQ(tr.mode(), TrackerMode::kStopping);
}

TEST(TrackerCore, ADroppedRateStopsAndOneFreshMessageIsNotYetAStream) {
  // Scans at 1 Hz: each is fresh for a moment, then 0.9 s of blindness. The tracker stops on the
  // gap (scan_rate), and resumes only once two scans came within scan_timeout of each other.
  TrackerCore tr = makeTracker();
  tr.onScan(freeScan(0.0), Pose2{});
  ASSERT_GT(tr.onOdometry(odom(0.0, 0, 0, 0)).command.u, 0.0);
  tr.onScan(freeScan(1.0), Pose2{});  // the next scan only 1 s later
  TrackerStep s = tr.onOdometry(odom(1.0, 0.0, 0, 0));
  EXPECT_EQ(s.fault, "scan_rate");
  EXPECT_EQ(tr.mode(), TrackerMode::kStopping);
  tr.onScan(freeScan(1.1), Pose2{});  // back at 10 Hz: tracking again
  s = tr.onOdometry(odom(1.1, 0.0, 0, 0));
  EXPECT_EQ(s.fault, "");
  EXPECT_EQ(tr.mode(), TrackerMode::kTracking);
  const double tracking_u = s.command.u;
  // Odometry after a gap longer than odom_timeout: the first message does not drive.
  tr.onScan(freeScan(1.6), Pose2{});
  tr.onScan(freeScan(1.7), Pose2{});
  s = tr.onOdometry(odom(1.7, 0.0, 0, 0));
  EXPECT_EQ(s.fault, "odometry_rate");
  EXPECT_LT(s.command.u, tracking_u);  // decelerating (the ramp), not driving
  tr.onScan(freeScan(1.8), Pose2{});
  s = tr.onOdometry(odom(1.8, 0.0, 0, 0));
  EXPECT_EQ(s.fault, "");
  EXPECT_GT(s.command.u, 0.0);
}

TEST(TrackerCore, NeverReversesUnlessAllowed) {
  TrackerCore tr = makeTracker();
  tr.onScan(freeScan(0.0), Pose2{});
  // The reference is behind the robot (robot at x = 3 facing +x, line starts at 0.2).
  const TrackerStep s = tr.onOdometry(odom(0.0, 3.0, 0.0, 0.0));
  EXPECT_GE(s.command.u, 0.0);
  TrackerCore rev = makeTracker({}, ControllerParams::paperPreset());
  rev.onScan(freeScan(0.0), Pose2{});
  EXPECT_LT(rev.onOdometry(odom(0.0, 3.0, 0.0, 0.0)).command.u, 0.0);
}

TEST(TrackerParams, DefaultsValidAndBadValuesRejected) {
  EXPECT_TRUE(TrackerParams{}.validate().empty());
  TrackerParams p;
  p.odom_timeout = 0.0;
  EXPECT_THROW(makeTracker(p), InvalidParameter);
  p = TrackerParams{};
  p.decel_linear = kNaN;
  const ParamErrors e = p.validate();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].name, "decel_linear");
}

// A simulator reset: time goes back to 0. The tracker starts over (validator, controller, clock)
// instead of rejecting every odometry as "stamp not increasing".
TEST(TrackerCore, TimeJumpingBackRestartsTheRun) {
  TrackerCore tr = makeTracker();
  tr.onScan(freeScan(0.0), Pose2{});
  for (int k = 0; k < 50; ++k) {
    tr.onScan(freeScan(0.1 * k), Pose2{});
    tr.onOdometry(odom(0.1 * k, 0.01 * k, 0, 0));
  }
  ASSERT_EQ(tr.mode(), TrackerMode::kTracking);
  TrackerStep s = tr.onOdometry(odom(0.0, 0.0, 0, 0));  // back to t = 0
  EXPECT_EQ(s.rejected, Reject::kNone);
  EXPECT_EQ(tr.mode(), TrackerMode::kWaiting);  // no scan of the new run yet
  EXPECT_EQ(s.command.u, 0.0);
  tr.onScan(freeScan(0.0), Pose2{});
  s = tr.onOdometry(odom(0.1, 0.0, 0, 0));
  EXPECT_EQ(tr.mode(), TrackerMode::kTracking);
  EXPECT_DOUBLE_EQ(s.t_trajectory, 0.0);
  EXPECT_EQ(tr.rejectedOdometry().total(), 0u);
}

// The footprint guard against hand-computed geometry: the Pioneer's box (x from −0.301 to 0.210,
// |y| ≤ 0.2125 about the axle) and a return 0.05 m behind its rear edge, 0.15 m to the left.
// Turning left (ω = 1 rad/s, 0.3 s) the rear's left part swings back: after 0.2 rad the point,
// seen from the body, is at R(−0.2)(−0.351, 0.15) = (−0.314, 0.217), 0.0136 m from the corner
// (−0.301, 0.2125): within a margin of 0.03 (not of 0.01: after 0.1 and 0.3 rad it is 0.033 and
// 0.035 away). Turning right takes the rear away from it. The same in a rotated, shifted frame.
TEST(FootprintGuard, ATurnSwingingTheRearIntoAReturnIsHeldTheOtherWayIsNot) {
  const Shape fp = RobotGeometry{}.footprint;
  const Vec2 q(-0.351, 0.15);
  for (const Pose2& base : {Pose2{0.0, 0.0, 0.0}, Pose2{1.0, 2.0, 2.0}}) {
    const double c = std::cos(base.yaw), s = std::sin(base.yaw);
    const std::vector<Vec2> pts{
        Vec2(base.x + c * q.x() - s * q.y(), base.y + s * q.x() + c * q.y())};
    EXPECT_TRUE(motionBringsInto(fp, base, 0.0, 1.0, 0.3, pts, 0.03));
    EXPECT_FALSE(motionBringsInto(fp, base, 0.0, 1.0, 0.3, pts, 0.01));
    EXPECT_FALSE(motionBringsInto(fp, base, 0.0, -1.0, 0.3, pts, 0.03));
    EXPECT_FALSE(motionBringsInto(fp, base, 0.3, 0.0, 0.3, pts, 0.03));  // forward: away
    EXPECT_TRUE(motionBringsInto(fp, base, -0.3, 0.0, 0.3, pts, 0.03));  // reversing into it
  }
  // Touching already, a turn that does not bring it closer is not held (nor is no motion).
  const std::vector<Vec2> touching{Vec2(-0.301, 0.0)};
  EXPECT_FALSE(motionBringsInto(fp, Pose2{}, 0.3, 0.0, 0.3, touching, 0.03));
  EXPECT_FALSE(motionBringsInto(fp, Pose2{}, 0.0, 0.0, 0.3, touching, 0.03));
  EXPECT_FALSE(motionBringsInto(fp, Pose2{}, 0.0, 1.0, std::nan(""), touching, 0.03));
}

// The replacement's order: straight on at max(u, min(creep, wanted)) when that is safe, else the
// turn alone, else zero. A return 0.04 m ahead of the front (0.25, 0): driving on reaches it
// (0.09 m in 0.3 s), and a turn in place brings the front edge closer too (0.25 cos 0.3 = 0.239:
// 0.029 m from the front), so (0.3, 1) becomes zero; with the return behind the rear instead,
// the turn becomes a creep straight on.
TEST(FootprintGuard, ReplacesByStraightOnThenTheTurnThenZero) {
  const Shape fp = RobotGeometry{}.footprint;
  bool held = false;
  Command c = footprintGuard(fp, Pose2{}, Command{0.3, 1.0}, 0.5, false, 0.3, {Vec2(0.25, 0.0)},
                             0.03, 0.1, held);
  EXPECT_TRUE(held);
  EXPECT_EQ(c.u, 0.0);
  EXPECT_EQ(c.omega, 0.0);
  c = footprintGuard(fp, Pose2{}, Command{0.0, 1.0}, 0.5, false, 0.3, {Vec2(-0.351, 0.15)}, 0.03,
                     0.1, held);
  EXPECT_TRUE(held);
  EXPECT_DOUBLE_EQ(c.u, 0.1);  // the creep (the law wanted 0.5)
  EXPECT_EQ(c.omega, 0.0);
  c = footprintGuard(fp, Pose2{}, Command{0.0, 1.0}, 0.05, false, 0.3, {Vec2(-0.351, 0.15)}, 0.03,
                     0.1, held);
  EXPECT_DOUBLE_EQ(c.u, 0.05);  // ... at most what it wanted
  c = footprintGuard(fp, Pose2{}, Command{0.0, 1.0}, 0.5, true, 0.3, {Vec2(-0.351, 0.15)}, 0.03,
                     0.1, held);
  EXPECT_EQ(c.u, 0.0);  // the stop zone holds the front: no creep
  EXPECT_EQ(c.omega, 0.0);
  c = footprintGuard(fp, Pose2{}, Command{0.0, -1.0}, 0.5, false, 0.3, {Vec2(-0.351, 0.15)}, 0.03,
                     0.1, held);
  EXPECT_FALSE(held);  // the other way round is safe: unchanged
  EXPECT_EQ(c.omega, -1.0);
}
