// A headless closed loop: trajectory → controller → the simulator core (plant of eq. 1 with RK4,
// realism profile, world, laser) → metrics, one controller step per sample period To. The same
// Simulator class runs behind the ROS node, so the runner and the node move the robot alike.
// Declares ClosedLoopConfig, ClosedLoopSample, ClosedLoopResult and runClosedLoop().
#pragma once

#include <cstdint>
#include <vector>

#include "pioneer_tracking/core/controller.hpp"
#include "pioneer_tracking/core/dynamic_model.hpp"
#include "pioneer_tracking/core/tracker.hpp"
#include "pioneer_tracking/core/trajectory.hpp"
#include "pioneer_tracking/sim/laser.hpp"
#include "pioneer_tracking/sim/metrics.hpp"
#include "pioneer_tracking/sim/profile.hpp"
#include "pioneer_tracking/sim/sim_robot.hpp"
#include "pioneer_tracking/sim/world.hpp"

namespace pioneer_tracking {

struct ClosedLoopConfig {
  ModelParams plant;       ///< the simulated robot (may differ from the controller's model)
  SimRobotParams robot;    ///< watchdog, acceleration limits, drift, RK4 sub-steps
  RobotGeometry geometry;  ///< footprint, laser mount (from the URDF)
  State initial;           ///< initial state (the controlled point's position, eq. 1)
  double duration = -1.0;  ///< [s] simulated time; < 0: the trajectory's duration
  MetricsParams metrics;   ///< reach threshold
  ProfileParams profile;   ///< noise and latency (ideal by default)
  std::uint64_t seed = 0;  ///< seed of the profile's noise
  World world;             ///< obstacles (empty: free space)
  bool laser = false;      ///< scan every sample (the nearest return is logged)
  LaserParams laser_params;
  ForceFieldParams avoidance;  ///< used with the laser on and avoidance.enabled
  TrackerParams tracker;       ///< the tracker core's settings in that case
  /// A load change: from the first sample at or after `load_change_time` [s] the plant's θ is
  /// `load_change_theta` (the controller is not told). < 0: none.
  double load_change_time = -1.0;
  Theta load_change_theta = Theta::loaded();
};

struct ClosedLoopSample {
  double t = 0.0;                 ///< [s] sample time k·To
  State state;                    ///< the plant's true state at t
  State measured;                 ///< what the controller was given (state + profile noise)
  Vec2 reference = Vec2::Zero();  ///< x_ref(t)
  ControllerOutput output;        ///< what the controller computed from the measurement
  Command applied;                ///< the set-point driving the plant over [t, t + To]
  double error = 0.0;             ///< |x_ref(t) − (x, y)| [m]
  double min_range = kInf;        ///< nearest laser return at t [m] (+inf: none, or no laser)
  ForceFieldOutput avoidance;     ///< the force field's decision (mode disabled when not run)
  bool obstacle_ahead = false;    ///< the stop zone capped u
  double clearance = kInf;        ///< footprint to the nearest obstacle at t [m] (+inf: none)
};

struct ClosedLoopResult {
  std::vector<ClosedLoopSample> log;
  TrackingSummary summary;
  std::vector<Collision> collisions;
  /// Smallest distance between the robot's footprint and any obstacle over the run [m]
  /// (+inf: no obstacles; 0: contact).
  double min_clearance = kInf;
  /// Wall-clock time of each sample's decision [s] — the tracker core's onOdometry (obstacles,
  /// avoidance, controller) with the laser and avoidance on, else the controller's step; one entry
  /// per sample. NOT deterministic (std::chrono::steady_clock): kept out of the log and summary,
  /// which stay bit-identical per seed.
  std::vector<double> cycle_wall_time;
};

/// Runs the loop for the configured duration: samples at t = k·To for every k with t ≤ duration.
/// Sample k at t = k·To: the robot's odometry is read (true state plus the profile's noise), the
/// controller computes a command from it, the command enters the simulator (acting after the
/// profile's latency), and the simulator advances one period (zero-order hold). Metrics use the
/// true state.
///
/// With the laser on and the force field enabled, the loop runs the tracker's own core
/// (TrackerCore: scan validation, obstacles, the force field, the stop zone, the end of the run)
/// fed with the same odometry and scans the ROS simulator node publishes, so the runner and the
/// tracker node avoid alike. Samples during an avoidance (and the return after it) are excluded
/// from the tracking metrics (Remark 6).
/// The metrics count the samples with t ≤ the trajectory's duration (after it, the reference is
/// at rest and the robot stopping: logged, not counted).
/// Deterministic: the same configuration and seed give bit-identical results.
/// Throws InvalidParameter for an invalid plant, profile or metrics configuration.
/// Any tracking law (controller.hpp, baselines.hpp): the tracker core, when it runs, makes its own
/// of the same parameters (makeController()).
ClosedLoopResult runClosedLoop(const Trajectory& trajectory, TrackingController& controller,
                               const ClosedLoopConfig& config);

}  // namespace pioneer_tracking
