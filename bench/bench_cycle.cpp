// Google Benchmark of the tracker's whole control cycle as tracker_node runs it, on a realistic
// 361-beam scan (the LMS200's 0.5° mode): TrackerCore::onScan (scan validation, the stop zone, the
// scan kept for its pose) followed by TrackerCore::onOdometry (the scan placed in odom at its own
// stamp, clusters and segments, obstacle tracking, the memory of returns out of view, the force
// field, the controller and the limits). The aim: ≤ 5 µs median. The parts are measured
// separately too (on the same inputs), so the hot spot is visible.
//
// The inputs are recorded once, before timing, from a closed loop of the core's own simulator (the
// headless runner's loop, closed_loop.cpp): a 16 m × 3.6 m hall with walls, a box on the path, a
// box beside it, a pillar and a person crossing the path, the robot following a 12 m line at
// 0.4 m/s (lab profile, seed 3) and avoiding both the box and the person — 361 cycles of odometry
// and scans with the stamps alike, so tracking has history and the force field really acts.
// Every pass over the recording starts a fresh tracker core (outside the timed region).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "pioneer_tracking/core/tracker.hpp"
#include "pioneer_tracking/sim/simulator.hpp"

using namespace pioneer_tracking;

namespace {

// One cycle's inputs as tracker_node gets them, and what the parts need to be run on their own.
struct Cycle {
  ScanInput scan;
  OdometryInput odom;
  std::vector<Vec2> points_laser;  ///< checkScan's output
  Pose2 laser_in_odom;             ///< the laser at the scan's stamp
  ObstacleSet extracted;           ///< extractObstacles' output (before tracking and memory)
  ObstacleSet obstacles;           ///< the core's obstacles after the cycle (the field's input)
  double t = 0.0;                  ///< trajectory time
  State x;                         ///< controlled point, measured
  ReferencePair ref;               ///< x_ref(k), x_ref(k+1)
  Vec2 look = Vec2::Zero();        ///< the field's P_d
  ReferencePair tracked;           ///< what the controller tracked (the field's output)
};

struct Scene {
  ControllerParams controller = ControllerParams::defaults();  // tracker_node's
  TrackerParams tracker;
  ForceFieldParams avoidance;
  RobotGeometry geometry;
  LaserParams laser;
  TrajectoryPtr trajectory;
  std::vector<Cycle> cycles;
  int avoiding = 0;       ///< cycles with the force field avoiding or returning
  double clusters = 0.0;  ///< mean clusters per cycle
  double points = 0.0;    ///< mean returns used per cycle
  std::size_t beams = 0;  ///< beams per scan
  std::size_t collisions = 0;

  static Obstacle fixed(const char* name, const Shape& s) {
    Obstacle o;
    o.name = name;
    o.shape = s;
    return o;
  }

