// The avoidance baselines (local_planners.hpp): Khatib's potential field on hand-checked
// configurations, the dynamic window's admissibility (never an arc through a return), finite and
// limited commands over random scans, parameters rejected by name, and both in the closed loop
// round a box on a straight line.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pioneer_tracking/core/local_planners.hpp"
#include "pioneer_tracking/sim/closed_loop.hpp"
#include "scan_fixtures.hpp"

using namespace pioneer_tracking;

namespace {

ObstacleSet pointsAt(const std::vector<Vec2>& pts) {
  ObstacleSet s;
  for (std::size_t i = 0; i < pts.size(); ++i) s.push(pts[i], 0, 0, 0.0);
  return s;
}

PlannerInput inputAt(const State& x, const Vec2& ref, const Vec2& vref, const ObstacleSet* obs) {
  PlannerInput in;
  in.x = x;
  in.reference = ref;
  in.reference_velocity = vref;
  in.goal = ref + 1.7 * vref;
  in.obstacles = obs;
  return in;
}

// Random clutter: 3-12 boxes and circles within 3 m ahead of a robot at a random pose, scanned by
// the LMS200 from the robot's laser (noisy), as obstacles in odom.
struct RandomScene {
  State x;
  ObstacleSet obstacles;
  std::vector<Shape> shapes;
};
RandomScene randomScene(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  RandomScene s;
  s.x = State{4.0 * U(rng) - 2.0, 4.0 * U(rng) - 2.0, 2.0 * M_PI * U(rng), 0.6 * U(rng),
              2.0 * U(rng) - 1.0};
  const Pose2 axle{s.x.x - 0.2 * std::cos(s.x.psi), s.x.y - 0.2 * std::sin(s.x.psi), s.x.psi};
  const int n = 3 + static_cast<int>(10 * U(rng));
  for (int i = 0; i < n; ++i) {
    const double r = 0.45 + 2.5 * U(rng), b = (U(rng) - 0.5) * M_PI;
    const Vec2 c(s.x.x + r * std::cos(s.x.psi + b), s.x.y + r * std::sin(s.x.psi + b));
    s.shapes.push_back(U(rng) < 0.5
                           ? Shape::circle(c, 0.05 + 0.25 * U(rng))
                           : Shape::box(c, 0.1 + 0.5 * U(rng), 0.1 + 0.5 * U(rng), M_PI * U(rng)));
  }
  const Pose2 laser = axle.compose(RobotGeometry{}.laser_mount);
  NoiseSource noise(rng());
  const ScanInput scan = test::lms200Scan(s.shapes, laser, &noise);
  s.obstacles = test::obstaclesOf(scan, laser);
  return s;
}

}  // namespace

TEST(PotentialField, RepulsionIsKhatibsOnOneReturn) {
  PotentialFieldParams p;
  p.eta = 0.01;
  p.rho0 = 0.5;
  p.max_repulsion = 100.0;
  const PotentialField pf(p);
  const ObstacleSet obs = pointsAt({Vec2(0.3, 0.0)});
  // Reference on the robot, at rest: no attraction; the only force is the return's, pointing away.
  const PlannerDecision d = pf.decide(inputAt(State{}, Vec2::Zero(), Vec2::Zero(), &obs));
  const double mag = 0.01 * (1.0 / 0.3 - 1.0 / 0.5) / (0.3 * 0.3);  // 0.148148…
  EXPECT_NEAR(d.repulsion.x(), -mag, 1e-12);
  EXPECT_NEAR(d.repulsion.y(), 0.0, 1e-15);
  EXPECT_TRUE(d.engaged);
  EXPECT_NEAR(d.nearest, 0.3, 1e-12);
  // F points behind the robot: it turns in place (u = 0), at the limit (|e| = π, k_heading 3).
  EXPECT_EQ(d.command.u, 0.0);
  EXPECT_NEAR(std::abs(d.command.omega), 1.0472, 1e-12);
  // Beyond rho0 there is no repulsion at all.
  const ObstacleSet far = pointsAt({Vec2(0.51, 0.0)});
  const PlannerDecision e = pf.decide(inputAt(State{}, Vec2::Zero(), Vec2::Zero(), &far));
  EXPECT_EQ(e.repulsion.norm(), 0.0);
  EXPECT_FALSE(e.engaged);
}

