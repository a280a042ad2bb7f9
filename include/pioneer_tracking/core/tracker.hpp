// The tracker's logic, ROS-free: the tracking controller of ControllerParams::method (the
// linear-algebra law of controller.hpp or a baseline of baselines.hpp) wrapped in what
// a controller on a real robot needs — validated inputs, start/stop, the trajectory
// clock, staleness, a stop zone ahead from the laser, deceleration to zero on every fault, and an
// output that is always finite and inside the limits. The ROS node (tracker_node and its nodelet)
// only converts messages and calls these methods; nothing here throws after construction.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <memory>

#include "pioneer_tracking/core/baselines.hpp"
#include "pioneer_tracking/core/controller.hpp"
#include "pioneer_tracking/core/footprint_guard.hpp"
#include "pioneer_tracking/core/force_field.hpp"
#include "pioneer_tracking/core/parameters.hpp"
#include "pioneer_tracking/core/robot_geometry.hpp"
#include "pioneer_tracking/core/scan_obstacles.hpp"
#include "pioneer_tracking/core/trajectory.hpp"
#include "pioneer_tracking/core/validators.hpp"

namespace pioneer_tracking {

struct TrackerParams {
  double odom_timeout = 0.3;    ///< [s] odometry older (or further apart) than this is stale: stop
  double scan_timeout = 0.5;    ///< [s] a scan older than this is stale: blind, so stop
  bool require_scan = true;     ///< without scans the robot is blind: stop (never "blind = free")
  double stop_distance = 0.1;   ///< [m] a return this close ahead of the footprint's front: u ≤ 0
                                ///< (below the force field's d: a last resort, not the avoidance)
  double stop_margin = 0.05;    ///< [m] the stop zone's extra width on each side of the footprint
  double max_jump_speed = 2.2;  ///< [m/s] odometry implying a faster jump is rejected
  double decel_linear = 2.0;    ///< [m/s²] ramp of the command to zero on a fault (the robot's
                                ///< own deceleration acts on top; 0.4 m/s stops in 0.2 s)
  double decel_angular = 4.0;   ///< [rad/s²]
  bool start_on_odometry = true;  ///< start the trajectory at the first valid odometry (with a
                                  ///< scan seen, when require_scan)
  bool anchor_at_robot = false;   ///< shift the trajectory so it starts at the controlled point
  double finish_distance = 0.02;  ///< [m] after the trajectory's end, done once this close to it
  double finish_speed = 0.05;     ///< [m/s] … and at most this fast (no coasting past the end)
  double arrival_decel = 1.0;    ///< [m/s²] after the end: u ≤ √(2 · this · error) (braking)
  double finish_behind = 0.25;   ///< [m] … or stopped with the end this close behind it
  double finish_timeout = 60.0;  ///< [s] … or this long after the end (an avoidance delayed it)
  /// [s] … or when, moving, the error has not fallen (by a tenth, at least 5 mm) for this long
  /// after the end: the robot hunts the end point (a limit cycle) instead of arriving — stop it.
  /// (Long enough for a robot that overshot the end to turn round; time spent avoiding does not
  /// count.)
  double finish_stall_time = 10.0;
  /// The footprint guard (footprint_guard.hpp): a command whose arc over the next guard_time
  /// [s] would bring the body within guard_margin [m] of a known return is replaced (0: off) —
  /// straight on at up to guard_creep [m/s], or the turn alone, or zero.
  double guard_time = 0.3;
  double guard_margin = 0.03;
  double guard_creep = 0.1;

