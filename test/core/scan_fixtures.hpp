// Test helper: an LMS200 scan (181 beams, 1°) of some shapes, as the tracker's ScanInput and as
// obstacles — exact, or with the laser model's noise.
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "pioneer_tracking/core/obstacles.hpp"
#include "pioneer_tracking/core/validators.hpp"
#include "pioneer_tracking/sim/laser.hpp"

namespace pioneer_tracking {
namespace test {

/// The scan of `shapes` from a laser at `pose`: exact, or noisy when `noise` is given.
inline ScanInput lms200Scan(const std::vector<Shape>& shapes, const Pose2& pose = {},
                            NoiseSource* noise = nullptr) {
  LaserParams lp;
  LaserModel laser(lp);
  std::vector<double> r;
  if (noise) {
    laser.scan(pose, shapes, *noise, r);
  } else {
    laser.castExact(pose, shapes, r);
  }
  ScanInput s;
  s.angle_min = lp.angle_min;
  s.angle_max = lp.angle_max;
  s.angle_increment = lp.angleIncrement();
  s.range_min = lp.range_min;
  s.range_max = lp.range_max;
  s.ranges.assign(r.begin(), r.end());
  return s;
}

/// The obstacles of a scan taken from `pose`, stamped `stamp`.
inline ObstacleSet obstaclesOf(const ScanInput& s, const Pose2& pose = {}, double stamp = 0.0) {
  std::vector<Vec2> pts;
  EXPECT_EQ(checkScan(s, pts), Reject::kNone);
  ObstacleSet out;
  extractObstacles(pts, s.angle_increment, pose, ObstacleParams{}, out);
  out.stamp = stamp;
  out.seen.assign(out.points.size(), stamp);
  return out;
}

}  // namespace test
}  // namespace pioneer_tracking
