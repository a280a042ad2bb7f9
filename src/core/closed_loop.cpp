#include "pioneer_tracking/core/closed_loop.hpp"

#include <cmath>
#include <deque>

namespace pioneer_tracking {

ClosedLoopResult runClosedLoop(const Trajectory& trajectory, LinearAlgebraController& controller,
                               const ClosedLoopConfig& config) {
  const DynamicModel plant(config.plant);
  TrackingMetrics metrics(config.metrics);
  throwIfInvalid(config.profile.validate());
  const ProfileParams& prof = config.profile;
  NoiseSource noise(config.seed);
  std::deque<Command> queue(static_cast<size_t>(prof.latency_samples), Command{});
  const double To = controller.params().period;
  const double duration = config.duration < 0.0 ? trajectory.duration() : config.duration;
  // Samples at k·To for k = 0..n with n·To <= duration (never past it).
  const long n = static_cast<long>(std::floor(duration / To + 1e-9));
  const double t_end = trajectory.duration();

  ClosedLoopResult result;
  result.log.reserve(static_cast<size_t>(n + 1));
  controller.reset();
  State x = config.initial;
  for (long k = 0; k <= n; ++k) {
    ClosedLoopSample smp;
    smp.t = static_cast<double>(k) * To;
    smp.state = x;
    smp.measured = x;
    smp.measured.x += noise.normal(prof.position_noise);
    smp.measured.y += noise.normal(prof.position_noise);
    smp.measured.psi += noise.normal(prof.heading_noise);
    smp.measured.u += noise.normal(prof.velocity_noise);
    smp.measured.omega += noise.normal(prof.angular_velocity_noise);
    smp.reference = trajectory.position(smp.t);
    smp.output = controller.step(smp.measured, trajectory, smp.t);
    queue.push_back(smp.output.command);
    smp.applied = queue.front();
    queue.pop_front();
    smp.error = (smp.reference - x.position()).norm();
    // The metrics cover the trajectory's own time span; after its end the robot is stopping,
    // not tracking (those samples are logged, not counted).
    if (smp.t <= t_end + 1e-9) metrics.add(smp.t, smp.reference, x.position());
    result.log.push_back(smp);
    x = config.euler_plant ? plant.eulerStep(x, smp.applied, To)
                           : plant.rk4Step(x, smp.applied, To, config.substeps);
  }
  result.summary = metrics.summary();
  return result;
}

}  // namespace pioneer_tracking
