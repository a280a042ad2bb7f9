// simulator_node: a Stage-like kinematic-dynamic simulator of the Pioneer 3-DX behind RosAria,
// with an LMS200, static and moving obstacles, sim time and a deterministic lockstep pace.
// A thin ROS shell around pioneer_tracking::Simulator (the same core the headless runner uses).
//
// Interface (all names relative, remappable; README "simulator_node"):
//   sub  RosAria/cmd_vel (geometry_msgs/Twist)
//   pub  RosAria/pose (nav_msgs/Odometry, odom -> base_link), scan (sensor_msgs/LaserScan, laser),
//        base_pose_ground_truth (nav_msgs/Odometry, map -> base_link), obstacles
//        (visualization_msgs/MarkerArray), collisions (pioneer_tracking/CollisionEvent), /clock
//   tf   map -> odom (from the ground truth and the odometry), odom -> base_link
//   srv  ~reset (std_srvs/Empty), ~set_robot_pose, ~set_obstacle_pose (pioneer_tracking/SetPose)
// With ~robots = [robot_0, robot_1, ...] every robot's topics are under its namespace
// (robot_0/RosAria/cmd_vel, robot_0/scan, ...) and its frames carry the namespace as a prefix
// (robot_0/odom, robot_0/base_link, robot_0/laser); one world, one core Simulator, one /clock,
// and the lockstep pace waits for the commands of every robot (docs/multi_robot.md).
//
// Parameters: simulatorNodeParams() below, one table (name, type, default, allowed values, doc);
// config/simulator.yaml is generated from it (`simulator_node --print-params`).
#pragma once

#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <std_msgs/Time.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/transform_broadcaster.h>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "pioneer_tracking/SetPose.h"
#include "pioneer_tracking/sim/closed_loop.hpp"
#include "pioneer_tracking/sim/metrics.hpp"
#include "pioneer_tracking/sim/scenario.hpp"
#include "pioneer_tracking/sim/simulator.hpp"

namespace pioneer_tracking {

class ParamReader;

/// How sim time advances against wall time.
enum class Pace { kRealtime, kFactor, kFast, kLockstep };

/// The node's private parameters (defaults here; names, kinds, allowed values and docs in
/// simulatorNodeParams()).
struct SimulatorNodeParams {
  std::string scenario;
  std::vector<std::string> scenario_overrides;
  std::string world;
  std::string pace = "lockstep";
  double rate_factor = 10.0;
  double lockstep_timeout = 1.0;
  double startup_timeout = 30.0;
  double duration = 0.0;
  std::string profile, plant, scenario_preset;
  int seed = -1;
  std::string map_frame = "map", odom_frame = "odom", base_frame = "base_link",
              laser_frame = "laser";
  std::string robot_description_param = "robot_description";
  std::string results_dir;
  std::string trajectory_start_topic = "tracker/trajectory_start";
  std::vector<std::string> robots;
  std::vector<std::string> wait_for;
};

/// One parameter of simulator_node: how it is read, checked and documented.
struct SimulatorParamSpec {
  /// kString, kStrings, kDouble, kInt: read strictly (ParamReader::get, type errors named, the
  /// effective value logged). kNames: a list of names read as given, its own refusal when it is
  /// not a list. kDocOnly: read elsewhere (per robot, or only in one mode); documented here.
  enum class Kind { kString, kStrings, kDouble, kInt, kNames, kDocOnly };
  std::string name;
  Kind kind = Kind::kString;
  std::string unit;  ///< SI unit when it has one ("s", "wall s")
  std::string doc;   ///< one line
  /// The allowed values as text ("> 0", "one of ...") and the rule itself; empty / null: any.
  std::string allowed;
  std::function<bool(const SimulatorNodeParams&)> fits;
  /// The member (by kind); a kDocOnly entry has none and gives its default as text.
  std::string SimulatorNodeParams::*text = nullptr;
  std::vector<std::string> SimulatorNodeParams::*list = nullptr;
  double SimulatorNodeParams::*number = nullptr;
  int SimulatorNodeParams::*integer = nullptr;
  std::string default_text;  ///< kDocOnly
};

/// Every parameter of simulator_node, in the order they are read (and logged).
const std::vector<SimulatorParamSpec>& simulatorNodeParams();
/// config/simulator.yaml: every parameter with its default, allowed values and meaning.
std::string simulatorParamsYaml();
/// Reads every table entry into `p` (type errors recorded in `r`).
void readSimulatorParams(ParamReader& r, const ros::NodeHandle& pnh, SimulatorNodeParams& p);
/// Checks the values against the table's rules (one error each in `r`).
void checkSimulatorParams(ParamReader& r, const SimulatorNodeParams& p);
/// A robot name of ~robots: a relative ROS graph name of one segment (it becomes a namespace and
/// a frame prefix).
bool validRobotName(const std::string& n);

/// One simulated robot's ROS side: its names, publishers, counters and results.
struct RobotIo {
  std::string name;    ///< the core's robot name: "robot" (single robot) or its namespace
  std::string prefix;  ///< "" (single robot) or "NAME/": topics and frames
  std::string odom_frame, base_frame, laser_frame;
  Scenario scenario;
  ros::Subscriber cmd_sub;
  ros::Publisher pose_pub, scan_pub, truth_pub, joints_pub, collision_pub;
  std::uint64_t commands = 0;  ///< commands received (lockstep waits for each robot's next one)
  std::uint64_t rejected = 0;
  double wheel_left = 0.0, wheel_right = 0.0, last_joint_time = 0.0;
  bool metrics = false;  ///< results_dir only: the samples below are kept
  std::string results_dir;
  /// Every observation as the runner logs a sample (t: sim time until judged), judged at the end
  /// against the trajectory as the tracker started it (`start`), so that a late start (any pace
  /// but lockstep) is not counted as tracking error.
  std::vector<ClosedLoopSample> samples;
  State measured;           ///< the last observation's odometry (the controlled point)
  double min_range = kInf;  ///< the last scan's nearest return [m]
  Command command;          ///< the last command the simulator accepted
  /// commands − rejected when the last sample was taken (a finite command arrived since: valid)
  std::uint64_t commands_at_observation = 0;
  ros::Subscriber start_sub;
  bool have_start = false;  ///< the tracker's ~trajectory_start arrived
  double start = 0.0;       ///< [s] sim time at which the tracker's trajectory started
  double duration = 0.0;    ///< [s] the scenario's duration (duration:=-1: run until start + it)
};

class SimulatorNode {
 public:
  SimulatorNode() : nh_(), pnh_("~") {}

