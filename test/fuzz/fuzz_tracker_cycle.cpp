// libFuzzer target (the message → validate → step path; docs/faults.md): a
// serialized sensor_msgs/LaserScan and nav_msgs/Odometry → the node's conversion
// (ros/conversions.hpp, as tracker_node does it) → TrackerCore's validation and control cycle
// (onScan, onOdometry, onTimer).
//
// Invariant: nothing crashes, no sanitizer report, nothing throws out of the core, and every
// command TrackerCore returns is finite with |u| <= u_max and |omega| <= omega_max. A violation
// aborts (libFuzzer reports it; the gcc replay test, compiled with PT_FUZZ_REPLAY, sees an
// exception instead and names the corpus file).
//
// Input: bytes 0..3 = n (little-endian uint32, taken modulo the bytes left + 1), then n bytes of a
// serialized LaserScan, then the rest: a serialized Odometry. A message that does not deserialize
// is "rejected input" (roscpp would drop it), not a finding.
//
// Each input runs through two fixed, valid tracker configurations (the project's defaults with
// the force field on a circle; the paper preset with reversing, latency compensation and online
// identification on an eight), each first brought into tracking by three valid scan + odometry
// cycles, then:
//   1. the fuzzed scan and the fuzzed odometry as they are, then the timer at their stamps and
//      at the last valid stamp + 0.5 s (stale odometry);
//   2. the fuzzed scan re-stamped to the next valid instant (so its beams reach the obstacle
//      extraction, the stop zone and the force field), then a valid odometry;
//   3. a valid scan, then the fuzzed odometry re-stamped to the next instant (so its pose, twist
//      and quaternion reach the controller), then a valid odometry and the timer.
// Not covered here: the node's tf lookups and pairing logic (the rostests cover those).
#include <nav_msgs/Odometry.h>
#include <ros/serialization.h>
#include <sensor_msgs/LaserScan.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "pioneer_tracking/core/tracker.hpp"
#include "pioneer_tracking/core/trajectory.hpp"
#include "pioneer_tracking/ros/conversions.hpp"
#ifdef PT_FUZZ_REPLAY
#include "replay_stats.hpp"
#endif

namespace pioneer_tracking {
namespace fuzz {

#ifdef PT_FUZZ_REPLAY
ReplayStats& replayStats() {
  static ReplayStats s;
  return s;
}
#endif

namespace {

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz_tracker_cycle: FINDING: %s\n", what.c_str());
#ifdef PT_FUZZ_REPLAY
  throw std::logic_error(what);
#else
  std::abort();
#endif
}

// A bounds-checked walk over the wire format (ROS serialization: little-endian, uint32 lengths
// before strings and arrays). roscpp's vector deserializer resizes to the claimed length before
// it checks that the bytes are there (and multiplies the length by the element size in 32 bits),
// so a 4-byte count of 2^30 allocates 4 GiB from a 20-byte message; that is roscpp's own
// behaviour, not the tracker's, so such inputs are rejected before deserializing.
class Walker {
 public:
  Walker(const uint8_t* data, size_t size) : p_(data), left_(size) {}
  bool skip(size_t n) {
    if (n > left_) return false;
    p_ += n;
    left_ -= n;
    return true;
  }
  bool length(uint32_t& n) {
    if (left_ < 4) return false;
    std::memcpy(&n, p_, 4);
    return skip(4);
  }
  bool string() {
    uint32_t n;
    return length(n) && skip(n);
  }
  bool array(size_t element) {
    uint32_t n;
    return length(n) && static_cast<uint64_t>(n) * element <= left_ && skip(n * element);
  }
  bool header() { return skip(4 + 8) && string(); }  // seq, stamp (sec, nsec), frame_id

 private:
  const uint8_t* p_;
  size_t left_;
};

bool scanLengthsFit(const uint8_t* data, size_t size) {
  Walker w(data, size);
  // angle_min, angle_max, angle_increment, time_increment, scan_time, range_min, range_max
  return w.header() && w.skip(7 * 4) && w.array(4) && w.array(4);
}

bool odomLengthsFit(const uint8_t* data, size_t size) {
  Walker w(data, size);
  return w.header() && w.string();  // the rest (pose, twist with covariances) is fixed-size
}

template <typename M>
bool deserialize(const uint8_t* data, size_t size, M& msg) {
  try {
    ros::serialization::IStream stream(const_cast<uint8_t*>(data), static_cast<uint32_t>(size));
    ros::serialization::deserialize(stream, msg);
    return true;
  } catch (const ros::serialization::StreamOverrunException&) {
    return false;  // rejected input
  }
}

struct Config {
  const char* name;
  ControllerParams controller;
  TrackerParams tracker;
  ForceFieldParams avoidance;
  TrajectoryPtr trajectory;
};

const Config& config(int i) {
  static const Config configs[2] = {
      [] {
        Config c{"defaults+circle", ControllerParams::defaults(), TrackerParams{},
                 ForceFieldParams{}, makeCircle(CircleSpec{})};
        return c;
      }(),
      [] {
        Config c{"paper+reverse+latency+adaptive+eight", ControllerParams::paperPreset(),
                 TrackerParams{}, ForceFieldParams{}, makeEight(EightSpec{})};
        c.controller.allow_reverse = true;
        c.controller.latency = 0.1;
        c.controller.adaptive = true;
        c.tracker.anchor_at_robot = true;
        return c;
      }(),
  };
  return configs[i];
}

class Cycle {
 public:
  explicit Cycle(const Config& c)
      : c_(c), core_(c.controller, c.tracker, c.trajectory, geometry_, c.avoidance) {}

