// The end-to-end latency probe of the ROS benchmark (scripts/bench_ros.sh), a nodelet
// (pioneer_tracking/LatencyProbe): in the tracker's manager it talks to TrackerNodelet
// intra-process (messages passed as shared pointers, no serialisation on the probe's side); run
// with `nodelet standalone` it is a process of its own and talks to tracker_node over TCP.
//
// It stands in for the robot: the core's simulator (the scenario `~scenario`: plant, world, laser)
// steps at `~rate` (10 Hz) on wall time; every cycle it publishes a scan and the odometry of the
// same instant with the same stamp (ros::Time::now()), as the simulator does, and measures on the
// steady clock the time from just before the odometry is published to the arrival of the answering
// cmd_vel — what a driver would see. The command is applied to the simulated robot, so the loop is
// closed and the tracker does its real work (obstacles, force field). `~relay: true` turns it into
// the other end of a bare round trip instead: it answers every odometry with a Twist at once (the
// transport's share, without the tracker).
//
// After `~warmup` + `~cycles` cycles it writes `~output` (JSON: the latencies in µs, the counts of
// cycles without an answer, of extra commands and of non-finite or out-of-limit commands) and asks
// the process to shut down. Nothing here is a test: the harness check only asks for finite answers.
#pragma once

#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <nodelet/nodelet.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "pioneer_tracking/io/scenario_loader.hpp"
#include "pioneer_tracking/sim/simulator.hpp"

namespace pioneer_tracking {

class LatencyProbe : public nodelet::Nodelet {
 private:
  using Clock = std::chrono::steady_clock;

  /// Reads ~relay, ~scenario, ~rate, ~cycles, ~warmup, ~output, ~startup_timeout; connects.
  void onInit() override;
  /// Relay: one Twist per odometry, at once.
  void onRelayOdometry(const nav_msgs::Odometry::ConstPtr& msg);
  void onRelayScan(const sensor_msgs::LaserScan::ConstPtr&) {}
  /// One cycle: the command applied, the simulator stepped, a scan and an odometry sent.
  void onTick(const ros::WallTimerEvent&);
  /// The answer to a cycle: its latency, or counted as extra / bad.
  void onCommand(const geometry_msgs::Twist::ConstPtr& msg);
  /// The counts and latencies logged and written to ~output; the process shuts down.
  void finish();

  bool relay_ = false;
  int cycles_ = 2000, warmup_ = 20;
  double startup_timeout_ = 30.0;
  std::string output_;
  Scenario sc_;
  std::unique_ptr<Simulator> sim_;
  std::vector<double> ranges_;
  ros::Publisher scan_pub_, odom_pub_, cmd_pub_;
  ros::Subscriber cmd_sub_, odom_sub_, scan_sub_;
  ros::WallTimer timer_;
  ros::WallTime started_;
  std::mutex mutex_;
  int cycle_ = 0, missing_ = 0, extra_ = 0, bad_ = 0;
  bool pending_ = false, done_ = false;
  Clock::time_point sent_;
  Command last_cmd_;
  std::vector<double> latencies_;
};

}  // namespace pioneer_tracking
