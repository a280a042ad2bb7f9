// rostest client of two_robots.test: two robots in one simulator_node (one world, one /clock,
// lockstep waiting for both trackers), each with its own tracker_node in its namespace.
//   TwoRobots.TrackAsTheCoreSeesThemAndEachOther:
//     * both track: the ground truth of each robot reproduces an in-process run of the same two
//       robots in one core Simulator (same profile, seed and noise order) with the controller
//       of each scenario, and the error after reaching the path is below 20 mm (the paper's
//       figure for the circle; the single-robot ROS circle measures 15.8 mm);
//     * each laser sees the other robot: every beam that the other robot's footprint (at its
//       ground-truth pose) intercepts returns that range (within 6 sigma of the laser noise), and
//       every other beam returns +inf (the world is empty);
//     * no collision on any collision topic, and the footprints stay apart;
//     * names: topics under robot_N/, frames robot_N/odom, robot_N/base_link, robot_N/laser;
//       tf has robot_N/base_link -> robot_N/laser and -> robot_N/left_wheel
//       (robot_state_publisher's tf_prefix) and map -> robot_N/base_link; neither tracker rejected
//       a scan or an odometry message.
// Wall time only guards against a hung run (a failure, never a pass).
#include <geometry_msgs/Twist.h>
#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "pioneer_tracking/CollisionEvent.h"
#include "pioneer_tracking/TrackerStatus.h"
#include "pioneer_tracking/io/robot_description.hpp"
#include "pioneer_tracking/io/scenario_loader.hpp"
#include "pioneer_tracking/sim/closed_loop.hpp"
#include "pioneer_tracking/sim/laser.hpp"
#include "pioneer_tracking/sim/metrics.hpp"
#include "pioneer_tracking/sim/simulator.hpp"
#include "spin_until.hpp"

using namespace pioneer_tracking;

namespace {

long index(const ros::Time& t) { return std::lround(t.toSec() / 0.1); }

Pose2 poseOf(const nav_msgs::Odometry& m) {
  const auto& q = m.pose.pose.orientation;
  return Pose2{m.pose.pose.position.x, m.pose.pose.position.y, 2.0 * std::atan2(q.z, q.w)};
}

/// What the test saw of one robot.
struct RobotLog {
  std::string ns;
  Scenario sc;
  RobotGeometry geometry;
  std::map<long, Pose2> truth;               ///< base_link ground truth by sample
  std::map<long, std::vector<float>> scans;  ///< ranges by sample
  long odom = 0, joint_states = 0, collisions = 0;
  long bad_odom_frames = 0, bad_scan_frames = 0, bad_truth_frames = 0, bad_status_frames = 0;
  bool have_status = false;
  long faults = 0;  ///< status messages with a fault (stale odometry or scan) while the path ran
  double first_fault = -1.0;
  pioneer_tracking::TrackerStatus last_status;
  std::vector<ros::Subscriber> subs;
};

}  // namespace

