// The tracker's callbacks: odometry and scans through the pairing into the core, the watchdog
// timer, the services, live tuning, and what each step publishes and logs.
#include "pioneer_tracking/ros/tracker.hpp"

#include <geometry_msgs/Twist.h>
#include <std_msgs/Time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pioneer_tracking/ros/conversions.hpp"
#include "pioneer_tracking/ros/reconfigure.hpp"

namespace pioneer_tracking {

Tracker::~Tracker() {
  if (ok_ && ros::ok()) publishZero();
}

void Tracker::publishZero() {
  if (cmd_pub_) cmd_pub_.publish(toTwist(Command{}));
}

void Tracker::onOdometry(const OdometryPtr& msg) {
  try {
    std::lock_guard<std::mutex> lock(mutex_);
    ++odom_received_;
    last_odom_wall_ = ros::WallTime::now().toSec();
    pairing_->onOdometry(msg, msg->header.stamp.toSec());
  } catch (const std::exception& e) {  // never out of a callback; send zero instead
    ROS_ERROR_THROTTLE(5.0, "tracker: odometry callback failed: %s", e.what());
    publishZero();
  }
}

PairingView Tracker::pairingView() const {
  PairingView v;
  v.require_scan = core_->params().require_scan;
  v.have_scan = core_->haveScan();
  v.waiting = core_->mode() == TrackerMode::kWaiting;
  v.last_scan_stamp = core_->lastScanStamp();
  return v;
}

void Tracker::restartPairWait() {
  pair_timer_.stop();
  pair_timer_.start();
}

void Tracker::stopPairWait() {
  if (pair_timer_.isValid()) pair_timer_.stop();
}

void Tracker::onPairTimeout(const ros::WallTimerEvent&) {
  try {
    std::lock_guard<std::mutex> lock(mutex_);
    pairing_->onTimeout();
  } catch (const std::exception& e) {
    ROS_ERROR_THROTTLE(5.0, "tracker: pairing timer failed: %s", e.what());
    publishZero();
  }
}

void Tracker::toTrajectoryFrame(const nav_msgs::Odometry& msg, OdometryInput& in) {
  try {
    const Pose2 T =
        toPose2(tf_buffer_->lookupTransform(frame_, msg.header.frame_id, ros::Time(0)).transform);
    const Pose2 b = T.compose(Pose2{in.x, in.y, yawOf(msg.pose.pose.orientation)});
    in.x = b.x;
    in.y = b.y;
    in.qx = in.qy = 0.0;
    in.qz = std::sin(0.5 * b.yaw);
    in.qw = std::cos(0.5 * b.yaw);
  } catch (const tf2::TransformException& e) {
    ROS_WARN_THROTTLE(5.0, "tracker: no transform %s <- %s: %s", frame_.c_str(),
                      msg.header.frame_id.c_str(), e.what());
    in.x = NAN;  // rejected as non-finite: a safe command goes out
  }
}

void Tracker::answerOdometry(const OdometryPtr& msg) {
  ++odom_count_;
  OdometryInput in = toOdometryInput(*msg);
  // The trajectory lives in another frame: move the base pose there.
  if (frame_ != msg->header.frame_id && std::isfinite(in.stamp)) toTrajectoryFrame(*msg, in);
  if (std::isfinite(in.stamp)) {
    if (last_odom_stamp_ >= 0.0) {
      last_jitter_ = std::abs((in.stamp - last_odom_stamp_) - core_->controllerParams().period);
      max_jitter_ = std::max(max_jitter_, last_jitter_);
    }
    last_odom_stamp_ = in.stamp;
  }
  const TrackerStep s = core_->onOdometry(in);
  if (s.rejected != Reject::kNone) {
    ROS_WARN_THROTTLE(5.0, "tracker: rejected odometry (%s); %zu rejected so far",
                      toString(s.rejected), core_->rejectedOdometry().total());
  }
  publish(s);
}

bool Tracker::laserMount(const sensor_msgs::LaserScan& msg, Pose2& mount) {
  try {
    mount = toPose2(
        tf_buffer_->lookupTransform(base_frame_, msg.header.frame_id, ros::Time(0)).transform);
    return true;
  } catch (const tf2::TransformException& e) {
    if (have_urdf_ && msg.header.frame_id == urdf_laser_frame_) {
      // Until tf2 has the static transform (robot_state_publisher starts alongside), the same
      // transform straight from the URDF it publishes: no start-up race.
      mount = urdf_laser_mount_;
      return true;
    }
    // Counted as what it is (unknown_frame), with the likely cause: no URDF, or another frame.
    core_->rejectScan(Reject::kUnknownFrame);
    const std::string hint =
        !have_urdf_ ? "no robot_description was set when the tracker started: start "
                      "robot_state_publisher with the URDF (robot.launch does), or publish "
                      "the laser's transform"
        : msg.header.frame_id != urdf_laser_frame_
            ? "the URDF's laser frame is '" + urdf_laser_frame_ +
                  "': set the driver's frame_id (robot.launch laser_frame:=) or ~laser_frame"
            : std::string("waiting for tf");
    ROS_WARN_THROTTLE(5.0,
                      "tracker: rejected scan (unknown_frame): on %s in frame '%s', no "
                      "transform to '%s' (%s): %s",
                      scan_sub_.getTopic().c_str(), msg.header.frame_id.c_str(),
                      base_frame_.c_str(), hint.c_str(), e.what());
    return false;
  }
}

void Tracker::onScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
  try {
    std::lock_guard<std::mutex> lock(mutex_);
    ++scan_count_;
    last_scan_wall_ = ros::WallTime::now().toSec();
    const ScanInput in = toScanInput(*msg);
    Pose2 mount;
    if (!laserMount(*msg, mount)) return;
    const Reject r = core_->onScan(in, mount);
    if (r != Reject::kNone) {
      ROS_WARN_THROTTLE(5.0, "tracker: rejected scan (%s)", toString(r));
    }
    // A held odometry may have waited for this scan (the first one, or its same-stamp pair).
    pairing_->onScan(in.stamp, r == Reject::kNone);
  } catch (const std::exception& e) {
    ROS_ERROR_THROTTLE(5.0, "tracker: scan callback failed: %s", e.what());
  }
}

