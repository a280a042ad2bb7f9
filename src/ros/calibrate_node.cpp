// calibrate_node: the Calibrator (include/pioneer_tracking/ros/calibrator.hpp) and main().
//   roslaunch pioneer_tracking calibrate.launch            (docs/robot.md)
//   rosrun pioneer_tracking calibrate_node --print-params  (config/calibrate.yaml)
// Exits when done: 0 written, 3 not trusted (nothing written), 1 bad parameters.
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <signal.h>
#include <std_msgs/String.h>
#include <sys/stat.h>

#include <cmath>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>

#include "pioneer_tracking/core/calibration.hpp"
#include "pioneer_tracking/core/validators.hpp"
#include "pioneer_tracking/io/calibration_file.hpp"
#include "pioneer_tracking/io/robot_description.hpp"
#include "pioneer_tracking/ros/calibrator.hpp"
#include "pioneer_tracking/ros/conversions.hpp"
#include "pioneer_tracking/ros/param_reader.hpp"

namespace pioneer_tracking {
namespace {

void makeParents(const std::string& path) {
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (path[i] == '/') ::mkdir(path.substr(0, i).c_str(), 0755);
  }
}

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

}  // namespace

bool Calibrator::init(ros::NodeHandle nh, ros::NodeHandle pnh) {
  ParamReader r(pnh);
  readParams(r);
  readGeometry(r, nh);
  if (r.ok()) {
    try {
      excitation_ = std::make_unique<Excitation>(ep_, period_);
    } catch (const InvalidParameter& e) {
      r.addError(e.what());
    }
  }
  if (!r.ok()) {
    for (const auto& e : r.errors()) ROS_FATAL("calibrate: %s", e.c_str());
    return false;
  }
  for (const auto& e : r.effective()) ROS_INFO("calibrate: %s", e.c_str());
  connect(nh);
  return true;
}

void Calibrator::publishZero() {
  if (cmd_pub_) cmd_pub_.publish(geometry_msgs::Twist());
}

void Calibrator::readParams(ParamReader& r) {
  output_ = defaultCalibrationPath();
  r.get("output", output_);
  r.get("log", log_path_);
  r.get("prior", prior_name_);
  r.get("period", period_);
  r.get("start_delay", start_delay_);
  r.get("stop_distance", stop_distance_);
  r.get("stop_margin", stop_margin_);
  r.get("require_scan", require_scan_);
  r.get("scan_timeout", scan_timeout_);
  r.get("odom_timeout", odom_timeout_);
  r.getTable("", CalibrationParams::params(), cal_);
  r.getTable("excitation/", ExcitationParams::params(), ep_);
  output_ = expandHome(output_);
  if (log_path_.empty()) {
    const auto slash = output_.rfind('/');
    log_path_ = (slash == std::string::npos ? std::string(".") : output_.substr(0, slash)) +
                "/calibration_log.csv";
  }
  log_path_ = expandHome(log_path_);
  auto positive = [&](const char* name, double v, double hi) {
    if (!(v > 0.0) || !(v <= hi))
      r.addError("parameter '" + r.resolved(name) + "' = " + formatValue(v) +
                 " is out of range: allowed (0, " + formatValue(hi) + "]");
  };
  positive("period", period_, 1.0);
  positive("stop_distance", stop_distance_, 5.0);
  positive("scan_timeout", scan_timeout_, 10.0);
  positive("odom_timeout", odom_timeout_, 10.0);
  if (!(start_delay_ >= 0.0 && start_delay_ <= 600.0))
    r.addError("parameter '" + r.resolved("start_delay") + "' must be in [0, 600] s");
  if (!(stop_margin_ >= 0.0 && stop_margin_ <= 1.0))
    r.addError("parameter '" + r.resolved("stop_margin") + "' must be in [0, 1] m");
  try {
    prior_ = Theta::named(prior_name_);
  } catch (const InvalidParameter& e) {
    r.addError("parameter '" + r.resolved("prior") + "': " + e.what());
  }
  for (ParamError& e : ep_.validate()) {
    e.name = r.resolved("excitation/" + e.name);
    r.addError(e.message());
  }
}

void Calibrator::readGeometry(ParamReader& r, ros::NodeHandle& nh) {
  std::string urdf;
  if (!nh.getParam("robot_description", urdf)) return;
  try {
    geometry_ = parseRobotGeometry(urdf, nh.resolveName("robot_description"));
  } catch (const RobotDescriptionError& e) {
    r.addError(e.what());
  }
}