  /// Reads and checks every parameter, builds the simulator and connects; false (after one
  /// ROS_FATAL line per problem) when the node must not start.
  bool init();
  /// Steps and publishes until ROS shuts down or ~duration is over, then writes the results.
  void run();

 private:
  /// Per robot: its scenario file, an optional initial pose, and where its URDF is.
  struct Spec {
    std::string name, prefix, scenario_file, description;
    std::vector<double> initial_pose;
  };

  // init(), in this order (simulator_init.cpp).
  bool readParams(ParamReader& r);
  void checkRobotNames(ParamReader& r);
  void checkModes(ParamReader& r);
  void buildSpecs(ParamReader& r);
  void loadScenarios(ParamReader& r);
  void loadScenario(ParamReader& r, const Spec& sp, Scenario& sc);
  void loadGeometry(ParamReader& r, const Spec& sp, Scenario& sc);
  void crossCheck(ParamReader& r);
  bool buildSimulator();
  void prepareResults();
  void logStart(const ParamReader& r);
  void connect();
  bool refuse(const ParamReader& r) const;  ///< one ROS_FATAL per error; true when there were any

  // The loop (simulator_run.cpp).
  void waitForCommands(const std::vector<std::uint64_t>& seen);
  const ros::Publisher& waitPublisher(const std::string& w, const RobotIo& io) const;
  void waitForController();
  bool allRegisteredConnected();
  double endTime();
  /// realtime / factor: sleeps until sim time t is due on the wall clock.
  void sleepToPace(double t, std::chrono::steady_clock::time_point wall_start) const;

  // Callbacks (simulator_run.cpp).
  void onTrajectoryStart(size_t i, const std_msgs::Time::ConstPtr& m);
  void onCommand(size_t i, const geometry_msgs::Twist::ConstPtr& msg);
  bool onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&);
  bool onSetRobotPose(pioneer_tracking::SetPose::Request& req,
                      pioneer_tracking::SetPose::Response& res);
  bool onSetObstaclePose(pioneer_tracking::SetPose::Request& req,
                         pioneer_tracking::SetPose::Response& res);

  // Publishing (simulator_publish.cpp).
  void publishClock();
  void publishObservation();
  void publishObservation(size_t i, double t);
  void publishJoints(size_t i, double t, const State& truth);
  void publishMarkers(double t);
  void publishCollisions();

  // Results (simulator_results.cpp).
  void record();
  void recordStep();
  ClosedLoopResult judge(const RobotIo& io) const;
  void writeResults(size_t i);

  ros::NodeHandle nh_, pnh_;
  SimulatorNodeParams p_;
  Pace pace_ = Pace::kLockstep;
  bool multi_ = false;  ///< ~robots is set
  std::vector<Spec> specs_;
  std::unique_ptr<Simulator> sim_;
  /// In the core's robot order; one entry named "robot" without a prefix when ~robots is unset.
  std::vector<std::unique_ptr<RobotIo>> robots_;

  ros::Publisher markers_pub_, collision_pub_, clock_pub_;
  ros::ServiceServer reset_srv_, robot_pose_srv_, obstacle_pose_srv_;
  tf2_ros::TransformBroadcaster tf_;

  std::mutex mutex_;
  std::condition_variable cv_;
  std::condition_variable reset_done_;
  size_t collisions_published_ = 0;
  bool reset_requested_ = false;
  std::vector<double> ranges_;
  std::vector<Shape> shapes_;
  bool scenario_duration_ = false;  ///< duration:=-1
};

}  // namespace pioneer_tracking
