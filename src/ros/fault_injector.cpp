// fault_injector: relays odometry and scans between a robot (or the simulator) and the tracker and,
// on a schedule, breaks them the ways the fault table lists (docs/faults.md) — for rostests, and
// for a lab that wants to see its own tracker fail toward stopping before it drives near people.
//
//   rosrun pioneer_tracking fault_injector _faults:="['pose:drop:8:10', 'clock:back:12:12']"
//
// Topics: in/pose, in/scan (nav_msgs/Odometry, sensor_msgs/LaserScan) → out/pose, out/scan; /clock
// (only for the clock faults: one extra message). Remap them, e.g. in:=RosAria/pose.
// ~faults: a list of "TOPIC:KIND:START:END" strings, START ≤ stamp < END in the message's own
// (sim) time [s]; a fault acts on every message in its window (the clock faults once, at START):
//   pose  drop | slow (every 10th passes) | nan (position.x) | inf (twist.linear.x = +Inf) |
//         zero_quaternion | tilted_quaternion (axis not vertical) | stamp_zero | stamp_future
//         (+100 s) | stamp_max (sec = 4294967295) | stamp_repeat (the stamp before the window) |
//         jump (x + 1 m: faster than any robot)
//   scan  drop | slow | nan_beams (every other beam NaN) | empty | huge (20 000 beams) |
//         bad_increment (NaN) | count_mismatch (one beam fewer than the angles say) | wrong_frame
//         | stamp_zero | stamp_future | stamp_max
//   clock back (publish START − 5 s once) | forward (START + 100 s once)
// An unknown topic or kind, or a malformed entry, stops the node with one line naming it.
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>

#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Fault {
  std::string topic, kind;
  double start = 0.0, end = 0.0;
  bool fired = false;  ///< the clock faults act once
  long count = 0;      ///< messages seen in the window (slow: every 10th passes)
};

const std::set<std::string> kPoseKinds = {"drop",
                                          "slow",
                                          "nan",
                                          "inf",
                                          "zero_quaternion",
                                          "tilted_quaternion",
                                          "stamp_zero",
                                          "stamp_future",
                                          "stamp_max",
                                          "stamp_repeat",
                                          "jump"};
const std::set<std::string> kScanKinds = {
    "drop",           "slow",        "nan_beams",  "empty",        "huge",     "bad_increment",
    "count_mismatch", "wrong_frame", "stamp_zero", "stamp_future", "stamp_max"};
const std::set<std::string> kClockKinds = {"back", "forward"};

std::string joined(const std::set<std::string>& s) {
  std::string out;
  for (const auto& k : s) out += (out.empty() ? "" : ", ") + k;
  return out;
}

/// Parses "TOPIC:KIND:START:END"; "" on success, else the problem.
std::string parse(const std::string& text, Fault& f) {
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string p;
  while (std::getline(ss, p, ':')) parts.push_back(p);
  if (parts.size() != 4) return "'" + text + "' is not TOPIC:KIND:START:END";
  f.topic = parts[0];
  f.kind = parts[1];
  const std::set<std::string>* kinds = f.topic == "pose"    ? &kPoseKinds
                                       : f.topic == "scan"  ? &kScanKinds
                                       : f.topic == "clock" ? &kClockKinds
                                                            : nullptr;
  if (!kinds) return "'" + text + "': topic must be pose, scan or clock";
  if (!kinds->count(f.kind))
    return "'" + text + "': kind for " + f.topic + " must be one of " + joined(*kinds);
  try {
    size_t used = 0;
    f.start = std::stod(parts[2], &used);
    if (used != parts[2].size()) throw std::invalid_argument("start");
    f.end = std::stod(parts[3], &used);
    if (used != parts[3].size()) throw std::invalid_argument("end");
  } catch (const std::exception&) {
    return "'" + text + "': START and END must be numbers [s]";
  }
  if (!std::isfinite(f.start) || !std::isfinite(f.end) || f.end < f.start || f.start < 0.0)
    return "'" + text + "': need 0 <= START <= END, finite";
  return "";
}

class FaultInjector {
 public:
  bool init() {
    ros::NodeHandle nh, pnh("~");
    std::vector<std::string> entries;
    if (pnh.hasParam("faults") && !pnh.getParam("faults", entries)) {
      ROS_FATAL("fault_injector: parameter '%s' must be a list of strings",
                pnh.resolveName("faults").c_str());
      return false;
    }
    for (const auto& e : entries) {
      Fault f;
      const std::string problem = parse(e, f);
      if (!problem.empty()) {
        ROS_FATAL("fault_injector: parameter '%s': %s", pnh.resolveName("faults").c_str(),
                  problem.c_str());
        return false;
      }
      faults_.push_back(f);
    }
    pose_out_ = nh.advertise<nav_msgs::Odometry>("out/pose", 100);
    scan_out_ = nh.advertise<sensor_msgs::LaserScan>("out/scan", 100);
    clock_out_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    pose_in_ = nh.subscribe("in/pose", 100, &FaultInjector::onPose, this,
                            ros::TransportHints().tcpNoDelay());
    scan_in_ = nh.subscribe("in/scan", 100, &FaultInjector::onScan, this,
                            ros::TransportHints().tcpNoDelay());
    ROS_INFO("fault_injector: %zu fault(s) scheduled", faults_.size());
    return true;
  }

