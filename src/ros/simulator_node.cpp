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
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/transform_broadcaster.h>
#include <visualization_msgs/MarkerArray.h>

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

class SimulatorNode {
 public:
  SimulatorNode() : nh_(), pnh_("~") {}

  /// Reads and checks every parameter; false (after one ROS_FATAL line per problem) when the node
  /// must not start.
  bool init() {
    ParamReader r(pnh_);
    std::string scenario_file, world_file, pace = "lockstep", profile, plant;
    int seed = -1;
    std::vector<double> initial_pose;
    r.get("scenario", scenario_file);
    r.get("world", world_file);
    r.get("pace", pace);
    r.get("rate_factor", rate_factor_);
    r.get("lockstep_timeout", lockstep_timeout_);
    r.get("startup_timeout", startup_timeout_);
    r.get("duration", duration_);
    r.get("profile", profile);
    r.get("plant", plant);
    r.get("seed", seed);
    r.get("map_frame", map_frame_);
    r.get("odom_frame", odom_frame_);
    r.get("base_frame", base_frame_);
    r.get("laser_frame", laser_frame_);
    r.get("robot_description_param", description_param_);
    r.get("results_dir", results_dir_);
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
    if (pnh_.hasParam("initial_pose") && !pnh_.getParam("initial_pose", initial_pose)) {
      r.addError("parameter '" + r.resolved("initial_pose") + "' must be a list [x, y, yaw]");
    }
    if (!initial_pose.empty() && initial_pose.size() != 3) {
      r.addError("parameter '" + r.resolved("initial_pose") + "' must have 3 numbers [x, y, yaw]");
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
    if (profile != "" && profile != "ideal" && profile != "lab") {
      r.addError("parameter '" + r.resolved("profile") + "' must be ideal or lab");
    }
    if (plant != "" && plant != "nominal" && plant != "laser" && plant != "loaded") {
      r.addError("parameter '" + r.resolved("plant") + "' must be nominal, laser or loaded");
    }

    // The scenario (or defaults) gives the plant, profile, laser, world and initial state.
    Scenario sc;
    sc.trajectory = nullptr;
    try {
      if (!scenario_file.empty()) {
        ScenarioOverrides ov;
        ov.profile = profile;
        ov.plant = plant;
        if (seed >= 0) {
          ov.has_seed = true;
          ov.seed = static_cast<std::uint64_t>(seed);
        }
        sc = loadScenario(scenario_file, ov);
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
    if (!nh_.getParam(description_param_, urdf)) {
      r.addError("parameter '" + nh_.resolveName(description_param_) +
                 "' (the robot's URDF) is not set: launch robot_state_publisher's description, "
                 "e.g. launch/simulator.launch");
    } else {
      try {
        sc.geometry = parseRobotGeometry(urdf, nh_.resolveName(description_param_));
      } catch (const RobotDescriptionError& e) {
        r.addError(e.what());
      }
    }
    if (!r.ok()) {
      for (const auto& e : r.errors()) ROS_FATAL("simulator_node: %s", e.c_str());
      return false;
    }
    for (const auto& w : sc.warnings) ROS_WARN("simulator_node: %s", w.c_str());

    State initial = sc.initial;
    if (initial_pose.size() == 3) {
      const Vec2 cp = controlledPointFromAxle(Vec2(initial_pose[0], initial_pose[1]),
                                              initial_pose[2], sc.controller.model.a);
      initial = State{cp.x(), cp.y(), initial_pose[2], 0.0, 0.0};
    }
    SimulatorParams sp;
    sp.period = sc.controller.period;
    ModelParams plant_model;
    plant_model.theta = sc.plant_theta;
    plant_model.a = sc.controller.model.a;
    SimRobotParams rp = sc.sim;
    rp.substeps = sc.substeps;
    try {
      sim_ = std::make_unique<Simulator>(sc.world, sp, sc.profile, sc.seed);
      sim_->addRobot("robot", plant_model, rp, sc.geometry, sc.laser, initial);
    } catch (const InvalidParameter& e) {
      ROS_FATAL("simulator_node: %s", e.what());
      return false;
    }
    laser_ = sc.laser;
    scenario_ = sc;
    if (duration_ == -1.0) {
      duration_ =
          sc.trajectory ? (sc.duration > 0.0 ? sc.duration : sc.trajectory->duration()) : 0.0;
    }
    if (!results_dir_.empty() && !sc.trajectory) {
      ROS_WARN("simulator_node: results_dir needs a scenario with a trajectory; no results");
      results_dir_.clear();
    }
    if (!results_dir_.empty()) metrics_ = std::make_unique<TrackingMetrics>(sc.metrics);

    ROS_INFO(
        "simulator_node: world '%s' (%zu obstacles), plant %s, profile %s, seed %llu, pace %s, "
        "period %.3f s",
        sc.world.name.c_str(), sc.world.obstacles.size(),
        (sc.plant_name == "auto" ? sc.profile.default_plant : sc.plant_name).c_str(),
        sc.profile_name.c_str(), static_cast<unsigned long long>(sc.seed), pace.c_str(), sp.period);
    for (const auto& e : r.effective()) ROS_INFO("simulator_node: %s", e.c_str());

    ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
    cmd_sub_ = nh_.subscribe("RosAria/cmd_vel", 10, &SimulatorNode::onCommand, this, hints);
    // Queues deep enough that a fast-paced run does not drop samples a recorder wants.
    pose_pub_ = nh_.advertise<nav_msgs::Odometry>("RosAria/pose", 100);
    scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", 100);
    truth_pub_ = nh_.advertise<nav_msgs::Odometry>("base_pose_ground_truth", 100);
    markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("obstacles", 1, true);
    collision_pub_ = nh_.advertise<pioneer_tracking::CollisionEvent>("collisions", 100, true);
    clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
    joints_pub_ = nh_.advertise<sensor_msgs::JointState>("joint_states", 10);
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
    while (ros::ok()) {
      std::uint64_t seen;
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
        seen = commands_received_;
        if (resetting) {
          reset_requested_ = false;
          reset_done_.notify_all();
        }
      }
      if (pace_ == Pace::kLockstep) waitForCommand(seen);
      double t;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (reset_requested_) continue;  // reset before stepping on
        sim_->step();
        publishCollisions();
        t = sim_->time();
      }
      if (duration_ > 0.0 && t >= duration_ - 1e-9) break;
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
      writeResults();
    }
    spinner.stop();
  }

 private:
  /// Lockstep: waits until the controller answered the observation just published (a command
  /// arrived) or lockstep_timeout passed (wall time; a controller that stopped answering — the
  /// watchdog then stops the robot — or none at all: the sim runs at one step per timeout, never
  /// faster than the controller could follow).
  void waitForCommand(std::uint64_t seen) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(lockstep_timeout_);
    std::unique_lock<std::mutex> lock(mutex_);
    while (commands_received_ == seen && ros::ok()) {
      if (reset_requested_) return;
      if (std::chrono::steady_clock::now() >= deadline) {
        ROS_WARN_THROTTLE(5.0,
                          "simulator_node: lockstep: no command within %.2f s (wall) of "
                          "the observation at t = %.2f s; stepping on",
                          lockstep_timeout_, sim_->time());
        return;
      }
      cv_.wait_for(lock, std::chrono::milliseconds(10));
    }
  }

