// rostest client of tracker_node (or its nodelet) with simulator_node in lockstep on sim time.
//   TrackerLoop.*   (tracker_loop.test, tracker_nodelet.test): the ROS loop reproduces the
//                   headless runner's summary for the same scenario, profile and seed; one command
//                   per odometry message; nothing sent before the first odometry.
//   TrackerFaults.* (tracker_faults.test): the test relays odometry and scans to the tracker and
//                   injects faults — NaN odometry, scans stopping, odometry stopping.
//   TrackerBadParam.* (tracker_bad_param.test): an invalid parameter: the tracker never comes up.
//   TrackerAvoidance.* (avoidance_line.test, avoidance_vshape.test): the force field in the ROS
//                   loop: no collision, an avoidance, back on the path, arrived at its end.
// Wall time only guards against a hung run (a failure, never a pass).
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <vector>

#include <dynamic_reconfigure/client.h>

#include "pioneer_tracking/CollisionEvent.h"
#include "pioneer_tracking/ControllerConfig.h"
#include "pioneer_tracking/TrackerStatus.h"
#include "pioneer_tracking/io/scenario_loader.hpp"
#include "pioneer_tracking/sim/closed_loop.hpp"
#include "pioneer_tracking/sim/metrics.hpp"
#include "spin_until.hpp"

using namespace pioneer_tracking;

namespace {

long index(const ros::Time& t) { return std::lround(t.toSec() / 0.1); }

struct CmdRecord {
  double sim_time;  // /clock when received
  double u, omega;
};

// The scenario of this test (~scenario) with the ~profile and ~seed of the launch file.
bool testScenario(Scenario& sc) {
  ros::NodeHandle pnh("~");
  std::string scenario, profile;
  int seed = 0;
  pnh.getParam("scenario", scenario);
  pnh.getParam("profile", profile);
  pnh.getParam("seed", seed);
  std::vector<std::string> overrides;  // the launch file's KEY=VALUE assignments, as the nodes'
  pnh.getParam("scenario_overrides", overrides);
  if (scenario.empty()) return false;
  ScenarioOverrides ov;
  ov.profile = profile;
  ov.has_seed = true;
  ov.seed = static_cast<std::uint64_t>(seed);
  sc = loadScenario(scenario, ov, overrides);
  return true;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The loop: ground truth recorded from base_pose_ground_truth, commands and odometry counted.

TEST(TrackerLoop, ReproducesTheHeadlessRunner) {
  ros::NodeHandle nh;
  Scenario sc;
  ASSERT_TRUE(testScenario(sc)) << "~scenario is not set";
  const double T = sc.trajectory->duration();

  std::map<long, Vec2> truth;  // controlled point by sample index
  // Commands and odometry are counted from the first odometry after the first command this test
  // saw (its subscriptions connect in their own time; the simulator waits for the ground truth's).
  long odom_msgs = 0, cmds = 0;
  bool counting = false, seen_cmd = false;
  const double a = sc.controller.model.a;
  auto cmd_sub = nh.subscribe<geometry_msgs::Twist>("RosAria/cmd_vel", 100000,
                                                    [&](const geometry_msgs::Twist::ConstPtr&) {
                                                      seen_cmd = true;
                                                      if (counting) ++cmds;
                                                    });
  auto odom_sub = nh.subscribe<nav_msgs::Odometry>("RosAria/pose", 100000,
                                                   [&](const nav_msgs::Odometry::ConstPtr&) {
                                                     if (seen_cmd) counting = true;
                                                     if (counting) ++odom_msgs;
                                                   });
  // The tracker's own counters (diagnostics): commands sent vs odometry messages handled.
  long diag_odom = -1, diag_cmds = -1;
  auto diag_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 1000, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& d) {
        for (const auto& st : d->status) {
          for (const auto& kv : st.values) {
            if (kv.key == "odometry messages") diag_odom = std::stol(kv.value);
            if (kv.key == "commands sent") diag_cmds = std::stol(kv.value);
          }
        }
      });
  // Commands the watchdog timer sent while the trajectory ran (status fault stale_odometry); the
  // online identifier's last trusted estimate (controller/adaptive).
  long watchdog_during_run = 0, trusted_statuses = 0;
  double trusted_theta1 = 0.0;
  auto status_sub = nh.subscribe<pioneer_tracking::TrackerStatus>(
      "tracker/status", 100000, [&](const pioneer_tracking::TrackerStatus::ConstPtr& s) {
        if (s->fault == "stale_odometry" && s->header.stamp.toSec() < T) ++watchdog_during_run;
        // The estimate during the run (after it the robot stops and the statuses keep coming for
        // as long as this test listens: not a deterministic instant).
        if (s->theta_trusted && s->header.stamp.toSec() <= T + 1e-6) {
          ++trusted_statuses;
          trusted_theta1 = s->theta[0];
        }
      });
  auto truth_sub = nh.subscribe<nav_msgs::Odometry>(
      "base_pose_ground_truth", 100000, [&](const nav_msgs::Odometry::ConstPtr& m) {
        const double yaw = 2.0 * std::atan2(m->pose.pose.orientation.z, m->pose.pose.orientation.w);
        truth[index(m->header.stamp)] = Vec2(m->pose.pose.position.x + a * std::cos(yaw),
                                             m->pose.pose.position.y + a * std::sin(yaw));
      });
  const long last = static_cast<long>(std::floor(T / 0.1 + 1e-9));
  ASSERT_TRUE(spinUntil([&] { return truth.count(last) > 0; }))
      << "the run did not reach t = " << T;

