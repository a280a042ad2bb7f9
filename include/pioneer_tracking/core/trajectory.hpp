// Time-parameterised reference trajectories of the controlled point (x_ref(t), y_ref(t)): the
// Trajectory interface, the reference velocities of Assumption 1 / eq. (A12), and the
// trajectories of the paper (Section 3.3): the circle x = r cos(ω_r t), y = r sin(ω_r t) (Fig. 3)
// and the eight x = r sin(ω_r t), y = r cos(ω_r t / 2) (Fig. 4).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pioneer_tracking/core/types.hpp"

namespace pioneer_tracking {

/// Position, velocity and acceleration of the reference point at one instant.
struct TrajectorySample {
  Vec2 p = Vec2::Zero();  ///< [m]
  Vec2 v = Vec2::Zero();  ///< [m/s]
  Vec2 a = Vec2::Zero();  ///< [m/s²]
};

/// The paper's reference velocities of the point (Assumption 1): ψ_ref = atan2(ẏ, ẋ),
/// u_ref = |v|, ω_ref = (ẋÿ − ẏẍ)/|v|² (zero when the point is at rest).
struct ReferenceVelocities {
  double psi = 0.0;    ///< [rad]
  double u = 0.0;      ///< [m/s]
  double omega = 0.0;  ///< [rad/s]
};

ReferenceVelocities referenceVelocities(const TrajectorySample& s);

/// Interface of every trajectory.
///
/// Every trajectory is defined on t ∈ [0, duration()] (seconds since it started) and gives the
/// position, velocity and acceleration of the reference point at any t; before 0 it holds its start
/// and after duration() its end, both with zero velocity and acceleration, so a controller
/// sampling x_ref(k+1) past the end sees a point at rest. The reference velocities of the paper
/// (u_ref, ω_ref, ψ_ref; Assumption 1, eq. A12) follow from the derivatives through
/// referenceVelocities().
class Trajectory {
 public:
  virtual ~Trajectory() = default;

  /// The reference at time t [s] since the trajectory's start (held outside [0, duration]).
  virtual TrajectorySample sample(double t) const = 0;
  /// Where the trajectory ends [s]; the end point is held afterwards.
  virtual double duration() const = 0;
  /// One line describing the trajectory and its parameters (for logs and reports).
  virtual std::string describe() const = 0;

  Vec2 position(double t) const { return sample(t).p; }
  bool finished(double t) const { return t >= duration(); }
};

using TrajectoryPtr = std::shared_ptr<const Trajectory>;

/// Circle: p(t) = c + r [cos(ω t + φ0), sin(ω t + φ0)]. ω < 0 runs clockwise.
struct CircleSpec {
  Vec2 center = Vec2::Zero();                            ///< [m]
  double radius = 0.6;                                   ///< [m], > 0
  double angular_rate = 38.2 * M_PI / 180.0;             ///< ω_r [rad/s], ≠ 0
  double phase = 0.0;                                    ///< φ0 [rad]
  double duration = 2.0 * M_PI / (38.2 * M_PI / 180.0);  ///< [s], > 0 (default: one lap)
};

/// The paper's eight: p(t) = c + [r sin(ω t), r cos(ω t / 2)]; one full eight takes 4π/ω.
struct EightSpec {
  Vec2 center = Vec2::Zero();                             ///< [m]
  double radius = 0.8;                                    ///< r [m], > 0
  double angular_rate = 21.49 * M_PI / 180.0;             ///< ω_r [rad/s], ≠ 0
  double duration = 4.0 * M_PI / (21.49 * M_PI / 180.0);  ///< [s], > 0 (default: one eight)
};

/// Straight line from `start` to `end` at constant `speed`.
struct LineSpec {
  Vec2 start = Vec2::Zero();  ///< [m]
  Vec2 end = Vec2(1.0, 0.0);  ///< [m], ≠ start
  double speed = 0.3;         ///< [m/s], > 0
};

/// Polyline through `waypoints` at constant `speed`. The velocity jumps at interior waypoints
/// (the acceleration there is an impulse and is reported as zero): use a CSV/spline trajectory
/// where a smooth reference is wanted.
struct PolylineSpec {
  std::vector<Vec2> waypoints;  ///< ≥ 2 points; consecutive duplicates are rejected
  double speed = 0.3;           ///< [m/s], > 0
};

// Factories. Each throws InvalidParameter, naming the offending field (e.g. "circle/radius").
TrajectoryPtr makeCircle(const CircleSpec& spec);
TrajectoryPtr makeEight(const EightSpec& spec);
TrajectoryPtr makeLine(const LineSpec& spec);
TrajectoryPtr makePolyline(const PolylineSpec& spec);

/// Timed points (t, x, y) interpolated by a natural cubic spline in each coordinate, so that
/// position, velocity and acceleration are continuous. Times must be finite and strictly
/// increasing; the trajectory starts at the first time (shifted to 0).
struct TimedPoint {
  double t = 0.0;
  Vec2 p = Vec2::Zero();
};
TrajectoryPtr makeSpline(const std::vector<TimedPoint>& points,
                         const std::string& source = "points");

/// Parses CSV text with columns `t, x, y` (SI: s, m, m). Blank lines and lines starting with '#'
/// are skipped; a first line that is not numeric is taken as a header. Throws
/// std::runtime_error "SOURCE:LINE: problem" on a malformed line, fewer than two points, or
/// times that are not strictly increasing.
std::vector<TimedPoint> parseTrajectoryCsv(const std::string& text, const std::string& source);

/// Reads and parses a CSV file (see parseTrajectoryCsv) and builds the spline trajectory.
TrajectoryPtr loadCsvTrajectory(const std::string& path);

}  // namespace pioneer_tracking
