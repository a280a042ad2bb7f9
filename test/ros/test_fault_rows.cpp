// One row of the fault table (docs/faults.md): the simulator
// (lockstep, sim time) drives the robot on the circle, fault_injector breaks odometry, scans or
// /clock in a window [~start, ~end), and this test checks what the row promises (~expect):
//   stop          the commands are zero from ~start + ~stop_within until ~end, the robot comes to
//                 rest within the distance the timeout, the deceleration ramp and the plant's
//                 time constant allow, and it resumes (u > 0.05 m/s) within 3 s after ~end
//   ride_through  the tracker never stops for it (the fault is harmless: NaN beams)
//   recover       whatever happens inside the window, it tracks again within 3 s after ~end
//   watchdog      the tracker is killed at ~start: the simulator's watchdog (0.6 s) stops the robot
// and in every row: every command finite, inside the limits, zero in the unused Twist fields; the
// tracker alive (status after the window) unless killed.
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "pioneer_tracking/TrackerStatus.h"
#include "pioneer_tracking/core/dynamic_model.hpp"
#include "spin_until.hpp"

using namespace pioneer_tracking;

namespace {
struct Cmd {
  double t;
  geometry_msgs::Twist twist;
};
struct Truth {
  double t, x, y, speed;
};
}  // namespace