  // The runner, in process, on the same scenario.
  LinearAlgebraController c(sc.controller);
  const ClosedLoopResult ref = runClosedLoop(*sc.trajectory, c, sc.closedLoopConfig());
  // The simulator holds t = 0 until this test's ground-truth subscription is connected
  // (~wait_for), so every sample from k = 0 is there.
  TrackingMetrics m(sc.metrics);
  ASSERT_FALSE(truth.empty());
  const long first = truth.begin()->first;
  EXPECT_EQ(first, 0) << "ground truth only from k = " << first;
  for (long k = first; k <= last; ++k) {
    ASSERT_TRUE(truth.count(k)) << "missing ground truth at k = " << k;
    m.add(k * 0.1, sc.trajectory->position(k * 0.1), truth.at(k));
  }
  ASSERT_TRUE(ref.summary.reached);
  EXPECT_GT(ref.summary.reach_time, first * 0.1);
  const TrackingSummary ros_summary = m.summary();
  ASSERT_TRUE(ros_summary.reached);
  EXPECT_NEAR(ros_summary.max_error, ref.summary.max_error, 0.002);
  EXPECT_NEAR(ros_summary.rms_error, ref.summary.rms_error, 0.002);
  RecordProperty("ros_max_error_mm", std::to_string(1000 * ros_summary.max_error));
  RecordProperty("runner_max_error_mm", std::to_string(1000 * ref.summary.max_error));
  // A bound from the tables (~max_error_bound [m]), e.g. the adaptive loaded eight's p95.
  double bound = 0.0;
  if (ros::param::get("~max_error_bound", bound)) {
    EXPECT_LE(ros_summary.max_error, bound);
  }
  // Online θ (the scenario's controller.adaptive): trusted for a while, near the plant's θ1.
  if (sc.controller.adaptive) {
    EXPECT_GT(trusted_statuses, 100) << "the identifier's estimate was (almost) never trusted";
    const double theta1 = sc.plant_theta.theta1;
    EXPECT_NEAR(trusted_theta1, theta1, 0.15 * theta1);
    RecordProperty("trusted_statuses", std::to_string(trusted_statuses));
    RecordProperty("trusted_theta1", std::to_string(trusted_theta1));
  }
  // One command per odometry message, by the tracker's own counters (diagnostics): every
  // odometry answered, exactly once. (Until session 3 the watchdog timer could add a command in the
  // instant an odometry was answered — 1-2 per run here, 7 in a 2 h soak — which the lockstep
  // simulator took as the answer to its next step; the timer now adds nothing within one timer
  // period of the last command.)
  ASSERT_TRUE(spinUntil([&] { return diag_odom > last; }, 30.0)) << "no diagnostics";
  EXPECT_EQ(diag_cmds, diag_odom);
  EXPECT_EQ(watchdog_during_run, 0);
  RecordProperty("watchdog_commands_during_run", std::to_string(watchdog_during_run));
  EXPECT_GT(odom_msgs, last / 2);
  EXPECT_GT(cmds, last / 2);
}