TEST(PotentialField, AttractionWithFeedForwardAndTheHeadingController) {
  PotentialFieldParams p;
  p.k_att = 2.0;
  p.k_heading = 1.5;
  const PotentialField pf(p);
  // Reference 0.1 m ahead and 0.1 m left, moving at 0.3 m/s along x: F = 2 (0.1, 0.1) + (0.3, 0).
  const PlannerDecision d = pf.decide(inputAt(State{}, Vec2(0.1, 0.1), Vec2(0.3, 0.0), nullptr));
  EXPECT_NEAR(d.force.x(), 0.5, 1e-12);
  EXPECT_NEAR(d.force.y(), 0.2, 1e-12);
  const double e = std::atan2(0.2, 0.5);
  EXPECT_NEAR(d.command.u, std::hypot(0.5, 0.2) * std::cos(e), 1e-12);
  EXPECT_NEAR(d.command.omega, 1.5 * e, 1e-12);
  EXPECT_FALSE(d.engaged);
}

// The known local minimum (Koren & Borenstein 1991): returns symmetric about the way to the
// reference give no side force, so the field cannot steer round them; where the repulsion
// balances the attraction the robot stands still.
TEST(PotentialField, SymmetricObstacleDeadAheadIsALocalMinimum) {
  PotentialFieldParams p;
  p.eta = 0.01;
  p.rho0 = 0.5;
  p.k_att = 1.0;
  p.feedforward = 0.0;
  p.max_repulsion = 100.0;
  const PotentialField pf(p);
  const ObstacleSet obs = pointsAt({Vec2(0.3, 0.1), Vec2(0.3, -0.1)});
  const PlannerDecision d = pf.decide(inputAt(State{}, Vec2(1.0, 0.0), Vec2::Zero(), &obs));
  EXPECT_EQ(d.repulsion.y(), 0.0);
  EXPECT_EQ(d.command.omega, 0.0);  // no turn toward either side
  // Balance: the reference at the distance where k_att·x_ref = |F_rep| → F = 0, u = 0.
  const double rho = std::hypot(0.3, 0.1);
  const double rep = 2.0 * 0.01 * (1.0 / rho - 1.0 / 0.5) / (rho * rho) * (0.3 / rho);
  const PlannerDecision b = pf.decide(inputAt(State{}, Vec2(rep, 0.0), Vec2::Zero(), &obs));
  EXPECT_NEAR(b.force.norm(), 0.0, 1e-12);
  EXPECT_NEAR(b.command.u, 0.0, 1e-12);
}

TEST(Dwa, ArcPoseIsTheExactConstantVelocityArc) {
  const Pose2 s{1.0, 2.0, 0.3};
  const Pose2 e = DynamicWindow::arcPose(s, 0.4, 0.5, 1.7);
  // Numerical integration of the unicycle as an independent check.
  Pose2 q = s;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double h = 1.7 / n, th = q.yaw + 0.5 * 0.5 * h;
    q.x += 0.4 * h * std::cos(th);
    q.y += 0.4 * h * std::sin(th);
    q.yaw += 0.5 * h;
  }
  EXPECT_NEAR(e.x, q.x, 1e-9);
  EXPECT_NEAR(e.y, q.y, 1e-9);
  EXPECT_NEAR(e.yaw, q.yaw, 1e-12);
  const Pose2 st = DynamicWindow::arcPose(s, 0.4, 0.0, 1.0);
  EXPECT_NEAR(st.x, 1.0 + 0.4 * std::cos(0.3), 1e-12);
}

// The clearance DWA computes equals the geometry library's footprint-to-point distance.
TEST(Dwa, FootprintClearanceMatchesTheGeometry) {
  const RobotGeometry g;
  const DynamicWindow dwa(DwaParams{}, g);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> U(-1.5, 1.5);
  for (int i = 0; i < 200; ++i) {
    const Pose2 axle{U(rng), U(rng), 2.0 * U(rng)};
    const Vec2 q(U(rng), U(rng));
    const double want = distanceToPoint(g.footprint.transformed(axle), q);
    EXPECT_NEAR(dwa.footprintClearance(axle, {q}), want, 1e-9) << i;
  }
}

