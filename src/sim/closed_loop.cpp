#include "pioneer_tracking/sim/closed_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "pioneer_tracking/sim/simulator.hpp"

namespace pioneer_tracking {

namespace {

// One control step through the tracker core, as the ROS node gets it: the scan first, then the
// odometry of the same instant. Fills the sample's output and avoidance; the cycle's wall time
// appended to `wall`.
void trackerSample(TrackerCore& tracker, ScanInput& scan_in, const std::vector<double>& ranges,
                   const ClosedLoopConfig& config, double a, ClosedLoopSample& smp,
                   std::vector<double>& wall) {
  scan_in.stamp = smp.t;
  scan_in.ranges.assign(ranges.begin(), ranges.end());
  tracker.onScan(scan_in, config.geometry.laser_mount);
  const Vec2 axle = axleFromControlledPoint(smp.measured, a);
  OdometryInput od;
  od.stamp = smp.t;
  od.x = axle.x();
  od.y = axle.y();
  od.qz = std::sin(0.5 * smp.measured.psi);
  od.qw = std::cos(0.5 * smp.measured.psi);
  od.u = smp.measured.u;
  od.omega = smp.measured.omega;
  const auto t0 = std::chrono::steady_clock::now();
  const TrackerStep ts = tracker.onOdometry(od);
  wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  smp.output = ts.output;
  smp.output.command = ts.command;
  smp.avoidance = ts.avoidance;
  smp.obstacle_ahead = ts.obstacle_ahead;
}

// The tracker core when avoiding (see the header; it owns a copy of the controller), else null.
std::unique_ptr<TrackerCore> makeTracker(const Trajectory& trajectory,
                                         const TrackingController& controller,
                                         const ClosedLoopConfig& config) {
  const bool avoid = config.laser && config.avoidance.enabled;
  if (!avoid) return nullptr;
  TrackerParams tp = config.tracker;
  tp.start_on_odometry = true;
  tp.anchor_at_robot = false;
  return std::make_unique<TrackerCore>(controller.params(), tp,
                                       TrajectoryPtr(&trajectory, [](const Trajectory*) {}),
                                       config.geometry, config.avoidance);
}

}  // namespace

ClosedLoopResult runClosedLoop(const Trajectory& trajectory, TrackingController& controller,
                               const ClosedLoopConfig& config) {
  TrackingMetrics metrics(config.metrics);
  const double To = controller.params().period;
  SimulatorParams sp;
  sp.period = To;
  Simulator sim(config.world, sp, config.profile, config.seed);
  sim.addRobot("robot", config.plant, config.robot, config.geometry, config.laser_params,
               config.initial);
  const double duration = config.duration < 0.0 ? trajectory.duration() : config.duration;
  // Samples at k·To for k = 0..n with n·To <= duration (never past it).
  const long n = static_cast<long>(std::floor(duration / To + 1e-9));
  const double t_end = trajectory.duration();

  bool load_changed = false;
  ClosedLoopResult result;
  result.log.reserve(static_cast<size_t>(n + 1));
  result.cycle_wall_time.reserve(static_cast<size_t>(n + 1));
  controller.reset();
  std::unique_ptr<TrackerCore> tracker = makeTracker(trajectory, controller, config);
  // The scan's header fields as sensor_msgs/LaserScan carries them (float32), so that the runner
  // and the ROS tracker place the returns alike.
  ScanInput scan_in = scanHeader(config.laser_params);
  std::vector<double> ranges;
  std::vector<Shape> shapes;
  for (long k = 0; k <= n; ++k) {
    ClosedLoopSample smp;
    smp.t = static_cast<double>(k) * To;
    const Measurement m = sim.measure(0);
    smp.state = m.truth;
    smp.measured = m.measured;
    if (config.laser) {
      sim.scan(0, ranges);
      for (double r : ranges) smp.min_range = std::min(smp.min_range, r);
    }
    smp.reference = trajectory.position(smp.t);
    if (tracker) {
      trackerSample(*tracker, scan_in, ranges, config, controller.params().model.a, smp,
                    result.cycle_wall_time);
    } else {
      const auto t0 = std::chrono::steady_clock::now();
      smp.output = controller.step(smp.measured, trajectory, smp.t);
      result.cycle_wall_time.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    smp.error = (smp.reference - smp.state.position()).norm();
    // The metrics cover the trajectory's own time span; after its end the robot is stopping,
    // not tracking (those samples are logged, not counted).
    if (smp.t <= t_end + 1e-9)
      metrics.add(smp.t, smp.reference, smp.state.position(), smp.avoidance.excluded);
    if (!config.world.obstacles.empty()) {
      smp.clearance = std::min(smp.clearance, sim.clearanceOf(0, shapes));
      result.min_clearance = std::min(result.min_clearance, smp.clearance);
    }
    if (config.load_change_time >= 0.0 && !load_changed &&
        smp.t >= config.load_change_time - 1e-9) {
      sim.setRobotTheta(0, config.load_change_theta);
      load_changed = true;
    }
    sim.command(0, smp.output.command);
    sim.step();
    smp.applied = sim.robot(0).setpoint();
    result.log.push_back(smp);
  }
  result.summary = metrics.summary();
  result.collisions = sim.collisions();
  return result;
}

}  // namespace pioneer_tracking
