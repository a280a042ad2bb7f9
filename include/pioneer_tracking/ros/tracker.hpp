// The tracker's ROS shell, shared by tracker_node and the nodelet pioneer_tracking/TrackerNodelet:
// parameters (strict types, the core's ranges, every effective value logged), subscriptions,
// publications, services, diagnostics. The control logic is in pioneer_tracking::TrackerCore,
// the pairing of odometry with scans in pioneer_tracking::InputPairing.
//
// Files: tracker_setup.cpp (init: reading the parameters, building the core, connecting),
// tracker.cpp (the callbacks), tracker_messages.cpp (status and diagnostics),
// tracker_params_doc.cpp (config/tracker.yaml, cfg/*.cfg), reconfigure.hpp (live tuning).
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <dynamic_reconfigure/server.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "pioneer_tracking/AvoidanceConfig.h"
#include "pioneer_tracking/ControllerConfig.h"
#include "pioneer_tracking/SafetyConfig.h"
#include "pioneer_tracking/TrackerStatus.h"
#include "pioneer_tracking/core/input_pairing.hpp"
#include "pioneer_tracking/core/tracker.hpp"
#include "pioneer_tracking/ros/tracker_params_doc.hpp"
#include "pioneer_tracking/ros/visualization.hpp"

namespace pioneer_tracking {

class ParamReader;

/// The status message of one step (~status), with the tracker's counters and the law's θ.
pioneer_tracking::TrackerStatus statusMessage(const TrackerStep& s, const TrackerCore& core,
                                              const std::string& frame, double period_jitter);

class Tracker : private PairingHost<nav_msgs::Odometry::ConstPtr> {
 public:
  /// Reads parameters and connects. Returns false (after one ROS_FATAL line per problem) when a
  /// parameter is invalid: the caller must not go on (the node exits; the nodelet stays inert).
  bool init(ros::NodeHandle nh, ros::NodeHandle pnh);
  /// Publishes one zero command (shutdown, ~stop).
  void publishZero();
  ~Tracker() override;

 private:
  using OdometryPtr = nav_msgs::Odometry::ConstPtr;

  /// Everything init() reads before it builds the core.
  struct Setup {
    std::string scenario_file, scenario_preset, scenario_note, preset = "default";
    std::vector<std::string> overrides;
    std::string description_param = "robot_description", calibration_file, calibration_note;
    ControllerParams cp;
    TrackerParams tp;
    ForceFieldParams ap;
    TrajectoryPtr trajectory;
    RobotGeometry geometry;
    bool scenario_controller = false;  ///< the controller settings are the scenario's
    bool overlay = false;              ///< ~overlay/ is set
    bool calibrated = false;           ///< a calibration file was applied
  };
  // init(), reading (tracker_setup.cpp), in this order:
  void readNodeParams(ParamReader& r, Setup& s);   ///< the node's own parameters, checked
  void readTrajectory(ParamReader& r, Setup& s);   ///< the scenario file or ~trajectory
  void readTables(ParamReader& r, Setup& s);       ///< controller/, safety, avoidance/
  void readCalibration(ParamReader& r, Setup& s);  ///< the calibration file's θ and latency
  void readOverlay(ParamReader& r, Setup& s);      ///< ~overlay/: the keys it sets, last
  void readRobotDescription(ParamReader& r, Setup& s);
  void crossCheck(ParamReader& r, const Setup& s);  ///< rules across parameters
  // building and connecting:
  bool build(ParamReader& r, const Setup& s);  ///< the core, and the start-up log
  void advertise();
  void subscribe();
  void startReconfigure();