  void waitForController() {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(startup_timeout_);
    ros::WallRate poll(200.0);
    bool connected = false;
    auto grace_end = deadline;
    while (ros::ok() && std::chrono::steady_clock::now() < deadline) {
      if (!connected && cmd_sub_.getNumPublishers() > 0 && pose_pub_.getNumSubscribers() > 0) {
        // The controller is there; give its other subscriptions (scan) up to 2 s to connect too,
        // so that the t = 0 scan reaches it.
        connected = true;
        grace_end = std::chrono::steady_clock::now() + std::chrono::seconds(2);
      }
      bool listeners = true;  // every topic of ~wait_for has a subscriber (a recorder, a test)
      for (const auto& w : wait_for_) {
        const ros::Publisher& p = w == "base_pose_ground_truth" ? truth_pub_
                                  : w == "scan"                 ? scan_pub_
                                  : w == "RosAria/pose"         ? pose_pub_
                                  : w == "collisions"           ? collision_pub_
                                                                : markers_pub_;
        listeners = listeners && p.getNumSubscribers() > 0;
      }
      if (connected && listeners &&
          (scan_pub_.getNumSubscribers() > 0 || std::chrono::steady_clock::now() > grace_end)) {
        return;
      }
      // Sim time stays at 0 until the controller is connected, so every run starts alike.
      std::lock_guard<std::mutex> lock(mutex_);
      publishClock();
      poll.sleep();
    }
    if (ros::ok()) {
      ROS_WARN(
          "simulator_node: lockstep: no controller connected on %s after %.0f s (wall); "
          "running without one",
          cmd_sub_.getTopic().c_str(), startup_timeout_);
    }
  }

