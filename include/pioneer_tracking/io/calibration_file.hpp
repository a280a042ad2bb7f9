// The calibration file (calibrate_node, pioneer_tracking_identify --latency auto): the robot's
// identified θ and actuation latency, which the tracker applies on its next start — on top of the
// scenario's or the parameters' controller values, under the overlay. A tracker overlay too
// (controller/latency, controller/model/theta1..6), plus a `calibration` section that says how it
// was obtained. ROS-free (yaml-cpp).
//
//   controller:
//     latency: 0.3          # [s] = latency_samples × period: the Smith predictor's, and the
//     latency_max: 0.3      #     estimate_latency's initial value (latency_max ≥ latency)
//     model: {theta1: …, theta2: …, theta3: …, theta4: …, theta5: …, theta6: …}
//   calibration: {latency_samples: 3, period: 0.1, trusted: true, summary: "…", written: "…"}
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "pioneer_tracking/core/calibration.hpp"
#include "pioneer_tracking/core/controller.hpp"

namespace pioneer_tracking {

/// A calibration file that exists but cannot be used: what() is one line, "FILE: problem".
class CalibrationFileError : public std::runtime_error {
 public:
  explicit CalibrationFileError(const std::string& what) : std::runtime_error(what) {}
};

struct CalibrationFile {
  Theta theta;
  double latency = 0.0;      ///< [s]
  double latency_max = 0.0;  ///< [s]
  int latency_samples = 0;
  double period = 0.1;  ///< [s] the sample period the latency was counted in
  std::string summary;  ///< how it was obtained (one line), "" when the file has none
  std::string written;  ///< when (UTC), "" when the file has none

  /// Applies θ and the latency to `cp` (latency_max raised to the latency when below it).
  void applyTo(ControllerParams& cp) const;
  /// "theta1 … theta6 …, latency … s (N samples)".
  std::string describe() const;
};

/// The file's text for a trusted result (`source`: what it was identified from, one line).
std::string calibrationYaml(const CalibrationResult& result, double period,
                            const std::string& source, const std::string& written_utc);

/// Reads `path`. Throws CalibrationFileError when it is unreadable, not YAML, has unknown keys,
/// values of the wrong type or out of range (θ by the model's table, the latency in [0, 1] s),
/// or says it is not trusted.
CalibrationFile loadCalibrationFile(const std::string& path);

/// The default place: $ROS_HOME/pioneer_tracking/calibration.yaml ($HOME/.ros when unset).
std::string defaultCalibrationPath();

/// `path` with a leading "~/" replaced by $HOME.
std::string expandHome(const std::string& path);

}  // namespace pioneer_tracking

namespace pioneer_tracking {

/// calibrate_node's own parameters (not in a core table): name, type, default, meaning.
struct CalibrateNodeParam {
  std::string name, type, def, doc;
};
const std::vector<CalibrateNodeParam>& calibrateNodeParams();
/// config/calibrate.yaml: every calibrate_node parameter with its default, range and meaning,
/// generated from the core tables (ExcitationParams, CalibrationParams) and
/// calibrateNodeParams() (`calibrate_node --print-params`; a test checks the file is current).
std::string calibrateParamsYaml();

}  // namespace pioneer_tracking
