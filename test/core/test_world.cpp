// Moving obstacles' paths, the world's shapes over time, assumption A3, and the simulator core's
// latency, reset and teleport.
#include <gtest/gtest.h>

#include <cmath>

#include "pioneer_tracking/sim/simulator.hpp"

using namespace pioneer_tracking;

TEST(MotionPath, PingPongIsSmoothWithPeakSpeed) {
  MotionPath m;
  m.kind = MotionPath::Kind::kPingPong;
  m.points = {Vec2(0, 0), Vec2(4, 0)};
  m.speed = 0.5;
  EXPECT_EQ(m.problem(), "");
  EXPECT_NEAR((m.at(0.0).position() - Vec2(0, 0)).norm(), 0.0, 1e-12);
  const double period = M_PI * 4.0 / 0.5;  // π L / v
  EXPECT_NEAR((m.at(period / 2).position() - Vec2(4, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((m.at(period).position() - Vec2(0, 0)).norm(), 0.0, 1e-9);
  double vmax = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const double t = period * i / 1000.0;
    vmax = std::max(vmax, m.velocity(t).norm());
    // velocity is the derivative of position
    const Vec2 fd = (m.at(t + 1e-6).position() - m.at(t - 1e-6).position()) / 2e-6;
    EXPECT_NEAR((fd - m.velocity(t)).norm(), 0.0, 1e-6) << t;
  }
  EXPECT_NEAR(vmax, 0.5, 1e-3);
}

TEST(MotionPath, CircleAndLoop) {
  MotionPath c;
  c.kind = MotionPath::Kind::kCircle;
  c.center = Vec2(1, 1);
  c.radius = 2.0;
  c.speed = 0.4;
  EXPECT_NEAR((c.at(0.0).position() - Vec2(3, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(c.velocity(3.0).norm(), 0.4, 1e-12);
  EXPECT_NEAR((c.at(2 * M_PI * 2.0 / 0.4).position() - Vec2(3, 1)).norm(), 0.0, 1e-9);
  MotionPath l;
  l.kind = MotionPath::Kind::kLoop;
  l.points = {Vec2(0, 0), Vec2(2, 0), Vec2(2, 2), Vec2(0, 2)};
  l.speed = 1.0;
  EXPECT_NEAR(l.length(), 8.0, 1e-12);
  EXPECT_NEAR((l.at(3.0).position() - Vec2(2, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((l.at(8.5).position() - Vec2(0.5, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(l.at(3.0).yaw, M_PI / 2, 1e-12);
  MotionPath bad = l;
  bad.points = {Vec2(0, 0)};
  EXPECT_NE(bad.problem(), "");
  bad = c;
  bad.speed = 0.0;
  EXPECT_NE(bad.problem(), "");
}

TEST(World, MovingFootprintTurnsWithItsPathAndA3Warns) {
  World w;
  Obstacle o;
  o.name = "pioneer_2";
  o.shape = Shape::box(Vec2::Zero(), 0.5, 0.4);
  o.moving = true;
  o.path.kind = MotionPath::Kind::kCircle;
  o.path.radius = 2.0;
  o.path.speed = 0.5;
  w.obstacles.push_back(o);
  std::vector<Shape> s;
  w.shapesAt(0.0, s);
  ASSERT_EQ(s.size(), 1u);
  // At t = 0 the box sits at (2, 0) heading +y: its long side runs along y.
  double minx = 1e9, maxx = -1e9, miny = 1e9, maxy = -1e9;
  for (const auto& p : s[0].points) {
    minx = std::min(minx, p.x());
    maxx = std::max(maxx, p.x());
    miny = std::min(miny, p.y());
    maxy = std::max(maxy, p.y());
  }
  EXPECT_NEAR(maxx - minx, 0.4, 1e-9);
  EXPECT_NEAR(maxy - miny, 0.5, 1e-9);
  EXPECT_EQ(w.checkAssumptionA3(0.6).size(), 1u);  // 0.5 > 0.8 · 0.6
  EXPECT_TRUE(w.checkAssumptionA3(0.7).empty());
  EXPECT_DOUBLE_EQ(w.maxObstacleSpeed(), 0.5);
}

// The simulator core: latency delays commands by whole periods; reset repeats a run exactly.
TEST(Simulator, LatencyResetAndTeleport) {
  ProfileParams lab = ProfileParams::lab();
  Simulator sim(World{}, SimulatorParams{}, lab, 5);
  sim.addRobot("r", ModelParams{}, SimRobotParams{}, RobotGeometry{}, LaserParams{}, State{});
  sim.command(0, Command{0.3, 0.0});
  sim.step();  // t 0 -> 0.1: the command is still in the latency queue
  EXPECT_EQ(sim.robot(0).setpoint().u, 0.0);
  sim.command(0, Command{0.3, 0.0});
  sim.step();  // the first command acts now
  EXPECT_EQ(sim.robot(0).setpoint().u, 0.3);
  std::vector<State> first;
  sim.reset();
  for (int k = 0; k < 30; ++k) {
    first.push_back(sim.measure(0).measured);
    sim.command(0, Command{0.3, 0.2});
    sim.step();
  }
  sim.reset();
  for (int k = 0; k < 30; ++k) {
    const State m = sim.measure(0).measured;
    EXPECT_EQ(m.x, first[k].x);
    EXPECT_EQ(m.psi, first[k].psi);
    sim.command(0, Command{0.3, 0.2});
    sim.step();
  }
  EXPECT_TRUE(sim.setRobotPose(0, Pose2{1.0, 2.0, 0.5}));
  EXPECT_NEAR(sim.robot(0).truePose().x, 1.0, 1e-12);
  EXPECT_EQ(sim.robot(0).trueState().u, 0.0);
  EXPECT_FALSE(sim.setRobotPose(3, Pose2{}));
  EXPECT_EQ(sim.findRobot("r"), 0);
  EXPECT_EQ(sim.findRobot("x"), -1);
}

TEST(Simulator, ObstacleTeleportAndRobotsSeeEachOther) {
  World w;
  Obstacle o;
  o.name = "pillar";
  o.shape = Shape::circle(Vec2(5, 5), 0.2);
  w.obstacles.push_back(o);
  Simulator sim(w, SimulatorParams{}, ProfileParams::ideal(), 0);
  sim.addRobot("a", ModelParams{}, SimRobotParams{}, RobotGeometry{}, LaserParams{}, State{});
  sim.addRobot("b", ModelParams{}, SimRobotParams{}, RobotGeometry{}, LaserParams{},
               State{2.2, 0.0, M_PI, 0.0, 0.0});  // b's axle at (2.4, 0), facing a
  EXPECT_TRUE(sim.setObstaclePose("pillar", Pose2{1.0, 3.0, 0.0}));
  EXPECT_NEAR(sim.world().obstacles[0].shape.center.x(), 1.0, 1e-12);
  EXPECT_FALSE(sim.setObstaclePose("nothing", Pose2{}));
  // a's axle is at (−0.2, 0) (its controlled point at the origin), its laser 0.02 m ahead of it;
  // b faces a, so b's front (0.210 m ahead of its axle) is at 2.4 − 0.210 = 2.19 m.
  std::vector<double> r;
  sim.scanExact(0, r);
  EXPECT_NEAR(r[90], 2.19 - (-0.2 + 0.02), 1e-9);
}
