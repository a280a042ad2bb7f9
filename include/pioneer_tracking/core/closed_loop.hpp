// A headless closed loop: trajectory → controller → plant (eq. 1 integrated with RK4, or the
// Euler map of eq. 2) → metrics, one controller step per sample period To, with the realism
// profile between them (measurement noise on what the controller sees, actuation latency on what
// the plant receives). This is the loop the exact tests, the runner and the benchmarks share.
//
// Sample k at t = k·To: the plant's true state x_k is measured (plus noise), the controller
// computes a command from the measurement, the command enters the latency queue, and the command
// leaving the queue drives the plant over [t, t + To] (zero-order hold). Metrics use the true
// state.
#pragma once

#include <cstdint>
#include <vector>

#include "pioneer_tracking/core/controller.hpp"
#include "pioneer_tracking/core/dynamic_model.hpp"
#include "pioneer_tracking/core/metrics.hpp"
#include "pioneer_tracking/core/profile.hpp"
#include "pioneer_tracking/core/trajectory.hpp"

namespace pioneer_tracking {

struct ClosedLoopConfig {
  ModelParams plant;         ///< the simulated robot (may differ from the controller's model)
  bool euler_plant = false;  ///< plant = one Euler step (eq. 2) instead of RK4
  int substeps = 10;         ///< RK4 sub-steps per sample period (zero-order-hold inputs)
  State initial;             ///< initial state (the controlled point's position, eq. 1)
  double duration = -1.0;    ///< [s] simulated time; < 0: the trajectory's duration
  MetricsParams metrics;     ///< reach threshold
  ProfileParams profile;     ///< noise and latency (ideal by default)
  std::uint64_t seed = 0;    ///< seed of the profile's noise
};

struct ClosedLoopSample {
  double t = 0.0;                 ///< [s] sample time k·To
  State state;                    ///< the plant's true state at t
  State measured;                 ///< what the controller was given (state + profile noise)
  Vec2 reference = Vec2::Zero();  ///< x_ref(t)
  ControllerOutput output;        ///< what the controller computed from the measurement
  Command applied;                ///< the command driving the plant over [t, t + To] (latency)
  double error = 0.0;             ///< |x_ref(t) − (x, y)| [m]
};

struct ClosedLoopResult {
  std::vector<ClosedLoopSample> log;
  TrackingSummary summary;
};

/// Runs the loop for the configured duration: samples at t = k·To for every k with t ≤ duration.
/// The metrics count the samples with t ≤ the trajectory's duration (after it, the reference is
/// at rest and the robot stopping: logged, not counted).
/// Deterministic: the same configuration and seed give bit-identical results.
/// Throws InvalidParameter for an invalid plant, profile or metrics configuration.
ClosedLoopResult runClosedLoop(const Trajectory& trajectory, LinearAlgebraController& controller,
                               const ClosedLoopConfig& config);

}  // namespace pioneer_tracking
