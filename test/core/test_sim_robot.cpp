// The simulated robot: RosAria's watchdog, collisions (touching, grazing, missed, at fault or
// not), odometry drift, acceleration limits — on the core alone.
#include <gtest/gtest.h>

#include <cmath>

#include "pioneer_tracking/sim/simulator.hpp"

using namespace pioneer_tracking;

namespace {

SimRobot makeRobot(const Pose2& at, SimRobotParams p = {}) {
  return SimRobot("r", ModelParams{Theta::nominal(), 0.2}, p, RobotGeometry{}, at);
}

// Drives `r` with command `c` (re-sent every step at time t) for `steps` steps of 0.1 s.
void drive(SimRobot& r, double& t, const Command& c, int steps, const std::vector<Shape>& shapes,
           std::vector<Collision>& col, bool send = true) {
  const std::vector<std::string> names(shapes.size(), "obstacle");
  for (int i = 0; i < steps; ++i) {
    if (send) r.command(c, t);
    r.step(t, 0.1, shapes, names, col);
    t += 0.1;
  }
}

}  // namespace

// RosAria's watchdog: 0.6 s after the last command the set-point is zero (and not before).
TEST(SimRobot, WatchdogZeroesTheSetpoint) {
  SimRobot r = makeRobot({});
  std::vector<Collision> col;
  double t = 0.0;
  drive(r, t, Command{0.3, 0.1}, 10, {}, col);  // last command at t = 0.9
  EXPECT_FALSE(r.watchdogTripped(1.5 - 1e-6));
  EXPECT_TRUE(r.watchdogTripped(1.5 + 1e-6));
  drive(r, t, Command{}, 5, {}, col, false);  // t = 1.0 .. 1.4: still driving
  EXPECT_EQ(r.setpoint().u, 0.3);
  drive(r, t, Command{}, 2, {}, col, false);  // t = 1.5, 1.6: the watchdog acts
  EXPECT_EQ(r.setpoint().u, 0.0);
  drive(r, t, Command{}, 10, {}, col, false);
  EXPECT_LT(std::abs(r.trueState().u), 0.01);
  EXPECT_LT(std::abs(r.trueState().omega), 0.01);
}

TEST(SimRobot, NonFiniteCommandsAreIgnoredAndCounted) {
  SimRobot r = makeRobot({});
  EXPECT_TRUE(r.command(Command{0.2, 0.0}, 0.0));
  EXPECT_FALSE(r.command(Command{NAN, 0.0}, 0.1));
  EXPECT_FALSE(r.command(Command{0.1, INFINITY}, 0.2));
  EXPECT_EQ(r.rejectedCommands(), 2u);
  std::vector<Collision> col;
  r.step(0.2, 0.1, {}, {}, col);
  EXPECT_EQ(r.setpoint().u, 0.2);  // the last valid command
  EXPECT_TRUE(r.trueState().isFinite());
}

// Driving straight at a wall: the bumper stops the robot at the wall, once-recorded, at fault.
TEST(SimRobot, DrivingIntoAWallIsACollisionAtFault) {
  SimRobot r = makeRobot({0.0, 0.0, 0.0});
  const std::vector<Shape> wall = {Shape::segment(Vec2(1.0, -2.0), Vec2(1.0, 2.0))};
  std::vector<Collision> col;
  double t = 0.0;
  drive(r, t, Command{0.4, 0.0}, 50, wall, col);
  ASSERT_EQ(col.size(), 1u);  // one contact, however long it pushes
  EXPECT_TRUE(col[0].robot_at_fault);
  EXPECT_GT(col[0].closing_speed, 0.05);
  EXPECT_NEAR(col[0].position.x(), 1.0, 1e-9);
  EXPECT_EQ(col[0].obstacle, "obstacle");
  // Stopped at the wall: the front (0.210 m ahead of the axle) is within one sub-step of it.
  const double front = r.truePose().x + 0.210;
  EXPECT_LE(front, 1.0 + 1e-9);
  EXPECT_GT(front, 1.0 - 0.02);
  EXPECT_TRUE(r.inContact());
}

