// The tracker's input pairing: which odometry is answered when, with which scan, and what the
// waiting report says. A fake host plays the tracker: it records the odometry answered and the
// wait timer's starts and stops, and its view is what a TrackerCore would report.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "pioneer_tracking/core/input_pairing.hpp"

using namespace pioneer_tracking;

namespace {

struct FakeTracker : PairingHost<int> {
  PairingView view;
  std::vector<int> answered;
  int wait_starts = 0, wait_stops = 0;
  bool start_on_answer = true;  // the first answered odometry (with a scan) starts the tracker

  PairingView pairingView() const override { return view; }
  void answerOdometry(const int& msg) override {
    answered.push_back(msg);
    if (start_on_answer && (view.have_scan || !view.require_scan)) view.waiting = false;
  }
  void restartPairWait() override { ++wait_starts; }
  void stopPairWait() override { ++wait_stops; }

  // A scan the core accepts.
  void scan(InputPairing<int>& p, double stamp) {
    view.have_scan = true;
    view.last_scan_stamp = stamp;
    p.onScan(stamp, true);
  }
};

// Lockstep pairs (scan first, then odometry of the same stamp) until the evidence is complete.
void pairUp(FakeTracker& t, InputPairing<int>& p, int first, int n, double period = 0.1) {
  for (int i = 0; i < n; ++i) {
    const double stamp = (first + i) * period;
    t.scan(p, stamp);
    p.onOdometry(first + i, stamp);
  }
}

}  // namespace

TEST(InputPairing, BeforeTheStartTheNewestOdometryWaitsForTheFirstScan) {
  FakeTracker t;
  InputPairing<int> p(t, true);
  p.onOdometry(1, 0.1);
  p.onOdometry(2, 0.2);  // replaces 1: the newest odometry starts
  EXPECT_TRUE(p.holding());
  EXPECT_DOUBLE_EQ(p.heldStamp(), 0.2);
  EXPECT_TRUE(t.answered.empty());
  EXPECT_EQ(t.wait_starts, 0);  // no timer before the start: it waits for as long as it takes
  p.onScan(0.05, false);        // a rejected scan: the core still has none
  EXPECT_TRUE(t.answered.empty());
  t.scan(p, 0.05);  // before the start any accepted scan releases it, even an older one
  EXPECT_EQ(t.answered, std::vector<int>({2}));
  EXPECT_FALSE(p.holding());
  EXPECT_FALSE(t.view.waiting);
}

TEST(InputPairing, WithoutRequiredScansNothingIsHeld) {
  FakeTracker t;
  t.view.require_scan = false;
  InputPairing<int> p(t, true);
  p.onOdometry(1, 0.1);
  EXPECT_EQ(t.answered, std::vector<int>({1}));
  EXPECT_FALSE(p.holding());
}

TEST(InputPairing, ARobotWhoseStampsNeverCoincideNeverWaits) {
  FakeTracker t;
  InputPairing<int> p(t, true);
  for (int i = 0; i < 20; ++i) {
    t.scan(p, 0.1 * i + 0.03);  // the laser 30 ms off the odometry
    p.onOdometry(i, 0.1 * i + 0.1);
  }
  EXPECT_FALSE(p.paired());
  EXPECT_EQ(p.evidence(), 0);
  EXPECT_EQ(t.answered.size(), 20u);
  EXPECT_EQ(t.wait_starts, 0);
}

TEST(InputPairing, SameStampsInEitherOrderAreEvidenceUpToThree) {
  FakeTracker t;
  InputPairing<int> p(t, true);
  t.scan(p, 0.0);
  p.onOdometry(0, 0.0);  // scan first: evidence when the odometry is answered
  EXPECT_EQ(p.evidence(), 1);
  p.onOdometry(1, 0.1);  // odometry first (not paired yet: answered at once) ...
  EXPECT_EQ(t.answered.size(), 2u);
  t.scan(p, 0.1);  // ... then its scan: evidence when the scan is accepted
  EXPECT_EQ(p.evidence(), 2);
  p.onOdometry(2, 0.2);
  p.onScan(0.2, false);  // a rejected scan is no evidence
  EXPECT_EQ(p.evidence(), 2);
  t.scan(p, 0.2);
  EXPECT_TRUE(p.paired());
  pairUp(t, p, 3, 5);
  EXPECT_EQ(p.evidence(), PairingRules::kEvidence);
}

