// rostest client for calibration in one command (calibrate.test): calibrate.launch sim:=true runs
// calibrate_node against the simulator on sim time (lockstep) with a plant that is not the
// paper's (the scenario's: by default θ1 = θ2 = 0.1 s and 3 samples of latency). Checked: the
// calibration file appears, is trusted, and its θ1, θ2 and latency are the simulated plant's (the
// truth read from the same scenario file, or given as expect_* parameters for a plant whose θ is
// not a θ-model's); then a tracker started afterwards (in this process, the node's own class, on
// the same simulator) reads the file: its start-up configuration says so (/diagnostics), the law
// uses the calibrated θ (/tracker/status) and latency, and it tracks the scenario's circle.
// With a wall in the box (calibrate_obstacle.test) the stop zone stops the run, which is
// reported and writes nothing.
#include <diagnostic_msgs/DiagnosticArray.h>
#include <gtest/gtest.h>
#include <ros/master.h>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include <algorithm>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "pioneer_tracking/CollisionEvent.h"
#include "pioneer_tracking/TrackerStatus.h"
#include "pioneer_tracking/io/calibration_file.hpp"
#include "pioneer_tracking/io/scenario_loader.hpp"
#include "pioneer_tracking/ros/tracker.hpp"
#include "spin_until.hpp"

using namespace pioneer_tracking;

namespace {

double paramOr(const std::string& name, double def) {
  double v = def;
  ros::NodeHandle("~").getParam(name, v);
  return v;
}

}  // namespace

TEST(Calibrate, FindsThePlantsThetaAndLatencyAndTheTrackerUsesThem) {
  const std::string output = privateParam("output");
  const Scenario sc = loadScenario(privateParam("scenario"));
  // The truth: the simulated plant's θ and latency (or what a plant of another kind should read).
  const double theta1 = paramOr("expect_theta1", sc.plant_theta.theta1);
  const double theta2 = paramOr("expect_theta2", sc.plant_theta.theta2);
  const int latency = static_cast<int>(paramOr("expect_latency", sc.profile.latency_samples));
  // Tolerance: over 20 seeds of this excitation on a θ1 = θ2 = 0.1 s, 3-sample plant with lab
  // noise the θ1 error had an RMS of 2.5 % (θ2 0.4 %; test_calibration): 8 % is about 3 RMS.
  const double tol = paramOr("tolerance", 0.08);

  // The calibration runs by itself (lockstep: about 93 s of sim time, seconds of wall time).
  CalibrationFile cal;
  std::string last_error;
  const bool written = spinUntil(
      [&] {
        if (!std::ifstream(output).good()) return false;
        try {
          cal = loadCalibrationFile(output);  // (retried while it is being written)
          return true;
        } catch (const CalibrationFileError& e) {
          last_error = e.what();
          return false;
        }
      },
      150.0);
  ASSERT_TRUE(written) << "no usable calibration file at " << output << " " << last_error;
  RecordProperty("theta1", std::to_string(cal.theta.theta1));
  RecordProperty("theta2", std::to_string(cal.theta.theta2));
  RecordProperty("latency_samples", std::to_string(cal.latency_samples));
  RecordProperty("summary", cal.summary);
  EXPECT_EQ(cal.latency_samples, latency) << cal.summary;
  EXPECT_NEAR(cal.latency, latency * 0.1, 1e-9);
  EXPECT_NEAR(cal.theta.theta1, theta1, tol * theta1) << cal.summary;
  EXPECT_NEAR(cal.theta.theta2, theta2, tol * theta2) << cal.summary;
  // The run's log is beside it (pioneer_tracking_identify reads it).
  EXPECT_TRUE(std::ifstream(output.substr(0, output.rfind('/')) + "/calibration_log.csv").good());

  // calibrate_node ends by itself once it has written the file: only then does the tracker start
  // (one controller per robot on the lockstep simulator).
  EXPECT_TRUE(spinUntil(
      [] {
        std::vector<std::string> nodes;
        ros::master::getNodes(nodes);
        return std::find(nodes.begin(), nodes.end(), "/calibrate") == nodes.end();
      },
      20.0));
  // A tracker started now, with the scenario file (whose controller has the nominal θ and no
  // latency) and the calibration file, as tracker.launch passes them.
  ros::NodeHandle pnh("/tracker");
  pnh.setParam("scenario", privateParam("scenario"));
  pnh.setParam("calibration", output);
  pnh.setParam("anchor_at_robot", true);  // the robot stands wherever the calibration left it
  std::vector<TrackerStatus> statuses;
  ros::NodeHandle nh;
  ros::Subscriber st = nh.subscribe<TrackerStatus>(
      "/tracker/status", 2000, [&](const TrackerStatus::ConstPtr& m) { statuses.push_back(*m); });
  std::string calibration_diag, latency_diag;
  ros::Subscriber diag = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 100, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
        for (const auto& s : m->status)
          for (const auto& kv : s.values) {
            if (kv.key == "calibration") calibration_diag = kv.value;
            if (kv.key == "latency configured [s]") latency_diag = kv.value;
          }
      });
  Tracker tracker;
  ASSERT_TRUE(tracker.init(nh, pnh));
  ASSERT_TRUE(spinUntil([&] { return !calibration_diag.empty(); }, 30.0));
  EXPECT_EQ(calibration_diag.rfind("calibration from " + output + ": ", 0), 0u) << calibration_diag;
  EXPECT_NEAR(std::atof(latency_diag.c_str()), cal.latency, 1e-6) << latency_diag;
  // Tracking: the law uses the calibrated θ (no adaptation in this scenario).
  ASSERT_TRUE(spinUntil(
      [&] {
        return !statuses.empty() && (statuses.back().mode == "finished" ||
                                     statuses.back().t_trajectory > sc.trajectory->duration());
      },
      120.0))
      << statuses.size() << " statuses";
  double max_last_lap = 0.0;
  int tracking = 0;
  const double lap = sc.trajectory->duration() / 3.0;
  bool first = true;
  for (const auto& s : statuses) {
    if (s.mode != "tracking") continue;
    ++tracking;
    // The law starts on the calibrated θ (the response estimate may rescale it later: a safety
    // net the last lap's error below judges).
    if (first) {
      EXPECT_NEAR(s.theta[0], cal.theta.theta1, 1e-9) << "t " << s.t_trajectory;
      EXPECT_NEAR(s.theta[1], cal.theta.theta2, 1e-9) << "t " << s.t_trajectory;
      first = false;
    }
    if (s.t_trajectory >= sc.trajectory->duration() - lap)
      max_last_lap = std::max(max_last_lap, s.error);
  }
  EXPECT_GT(tracking, 200);
  RecordProperty("max_error_last_lap_mm", std::to_string(1000.0 * max_last_lap));
  // With the calibration the circle is tracked as on a plant the law knows: the target after
  // calibration is 12 mm (without it this plant gives 26 mm max after reaching).
  EXPECT_LT(max_last_lap, 0.012);
  // (the test's own scratch files)
  const std::string dir = output.substr(0, output.rfind('/'));
  std::remove(output.c_str());
  std::remove((dir + "/calibration_log.csv").c_str());
  ::rmdir(dir.c_str());
}

