// calibrate_node's node class: calibration in one command. On the robot in a free area (or
// against a simulator), drives a safe excitation inside a small box ahead of the robot
// (core/calibration.hpp: forward only, steps of speed and turn rate), stops and reports when
// anything comes into the laser's stop zone (or the scans, the odometry stop, or the robot leaves
// the box), records the measured velocities and the commands, identifies θ and the actuation
// latency from them, says whether the result is trusted (and why not), and writes a trusted one to
// ~output — the file the tracker applies at its next start (tracker.launch / robot.launch
// calibration:=).
// Topics as the tracker's: RosAria/pose and scan in, RosAria/cmd_vel out; one command per
// odometry message (a lockstep simulator is never left waiting).
#pragma once

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "pioneer_tracking/core/calibration.hpp"
#include "pioneer_tracking/core/validators.hpp"
#include "pioneer_tracking/io/robot_description.hpp"

namespace pioneer_tracking {

class ParamReader;

class Calibrator {
 public:
  /// Reads the parameters and connects; false (after one ROS_FATAL line per problem) when a
  /// parameter is invalid.
  bool init(ros::NodeHandle nh, ros::NodeHandle pnh);
  /// Sends one zero command (shutdown).
  void publishZero();
  /// The process's exit status once done: 0 written, 2 not writable, 3 not trusted.
  int exitCode() const { return exit_code_; }

 private:
  enum class Stage { kWaiting, kDelay, kRunning, kDone };

  /// The private parameters, each checked on its own.
  void readParams(ParamReader& r);
  /// The footprint and the laser's mount from the URDF (the built-in Pioneer 3-DX without one).
  void readGeometry(ParamReader& r, ros::NodeHandle& nh);
  void connect(ros::NodeHandle& nh);

  void onScan(const sensor_msgs::LaserScan::ConstPtr& msg);
  void onOdometry(const nav_msgs::Odometry::ConstPtr& msg);
  /// The command answering one odometry: waiting, the start delay, the excitation, the checks.
  Command step(const nav_msgs::Odometry& msg);
  void onTimer(const ros::TimerEvent&);
  /// Stops the run (zero command) and finishes with the reason.
  void stop(const std::string& why);
  /// The identification, the report, the file; then the node ends.
  void finish(const std::string& stopped);
  void writeLog();

  std::string output_, log_path_, prior_name_ = "nominal";
  double period_ = 0.1, start_delay_ = 3.0, stop_distance_ = 0.3, stop_margin_ = 0.05;
  bool require_scan_ = true;
  double scan_timeout_ = 0.5, odom_timeout_ = 0.3;
  CalibrationParams cal_;
  ExcitationParams ep_;
  Theta prior_;
  RobotGeometry geometry_;
  std::unique_ptr<Excitation> excitation_;
  OdometryValidator odom_check_;
  BeamTable beams_;
  ros::Publisher cmd_pub_;
  ros::Publisher result_pub_;  ///< ~result (latched): the outcome in one line
  ros::Subscriber scan_sub_, odom_sub_;
  ros::Timer timer_;
  ros::WallTimer done_timer_;
  Stage stage_ = Stage::kWaiting;
  bool have_scan_ = false, obstacle_ = false;
  double last_scan_ = -1e9, last_odom_ = 0.0, move_at_ = 0.0, t0_ = 0.0;
  ros::WallTime last_odom_wall_;
  std::vector<CalibrationSample> samples_;
  std::ostringstream log_;
  int exit_code_ = 3;
};

}  // namespace pioneer_tracking