// Over random cluttered scans: the chosen arc never comes within the margin of a return (checked
// with the geometry library's footprint at every sampled pose), the command lies in the dynamic
// window and the limits, and with nothing admissible it stops.
TEST(Dwa, NeverPicksAnArcThatHitsAReturnAndStaysInTheWindow) {
  const RobotGeometry g;
  DwaParams p;
  DynamicWindow dwa(p, g);
  std::mt19937_64 rng(11);
  int stops = 0, chosen = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const RandomScene sc = randomScene(rng);
    PlannerInput in =
        inputAt(sc.x, sc.x.position() + Vec2(0.5, 0.2), Vec2(0.3, 0.0), &sc.obstacles);
    const PlannerDecision d = dwa.decide(in);
    ASSERT_TRUE(d.command.isFinite());
    EXPECT_GE(d.command.u, 0.0);
    EXPECT_LE(d.command.u, in.u_max);
    EXPECT_LE(std::abs(d.command.omega), in.omega_max);
    if (d.admissible == 0) {
      EXPECT_EQ(d.command.u, 0.0);
      EXPECT_EQ(d.command.omega, 0.0);
      ++stops;
      continue;
    }
    ++chosen;
    const double u0 = std::clamp(sc.x.u, 0.0, in.u_max);
    const double w0 = std::clamp(sc.x.omega, -in.omega_max, in.omega_max);
    EXPECT_LE(std::abs(d.command.u - u0), p.accel_linear * in.period + 1e-12);
    EXPECT_LE(std::abs(d.command.omega - w0), p.accel_angular * in.period + 1e-12);
    const Pose2 axle{sc.x.x - 0.2 * std::cos(sc.x.psi), sc.x.y - 0.2 * std::sin(sc.x.psi),
                     sc.x.psi};
    double now = kInf, along = kInf;
    for (const Vec2& q : sc.obstacles.points)
      now = std::min(now, distanceToPoint(g.footprint.transformed(axle), q));
    for (int k = 1; k <= 17; ++k) {
      const Pose2 pk = DynamicWindow::arcPose(axle, d.command.u, d.command.omega, 0.1 * k);
      for (const Vec2& q : sc.obstacles.points)
        along = std::min(along, distanceToPoint(g.footprint.transformed(pk), q));
    }
    // Admissible: clear by the margin, or (already within it) never closer than now.
    EXPECT_TRUE(along > p.margin - 1e-9 || (now <= p.margin && along >= now - 1e-9))
        << trial << ": clearance along the arc " << along << ", now " << now;
  }
  EXPECT_GT(chosen, 200);
  RecordProperty("stops", stops);
}

TEST(PotentialField, FiniteAndLimitedOverRandomScans) {
  const PotentialField pf(PotentialFieldParams{});
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 300; ++trial) {
    const RandomScene sc = randomScene(rng);
    const PlannerInput in =
        inputAt(sc.x, sc.x.position() + Vec2(0.5, -0.3), Vec2(0.0, 0.4), &sc.obstacles);
    const PlannerDecision d = pf.decide(in);
    ASSERT_TRUE(d.command.isFinite());
    EXPECT_GE(d.command.u, 0.0);
    EXPECT_LE(d.command.u, in.u_max);
    EXPECT_LE(std::abs(d.command.omega), in.omega_max);
    EXPECT_LE(d.repulsion.norm(), PotentialFieldParams{}.max_repulsion + 1e-12);
  }
  // Non-finite input: a stop, never a NaN.
  State bad;
  bad.x = std::nan("");
  EXPECT_EQ(pf.decide(inputAt(bad, Vec2::Zero(), Vec2::Zero(), nullptr)).command.u, 0.0);
}

TEST(Dwa, NonFiniteInputStops) {
  DynamicWindow dwa(DwaParams{}, RobotGeometry{});
  PlannerInput in = inputAt(State{}, Vec2(std::nan(""), 0.0), Vec2::Zero(), nullptr);
  const PlannerDecision d = dwa.decide(in);
  EXPECT_EQ(d.command.u, 0.0);
  EXPECT_EQ(d.command.omega, 0.0);
}

