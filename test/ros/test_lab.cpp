// rostest client for what a lab meets on the robot and at wall-clock pace.
//   RobotLaunch.* (robot_launch.test): robot.launch with the drivers off and non-default driver
//                 names (rosaria:=, scan_topic:=), a scenario file and an identified-theta overlay.
//                 This test stands in for the drivers: it publishes odometry (and, later, scans) on
//                 the remapped names. Checked: on the master, the tracker subscribes and publishes
//                 the remapped names; while no scan comes, the tracker says so by topic name in its
//                 log and in /diagnostics, repeatedly; once scans come it starts, with the
//                 overlay's theta in the law and the preset in force reported.
//   RealtimeRun.* (sim_realtime.test): sim.launch at pace:=realtime; the tracker's trajectory is
//                 restarted by this test (so it starts late, as a tracker that connects late does);
//                 the simulator's summary.json must say what the tracker's own status says.
// Wall time: the robot launch runs on wall time (as on the robot); elsewhere only as a guard.
#include <algorithm>
#include <utility>
#include <vector>

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/master.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Log.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Time.h>
#include <std_srvs/Empty.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "pioneer_tracking/TrackerStatus.h"
#include "pioneer_tracking/io/scenario_loader.hpp"
#include "pioneer_tracking/sim/metrics.hpp"
#include "spin_until.hpp"

using namespace pioneer_tracking;

