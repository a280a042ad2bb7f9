// A headless closed loop: trajectory → controller → plant (eq. 1 integrated with RK4, or the
// Euler map of eq. 2) → metrics, one controller step per sample period To. This is the loop the
// exact tests, the example program and the benchmarks share.
#pragma once

#include <vector>

#include "pioneer_tracking/core/controller.hpp"
#include "pioneer_tracking/core/dynamic_model.hpp"
#include "pioneer_tracking/core/metrics.hpp"
#include "pioneer_tracking/core/trajectory.hpp"

namespace pioneer_tracking {

struct ClosedLoopConfig {
  ModelParams plant;         ///< the simulated robot (may differ from the controller's model)
  bool euler_plant = false;  ///< plant = one Euler step (eq. 2) instead of RK4
  int substeps = 10;         ///< RK4 sub-steps per sample period (zero-order-hold inputs)
  State initial;             ///< initial state (the controlled point's position, eq. 1)
  double duration = -1.0;    ///< [s] simulated time; < 0: the trajectory's duration
  MetricsParams metrics;     ///< reach threshold
};

struct ClosedLoopSample {
  double t = 0.0;                 ///< [s] sample time k·To
  State state;                    ///< the plant's state at t (what the controller measured)
  Vec2 reference = Vec2::Zero();  ///< x_ref(t)
  ControllerOutput output;        ///< what the controller computed from it
  double error = 0.0;             ///< |x_ref(t) − (x, y)| [m]
};

struct ClosedLoopResult {
  std::vector<ClosedLoopSample> log;
  TrackingSummary summary;
};

/// Runs the loop for the configured duration (number of samples = round(duration/To) + 1).
/// Throws InvalidParameter for an invalid plant or metrics configuration.
ClosedLoopResult runClosedLoop(const Trajectory& trajectory, LinearAlgebraController& controller,
                               const ClosedLoopConfig& config);

}  // namespace pioneer_tracking
