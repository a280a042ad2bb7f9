// pioneer_tracking_bag2run: turn a recorded run (sim.launch record:=true) into the runner's
// files, so plots and reports are made alike from a bag and from a headless run.
//   pioneer_tracking_bag2run BAG OUT_DIR [--scenario FILE]
// Reads /base_pose_ground_truth (the truth, base_link), /tracker/status (reference, commands)
// and /collisions; joins them by stamp; computes the metrics with the core's TrackingMetrics (the
// scenario's metrics parameters when given) and writes OUT_DIR/log.csv and summary.json in the
// runner's format, with the force field's state from the status (excluded samples left out of the
// metrics as in the runner). Columns the bag does not carry (measured state, desired velocities)
// are 0.
// Exit status 2 with one line on a missing/unreadable bag or a bag without those topics.
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sys/stat.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <map>

#include "pioneer_tracking/CollisionEvent.h"
#include "pioneer_tracking/TrackerStatus.h"
#include "pioneer_tracking/io/run_output.hpp"
#include "pioneer_tracking/io/scenario_loader.hpp"
#include "pioneer_tracking/ros/conversions.hpp"

using namespace pioneer_tracking;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: pioneer_tracking_bag2run BAG OUT_DIR [--scenario FILE]\n";
    return 2;
  }
  const std::string bag_path = argv[1], out = argv[2];
  Scenario sc;
  sc.name = "bag";
  try {
    if (argc >= 5 && std::string(argv[3]) == "--scenario") sc = loadScenario(argv[4]);
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  sc.source = bag_path;
  std::map<std::int64_t, State> truth;  // controlled point by stamp (ns)
  std::map<std::int64_t, pioneer_tracking::TrackerStatus> status;
  ClosedLoopResult r;
  try {
    rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
    rosbag::View view(bag);
    const double a = sc.controller.model.a;
    for (const rosbag::MessageInstance& m : view) {
      if (m.getTopic() == "/base_pose_ground_truth") {
        const auto o = m.instantiate<nav_msgs::Odometry>();
        if (!o) continue;
        const Pose2 p = toPose2(o->pose.pose);
        const Vec2 cp = controlledPointFromAxle(p.position(), p.yaw, a);
        truth[o->header.stamp.toNSec()] =
            State{cp.x(), cp.y(), p.yaw, o->twist.twist.linear.x, o->twist.twist.angular.z};
      } else if (m.getTopic() == "/tracker/status") {
        const auto s = m.instantiate<pioneer_tracking::TrackerStatus>();
        if (s) status[s->header.stamp.toNSec()] = *s;
      } else if (m.getTopic() == "/collisions") {
        const auto c = m.instantiate<pioneer_tracking::CollisionEvent>();
        if (!c) continue;
        Collision col;
        col.time = c->header.stamp.toSec();
        col.position = Vec2(c->position.x, c->position.y);
        col.robot = c->robot;
        col.obstacle = c->obstacle;
        col.closing_speed = c->closing_speed;
        col.robot_at_fault = c->robot_at_fault;
        r.collisions.push_back(col);
      }
    }
  } catch (const rosbag::BagException& e) {
    std::cerr << bag_path << ": " << e.what() << "\n";
    return 2;
  }
  TrackingMetrics metrics(sc.metrics);
  for (const auto& [ns, st] : status) {
    const auto it = truth.find(ns);
    if (it == truth.end() || st.mode == "waiting") continue;
    ClosedLoopSample smp;
    smp.t = st.t_trajectory;
    smp.state = it->second;
    smp.reference = Vec2(st.reference.x, st.reference.y);
    smp.output.command = Command{st.u_cmd, st.omega_cmd};
    smp.output.valid = true;
    smp.applied = smp.output.command;
    smp.error = (smp.reference - smp.state.position()).norm();
    for (const AvoidanceMode m : {AvoidanceMode::kDisabled, AvoidanceMode::kFree,
                                  AvoidanceMode::kAvoiding, AvoidanceMode::kReturning}) {
      if (st.avoidance == toString(m)) smp.avoidance.mode = m;
    }
    smp.avoidance.excluded = st.excluded;
    smp.avoidance.reference.now = Vec2(st.modified_reference.x, st.modified_reference.y);
    smp.avoidance.force = st.force;
    smp.avoidance.alpha = st.alpha;
    smp.avoidance.dist = st.obstacle_distance;
    smp.avoidance.escape = st.escape;
    smp.obstacle_ahead = st.obstacle_ahead;
    metrics.add(smp.t, smp.reference, smp.state.position(), st.excluded);
    r.log.push_back(smp);
  }
  if (r.log.size() < 2) {
    std::cerr << bag_path
              << ": needs /base_pose_ground_truth and /tracker/status with matching stamps "
                 "(record with sim.launch record:=true)\n";
    return 2;
  }
  r.summary = metrics.summary();
  mkdir(out.c_str(), 0755);
  std::ofstream csv(out + "/log.csv");
  writeRunCsv(csv, r);
  std::ofstream js(out + "/summary.json");
  writeRunSummaryJson(js, sc, r);
  if (!csv || !js) {
    std::cerr << out << ": cannot write log.csv / summary.json\n";
    return 1;
  }
  std::cout << runSummaryLine(sc, r) << " -> " << out << "/\n";
  return 0;
}