// ---------------------------------------------------------------------------------------------
// The force field in the ROS loop (lockstep, sim time): a static obstacle on the line, the V.

TEST(TrackerAvoidance, AvoidsReturnsAndArrives) {
  ros::NodeHandle nh;
  Scenario sc;
  ASSERT_TRUE(testScenario(sc)) << "~scenario is not set";
  ASSERT_GT(sc.duration, sc.trajectory->duration());
  const double a = sc.controller.model.a;
  std::map<long, Vec2> truth;
  std::map<long, std::string> mode;  // the force field's mode by sample
  long collisions = 0;
  bool finished = false;
  long finished_at = -1;
  double theta1 = 0.0;  // the θ1 the law uses, from the status
  bool adaptive = false;
  auto status_sub = nh.subscribe<pioneer_tracking::TrackerStatus>(
      "tracker/status", 100000, [&](const pioneer_tracking::TrackerStatus::ConstPtr& s) {
        mode[index(s->header.stamp)] = s->avoidance;
        theta1 = s->theta[0];
        adaptive = adaptive || s->theta_adaptive;
        if (s->mode == "finished" && !finished) {
          finished = true;
          finished_at = index(s->header.stamp);
        }
      });
  auto coll_sub = nh.subscribe<pioneer_tracking::CollisionEvent>(
      "collisions", 100, [&](const pioneer_tracking::CollisionEvent::ConstPtr&) { ++collisions; });
  long pair_timeouts = -1;
  auto diag_sub = nh.subscribe<diagnostic_msgs::DiagnosticArray>(
      "/diagnostics", 1000, [&](const diagnostic_msgs::DiagnosticArray::ConstPtr& d) {
        for (const auto& st : d->status)
          for (const auto& kv : st.values)
            if (kv.key == "pairing timeouts") pair_timeouts = std::stol(kv.value);
      });
  // The simulator starts once the ground truth has a subscriber (wait_for): subscribe to it only
  // when the status is connected, or the first seconds of statuses (a whole avoidance, at the
  // lockstep's pace) can pass before that connection is up.
  ASSERT_TRUE(spinUntil([&] { return status_sub.getNumPublishers() > 0; }, 30.0))
      << "no tracker/status publisher";
  auto truth_sub = nh.subscribe<nav_msgs::Odometry>(
      "base_pose_ground_truth", 100000, [&](const nav_msgs::Odometry::ConstPtr& m) {
        const double yaw = 2.0 * std::atan2(m->pose.pose.orientation.z, m->pose.pose.orientation.w);
        truth[index(m->header.stamp)] = Vec2(m->pose.pose.position.x + a * std::cos(yaw),
                                             m->pose.pose.position.y + a * std::sin(yaw));
      });
  const long last = static_cast<long>(std::floor(sc.duration / 0.1 + 1e-9));
  ASSERT_TRUE(spinUntil([&] { return finished || truth.count(last) > 0; }, 200.0))
      << "the run did not finish";
  // Truth and status travel on their own connections: let each catch up with the other.
  if (finished) {
    ASSERT_TRUE(spinUntil([&] { return truth.count(finished_at) > 0; }, 30.0));
  } else {
    const long k_truth = truth.rbegin()->first;
    ASSERT_TRUE(spinUntil([&] { return !mode.empty() && mode.rbegin()->first >= k_truth; }, 30.0))
        << "the status did not catch up with the ground truth";
  }
  ASSERT_TRUE(spinUntil([&] { return pair_timeouts >= 0; }, 30.0)) << "no diagnostics";
  EXPECT_EQ(collisions, 0);
  // The status reports the θ in use: the scenario's own (no online identification here).
  EXPECT_FALSE(adaptive);
  EXPECT_DOUBLE_EQ(theta1, sc.controller.model.theta.theta1);
  // An avoidance happened, ended, and the robot caught up with the reference ("free" again).
  long first_avoid = -1, last_avoid = -1, free_after = -1;
  for (const auto& [k, m] : mode) {
    if (m == "avoiding") {
      if (first_avoid < 0) first_avoid = k;
      last_avoid = k;
    }
  }
  ASSERT_GE(first_avoid, 0) << "no avoidance";
  for (const auto& [k, m] : mode) {
    if (k > last_avoid && m == "free") {
      free_after = k;
      break;
    }
  }
  EXPECT_GE(free_after, 0) << "never back on the trajectory after the avoidance";
  ASSERT_FALSE(truth.empty());
  const Vec2 end = sc.trajectory->position(sc.trajectory->duration());
  const double to_end = (truth.rbegin()->second - end).norm();
  // Arrived: the tracker finished (stopped within finish_distance of the end, or just past it —
  // a line's abrupt stop makes the law overshoot 6-9 cm even without any obstacle).
  EXPECT_TRUE(finished) << "the tracker never finished";
  EXPECT_LE(to_end, TrackerParams{}.finish_behind);
  // Moving obstacles (pingpong paths across the robot's): wherever the robot crosses such a path
  // near the obstacle, it passes *behind* it — at that instant the obstacle is ahead of the
  // crossing point in its own direction of motion (Section 4.2; the paper's field only: the
  // baselines have no such rule).
  int crossings = 0, far_crossings = 0;
  const bool paper_field = sc.avoidance.method == AvoidanceMethod::kForceField;
  for (const Obstacle& ob : sc.world.obstacles) {
    if (!paper_field) break;
    if (!ob.moving || ob.path.kind != MotionPath::Kind::kPingPong) continue;
    const Vec2 A = ob.path.points[0], B = ob.path.points[1];
    auto side = [&](const Vec2& q) {
      const Vec2 d = B - A;
      return d.x() * (q.y() - A.y()) - d.y() * (q.x() - A.x());
    };
    for (auto it = truth.begin(); std::next(it) != truth.end(); ++it) {
      const auto nx = std::next(it);
      if (nx->first != it->first + 1 || (side(it->second) > 0.0) == (side(nx->second) > 0.0))
        continue;
      const double t = 0.1 * nx->first;
      const Vec2 po = ob.path.at(t).position(), vo = ob.path.velocity(t);
      // An encounter only: the mover within kEncounter of where the robot crosses. A robot on
      // schedule may cross a person's line while the person is still metres away (seen: 2.2 m);
      // that is no crossing in front of anybody.
      constexpr double kEncounter = 1.0;  // [m]
      if ((nx->second - po).norm() > kEncounter) {
        ++far_crossings;
        continue;
      }
      ++crossings;
      EXPECT_LT((nx->second - po).dot(vo), 0.0)
          << "crossed " << ob.name << "'s path in front of it at t = " << t;
    }
  }
  RecordProperty("moving_path_crossings", std::to_string(crossings));
  RecordProperty("moving_path_crossings_far", std::to_string(far_crossings));
  // The runner on the same scenario. The tracker pairs each odometry with the scan of its stamp
  // (~pair_wait), so the ROS loop takes the runner's decisions; what differs is round-off in the
  // messages (quaternions, stamps in ns: ~1e-8 m), which the avoidance, a strongly non-linear
  // map, can amplify into another branch later on. So: equal paths until 2 s into the first
  // avoidance, and the same outcome.
  LinearAlgebraController c(sc.controller);
  const ClosedLoopResult ref = runClosedLoop(*sc.trajectory, c, sc.closedLoopConfig());
  double gap_early = 0.0, max_gap = 0.0;
  for (const auto& s : ref.log) {
    const auto it = truth.find(std::lround(s.t / 0.1));
    if (it == truth.end()) continue;
    const double g = (it->second - s.state.position()).norm();
    max_gap = std::max(max_gap, g);
    if (s.t <= 0.1 * first_avoid + 2.0) gap_early = std::max(gap_early, g);
  }
  EXPECT_TRUE(ref.collisions.empty());
  EXPECT_LE((ref.log.back().state.position() - end).norm(), TrackerParams{}.finish_behind);
  if (pair_timeouts == 0) {
    EXPECT_LT(gap_early, 0.001) << "the ROS loop left the runner's path";
  }
  RecordProperty("pairing_timeouts", std::to_string(pair_timeouts));
  RecordProperty("gap_to_runner_until_2s_into_avoidance_m", std::to_string(gap_early));
  RecordProperty("avoidance_start_s", std::to_string(0.1 * first_avoid));
  RecordProperty("back_on_path_s", std::to_string(0.1 * free_after));
  RecordProperty("distance_to_end_m", std::to_string(to_end));
  RecordProperty("finished_at_s", std::to_string(0.1 * finished_at));
  RecordProperty("last_truth_s", std::to_string(0.1 * truth.rbegin()->first));
  RecordProperty("max_gap_to_runner_m", std::to_string(max_gap));
  RecordProperty("status_samples", std::to_string(mode.size()));
  RecordProperty("status_first_s", std::to_string(0.1 * mode.begin()->first));
  RecordProperty("status_last_s", std::to_string(0.1 * mode.rbegin()->first));
}