  void check(const TrackerStep& s, const char* where) const {
    const Command& u = s.command;
    const ControllerParams& p = core_.controllerParams();
    if (!std::isfinite(u.u) || !std::isfinite(u.omega) || std::abs(u.u) > p.u_max ||
        std::abs(u.omega) > p.omega_max) {
      char buf[256];
      std::snprintf(buf, sizeof buf, "%s: %s: command (%g, %g) outside |u| <= %g, |w| <= %g",
                    c_.name, where, u.u, u.omega, p.u_max, p.omega_max);
      finding(buf);
    }
    if (!c_.controller.allow_reverse && u.u < 0.0) finding(std::string(c_.name) + ": reversed");
#ifdef PT_FUZZ_REPLAY
    if (s.mode == TrackerMode::kTracking && u.u != 0.0) ++replayStats().tracking_steps;
#endif
  }

  // The robot where the trajectory starts (its controlled point on it), heading along it.
  OdometryInput valid(double t) const {
    const TrajectorySample s = c_.trajectory->sample(std::max(0.0, t - t0_));
    const double yaw = std::atan2(s.v.y(), s.v.x());
    const double a = c_.controller.model.a;
    OdometryInput o;
    o.stamp = t;
    o.x = s.p.x() - a * std::cos(yaw);
    o.y = s.p.y() - a * std::sin(yaw);
    o.qz = std::sin(0.5 * yaw);
    o.qw = std::cos(0.5 * yaw);
    o.u = s.v.norm();
    return o;
  }
  static ScanInput freeScan(double t) {
    ScanInput s;
    s.stamp = t;
    s.angle_min = -M_PI / 2;
    s.angle_max = M_PI / 2;
    s.angle_increment = M_PI / 180;
    s.range_min = 0.0;
    s.range_max = 8.1;
    s.ranges.assign(181, INFINITY);
    return s;
  }
  void validCycle(double t) {
    core_.onScan(freeScan(t), geometry_.laser_mount);
    check(core_.onOdometry(valid(t)), "valid odometry");
  }

  void run(const ScanInput* scan, const OdometryInput* odom) {
    double t = t0_;
    for (int k = 0; k < 3; ++k, t += kPeriod) validCycle(t);
    const double last = t - kPeriod;
    // 1. As they came.
    if (scan) core_.onScan(*scan, geometry_.laser_mount);
    if (odom) check(core_.onOdometry(*odom), "fuzzed odometry");
    if (odom) check(core_.onTimer(odom->stamp), "timer at the odometry's stamp");
    if (scan) check(core_.onTimer(scan->stamp), "timer at the scan's stamp");
    check(core_.onTimer(last + 0.5), "timer, stale odometry");
    // 2. The fuzzed beams, fresh.
    if (scan) {
      ScanInput fresh = *scan;
      fresh.stamp = t;
      core_.onScan(fresh, geometry_.laser_mount);
      check(core_.onOdometry(valid(t)), "valid odometry after the fuzzed scan");
      t += kPeriod;
      fresh.stamp = t;
      core_.onScan(fresh, geometry_.laser_mount);
      check(core_.onOdometry(valid(t)), "valid odometry after the fuzzed scan (2)");
      t += kPeriod;
    }
    // 3. The fuzzed pose and twist, fresh.
    if (odom) {
      OdometryInput fresh = *odom;
      fresh.stamp = t;
      core_.onScan(freeScan(t), geometry_.laser_mount);
      check(core_.onOdometry(fresh), "fuzzed odometry, fresh");
      t += kPeriod;
      validCycle(t);
      check(core_.onTimer(t + 0.05), "timer after the fuzzed odometry");
    }
#ifdef PT_FUZZ_REPLAY
    for (size_t r = 0; r < static_cast<size_t>(Reject::kCount); ++r) {
      replayStats().scan_rejects.n[r] += core_.rejectedScans().n[r];
      replayStats().odom_rejects.n[r] += core_.rejectedOdometry().n[r];
    }
#endif
  }

 private:
  static constexpr double kPeriod = 0.1;
  const double t0_ = 1.0;
  const Config& c_;
  RobotGeometry geometry_;
  TrackerCore core_;
};

}  // namespace
}  // namespace fuzz
}  // namespace pioneer_tracking

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace pioneer_tracking;
  using namespace pioneer_tracking::fuzz;
  if (size < 4 || size > (1u << 24)) return 0;
  uint32_t n;
  std::memcpy(&n, data, 4);
  const size_t left = size - 4;
  const size_t scan_size = n % (left + 1);
  const uint8_t* scan_data = data + 4;
  const uint8_t* odom_data = scan_data + scan_size;
  const size_t odom_size = left - scan_size;

  sensor_msgs::LaserScan scan_msg;
  nav_msgs::Odometry odom_msg;
  const bool have_scan =
      scanLengthsFit(scan_data, scan_size) && deserialize(scan_data, scan_size, scan_msg);
  const bool have_odom =
      odomLengthsFit(odom_data, odom_size) && deserialize(odom_data, odom_size, odom_msg);
#ifdef PT_FUZZ_REPLAY
  ++replayStats().inputs;
  if (!have_scan || !have_odom) ++replayStats().undeserializable;
#endif
  if (!have_scan && !have_odom) return 0;  // rejected input
  const ScanInput scan = toScanInput(scan_msg);
  const OdometryInput odom = toOdometryInput(odom_msg);
  for (int i = 0; i < 2; ++i) {
    Cycle cycle(config(i));
    cycle.run(have_scan ? &scan : nullptr, have_odom ? &odom : nullptr);
  }
  return 0;
}