TEST(Calibrate, StopsWhenSomethingComesIntoTheStopZone) {
  // A wall inside the box: the run stops on the stop zone, reports it, writes no calibration.
  const std::string output = privateParam("output");
  std::vector<std::string> stops;
  int collisions = 0;
  ros::NodeHandle nh;
  // The node's latched outcome (in lockstep the whole run can be over before a /rosout
  // subscription of this test has connected: the log line was missed on a busy machine).
  ros::Subscriber result = nh.subscribe<std_msgs::String>("/calibrate/result", 1,
                                                          [&](const std_msgs::String::ConstPtr& m) {
                                                            if (m->data.rfind("stopped: ", 0) == 0)
                                                              stops.push_back(m->data);
                                                          });
  ros::Subscriber col = nh.subscribe<CollisionEvent>(
      "/collisions", 100, [&](const CollisionEvent::ConstPtr&) { ++collisions; });
  bool seen = false;
  ASSERT_TRUE(spinUntil(
      [&] {
        std::vector<std::string> nodes;
        ros::master::getNodes(nodes);
        const bool there = std::find(nodes.begin(), nodes.end(), "/calibrate") != nodes.end();
        seen = seen || there;
        return seen && !there;  // it started, and ended by itself
      },
      150.0));
  ASSERT_EQ(stops.size(), 1u);
  EXPECT_NE(stops[0].find("not trusted"), std::string::npos) << stops[0];
  EXPECT_NE(stops[0].find("something came into the stop zone"), std::string::npos) << stops[0];
  EXPECT_EQ(collisions, 0);
  EXPECT_FALSE(std::ifstream(output).good()) << "an interrupted run must write no calibration";
  // The log of what was driven is there (shorter than a whole run: 1 + 90 + 1 s at 10 Hz).
  const std::string dir = output.substr(0, output.rfind('/'));
  std::ifstream csv(dir + "/calibration_log.csv");
  ASSERT_TRUE(csv.good());
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_GT(rows, 10);
  EXPECT_LT(rows, 920);
  RecordProperty("samples_before_the_stop", std::to_string(rows - 1));
  std::remove((dir + "/calibration_log.csv").c_str());
  ::rmdir(dir.c_str());
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_calibrate");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
