// Small value types shared by the whole core. SI units throughout (REP 103): metres, seconds,
// radians, m/s, rad/s; yaw counter-clockwise from the x axis.
#pragma once

#include <Eigen/Core>

namespace pioneer_tracking {

using Vec2 = Eigen::Vector2d;

/// State of the unicycle-like robot, eq. (1) of the paper: x = [x, y, ψ, u, ω]^T.
///
/// (x, y) is the *controlled point*, a distance `a` ahead of the centre of the wheel axle, not
/// the axle centre itself. The same struct carries state rates (the derivative of eq. 1).
struct State {
  double x = 0.0;      ///< controlled point, x [m]
  double y = 0.0;      ///< controlled point, y [m]
  double psi = 0.0;    ///< heading ψ [rad] (not necessarily wrapped)
  double u = 0.0;      ///< linear velocity u [m/s]
  double omega = 0.0;  ///< angular velocity ω [rad/s]

  Vec2 position() const { return {x, y}; }
  /// True when every field is finite.
  bool isFinite() const;
};

/// Reference velocities sent to the robot's own low-level PID loops: the inputs (uc, ωc) of
/// eq. (1), i.e. what RosAria takes on cmd_vel.
struct Command {
  double u = 0.0;      ///< uc [m/s]
  double omega = 0.0;  ///< ωc [rad/s]

  bool isFinite() const;
};

/// The uncertainty vector δ of eq. (1): δ = [δx, δy, 0, δu, δω]^T. Zero by Remark 1.
struct Disturbance {
  double dx = 0.0;      ///< δx [m/s]
  double dy = 0.0;      ///< δy [m/s]
  double du = 0.0;      ///< δu [m/s²]
  double domega = 0.0;  ///< δω [rad/s²]
};

/// Axle-centre pose from the controlled point: the axle centre lies `a` behind (x, y).
Vec2 axleFromControlledPoint(const State& s, double a);
/// Controlled point from an axle-centre position (xa, ya) and heading ψ.
Vec2 controlledPointFromAxle(const Vec2& axle, double psi, double a);

}  // namespace pioneer_tracking