// ---------------------------------------------------------------------------------------------
// Faults, injected by relaying the simulator's odometry and scans to the tracker.

namespace {
struct FaultRun {
  std::vector<CmdRecord> cmds;
  long cmds_before_odometry = 0;  ///< commands while the tracker had no odometry yet
  bool relaying = false;
  std::vector<pioneer_tracking::TrackerStatus> status;
  double nan_at = 1.0, scans_stop = 2.0, scans_resume = 4.0, odom_stop = 6.0, end = 8.0;
  bool done = false;
};
FaultRun* g_run = nullptr;

void runFaults() {
  static FaultRun run;
  if (g_run) return;
  g_run = &run;
  ros::NodeHandle nh;
  ros::Publisher pose_out = nh.advertise<nav_msgs::Odometry>("relay/pose", 100);
  ros::Publisher scan_out = nh.advertise<sensor_msgs::LaserScan>("relay/scan", 100);
  bool nan_sent = false;
  // The tracker gets no odometry for the first 1.5 s (wall) of the run: it must send nothing.
  ros::WallTime hold_until;
  bool holding = false;
  auto pose_in = nh.subscribe<nav_msgs::Odometry>(
      "RosAria/pose", 100000, [&](const nav_msgs::Odometry::ConstPtr& m) {
        if (!run.relaying) {
          if (!holding) {
            holding = true;
            hold_until = ros::WallTime::now() + ros::WallDuration(1.5);
          }
          if (ros::WallTime::now() < hold_until) return;
          run.relaying = true;
        }
        const double t = m->header.stamp.toSec();
        if (t >= run.odom_stop - 1e-6) return;  // odometry stops
        nav_msgs::Odometry o = *m;
        if (!nan_sent && t >= run.nan_at - 1e-6) {
          o.pose.pose.position.x = std::numeric_limits<double>::quiet_NaN();
          nan_sent = true;
        }
        pose_out.publish(o);
      });
  auto scan_in = nh.subscribe<sensor_msgs::LaserScan>(
      "scan", 100000, [&](const sensor_msgs::LaserScan::ConstPtr& m) {
        const double t = m->header.stamp.toSec();
        if (t >= run.scans_stop - 1e-6 && t < run.scans_resume - 1e-6) return;  // scans stop
        scan_out.publish(*m);
      });
  auto cmd_in = nh.subscribe<geometry_msgs::Twist>(
      "RosAria/cmd_vel", 100000, [&](const geometry_msgs::Twist::ConstPtr& m) {
        if (!run.relaying) ++run.cmds_before_odometry;
        run.cmds.push_back({ros::Time::now().toSec(), m->linear.x, m->angular.z});
      });
  auto status_in = nh.subscribe<pioneer_tracking::TrackerStatus>(
      "tracker/status", 100000,
      [&](const pioneer_tracking::TrackerStatus::ConstPtr& s) { run.status.push_back(*s); });
  run.done = spinUntil([&] { return ros::Time::now().toSec() >= run.end; }, 120.0);
}

std::vector<CmdRecord> cmdsBetween(double t0, double t1) {
  std::vector<CmdRecord> out;
  for (const auto& c : g_run->cmds) {
    if (c.sim_time >= t0 && c.sim_time < t1) out.push_back(c);
  }
  return out;
}
}  // namespace