namespace {

/// The master's view: topic -> nodes, for publications (0) or subscriptions (1).
std::map<std::string, std::set<std::string>> systemState(int which) {
  std::map<std::string, std::set<std::string>> out;
  XmlRpc::XmlRpcValue req, res, payload;
  req[0] = ros::this_node::getName();
  if (!ros::master::execute("getSystemState", req, res, payload, false)) return out;
  XmlRpc::XmlRpcValue& list = payload[which];
  for (int i = 0; i < list.size(); ++i) {
    std::set<std::string>& nodes = out[static_cast<std::string>(list[i][0])];
    for (int j = 0; j < list[i][1].size(); ++j)
      nodes.insert(static_cast<std::string>(list[i][1][j]));
  }
  return out;
}

bool has(const std::map<std::string, std::set<std::string>>& m, const std::string& topic,
         const std::string& node) {
  const auto it = m.find(topic);
  return it != m.end() && it->second.count(node) > 0;
}

std::string value(const diagnostic_msgs::DiagnosticStatus& st, const std::string& key) {
  for (const auto& kv : st.values)
    if (kv.key == key) return kv.value;
  return "";
}

/// The robot's drivers as this test plays them: odometry at 10 Hz (the robot at rest at the
/// origin), and scans at 10 Hz once `scans` is set (nothing within 7.9 m).
struct FakeDrivers {
  ros::Publisher odom, scan;
  ros::WallTimer timer;
  bool scans = false;
  std::string scan_frame = "laser";
  void start(ros::NodeHandle& nh, const std::string& pose_topic, const std::string& scan_topic) {
    odom = nh.advertise<nav_msgs::Odometry>(pose_topic, 10);
    scan = nh.advertise<sensor_msgs::LaserScan>(scan_topic, 10);
    timer = nh.createWallTimer(ros::WallDuration(0.1), [this](const ros::WallTimerEvent&) {
      const ros::Time now = ros::Time::now();
      if (scans) {
        sensor_msgs::LaserScan s;
        s.header.stamp = now;
        s.header.frame_id = scan_frame;
        s.angle_min = -M_PI / 2;
        s.angle_max = M_PI / 2;
        s.angle_increment = M_PI / 180;
        s.range_min = 0.0;
        s.range_max = 8.0;
        s.ranges.assign(181, 7.9f);
        scan.publish(s);
      }
      nav_msgs::Odometry o;
      o.header.stamp = now;
      o.header.frame_id = "odom";
      o.child_frame_id = "base_link";
      o.pose.pose.orientation.w = 1.0;
      odom.publish(o);
    });
  }
};

/// A number of summary.json by key (NaN when null or absent).
double jsonNumber(const std::string& text, const std::string& key) {
  const std::string k = "\"" + key + "\": ";
  const auto at = text.find(k);
  if (at == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  const char* p = text.c_str() + at + k.size();
  if (std::string(p, 4) == "null") return std::numeric_limits<double>::quiet_NaN();
  if (std::string(p, 4) == "true") return 1.0;
  if (std::string(p, 5) == "false") return 0.0;
  return std::strtod(p, nullptr);
}

}  // namespace

// ---------------------------------------------------------------------------------------------

TEST(RobotLaunch, TrackerUsesTheRemappedTopics) {
  const std::string pose = privateParam("pose_topic"), cmd = privateParam("cmd_vel_topic"),
                    scan = privateParam("scan_topic");
  ASSERT_FALSE(pose.empty() || cmd.empty() || scan.empty());
  std::map<std::string, std::set<std::string>> subs, pubs;
  const bool up = spinUntil(
      [&] {
        subs = systemState(1);
        pubs = systemState(0);
        return has(subs, pose, "/tracker") && has(subs, scan, "/tracker") &&
               has(pubs, cmd, "/tracker");
      },
      30.0);
  EXPECT_TRUE(up) << "the tracker does not subscribe " << pose << " and " << scan << " and publish "
                  << cmd;
  // … and not the defaults the remaps were meant to replace.
  EXPECT_FALSE(has(subs, "/scan", "/tracker"));
  EXPECT_FALSE(has(subs, "/RosAria/pose", "/tracker"));
  EXPECT_FALSE(has(pubs, "/RosAria/cmd_vel", "/tracker"));
}

TEST(RobotLaunch, MissingScanReportedByNameUntilItArrivesThenOverlayThetaInTheLaw) {
  ros::NodeHandle nh;
  const std::string pose = privateParam("pose_topic"), cmd = privateParam("cmd_vel_topic"),
                    scan = privateParam("scan_topic");
  // What the operator sees: /diagnostics and the log (/rosout).
  int warn_naming_scan = 0;
  bool ok_after_scans = false;
  std::string preset, waiting, scenario, last_message;
  long unknown_frame = 0;
  bool scans_on = false;
  auto diag_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 100, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& d) {
        for (const auto& st : d->status) {
          if (st.name.find("tracker") == std::string::npos) continue;
          last_message = st.message;
          preset = value(st, "controller preset");
          scenario = value(st, "scenario");
          waiting = value(st, "waiting for");
          const std::string u = value(st, "rejected scans: unknown_frame");
          if (!u.empty()) unknown_frame = std::stol(u);
          if (!scans_on && st.level == diagnostic_msgs::DiagnosticStatus::WARN &&
              st.message.find(scan) != std::string::npos)
            ++warn_naming_scan;
          if (scans_on && st.level == diagnostic_msgs::DiagnosticStatus::OK && waiting == "-")
            ok_after_scans = true;
        }
      });
  int log_naming_scan = 0;
  auto log_sub =
      nh.subscribe<rosgraph_msgs::Log>("/rosout", 100, [&](const rosgraph_msgs::Log::ConstPtr& m) {
        if (m->name == "/tracker" && m->level >= rosgraph_msgs::Log::WARN &&
            m->msg.find("waiting for") != std::string::npos &&
            m->msg.find(scan) != std::string::npos)
          ++log_naming_scan;
      });
  FakeDrivers drivers;
  drivers.start(nh, pose, scan);
  // Reported by name within a few seconds, and again and again while it is missing (the log
  // every 5 s, the diagnostics every second).
  EXPECT_TRUE(spinUntil([&] { return warn_naming_scan >= 1 && log_naming_scan >= 1; }, 8.0))
      << "diagnostics naming " << scan << ": " << warn_naming_scan
      << ", log lines: " << log_naming_scan << "; last diagnostics message: '" << last_message
      << "'";
  EXPECT_TRUE(spinUntil([&] { return warn_naming_scan >= 4 && log_naming_scan >= 2; }, 10.0))
      << "not repeated: " << warn_naming_scan << " diagnostics, " << log_naming_scan
      << " log lines";
  EXPECT_NE(waiting.find("odometry on " + pose), std::string::npos) << waiting;  // and its age
  EXPECT_NE(waiting.find("received, the last"), std::string::npos) << waiting;

  // Scans in a frame the tracker cannot place (not the URDF's laser link, no transform): rejected
  // as unknown_frame (counted so, and named in the waiting report), not as empty scans.
  drivers.scan_frame = "lab_laser_mount";
  drivers.scans = true;
  EXPECT_TRUE(spinUntil(
      [&] {
        return unknown_frame > 0 && waiting.find("rejected: unknown_frame") != std::string::npos;
      },
      10.0))
      << "unknown_frame " << unknown_frame << "; waiting for: '" << waiting << "'";
  drivers.scans = false;

  // The scans arrive: the tracker starts, commands go out on the driver's name, the diagnostics
  // say OK, and the law runs with the overlay's theta and the preset in force.
  std::vector<pioneer_tracking::TrackerStatus> tracking;
  auto status_sub = nh.subscribe<pioneer_tracking::TrackerStatus>(
      "tracker/status", 1000, [&](const pioneer_tracking::TrackerStatus::ConstPtr& s) {
        if (s->mode == "tracking") tracking.push_back(*s);
      });
  int cmds = 0;
  auto cmd_sub = nh.subscribe<geometry_msgs::Twist>(
      cmd, 100, [&](const geometry_msgs::Twist::ConstPtr&) { ++cmds; });
  drivers.scan_frame = "laser";
  scans_on = drivers.scans = true;
  // robot.launch starts on request only (auto_start:=false): until then the tracker says so.
  EXPECT_TRUE(spinUntil(
      [&] { return waiting.find("a call of /tracker/start") != std::string::npos; }, 10.0))
      << "waiting for: '" << waiting << "'";
  EXPECT_TRUE(tracking.empty()) << "moved before ~start";
  std_srvs::Empty e;
  ASSERT_TRUE(ros::service::call("tracker/start", e));
  EXPECT_TRUE(spinUntil([&] { return ok_after_scans && !tracking.empty() && cmds > 0; }, 15.0))
      << "after the scans came: diagnostics '" << last_message << "', " << tracking.size()
      << " tracking statuses, " << cmds << " commands on " << cmd;
  ASSERT_FALSE(tracking.empty());
  std::vector<double> theta;
  ASSERT_TRUE(ros::NodeHandle("~").getParam("overlay_theta", theta));
  ASSERT_EQ(theta.size(), 6u);
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(tracking.back().theta[i], theta[i]) << "theta" << i + 1;
  }
  // The scenario's own theta (nominal) is not what the law uses.
  const Scenario sc = loadScenario(privateParam("scenario"));
  EXPECT_NE(sc.controller.model.theta.theta1, theta[0]);
  EXPECT_EQ(preset, privateParam("expect_preset"));
  EXPECT_EQ(scenario, privateParam("scenario"));
  // robot.launch anchors the trajectory at the robot (odometry frame origin = wherever the driver
  // started): the reference starts at the controlled point, not at the scenario's coordinates.
  const auto& first = tracking.front();
  if (first.t_trajectory == 0.0) {
    EXPECT_NEAR(first.reference.x, first.controlled_point.x, 1e-9);
    EXPECT_NEAR(first.reference.y, first.controlled_point.y, 1e-9);
  }
}

