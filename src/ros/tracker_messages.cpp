// What the tracker tells: the ~status message of a step, the waiting report and the
// diagnostics.
#include <string>

#include "pioneer_tracking/ros/conversions.hpp"
#include "pioneer_tracking/ros/tracker.hpp"

namespace pioneer_tracking {

pioneer_tracking::TrackerStatus statusMessage(const TrackerStep& s, const TrackerCore& core,
                                              const std::string& frame, double period_jitter) {
  pioneer_tracking::TrackerStatus st;
  st.header.stamp = toRosTime(s.stamp);
  st.header.frame_id = frame;
  st.mode = toString(s.mode);
  st.fault = s.fault;
  st.t_trajectory = s.t_trajectory;
  st.reference.x = s.reference.x();
  st.reference.y = s.reference.y();
  st.desired.x = s.output.desired.x();
  st.desired.y = s.output.desired.y();
  st.controlled_point.x = s.point.x();
  st.controlled_point.y = s.point.y();
  st.error = s.error;
  st.u_cmd = s.command.u;
  st.omega_cmd = s.command.omega;
  st.u_desired = s.output.u_d;
  st.omega_desired = s.output.omega_d;
  st.saturated = s.output.saturated_u || s.output.saturated_omega;
  st.obstacle_ahead = s.obstacle_ahead;
  st.rejected_odometry = core.rejectedOdometry().total();
  st.rejected_scans = core.rejectedScans().total();
  st.period_jitter = period_jitter;
  const ForceFieldOutput& a = s.avoidance;
  st.avoidance = toString(a.mode);
  st.excluded = a.excluded;
  st.modified_reference.x = a.reference.now.x();
  st.modified_reference.y = a.reference.now.y();
  st.obstacle_near = a.have_obstacle;
  st.obstacle.x = a.obstacle.x();
  st.obstacle.y = a.obstacle.y();
  st.obstacle_distance = a.dist;
  st.force = a.force;
  st.alpha = a.alpha;
  st.escape = static_cast<int8_t>(a.escape);
  st.obstacle_clusters = static_cast<uint32_t>(core.obstacles().clusters.size());
  const Theta& th = core.controllerParams().model.theta;  // what the law uses now
  st.theta = {th.theta1, th.theta2, th.theta3, th.theta4, th.theta5, th.theta6};
  if (const auto est = core.thetaEstimate()) {
    st.theta_adaptive = true;
    st.theta_trusted = est->trusted;
    st.theta1_error = est->error_theta1;
    st.theta2_error = est->error_theta2;
  }
  return st;
}

std::string Tracker::waitingFor() const {
  WaitState w;
  w.waiting = core_->mode() == TrackerMode::kWaiting;
  if (!w.waiting) return "";
  w.now_wall = ros::WallTime::now().toSec();
  w.started_wall = init_wall_.toSec();
  w.odometry = {odom_sub_.getTopic(), odom_received_, last_odom_wall_,
                odom_sub_.getNumPublishers() > 0};
  w.scan = {scan_sub_.getTopic(), scan_count_, last_scan_wall_, scan_sub_.getNumPublishers() > 0};
  w.have_odometry = core_->haveOdometry() || pairing_->holding();
  w.require_scan = core_->params().require_scan;
  w.have_scan = core_->haveScan();
  for (size_t i = 1; i < static_cast<size_t>(Reject::kCount); ++i) {
    const Reject r = static_cast<Reject>(i);
    if (core_->rejectedScans().get(r)) w.scan_rejections.push_back(toString(r));
  }
  w.start_on_odometry = core_->params().start_on_odometry;
  w.start_called = start_called_;
  w.start_service = start_srv_.getService();
  return pioneer_tracking::waitingFor(w);
}

void Tracker::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  const double now = ros::Time::now().toSec();
  const TrackerMode m = core_->mode();
  const std::string missing = waitingFor();
  if (m == TrackerMode::kStopping) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "stopping: " + last_fault_);
  } else if (!missing.empty()) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "waiting for " + missing);
  } else if (!adaptation_warning_.empty()) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, adaptation_warning_);
  } else {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, toString(m));
  }
  stat.add("mode", toString(m));
  stat.add("waiting for", missing.empty() ? "-" : missing);
  stat.add("odometry topic", odom_sub_.getTopic());
  stat.add("scan topic", scan_sub_.getTopic());
  stat.add("command topic", cmd_pub_.getTopic());
  stat.add("controller preset", preset_);
  stat.add("scenario", scenario_.empty() ? "-" : scenario_);
  stat.add("calibration", calibration_.empty() ? "-" : calibration_);
  stat.add("latency configured [s]", core_->controllerParams().latency);
  stat.add("odometry received", odom_received_);
  stat.add("odometry messages", odom_count_);
  // The stamp of the last odometry handled: the instant the two counters above belong to (the
  // diagnostics' own stamp is the node's clock, which can be a step off the odometry handled).
  stat.addf("last odometry stamp", "%.3f", core_->lastOdometryStamp());
  stat.add("scan messages", scan_count_);
  stat.add("commands sent", cmd_count_);
  stat.add("odometry age [s]", core_->haveOdometry() ? now - core_->lastOdometryStamp() : -1.0);
  stat.add("scan age [s]", core_->haveScan() ? now - core_->lastScanStamp() : -1.0);
  stat.add("max period jitter [s]", max_jitter_);
  stat.add("odometry paired with its scan", pairing_->paired() ? "yes" : "no");
  stat.add("pairing timeouts", pairing_->timeouts());
  if (const auto est = core_->thetaEstimate()) {
    stat.add("theta identified (trusted)", est->trusted ? "yes" : "no");
    stat.add("theta1 identified", est->theta.theta1);
    stat.add("theta1 relative error", est->error_theta1);
  }
  stat.addf("latency in use [s]", "%.2f", last_output_.latency);
  stat.addf("response scale theta1, theta2", "%.2f, %.2f", last_output_.response_scale.x(),
            last_output_.response_scale.y());
  stat.add("limit cycle guard tripped", last_output_.degraded ? "yes" : "no");
  if (core_->controllerParams().method == TrackingMethod::kNmpc)
    stat.add("nmpc solver fallbacks", core_->solverFallbacks());
  stat.add("avoidance", toString(last_avoidance_));
  stat.add("avoidances started", avoidances_);
  stat.add("obstacle clusters in the latest scan", core_->obstacles().clusters.size());
  for (size_t i = 1; i < static_cast<size_t>(Reject::kCount); ++i) {
    const Reject r = static_cast<Reject>(i);
    if (core_->rejectedOdometry().get(r)) {
      stat.add(std::string("rejected odometry: ") + toString(r), core_->rejectedOdometry().get(r));
    }
    if (core_->rejectedScans().get(r)) {
      stat.add(std::string("rejected scans: ") + toString(r), core_->rejectedScans().get(r));
    }
  }
}

}  // namespace pioneer_tracking
