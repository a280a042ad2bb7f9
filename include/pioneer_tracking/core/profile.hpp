// Realism profiles: what separates a simulated run from the ideal loop of the paper's equations.
//
//   ideal — the plant is the controller's own model, no noise, no latency.
//   lab   — the plant's θ differs from the controller's (default: the "laser" identification of
//           the same robot), odometry noise (position σ 2 mm, linear velocity σ 0.01 m/s), and
//           one sample of actuation latency (RosAria and the serial link: the command computed
//           from odometry k acts from k+1 on).
//
// Noise is added to what the controller measures, never to the plant's true state (the metrics
// and the logs' ground truth). Every number is a parameter; the simulator node reuses them.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "pioneer_tracking/core/parameters.hpp"
#include "pioneer_tracking/core/types.hpp"

namespace pioneer_tracking {

struct ProfileParams {
  double position_noise = 0.0;          ///< [m] σ of the measured x and y (each axis)
  double heading_noise = 0.0;           ///< [rad] σ of the measured ψ
  double velocity_noise = 0.0;          ///< [m/s] σ of the measured u
  double angular_velocity_noise = 0.0;  ///< [rad/s] σ of the measured ω
  int latency_samples = 0;              ///< whole samples between a command and its action
  double latency_jitter = 0.0;          ///< [s] each command's latency varies uniformly by ± this
                                        ///< (in order: a command never overtakes the one before)

  /// The θ set the plant uses when the scenario does not name one ("nominal" for ideal, i.e. the
  /// controller's default model; "laser" for lab). Not a numeric parameter, so not in params().
  std::string default_plant = "nominal";

  static ProfileParams ideal();
  static ProfileParams lab();
  /// lab with the latency jittering between 80 and 120 ms (±20 ms round lab's 100 ms).
  static ProfileParams labJitter();
  /// "ideal", "lab" or "lab_jitter"; throws InvalidParameter otherwise.
  static ProfileParams named(const std::string& name);
  static std::vector<std::string> names();

  static const ParamTable<ProfileParams>& params();
  ParamErrors validate() const;
  /// True when the profile adds no noise and no latency.
  bool isIdeal() const;
};

/// "a, b, c" (for messages and documentation).
std::string joinNames(const std::vector<std::string>& names);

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