  static const ParamTable<TrackerParams>& params();
  ParamErrors validate() const;
};

enum class TrackerMode {
  kWaiting,   ///< no valid odometry yet, or waiting for ~start: zero
  kTracking,  ///< following the trajectory
  kStopping,  ///< a fault (stale input): decelerating to zero
  kStopped,   ///< ~stop called: zero until ~start
  kFinished   ///< the trajectory ended: zero
};
const char* toString(TrackerMode m);

/// What one call produced: the command to publish and everything the status message reports.
struct TrackerStep {
  bool publish = false;  ///< a command is to be sent now
  Command command;       ///< finite, limited
  TrackerMode mode = TrackerMode::kWaiting;
  std::string fault;  ///< "" or why the robot is stopping (stale_odometry, stale_scan, …)
  bool obstacle_ahead = false;      ///< a return in the stop zone capped the forward speed
  bool turn_held = false;           ///< the footprint guard replaced the command
  double stamp = 0.0;               ///< [s] time of the input that produced this step
  double t_trajectory = 0.0;        ///< [s] stamp − start
  Vec2 reference = Vec2::Zero();    ///< x_ref(t)
  Vec2 point = Vec2::Zero();        ///< the controlled point (measured)
  bool has_point = false;           ///< `point` is a measurement (not a watchdog timer step)
  double error = 0.0;               ///< |x_ref − point| [m]
  ForceFieldOutput avoidance;       ///< the force field's decision (when tracking)
  ControllerOutput output;          ///< the law's intermediates (when tracking)
  Reject rejected = Reject::kNone;  ///< why the input was rejected, if it was
};

class TrackerCore {
 public:
  /// Throws InvalidParameter (start-up only).
  TrackerCore(const ControllerParams& controller, const TrackerParams& params,
              TrajectoryPtr trajectory, const RobotGeometry& geometry = {},
              const ForceFieldParams& avoidance = {});

  /// One odometry message (base_link in the trajectory's frame): always returns a command. One
  /// control step per accepted message (the robot's own ~10 Hz cycle): the sample time is the
  /// message's stamp, the trajectory time is stamp − start. A rejected message still answers with
  /// one (safe) command, so a lockstep simulator is never left waiting. Time jumping back by more
  /// than 1 s (a simulator reset, a replayed bag) restarts everything that remembers time.
  TrackerStep onOdometry(const OdometryInput& odom);
  /// One scan, with the laser's pose in base_link (a static transform from the URDF/tf).
  /// Returns kNone when accepted.
  Reject onScan(const ScanInput& scan, const Pose2& laser_in_base);
  /// A scan the caller could not even place (no transform from its frame to the robot's):
  /// counted under `reason` (kUnknownFrame) like the scans onScan rejects.
  void rejectScan(Reject reason) { scan_rejects_.add(reason); }
  /// The watchdog timer at time `now` (it catches odometry that stopped arriving): publishes a
  /// decelerating (then zero) command while odometry is stale; nothing otherwise.
  TrackerStep onTimer(double now);
  /// Starts (or restarts) the trajectory at the next valid odometry.
  void start();
  /// Stops: zero from now on, until start().
  void stop();
  /// Live tuning (dynamic_reconfigure): applied when valid, else the errors and no change.
  /// A new method replaces the controller (its memories start over).
  ParamErrors setControllerParams(const ControllerParams& p);
  ParamErrors setParams(const TrackerParams& p);
  ParamErrors setAvoidanceParams(const ForceFieldParams& p);

  TrackerMode mode() const { return mode_; }
  const RejectCounters& rejectedOdometry() const { return odom_rejects_; }
  const RejectCounters& rejectedScans() const { return scan_rejects_; }
  double lastOdometryStamp() const { return last_odom_stamp_; }
  double lastScanStamp() const { return last_scan_stamp_; }
  bool haveOdometry() const { return have_odom_; }
  bool haveScan() const { return have_scan_; }
  const ControllerParams& controllerParams() const { return controller_->params(); }
  /// The online identifier's estimate (controller/adaptive), nullopt when it is off.
  std::optional<ThetaEstimate> thetaEstimate() const { return controller_->thetaEstimate(); }
  /// The law's solves that failed or ran out of their budget (nmpc; 0 for the closed-form laws),
  /// since the law was made (a new method starts the count over).
  std::uint64_t solverFallbacks() const { return controller_->solverFallbacks(); }
  const TrackerParams& params() const { return params_; }
  const ForceFieldParams& avoidanceParams() const { return field_.params(); }
  /// The obstacles of the latest scan placed in the odom frame (empty before the first).
  const ObstacleSet& obstacles() const { return obstacles_.current(); }
  const Trajectory& trajectory() const { return *trajectory_; }
  /// The trajectory's offset when anchored at the robot (zero otherwise).
  const Vec2& anchorOffset() const { return anchor_; }
  /// [s] the stamp at which the trajectory's clock started (t_trajectory = stamp − this); valid
  /// once the mode has been kTracking. Each (re)start sets it anew and counts in starts().
  double startStamp() const { return start_stamp_; }
  /// Why the last trajectory finished: "" (not finished), arrived, passed_end, stalled, timeout.
  const std::string& finishReason() const { return finish_reason_; }
  std::uint64_t starts() const { return starts_; }