TEST(TwoRobots, TrackAsTheCoreSeesThemAndEachOther) {
  ros::NodeHandle nh, pnh("~");
  tf2_ros::Buffer tf_buffer;
  tf2_ros::TransformListener tf_listener(tf_buffer, nh);
  std::vector<RobotLog> robots(2);
  long world_collisions = 0;
  auto world_collisions_sub = nh.subscribe<pioneer_tracking::CollisionEvent>(
      "collisions", 100,
      [&](const pioneer_tracking::CollisionEvent::ConstPtr&) { ++world_collisions; });
  for (size_t i = 0; i < robots.size(); ++i) {
    RobotLog& r = robots[i];
    r.ns = "robot_" + std::to_string(i);
    std::string file, urdf;
    ASSERT_TRUE(pnh.getParam("scenario_" + std::to_string(i), file));
    r.sc = loadScenario(file);
    ASSERT_TRUE(nh.getParam(r.ns + "/robot_description", urdf)) << r.ns;
    r.geometry = parseRobotGeometry(urdf, r.ns + "/robot_description");
  }
  for (size_t i = 0; i < robots.size(); ++i) {
    RobotLog& r = robots[i];
    const std::string p = r.ns + "/";
    RobotLog* rp = &r;
    r.subs.push_back(nh.subscribe<nav_msgs::Odometry>(
        p + "RosAria/pose", 100000, [rp, p](const nav_msgs::Odometry::ConstPtr& m) {
          if (m->header.frame_id != p + "odom" || m->child_frame_id != p + "base_link") {
            ++rp->bad_odom_frames;
          }
          ++rp->odom;
        }));
    r.subs.push_back(nh.subscribe<sensor_msgs::LaserScan>(
        p + "scan", 100000, [rp, p](const sensor_msgs::LaserScan::ConstPtr& m) {
          if (m->header.frame_id != p + "laser") ++rp->bad_scan_frames;
          rp->scans[index(m->header.stamp)] = m->ranges;
        }));
    r.subs.push_back(nh.subscribe<sensor_msgs::JointState>(
        p + "joint_states", 1000,
        [rp](const sensor_msgs::JointState::ConstPtr&) { ++rp->joint_states; }));
    r.subs.push_back(nh.subscribe<pioneer_tracking::CollisionEvent>(
        p + "collisions", 100,
        [rp](const pioneer_tracking::CollisionEvent::ConstPtr&) { ++rp->collisions; }));
    r.subs.push_back(nh.subscribe<pioneer_tracking::TrackerStatus>(
        p + "tracker/status", 100000, [rp, p](const pioneer_tracking::TrackerStatus::ConstPtr& s) {
          if (s->header.frame_id != p + "odom") ++rp->bad_status_frames;
          rp->last_status = *s;
          if (!s->fault.empty() && s->t_trajectory < rp->sc.trajectory->duration()) {
            if (rp->faults++ == 0) rp->first_fault = s->header.stamp.toSec();
          }
          rp->have_status = true;
        }));
  }
  // The ground truth last: the simulator holds t = 0 until it has this test's subscriber
  // (~wait_for) and every registered subscriber of the odometry and scans is connected, so this
  // test sees every message from t = 0.
  for (size_t i = 0; i < robots.size(); ++i) {
    RobotLog& r = robots[i];
    const std::string p = r.ns + "/";
    RobotLog* rp = &r;
    r.subs.push_back(nh.subscribe<nav_msgs::Odometry>(
        p + "base_pose_ground_truth", 100000, [rp, p](const nav_msgs::Odometry::ConstPtr& m) {
          if (m->header.frame_id != "map" || m->child_frame_id != p + "base_link") {
            ++rp->bad_truth_frames;
          }
          rp->truth[index(m->header.stamp)] = poseOf(*m);
        }));
  }
  const double T = robots[0].sc.trajectory->duration();
  ASSERT_NEAR(robots[1].sc.trajectory->duration(), T, 1e-9);
  const long last = static_cast<long>(std::floor(T / 0.1 + 1e-9));
  ASSERT_TRUE(spinUntil([&] {
    return robots[0].truth.count(last) > 0 && robots[1].truth.count(last) > 0 &&
           robots[0].scans.count(last) > 0 && robots[1].scans.count(last) > 0;
  })) << "the run did not reach t = "
      << T;

  // The same two robots in one core Simulator, in process: the first scenario's world, profile
  // and seed; per step the scans and odometry in robot order (the node's noise order), then each
  // robot's controller, then one step.
  const ClosedLoopConfig c0 = robots[0].sc.closedLoopConfig();
  SimulatorParams sp;
  sp.period = robots[0].sc.controller.period;
  Simulator sim(c0.world, sp, c0.profile, c0.seed);
  std::vector<LinearAlgebraController> controllers;
  for (auto& r : robots) {
    const ClosedLoopConfig c = r.sc.closedLoopConfig();
    sim.addRobot(r.ns, c.plant, c.robot, r.geometry, c.laser_params, c.initial);
    controllers.emplace_back(r.sc.controller);
  }
  std::vector<std::map<long, Vec2>> core_truth(robots.size());
  std::vector<TrackingMetrics> core_metrics, ros_metrics;
  for (const auto& r : robots) {
    core_metrics.emplace_back(r.sc.metrics);
    ros_metrics.emplace_back(r.sc.metrics);
  }
  std::vector<double> ranges;
  for (long k = 0; k <= last; ++k) {
    const double t = k * sp.period;
    std::vector<Command> cmds;
    for (size_t i = 0; i < robots.size(); ++i) {
      sim.scan(i, ranges);
      const Measurement m = sim.measure(i);
      core_truth[i][k] = m.truth.position();
      core_metrics[i].add(t, robots[i].sc.trajectory->position(t), m.truth.position());
      cmds.push_back(controllers[i].step(m.measured, *robots[i].sc.trajectory, t).command);
    }
    for (size_t i = 0; i < robots.size(); ++i) sim.command(i, cmds[i]);
    sim.step();
  }

  for (size_t i = 0; i < robots.size(); ++i) {
    RobotLog& r = robots[i];
    const RobotLog& other = robots[1 - i];
    SCOPED_TRACE(r.ns);
    const double a = r.sc.controller.model.a;
    // Tracking: the ROS ground truth against the in-process run, sample by sample.
    double max_dev = 0.0;
    long max_dev_k = 0;
    for (long k = 0; k <= last; ++k) {
      ASSERT_TRUE(r.truth.count(k)) << "missing ground truth at k = " << k;
      const Pose2& b = r.truth.at(k);
      const Vec2 cp = controlledPointFromAxle(b.position(), b.yaw, a);
      ros_metrics[i].add(k * 0.1, r.sc.trajectory->position(k * 0.1), cp);
      const double dev = (cp - core_truth[i].at(k)).norm();
      if (dev > max_dev) {
        max_dev = dev;
        max_dev_k = k;
      }
    }
    const TrackingSummary ros_s = ros_metrics[i].summary(), core_s = core_metrics[i].summary();
    ASSERT_TRUE(core_s.reached);
    ASSERT_TRUE(ros_s.reached);
    EXPECT_NEAR(ros_s.max_error, core_s.max_error, 0.002);
    EXPECT_NEAR(ros_s.rms_error, core_s.rms_error, 0.002);
    // 0.004 mm in every run since the start-up fix (the odometry message's rounding). Once,
    // before it, on a loaded machine, one robot was 2.4 mm off (summaries within 2 mm) — not
    // explained by the start-up race (that gives ~35 mm: one step late on a 0.4 m/s reference),
    // so 5 mm, which still catches a robot stepped on without its own command or started late;
    // the tracker's watchdog commands (the loop test's known defect) are counted too.
    EXPECT_LT(max_dev, 0.005) << "the ROS loop left the in-process run";
    EXPECT_LE(r.faults, 3) << "commands of the tracker's watchdog while the path ran";
    EXPECT_LT(ros_s.max_error, 0.020);
    RecordProperty(r.ns + "_ros_max_error_mm", std::to_string(1000 * ros_s.max_error));
    RecordProperty(r.ns + "_ros_rms_error_mm", std::to_string(1000 * ros_s.rms_error));
    RecordProperty(r.ns + "_core_max_error_mm", std::to_string(1000 * core_s.max_error));
    RecordProperty(r.ns + "_reach_time_s", std::to_string(ros_s.reach_time));
    RecordProperty(r.ns + "_max_deviation_from_core_mm", std::to_string(1000 * max_dev));
    RecordProperty(r.ns + "_max_deviation_at_s", std::to_string(0.1 * max_dev_k));
    RecordProperty(r.ns + "_tracker_fault_commands", std::to_string(r.faults));
    RecordProperty(r.ns + "_first_fault_s", std::to_string(r.first_fault));

    // The other robot in this robot's scans: beam by beam against the exact ray cast.
    const LaserModel laser(r.sc.laser);
    const double tol = 6.0 * r.sc.laser.noise_sigma + 1e-4;
    long visible = 0, hit_beams = 0, wrong_hits = 0, spurious = 0;
    double worst = 0.0, nearest = kInf, nearest_bearing = 0.0;
    std::vector<double> expected;
    long received = 0;
    for (long k = 0; k <= last; ++k) {
      if (!r.scans.count(k)) continue;
      ++received;
      ASSERT_TRUE(other.truth.count(k)) << "k = " << k;
      const Pose2 laser_pose = r.truth.at(k).compose(r.geometry.laser_mount);
      const Shape fp = other.geometry.footprint.transformed(other.truth.at(k));
      laser.castExact(laser_pose, {fp}, expected);
      const std::vector<float>& got = r.scans.at(k);
      ASSERT_EQ(got.size(), expected.size());
      bool seen = false;
      for (size_t b = 0; b < got.size(); ++b) {
        if (std::isfinite(expected[b])) {
          seen = true;
          ++hit_beams;
          const double err = std::abs(got[b] - expected[b]);
          if (!(err <= tol)) ++wrong_hits;
          if (std::isfinite(err)) worst = std::max(worst, err);
          if (got[b] < nearest) {
            nearest = got[b];
            nearest_bearing = r.sc.laser.angle_min +
                              b * (r.sc.laser.angle_max - r.sc.laser.angle_min) / (got.size() - 1);
          }
        } else if (!std::isinf(got[b])) {
          ++spurious;
        }
      }
      visible += seen ? 1 : 0;
    }
    EXPECT_EQ(wrong_hits, 0) << "of " << hit_beams << " beams on the other robot; worst " << worst
                             << " m";
    EXPECT_EQ(spurious, 0) << "returns where the empty world has nothing but the other robot";
    // In phase on circles 2.4 m apart, each robot faces the other for about half of each lap.
    EXPECT_GT(visible, (last + 1) / 3) << "scans that see the other robot";
    EXPECT_EQ(received, last + 1);
    RecordProperty(r.ns + "_scans_received", std::to_string(received));
    RecordProperty(r.ns + "_scans_seeing_other", std::to_string(visible));
    RecordProperty(r.ns + "_beams_on_other", std::to_string(hit_beams));
    RecordProperty(r.ns + "_worst_range_error_mm", std::to_string(1000 * worst));
    RecordProperty(r.ns + "_nearest_return_m", std::to_string(nearest));
    RecordProperty(r.ns + "_nearest_return_bearing_deg",
                   std::to_string(nearest_bearing * 180.0 / M_PI));

    // Names and frames.
    EXPECT_GT(r.odom, last / 2);
    EXPECT_GT(r.joint_states, last / 2);
    EXPECT_EQ(r.bad_odom_frames, 0);
    EXPECT_EQ(r.bad_scan_frames, 0);
    EXPECT_EQ(r.bad_truth_frames, 0);
    EXPECT_EQ(r.bad_status_frames, 0);
    ASSERT_TRUE(r.have_status) << "no " << r.ns << "/tracker/status";
    EXPECT_EQ(r.last_status.rejected_scans, 0u);
    EXPECT_EQ(r.last_status.rejected_odometry, 0u);
    // robot_state_publisher starts alongside and may come up after a short run: wait for it.
    for (const auto& pair : {std::make_pair(r.ns + "/base_link", r.ns + "/laser"),
                             std::make_pair(r.ns + "/base_link", r.ns + "/left_wheel"),
                             std::make_pair(std::string("map"), r.ns + "/base_link")}) {
      std::string why;
      EXPECT_TRUE(spinUntil(
          [&] { return tf_buffer.canTransform(pair.first, pair.second, ros::Time(0), &why); },
          30.0))
          << pair.first << " <- " << pair.second << ": " << why;
    }
    if (tf_buffer.canTransform(r.ns + "/base_link", r.ns + "/laser", ros::Time(0))) {
      const auto mount =
          tf_buffer.lookupTransform(r.ns + "/base_link", r.ns + "/laser", ros::Time(0));
      EXPECT_NEAR(mount.transform.translation.x, r.geometry.laser_mount.x, 1e-9);
    }
  }

  // No contact anywhere, and the footprints kept apart.
  double min_clearance = kInf;
  for (long k = 0; k <= last; ++k) {
    min_clearance = std::min(
        min_clearance, clearance(robots[0].geometry.footprint.transformed(robots[0].truth.at(k)),
                                 robots[1].geometry.footprint.transformed(robots[1].truth.at(k))));
  }
  EXPECT_GT(min_clearance, 1.0);
  RecordProperty("min_clearance_m", std::to_string(min_clearance));
  ros::spinOnce();
  EXPECT_EQ(world_collisions, 0);
  EXPECT_EQ(robots[0].collisions, 0);
  EXPECT_EQ(robots[1].collisions, 0);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_two_robots");
  return RUN_ALL_TESTS();
}