TEST(FaultRow, BehavesAsTheTableSays) {
  ros::NodeHandle nh, pnh("~");
  std::string expect, plant = "laser";
  double start = 0, end = 0, stop_within = 0.7, timeout = 0.3;
  ASSERT_TRUE(pnh.getParam("expect", expect));
  ASSERT_TRUE(pnh.getParam("start", start));
  ASSERT_TRUE(pnh.getParam("end", end));
  pnh.getParam("stop_within", stop_within);
  pnh.getParam("timeout", timeout);
  pnh.getParam("plant", plant);
  const double u_max = 0.6, omega_max = M_PI / 3.0, decel = 2.0, To = 0.1;
  const Theta th = Theta::named(plant);
  const double tau = th.theta1 / th.theta4;  // the plant's time constant of u [s]

  std::vector<Cmd> cmds;
  std::vector<Truth> truth;
  std::vector<std::pair<double, std::string>> faults;  // status stamp, fault
  double last_status = -1.0;
  // The tracker's commands reach the robot through this test (relay/cmd_vel -> RosAria/cmd_vel):
  // in lockstep the simulator then waits for this test too, so its clock is the simulator's —
  // not lagging behind a queue — and the kill of the watchdog row happens at its sim time.
  // Each command is attributed to the observation it answers. The simulator's odometry reaches
  // the fault injector through this test too (RosAria/pose -> checker/pose), so a command can
  // only arrive after the test forwarded the odometry it answers: the stamp of the last one
  // forwarded is exact. (This test's /clock, updated on roscpp's own thread, can lag a step or
  // two; a separate subscription to RosAria/pose could lag behind the commands under load.)
  double last_obs = -1.0;
  ros::Publisher pose_out = nh.advertise<nav_msgs::Odometry>("checker/pose", 100);
  auto obs_sub = nh.subscribe<nav_msgs::Odometry>(
      "RosAria/pose", 100000,
      [&](const nav_msgs::Odometry::ConstPtr& m) {
        last_obs = m->header.stamp.toSec();
        pose_out.publish(*m);
      },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  bool killed = false;
  ros::Publisher cmd_out = nh.advertise<geometry_msgs::Twist>("RosAria/cmd_vel", 100);
  auto cmd_sub = nh.subscribe<geometry_msgs::Twist>(
      "relay/cmd_vel", 100000,
      [&](const geometry_msgs::Twist::ConstPtr& m) {
        const double now = last_obs;
        if (expect == "watchdog" && now >= start - 1e-6) {
          if (!killed) {
            killed = true;
            EXPECT_EQ(std::system("rosnode kill /tracker > /dev/null 2>&1"), 0);
          }
          return;  // dead: nothing reaches the robot from now on
        }
        cmds.push_back({now, *m});
        cmd_out.publish(*m);
      },
      ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
  auto status_sub = nh.subscribe<pioneer_tracking::TrackerStatus>(
      "tracker/status", 100000, [&](const pioneer_tracking::TrackerStatus::ConstPtr& s) {
        last_status = s->header.stamp.toSec();
        faults.emplace_back(last_status, s->fault);
      });
  // The simulator holds t = 0 until the ground truth has a subscriber (~wait_for): subscribe to
  // it only once the commands and the status are connected, so that nothing early is missed.
  ASSERT_TRUE(spinUntil(
      [&] {
        return cmd_sub.getNumPublishers() > 0 && status_sub.getNumPublishers() > 0 &&
               obs_sub.getNumPublishers() > 0 && pose_out.getNumSubscribers() > 0 &&
               cmd_out.getNumSubscribers() > 0;
      },
      60.0))
      << "the tracker's cmd_vel and status never connected";
  auto truth_sub = nh.subscribe<nav_msgs::Odometry>(
      "base_pose_ground_truth", 100000, [&](const nav_msgs::Odometry::ConstPtr& m) {
        truth.push_back({m->header.stamp.toSec(), m->pose.pose.position.x, m->pose.pose.position.y,
                         std::hypot(m->twist.twist.linear.x, m->twist.twist.linear.y)});
      });
  const double finish = end + 4.0;
  ASSERT_TRUE(spinUntil([&] { return !truth.empty() && truth.back().t >= finish; }, 240.0))
      << "the run did not reach t = " << finish;

  // Every command: finite, limited, zero where unused.
  for (const auto& c : cmds) {
    const auto& v = c.twist;
    ASSERT_TRUE(std::isfinite(v.linear.x) && std::isfinite(v.angular.z)) << "t " << c.t;
    EXPECT_LE(std::abs(v.linear.x), u_max + 1e-9) << "t " << c.t;
    EXPECT_LE(std::abs(v.angular.z), omega_max + 1e-9) << "t " << c.t;
    EXPECT_EQ(v.linear.y, 0.0);
    EXPECT_EQ(v.linear.z, 0.0);
    EXPECT_EQ(v.angular.x, 0.0);
    EXPECT_EQ(v.angular.y, 0.0);
  }
  auto truthAt = [&](double t) {
    for (const auto& s : truth) {
      if (s.t >= t - 1e-6) return s;
    }
    return truth.back();
  };
  auto moving = [&](double t0, double t1) {
    for (const auto& c : cmds) {
      if (c.t >= t0 && c.t < t1 && c.twist.linear.x > 0.05) return true;
    }
    return false;
  };
  ASSERT_TRUE(moving(start - 2.0, start)) << "not tracking before the fault";
  const Truth at_fault = truthAt(start);
  const double v0 = at_fault.speed;

  // At rest: the true speed below 1 cm/s, and the distance from the fault's start to there.
  auto restAfter = [&](double t0, double& dist) {
    dist = 0.0;
    Truth prev = at_fault;
    for (const auto& s : truth) {
      if (s.t <= start + 1e-6) continue;
      dist += std::hypot(s.x - prev.x, s.y - prev.y);
      prev = s;
      if (s.t >= t0 && s.speed < 0.01) return s.t;
    }
    return -1.0;
  };

  if (expect == "stop") {
    bool any = false;
    for (const auto& c : cmds) {
      if (c.t < start + stop_within || c.t >= end - 1e-6) continue;
      any = true;
      EXPECT_EQ(c.twist.linear.x, 0.0) << "t " << c.t;
      EXPECT_EQ(c.twist.angular.z, 0.0) << "t " << c.t;
    }
    double dist = 0.0;
    const double rest = restAfter(start, dist);
    // Detection after `timeout` (+ a period and the driver's sample of latency), the tracker's
    // ramp at `decel`, then the plant's first-order lag θ1/θ4 (its distance ≈ v·τ).
    const double bound = v0 * (timeout + 2 * To) + v0 * v0 / (2 * decel) + v0 * tau + 0.01;
    EXPECT_GT(rest, 0.0) << "the robot did not come to rest before the window ended";
    EXPECT_LT(rest, end) << "at rest only at " << rest;
    EXPECT_LE(dist, bound);
    EXPECT_TRUE(moving(end, end + 3.0)) << "did not resume after the fault";
    RecordProperty("commands_checked_zero", any ? "yes" : "none in the window");
    RecordProperty("stop_distance_m", std::to_string(dist));
    RecordProperty("stop_distance_bound_m", std::to_string(bound));
    RecordProperty("at_rest_s_after_start", std::to_string(rest - start));
  } else if (expect == "ride_through") {
    for (const auto& f : faults) {
      if (f.first >= start && f.first < end) {
        EXPECT_EQ(f.second, "") << "t " << f.first;
      }
    }
    EXPECT_TRUE(moving(start, end));
    EXPECT_TRUE(moving(end, end + 3.0));
  } else if (expect == "recover") {
    EXPECT_TRUE(moving(end, end + 3.0)) << "did not resume after the fault";
  } else if (expect == "watchdog") {
    ASSERT_TRUE(killed);
    double dist = 0.0;
    const double rest = restAfter(start, dist);
    // RosAria's (and our simulator's) watchdog: 0.6 s without a command → zero set-point; then
    // the plant's lag.
    const double bound = v0 * (0.6 + To) + v0 * tau + 0.01;
    EXPECT_GT(rest, 0.0) << "the robot never came to rest";
    EXPECT_LE(rest - start, 0.6 + To + 5 * tau);
    EXPECT_LE(dist, bound);
    RecordProperty("stop_distance_m", std::to_string(dist));
    RecordProperty("stop_distance_bound_m", std::to_string(bound));
    RecordProperty("at_rest_s_after_kill", std::to_string(rest - start));
  } else {
    FAIL() << "unknown ~expect '" << expect << "'";
  }
  if (expect != "watchdog") {
    EXPECT_GT(last_status, end + 1.0) << "the tracker is not alive after the fault";
  }
  RecordProperty("speed_at_fault", std::to_string(v0));
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_fault_rows");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