void Calibrator::connect(ros::NodeHandle& nh) {
  cmd_pub_ = nh.advertise<geometry_msgs::Twist>("RosAria/cmd_vel", 10);
  // The outcome, latched: "trusted: …", "not trusted: …" (with "stopped: …" first when the run
  // was stopped), for scripts and tests that must not depend on catching a log line.
  result_pub_ = ros::NodeHandle("~").advertise<std_msgs::String>("result", 1, true);
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  scan_sub_ = nh.subscribe("scan", 10, &Calibrator::onScan, this, hints);
  odom_sub_ = nh.subscribe("RosAria/pose", 10, &Calibrator::onOdometry, this, hints);
  timer_ = nh.createTimer(ros::Duration(0.05), &Calibrator::onTimer, this);
  ROS_INFO(
      "calibrate: waiting for odometry on %s%s%s; then, after %g s, the robot drives %g s of "
      "speed steps and turns (forward only, %g .. %g m/s, |omega| <= %g rad/s) inside a %g m "
      "box ahead of it; a return within %g m ahead stops it",
      odom_sub_.getTopic().c_str(), require_scan_ ? " and a scan on " : "",
      require_scan_ ? scan_sub_.getTopic().c_str() : "", start_delay_, ep_.duration, ep_.u_min,
      ep_.u_max, ep_.omega_max, ep_.box_size, stop_distance_);
}

void Calibrator::onScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
  try {
    std::vector<Vec2> pts;
    if (checkScan(toScanInput(*msg), pts, &beams_) != Reject::kNone) return;
    const PoseTransform mount(geometry_.laser_mount);
    for (auto& p : pts) p = mount.apply(p);
    obstacle_ = inStopZone(pts, geometry_.footprint, stop_distance_, stop_margin_);
    have_scan_ = true;
    last_scan_ = msg->header.stamp.toSec();
  } catch (const std::exception& e) {
    ROS_ERROR_THROTTLE(5.0, "calibrate: scan: %s", e.what());
  }
}

void Calibrator::onOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
  Command c;
  try {
    c = step(*msg);
  } catch (const std::exception& e) {
    ROS_ERROR("calibrate: %s", e.what());
    stop(std::string("an error: ") + e.what());
    c = Command{};
  }
  cmd_pub_.publish(toTwist(c));
}

Command Calibrator::step(const nav_msgs::Odometry& msg) {
  const OdometryInput in = toOdometryInput(msg);
  double yaw = 0.0;
  if (odom_check_.check(in, yaw) != Reject::kNone) return Command{};
  last_odom_ = in.stamp;
  last_odom_wall_ = ros::WallTime::now();
  const Pose2 base{in.x, in.y, yaw};
  if (stage_ == Stage::kDone) return Command{};
  if (stage_ == Stage::kWaiting) {
    if (require_scan_ && !have_scan_) return Command{};
    stage_ = Stage::kDelay;
    move_at_ = in.stamp + start_delay_;
    ROS_WARN(
        "calibrate: the robot moves in %g s: keep %g m free ahead of it and %g m to each side "
        "(plus the robot's size); Ctrl-C stops it",
        start_delay_, ep_.box_size, ep_.box_size / 2.0);
  }
  if (stage_ == Stage::kDelay) {
    if (in.stamp < move_at_ - 1e-9) return Command{};
    stage_ = Stage::kRunning;
    excitation_->start(base);
    t0_ = in.stamp;
    ROS_INFO("calibrate: started at stamp %.3f, box centre (%.2f, %.2f) in the odometry frame",
             in.stamp, excitation_->boxCenter().x(), excitation_->boxCenter().y());
  }
  // Running: every safety check before the command.
  if (require_scan_ && in.stamp - last_scan_ > scan_timeout_) {
    stop("the scans stopped (the last " + formatValue(in.stamp - last_scan_) + " s ago)");
    return Command{};
  }
  if (obstacle_) {
    stop("something came into the stop zone (within " + formatValue(stop_distance_) +
         " m ahead of the robot)");
    return Command{};
  }
  const ExcitationStep s = excitation_->step(base, in.u);
  if (s.outside) {
    stop("the robot left the box (" + formatValue(ep_.box_size) + " m)");
    return Command{};
  }
  samples_.push_back({in.u, in.omega, s.command.u, s.command.omega});
  log_ << in.stamp - t0_ << "," << s.command.u << "," << s.command.omega << "," << in.u << ","
       << in.omega << "," << in.x << "," << in.y << "," << yaw << "," << static_cast<int>(s.phase)
       << "\n";
  if (s.phase == ExcitationPhase::kDone) finish("");
  return s.command;
}