  Scene() {
    laser.beams = 361;
    LineSpec ls;
    ls.start = Vec2(0.0, 0.0);
    ls.end = Vec2(12.0, 0.0);
    ls.speed = 0.4;
    trajectory = makeLine(ls);
    World w;
    w.name = "hall";
    w.obstacles = {fixed("wall_south", Shape::segment({-2.0, -1.8}, {14.0, -1.8})),
                   fixed("wall_north", Shape::segment({14.0, 1.8}, {-2.0, 1.8})),
                   fixed("wall_east", Shape::segment({14.0, -1.8}, {14.0, 1.8})),
                   fixed("wall_west", Shape::segment({-2.0, 1.8}, {-2.0, -1.8})),
                   fixed("box_on_path", Shape::box({3.0, -0.05}, 0.4, 0.4)),
                   fixed("box_beside", Shape::box({6.0, 1.2}, 0.6, 0.4)),
                   fixed("pillar", Shape::circle({10.5, -1.0}, 0.15))};
    Obstacle person;
    person.name = "person";
    person.shape = Shape::circle(Vec2::Zero(), 0.2);
    person.moving = true;
    person.path.kind = MotionPath::Kind::kPingPong;
    person.path.points = {Vec2(8.0, -1.5), Vec2(8.0, 1.5)};
    person.path.speed = 0.3;
    person.path.phase = 1.5;
    w.obstacles.push_back(person);

    SimulatorParams sp;
    sp.period = controller.period;
    ModelParams plant;
    plant.theta = Theta::laser();
    Simulator sim(w, sp, ProfileParams::lab(), 3);
    sim.addRobot("robot", plant, SimRobotParams{}, geometry, laser, State{});
    TrackerCore core(controller, tracker, trajectory, geometry, avoidance);
    ScanInput scan_in = scanHeader(laser);  // header fields as float32, as tracker_node gets them
    std::vector<double> ranges;
    const double a = controller.model.a;
    for (int k = 0; k < 361; ++k) {
      Cycle c;
      const double t = k * controller.period;
      const Measurement m = sim.measure(0);
      sim.scan(0, ranges);
      scan_in.stamp = t;
      scan_in.ranges.assign(ranges.begin(), ranges.end());
      c.scan = scan_in;
      const Vec2 axle = axleFromControlledPoint(m.measured, a);
      c.odom.stamp = t;
      c.odom.x = axle.x();
      c.odom.y = axle.y();
      c.odom.qz = std::sin(0.5 * m.measured.psi);
      c.odom.qw = std::cos(0.5 * m.measured.psi);
      c.odom.u = m.measured.u;
      c.odom.omega = m.measured.omega;
      core.onScan(c.scan, geometry.laser_mount);
      const TrackerStep s = core.onOdometry(c.odom);
      sim.command(0, s.command);
      sim.step();
      // The parts' inputs, computed as the core computes them (tracker.cpp, force_field.cpp).
      checkScan(c.scan, c.points_laser);
      const double yaw = 2.0 * std::atan2(c.odom.qz, c.odom.qw);
      c.laser_in_odom = Pose2{c.odom.x, c.odom.y, yaw}.compose(geometry.laser_mount);
      extractObstacles(c.points_laser, c.scan.angle_increment, c.laser_in_odom, avoidance.obstacles,
                       c.extracted, c.scan.angle_min, c.scan.angle_max);
      c.extracted.stamp = t;
      c.extracted.seen.assign(c.extracted.points.size(), t);
      c.obstacles = core.obstacles();
      c.t = s.t_trajectory;
      c.x = State{s.point.x(), s.point.y(), yaw, c.odom.u, c.odom.omega};
      const double t_end = trajectory->duration();
      c.ref = ReferencePair{trajectory->position(c.t), trajectory->position(c.t + sp.period)};
      c.look = trajectory->position(std::min(c.t + avoidance.t_look, t_end));
      c.tracked = s.avoidance.reference;
      if (s.avoidance.mode == AvoidanceMode::kAvoiding ||
          s.avoidance.mode == AvoidanceMode::kReturning)
        ++avoiding;
      clusters += static_cast<double>(c.obstacles.clusters.size());
      points += static_cast<double>(c.obstacles.points.size());
      beams = c.scan.ranges.size();
      cycles.push_back(std::move(c));
    }
    clusters /= static_cast<double>(cycles.size());
    points /= static_cast<double>(cycles.size());
    collisions = sim.collisions().size();
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

void sceneCounters(benchmark::State& st, const Scene& s) {
  st.counters["beams"] = static_cast<double>(s.beams);
  st.counters["clusters"] = s.clusters;
  st.counters["returns"] = s.points;
  st.counters["avoiding_share"] = static_cast<double>(s.avoiding) / s.cycles.size();
}

// The whole cycle: onScan + onOdometry, as tracker_node calls them for a paired scan/odometry.
void BM_FullCycle(benchmark::State& st) {
  const Scene& s = scene();
  std::unique_ptr<TrackerCore> core;
  std::size_t i = s.cycles.size();
  for (auto _ : st) {
    if (i == s.cycles.size()) {  // a fresh core for every pass over the recording
      st.PauseTiming();
      core = std::make_unique<TrackerCore>(s.controller, s.tracker, s.trajectory, s.geometry,
                                           s.avoidance);
      i = 0;
      st.ResumeTiming();
    }
    const Cycle& c = s.cycles[i++];
    benchmark::DoNotOptimize(core->onScan(c.scan, s.geometry.laser_mount));
    const TrackerStep step = core->onOdometry(c.odom);
    benchmark::DoNotOptimize(step.command);
  }
  sceneCounters(st, s);
}
BENCHMARK(BM_FullCycle);

// Scan validation: checkScan (REP 117 checks, beams → points in the laser frame).
void BM_CycleValidation(benchmark::State& st) {
  const Scene& s = scene();
  std::vector<Vec2> pts;
  BeamTable beams;       // as the core keeps it
  double nearest = 0.0;  // (the stop zone's shortcut, as the core asks for it)
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(checkScan(s.cycles[i].scan, pts, &beams, &nearest));
    benchmark::DoNotOptimize(pts.data());
    i = (i + 1) % s.cycles.size();
  }
}
BENCHMARK(BM_CycleValidation);

// Clusters and segments: extractObstacles (returns into odom, cuts, end-point fit).
void BM_CycleClustering(benchmark::State& st) {
  const Scene& s = scene();
  const ObstacleParams& p = s.avoidance.obstacles;
  ObstacleSet out;
  ObstacleWork work;  // as the core keeps it
  std::size_t i = 0;
  for (auto _ : st) {
    const Cycle& c = s.cycles[i];
    extractObstacles(c.points_laser, c.scan.angle_increment, c.laser_in_odom, p, out,
                     c.scan.angle_min, c.scan.angle_max, &work);
    benchmark::DoNotOptimize(out.clusters.data());
    i = (i + 1) % s.cycles.size();
  }
}
BENCHMARK(BM_CycleClustering);

// Obstacle tracking: ObstacleTracker::update (association, eq. 20's velocities, surface test).
void BM_CycleTracking(benchmark::State& st) {
  const Scene& s = scene();
  std::vector<ObstacleSet> sets;
  for (const Cycle& c : s.cycles) sets.push_back(c.extracted);
  ObstacleTracker tracker(s.avoidance.tracking);
  std::size_t i = 0;
  for (auto _ : st) {
    if (i == 0) tracker.reset();
    tracker.update(sets[i]);
    benchmark::DoNotOptimize(sets[i].clusters.data());
    i = (i + 1) % sets.size();
  }
}
BENCHMARK(BM_CycleTracking);

// The memory of returns out of view: rememberObstacles (includes copying the scan's set).
void BM_CycleMemory(benchmark::State& st) {
  const Scene& s = scene();
  const ObstacleParams& p = s.avoidance.obstacles;
  const double fov_min = s.cycles[0].scan.angle_min, fov_max = s.cycles[0].scan.angle_max;
  ObstacleSet now;
  ObstacleWork work;  // as the core keeps it
  std::size_t i = 1;
  for (auto _ : st) {
    now = s.cycles[i].extracted;
    rememberObstacles(s.cycles[i - 1].obstacles, fov_min, fov_max, p, now, &work);
    benchmark::DoNotOptimize(now.points.data());
    i = i + 1 == s.cycles.size() ? 1 : i + 1;
  }
}
BENCHMARK(BM_CycleMemory);

// The modified force field (eqs. 16–21) on the cycle's obstacles.
void BM_CycleForceField(benchmark::State& st) {
  const Scene& s = scene();
  ForceField field(s.avoidance);
  const double u_max = s.controller.u_max, period = s.controller.period;
  std::size_t i = 0;
  for (auto _ : st) {
    if (i == 0) field.reset();
    const Cycle& c = s.cycles[i];
    const ForceFieldOutput out = field.step(c.t, c.x, c.ref, c.look, c.obstacles, u_max, period);
    benchmark::DoNotOptimize(out);
    i = (i + 1) % s.cycles.size();
  }
}
BENCHMARK(BM_CycleForceField);

// The controller (eqs. A13, A10, A14, 15, 7 and limits) on the field's reference.
void BM_CycleController(benchmark::State& st) {
  const Scene& s = scene();
  LinearAlgebraController controller(s.controller);
  std::size_t i = 0;
  for (auto _ : st) {
    const Cycle& c = s.cycles[i];
    const ControllerOutput out = controller.step(c.x, c.tracked);
    benchmark::DoNotOptimize(out);
    i = (i + 1) % s.cycles.size();
  }
}
BENCHMARK(BM_CycleController);

// The scene itself, once (not a speed figure): how the recorded run went.
void BM_CycleScene(benchmark::State& st) {
  const Scene& s = scene();
  for (auto _ : st) benchmark::DoNotOptimize(s.cycles.size());
  sceneCounters(st, s);
  st.counters["collisions"] = static_cast<double>(s.collisions);
}
BENCHMARK(BM_CycleScene)->Iterations(1);

}  // namespace
