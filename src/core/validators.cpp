#include "pioneer_tracking/core/validators.hpp"

#include <algorithm>
#include <cmath>

namespace pioneer_tracking {

const char* toString(Reject r) {
  switch (r) {
    case Reject::kNone:
      return "none";
    case Reject::kNonFinite:
      return "non_finite";
    case Reject::kBadQuaternion:
      return "bad_quaternion";
    case Reject::kImpossibleJump:
      return "impossible_jump";
    case Reject::kStampNotIncreasing:
      return "stamp_not_increasing";
    case Reject::kEmptyScan:
      return "empty_scan";
    case Reject::kBadAngles:
      return "bad_angles";
    case Reject::kBadRangeLimits:
      return "bad_range_limits";
    case Reject::kBadIntensities:
      return "bad_intensities";
    case Reject::kTooManyBeams:
      return "too_many_beams";
    case Reject::kUnknownFrame:
      return "unknown_frame";
    case Reject::kCount:
      break;
  }
  return "?";
}

std::size_t RejectCounters::total() const {
  std::size_t t = 0;
  for (size_t i = 1; i < n.size(); ++i) t += n[i];
  return t;
}

Reject OdometryValidator::check(const OdometryInput& in, double& yaw) {
  const double f[] = {in.stamp, in.x, in.y, in.z, in.qx, in.qy, in.qz, in.qw, in.u, in.omega};
  for (double v : f) {
    if (!std::isfinite(v)) return Reject::kNonFinite;
  }
  const double n2 = in.qx * in.qx + in.qy * in.qy + in.qz * in.qz + in.qw * in.qw;
  if (n2 < 1e-6) return Reject::kBadQuaternion;
  // A planar robot's orientation is a rotation about z: qx, qy (relative to the norm) ~ 0.
  const double n = std::sqrt(n2);
  if (std::hypot(in.qx, in.qy) / n > 1e-3) return Reject::kBadQuaternion;
  const double qz = in.qz / n, qw = in.qw / n;
  yaw = 2.0 * std::atan2(qz, qw);
  if (yaw > M_PI) yaw -= 2.0 * M_PI;
  if (yaw <= -M_PI) yaw += 2.0 * M_PI;
  if (have_last_) {
    const double dt = in.stamp - last_stamp_;
    if (!(dt > 0.0)) return Reject::kStampNotIncreasing;
    const double d = std::hypot(in.x - last_x_, in.y - last_y_);
    if (d > max_speed_ * dt + 1e-3) {
      have_last_ = false;  // re-initialise: the next message starts afresh
      return Reject::kImpossibleJump;
    }
  }
  have_last_ = true;
  last_stamp_ = in.stamp;
  last_x_ = in.x;
  last_y_ = in.y;
  return Reject::kNone;
}

Reject checkScan(const ScanInput& in, std::vector<Vec2>& pts, BeamTable* table, double* nearest) {
  pts.clear();
  if (nearest) *nearest = INFINITY;
  if (in.ranges.empty()) return Reject::kEmptyScan;
  if (in.ranges.size() > 10000) return Reject::kTooManyBeams;
  if (!std::isfinite(in.angle_min) || !std::isfinite(in.angle_max) ||
      !std::isfinite(in.angle_increment) || in.angle_increment == 0.0) {
    return Reject::kBadAngles;
  }
  // The beam count must agree with the angles (one beam per increment, both ends included).
  const double expected = (in.angle_max - in.angle_min) / in.angle_increment + 1.0;
  if (std::abs(expected - static_cast<double>(in.ranges.size())) > 1.0 + 1e-6) {
    return Reject::kBadAngles;
  }
  if (!std::isfinite(in.range_min) || !std::isfinite(in.range_max) || in.range_min < 0.0 ||
      in.range_min >= in.range_max) {
    return Reject::kBadRangeLimits;
  }
  if (in.intensities != 0 && in.intensities != in.ranges.size()) return Reject::kBadIntensities;
  const size_t n = in.ranges.size();
  if (table && !(table->angle_min == in.angle_min && table->angle_increment == in.angle_increment &&
                 table->cos.size() == n)) {
    table->angle_min = in.angle_min;
    table->angle_increment = in.angle_increment;
    table->cos.resize(n);
    table->sin.resize(n);
    for (size_t i = 0; i < n; ++i) {
      const double a = in.angle_min + static_cast<double>(i) * in.angle_increment;
      table->cos[i] = std::cos(a);
      table->sin[i] = std::sin(a);
    }
  }
  // Written in place (at most one point per beam; the buffer keeps its capacity from scan to scan).
  pts.resize(n);
  Vec2* out = pts.data();
  size_t kept = 0;
  const float* ranges = in.ranges.data();
  const double range_min = in.range_min, range_max = in.range_max;
  double closest = INFINITY;
  // The table's arrays read through pointers (the points' stores cannot move them).
  const double* cos_table = table ? table->cos.data() : nullptr;
  const double* sin_table = table ? table->sin.data() : nullptr;
  for (size_t i = 0; i < n; ++i) {
    const double r = ranges[i];
    double d;
    if (r > range_min && r <= range_max) {  // the usual case: a return in range
      d = r;
    } else if (r == -INFINITY || (r >= 0.0 && r <= range_min)) {  // something too close
      d = range_min;
    } else {
      // NaN (erroneous), +Inf (nothing in range: free), negative (RosAria's −1: an ignored beam),
      // beyond range_max (discarded).
      continue;
    }
    closest = std::min(closest, d);
    double c, s;
    if (table) {
      c = cos_table[i];
      s = sin_table[i];
    } else {
      const double a = in.angle_min + static_cast<double>(i) * in.angle_increment;
      c = std::cos(a);
      s = std::sin(a);
    }
    out[kept++] = Vec2(d * c, d * s);
  }
  pts.resize(kept);
  if (nearest) *nearest = closest;
  return Reject::kNone;
}

}  // namespace pioneer_tracking