  // callbacks (tracker.cpp)
  void onOdometry(const OdometryPtr& msg);
  void onScan(const sensor_msgs::LaserScan::ConstPtr& msg);
  /// The laser's mount in the base frame (tf2, else the URDF's); false: the scan is rejected.
  bool laserMount(const sensor_msgs::LaserScan& msg, Pose2& mount);
  void onPairTimeout(const ros::WallTimerEvent& e);
  void onTimer(const ros::TimerEvent& e);
  void onWaitTimer(const ros::WallTimerEvent& e);
  bool onStart(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  bool onStop(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  void onControllerConfig(pioneer_tracking::ControllerConfig& cfg);
  void onSafetyConfig(pioneer_tracking::SafetyConfig& cfg);
  void onAvoidanceConfig(pioneer_tracking::AvoidanceConfig& cfg);

  // PairingHost, with mutex_ held
  PairingView pairingView() const override;
  /// One odometry through the core: to the trajectory's frame, the period's jitter, the step.
  void answerOdometry(const OdometryPtr& msg) override;
  void restartPairWait() override;
  void stopPairWait() override;
  /// The odometry's base pose moved into the trajectory's frame (tf2, latest transform).
  void toTrajectoryFrame(const nav_msgs::Odometry& msg, OdometryInput& in);

  /// Sends one step's command, then its log lines, markers and status.
  void publish(const TrackerStep& s);
  /// The log lines of a step: start, avoidance, finish, faults, solver fallbacks.
  void logStep(const TrackerStep& s);
  /// Before the start: what the tracker still waits for, by topic name, with counts and ages (""
  /// when nothing is missing or the trajectory has started). With mutex_ held.
  std::string waitingFor() const;
  /// What the operator must know about how the law adapted to the robot ("" when nothing): a
  /// limit cycle softened, or a robot unlike θ (a response scale outside 0.5 … 2).
  static std::string adaptationWarning(const ControllerOutput& o);
  /// Logs a new adaptation warning once, and keeps the last output for the diagnostics.
  void reportAdaptation(const TrackerStep& s);
  /// The diagnostics (tracker_messages.cpp).
  void diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat);

  ros::NodeHandle nh_, pnh_;
  std::unique_ptr<TrackerCore> core_;
  std::unique_ptr<InputPairing<OdometryPtr>> pairing_;
  std::string calibration_;  ///< which calibration file was used (or why none), for diagnostics
  std::string frame_ = "odom", base_frame_ = "base_link";
  double timer_rate_ = 20.0;
  double last_publish_ = -1.0;  ///< [s] ros::Time of the last command sent (any path)
  double pair_wait_ = 0.1;      ///< [wall s] see trackerNodeParams()
  ros::WallTimer pair_timer_;
  ros::Subscriber odom_sub_, scan_sub_;
  ros::Publisher cmd_pub_, status_pub_, markers_pub_, start_pub_;
  std::uint64_t starts_published_ = 0;  ///< core_->starts() as last published on ~trajectory_start
  ros::WallTimer wait_timer_;
  ros::WallTime init_wall_, last_wait_log_;
  std::uint64_t odom_received_ = 0;  ///< odometry messages received (held ones too)
  double last_odom_wall_ = 0.0, last_scan_wall_ = 0.0;  ///< [wall s] of the last received
  std::string preset_, scenario_;                       ///< in force (diagnostics)
  bool start_called_ = false;                           ///< ~start was called
  std::unique_ptr<TrackerMarkers> markers_;
  TrackerStep last_step_;  ///< the last step published (markers for a late viewer)
  bool have_last_step_ = false;
  ros::ServiceServer start_srv_, stop_srv_;
  ros::Timer timer_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  std::unique_ptr<diagnostic_updater::Updater> diag_;
  boost::recursive_mutex mutex_dr_;
  std::unique_ptr<dynamic_reconfigure::Server<pioneer_tracking::ControllerConfig>>
      controller_server_;
  std::unique_ptr<dynamic_reconfigure::Server<pioneer_tracking::SafetyConfig>> safety_server_;
  std::unique_ptr<dynamic_reconfigure::Server<pioneer_tracking::AvoidanceConfig>> avoidance_server_;
  std::mutex mutex_;
  bool ok_ = false;
  // statistics for diagnostics
  std::uint64_t odom_count_ = 0, scan_count_ = 0, cmd_count_ = 0;
  double last_odom_stamp_ = -1.0, max_jitter_ = 0.0, last_jitter_ = 0.0;
  std::string last_fault_;
  TrackerMode last_mode_ = TrackerMode::kWaiting;  ///< of the last step (the finish is logged)
  std::string adaptation_warning_;                 ///< the last adaptationWarning() while tracking
  ControllerOutput last_output_;  ///< the law's last output while tracking (diagnostics)
  AvoidanceMode last_avoidance_ = AvoidanceMode::kFree;
  std::uint64_t avoidances_ = 0;
  bool have_urdf_ = false;
  std::string urdf_laser_frame_ = "laser";
  Pose2 urdf_laser_mount_;
};

}  // namespace pioneer_tracking