TEST(InputPairing, PairedOdometryWaitsForTheScanOfItsStampOnly) {
  FakeTracker t;
  InputPairing<int> p(t, true);
  pairUp(t, p, 0, 3);
  ASSERT_TRUE(p.paired());
  t.answered.clear();
  p.onOdometry(3, 0.3);  // its scan has not come yet
  EXPECT_TRUE(p.holding());
  EXPECT_EQ(t.wait_starts, 1);
  EXPECT_TRUE(t.answered.empty());
  t.scan(p, 0.25);  // an older scan is not its pair
  EXPECT_TRUE(p.holding());
  EXPECT_TRUE(t.answered.empty());
  t.scan(p, 0.3);  // the scan of its instant: answered now, with it
  EXPECT_FALSE(p.holding());
  EXPECT_EQ(t.answered, std::vector<int>({3}));
  EXPECT_EQ(t.wait_stops, 1);
  EXPECT_EQ(t.view.last_scan_stamp, 0.3);
}

TEST(InputPairing, ANewerScanReleasesToo) {
  FakeTracker t;
  InputPairing<int> p(t, true);
  pairUp(t, p, 0, 3);
  p.onOdometry(3, 0.3);
  ASSERT_TRUE(p.holding());
  t.scan(p, 0.4);  // the scan of 0.3 was lost; 0.4 is newer than the odometry: no more waiting
  EXPECT_FALSE(p.holding());
  EXPECT_EQ(t.answered.back(), 3);
}

TEST(InputPairing, ANewOdometryAnswersTheHeldOneFirstInArrivalOrder) {
  FakeTracker t;
  InputPairing<int> p(t, true);
  pairUp(t, p, 0, 3);
  t.answered.clear();
  p.onOdometry(3, 0.3);
  p.onOdometry(4, 0.4);  // 3 is answered without its scan, then 4 waits for its own
  EXPECT_EQ(t.answered, std::vector<int>({3}));
  EXPECT_TRUE(p.holding());
  EXPECT_DOUBLE_EQ(p.heldStamp(), 0.4);
  EXPECT_EQ(t.wait_starts, 2);
  EXPECT_EQ(t.wait_stops, 1);
}

TEST(InputPairing, ATimeoutAnswersTheHeldOdometryAndDropsTheEvidence) {
  FakeTracker t;
  InputPairing<int> p(t, true);
  pairUp(t, p, 0, 3);
  t.answered.clear();
  p.onOdometry(3, 0.3);
  p.onTimeout();
  EXPECT_EQ(t.answered, std::vector<int>({3}));
  EXPECT_FALSE(p.holding());
  EXPECT_EQ(p.timeouts(), 1u);
  EXPECT_FALSE(p.paired());
  p.onOdometry(4, 0.4);  // no evidence: answered at once
  EXPECT_EQ(t.answered, std::vector<int>({3, 4}));
  p.onTimeout();  // nothing held: nothing happens
  EXPECT_EQ(p.timeouts(), 1u);
}

TEST(InputPairing, ATimeoutBeforeTheStartIsNoTimeout) {
  FakeTracker t;
  InputPairing<int> p(t, true);
  p.onOdometry(1, 0.1);
  p.onTimeout();
  EXPECT_TRUE(p.holding());
  EXPECT_EQ(p.timeouts(), 0u);
  EXPECT_TRUE(t.answered.empty());
}

TEST(InputPairing, WithoutAWaitPairedOdometryIsAnsweredAtOnce) {
  FakeTracker t;
  InputPairing<int> p(t, false);  // ~pair_wait 0
  pairUp(t, p, 0, 3);
  EXPECT_TRUE(p.paired());
  p.onOdometry(3, 0.3);
  EXPECT_FALSE(p.holding());
  EXPECT_EQ(t.answered.back(), 3);
  EXPECT_EQ(t.wait_starts, 0);
}