// Grazing: a wall beside the path at exactly the footprint's half width, starting 1 m ahead,
// is touched (touching counts: the front corner meets its end); 1 cm further out it is missed.
TEST(SimRobot, TouchingGrazingAndMissing) {
  for (const auto& [offset, expect_hit] :
       {std::pair<double, bool>{0.2125, true}, {0.2225, false}, {0.1, true}}) {
    SimRobot r = makeRobot({0.0, 0.0, 0.0});
    const std::vector<Shape> wall = {Shape::segment(Vec2(1.0, offset), Vec2(3.0, offset))};
    std::vector<Collision> col;
    double t = 0.0;
    drive(r, t, Command{0.3, 0.0}, 40, wall, col);
    EXPECT_EQ(!col.empty(), expect_hit) << "offset " << offset;
    if (expect_hit) {
      EXPECT_TRUE(col[0].robot_at_fault) << "offset " << offset;  // it drove into the wall's end
      EXPECT_NEAR(col[0].position.x(), 1.0, 1e-9);
      EXPECT_LT(r.truePose().x + 0.210, 1.0 + 1e-9);  // stopped at it
    } else {
      EXPECT_GT(r.truePose().x, 1.0);  // drove past
    }
  }
}

// A wall already touching the robot at rest (it "came onto" it): contact recorded, not the
// robot's fault, and the robot can drive along it.
TEST(SimRobot, ExistingContactDoesNotBlockDrivingAway) {
  SimRobot r = makeRobot({0.0, 0.0, 0.0});
  const std::vector<Shape> wall = {Shape::segment(Vec2(-1.0, 0.15), Vec2(3.0, 0.15))};
  std::vector<Collision> col;
  double t = 0.0;
  drive(r, t, Command{0.3, -0.3}, 10, wall, col);
  ASSERT_EQ(col.size(), 1u);
  EXPECT_FALSE(col[0].robot_at_fault);
  EXPECT_GT(r.truePose().x, 0.1);
}

// Hit while standing still by a moving obstacle: recorded, not the robot's fault.
TEST(SimRobot, HitWhileStoppedIsNotTheRobotsFault) {
  World w;
  Obstacle o;
  o.name = "walker";
  o.shape = Shape::circle(Vec2::Zero(), 0.25);
  o.moving = true;
  o.path.kind = MotionPath::Kind::kPingPong;
  o.path.points = {Vec2(-2.0, 0.0), Vec2(2.0, 0.0)};
  o.path.speed = 0.5;
  w.obstacles.push_back(o);
  Simulator sim(w, SimulatorParams{}, ProfileParams::ideal(), 1);
  sim.addRobot("r", ModelParams{}, SimRobotParams{}, RobotGeometry{}, LaserParams{},
               State{0.2, 0.0, 0.0, 0.0, 0.0});  // base at the origin, on the walker's line
  for (int k = 0; k < 100; ++k) sim.step();
  ASSERT_FALSE(sim.collisions().empty());
  EXPECT_EQ(sim.collisions()[0].obstacle, "walker");
  EXPECT_FALSE(sim.collisions()[0].robot_at_fault);
  EXPECT_LT(std::abs(sim.collisions()[0].closing_speed), 0.05);
}

TEST(SimRobot, OdometryDriftLeavesGroundTruthAlone) {
  SimRobotParams p;
  p.odom_scale_error = 0.02;
  p.odom_heading_drift = 0.01;
  SimRobot r = makeRobot({}, p);
  std::vector<Collision> col;
  double t = 0.0;
  drive(r, t, Command{0.4, 0.0}, 50, {}, col);
  const double travelled = r.truePose().x;
  EXPECT_GT(travelled, 1.5);
  EXPECT_NEAR(r.truePose().y, 0.0, 1e-12);
  EXPECT_NEAR(r.truePose().yaw, 0.0, 1e-12);
  EXPECT_GT(r.odomPose().yaw, 0.005);  // ≈ 0.01 rad/m × 2 m
  const double odom_dist = std::hypot(r.odomPose().x, r.odomPose().y);
  EXPECT_NEAR(odom_dist / travelled, 1.02, 2e-3);
}

TEST(SimRobot, AccelerationLimitsSlewTheSetpoint) {
  SimRobotParams p;
  p.accel_limits = true;
  SimRobot r = makeRobot({}, p);
  std::vector<Collision> col;
  double t = 0.0;
  drive(r, t, Command{0.6, 0.0}, 1, {}, col);
  EXPECT_NEAR(r.setpoint().u, 0.3 * 0.1, 1e-12);  // trans_accel 0.3 m/s² for 0.1 s
  drive(r, t, Command{0.6, 0.0}, 30, {}, col);
  EXPECT_NEAR(r.setpoint().u, 0.6, 1e-12);
  drive(r, t, Command{0.0, 0.0}, 1, {}, col);
  EXPECT_NEAR(r.setpoint().u, 0.6 - 0.6 * 0.1, 1e-12);  // trans_decel 0.6 m/s²
}

