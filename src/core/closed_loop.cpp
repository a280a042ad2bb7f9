#include "pioneer_tracking/core/closed_loop.hpp"

#include <algorithm>
#include <cmath>

#include "pioneer_tracking/core/simulator.hpp"

namespace pioneer_tracking {

ClosedLoopResult runClosedLoop(const Trajectory& trajectory, LinearAlgebraController& controller,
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

  ClosedLoopResult result;
  result.log.reserve(static_cast<size_t>(n + 1));
  controller.reset();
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
    smp.output = controller.step(smp.measured, trajectory, smp.t);
    smp.error = (smp.reference - smp.state.position()).norm();
    // The metrics cover the trajectory's own time span; after its end the robot is stopping,
    // not tracking (those samples are logged, not counted).
    if (smp.t <= t_end + 1e-9) metrics.add(smp.t, smp.reference, smp.state.position());
    if (!config.world.obstacles.empty()) {
      sim.shapesFor(0, shapes, nullptr);
      const Shape fp = sim.robot(0).footprintNow();
      for (const auto& sh : shapes)
        result.min_clearance = std::min(result.min_clearance, clearance(fp, sh));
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