TEST(TrackerFaults, NoCommandBeforeOdometry) {
  runFaults();
  ASSERT_TRUE(g_run->done);
  EXPECT_TRUE(g_run->relaying);
  EXPECT_EQ(g_run->cmds_before_odometry, 0);
}

TEST(TrackerFaults, NanOdometryRejectedAndCounted) {
  runFaults();
  ASSERT_TRUE(g_run->done);
  bool counted = false;
  for (const auto& s : g_run->status) counted |= s.rejected_odometry >= 1;
  EXPECT_TRUE(counted);
  for (const auto& c : g_run->cmds) {
    ASSERT_TRUE(std::isfinite(c.u) && std::isfinite(c.omega));
    EXPECT_LE(std::abs(c.u), 0.6 + 1e-9);
    EXPECT_LE(std::abs(c.omega), M_PI / 3 + 1e-9);
  }
  // It was tracking before the fault, and still afterwards.
  bool moving_before = false, moving_after = false;
  for (const auto& c : cmdsBetween(0.5, 1.0)) moving_before |= c.u > 0.05;
  for (const auto& c : cmdsBetween(1.2, 1.9)) moving_after |= c.u > 0.05;
  EXPECT_TRUE(moving_before);
  EXPECT_TRUE(moving_after);
}

TEST(TrackerFaults, StaleScanStopsThenResumes) {
  runFaults();
  ASSERT_TRUE(g_run->done);
  // scan_timeout 0.5 s, then a ramp of at most 0.3 s (2 m/s² from ≤ 0.6 m/s): zero from 2.8 s.
  const auto late = cmdsBetween(g_run->scans_stop + 0.8, g_run->scans_resume);
  ASSERT_FALSE(late.empty());
  for (const auto& c : late) {
    EXPECT_EQ(c.u, 0.0) << "t " << c.sim_time;
    EXPECT_EQ(c.omega, 0.0) << "t " << c.sim_time;
  }
  bool resumed = false;
  for (const auto& c : cmdsBetween(g_run->scans_resume + 0.1, g_run->odom_stop)) {
    resumed |= c.u > 0.05;
  }
  EXPECT_TRUE(resumed);
}

