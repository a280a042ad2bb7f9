// simulator_node's loop: the paces (lockstep waits for every robot's command), the start-up wait
// for the controllers, and the callbacks (commands, reset, poses, the tracker's start).
#include <ros/master.h>

#include <algorithm>
#include <thread>

#include "pioneer_tracking/ros/conversions.hpp"
#include "pioneer_tracking/ros/simulator_node.hpp"

namespace pioneer_tracking {

void SimulatorNode::run() {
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
      recordStep();
      publishCollisions();
      t = sim_->time();
    }
    if (p_.duration > 0.0 && t >= endTime() - 1e-9) break;
    sleepToPace(t, wall_start);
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

void SimulatorNode::sleepToPace(double t, std::chrono::steady_clock::time_point wall_start) const {
  if (pace_ != Pace::kRealtime && pace_ != Pace::kFactor) return;
  const double factor = pace_ == Pace::kRealtime ? 1.0 : p_.rate_factor;
  const auto due = wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(t / factor));
  std::this_thread::sleep_until(due);
}

/// Lockstep: waits until every robot's controller answered the observation just published (a
/// command arrived from each) or lockstep_timeout passed (wall time; a controller that stopped
/// answering — the watchdog then stops its robot — or none at all: the sim runs at one step per
/// timeout, never faster than the controllers could follow). Commands are applied at the step,
/// in robot order, so the order in which the answers arrive does not matter.
void SimulatorNode::waitForCommands(const std::vector<std::uint64_t>& seen) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(p_.lockstep_timeout);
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
                        p_.lockstep_timeout, sim_->time(), missing().c_str());
      return;
    }
    cv_.wait_for(lock, std::chrono::milliseconds(10));
  }
}

/// The publisher of a ~wait_for topic for robot i ("obstacles" is the world's).
const ros::Publisher& SimulatorNode::waitPublisher(const std::string& w, const RobotIo& io) const {
  if (w == "base_pose_ground_truth") return io.truth_pub;
  if (w == "scan") return io.scan_pub;
  if (w == "RosAria/pose") return io.pose_pub;
  if (w == "collisions") return io.collision_pub ? io.collision_pub : collision_pub_;
  return markers_pub_;
}

void SimulatorNode::waitForController() {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(p_.startup_timeout);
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
      for (const auto& w : p_.wait_for) {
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
        ((all_scans && allRegisteredConnected()) || std::chrono::steady_clock::now() > grace_end)) {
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
        missing.empty() ? "(waiting for ~wait_for)" : missing.c_str(), p_.startup_timeout);
  }
}

/// True when, for every robot, the odometry and scan publishers are connected to as many
/// subscribers as the master has registered for them (polled from the master's system state).
bool SimulatorNode::allRegisteredConnected() {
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
    if (static_cast<int>(io->pose_pub.getNumSubscribers()) < registered(io->pose_pub.getTopic()) ||
        static_cast<int>(io->scan_pub.getNumSubscribers()) < registered(io->scan_pub.getTopic())) {
      return false;
    }
  }
  return true;
}

/// Sim time at which to stop: ~duration, or with duration:=-1 each robot's scenario duration
/// after its tracker's start (at t = 0 until a start is known: the lockstep pace's start).
double SimulatorNode::endTime() {
  if (!scenario_duration_) return p_.duration;
  std::lock_guard<std::mutex> lock(mutex_);
  double end = p_.duration;
  for (const auto& io : robots_) end = std::max(end, io->start + io->duration);
  return end;
}

/// The tracker's trajectory started at sim time m->data (each restart anew).
void SimulatorNode::onTrajectoryStart(size_t i, const std_msgs::Time::ConstPtr& m) {
  std::lock_guard<std::mutex> lock(mutex_);
  RobotIo& io = *robots_[i];
  io.have_start = true;
  io.start = m->data.toSec();
  ROS_INFO("simulator_node: %sthe tracker's trajectory started at t = %.3f s (%s)%s",
           io.prefix.empty() ? "" : (io.name + ": ").c_str(), io.start,
           io.start_sub.getTopic().c_str(),
           io.metrics ? "; the results are judged from there" : "");
}

void SimulatorNode::onCommand(size_t i, const geometry_msgs::Twist::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  // While a reset is pending, commands answer observations of the run being reset: dropped.
  if (reset_requested_) return;
  RobotIo& io = *robots_[i];
  const Command c = toCommand(*msg);
  if (sim_->command(i, c)) {
    io.command = c;
  } else {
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
bool SimulatorNode::onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  std::unique_lock<std::mutex> lock(mutex_);
  reset_requested_ = true;
  cv_.notify_all();
  reset_done_.wait_for(lock, std::chrono::seconds(10), [&] { return !reset_requested_; });
  return true;
}

bool SimulatorNode::onSetRobotPose(pioneer_tracking::SetPose::Request& req,
                                   pioneer_tracking::SetPose::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  const int i = req.name.empty() ? 0 : sim_->findRobot(req.name);
  res.success = i >= 0 && sim_->setRobotPose(static_cast<size_t>(i), Pose2{req.x, req.y, req.yaw});
  res.message = res.success ? "moved" : "no robot called '" + req.name + "'";
  return true;
}

bool SimulatorNode::onSetObstaclePose(pioneer_tracking::SetPose::Request& req,
                                      pioneer_tracking::SetPose::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  res.success = sim_->setObstaclePose(req.name, Pose2{req.x, req.y, req.yaw});
  res.message = res.success ? "moved" : "no obstacle called '" + req.name + "'";
  return true;
}

}  // namespace pioneer_tracking
