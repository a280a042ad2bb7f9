// Which scan goes with which odometry: the tracker's input pairing, ROS-free (tracker_node feeds
// it the stamps and the messages; TrackerCore's state is read through PairingView).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace pioneer_tracking {

/// What the pairing rules read of the tracker when they decide (TrackerCore's state then).
struct PairingView {
  bool require_scan = true;      ///< TrackerParams::require_scan
  bool have_scan = false;        ///< a scan has been accepted since the (re)start
  bool waiting = true;           ///< not started yet (TrackerMode::kWaiting)
  double last_scan_stamp = 0.0;  ///< [s] stamp of the last accepted scan
};

/// The pairing rules on stamps alone, and the evidence they keep.
///
/// A control step must see the obstacles of its own instant. Odometry and scan of one instant
/// travel on two connections, so either may arrive first:
/// - before the start, while a scan is required and none has been accepted, an odometry is held
///   until a scan arrives (the first step then sees both), or replaced by newer odometry;
/// - afterwards, with a source that stamps scans and odometry alike (the last kEvidence odometry
///   messages each found the scan of their stamp: a simulator), an odometry whose scan has not
///   arrived yet is held until a scan of at least its stamp arrives, or until the wait runs out
///   (tracker_node's ~pair_wait, wall time; a time-out drops the evidence until pairs match again).
///   A real robot's stamps never coincide: no evidence, no wait there.
/// Every odometry is answered once, in the order it arrived. A held odometry is answered before a
/// newer one.
class PairingRules {
 public:
  /// Consecutive same-stamp pairs that show a source stamping scans and odometry alike.
  static constexpr int kEvidence = 3;
  /// [s] two stamps closer than this are one instant.
  static constexpr double kSameStamp = 1e-9;

  /// can_wait: whether an odometry may wait for its scan after the start (~pair_wait > 0).
  explicit PairingRules(bool can_wait) : can_wait_(can_wait) {}

  /// Before the start: an odometry is held while a scan is required and none was accepted.
  static bool holdBeforeStart(const PairingView& v);
  /// After the start: an odometry of `stamp` waits for its scan (evidence, and no scan of its
  /// instant yet).
  bool waitsForScan(double stamp, const PairingView& v) const;
  /// The scan just handled releases the odometry held at `held_stamp`: before the start any
  /// accepted scan does; afterwards one of at least its stamp.
  static bool scanReleases(double held_stamp, const PairingView& v);

  /// An odometry of `stamp` is answered: evidence when the last accepted scan has its stamp.
  void noteOdometry(double stamp, const PairingView& v);
  /// A scan of `stamp` was accepted: evidence when the last odometry answered has its stamp.
  void noteScan(double stamp);
  /// The wait for a scan ran out: the evidence is dropped.
  void noteTimeout();

  /// The source is judged to stamp scans and odometry alike.
  bool paired() const { return evidence_ >= kEvidence; }
  int evidence() const { return evidence_; }
  /// Waits that ran out.
  std::uint64_t timeouts() const { return timeouts_; }
  bool canWait() const { return can_wait_; }

 private:
  bool can_wait_;
  int evidence_ = 0;
  std::uint64_t timeouts_ = 0;
  double last_odom_stamp_ = -1.0;  ///< [s] of the last odometry answered (< 0: none)
};

/// Where InputPairing sends its decisions: the node answers odometry and runs the wait's timer.
template <class Msg>
class PairingHost {
 public:
  virtual ~PairingHost() = default;
  /// The tracker's state now (asked again after every odometry answered).
  virtual PairingView pairingView() const = 0;
  /// Answer one odometry now (the control step).
  virtual void answerOdometry(const Msg& msg) = 0;
  /// (Re)start the wait for the held odometry's scan; onTimeout() when it runs out.
  virtual void restartPairWait() = 0;
  /// The held odometry was released: its wait is over.
  virtual void stopPairWait() = 0;
};

/// The pairing state machine: holds at most one odometry message and tells the host when to
/// answer it. Msg is what the node passes (a message pointer); the rules see only its stamp.
template <class Msg>
class InputPairing : public PairingRules {
 public:
  InputPairing(PairingHost<Msg>& host, bool can_wait) : PairingRules(can_wait), host_(host) {}

  /// An odometry of `stamp` arrived.
  void onOdometry(const Msg& msg, double stamp) {
    if (holdBeforeStart(host_.pairingView())) {
      held_.emplace(msg, stamp);  // replaces an older one: the newest odometry starts
      return;
    }
    if (held_) release();
    if (waitsForScan(stamp, host_.pairingView())) {
      held_.emplace(msg, stamp);
      host_.restartPairWait();
      return;
    }
    answer(msg, stamp);
  }

  /// A scan of `stamp` was handled by the tracker (accepted: the tracker took it).
  void onScan(double stamp, bool accepted) {
    if (accepted) noteScan(stamp);
    if (held_ && scanReleases(held_->second, host_.pairingView())) release();
  }

  /// The wait for the held odometry's scan ran out (the host's timer).
  void onTimeout() {
    if (!held_ || host_.pairingView().waiting) return;
    noteTimeout();
    release();
  }

  /// An odometry is held (waiting for its scan).
  bool holding() const { return held_.has_value(); }
  /// [s] the held odometry's stamp (when holding()).
  double heldStamp() const { return held_ ? held_->second : 0.0; }

 private:
  void release() {
    const std::pair<Msg, double> m = std::move(*held_);
    held_.reset();
    host_.stopPairWait();
    answer(m.first, m.second);
  }
  void answer(const Msg& msg, double stamp) {
    noteOdometry(stamp, host_.pairingView());
    host_.answerOdometry(msg);
  }

  PairingHost<Msg>& host_;
  std::optional<std::pair<Msg, double>> held_;
};

/// The arrivals of one input, for the waiting report.
struct InputArrivals {
  std::string topic;
  std::uint64_t received = 0;  ///< messages received (rejected ones too)
  double last_wall = 0.0;      ///< [wall s] when the last one arrived
  bool have_publisher = true;
};

/// What the tracker still waits for before it starts, from its state.
struct WaitState {
  bool waiting = true;        ///< not started yet
  double now_wall = 0.0;      ///< [wall s]
  double started_wall = 0.0;  ///< [wall s] when the node started
  InputArrivals odometry, scan;
  bool have_odometry = false;  ///< the core has odometry, or one is held
  bool require_scan = true, have_scan = false;
  std::vector<std::string> scan_rejections;  ///< the reasons scans were rejected for
  bool start_on_odometry = true, start_called = false;
  std::string start_service;
};

/// "odometry on /x (none received in 3 s, no publisher); a scan on /scan (...)": what is
/// missing, by topic name, with counts and ages; "" when nothing is or the tracker has started.
std::string waitingFor(const WaitState& s);

/// The waiting report is logged first 2 s after the start (a normal start connects within
/// them), then every 5 s: due at `since_start` wall seconds, the last logged `since_last` ago
/// (< 0: never).
bool waitReportDue(double since_start, double since_last);

}  // namespace pioneer_tracking