 private:
  Command decelerate(double dt) const;
  Command limited(const Command& c) const;
  bool passedEnd(const Vec2& end, const Vec2& point, double yaw) const;
  // The phases of onOdometry, in their order.
  /// Restart: time went back by more than a second; everything that remembers time starts over.
  void restartIfTimeWentBack(double stamp);
  /// Start: the trajectory's clock starts when a start was requested and the robot can move.
  void startIfRequested(double stamp, const Vec2& cp);
  /// Finish (after the trajectory's end): sets finish_reason_ when arrived, passed the end,
  /// stalled or timed out.
  void checkFinish(double t, const State& x, const Vec2& reference, double error);
  /// Input fault: the reason to decelerate (no_scan, stale_scan, scan_rate, odometry_rate), or
  /// nullptr when the inputs are fresh.
  const char* inputFault(double stamp, double odom_gap) const;
  /// Control: the force field (or a baseline planner) and the law; fills s.avoidance, s.output.
  Command control(double t, const State& x, TrackerStep& s);
  /// Cap: arrival braking after the end, the stop zone, the limits.
  Command capped(double t, Command c, TrackerStep& s) const;
  /// The footprint guard (footprint_guard.hpp) on the command, the body's axle at `base`.
  Command guarded(Command c, const Pose2& base, TrackerStep& s) const;
  /// The baselines (ForceFieldParams::method ≠ force_field): the command of the potential field
  /// or the dynamic window, and the avoidance state in the force field's terms.
  ForceFieldOutput baselineStep(double t, const State& x, const ReferencePair& ref,
                                const Vec2& goal, Command& command);

  std::unique_ptr<TrackingController> controller_;  ///< ControllerParams::method's law
  ForceField field_;
  PotentialField potential_field_;
  DynamicWindow dwa_;
  AvoidanceMode baseline_mode_ = AvoidanceMode::kFree;  ///< a baseline's avoiding / returning
  double baseline_last_error_ = kInf;
  ScanObstacles obstacles_;
  TrackerParams params_;
  TrajectoryPtr trajectory_;
  RobotGeometry geometry_;
  OdometryValidator odom_check_;
  TrackerMode mode_ = TrackerMode::kWaiting;
  bool start_requested_ = false;
  double start_stamp_ = 0.0;
  double end_best_error_ = kInf;  ///< after the end: the smallest error so far …
  double end_best_time_ = 0.0;    ///< … and when it was reached (finish_stall_time)
  std::string finish_reason_;
  std::uint64_t starts_ = 0;
  Vec2 anchor_ = Vec2::Zero();
  bool have_odom_ = false, have_scan_ = false;
  double last_odom_stamp_ = 0.0, last_scan_stamp_ = 0.0;
  double scan_gap_ = 0.0;  ///< [s] between the last two scans accepted (the rate check)
  double last_cmd_stamp_ = 0.0;
  Command last_cmd_;
  bool obstacle_ahead_ = false;
  RejectCounters odom_rejects_, scan_rejects_;
  std::vector<Vec2> scratch_;
  BeamTable beams_;  ///< the scans' beam cos/sin (checkScan)
};

}  // namespace pioneer_tracking