void Tracker::onTimer(const ros::TimerEvent&) {
  try {
    std::lock_guard<std::mutex> lock(mutex_);
    // One command per timer period at most: when an odometry was just answered (e.g. a rejected
    // one, with a decelerating command), the watchdog adds nothing. Two commands for one instant
    // were two answers to one observation — a lockstep simulator stepped twice and ran ahead.
    const double now = ros::Time::now().toSec();
    const bool just_sent = last_publish_ >= 0.0 && now >= last_publish_ &&
                           now - last_publish_ < 1.0 / timer_rate_ - 1e-9;
    if (!just_sent) {
      const TrackerStep s = core_->onTimer(now);
      if (s.publish) publish(s);
    }
    diag_->update();
  } catch (const std::exception& e) {
    ROS_ERROR_THROTTLE(5.0, "tracker: timer failed: %s", e.what());
    publishZero();
  }
}

bool Tracker::onStart(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  std::lock_guard<std::mutex> lock(mutex_);
  core_->start();
  start_called_ = true;
  ROS_INFO("tracker: start requested: the trajectory starts at the next valid odometry");
  return true;
}

bool Tracker::onStop(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  std::lock_guard<std::mutex> lock(mutex_);
  core_->stop();
  publishZero();
  ROS_INFO("tracker: stopped");
  return true;
}

void Tracker::onControllerConfig(pioneer_tracking::ControllerConfig& cfg) {
  std::lock_guard<std::mutex> lock(mutex_);
  const ParamErrors e = core_->setControllerParams(applied(cfg, core_->controllerParams()));
  const ControllerParams& now = core_->controllerParams();
  if (!e.empty()) {
    ROS_ERROR("tracker: refused update: %s", joinMessages(e).c_str());
  } else {
    ROS_INFO(
        "tracker: controller updated: k_x %g k_y %g k_psi %g k_u %g k_omega %g u_max %g "
        "omega_max %g allow_reverse %d",
        now.k_x, now.k_y, now.k_psi, now.k_u, now.k_omega, now.u_max, now.omega_max,
        now.allow_reverse);
  }
  // Report what is in force (refused values replaced by the current ones).
  cfg = toConfig<pioneer_tracking::ControllerConfig>(now);
}

void Tracker::onSafetyConfig(pioneer_tracking::SafetyConfig& cfg) {
  std::lock_guard<std::mutex> lock(mutex_);
  const ParamErrors e = core_->setParams(applied(cfg, core_->params()));
  if (!e.empty()) ROS_ERROR("tracker: refused update: %s", joinMessages(e).c_str());
  cfg = toConfig<pioneer_tracking::SafetyConfig>(core_->params());
}

void Tracker::onAvoidanceConfig(pioneer_tracking::AvoidanceConfig& cfg) {
  std::lock_guard<std::mutex> lock(mutex_);
  const ParamErrors e = core_->setAvoidanceParams(applied(cfg, core_->avoidanceParams()));
  if (!e.empty()) ROS_ERROR("tracker: refused update: %s", joinMessages(e).c_str());
  cfg = toConfig<pioneer_tracking::AvoidanceConfig>(core_->avoidanceParams());
}

