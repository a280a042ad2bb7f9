#include "pioneer_tracking/core/closed_loop.hpp"

#include <cmath>

namespace pioneer_tracking {

ClosedLoopResult runClosedLoop(const Trajectory& trajectory, LinearAlgebraController& controller,
                               const ClosedLoopConfig& config) {
  const DynamicModel plant(config.plant);
  TrackingMetrics metrics(config.metrics);
  const double To = controller.params().period;
  const double duration = config.duration < 0.0 ? trajectory.duration() : config.duration;
  const long n = std::lround(duration / To);

  ClosedLoopResult result;
  result.log.reserve(static_cast<size_t>(n + 1));
  controller.reset();
  State x = config.initial;
  for (long k = 0; k <= n; ++k) {
    ClosedLoopSample smp;
    smp.t = static_cast<double>(k) * To;
    smp.state = x;
    smp.reference = trajectory.position(smp.t);
    smp.output = controller.step(x, trajectory, smp.t);
    smp.error = (smp.reference - x.position()).norm();
    metrics.add(smp.t, smp.reference, x.position());
    result.log.push_back(smp);
    x = config.euler_plant ? plant.eulerStep(x, smp.output.command, To)
                           : plant.rk4Step(x, smp.output.command, To, config.substeps);
  }
  result.summary = metrics.summary();
  return result;
}

}  // namespace pioneer_tracking
