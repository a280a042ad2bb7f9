// Realism profiles: what separates a simulated run from the ideal loop of the paper's equations
// (ideal, lab, lab_jitter, driver), and the deterministic noise they draw from. Noise is added to
// what the controller measures, never to the plant's true state (the metrics and the logs' ground
// truth). Every number is a parameter; the simulator node reuses them.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "pioneer_tracking/core/parameters.hpp"
#include "pioneer_tracking/core/types.hpp"

namespace pioneer_tracking {

/// How the simulated robot's velocities answer the set-point (ProfileParams::dynamics).
enum class PlantDynamics {
  kTheta = 0,   ///< eq. (1) with the plant's θ (the paper's identified model)
  kDriver = 1,  ///< the velocity follows the set-point ramped at the driver_* limits; θ unused
};

/// One realism profile; the named presets:
///
///   ideal — the plant is the controller's own model, no noise, no latency.
///   lab   — the plant's θ differs from the controller's (default: the "laser" identification of
///           the same robot), odometry noise (position σ 2 mm, linear velocity σ 0.01 m/s), and
///           one sample of actuation latency (RosAria and the serial link: the command computed
///           from odometry k acts from k+1 on).
///   lab_jitter — lab with the latency jittering ±20 ms.
///   driver — a robot that is not the θ-model: its firmware's velocity loop follows the set-point
///           itself, ramped at acceleration limits, with no first-order lag (what RosAria drives
///           on AMRISim, the open MobileSim); commands quantised as the Pioneer protocol sends them
///           (translation in whole mm/s, rotation in whole degrees per second), odometry reported
///           in 0.5 mm, 0.5 mm/s and whole degrees per second, lab's noise, and three samples
///           between a command and its action (tracker → RosAria → the ARIA cycle → the robot → its
///           status packet). The paper's θ then over-states the robot's lag: identified on such a
///           robot, θ1 ≈ θ2 ≈ 0.1 s against the nominal 0.24 s.
struct ProfileParams {
  double position_noise = 0.0;          ///< [m] σ of the measured x and y (each axis)
  double heading_noise = 0.0;           ///< [rad] σ of the measured ψ
  double velocity_noise = 0.0;          ///< [m/s] σ of the measured u
  double angular_velocity_noise = 0.0;  ///< [rad/s] σ of the measured ω
  int latency_samples = 0;              ///< whole samples between a command and its action
  double latency_jitter = 0.0;          ///< [s] each command's latency varies uniformly by ± this
                                        ///< (in order: a command never overtakes the one before)
  PlantDynamics dynamics = PlantDynamics::kTheta;  ///< the plant's kind (see above)
  double driver_accel = 2.5;        ///< [m/s²] driver: the set-point ramp, speeding up
  double driver_decel = 2.5;        ///< [m/s²] driver: slowing down
  double driver_rot_accel = 5.0;    ///< [rad/s²] driver: the angular ramp, speeding up
  double driver_rot_decel = 5.0;    ///< [rad/s²] driver: slowing down
  double command_step_u = 0.0;      ///< [m/s] commands are sent rounded to this (0: exactly)
  double command_step_omega = 0.0;  ///< [rad/s] the same for ω
  double odom_step_position = 0.0;  ///< [m] odometry reports x, y of base_link rounded to this
  double odom_step_heading = 0.0;   ///< [rad] ... the heading
  double odom_step_velocity = 0.0;  ///< [m/s] ... u
  double odom_step_omega = 0.0;     ///< [rad/s] ... ω

  /// The θ set the plant uses when the scenario does not name one ("nominal" for ideal, i.e. the
  /// controller's default model; "laser" for lab). Not a numeric parameter, so not in params().
  std::string default_plant = "nominal";

  static ProfileParams ideal();
  static ProfileParams lab();
  /// lab with the latency jittering between 80 and 120 ms (±20 ms round lab's 100 ms).
  static ProfileParams labJitter();
  /// The driver-model robot (see above).
  static ProfileParams driver();
  /// "ideal", "lab", "lab_jitter" or "driver"; throws InvalidParameter otherwise.
  static ProfileParams named(const std::string& name);
  static std::vector<std::string> names();

  static const ParamTable<ProfileParams>& params();
  ParamErrors validate() const;
  /// True when the profile adds no noise, no latency, no rounding and the plant is eq. (1).
  bool isIdeal() const;
};

/// "a, b, c" (for messages and documentation).
std::string joinNames(const std::vector<std::string>& names);

/// `v` rounded to the nearest multiple of `step`; `v` itself when step is 0.
inline double quantise(double v, double step) {
  return step > 0.0 ? step * std::round(v / step) : v;
}

/// Deterministic Gaussian noise: the same seed gives the same sequence on every run of the same
/// build. The generator (std::mt19937_64) is fully specified by the C++ standard; the Gaussian
/// transform (Marsaglia's polar method) is ours rather than std::normal_distribution, whose
/// algorithm differs between standard libraries.
class NoiseSource {
 public:
  explicit NoiseSource(std::uint64_t seed);
  /// A standard normal sample (mean 0, σ 1).
  double normal();
  /// A normal sample with standard deviation `sigma` (0 gives exactly 0 and draws nothing).
  double normal(double sigma) { return sigma > 0.0 ? sigma * normal() : 0.0; }
  /// A uniform sample in (-1, 1).
  double uniform();

 private:
  std::mt19937_64 gen_;
  bool have_spare_ = false;
  double spare_ = 0.0;
};

}  // namespace pioneer_tracking