// ---------------------------------------------------------------------------------------------

TEST(RealtimeRun, SummaryIsTheTrackersOwnView) {
  ros::NodeHandle nh;
  Scenario sc;
  {
    ScenarioOverrides ov;
    ov.profile = privateParam("profile");
    sc = loadScenario(privateParam("scenario"), ov);
  }
  const double T = sc.trajectory->duration();
  const std::string summary_file = privateParam("results_dir") + "/summary.json";
  std::remove(summary_file.c_str());
  std::vector<pioneer_tracking::TrackerStatus> statuses;  // all, from before the restart on
  auto status_sub = nh.subscribe<pioneer_tracking::TrackerStatus>(
      "tracker/status", 100000,
      [&](const pioneer_tracking::TrackerStatus::ConstPtr& s) { statuses.push_back(*s); });
  double start = -1.0;
  auto start_sub = nh.subscribe<std_msgs::Time>(
      "tracker/trajectory_start", 10,
      [&](const std_msgs::Time::ConstPtr& m) { start = m->data.toSec(); });
  // The first start, then this test's restart 1.5 s into the run (sim time): from there on it sees
  // every status, and the simulator's t = 0 is well before the tracker's.
  ASSERT_TRUE(spinUntil([&] { return start >= 0.0 && status_sub.getNumPublishers() > 0; }, 60.0));
  ASSERT_TRUE(spinUntil([&] { return ros::Time::now().toSec() >= 1.5; }, 30.0));
  const double first_start = start;
  std_srvs::Empty e;
  ASSERT_TRUE(ros::service::call("tracker/stop", e));
  ASSERT_TRUE(ros::service::call("tracker/start", e));
  ASSERT_TRUE(spinUntil([&] { return start > first_start; }, 30.0));
  const double restart = start;
  EXPECT_GT(restart, 1.0) << "the tracker restarted at t = " << restart << ": not late";
  std::string text;
  ASSERT_TRUE(spinUntil(
      [&] {
        std::ifstream f(summary_file);
        if (!f) return false;
        std::stringstream ss;
        ss << f.rdbuf();
        text = ss.str();
        return text.find("\"counted_samples\"") != std::string::npos;  // written whole
      },
      T + 60.0))
      << summary_file << " never written";
  // The tracker's own view: its statuses from its (re)start to the trajectory's end.
  TrackingMetrics own(sc.metrics);
  long own_samples = 0;
  double last_t = -1.0;
  std::vector<std::pair<double, double>> own_errors;  // (t, error) of the tracker's own view
  for (const auto& st : statuses) {
    if (st.header.stamp.toSec() < restart - 1e-9 || st.mode != "tracking") continue;
    EXPECT_GE(st.t_trajectory, last_t - 1e-9)
        << "the trajectory restarted again at " << st.header.stamp.toSec();
    last_t = st.t_trajectory;
    if (st.t_trajectory > T + 1e-9) continue;
    own.add(st.t_trajectory, Vec2(st.reference.x, st.reference.y),
            Vec2(st.controlled_point.x, st.controlled_point.y));
    own_errors.emplace_back(st.t_trajectory, (Vec2(st.reference.x, st.reference.y) -
                                              Vec2(st.controlled_point.x, st.controlled_point.y))
                                                 .norm());
    ++own_samples;
  }
  const TrackingSummary o = own.summary();
  ASSERT_GT(own_samples, 0.9 * T / 0.1) << "the tracker's statuses: " << own_samples;
  ASSERT_TRUE(o.reached) << "the tracker's own view: never reached";
  EXPECT_EQ(jsonNumber(text, "reached"), 1.0) << text;
  // Equal within the noise between what the tracker measures (odometry) and the truth: the lab
  // profile's odometry drifts a few mm over the run (param odometry_tolerance, from the runner's
  // log of the same scenario: |measured − true| error), and reaching is judged on 0.1 s samples.
  double tol = 0.0;
  ASSERT_TRUE(ros::NodeHandle("~").getParam("odometry_tolerance", tol));
  // The reach rule (the error stopped decreasing, then held below the threshold) is not compared
  // sample for sample: on the noisy odometry its settle test fires earlier while the true error
  // still converges smoothly (default law: tracker 5.7 s, truth 7.5 s). The maxima are compared
  // over the same samples instead: the tracker's own view from the simulator's reach time on.
  // The same for the RMS (a fresh-clone run: truth 2.0 mm from 8.3 s, the tracker's own view
  // 7.0 mm from its earlier reach, most of it the approach's tail).
  const double sim_reach = jsonNumber(text, "reach_time_s");
  double own_max = 0.0, own_sq = 0.0;
  long own_n = 0;
  for (const auto& [t, err] : own_errors) {
    if (t < sim_reach - 1e-9) continue;
    own_max = std::max(own_max, err);
    own_sq += err * err;
    ++own_n;
  }
  ASSERT_GT(own_n, 0);
  const double own_rms = std::sqrt(own_sq / static_cast<double>(own_n));
  EXPECT_NEAR(jsonNumber(text, "rms_error_m"), own_rms, tol) << text;
  EXPECT_NEAR(jsonNumber(text, "max_error_m"), own_max, 2.0 * tol) << text;
  // The whole run's path and where it ended are reported (never 0 / null).
  EXPECT_GT(jsonNumber(text, "cover_distance_m"), 0.9 * o.path_length);
  EXPECT_LT(jsonNumber(text, "final_distance_to_end_m"), 0.1);
  std::printf(
      "restart at %.2f s; simulator: reach %.2f s, max %.1f mm, RMS %.1f mm; tracker: "
      "reach %.2f s, max %.1f mm, RMS %.1f mm (from the simulator's reach time on: %.1f, %.1f)\n",
      restart, jsonNumber(text, "reach_time_s"), 1e3 * jsonNumber(text, "max_error_m"),
      1e3 * jsonNumber(text, "rms_error_m"), o.reach_time, 1e3 * o.max_error, 1e3 * o.rms_error,
      1e3 * own_max, 1e3 * own_rms);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_lab");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