TEST(TrackerFaults, StaleOdometryStopsWithinHalfASecond) {
  runFaults();
  ASSERT_TRUE(g_run->done);
  const auto late = cmdsBetween(g_run->odom_stop - 0.1 + 0.5, g_run->end);
  ASSERT_FALSE(late.empty()) << "the tracker's timer sent nothing once odometry stopped";
  for (const auto& c : late) {
    EXPECT_EQ(c.u, 0.0) << "t " << c.sim_time;
    EXPECT_EQ(c.omega, 0.0) << "t " << c.sim_time;
  }
}

// ---------------------------------------------------------------------------------------------
// A bad parameter: the tracker never comes up (no cmd_vel publisher, no status topic).

TEST(TrackerBadParam, RefusesToStart) {
  ros::NodeHandle nh;
  bool seen_cmd_publisher = false;
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(5.0);
  while (ros::ok() && ros::WallTime::now() < end) {
    ros::master::V_TopicInfo topics;
    ros::master::getTopics(topics);
    for (const auto& t : topics) {
      if (t.name == "/tracker/status" || t.name == "/RosAria/cmd_vel") seen_cmd_publisher = true;
    }
    ros::WallDuration(0.1).sleep();
  }
  EXPECT_FALSE(seen_cmd_publisher);
  std::vector<std::string> nodes;
  ros::master::getNodes(nodes);
  for (const auto& n : nodes) EXPECT_NE(n, "/tracker");
}

