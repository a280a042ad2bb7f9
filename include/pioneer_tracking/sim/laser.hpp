// A SICK LMS200 as the `sicklms` driver publishes it: a planar scan of
// `beams` rays from angle_min to angle_max in the laser frame, ranges up to range_max, Gaussian
// range noise, +inf where nothing is in range (REP 117), exact ray casting against the world's
// shapes at the instant of the scan (moving obstacles included).
#pragma once

#include <cstdint>
#include <vector>

#include "pioneer_tracking/core/geometry.hpp"
#include "pioneer_tracking/core/parameters.hpp"
#include "pioneer_tracking/core/validators.hpp"
#include "pioneer_tracking/sim/profile.hpp"

namespace pioneer_tracking {

struct LaserParams {
  int beams = 181;                 ///< 181 (1°) or 361 (0.5°) over the field of view
  double angle_min = -M_PI / 2.0;  ///< [rad] first beam, laser frame
  double angle_max = M_PI / 2.0;   ///< [rad] last beam
  double range_min = 0.0;          ///< [m] LMS200: 0
  double range_max = 8.1;          ///< [m] LMS200 in mm mode
  double noise_sigma = 0.005;      ///< [m] σ of the range noise
  double rate = 10.0;              ///< [Hz] scans published per second (the mirror runs at 75)

  static const ParamTable<LaserParams>& params();
  /// Also checks angle_min < angle_max and range_min < range_max.
  ParamErrors validate() const;
  double angleIncrement() const { return (angle_max - angle_min) / (beams - 1); }
};

/// The header fields of this laser's scans as sensor_msgs/LaserScan carries them (float32), no
/// ranges, stamp 0: the runner and the benchmarks feed the tracker core what tracker_node gets.
ScanInput scanHeader(const LaserParams& lp);

class LaserModel {
 public:
  /// Throws InvalidParameter when `params` does not validate.
  explicit LaserModel(const LaserParams& params);
  const LaserParams& params() const { return params_; }

  /// World-frame unit direction of beam `beam` (0 ≤ beam < beams) from a laser at `laser_pose`:
  /// yaw + angle_min + beam·increment, computed exactly as castExact does (for tests and tools).
  Vec2 beamDirection(const Pose2& laser_pose, int beam) const;

  /// Noise-free ranges from a laser at `laser_pose` (world frame) against `shapes`: exact
  /// distance to the first hit of each beam, +inf when it is beyond range_max or misses.
  void castExact(const Pose2& laser_pose, const std::vector<Shape>& shapes,
                 std::vector<double>& ranges) const;

  /// castExact plus Gaussian noise (σ noise_sigma) on every finite range, clamped to
  /// [range_min, range_max]; +inf stays +inf.
  void scan(const Pose2& laser_pose, const std::vector<Shape>& shapes, NoiseSource& noise,
            std::vector<double>& ranges) const;

 private:
  LaserParams params_;
  std::vector<double> cos_;  ///< cos of each beam's angle in the laser frame
  std::vector<double> sin_;  ///< sin of each beam's angle in the laser frame
};

}  // namespace pioneer_tracking
