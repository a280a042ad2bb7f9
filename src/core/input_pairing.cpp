#include "pioneer_tracking/core/input_pairing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pioneer_tracking {

bool PairingRules::holdBeforeStart(const PairingView& v) {
  return v.require_scan && !v.have_scan && v.waiting;
}

bool PairingRules::waitsForScan(double stamp, const PairingView& v) const {
  return can_wait_ && paired() && v.last_scan_stamp < stamp - kSameStamp;
}

bool PairingRules::scanReleases(double held_stamp, const PairingView& v) {
  return v.have_scan && (v.waiting || v.last_scan_stamp >= held_stamp - kSameStamp);
}

void PairingRules::noteOdometry(double stamp, const PairingView& v) {
  if (v.have_scan && std::abs(v.last_scan_stamp - stamp) < kSameStamp)
    evidence_ = std::min(evidence_ + 1, kEvidence);
  if (std::isfinite(stamp)) last_odom_stamp_ = stamp;
}

void PairingRules::noteScan(double stamp) {
  if (last_odom_stamp_ >= 0.0 && std::abs(stamp - last_odom_stamp_) < kSameStamp)
    evidence_ = std::min(evidence_ + 1, kEvidence);
}

void PairingRules::noteTimeout() {
  evidence_ = 0;  // the scan did not come: no waiting until pairs match again
  ++timeouts_;
}

namespace {

// "none received in 3 s" / "12 received, the last 0.4 s ago".
std::string age(const InputArrivals& a, double now, double started) {
  char b[96];
  if (a.received == 0) {
    std::snprintf(b, sizeof(b), "none received in %.0f s", now - started);
  } else {
    std::snprintf(b, sizeof(b), "%llu received, the last %.1f s ago",
                  static_cast<unsigned long long>(a.received), now - a.last_wall);
  }
  return b;
}

std::string noPublisher(const InputArrivals& a) { return a.have_publisher ? "" : ", no publisher"; }

}  // namespace

std::string waitingFor(const WaitState& s) {
  if (!s.waiting) return "";
  const double now = s.now_wall, t0 = s.started_wall;
  std::string missing;
  auto add = [&](const std::string& m) { missing += (missing.empty() ? "" : "; ") + m; };
  if (!s.have_odometry) {
    add("odometry on " + s.odometry.topic + " (" + age(s.odometry, now, t0) +
        (s.odometry.received ? ", all rejected" : "") + noPublisher(s.odometry) + ")");
  }
  if (s.require_scan && !s.have_scan) {
    std::string why;
    if (s.scan.received > 0) {
      for (const auto& r : s.scan_rejections)
        why += std::string(why.empty() ? ", rejected: " : ", ") + r;
    }
    add("a scan on " + s.scan.topic + " (" + age(s.scan, now, t0) + why + noPublisher(s.scan) +
        ")");
  }
  if (missing.empty() && !s.start_on_odometry && !s.start_called)
    add("a call of " + s.start_service + " (start_on_odometry is false)");
  if (!missing.empty() && s.have_odometry)
    missing += "; odometry on " + s.odometry.topic + ": " + age(s.odometry, now, t0);
  return missing;
}

bool waitReportDue(double since_start, double since_last) {
  return since_start >= 2.0 && (since_last < 0.0 || since_last >= 5.0 - 1e-3);
}

}  // namespace pioneer_tracking