// ---------------------------------------------------------------------------------------------
// Live tuning: a valid update is applied, an invalid one (k_x = 1: the cfg's bound is closed, the
// core's open) is refused and the value in force is reported back.

TEST(TrackerReconfigure, ValidUpdateAppliedInvalidRefused) {
  ros::AsyncSpinner spinner(1);  // the client's updates arrive on callbacks
  spinner.start();
  dynamic_reconfigure::Client<pioneer_tracking::ControllerConfig> client("tracker/controller");
  pioneer_tracking::ControllerConfig cfg;
  ASSERT_TRUE(client.getCurrentConfiguration(cfg, ros::Duration(30.0)));
  EXPECT_DOUBLE_EQ(cfg.k_x, ControllerParams::defaults().k_x);  // tracker.yaml's default
  cfg.k_x = 0.5;
  ASSERT_TRUE(client.setConfiguration(cfg));
  pioneer_tracking::ControllerConfig now;
  ASSERT_TRUE(client.getCurrentConfiguration(now, ros::Duration(5.0)));
  EXPECT_DOUBLE_EQ(now.k_x, 0.5);
  double param = 0.0;
  EXPECT_TRUE(ros::param::get("tracker/controller/k_x", param));
  EXPECT_DOUBLE_EQ(param, 0.5);
  cfg.k_x = 1.0;
  ASSERT_TRUE(client.setConfiguration(cfg));
  ASSERT_TRUE(client.getCurrentConfiguration(now, ros::Duration(5.0)));
  EXPECT_DOUBLE_EQ(now.k_x, 0.5);  // refused: still the last valid value
}

// ---------------------------------------------------------------------------------------------
// A recorded bag played back through the tracker: every command finite and inside the limits.

TEST(TrackerBag, CommandsFiniteAndLimited) {
  ros::NodeHandle nh;
  std::vector<geometry_msgs::Twist> cmds;
  auto sub = nh.subscribe<geometry_msgs::Twist>(
      "RosAria/cmd_vel", 10000,
      [&](const geometry_msgs::Twist::ConstPtr& m) { cmds.push_back(*m); });
  // The bag holds ~60 odometry messages; wait for most of them to be answered.
  EXPECT_TRUE(spinUntil([&] { return cmds.size() >= 40; }, 60.0)) << cmds.size() << " commands";
  int moving = 0;
  for (const auto& c : cmds) {
    ASSERT_TRUE(std::isfinite(c.linear.x) && std::isfinite(c.angular.z));
    EXPECT_LE(std::abs(c.linear.x), 0.6 + 1e-9);
    EXPECT_LE(std::abs(c.angular.z), M_PI / 3 + 1e-9);
    EXPECT_EQ(c.linear.y, 0.0);
    EXPECT_EQ(c.linear.z, 0.0);
    EXPECT_EQ(c.angular.x, 0.0);
    EXPECT_EQ(c.angular.y, 0.0);
    moving += c.linear.x > 0.05;
  }
  EXPECT_GT(moving, 10);  // it really tracked
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_tracker_node");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
