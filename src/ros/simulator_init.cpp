// simulator_node start-up: reading, checking, building (per-robot specs, scenarios, cross-checks,
// the core Simulator), result folders, logging and connecting — in that order.
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>

#include "pioneer_tracking/CollisionEvent.h"
#include "pioneer_tracking/io/robot_description.hpp"
#include "pioneer_tracking/io/scenario_loader.hpp"
#include "pioneer_tracking/ros/param_reader.hpp"
#include "pioneer_tracking/ros/simulator_node.hpp"

namespace pioneer_tracking {

bool SimulatorNode::init() {
  ParamReader r(pnh_);
  if (!readParams(r)) return false;
  buildSpecs(r);
  loadScenarios(r);
  crossCheck(r);
  if (refuse(r)) return false;
  if (!buildSimulator()) return false;
  prepareResults();
  logStart(r);
  connect();
  return true;
}

bool SimulatorNode::refuse(const ParamReader& r) const {
  for (const auto& e : r.errors()) ROS_FATAL("simulator_node: %s", e.c_str());
  return !r.ok();
}

bool SimulatorNode::readParams(ParamReader& r) {
  readSimulatorParams(r, pnh_, p_);
  checkRobotNames(r);
  if (refuse(r)) return false;  // the names become parameter names below: stop before using them
  multi_ = !p_.robots.empty();
  checkModes(r);
  checkSimulatorParams(r, p_);
  // A value the table refuses (a profile or plant that does not exist) would be refused again,
  // in other words, by the scenario's building: one line is enough.
  return !refuse(r);
}

void SimulatorNode::checkRobotNames(ParamReader& r) {
  const std::vector<std::string>& names = p_.robots;
  for (size_t i = 0; i < names.size(); ++i) {
    const std::string& n = names[i];
    if (!validRobotName(n)) {
      r.addError("parameter '" + r.resolved("robots") + "': '" + n +
                 "' is not a namespace of one segment (a letter, then letters, digits, _)");
    }
    for (size_t j = 0; j < i; ++j) {
      if (names[j] == n) {
        r.addError("parameter '" + r.resolved("robots") + "': '" + n + "' appears twice");
      }
    }
  }
}

void SimulatorNode::checkModes(ParamReader& r) {
  if (multi_ && (!p_.scenario.empty() || pnh_.hasParam("initial_pose"))) {
    r.addError("parameters '" + r.resolved("scenario") + "' and '" + r.resolved("initial_pose") +
               "' are per robot when '" + r.resolved("robots") +
               "' is set: use ~ROBOT/scenario and ~ROBOT/initial_pose");
  }
  if (p_.pace == "realtime") {
    pace_ = Pace::kRealtime;
  } else if (p_.pace == "factor") {
    pace_ = Pace::kFactor;
  } else if (p_.pace == "fast") {
    pace_ = Pace::kFast;
  } else {
    pace_ = Pace::kLockstep;  // or refused by the table's rule
  }
}

// Per robot: its scenario (plant, laser, behaviour, initial state; the first robot's also gives
// the world, profile and seed), an optional initial pose, and its URDF.
void SimulatorNode::buildSpecs(ParamReader& r) {
  if (!multi_) {
    specs_.push_back({"robot", "", p_.scenario, p_.robot_description_param, {}});
    if (pnh_.hasParam("initial_pose") &&
        !pnh_.getParam("initial_pose", specs_.back().initial_pose)) {
      r.addError("parameter '" + r.resolved("initial_pose") + "' must be a list [x, y, yaw]");
    }
  } else {
    for (const auto& n : p_.robots) {
      Spec sp{n, n + "/", "", n + "/" + p_.robot_description_param, {}};
      r.get(n + "/scenario", sp.scenario_file);
      if (sp.scenario_file.empty()) {
        r.addError("parameter '" + r.resolved(n + "/scenario") + "' (robot '" + n +
                   "': its scenario file) is not set");
      }
      const std::string ip = n + "/initial_pose";
      if (pnh_.hasParam(ip) && !pnh_.getParam(ip, sp.initial_pose)) {
        r.addError("parameter '" + r.resolved(ip) + "' must be a list [x, y, yaw]");
      }
      specs_.push_back(sp);
    }
  }
  for (const auto& sp : specs_) {
    if (!sp.initial_pose.empty() && sp.initial_pose.size() != 3) {
      r.addError("parameter '" +
                 r.resolved(sp.prefix.empty() ? "initial_pose" : sp.prefix + "initial_pose") +
                 "' must have 3 numbers [x, y, yaw]");
    }
  }
}

void SimulatorNode::loadScenarios(ParamReader& r) {
  for (const auto& sp : specs_) {
    auto io = std::make_unique<RobotIo>();
    io->name = sp.name;
    io->prefix = sp.prefix;
    io->odom_frame = sp.prefix + p_.odom_frame;
    io->base_frame = sp.prefix + p_.base_frame;
    io->laser_frame = sp.prefix + p_.laser_frame;
    io->scenario.trajectory = nullptr;
    loadScenario(r, sp, io->scenario);
    loadGeometry(r, sp, io->scenario);
    robots_.push_back(std::move(io));
  }
}

void SimulatorNode::loadScenario(ParamReader& r, const Spec& sp, Scenario& sc) {
  ScenarioOverrides ov;
  ov.profile = p_.profile;
  ov.plant = p_.plant;
  ov.preset = p_.scenario_preset;
  if (p_.seed >= 0) {
    ov.has_seed = true;
    ov.seed = static_cast<std::uint64_t>(p_.seed);
  }
  try {
    if (!sp.scenario_file.empty()) {
      std::string note;
      const std::string file = resolveUserPath(sp.scenario_file, note);
      try {
        sc = pioneer_tracking::loadScenario(file, ov, p_.scenario_overrides);
      } catch (const ScenarioError& e) {
        throw ScenarioError(e.file(), e.line(), e.key(), e.problem() + note);
      }
    } else {
      if (!p_.profile.empty()) sc.profile = ProfileParams::named(p_.profile);
      sc.profile_name = p_.profile.empty() ? "ideal" : p_.profile;
      sc.plant_name = p_.plant.empty() ? "auto" : p_.plant;
      if (p_.seed >= 0) sc.seed = static_cast<std::uint64_t>(p_.seed);
      sc.resolvePlant();
    }
    if (!p_.world.empty()) sc.world = loadWorld(p_.world);
  } catch (const ScenarioError& e) {
    r.addError(e.what());
  } catch (const InvalidParameter& e) {
    r.addError(e.what());
  }
}

// Geometry from robot_description: the URDF is the single source.
void SimulatorNode::loadGeometry(ParamReader& r, const Spec& sp, Scenario& sc) {
  std::string urdf;
  if (!nh_.getParam(sp.description, urdf)) {
    r.addError("parameter '" + nh_.resolveName(sp.description) +
               "' (the robot's URDF) is not set: launch robot_state_publisher's description, "
               "e.g. launch/simulator.launch");
    return;
  }
  try {
    sc.geometry = parseRobotGeometry(urdf, nh_.resolveName(sp.description));
  } catch (const RobotDescriptionError& e) {
    r.addError(e.what());
  }
}

// One world, one noise profile and seed, one period: the first robot's scenario decides; the
// others must agree (a silent choice would hide a mistake in a scenario pair).
void SimulatorNode::crossCheck(ParamReader& r) {
  if (!r.ok()) return;
  const Scenario& first = robots_.front()->scenario;
  for (size_t i = 1; i < robots_.size(); ++i) {
    const Scenario& sc = robots_[i]->scenario;
    const std::string who = "robot '" + robots_[i]->name + "' (" + specs_[i].scenario_file + "): ";
    if (p_.world.empty() && !sc.world.obstacles.empty()) {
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

bool SimulatorNode::buildSimulator() {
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
      const std::vector<double>& pose = specs_[i].initial_pose;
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
  return true;
}

void SimulatorNode::prepareResults() {
  for (auto& io : robots_) {
    const Scenario& sc = io->scenario;
    if (sc.trajectory) io->duration = sc.duration > 0.0 ? sc.duration : sc.trajectory->duration();
  }
  if (p_.duration == -1.0) {
    scenario_duration_ = true;  // each robot's duration from its tracker's start (run())
    p_.duration = 0.0;          // the longest of the robots' scenarios
    for (const auto& io : robots_) p_.duration = std::max(p_.duration, io->duration);
  }
  for (auto& io : robots_) {
    if (p_.results_dir.empty()) break;
    if (!io->scenario.trajectory) {
      ROS_WARN("simulator_node: results_dir needs a scenario with a trajectory; no results for %s",
               io->name.c_str());
      continue;
    }
    io->results_dir = multi_ ? p_.results_dir + "/" + io->name : p_.results_dir;
    io->metrics = true;
    TrackingMetrics check(io->scenario.metrics);  // throws now, not at the end, when invalid
  }
}

void SimulatorNode::logStart(const ParamReader& r) {
  const Scenario& first = robots_.front()->scenario;
  ROS_INFO(
      "simulator_node: world '%s' (%zu obstacles), %zu robot(s), profile %s, seed %llu, pace %s, "
      "period %.3f s",
      first.world.name.c_str(), first.world.obstacles.size(), robots_.size(),
      first.profile_name.c_str(), static_cast<unsigned long long>(first.seed), p_.pace.c_str(),
      sim_->period());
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
}

void SimulatorNode::connect() {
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
        io.prefix + p_.trajectory_start_topic, 10,
        [this, i](const std_msgs::Time::ConstPtr& m) { onTrajectoryStart(i, m); });
    if (multi_) {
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
}

}  // namespace pioneer_tracking