  /// Ground truth against the scenario's trajectory (started at t = 0, as the tracker does at its
  /// first odometry in lockstep), for results_dir.
  void record() {
    if (!metrics_) return;
    const double t = sim_->time();
    const SimRobot& r = sim_->robot(0);
    const State& x = r.trueState();
    const Vec2 ref = scenario_.trajectory->position(t);
    if (t <= scenario_.trajectory->duration() + 1e-9) metrics_->add(t, ref, x.position());
    std::vector<Shape> shapes;
    sim_->shapesFor(0, shapes, nullptr);
    const Shape fp = r.footprintNow();
    for (const auto& sh : shapes) min_clearance_ = std::min(min_clearance_, clearance(fp, sh));
    char line[512];
    std::snprintf(
        line, sizeof(line), "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", t, x.x,
        x.y, x.psi, x.u, x.omega, ref.x(), ref.y(), (ref - x.position()).norm(), r.setpoint().u);
    rows_ += line;
  }

  void writeResults() {
    if (!metrics_) return;
    if (std::system(("mkdir -p '" + results_dir_ + "'").c_str()) != 0) {
      ROS_ERROR("simulator_node: cannot create %s", results_dir_.c_str());
      return;
    }
    std::ofstream csv(results_dir_ + "/truth.csv");
    csv << "t,x,y,psi,u,omega,x_ref,y_ref,error,u_setpoint\n" << rows_;
    ClosedLoopResult res;
    res.summary = metrics_->summary();
    res.collisions = sim_->collisions();
    res.min_clearance = min_clearance_;
    std::ofstream js(results_dir_ + "/summary.json");
    writeRunSummaryJson(js, scenario_, res);
    ROS_INFO("simulator_node: %s -> %s/{truth.csv,summary.json}",
             runSummaryLine(scenario_, res).c_str(), results_dir_.c_str());
  }

  void publishClock() {
    rosgraph_msgs::Clock c;
    c.clock = toRosTime(sim_->time());
    clock_pub_.publish(c);
  }