TEST(InputPairing, OutOfOrderStampsAreAnsweredAtOnce) {
  FakeTracker t;
  InputPairing<int> p(t, true);
  pairUp(t, p, 0, 5);
  t.answered.clear();
  p.onOdometry(9, 0.2);  // older than the last scan (0.4): its scan cannot come later
  EXPECT_EQ(t.answered, std::vector<int>({9}));
  EXPECT_FALSE(p.holding());
  p.onOdometry(10, 0.4);  // the same stamp as the last scan: paired at once
  EXPECT_EQ(t.answered, std::vector<int>({9, 10}));
}

TEST(InputPairing, AfterARestartInTheCoreOdometryWaitsForAScanAgain) {
  // A restart in the core (time went back) clears its scan: the next odometry is held again
  // until a scan comes, as before the first start.
  FakeTracker t;
  InputPairing<int> p(t, true);
  pairUp(t, p, 0, 3);
  t.view.have_scan = false;
  t.view.waiting = true;
  p.onOdometry(5, 0.0);
  EXPECT_TRUE(p.holding());
  EXPECT_EQ(t.wait_starts, 0);
  t.scan(p, 0.0);
  EXPECT_FALSE(p.holding());
  EXPECT_EQ(t.answered.back(), 5);
}

TEST(WaitingReport, NamesWhatIsMissingWithCountsAndAges) {
  WaitState s;
  s.now_wall = 107.0;
  s.started_wall = 100.0;
  s.odometry.topic = "/RosAria/pose";
  s.odometry.have_publisher = false;
  s.scan.topic = "/scan";
  s.scan.received = 12;
  s.scan.last_wall = 106.6;
  s.scan_rejections = {"unknown_frame", "non_finite"};
  EXPECT_EQ(waitingFor(s),
            "odometry on /RosAria/pose (none received in 7 s, no publisher); a scan on /scan (12 "
            "received, the last 0.4 s ago, rejected: unknown_frame, non_finite)");
  s.odometry.received = 3;
  s.odometry.last_wall = 106.0;
  s.odometry.have_publisher = true;
  EXPECT_NE(waitingFor(s).find(
                "odometry on /RosAria/pose (3 received, the last 1.0 s ago, all rejected); "),
            std::string::npos)
      << waitingFor(s);
}

TEST(WaitingReport, HeldOdometryIsNotMissingButItsAgeIsSaid) {
  WaitState s;
  s.now_wall = 12.0;
  s.odometry = {"/odom", 4, 11.5, true};
  s.scan = {"/scan", 0, 0.0, true};
  s.have_odometry = true;
  EXPECT_EQ(waitingFor(s),
            "a scan on /scan (none received in 12 s); odometry on /odom: 4 received, the last "
            "0.5 s ago");
}

TEST(WaitingReport, TheStartServiceWhenNothingElseIsMissing) {
  WaitState s;
  s.now_wall = 12.0;
  s.odometry = {"/odom", 4, 11.5, true};
  s.have_odometry = s.have_scan = true;
  s.start_service = "/tracker/start";
  EXPECT_EQ(waitingFor(s), "");
  s.start_on_odometry = false;
  EXPECT_EQ(waitingFor(s),
            "a call of /tracker/start (start_on_odometry is false); odometry on /odom: 4 "
            "received, the last 0.5 s ago");
  s.start_called = true;
  EXPECT_EQ(waitingFor(s), "");
  s.start_called = false;
  s.waiting = false;  // started: nothing is missing
  EXPECT_EQ(waitingFor(s), "");
}

TEST(WaitingReport, LoggedAfterTwoSecondsThenEveryFive) {
  EXPECT_FALSE(waitReportDue(1.9, -1.0));
  EXPECT_TRUE(waitReportDue(2.0, -1.0));
  EXPECT_FALSE(waitReportDue(6.0, 4.0));
  EXPECT_TRUE(waitReportDue(7.0, 5.0));
}
