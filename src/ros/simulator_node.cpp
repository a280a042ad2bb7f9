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
// and the lockstep pace waits for the commands of every robot (README "Several robots").
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/master.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Time.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <mutex>
#include <thread>

#include "pioneer_tracking/CollisionEvent.h"
#include "pioneer_tracking/SetPose.h"
#include "pioneer_tracking/core/simulator.hpp"
#include "pioneer_tracking/io/robot_description.hpp"
#include "pioneer_tracking/io/run_output.hpp"
#include "pioneer_tracking/io/scenario_loader.hpp"
#include "pioneer_tracking/ros/conversions.hpp"
#include "pioneer_tracking/ros/param_reader.hpp"

namespace pioneer_tracking {
namespace {

enum class Pace { kRealtime, kFactor, kFast, kLockstep };

/// A robot name of ~robots: a relative ROS graph name of one segment (it becomes a namespace and a
/// frame prefix).
bool validRobotName(const std::string& n) {
  if (n.empty() || !std::isalpha(static_cast<unsigned char>(n[0]))) return false;
  for (char c : n) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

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
  /// The true state of every observation (sim time t), judged at the end against the trajectory
  /// as the tracker started it (`start`), so that a late start (any pace but lockstep) is not
  /// counted as tracking error.
  struct Sample {
    double t;
    State x;
    double u_setpoint;
  };
  std::vector<Sample> samples;
  ros::Subscriber start_sub;
  bool have_start = false;  ///< the tracker's ~trajectory_start arrived
  double start = 0.0;       ///< [s] sim time at which the tracker's trajectory started
  double duration = 0.0;    ///< [s] the scenario's duration (duration:=-1: run until start + it)
  double min_clearance = kInf;
};

class SimulatorNode {
 public:
  SimulatorNode() : nh_(), pnh_("~") {}