void Calibrator::onTimer(const ros::TimerEvent&) {
  try {
    if (stage_ != Stage::kRunning) return;
    const double age = ros::Time::now().toSec() - last_odom_;
    if (age > odom_timeout_ && (ros::WallTime::now() - last_odom_wall_).toSec() > odom_timeout_) {
      publishZero();
      stop("the odometry stopped (the last " + formatValue(age) + " s ago)");
    }
  } catch (const std::exception& e) {
    ROS_ERROR_THROTTLE(5.0, "calibrate: timer: %s", e.what());
  }
}

void Calibrator::stop(const std::string& why) {
  if (stage_ == Stage::kDone) return;
  publishZero();
  ROS_ERROR("calibrate: STOPPED: %s; the robot is sent zero", why.c_str());
  finish(why);
}

void Calibrator::finish(const std::string& stopped) {
  stage_ = Stage::kDone;
  writeLog();
  CalibrationResult r = calibrate(samples_, prior_, period_, cal_);
  if (!stopped.empty()) {
    r.trusted = false;
    r.reasons.insert(r.reasons.begin(), "the run was stopped: " + stopped);
  }
  ROS_INFO("calibrate: %zu samples logged to %s", samples_.size(), log_path_.c_str());
  for (const auto& c : r.candidates)
    ROS_INFO("calibrate:   latency %d samples: cost %.4f (explained %.1f %% u, %.1f %% omega)",
             c.latency, c.cost, 100.0 * c.explained_u, 100.0 * c.explained_omega);
  ROS_INFO("calibrate: %s", r.summary().c_str());
  if (r.trusted) {
    makeParents(output_);
    std::ofstream f(output_);
    f << calibrationYaml(
        r, period_,
        "calibrate_node, " + std::to_string(samples_.size()) + " samples, log " + log_path_,
        utcNow());
    if (!f) {
      ROS_ERROR("calibrate: %s: cannot write", output_.c_str());
      exit_code_ = 2;
    } else {
      ROS_INFO(
          "calibrate: trusted; written %s (theta1 %.4g s, theta2 %.4g s, latency %d samples = "
          "%.3g s): the tracker uses it at its next start (tracker.launch / robot.launch "
          "calibration:=%s)",
          output_.c_str(), r.estimate.theta.theta1, r.estimate.theta.theta2, r.latency,
          r.latency * period_, output_.c_str());
      exit_code_ = 0;
    }
  } else {
    for (const auto& why : r.reasons) ROS_WARN("calibrate: NOT trusted: %s", why.c_str());
    ROS_WARN("calibrate: nothing written to %s (an earlier file there stays as it was)",
             output_.c_str());
    exit_code_ = 3;
  }
  std_msgs::String result;
  result.data = stopped.empty() ? "" : "stopped: " + stopped + "; ";
  if (r.trusted) {
    result.data += "trusted: written " + output_;
  } else {
    result.data += "not trusted:";
    for (const auto& why : r.reasons) result.data += " " + why + ";";
  }
  result_pub_.publish(result);
  // The node ends once the latched result has a listener (0.5 s to deliver it), or after 3 s.
  const ros::WallTime finished = ros::WallTime::now();
  done_timer_ = ros::NodeHandle().createWallTimer(
      ros::WallDuration(0.1), [this, finished](const ros::WallTimerEvent&) {
        const double waited = (ros::WallTime::now() - finished).toSec();
        if ((waited > 0.5 && result_pub_.getNumSubscribers() > 0) || waited > 3.0) ros::shutdown();
      });
}

void Calibrator::writeLog() {
  makeParents(log_path_);
  std::ofstream f(log_path_);
  f << "t,u_c,omega_c,u_meas,omega_meas,x,y,psi,phase\n" << log_.str();
  if (!f) ROS_ERROR("calibrate: %s: cannot write the log", log_path_.c_str());
}

namespace {

Calibrator* g_calibrator = nullptr;
void onSignal(int) {
  if (g_calibrator) g_calibrator->publishZero();
  ros::shutdown();
}

}  // namespace
}  // namespace pioneer_tracking

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--print-params") == 0) {
      std::cout << pioneer_tracking::calibrateParamsYaml();
      return 0;
    }
  }
  ros::init(argc, argv, "calibrate", ros::init_options::NoSigintHandler);
  pioneer_tracking::Calibrator c;
  try {
    if (!c.init(ros::NodeHandle(), ros::NodeHandle("~"))) return 1;
  } catch (const std::exception& e) {
    ROS_FATAL("calibrate: %s", e.what());
    return 1;
  }
  pioneer_tracking::g_calibrator = &c;
  signal(SIGINT, pioneer_tracking::onSignal);
  signal(SIGTERM, pioneer_tracking::onSignal);
  ros::spin();
  c.publishZero();
  pioneer_tracking::g_calibrator = nullptr;
  return c.exitCode();
}