  void publishObservation() {
    publishClock();
    const double t = sim_->time();
    const ros::Time stamp = toRosTime(t);
    // The scan first, then the odometry: a controller stepping on odometry then has the scan of
    // the same instant. Like the real driver, the laser publishes whether or not anybody listens
    // (and the noise stream stays the same either way).
    sim_->scan(0, ranges_);
    sensor_msgs::LaserScan scan;
    fillScan(laser_, ranges_, laser_frame_, t, scan);
    scan_pub_.publish(scan);
    const Measurement m = sim_->measure(0);

    auto odometry = [&](const std::string& frame, const Pose2& pose, const State& vel) {
      nav_msgs::Odometry o;
      o.header.stamp = stamp;
      o.header.frame_id = frame;
      o.child_frame_id = base_frame_;
      o.pose.pose = toPoseMsg(pose);
      o.twist.twist.linear.x = vel.u;
      o.twist.twist.angular.z = vel.omega;
      return o;
    };
    const nav_msgs::Odometry odom = odometry(odom_frame_, m.odom_base, m.measured);
    pose_pub_.publish(odom);
    truth_pub_.publish(odometry(map_frame_, m.true_base, m.truth));

    geometry_msgs::TransformStamped tf_odom;
    tf_odom.header = odom.header;
    tf_odom.child_frame_id = base_frame_;
    tf_odom.transform = toTransformMsg(m.odom_base);
    // map -> odom such that map -> odom -> base_link is the ground truth (REP 105).
    geometry_msgs::TransformStamped tf_map;
    tf_map.header.stamp = stamp;
    tf_map.header.frame_id = map_frame_;
    tf_map.child_frame_id = odom_frame_;
    tf_map.transform = toTransformMsg(m.true_base.compose(inverse(m.odom_base)));
    tf_.sendTransform({tf_map, tf_odom});

    if (markers_pub_.getNumSubscribers() > 0) publishMarkers(t);
    // Wheel angles for robot_state_publisher (RViz's robot model): integrated from the true
    // motion, v_wheel = u ∓ ω·separation/2.
    const RobotGeometry& g = sim_->robot(0).geometry();
    const double dt = t - last_joint_time_;
    if (dt > 0.0) {
      wheel_left_ += (m.truth.u - 0.5 * g.wheel_separation * m.truth.omega) * dt / g.wheel_radius;
      wheel_right_ += (m.truth.u + 0.5 * g.wheel_separation * m.truth.omega) * dt / g.wheel_radius;
    }
    last_joint_time_ = t;
    sensor_msgs::JointState js;
    js.header.stamp = stamp;
    js.name = {g.left_wheel_joint, g.right_wheel_joint};
    js.position = {wheel_left_, wheel_right_};
    joints_pub_.publish(js);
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
      ROS_WARN(
          "simulator_node: collision at t = %.2f s with '%s' at (%.2f, %.2f), closing %.3f m/s%s",
          c.time, c.obstacle.c_str(), c.position.x(), c.position.y(), c.closing_speed,
          c.robot_at_fault ? " (robot at fault)" : "");
    }
  }

  void onCommand(const geometry_msgs::Twist::ConstPtr& msg) {
    std::lock_guard<std::mutex> lock(mutex_);
    // While a reset is pending, commands answer observations of the run being reset: dropped.
    if (reset_requested_) return;
    const Command c = toCommand(*msg);
    if (!sim_->command(0, c)) {
      ++rejected_;
      if (rejected_ == 1) {
        ROS_WARN(
            "simulator_node: ignoring a non-finite cmd_vel (%g, %g); counting them, the "
            "watchdog stops the robot",
            c.u, c.omega);
      }
    }
    ++commands_received_;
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
  LaserParams laser_;
  Pace pace_ = Pace::kLockstep;
  double rate_factor_ = 10.0;
  double lockstep_timeout_ = 1.0;
  double startup_timeout_ = 30.0;
  double duration_ = 0.0;
  std::string map_frame_ = "map", odom_frame_ = "odom", base_frame_ = "base_link",
              laser_frame_ = "laser", description_param_ = "robot_description";

  ros::Subscriber cmd_sub_;
  ros::Publisher pose_pub_, scan_pub_, truth_pub_, markers_pub_, collision_pub_, clock_pub_,
      joints_pub_;
  double wheel_left_ = 0.0, wheel_right_ = 0.0, last_joint_time_ = 0.0;
  ros::ServiceServer reset_srv_, robot_pose_srv_, obstacle_pose_srv_;
  tf2_ros::TransformBroadcaster tf_;

  std::mutex mutex_;
  std::condition_variable cv_;
  std::condition_variable reset_done_;
  std::uint64_t commands_received_ = 0;
  std::uint64_t rejected_ = 0;
  size_t collisions_published_ = 0;
  bool reset_requested_ = false;
  std::vector<double> ranges_;
  std::string results_dir_;
  std::vector<std::string> wait_for_;
  Scenario scenario_;
  std::unique_ptr<TrackingMetrics> metrics_;
  std::string rows_;
  double min_clearance_ = kInf;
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