void Tracker::publish(const TrackerStep& s) {
  if (!s.publish) return;
  cmd_pub_.publish(toTwist(s.command));
  ++cmd_count_;
  last_publish_ = ros::Time::now().toSec();
  if (core_->starts() != starts_published_) {
    starts_published_ = core_->starts();
    std_msgs::Time t;
    t.data = toRosTime(core_->startStamp());
    start_pub_.publish(t);
    ROS_INFO("tracker: trajectory started at stamp %.3f s (odometry on %s, scans on %s)",
             core_->startStamp(), odom_sub_.getTopic().c_str(), scan_sub_.getTopic().c_str());
  }
  if (s.avoidance.mode == AvoidanceMode::kAvoiding && last_avoidance_ != AvoidanceMode::kAvoiding)
    ++avoidances_;
  if (s.avoidance.mode != last_avoidance_ && s.rejected == Reject::kNone &&
      s.mode == TrackerMode::kTracking) {
    ROS_INFO("tracker: avoidance %s -> %s (obstacle at %.2f m)", toString(last_avoidance_),
             toString(s.avoidance.mode), s.avoidance.dist);
    last_avoidance_ = s.avoidance.mode;
  }
  markers_->add(s);
  last_step_ = s;
  have_last_step_ = true;
  if (markers_pub_.getNumSubscribers() > 0) markers_pub_.publish(markers_->build(*core_, s));
  reportAdaptation(s);
  logStep(s);
  if (status_pub_.getNumSubscribers() == 0) return;
  status_pub_.publish(statusMessage(s, *core_, frame_, last_jitter_));
}

void Tracker::logStep(const TrackerStep& s) {
  if (s.mode == TrackerMode::kFinished && last_mode_ != TrackerMode::kFinished) {
    if (core_->finishReason() == "stalled" || core_->finishReason() == "timeout") {
      ROS_WARN("tracker: finished (%s) %.3f m from the end: stopped rather than hunting it",
               core_->finishReason().c_str(), s.error);
    } else {
      ROS_INFO("tracker: finished (%s) %.3f m from the end", core_->finishReason().c_str(),
               s.error);
    }
  }
  last_mode_ = s.mode;
  if (s.fault != last_fault_) {
    if (!s.fault.empty()) ROS_WARN("tracker: %s: decelerating to zero", s.fault.c_str());
    last_fault_ = s.fault;
  }
  if (s.output.fallback)  // nmpc: the solve failed or ran out of its budget
    ROS_WARN_THROTTLE(5.0,
                      "tracker: the NMPC solve failed or exceeded its budget: sent the "
                      "fallback command (%llu so far)",
                      static_cast<unsigned long long>(core_->solverFallbacks()));
}

std::string Tracker::adaptationWarning(const ControllerOutput& o) {
  const Vec2 sc = o.response_scale;
  std::string w;
  if (o.degraded) w = "limit cycle at the limits: inverse dynamics softened (limit_cycle_guard)";
  if (sc.x() < 0.5 || sc.x() > 2.0 || sc.y() < 0.5 || sc.y() > 2.0) {
    char b[200];
    std::snprintf(b, sizeof(b),
                  "the robot answers unlike theta: running on theta1 x%.2f, theta2 x%.2f, "
                  "latency %.1f s; calibrate it for the best tracking",
                  sc.x(), sc.y(), o.latency);
    w += (w.empty() ? "" : "; ") + std::string(b);
  }
  return w;
}

void Tracker::reportAdaptation(const TrackerStep& s) {
  if (s.mode != TrackerMode::kTracking) return;
  const std::string w = adaptationWarning(s.output);
  if (w != adaptation_warning_ && !w.empty()) ROS_WARN("tracker: %s", w.c_str());
  adaptation_warning_ = w;
  last_output_ = s.output;
}

void Tracker::onWaitTimer(const ros::WallTimerEvent&) {
  try {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::string missing = waitingFor();
    if (missing.empty()) return;
    const ros::WallTime now = ros::WallTime::now();
    if (waitReportDue((now - init_wall_).toSec(),
                      last_wait_log_.isZero() ? -1.0 : (now - last_wait_log_).toSec())) {
      ROS_WARN("tracker: not started: waiting for %s", missing.c_str());
      last_wait_log_ = now;
    }
    diag_->force_update();
  } catch (const std::exception& e) {
    ROS_ERROR_THROTTLE(5.0, "tracker: waiting report failed: %s", e.what());
  }
}

}  // namespace pioneer_tracking
