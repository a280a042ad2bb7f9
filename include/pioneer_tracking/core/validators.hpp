// Validation of the tracker's inputs: every input is untrusted; a bad message is
// rejected whole, with a reason that is counted and reported. ROS-free: the node converts the
// message fields to these plain structs first.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "pioneer_tracking/core/geometry.hpp"

namespace pioneer_tracking {

/// Why an input was rejected.
enum class Reject {
  kNone = 0,
  kNonFinite,           ///< NaN or ±Inf in a field that must be finite
  kBadQuaternion,       ///< ‖q‖² < 1e-6, or an axis that is not vertical
  kImpossibleJump,      ///< faster than a Pioneer can move between two messages
  kStampNotIncreasing,  ///< same or older stamp than the last accepted one
  kEmptyScan,           ///< no ranges
  kBadAngles,           ///< angle_increment zero/NaN/Inf, or beam count disagrees with the angles
  kBadRangeLimits,      ///< range_min >= range_max, or not finite
  kBadIntensities,      ///< intensities of another length than ranges
  kTooManyBeams,        ///< more than 10 000 beams
  kUnknownFrame,        ///< no transform to the base frame
  kCount
};

/// A short name for logs and diagnostics ("non_finite", "bad_quaternion", ...).
const char* toString(Reject r);

/// Counters per reason.
struct RejectCounters {
  std::array<std::size_t, static_cast<size_t>(Reject::kCount)> n{};
  void add(Reject r) { ++n[static_cast<size_t>(r)]; }
  std::size_t get(Reject r) const { return n[static_cast<size_t>(r)]; }
  std::size_t total() const;
};

/// The fields of an odometry message the tracker uses.
struct OdometryInput {
  double stamp = 0.0;                             ///< [s]
  double x = 0.0, y = 0.0, z = 0.0;               ///< base_link position [m]
  double qx = 0.0, qy = 0.0, qz = 0.0, qw = 1.0;  ///< orientation
  double u = 0.0;                                 ///< twist.linear.x [m/s]
  double omega = 0.0;                             ///< twist.angular.z [rad/s]
};

/// Checks odometry: finite fields, a usable quaternion with a vertical axis, increasing stamps,
/// and no jump faster than `max_speed` between two accepted messages (a jump rejects the
/// message and re-initialises: the next one is accepted as a new start).
class OdometryValidator {
 public:
  explicit OdometryValidator(double max_speed = 2.2) : max_speed_(max_speed) {}
  /// kNone when accepted; then `yaw` is the heading.
  Reject check(const OdometryInput& in, double& yaw);
  void reset() { have_last_ = false; }

 private:
  double max_speed_;
  bool have_last_ = false;
  double last_stamp_ = 0.0, last_x_ = 0.0, last_y_ = 0.0;
};

/// The fields of a laser scan the tracker uses.
struct ScanInput {
  double stamp = 0.0;
  double angle_min = 0.0, angle_max = 0.0, angle_increment = 0.0;
  double range_min = 0.0, range_max = 0.0;
  std::vector<float> ranges;
  std::size_t intensities = 0;  ///< length of the intensities array (0 or ranges.size())
};

/// The cosine and sine of every beam's angle angle_min + i · angle_increment, kept from one scan to
/// the next of the same geometry (a laser's angles never change): checkScan recomputes them only
/// when angle_min, angle_increment or the beam count differ. The values are the ones checkScan
/// computes without it, bit for bit; it only saves a sin/cos per beam.
struct BeamTable {
  double angle_min = std::numeric_limits<double>::quiet_NaN();
  double angle_increment = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> cos, sin;
};

/// Checks a scan's header fields (REP 117) and turns its beams into points in the
/// laser frame: NaN and values above range_max or negative (finite) are dropped, +Inf is free
/// (dropped), −Inf, 0 and anything in [0, range_min] mean "something too close" (a point at
/// range_min). A negative angle_increment is legal. `table` (optional) caches the beams' cos/sin.
/// `nearest` (optional): the smallest range of the points (+Inf when there are none), so that a
/// caller can tell that no point lies within some distance without looking at each.
Reject checkScan(const ScanInput& in, std::vector<Vec2>& points_laser, BeamTable* table = nullptr,
                 double* nearest = nullptr);

}  // namespace pioneer_tracking