// The driver model: the velocity is the set-point ramped at the loop's limits — no lag once the
// ramp has arrived — and the controlled point moves by the ramp's exact area (trapezoids are
// exact for linear ramps).
TEST(SimRobot, DriverLoopVelocityFollowsTheRampedSetpoint) {
  SimRobot r = makeRobot({});
  r.setDriverLoop(DriverLoop{2.5, 2.0, 5.0, 5.0});
  std::vector<Collision> col;
  double t = 0.0;
  drive(r, t, Command{0.5, 0.0}, 1, {}, col);
  EXPECT_NEAR(r.trueState().u, 0.25, 1e-12);  // 2.5 m/s² for 0.1 s
  drive(r, t, Command{0.5, 0.0}, 2, {}, col);
  EXPECT_NEAR(r.trueState().u, 0.5, 1e-12);  // arrived after 0.2 s, and stays: no lag
  // Distance: the ramp's triangle (0.5 × 0.2 / 2) and 0.1 s at 0.5 m/s.
  EXPECT_NEAR(r.truePose().x, 0.1, 1e-12);
  drive(r, t, Command{0.1, 0.0}, 1, {}, col);
  EXPECT_NEAR(r.trueState().u, 0.3, 1e-12);  // slowing down at 2.0 m/s²
  drive(r, t, Command{0.1, 0.6}, 1, {}, col);
  EXPECT_NEAR(r.trueState().u, 0.1, 1e-12);
  EXPECT_NEAR(r.trueState().omega, 0.5, 1e-12);  // 5 rad/s² for 0.1 s
  // Back to eq. (1): the velocity lags the set-point again.
  r.setDriverLoop(std::nullopt);
  drive(r, t, Command{0.5, 0.0}, 1, {}, col);
  EXPECT_GT(r.trueState().u, 0.1);
  EXPECT_LT(r.trueState().u, 0.3);
}

// The driver profile's pipeline: commands reach the robot three samples later, in whole mm/s and
// whole degrees per second; odometry in 0.5 mm, 0.5 mm/s and whole degrees per second.
TEST(Simulator, DriverProfileQuantisesAndDelays) {
  ProfileParams prof = ProfileParams::driver();
  prof.position_noise = prof.velocity_noise = prof.angular_velocity_noise = 0.0;
  Simulator sim(World{}, SimulatorParams{}, prof, 1);
  sim.addRobot("r", ModelParams{Theta::nominal(), 0.2}, SimRobotParams{}, RobotGeometry{},
               LaserParams{}, State{});
  ASSERT_TRUE(sim.robot(0).driverLoop().has_value());
  for (int k = 0; k < 8; ++k) {
    sim.command(0, Command{0.12345, 0.1});
    sim.step();
    if (k == 2) {
      EXPECT_EQ(sim.robot(0).setpoint().u, 0.0) << "acted before three samples";
    }
  }
  EXPECT_DOUBLE_EQ(sim.robot(0).setpoint().u, 0.123);
  EXPECT_DOUBLE_EQ(sim.robot(0).setpoint().omega, 6.0 * M_PI / 180.0);  // 5.73 deg/s -> 6
  const Measurement m = sim.measure(0);
  auto onGrid = [](double v, double step) { return std::abs(v / step - std::round(v / step)); };
  EXPECT_LT(onGrid(m.odom_base.x, 0.0005), 1e-6);
  EXPECT_LT(onGrid(m.odom_base.y, 0.0005), 1e-6);
  EXPECT_LT(onGrid(m.measured.u, 0.0005), 1e-6);
  EXPECT_LT(onGrid(m.measured.omega, M_PI / 180.0), 1e-6);
  EXPECT_NEAR(m.measured.psi, m.odom_base.yaw, 1e-12);  // the same heading
}

TEST(SimRobot, InvalidParametersRejected) {
  SimRobotParams p;
  p.watchdog_timeout = 0.0;
  EXPECT_THROW(makeRobot({}, p), InvalidParameter);
  p = SimRobotParams{};
  p.substeps = 0;
  EXPECT_THROW(makeRobot({}, p), InvalidParameter);
}
