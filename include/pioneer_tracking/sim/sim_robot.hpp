// One simulated Pioneer 3-DX: the dynamic model of eq. (1) as the plant, driven like the real
// robot behind RosAria, with the laser mount and footprint of the URDF. Eigen + std only.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pioneer_tracking/core/dynamic_model.hpp"
#include "pioneer_tracking/core/geometry.hpp"
#include "pioneer_tracking/core/parameters.hpp"
#include "pioneer_tracking/core/robot_geometry.hpp"
#include "pioneer_tracking/sim/world.hpp"

namespace pioneer_tracking {

struct SimRobotParams {
  double watchdog_timeout = 0.6;  ///< [s] RosAria stops the robot this long after the last command
  bool accel_limits = false;      ///< limit the set-point's rate of change (RosAria's settings)
  double trans_accel = 0.3;       ///< [m/s²] MobileSim's P3-DX
  double trans_decel = 0.6;       ///< [m/s²]
  double rot_accel = 1.74;        ///< [rad/s²]
  double rot_decel = 1.74;        ///< [rad/s²]
  double odom_scale_error = 0.0;  ///< odometry distance = true distance × (1 + this)
  double odom_heading_drift = 0.0;  ///< [rad/m] heading error added per metre travelled
  double fault_speed = 0.05;  ///< [m/s] closing speed above which a contact is the robot's fault
  int substeps = 10;          ///< RK4 sub-steps per step (also the collision checks)

  static const ParamTable<SimRobotParams>& params();
  ParamErrors validate() const;
};

/// The firmware's velocity loop of a driver-model robot: u and ω follow the set-point, each
/// ramped at these limits (speeding up: away from zero), with no first-order lag.
struct DriverLoop {
  double accel = 2.5;      ///< [m/s²]
  double decel = 2.5;      ///< [m/s²]
  double rot_accel = 5.0;  ///< [rad/s²]
  double rot_decel = 5.0;  ///< [rad/s²]
};

/// One recorded contact.
struct Collision {
  double time = 0.0;             ///< [s] sim time of the contact
  Vec2 position = Vec2::Zero();  ///< [m] contact point (on the obstacle)
  std::string robot;             ///< which robot
  std::string obstacle;          ///< what was hit (an obstacle's or another robot's name)
  double closing_speed = 0.0;    ///< [m/s] robot's speed toward the contact
  bool robot_at_fault = false;   ///< closing_speed > fault_speed
};

/// One simulated robot, driven like the real one behind RosAria:
///  * Commands arrive as (uc, ωc) with the time they were received. RosAria's watchdog: when no
///    command came for `watchdog_timeout` (0.6 s, sim time) the robot is commanded zero.
///    Non-finite commands are ignored and counted (the watchdog then stops the robot).
///  * Optional acceleration limits on the velocity set-point (RosAria's trans_accel/decel,
///    rot_accel/decel). Off by default: the identified model (θ) already contains the robot's own
///    response to a set-point step, so limiting again would count it twice.
///  * The velocity loop: eq. (1) with the plant's θ by default; a driver-model robot
///    (setDriverLoop(), the profile's `dynamics: driver`) has its velocities follow the set-point
///    ramped at the driver's limits with no lag, θ unused (the firmware's loop seen on AMRISim).
///  * Optional odometry drift (a scale error on distance and a heading drift per metre): the
///    odometry pose integrates the true motion with those errors; the ground truth is kept apart.
///  * Collisions of the footprint with any obstacle are detected at every integration sub-step:
///    the robot is put back to its last free pose and stopped, as the bumper would; each contact is
///    recorded once (time, place, what was hit, and whether the robot was driving into it faster
///    than 0.05 m/s: "robot at fault").
class SimRobot {
 public:
  /// `model` is the plant (θ and a); `initial` the base_link (axle centre) pose. Throws
  /// InvalidParameter for bad parameters.
  SimRobot(std::string name, const ModelParams& model, const SimRobotParams& params,
           const RobotGeometry& geometry, const Pose2& initial);

  const std::string& name() const { return name_; }
  const RobotGeometry& geometry() const { return geometry_; }
  const SimRobotParams& params() const { return params_; }

  /// A command received at sim time t. Returns false (and counts it) when not finite.
  bool command(const Command& c, double t);
  /// Advances by dt at sim time t → t + dt against the obstacles (`shapes`, named by `names`,
  /// evaluated at t: moving obstacles stand still within one step for the contact test — at
  /// ≤ 0.5 m/s and 0.1 s that is ≤ 5 cm). New collisions are appended to `collisions`. The fault
  /// is judged on the robot's own motion: its body's speed toward the contact point.
  void step(double t, double dt, const std::vector<Shape>& shapes,
            const std::vector<std::string>& names, std::vector<Collision>& collisions);

  /// Puts the robot at `pose` (base_link, world frame) at rest; odometry restarts there.
  void reset(const Pose2& pose);
  /// Puts the robot in state `s` of eq. (1) (controlled point, velocities included).
  void resetState(const State& s);
  const DynamicModel& model() const { return model_; }
  /// Changes the plant's θ now (a load put on or taken off: mass and inertia change, eq. 1), the
  /// state and `a` unchanged. Throws InvalidParameter for an invalid θ.
  void setTheta(const Theta& theta);
  /// Makes the robot a driver-model one (its velocities follow the set-point through `loop`);
  /// nullopt: eq. (1) with θ again.
  void setDriverLoop(const std::optional<DriverLoop>& loop) { driver_ = loop; }
  const std::optional<DriverLoop>& driverLoop() const { return driver_; }

  /// Ground truth: base_link pose in the world, and the state of eq. (1) (controlled point).
  Pose2 truePose() const;
  const State& trueState() const { return state_; }
  /// Odometry: the base_link pose as the robot's own odometry has it (drift included).
  Pose2 odomPose() const { return odom_; }
  /// The footprint in the world, now.
  Shape footprintNow() const { return geometry_.footprint.transformed(truePose()); }
  /// The laser's pose in the world, now.
  Pose2 laserPose() const { return truePose().compose(geometry_.laser_mount); }

  /// The set-point the robot is following (after watchdog and acceleration limits).
  const Command& setpoint() const { return setpoint_; }
  bool watchdogTripped(double t) const;
  std::uint64_t rejectedCommands() const { return rejected_; }
  bool inContact() const { return in_contact_; }

 private:
  /// step: the contacts of footprint `fp` (after a sub-step; `fp_before` before it) with
  /// `shapes`, recorded at `t_contact` when new; sets `contact` on any. True when one blocks.
  bool contacts(double t_contact, const State& before, const Pose2& pose_before,
                const Shape& fp_before, const Shape& fp, const std::vector<Shape>& shapes,
                const std::vector<std::string>& names, std::vector<Collision>& collisions,
                bool& contact);
  /// step: odometry integrates the true increment of one sub-step with its errors.
  void advanceOdometry(const State& before, const Pose2& pose_before, const Pose2& pose_after);

  std::string name_;
  DynamicModel model_;
  std::optional<DriverLoop> driver_;
  SimRobotParams params_;
  RobotGeometry geometry_;
  State state_;
  Pose2 odom_;
  Command commanded_;
  Command setpoint_;
  double last_command_time_ = -1e300;
  std::uint64_t rejected_ = 0;
  bool in_contact_ = false;
};

}  // namespace pioneer_tracking
