// Google Benchmark of the simulated world: one 361-beam laser scan against a room of 4 walls,
// 3 boxes and 0 or 10 moving circles; and the simulator core stepping one robot with that laser
// at 10 Hz (real-time factor; the aim: >= 2000x, >= 2000x with 10 moving obstacles too).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "pioneer_tracking/sim/laser.hpp"
#include "pioneer_tracking/sim/simulator.hpp"

using namespace pioneer_tracking;

namespace {

constexpr int kStaticShapes = 7;  // 4 walls + 3 boxes, first in the shape list

// A 10 m × 8 m room with three boxes, and `circles` moving obstacles (people, other robots).
struct World {
  std::vector<Shape> shapes;

  explicit World(int circles) {
    const double hx = 5.0;
    const double hy = 4.0;
    shapes = {Shape::segment({-hx, -hy}, {hx, -hy}),  Shape::segment({hx, -hy}, {hx, hy}),
              Shape::segment({hx, hy}, {-hx, hy}),    Shape::segment({-hx, hy}, {-hx, -hy}),
              Shape::box({2.5, 2.0}, 0.8, 0.6, 0.3),  Shape::box({-3.0, -2.5}, 1.0, 1.0),
              Shape::box({-1.5, 2.8}, 0.5, 1.2, -0.4)};
    for (int k = 0; k < circles; ++k) shapes.push_back(Shape::circle(Vec2::Zero(), 0.25));
    move(0.0);
  }

  // Circle k walks its own ellipse across the room; t in seconds.
  void move(double t) {
    const int n = static_cast<int>(shapes.size()) - kStaticShapes;
    for (int k = 0; k < n; ++k) {
      const double phase = 0.7 * k + 0.3 * t * (1.0 + 0.1 * k);
      shapes[kStaticShapes + k].center = {3.8 * std::cos(phase), 2.8 * std::sin(1.3 * phase)};
    }
  }
};

// The laser on a 1.5 m circle about the room's centre, looking along its path.
Pose2 laserPose(double t) {
  const double a = 0.4 * t;
  return {1.5 * std::cos(a), 1.5 * std::sin(a), a + M_PI / 2.0};
}

LaserParams lms200(int beams) {
  LaserParams p;
  p.beams = beams;
  return p;
}

// Stand-in for one plant step (replaced by the dynamic model once the simulator exists).
void BM_Scan361(benchmark::State& st) {
  World world(static_cast<int>(st.range(0)));
  const LaserModel laser(lms200(361));
  NoiseSource noise(1);
  std::vector<double> ranges;
  // A ring of 64 instants, so the scan is not measured on one constant configuration.
  std::vector<std::vector<Shape>> worlds;
  std::vector<Pose2> poses;
  for (int k = 0; k < 64; ++k) {
    world.move(0.1 * k);
    worlds.push_back(world.shapes);
    poses.push_back(laserPose(0.1 * k));
  }
  size_t i = 0;
  for (auto _ : st) {
    laser.scan(poses[i], worlds[i], noise, ranges);
    benchmark::DoNotOptimize(ranges.data());
    benchmark::ClobberMemory();
    i = (i + 1) & 63;
  }
}
BENCHMARK(BM_Scan361)->Arg(0)->Arg(10)->ArgName("circles");

// The simulator core as the node and the runner drive it: one robot (RK4 plant, 10 sub-steps,
// collision checks) and a 361-beam LMS200 scanned every 0.1 s step, in a 10 × 8 m room with
// `range(0)` moving people; counter real_time_factor = simulated seconds per wall second.
void BM_SimulatorCore(benchmark::State& st) {
  pioneer_tracking::World w;
  const double walls[4][4] = {{-5, -4, 5, -4}, {5, -4, 5, 4}, {5, 4, -5, 4}, {-5, 4, -5, -4}};
  for (const auto& c : walls) {
    pioneer_tracking::Obstacle o;
    o.name = "wall";
    o.shape = pioneer_tracking::Shape::segment(pioneer_tracking::Vec2(c[0], c[1]),
                                               pioneer_tracking::Vec2(c[2], c[3]));
    w.obstacles.push_back(o);
  }
  for (int i = 0; i < 3; ++i) {
    pioneer_tracking::Obstacle o;
    o.name = "box";
    o.shape = pioneer_tracking::Shape::box(pioneer_tracking::Vec2(-3.0 + 3.0 * i, 2.5), 0.5, 0.5);
    w.obstacles.push_back(o);
  }
  for (int i = 0; i < st.range(0); ++i) {
    pioneer_tracking::Obstacle o;
    o.name = "person";
    o.shape = pioneer_tracking::Shape::circle(pioneer_tracking::Vec2::Zero(), 0.25);
    o.moving = true;
    o.path.kind = pioneer_tracking::MotionPath::Kind::kPingPong;
    o.path.points = {pioneer_tracking::Vec2(-4.0, -3.5 + 0.7 * i),
                     pioneer_tracking::Vec2(4.0, -3.5 + 0.7 * i)};
    o.path.speed = 0.3 + 0.02 * i;
    w.obstacles.push_back(o);
  }
  pioneer_tracking::LaserParams lp;
  lp.beams = 361;
  pioneer_tracking::Simulator sim(w, pioneer_tracking::SimulatorParams{},
                                  pioneer_tracking::ProfileParams::lab(), 1);
  sim.addRobot("r", pioneer_tracking::ModelParams{}, pioneer_tracking::SimRobotParams{},
               pioneer_tracking::RobotGeometry{}, lp, pioneer_tracking::State{});
  std::vector<double> ranges;
  double simulated = 0.0;
  for (auto _ : st) {
    for (int k = 0; k < 10; ++k) {  // one simulated second
      const pioneer_tracking::Measurement m = sim.measure(0);
      sim.scan(0, ranges);
      benchmark::DoNotOptimize(ranges.data());
      sim.command(0, pioneer_tracking::Command{0.2, 0.3 * std::sin(m.time)});
      sim.step();
    }
    simulated += 1.0;
  }
  st.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulatorCore)
    ->Arg(0)
    ->Arg(10)
    ->ArgName("moving")
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