  /// Reads and checks every parameter; false (after one ROS_FATAL line per problem) when the node
  /// must not start.
  bool init() {
    ParamReader r(pnh_);
    std::string scenario_file, world_file, pace = "lockstep", profile, plant, preset;
    int seed = -1;
    std::vector<double> initial_pose;
    std::vector<std::string> robot_names;
    r.get("scenario", scenario_file);
    // KEY=VALUE assignments merged into every scenario file first (pioneer_tracking_run --set).
    std::vector<std::string> overrides;
    r.get("scenario_overrides", overrides);
    r.get("world", world_file);
    r.get("pace", pace);
    r.get("rate_factor", rate_factor_);
    r.get("lockstep_timeout", lockstep_timeout_);
    r.get("startup_timeout", startup_timeout_);
    r.get("duration", duration_);
    r.get("profile", profile);
    r.get("plant", plant);
    r.get("scenario_preset", preset);
    r.get("seed", seed);
    r.get("map_frame", map_frame_);
    r.get("odom_frame", odom_frame_);
    r.get("base_frame", base_frame_);
    r.get("laser_frame", laser_frame_);
    r.get("robot_description_param", description_param_);
    r.get("results_dir", results_dir_);
    r.get("trajectory_start_topic", start_topic_);
    if (pnh_.hasParam("robots") && !pnh_.getParam("robots", robot_names)) {
      r.addError("parameter '" + r.resolved("robots") + "' must be a list of robot namespaces");
    }
    for (size_t i = 0; i < robot_names.size(); ++i) {
      const std::string& n = robot_names[i];
      if (!validRobotName(n)) {
        r.addError("parameter '" + r.resolved("robots") + "': '" + n +
                   "' is not a namespace of one segment (a letter, then letters, digits, _)");
      }
      for (size_t j = 0; j < i; ++j) {
        if (robot_names[j] == n) {
          r.addError("parameter '" + r.resolved("robots") + "': '" + n + "' appears twice");
        }
      }
    }
    if (!r.ok()) {  // the names become parameter names below: stop before using bad ones
      for (const auto& e : r.errors()) ROS_FATAL("simulator_node: %s", e.c_str());
      return false;
    }
    const bool multi = !robot_names.empty();
    if (multi && (!scenario_file.empty() || pnh_.hasParam("initial_pose"))) {
      r.addError("parameters '" + r.resolved("scenario") + "' and '" + r.resolved("initial_pose") +
                 "' are per robot when '" + r.resolved("robots") +
                 "' is set: use ~ROBOT/scenario and ~ROBOT/initial_pose");
    }
    if (pnh_.hasParam("wait_for") && !pnh_.getParam("wait_for", wait_for_)) {
      r.addError("parameter '" + r.resolved("wait_for") + "' must be a list of topic names");
    }
    for (const auto& w : wait_for_) {
      if (w != "base_pose_ground_truth" && w != "scan" && w != "RosAria/pose" &&
          w != "collisions" && w != "obstacles") {
        r.addError("parameter '" + r.resolved("wait_for") + "': '" + w +
                   "' is not one of base_pose_ground_truth, scan, RosAria/pose, collisions, "
                   "obstacles");
      }
    }
    if (pace == "realtime") {
      pace_ = Pace::kRealtime;
    } else if (pace == "factor") {
      pace_ = Pace::kFactor;
    } else if (pace == "fast") {
      pace_ = Pace::kFast;
    } else if (pace == "lockstep") {
      pace_ = Pace::kLockstep;
    } else {
      r.addError("parameter '" + r.resolved("pace") + "' = '" + pace +
                 "' must be one of realtime, factor, fast, lockstep");
    }
    if (!(rate_factor_ > 0.0))
      r.addError("parameter '" + r.resolved("rate_factor") + "' must be > 0");
    if (!(lockstep_timeout_ > 0.0)) {
      r.addError("parameter '" + r.resolved("lockstep_timeout") + "' must be > 0 (wall seconds)");
    }
    if (!(duration_ >= 0.0) && duration_ != -1.0) {
      r.addError("parameter '" + r.resolved("duration") +
                 "' must be >= 0 (or -1: the scenario's duration)");
    }
    const auto profiles = ProfileParams::names();
    if (profile != "" && std::find(profiles.begin(), profiles.end(), profile) == profiles.end()) {
      r.addError("parameter '" + r.resolved("profile") + "' must be one of " + joinNames(profiles));
    }
    if (plant != "" && plant != "nominal" && plant != "laser" && plant != "loaded") {
      r.addError("parameter '" + r.resolved("plant") + "' must be nominal, laser or loaded");
    }
    if (preset != "" && preset != "paper" && preset != "default") {
      r.addError("parameter '" + r.resolved("scenario_preset") +
                 "' must be paper, default or empty (the scenario's)");
    }

    // Per robot: its scenario (plant, laser, behaviour, initial state; the first robot's also
    // gives the world, profile and seed), an optional initial pose, and its URDF.
    struct Spec {
      std::string name, prefix, scenario_file, description;
      std::vector<double> initial_pose;
    };
    std::vector<Spec> specs;
    if (!multi) {
      specs.push_back({"robot", "", scenario_file, description_param_, {}});
      if (pnh_.hasParam("initial_pose") && !pnh_.getParam("initial_pose", initial_pose)) {
        r.addError("parameter '" + r.resolved("initial_pose") + "' must be a list [x, y, yaw]");
      }
      specs.back().initial_pose = initial_pose;
    } else {
      for (const auto& n : robot_names) {
        Spec sp{n, n + "/", "", n + "/" + description_param_, {}};
        r.get(n + "/scenario", sp.scenario_file);
        if (sp.scenario_file.empty()) {
          r.addError("parameter '" + r.resolved(n + "/scenario") + "' (robot '" + n +
                     "': its scenario file) is not set");
        }
        const std::string ip = n + "/initial_pose";
        if (pnh_.hasParam(ip) && !pnh_.getParam(ip, sp.initial_pose)) {
          r.addError("parameter '" + r.resolved(ip) + "' must be a list [x, y, yaw]");
        }
        specs.push_back(sp);
      }
    }
    for (const auto& sp : specs) {
      if (!sp.initial_pose.empty() && sp.initial_pose.size() != 3) {
        r.addError("parameter '" +
                   r.resolved(sp.prefix.empty() ? "initial_pose" : sp.prefix + "initial_pose") +
                   "' must have 3 numbers [x, y, yaw]");
      }
    }

    ScenarioOverrides ov;
    ov.profile = profile;
    ov.plant = plant;
    ov.preset = preset;
    if (seed >= 0) {
      ov.has_seed = true;
      ov.seed = static_cast<std::uint64_t>(seed);
    }
    for (const auto& sp : specs) {
      auto io = std::make_unique<RobotIo>();
      io->name = sp.name;
      io->prefix = sp.prefix;
      io->odom_frame = sp.prefix + odom_frame_;
      io->base_frame = sp.prefix + base_frame_;
      io->laser_frame = sp.prefix + laser_frame_;
      Scenario& sc = io->scenario;
      sc.trajectory = nullptr;
      try {
        if (!sp.scenario_file.empty()) {
          std::string note;
          const std::string file = resolveUserPath(sp.scenario_file, note);
          try {
            sc = loadScenario(file, ov, overrides);
          } catch (const ScenarioError& e) {
            throw ScenarioError(e.file(), e.line(), e.key(), e.problem() + note);
          }
        } else {
          if (!profile.empty()) sc.profile = ProfileParams::named(profile);
          sc.profile_name = profile.empty() ? "ideal" : profile;
          sc.plant_name = plant.empty() ? "auto" : plant;
          if (seed >= 0) sc.seed = static_cast<std::uint64_t>(seed);
          sc.resolvePlant();
        }
        if (!world_file.empty()) sc.world = loadWorld(world_file);
      } catch (const ScenarioError& e) {
        r.addError(e.what());
      } catch (const InvalidParameter& e) {
        r.addError(e.what());
      }
      // Geometry from robot_description: the URDF is the single source.
      std::string urdf;
      if (!nh_.getParam(sp.description, urdf)) {
        r.addError("parameter '" + nh_.resolveName(sp.description) +
                   "' (the robot's URDF) is not set: launch robot_state_publisher's description, "
                   "e.g. launch/simulator.launch");
      } else {
        try {
          sc.geometry = parseRobotGeometry(urdf, nh_.resolveName(sp.description));
        } catch (const RobotDescriptionError& e) {
          r.addError(e.what());
        }
      }
      robots_.push_back(std::move(io));
    }
    // One world, one noise profile and seed, one period: the first robot's scenario decides; the
    // others must agree (a silent choice would hide a mistake in a scenario pair).
    if (r.ok()) {
      const Scenario& first = robots_.front()->scenario;
      for (size_t i = 1; i < robots_.size(); ++i) {
        const Scenario& sc = robots_[i]->scenario;
        const std::string who =
            "robot '" + robots_[i]->name + "' (" + specs[i].scenario_file + "): ";
        if (world_file.empty() && !sc.world.obstacles.empty()) {
          r.addError(who +
                     "has a world; the world comes from ~world or the first robot's "
                     "scenario ('" +
                     robots_.front()->name + "')");
        }
        if (sc.profile_name != first.profile_name) {
          r.addError(who + "profile '" + sc.profile_name + "' differs from '" + first.profile_name +
                     "' of '" + robots_.front()->name +
                     "': all robots share one profile (set ~profile to override all)");
        }
        if (sc.controller.period != first.controller.period) {
          r.addError(who + "controller.period differs from the first robot's: one sim step");
        }
      }
    }
    if (!r.ok()) {
      for (const auto& e : r.errors()) ROS_FATAL("simulator_node: %s", e.c_str());
      return false;
    }
    const Scenario& first = robots_.front()->scenario;
    for (const auto& io : robots_) {
      for (const auto& w : io->scenario.warnings) ROS_WARN("simulator_node: %s", w.c_str());
      io->scenario.seed = first.seed;  // the one noise stream's seed (the summaries report it)
    }

    SimulatorParams sp;
    sp.period = first.controller.period;
    try {
      sim_ = std::make_unique<Simulator>(first.world, sp, first.profile, first.seed);
      for (size_t i = 0; i < robots_.size(); ++i) {
        const Scenario& sc = robots_[i]->scenario;
        State initial = sc.initial;
        const std::vector<double>& pose = specs[i].initial_pose;
        if (pose.size() == 3) {
          const Vec2 cp =
              controlledPointFromAxle(Vec2(pose[0], pose[1]), pose[2], sc.controller.model.a);
          initial = State{cp.x(), cp.y(), pose[2], 0.0, 0.0};
        }
        ModelParams plant_model;
        plant_model.theta = sc.plant_theta;
        plant_model.a = sc.controller.model.a;
        SimRobotParams rp = sc.sim;
        rp.substeps = sc.substeps;
        sim_->addRobot(robots_[i]->name, plant_model, rp, sc.geometry, sc.laser, initial);
      }
    } catch (const InvalidParameter& e) {
      ROS_FATAL("simulator_node: %s", e.what());
      return false;
    }
    for (auto& io : robots_) {
      const Scenario& sc = io->scenario;
      if (sc.trajectory) io->duration = sc.duration > 0.0 ? sc.duration : sc.trajectory->duration();
    }
    if (duration_ == -1.0) {
      scenario_duration_ = true;  // each robot's duration from its tracker's start (run())
      duration_ = 0.0;            // the longest of the robots' scenarios
      for (const auto& io : robots_) duration_ = std::max(duration_, io->duration);
    }
    for (auto& io : robots_) {
      if (results_dir_.empty()) break;
      if (!io->scenario.trajectory) {
        ROS_WARN(
            "simulator_node: results_dir needs a scenario with a trajectory; no results for %s",
            io->name.c_str());
        continue;
      }
      io->results_dir = multi ? results_dir_ + "/" + io->name : results_dir_;
      io->metrics = true;
      TrackingMetrics check(io->scenario.metrics);  // throws now, not at the end, when invalid
    }

    ROS_INFO(
        "simulator_node: world '%s' (%zu obstacles), %zu robot(s), profile %s, seed %llu, pace %s, "
        "period %.3f s",
        first.world.name.c_str(), first.world.obstacles.size(), robots_.size(),
        first.profile_name.c_str(), static_cast<unsigned long long>(first.seed), pace.c_str(),
        sp.period);
    for (size_t i = 0; i < robots_.size(); ++i) {
      const RobotIo* io = robots_[i].get();
      const Scenario& sc = io->scenario;
      const Pose2 p = sim_->robot(i).truePose();
      ROS_INFO(
          "simulator_node: robot '%s': plant %s, base_link at (%.3f, %.3f, %.3f), frames %s %s %s",
          io->name.c_str(),
          (sc.plant_name == "auto" ? sc.profile.default_plant : sc.plant_name).c_str(), p.x, p.y,
          p.yaw, io->odom_frame.c_str(), io->base_frame.c_str(), io->laser_frame.c_str());
    }
    for (const auto& e : r.effective()) ROS_INFO("simulator_node: %s", e.c_str());

    ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
    for (size_t i = 0; i < robots_.size(); ++i) {
      RobotIo& io = *robots_[i];
      io.cmd_sub = nh_.subscribe<geometry_msgs::Twist>(
          io.prefix + "RosAria/cmd_vel", 10,
          [this, i](const geometry_msgs::Twist::ConstPtr& m) { onCommand(i, m); },
          ros::VoidConstPtr(), hints);
      // Queues deep enough that a fast-paced run does not drop samples a recorder wants.
      io.pose_pub = nh_.advertise<nav_msgs::Odometry>(io.prefix + "RosAria/pose", 100);
      io.scan_pub = nh_.advertise<sensor_msgs::LaserScan>(io.prefix + "scan", 100);
      io.truth_pub = nh_.advertise<nav_msgs::Odometry>(io.prefix + "base_pose_ground_truth", 100);
      io.joints_pub = nh_.advertise<sensor_msgs::JointState>(io.prefix + "joint_states", 10);
      // The tracker's trajectory start (latched): the results and duration:=-1 follow it.
      io.start_sub = nh_.subscribe<std_msgs::Time>(
          io.prefix + start_topic_, 10,
          [this, i](const std_msgs::Time::ConstPtr& m) { onTrajectoryStart(i, m); });
      if (multi) {
        io.collision_pub =
            nh_.advertise<pioneer_tracking::CollisionEvent>(io.prefix + "collisions", 100, true);
      }
    }
    markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("obstacles", 1, true);
    collision_pub_ = nh_.advertise<pioneer_tracking::CollisionEvent>("collisions", 100, true);
    clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
    reset_srv_ = pnh_.advertiseService("reset", &SimulatorNode::onReset, this);
    robot_pose_srv_ = pnh_.advertiseService("set_robot_pose", &SimulatorNode::onSetRobotPose, this);
    obstacle_pose_srv_ =
        pnh_.advertiseService("set_obstacle_pose", &SimulatorNode::onSetObstaclePose, this);
    return true;
  }

