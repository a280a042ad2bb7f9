// The robot's geometry as the controller needs it (footprint, laser mount, wheels), read from the
// URDF. Shared by the controller (stop zone, local planners, calibration) and the simulator, so
// that the controller needs nothing of the simulator. Eigen + std only.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "pioneer_tracking/core/geometry.hpp"

namespace pioneer_tracking {

/// Geometry of the robot, from the URDF (the single source of geometry); defaults are the
/// Pioneer 3-DX.
struct RobotGeometry {
  /// Footprint in base_link (the axle centre): 0.511 m × 0.425 m, 0.210 m ahead of the axle and
  /// 0.301 m behind (ARIA's p3dx-sh.p).
  Shape footprint = Shape::box(Vec2(-0.0455, 0.0), 0.511, 0.425);
  Pose2 laser_mount{0.02, 0.0, 0.0};  ///< laser frame in base_link (LMS200 ≈ 0.02 m ahead)
  double wheel_separation = 0.33;     ///< [m]
  double wheel_radius = 0.0975;       ///< [m]
  std::string left_wheel_joint = "left_wheel_joint";  ///< URDF joint names (joint_states)
  std::string right_wheel_joint = "right_wheel_joint";
  /// The footprint's largest distance from the x axis of base_link [m]: half the body's width
  /// across its heading.
  double halfWidth() const {
    if (footprint.kind == Shape::Kind::kCircle)
      return std::abs(footprint.center.y()) + footprint.radius;
    double w = 0.0;
    for (const Vec2& q : footprint.points) w = std::max(w, std::abs(q.y()));
    return w;
  }
};

}  // namespace pioneer_tracking
