// rostest client of simulator_node on sim time, in lockstep: it answers every odometry message
// with a command (it is the controller), so results do not depend on the machine's load. Wall
// time appears only as a guard against a hung simulator (a failure, never a pass).
//   SimulatorIdeal.*    (simulator_ideal.test): scan vs analytic ranges, cmd_vel vs DynamicModel,
//                       the watchdog
//   SimulatorLockstep.* (simulator_lockstep.test): two runs with the same seed (lab profile) give
//                       identical ground truth
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Empty.h>

#include <cmath>
#include <functional>
#include <map>

#include "pioneer_tracking/core/dynamic_model.hpp"
#include "pioneer_tracking/ros/conversions.hpp"
#include "spin_until.hpp"

using namespace pioneer_tracking;

namespace {

struct Harness {
  ros::NodeHandle nh;
  ros::Publisher cmd;
  ros::Subscriber pose_sub, truth_sub, scan_sub;
  /// The controller: a command for each odometry message, or nothing (no reply).
  std::function<bool(const nav_msgs::Odometry&, Command&)> controller =
      [](const nav_msgs::Odometry&, Command& c) {
        c = Command{};
        return true;
      };
  bool recording = false;      ///< set once the post-reset t = 0 observation arrived
  bool awaiting_zero = false;  ///< after a reset: ignore the old run's observations
  long last_index = -1;
  std::map<long, nav_msgs::Odometry> truth, odom;  ///< by sample index k (t = k·0.1 s)
  sensor_msgs::LaserScan first_scan;
  bool have_scan = false;

  // Deep queues: no sample may be dropped while a test is busy.
  Harness() {
    cmd = nh.advertise<geometry_msgs::Twist>("RosAria/cmd_vel", 10);
    ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
    pose_sub = nh.subscribe("RosAria/pose", 100000, &Harness::onPose, this, hints);
    truth_sub = nh.subscribe("base_pose_ground_truth", 100000, &Harness::onTruth, this, hints);
    scan_sub = nh.subscribe("scan", 10, &Harness::onScan, this, hints);
  }
  static long index(const ros::Time& stamp) { return std::lround(stamp.toSec() / 0.1); }
  void onPose(const nav_msgs::Odometry::ConstPtr& m) {
    last_index = index(m->header.stamp);
    if (awaiting_zero) {
      if (!m->header.stamp.isZero()) return;  // the old run: no answer (the simulator drops them)
      awaiting_zero = false;
      recording = true;
    }
    if (recording) odom[index(m->header.stamp)] = *m;
    Command c;
    if (cmd && controller(*m, c)) cmd.publish(toTwist(c));
  }
  void onTruth(const nav_msgs::Odometry::ConstPtr& m) {
    if (recording && !awaiting_zero) truth[index(m->header.stamp)] = *m;
  }
  void onScan(const sensor_msgs::LaserScan::ConstPtr& m) {
    if (!have_scan && m->header.stamp.isZero()) {
      first_scan = *m;
      have_scan = true;
    }
  }
  /// Spins until `pred` holds; false after `wall_limit` seconds (the simulator hung).
  bool spinUntil(const std::function<bool()>& pred, double wall_limit = 60.0) {
    return pioneer_tracking::spinUntil(pred, wall_limit);
  }
  /// Resets the simulator and waits for its new t = 0 observation. The old run is first let past
  /// t = 0, so its observations (stamp > 0) cannot be taken for the new run's.
  bool reset() {
    if (!spinUntil([&] { return last_index > 0; })) return false;
    recording = false;
    awaiting_zero = true;
    truth.clear();
    odom.clear();
    std_srvs::Empty e;
    if (!ros::service::waitForService("simulator/reset", 30000)) return false;
    if (!ros::service::call("simulator/reset", e)) return false;
    return spinUntil([&] { return recording; });
  }
  bool truthAt(long k) const { return truth.count(k) > 0; }
};

Harness* H = nullptr;

// Samples are indexed by k, t = k·0.1 s (stamps are rounded to nanoseconds in the messages).
long sampleTime(int k) { return k; }

}  // namespace

// A scan of a known world (a wall at x = 3 m, laser 0.02 m ahead of the axle at the origin):
// every beam that hits the wall within 3σ (σ = 5 mm) of the analytic range; beams that miss it
// report +inf (REP 117). With 181 Gaussian beams, 3σ holds for 99.7 % of them: at most 1 outside
// is allowed, none beyond 5σ.
TEST(SimulatorIdeal, ScanMatchesAnalyticRanges) {
  ASSERT_TRUE(H->spinUntil([&] { return H->have_scan; })) << "no scan at t = 0";
  const sensor_msgs::LaserScan& s = H->first_scan;
  EXPECT_EQ(s.header.frame_id, "laser");
  ASSERT_EQ(s.ranges.size(), 181u);
  EXPECT_NEAR(s.angle_min, -M_PI / 2, 1e-6);
  EXPECT_NEAR(s.angle_max, M_PI / 2, 1e-6);
  EXPECT_FLOAT_EQ(s.range_max, 8.1f);
  const double sigma = 0.005, lx = 0.02;
  int hits = 0, outside3 = 0, inf_ok = 0;
  for (size_t i = 0; i < s.ranges.size(); ++i) {
    const double b = s.angle_min + i * s.angle_increment;
    const double c = std::cos(b);
    const double expected = c > 1e-9 ? (3.0 - lx) / c : INFINITY;
    const bool hits_wall =
        std::isfinite(expected) && expected <= 8.1 && std::abs(expected * std::sin(b)) <= 5.0;
    if (!hits_wall) {
      EXPECT_TRUE(std::isinf(s.ranges[i]) && s.ranges[i] > 0) << "beam " << i << " " << s.ranges[i];
      ++inf_ok;
      continue;
    }
    ++hits;
    const double err = std::abs(s.ranges[i] - expected);
    EXPECT_LT(err, 5 * sigma) << "beam " << i;
    if (err > 3 * sigma) ++outside3;
  }
  EXPECT_GT(hits, 100);
  EXPECT_GT(inf_ok, 10);
  EXPECT_LE(outside3, 1);
}