 private:
  /// The faults of `topic` active at stamp t (each counted).
  std::vector<Fault*> active(const std::string& topic, double t) {
    std::vector<Fault*> out;
    for (auto& f : faults_) {
      if (f.topic == topic && t >= f.start - 1e-9 && t < f.end - 1e-9) {
        ++f.count;
        out.push_back(&f);
      }
    }
    return out;
  }

  static void restamp(std_msgs::Header& h, const std::string& kind) {
    if (kind == "stamp_zero") h.stamp = ros::Time(0, 0);
    if (kind == "stamp_future") h.stamp = h.stamp + ros::Duration(100.0);
    if (kind == "stamp_max") h.stamp = ros::Time(4294967295u, 0);
  }

  void clockFaults(double t) {
    for (auto& f : faults_) {
      if (f.topic != "clock" || f.fired || t < f.start - 1e-9) continue;
      f.fired = true;
      rosgraph_msgs::Clock c;
      c.clock = ros::Time(std::max(0.0, f.kind == "back" ? t - 5.0 : t + 100.0));
      clock_out_.publish(c);
      ROS_WARN("fault_injector: /clock jumped %s to %.3f s at %.3f s", f.kind.c_str(),
               c.clock.toSec(), t);
    }
  }

  // Nothing throws out of a callback (roscpp would not catch it): a message that cannot be
  // relayed is dropped with a throttled line.
  void onPose(const nav_msgs::Odometry::ConstPtr& in) {
    try {
      relayPose(in);
    } catch (const std::exception& e) {
      ROS_ERROR_THROTTLE(5.0, "fault_injector: pose not relayed: %s", e.what());
    }
  }
  void onScan(const sensor_msgs::LaserScan::ConstPtr& in) {
    try {
      relayScan(in);
    } catch (const std::exception& e) {
      ROS_ERROR_THROTTLE(5.0, "fault_injector: scan not relayed: %s", e.what());
    }
  }

  void relayPose(const nav_msgs::Odometry::ConstPtr& in) {
    const double t = in->header.stamp.toSec();
    clockFaults(t);
    nav_msgs::Odometry m = *in;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    bool repeating = false;
    for (Fault* f : active("pose", t)) {
      const std::string& k = f->kind;
      if (k == "drop" || (k == "slow" && f->count % 10 != 1)) return;
      if (k == "nan") m.pose.pose.position.x = nan;
      if (k == "inf") m.twist.twist.linear.x = std::numeric_limits<double>::infinity();
      if (k == "zero_quaternion") m.pose.pose.orientation = geometry_msgs::Quaternion();  // all 0
      if (k == "tilted_quaternion") {  // 90° about x: the robot lies on its side
        m.pose.pose.orientation.x = std::sqrt(0.5);
        m.pose.pose.orientation.y = 0.0;
        m.pose.pose.orientation.z = 0.0;
        m.pose.pose.orientation.w = std::sqrt(0.5);
      }
      if (k == "stamp_repeat" && have_last_pose_) {  // the last stamp before the window, again
        m.header.stamp = last_pose_stamp_;
        repeating = true;
      }
      if (k == "jump") m.pose.pose.position.x += 1.0;
      restamp(m.header, k);
    }
    if (!repeating) {
      have_last_pose_ = true;
      last_pose_stamp_ = in->header.stamp;
    }
    pose_out_.publish(m);
  }

  void relayScan(const sensor_msgs::LaserScan::ConstPtr& in) {
    const double t = in->header.stamp.toSec();
    sensor_msgs::LaserScan m = *in;
    for (Fault* f : active("scan", t)) {
      const std::string& k = f->kind;
      if (k == "drop" || (k == "slow" && f->count % 10 != 1)) return;
      if (k == "nan_beams") {
        for (size_t i = 0; i < m.ranges.size(); i += 2)
          m.ranges[i] = std::numeric_limits<float>::quiet_NaN();
      }
      if (k == "empty") {
        m.ranges.clear();
        m.intensities.clear();
      }
      if (k == "huge") {
        m.ranges.assign(20000, 1.0f);
        m.intensities.clear();
      }
      if (k == "bad_increment") m.angle_increment = std::numeric_limits<float>::quiet_NaN();
      if (k == "count_mismatch" && !m.ranges.empty()) {
        m.ranges.pop_back();
        if (!m.intensities.empty()) m.intensities.pop_back();
      }
      if (k == "wrong_frame") m.header.frame_id = "nowhere";
      restamp(m.header, k);
    }
    scan_out_.publish(m);
  }

  std::vector<Fault> faults_;
  ros::Publisher pose_out_, scan_out_, clock_out_;
  ros::Subscriber pose_in_, scan_in_;
  bool have_last_pose_ = false;
  ros::Time last_pose_stamp_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "fault_injector");
  FaultInjector fi;
  try {
    if (!fi.init()) return 1;
    ros::spin();
  } catch (const std::exception& e) {  // nothing is expected to throw; never die silently
    ROS_FATAL("fault_injector: %s", e.what());
    return 1;
  }
  return 0;
}
