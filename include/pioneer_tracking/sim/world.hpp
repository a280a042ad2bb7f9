// The simulated world: static obstacles (walls, boxes/polygons, circles) and moving obstacles
// (circles or robot footprints) on smooth paths, each with a speed. Eigen + std only.
#pragma once

#include <string>
#include <vector>

#include "pioneer_tracking/core/geometry.hpp"

namespace pioneer_tracking {

/// Paths of moving obstacles (the paper's assumption A3: obstacles move smoothly, at most 80 % of
/// the robot's u_max — the loader warns when a world breaks it):
///   pingpong — back and forth between two points with a smooth (sinusoidal) speed profile whose
///              peak is `speed`: s(t) = L/2 (1 − cos(2 v t / L + φ)); period π L / v.
///   circle   — around a centre at constant speed (counter-clockwise for speed > 0).
///   loop     — a closed waypoint polygon at constant speed (turns on the spot at the corners: the
///              one non-smooth path, for people walking between waypoints).
/// A moving obstacle's shape is given in its own frame, which follows the path's position and
/// heading (the direction of motion), so a robot footprint turns with its path.
struct MotionPath {
  enum class Kind { kPingPong, kCircle, kLoop };
  Kind kind = Kind::kPingPong;
  std::vector<Vec2> points;    ///< pingpong: the 2 end points; loop: ≥ 2 waypoints (closed)
  Vec2 center = Vec2::Zero();  ///< circle: centre [m]
  double radius = 1.0;         ///< circle: radius [m]
  double speed = 0.3;          ///< [m/s] peak (pingpong) or constant (circle, loop) speed, > 0
  double phase = 0.0;          ///< [m] arc length already travelled at t = 0

  /// Pose at time t [s]: position and heading (direction of motion).
  Pose2 at(double t) const;
  /// Velocity at time t [m/s].
  Vec2 velocity(double t) const;
  /// Length of one traversal: the segment (pingpong), the circumference, the closed loop [m].
  double length() const;
  /// Empty when valid; otherwise what is wrong (for the loader's messages).
  std::string problem() const;
};

struct Obstacle {
  std::string name;
  Shape shape;  ///< static: world frame; moving: the obstacle's own frame
  bool moving = false;
  MotionPath path;  ///< used when moving

  /// The shape in the world at time t.
  Shape shapeAt(double t) const;
  /// Velocity at time t (zero when static) [m/s].
  Vec2 velocityAt(double t) const;
};

struct World {
  std::string name;
  std::string description;
  std::vector<Obstacle> obstacles;

  /// Every obstacle's shape at time t, in the order of `obstacles` (cleared first).
  void shapesAt(double t, std::vector<Shape>& out) const;
  /// Highest speed of any moving obstacle [m/s] (0 when none moves).
  double maxObstacleSpeed() const;
  /// Warnings about assumption A3 for a robot limited to u_max: one per obstacle faster than
  /// 80 % of u_max.
  std::vector<std::string> checkAssumptionA3(double u_max) const;
};

}  // namespace pioneer_tracking