TEST(LocalPlanners, InvalidParametersAreRejectedByName) {
  auto names = [](const ParamErrors& e) {
    std::string s;
    for (const auto& x : e) s += x.name + ";";
    return s;
  };
  ForceFieldParams p;
  EXPECT_TRUE(p.validate().empty());
  p.dwa.v_samples = 0;
  p.potential_field.rho0 = -1.0;
  p.dwa.w_goal = std::nan("");
  EXPECT_EQ(names(p.validate()), "potential_field/rho0;dwa/v_samples;dwa/w_goal;");
  ForceFieldParams q;
  q.method = static_cast<AvoidanceMethod>(7);
  const ParamErrors e = q.validate();
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].name, "method");
  EXPECT_EQ(e[0].allowed, "force_field, potential_field, dwa");
  ForceFieldParams r;
  r.dwa.horizon = 0.5;
  r.dwa.step = 0.8;  // in its own range, but longer than the horizon
  EXPECT_EQ(names(r.validate()), "dwa/step;");
  EXPECT_THROW(DynamicWindow(r.dwa, RobotGeometry{}), InvalidParameter);
  PotentialFieldParams bad;
  bad.k_heading = 0.0;
  EXPECT_THROW(PotentialField{bad}, InvalidParameter);
}

namespace {
ClosedLoopResult boxOnTheLine(AvoidanceMethod m, double box_y) {
  LineSpec ls;
  ls.start = Vec2(0.0, 0.0);
  ls.end = Vec2(8.0, 0.0);
  ls.speed = 0.3;
  static TrajectoryPtr tr;
  tr = makeLine(ls);
  ClosedLoopConfig c;
  c.laser = true;
  c.duration = tr->duration() + 20.0;
  c.profile = ProfileParams::lab();
  c.seed = 3;
  c.avoidance.method = m;
  c.world.obstacles.push_back({"box", Shape::box(Vec2(3.0, box_y), 0.4, 0.4), false, {}});
  LinearAlgebraController ctl(ControllerParams::defaults());
  return runClosedLoop(*tr, ctl, c);
}
void expectAvoidedAndBack(const ClosedLoopResult& r, const char* what) {
  EXPECT_TRUE(r.collisions.empty()) << what;
  EXPECT_GT(r.min_clearance, 0.02) << what;
  double max_lateral = 0.0, excluded = 0.0;
  for (const auto& s : r.log) {
    max_lateral = std::max(max_lateral, std::abs(s.state.y));
    excluded += s.avoidance.excluded ? 0.1 : 0.0;
    EXPECT_TRUE(s.output.command.isFinite());
    EXPECT_LE(s.output.command.u, 0.6 + 1e-12);
    EXPECT_GE(s.output.command.u, 0.0);
    EXPECT_LE(std::abs(s.output.command.omega), 1.0472 + 1e-9);
  }
  EXPECT_GT(max_lateral, 0.3) << what;  // it went round the box (0.2 m half-width, 0.21 robot)
  EXPECT_GT(excluded, 0.5) << what;     // and said so (Remark 6)
  // Back near the path: the last 5 s of the trajectory within 5 cm of the line, and the end
  // reached.
  for (const auto& s : r.log) {
    if (s.t > 21.7 && s.t < 26.7) {
      EXPECT_LT(std::abs(s.state.y), 0.05) << what << " t " << s.t;
    }
  }
  EXPECT_LT((r.log.back().state.position() - Vec2(8.0, 0.0)).norm(), 0.25) << what;
}
}  // namespace

TEST(LocalPlannersLoop, DwaAvoidsABoxDeadAheadAndReturnsToTheLine) {
  const ClosedLoopResult r = boxOnTheLine(AvoidanceMethod::kDwa, 0.0);
  expectAvoidedAndBack(r, "dwa");
  RecordProperty("min_clearance_m", std::to_string(r.min_clearance));
}

TEST(LocalPlannersLoop, PotentialFieldAvoidsABoxDeadAheadAndReturnsToTheLine) {
  const ClosedLoopResult r = boxOnTheLine(AvoidanceMethod::kPotentialField, 0.0);
  expectAvoidedAndBack(r, "potential_field");
  RecordProperty("min_clearance_m", std::to_string(r.min_clearance));
}