// cmd_vel (0.3 m/s, 0) for 2 s of sim time: the ground truth equals DynamicModel's prediction
// (nominal θ, RK4, zero-order hold over each 0.1 s period) within 1 mm.
TEST(SimulatorIdeal, CmdVelMatchesDynamicModel) {
  H->controller = [](const nav_msgs::Odometry& m, Command& c) {
    c = m.header.stamp.toSec() < 2.0 - 1e-6 ? Command{0.3, 0.0} : Command{};
    return true;
  };
  ASSERT_TRUE(H->reset());
  const long t2 = sampleTime(20);
  ASSERT_TRUE(H->spinUntil([&] { return H->truthAt(t2); }));
  const DynamicModel model(ModelParams{Theta::nominal(), 0.2});
  State x{0.2, 0.0, 0.0, 0.0, 0.0};  // controlled point of base (0, 0, 0)
  for (int k = 0; k < 20; ++k) x = model.rk4Step(x, Command{0.3, 0.0}, 0.1, 10);
  const nav_msgs::Odometry& g = H->truth.at(t2);
  EXPECT_NEAR(g.pose.pose.position.x, x.x - 0.2, 1e-3);
  EXPECT_NEAR(g.pose.pose.position.y, 0.0, 1e-3);
  EXPECT_NEAR(g.twist.twist.linear.x, x.u, 1e-3);
  EXPECT_GT(g.pose.pose.position.x, 0.4);  // it really drove (≈ 0.53 m)
  RecordProperty("x_at_2s_m", std::to_string(g.pose.pose.position.x));
}

// The watchdog: commands (0.3, 0) until t = 1 s, then the controller goes away. RosAria's watchdog
// (0.6 s after the last command, at t = 0.9 s) zeroes the set-point; the robot is still driving
// at t = 1.5 s and has stopped (< 1 cm/s) 1 s after the watchdog, having coasted < 10 cm.
TEST(SimulatorIdeal, WatchdogStopsRobot) {
  H->controller = [](const nav_msgs::Odometry& m, Command& c) {
    if (m.header.stamp.toSec() < 1.0 - 1e-6) {
      c = Command{0.3, 0.0};
      return true;
    }
    return false;
  };
  ASSERT_TRUE(H->reset());
  ASSERT_TRUE(H->spinUntil([&] { return H->odom.count(sampleTime(10)) > 0; }));
  // The controller stops answering and goes away: the simulator steps on after each
  // lockstep_timeout (1 s wall); no command arrives in between, so the motion is the same
  // however long that takes.
  H->cmd.shutdown();
  const long t_end = sampleTime(27);
  ASSERT_TRUE(H->spinUntil([&] { return H->truthAt(t_end); }));
  const auto u = [&](int k) { return H->truth.at(sampleTime(k)).twist.twist.linear.x; };
  const auto x = [&](int k) { return H->truth.at(sampleTime(k)).pose.pose.position.x; };
  EXPECT_GT(u(15), 0.25);  // before the watchdog: still at speed
  EXPECT_LT(u(26), 0.01);  // one second after it: stopped
  EXPECT_LT(x(27) - x(16), 0.10);
  RecordProperty("coast_distance_m", std::to_string(x(27) - x(16)));
}

// Lockstep determinism: a controller that reacts to the noisy odometry (lab profile) drives for
// 5 s; after ~reset the same run again gives bit-identical ground truth.
TEST(SimulatorLockstep, SameSeedSameGroundTruth) {
  H->controller = [](const nav_msgs::Odometry& m, Command& c) {
    const double y = m.pose.pose.position.y, yaw = yawOf(m.pose.pose.orientation);
    c = Command{0.3, -2.0 * y - 1.5 * yaw + 0.2};
    return true;
  };
  std::map<long, nav_msgs::Odometry> runs[2];
  for (int r = 0; r < 2; ++r) {
    ASSERT_TRUE(H->reset());
    ASSERT_TRUE(H->spinUntil([&] { return H->truthAt(sampleTime(50)); }));
    runs[r] = H->truth;
  }
  int compared = 0, noisy = 0;
  for (int k = 0; k <= 50; ++k) {
    const long t = sampleTime(k);
    ASSERT_TRUE(runs[0].count(t) && runs[1].count(t)) << t;
    const auto& a = runs[0].at(t).pose.pose;
    const auto& b = runs[1].at(t).pose.pose;
    EXPECT_EQ(a.position.x, b.position.x) << t;
    EXPECT_EQ(a.position.y, b.position.y) << t;
    EXPECT_EQ(a.orientation.z, b.orientation.z) << t;
    ++compared;
    if (H->odom.count(t) &&
        H->odom.at(t).pose.pose.position.y != runs[1].at(t).pose.pose.position.y) {
      ++noisy;  // the odometry the controller saw was really noisy
    }
  }
  EXPECT_EQ(compared, 51);
  EXPECT_GT(noisy, 40);
  EXPECT_GT(runs[0].at(sampleTime(50)).pose.pose.position.x, 0.0);  // it drove ≈ 1.4 m
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_simulator_node");
  Harness h;
  H = &h;
  const int rc = RUN_ALL_TESTS();
  H = nullptr;
  return rc;
}
