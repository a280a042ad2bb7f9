#include "pioneer_tracking/sim/laser.hpp"

#include <algorithm>
#include <cmath>

namespace pioneer_tracking {

namespace {

constexpr double kTwoPi = 2.0 * M_PI;

// Rotation of a laser-frame beam direction (c, s) by the laser's yaw (cy, sy).
inline Vec2 rotate(double cy, double sy, double c, double s) {
  return {cy * c - sy * s, sy * c + cy * s};
}

// For a segment seen from o well off its line, the exact arc of bearings between its two end
// points (every ray that hits it lies inside), padded for rounding and rayCast's 1e-12 m end-point
// tolerance. Tighter than the bounding circle for long walls. False when it does not apply (not a
// segment, o within 1 mm of an end point, or o nearly on the segment's line).
bool segmentArc(const Shape& s, const Vec2& o, double& bearing, double& half) {
  if (s.kind != Shape::Kind::kSegment || s.points.size() != 2) return false;
  const Vec2 va = s.points[0] - o;
  const Vec2 vb = s.points[1] - o;
  const double la = va.norm();
  const double lb = vb.norm();
  const double cr = va.x() * vb.y() - va.y() * vb.x();
  if (!(std::min(la, lb) >= 1e-3) || !(std::abs(cr) > 1e-6 * la * lb)) return false;
  const double sweep = std::atan2(cr, va.dot(vb));  // signed angle from va to vb, in (−π, π)
  bearing = std::atan2(va.y(), va.x()) + 0.5 * sweep;
  half = 0.5 * std::abs(sweep) + 1e-8;
  return true;
}

}  // namespace

const ParamTable<LaserParams>& LaserParams::params() {
  using P = LaserParams;
  static const ParamTable<P> table = {
      makeParam("beams", &P::beams, Range::closed(2, 10000), "",
                "number of beams from angle_min to angle_max, both included"),
      makeParam("angle_min", &P::angle_min, Range::closed(-M_PI, M_PI), "rad",
                "angle of the first beam in the laser frame (counter-clockwise from x)"),
      makeParam("angle_max", &P::angle_max, Range::closed(-M_PI, M_PI), "rad",
                "angle of the last beam in the laser frame"),
      makeParam("range_min", &P::range_min, Range::closed(0.0, 100.0), "m",
                "smallest range reported; noisy ranges are clamped up to it"),
      makeParam("range_max", &P::range_max, Range::openClosed(0.0, 1000.0), "m",
                "largest range reported; farther or missing returns are +inf"),
      makeParam("noise_sigma", &P::noise_sigma, Range::closed(0.0, 1.0), "m",
                "standard deviation of the Gaussian noise on every finite range"),
      makeParam("rate", &P::rate, Range::openClosed(0.0, 1000.0), "Hz",
                "scans published per second"),
  };
  return table;
}

ParamErrors LaserParams::validate() const {
  ParamErrors errors = validateTable(*this, params());
  if (angle_min >= angle_max) {
    errors.push_back({"angle_max", formatValue(angle_max), "> angle_min",
                      "must be greater than angle_min = " + formatValue(angle_min)});
  }
  if (range_min >= range_max) {
    errors.push_back({"range_max", formatValue(range_max), "> range_min",
                      "must be greater than range_min = " + formatValue(range_min)});
  }
  return errors;
}

LaserModel::LaserModel(const LaserParams& params) : params_(params) {
  throwIfInvalid(params_.validate());
  const int n = params_.beams;
  const double inc = params_.angleIncrement();
  cos_.resize(n);
  sin_.resize(n);
  for (int i = 0; i < n; ++i) {
    const double a = params_.angle_min + i * inc;
    cos_[i] = std::cos(a);
    sin_[i] = std::sin(a);
  }
}

Vec2 LaserModel::beamDirection(const Pose2& laser_pose, int beam) const {
  return rotate(std::cos(laser_pose.yaw), std::sin(laser_pose.yaw), cos_[beam], sin_[beam]);
}

void LaserModel::castExact(const Pose2& laser_pose, const std::vector<Shape>& shapes,
                           std::vector<double>& ranges) const {
  const int n = params_.beams;
  const double range_max = params_.range_max;
  const double inc = params_.angleIncrement();
  const double base = laser_pose.yaw + params_.angle_min;  // world angle of beam 0
  const double cy = std::cos(laser_pose.yaw);
  const double sy = std::sin(laser_pose.yaw);
  const Vec2 o = laser_pose.position();
  ranges.assign(n, kInf);

  for (const Shape& shape : shapes) {
    Vec2 c;
    double r;
    shape.boundingCircle(c, r);
    // Padding far above rounding and rayCast's touching tolerance keeps the culling conservative.
    r = r * (1.0 + 1e-9) + 1e-9;
    const Vec2 v = c - o;
    const double dist = v.norm();
    const double near = dist - r;    // no point of the shape is closer than this
    if (near > range_max) continue;  // any hit would be reported as +inf anyway

    auto castBeams = [&](int i0, int i1) {
      for (int i = i0; i <= i1; ++i) {
        if (near >= ranges[i]) continue;
        const double t = rayCast(o, rotate(cy, sy, cos_[i], sin_[i]), shape);
        if (t < ranges[i]) ranges[i] = t;
      }
    };

    // The world bearings the shape can be hit at: [bearing − half, bearing + half].
    double bearing = 0.0;
    double half = 0.0;
    if (!segmentArc(shape, o, bearing, half)) {
      if (!(dist > r)) {
        castBeams(0, n - 1);  // the laser is inside the bounding circle (or not finite)
        continue;
      }
      bearing = std::atan2(v.y(), v.x());
      half = std::asin(r / dist);
    }
    double rel = bearing - base;
    rel -= kTwoPi * std::floor(rel / kTwoPi);  // from beam 0, in [0, 2π)
    if (!std::isfinite(rel) || !std::isfinite(half)) {
      castBeams(0, n - 1);
      continue;
    }
    // The interval and its copies one turn below and above, each widened by one beam; they are
    // increasing and kept disjoint so that no beam is cast twice.
    int next = 0;
    for (int k = -1; k <= 1; ++k) {
      const double lo = std::ceil((rel - half + k * kTwoPi) / inc) - 1.0;
      const double hi = std::floor((rel + half + k * kTwoPi) / inc) + 1.0;
      const int i0 = static_cast<int>(std::clamp(lo, static_cast<double>(next), double(n)));
      const int i1 = static_cast<int>(std::clamp(hi, -1.0, static_cast<double>(n - 1)));
      if (i0 > i1) continue;
      castBeams(i0, i1);
      next = i1 + 1;
    }
  }

  for (double& range : ranges) {
    if (range > range_max) range = kInf;
  }
}

void LaserModel::scan(const Pose2& laser_pose, const std::vector<Shape>& shapes, NoiseSource& noise,
                      std::vector<double>& ranges) const {
  castExact(laser_pose, shapes, ranges);
  // One sample per finite beam, in beam order: the noise sequence depends only on the world.
  for (double& range : ranges) {
    if (!std::isfinite(range)) continue;
    range =
        std::clamp(range + noise.normal(params_.noise_sigma), params_.range_min, params_.range_max);
  }
}

ScanInput scanHeader(const LaserParams& lp) {
  ScanInput s;
  s.angle_min = static_cast<float>(lp.angle_min);
  s.angle_max = static_cast<float>(lp.angle_max);
  s.angle_increment = static_cast<float>(lp.angleIncrement());
  s.range_min = static_cast<float>(lp.range_min);
  s.range_max = static_cast<float>(lp.range_max);
  return s;
}

}  // namespace pioneer_tracking