  void run() {
    ros::AsyncSpinner spinner(2);
    spinner.start();
    if (pace_ == Pace::kLockstep) waitForController();
    auto wall_start = std::chrono::steady_clock::now();  // wall time of sim time 0
    std::vector<std::uint64_t> seen(robots_.size());
    while (ros::ok()) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        const bool resetting = reset_requested_;
        if (resetting) {  // between steps: the next observation is the new t = 0
          sim_->reset();
          collisions_published_ = 0;
          wall_start = std::chrono::steady_clock::now();
          ROS_INFO("simulator_node: reset to t = 0");
        }
        publishObservation();
        record();
        for (size_t i = 0; i < robots_.size(); ++i) seen[i] = robots_[i]->commands;
        if (resetting) {
          reset_requested_ = false;
          reset_done_.notify_all();
        }
      }
      if (pace_ == Pace::kLockstep) waitForCommands(seen);
      double t;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (reset_requested_) continue;  // reset before stepping on
        sim_->step();
        publishCollisions();
        t = sim_->time();
      }
      if (duration_ > 0.0 && t >= endTime() - 1e-9) break;
      if (pace_ == Pace::kRealtime || pace_ == Pace::kFactor) {
        const double factor = pace_ == Pace::kRealtime ? 1.0 : rate_factor_;
        const auto due =
            wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(t / factor));
        std::this_thread::sleep_until(due);
      }
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      publishObservation();  // the final state, so a recorder sees where the run ended
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      ROS_INFO("simulator_node: ran %.1f s of sim time in %.3f s wall (%.0fx real time)",
               sim_->time(), wall, wall > 0.0 ? sim_->time() / wall : 0.0);
      for (size_t i = 0; i < robots_.size(); ++i) writeResults(i);
    }
    spinner.stop();
  }

 private:
  /// Lockstep: waits until every robot's controller answered the observation just published (a
  /// command arrived from each) or lockstep_timeout passed (wall time; a controller that stopped
  /// answering — the watchdog then stops its robot — or none at all: the sim runs at one step per
  /// timeout, never faster than the controllers could follow). Commands are applied at the step,
  /// in robot order, so the order in which the answers arrive does not matter.
  void waitForCommands(const std::vector<std::uint64_t>& seen) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(lockstep_timeout_);
    std::unique_lock<std::mutex> lock(mutex_);
    auto missing = [&] {
      std::string m;
      for (size_t i = 0; i < robots_.size(); ++i) {
        if (robots_[i]->commands == seen[i]) m += (m.empty() ? "" : ", ") + robots_[i]->name;
      }
      return m;
    };
    while (ros::ok()) {
      bool all = true;
      for (size_t i = 0; i < robots_.size(); ++i) all = all && robots_[i]->commands != seen[i];
      if (all || reset_requested_) return;
      if (std::chrono::steady_clock::now() >= deadline) {
        ROS_WARN_THROTTLE(5.0,
                          "simulator_node: lockstep: no command within %.2f s (wall) of "
                          "the observation at t = %.2f s (%s); stepping on",
                          lockstep_timeout_, sim_->time(), missing().c_str());
        return;
      }
      cv_.wait_for(lock, std::chrono::milliseconds(10));
    }
  }

  /// The publisher of a ~wait_for topic for robot i ("obstacles" is the world's).
  const ros::Publisher& waitPublisher(const std::string& w, const RobotIo& io) const {
    if (w == "base_pose_ground_truth") return io.truth_pub;
    if (w == "scan") return io.scan_pub;
    if (w == "RosAria/pose") return io.pose_pub;
    if (w == "collisions") return io.collision_pub ? io.collision_pub : collision_pub_;
    return markers_pub_;
  }

  void waitForController() {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(startup_timeout_);
    ros::WallRate poll(200.0);
    bool connected = false;
    auto grace_end = deadline;
    while (ros::ok() && std::chrono::steady_clock::now() < deadline) {
      bool all_connected = true, all_scans = true, listeners = true;
      for (const auto& io : robots_) {
        all_connected = all_connected && io->cmd_sub.getNumPublishers() > 0 &&
                        io->pose_pub.getNumSubscribers() > 0;
        all_scans = all_scans && io->scan_pub.getNumSubscribers() > 0;
        // every topic of ~wait_for has a subscriber (a recorder, a test), for every robot
        for (const auto& w : wait_for_) {
          listeners = listeners && waitPublisher(w, *io).getNumSubscribers() > 0;
        }
      }
      if (!connected && all_connected) {
        // The controllers are there; give their other subscriptions (scan) up to 2 s to connect
        // too, so that the t = 0 scan reaches them.
        connected = true;
        grace_end = std::chrono::steady_clock::now() + std::chrono::seconds(2);
      }
      // Every subscriber the master knows of on a robot's odometry and scan is connected (a test
      // or a recorder on the same topics must not stand in for a controller that is still
      // connecting: the controller would miss the t = 0 observation and start a step late).
      if (connected && listeners &&
          ((all_scans && allRegisteredConnected()) ||
           std::chrono::steady_clock::now() > grace_end)) {
        return;
      }
      // Sim time stays at 0 until the controllers are connected, so every run starts alike.
      std::lock_guard<std::mutex> lock(mutex_);
      publishClock();
      poll.sleep();
    }
    if (ros::ok()) {
      std::string missing;
      for (const auto& io : robots_) {
        if (io->cmd_sub.getNumPublishers() == 0 || io->pose_pub.getNumSubscribers() == 0) {
          missing += (missing.empty() ? "" : ", ") + io->cmd_sub.getTopic();
        }
      }
      ROS_WARN(
          "simulator_node: lockstep: no controller connected on %s after %.0f s (wall); "
          "running without one",
          missing.empty() ? "(waiting for ~wait_for)" : missing.c_str(), startup_timeout_);
    }
  }

  /// True when, for every robot, the odometry and scan publishers are connected to as many
  /// subscribers as the master has registered for them (polled from the master's system state).
  bool allRegisteredConnected() {
    XmlRpc::XmlRpcValue req, res, payload;
    req[0] = ros::this_node::getName();
    if (!ros::master::execute("getSystemState", req, res, payload, false)) return false;
    if (payload.getType() != XmlRpc::XmlRpcValue::TypeArray || payload.size() < 2) return false;
    XmlRpc::XmlRpcValue& subs = payload[1];  // [[topic, [node, ...]], ...]
    auto registered = [&](const std::string& topic) {
      for (int i = 0; i < subs.size(); ++i) {
        if (subs[i].size() == 2 && static_cast<std::string>(subs[i][0]) == topic) {
          return subs[i][1].size();
        }
      }
      return 0;
    };
    for (const auto& io : robots_) {
      if (static_cast<int>(io->pose_pub.getNumSubscribers()) <
              registered(io->pose_pub.getTopic()) ||
          static_cast<int>(io->scan_pub.getNumSubscribers()) <
              registered(io->scan_pub.getTopic())) {
        return false;
      }
    }
    return true;
  }

  /// The tracker's trajectory started at sim time m->data (each restart anew).
  void onTrajectoryStart(size_t i, const std_msgs::Time::ConstPtr& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    RobotIo& io = *robots_[i];
    io.have_start = true;
    io.start = m->data.toSec();
    ROS_INFO("simulator_node: %sthe tracker's trajectory started at t = %.3f s (%s)%s",
             io.prefix.empty() ? "" : (io.name + ": ").c_str(), io.start,
             io.start_sub.getTopic().c_str(),
             io.metrics ? "; the results are judged from there" : "");
  }

  /// Sim time at which to stop: ~duration, or with duration:=-1 each robot's scenario duration
  /// after its tracker's start (at t = 0 until a start is known: the lockstep pace's start).
  double endTime() {
    if (!scenario_duration_) return duration_;
    std::lock_guard<std::mutex> lock(mutex_);
    double end = duration_;
    for (const auto& io : robots_) end = std::max(end, io->start + io->duration);
    return end;
  }

  /// The true state of each observation, for results_dir (judged at the end, writeResults).
  void record() {
    const double t = sim_->time();
    for (size_t i = 0; i < robots_.size(); ++i) {
      RobotIo& io = *robots_[i];
      if (!io.metrics) continue;
      const SimRobot& r = sim_->robot(i);
      io.samples.push_back({t, r.trueState(), r.setpoint().u});
      sim_->shapesFor(i, shapes_, nullptr);
      const Shape fp = r.footprintNow();
      for (const auto& sh : shapes_)
        io.min_clearance = std::min(io.min_clearance, clearance(fp, sh));
    }
  }

  void writeResults(size_t i) {
    RobotIo& io = *robots_[i];
    if (!io.metrics) return;
    if (std::system(("mkdir -p '" + io.results_dir + "'").c_str()) != 0) {
      ROS_ERROR("simulator_node: cannot create %s", io.results_dir.c_str());
      return;
    }
    // Ground truth against the trajectory as the tracker ran it: t_trajectory = t − start (start
    // 0 in lockstep, where the tracker starts at the t = 0 observation). Before the start the
    // reference is the trajectory's first point; the metrics count from the start to its end.
    if (!io.have_start) {
      ROS_WARN("simulator_node: %sno trajectory start from the tracker on %s: judged from t = 0",
               io.prefix.empty() ? "" : (io.name + ": ").c_str(), io.start_sub.getTopic().c_str());
    }
    const Trajectory& traj = *io.scenario.trajectory;
    TrackingMetrics metrics(io.scenario.metrics);
    ClosedLoopResult res;
    std::ofstream csv(io.results_dir + "/truth.csv");
    csv << "t,x,y,psi,u,omega,x_ref,y_ref,error,u_setpoint\n";
    char line[512];
    for (const auto& smp : io.samples) {
      const double tt = smp.t - io.start;
      const Vec2 ref = traj.position(std::max(tt, 0.0));
      const State& x = smp.x;
      if (tt >= -1e-9 && tt <= traj.duration() + 1e-9) metrics.add(tt, ref, x.position());
      ClosedLoopSample cs;  // the whole run's true path (cover distance, where it ended)
      cs.t = tt;
      cs.state = x;
      res.log.push_back(cs);
      std::snprintf(line, sizeof(line),
                    "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", smp.t, x.x,
                    x.y, x.psi, x.u, x.omega, ref.x(), ref.y(), (ref - x.position()).norm(),
                    smp.u_setpoint);
      csv << line;
    }
    res.summary = metrics.summary();
    for (const auto& c : sim_->collisions()) {
      if (c.robot == io.name) res.collisions.push_back(c);
    }
    res.min_clearance = io.min_clearance;
    std::ofstream js(io.results_dir + "/summary.json");
    writeRunSummaryJson(js, io.scenario, res);
    ROS_INFO("simulator_node: %s%s -> %s/{truth.csv,summary.json}",
             io.prefix.empty() ? "" : (io.name + ": ").c_str(),
             runSummaryLine(io.scenario, res).c_str(), io.results_dir.c_str());
  }

  void publishClock() {
    rosgraph_msgs::Clock c;
    c.clock = toRosTime(sim_->time());
    clock_pub_.publish(c);
  }

  void publishObservation() {
    publishClock();
    const double t = sim_->time();
    for (size_t i = 0; i < robots_.size(); ++i) publishObservation(i, t);
    if (markers_pub_.getNumSubscribers() > 0) publishMarkers(t);
  }

  void publishObservation(size_t i, double t) {
    RobotIo& io = *robots_[i];
    const ros::Time stamp = toRosTime(t);
    // The scan first, then the odometry: a controller stepping on odometry then has the scan of
    // the same instant. Like the real driver, the laser publishes whether or not anybody listens
    // (and the noise stream stays the same either way).
    sim_->scan(i, ranges_);
    sensor_msgs::LaserScan scan;
    fillScan(io.scenario.laser, ranges_, io.laser_frame, t, scan);
    io.scan_pub.publish(scan);
    const Measurement m = sim_->measure(i);

    auto odometry = [&](const std::string& frame, const Pose2& pose, const State& vel) {
      nav_msgs::Odometry o;
      o.header.stamp = stamp;
      o.header.frame_id = frame;
      o.child_frame_id = io.base_frame;
      o.pose.pose = toPoseMsg(pose);
      o.twist.twist.linear.x = vel.u;
      o.twist.twist.angular.z = vel.omega;
      return o;
    };
    const nav_msgs::Odometry odom = odometry(io.odom_frame, m.odom_base, m.measured);
    io.pose_pub.publish(odom);
    io.truth_pub.publish(odometry(map_frame_, m.true_base, m.truth));

    geometry_msgs::TransformStamped tf_odom;
    tf_odom.header = odom.header;
    tf_odom.child_frame_id = io.base_frame;
    tf_odom.transform = toTransformMsg(m.odom_base);
    // map -> odom such that map -> odom -> base_link is the ground truth (REP 105).
    geometry_msgs::TransformStamped tf_map;
    tf_map.header.stamp = stamp;
    tf_map.header.frame_id = map_frame_;
    tf_map.child_frame_id = io.odom_frame;
    tf_map.transform = toTransformMsg(m.true_base.compose(inverse(m.odom_base)));
    tf_.sendTransform({tf_map, tf_odom});

    // Wheel angles for robot_state_publisher (RViz's robot model): integrated from the true
    // motion, v_wheel = u ∓ ω·separation/2.
    const RobotGeometry& g = sim_->robot(i).geometry();
    const double dt = t - io.last_joint_time;
    if (dt > 0.0) {
      io.wheel_left += (m.truth.u - 0.5 * g.wheel_separation * m.truth.omega) * dt / g.wheel_radius;
      io.wheel_right +=
          (m.truth.u + 0.5 * g.wheel_separation * m.truth.omega) * dt / g.wheel_radius;
    }
    io.last_joint_time = t;
    sensor_msgs::JointState js;
    js.header.stamp = stamp;
    js.name = {g.left_wheel_joint, g.right_wheel_joint};
    js.position = {io.wheel_left, io.wheel_right};
    io.joints_pub.publish(js);
  }

  void publishMarkers(double t) {
    visualization_msgs::MarkerArray arr;
    const World& w = sim_->world();
    for (size_t i = 0; i < w.obstacles.size(); ++i) {
      const Obstacle& o = w.obstacles[i];
      arr.markers.push_back(shapeMarker(o.shapeAt(t), map_frame_, o.moving ? "moving" : "static",
                                        static_cast<int>(i), t, o.moving ? 0.9f : 0.4f, 0.4f,
                                        o.moving ? 0.1f : 0.4f));
    }
    markers_pub_.publish(arr);
  }

  void publishCollisions() {
    const auto& all = sim_->collisions();
    for (; collisions_published_ < all.size(); ++collisions_published_) {
      const Collision& c = all[collisions_published_];
      pioneer_tracking::CollisionEvent msg;
      msg.header.stamp = toRosTime(c.time);
      msg.header.frame_id = map_frame_;
      msg.robot = c.robot;
      msg.obstacle = c.obstacle;
      msg.position.x = c.position.x();
      msg.position.y = c.position.y();
      msg.closing_speed = c.closing_speed;
      msg.robot_at_fault = c.robot_at_fault;
      collision_pub_.publish(msg);
      for (const auto& io : robots_) {
        if (io->collision_pub && io->name == c.robot) io->collision_pub.publish(msg);
      }
      ROS_WARN(
          "simulator_node: collision at t = %.2f s%s%s with '%s' at (%.2f, %.2f), closing "
          "%.3f m/s%s",
          c.time, robots_.size() > 1 ? " of " : "", robots_.size() > 1 ? c.robot.c_str() : "",
          c.obstacle.c_str(), c.position.x(), c.position.y(), c.closing_speed,
          c.robot_at_fault ? " (robot at fault)" : "");
    }
  }

  void onCommand(size_t i, const geometry_msgs::Twist::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    // While a reset is pending, commands answer observations of the run being reset: dropped.
    if (reset_requested_) return;
    RobotIo& io = *robots_[i];
    const Command c = toCommand(*msg);
    if (!sim_->command(i, c)) {
      ++io.rejected;
      if (io.rejected == 1) {
        ROS_WARN(
            "simulator_node: ignoring a non-finite cmd_vel (%g, %g) on %s; counting them, the "
            "watchdog stops the robot",
            c.u, c.omega, io.cmd_sub.getTopic().c_str());
      }
    }
    ++io.commands;
    cv_.notify_all();
  }

  /// Resets between two steps and returns once the new t = 0 observation is published, every
  /// robot at its initial state; commands arriving meanwhile (answers to the old run) are dropped.
  bool onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
    std::unique_lock<std::mutex> lock(mutex_);
    reset_requested_ = true;
    cv_.notify_all();
    reset_done_.wait_for(lock, std::chrono::seconds(10), [&] { return !reset_requested_; });
    return true;
  }

  bool onSetRobotPose(pioneer_tracking::SetPose::Request& req,
                      pioneer_tracking::SetPose::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    const int i = req.name.empty() ? 0 : sim_->findRobot(req.name);
    res.success =
        i >= 0 && sim_->setRobotPose(static_cast<size_t>(i), Pose2{req.x, req.y, req.yaw});
    res.message = res.success ? "moved" : "no robot called '" + req.name + "'";
    return true;
  }

  bool onSetObstaclePose(pioneer_tracking::SetPose::Request& req,
                         pioneer_tracking::SetPose::Response& res) {
    std::lock_guard<std::mutex> lock(mutex_);
    res.success = sim_->setObstaclePose(req.name, Pose2{req.x, req.y, req.yaw});
    res.message = res.success ? "moved" : "no obstacle called '" + req.name + "'";
    return true;
  }

  ros::NodeHandle nh_, pnh_;
  std::unique_ptr<Simulator> sim_;
  /// In the core's robot order; one entry named "robot" without a prefix when ~robots is unset.
  std::vector<std::unique_ptr<RobotIo>> robots_;
  Pace pace_ = Pace::kLockstep;
  double rate_factor_ = 10.0;
  double lockstep_timeout_ = 1.0;
  double startup_timeout_ = 30.0;
  double duration_ = 0.0;
  std::string map_frame_ = "map", odom_frame_ = "odom", base_frame_ = "base_link",
              laser_frame_ = "laser", description_param_ = "robot_description";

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
  std::string results_dir_;
  std::string start_topic_ = "tracker/trajectory_start";
  bool scenario_duration_ = false;  ///< duration:=-1
  std::vector<std::string> wait_for_;
};

}  // namespace
}  // namespace pioneer_tracking

int main(int argc, char** argv) {
  ros::init(argc, argv, "simulator_node");
  try {
    pioneer_tracking::SimulatorNode node;
    if (!node.init()) return 1;
    node.run();
  } catch (const std::exception& e) {
    ROS_FATAL("simulator_node: %s", e.what());
    return 1;
  }
  return 0;
}
