#include "pioneer_tracking/ros/latency_probe.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <pluginlib/class_list_macros.hpp>

#include "pioneer_tracking/ros/conversions.hpp"

namespace pioneer_tracking {

void LatencyProbe::onInit() {
  ros::NodeHandle& nh = getNodeHandle();
  ros::NodeHandle& pnh = getPrivateNodeHandle();
  pnh.param("relay", relay_, false);
  if (relay_) {
    cmd_pub_ = nh.advertise<geometry_msgs::Twist>("RosAria/cmd_vel", 10);
    odom_sub_ = nh.subscribe("RosAria/pose", 10, &LatencyProbe::onRelayOdometry, this,
                             ros::TransportHints().tcpNoDelay());
    // The scans are received too (and dropped), so the probe sends what it sends the tracker.
    scan_sub_ = nh.subscribe("scan", 10, &LatencyProbe::onRelayScan, this,
                             ros::TransportHints().tcpNoDelay());
    NODELET_INFO("latency probe: relay (RosAria/pose -> RosAria/cmd_vel)");
    return;
  }
  std::string scenario;
  double rate = 10.0;
  pnh.param("scenario", scenario, std::string());
  pnh.param("rate", rate, 10.0);
  pnh.param("cycles", cycles_, 2000);
  pnh.param("warmup", warmup_, 20);
  pnh.param("output", output_, std::string());
  pnh.param("startup_timeout", startup_timeout_, 30.0);
  try {
    sc_ = loadScenario(scenario);
  } catch (const std::exception& e) {
    NODELET_FATAL("latency probe: %s", e.what());
    ros::requestShutdown();
    return;
  }
  const ClosedLoopConfig cfg = sc_.closedLoopConfig();
  SimulatorParams sp;
  sp.period = sc_.controller.period;
  sim_ = std::make_unique<Simulator>(cfg.world, sp, cfg.profile, cfg.seed);
  sim_->addRobot("robot", cfg.plant, cfg.robot, cfg.geometry, cfg.laser_params, cfg.initial);
  scan_pub_ = nh.advertise<sensor_msgs::LaserScan>("scan", 10);
  odom_pub_ = nh.advertise<nav_msgs::Odometry>("RosAria/pose", 10);
  cmd_sub_ = nh.subscribe("RosAria/cmd_vel", 10, &LatencyProbe::onCommand, this,
                          ros::TransportHints().tcpNoDelay());
  latencies_.reserve(static_cast<std::size_t>(cycles_));
  started_ = ros::WallTime::now();
  timer_ = nh.createWallTimer(ros::WallDuration(1.0 / rate), &LatencyProbe::onTick, this);
}

void LatencyProbe::onRelayOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
  (void)msg;
  cmd_pub_.publish(geometry_msgs::TwistConstPtr(new geometry_msgs::Twist));
}

void LatencyProbe::onTick(const ros::WallTimerEvent&) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (done_) return;
  // Wait until the tracker is connected both ways before the first cycle.
  if (cycle_ == 0 && (odom_pub_.getNumSubscribers() == 0 || scan_pub_.getNumSubscribers() == 0 ||
                      cmd_sub_.getNumPublishers() == 0)) {
    if ((ros::WallTime::now() - started_).toSec() > startup_timeout_) {
      NODELET_ERROR("latency probe: no tracker connected within %.0f s", startup_timeout_);
      finish();
    }
    return;
  }
  if (pending_) ++missing_;  // the previous cycle's odometry got no answer within the period
  if (cycle_ > 0) {
    sim_->command(0, last_cmd_);
    sim_->step();
  }
  if (cycle_ >= warmup_ + cycles_) {
    finish();
    return;
  }
  const Measurement m = sim_->measure(0);
  sim_->scan(0, ranges_);
  const ros::Time stamp = ros::Time::now();
  sensor_msgs::LaserScanPtr scan(new sensor_msgs::LaserScan);
  fillScan(sc_.laser, ranges_, "laser", stamp.toSec(), *scan);
  scan->header.stamp = stamp;
  nav_msgs::OdometryPtr odom(new nav_msgs::Odometry);
  odom->header.stamp = stamp;
  odom->header.frame_id = "odom";
  odom->child_frame_id = "base_link";
  odom->pose.pose = toPoseMsg(m.odom_base);
  odom->twist.twist.linear.x = m.measured.u;
  odom->twist.twist.angular.z = m.measured.omega;
  scan_pub_.publish(sensor_msgs::LaserScanConstPtr(scan));
  pending_ = true;
  sent_ = Clock::now();
  odom_pub_.publish(nav_msgs::OdometryConstPtr(odom));
  ++cycle_;
}

void LatencyProbe::onCommand(const geometry_msgs::Twist::ConstPtr& msg) {
  const Clock::time_point now = Clock::now();
  std::lock_guard<std::mutex> lock(mutex_);
  if (done_ || sim_ == nullptr) return;
  const Command c = toCommand(*msg);
  const bool finite = c.isFinite() && std::isfinite(msg->linear.y) &&
                      std::isfinite(msg->linear.z) && std::isfinite(msg->angular.x) &&
                      std::isfinite(msg->angular.y);
  const bool limited = finite && std::abs(c.u) <= sc_.controller.u_max + 1e-9 &&
                       std::abs(c.omega) <= sc_.controller.omega_max + 1e-9;
  if (!finite || !limited) ++bad_;
  if (!pending_) {
    ++extra_;  // not the answer to a cycle (e.g. the tracker's watchdog)
    return;
  }
  pending_ = false;
  last_cmd_ = finite ? c : Command{};
  if (cycle_ > warmup_)
    latencies_.push_back(std::chrono::duration<double, std::micro>(now - sent_).count());
}

void LatencyProbe::finish() {
  done_ = true;
  timer_.stop();
  std::vector<double> sorted = latencies_;
  std::sort(sorted.begin(), sorted.end());
  auto quantile = [&](double q) {
    if (sorted.empty()) return std::nan("");
    return sorted[std::min(sorted.size() - 1,
                           static_cast<std::size_t>(q * static_cast<double>(sorted.size())))];
  };
  NODELET_INFO(
      "latency probe: %zu answered cycles, median %.1f us, p99 %.1f us, max %.1f us; %d without "
      "an answer, %d extra commands, %d bad commands",
      sorted.size(), quantile(0.5), quantile(0.99), sorted.empty() ? std::nan("") : sorted.back(),
      missing_, extra_, bad_);
  if (!output_.empty()) {
    std::ofstream f(output_ + ".tmp");
    f << "{\"cycles\": " << cycles_ << ", \"warmup\": " << warmup_
      << ", \"answered\": " << sorted.size() << ", \"missing\": " << missing_
      << ", \"extra\": " << extra_ << ", \"bad\": " << bad_ << ", \"latency_us\": [";
    for (std::size_t i = 0; i < latencies_.size(); ++i) f << (i ? ", " : "") << latencies_[i];
    f << "]}\n";
    f.close();
    std::rename((output_ + ".tmp").c_str(), output_.c_str());
  }
  ros::requestShutdown();
}

}  // namespace pioneer_tracking

PLUGINLIB_EXPORT_CLASS(pioneer_tracking::LatencyProbe, nodelet::Nodelet)
