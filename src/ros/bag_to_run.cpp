// pioneer_tracking_bag2run: turn a recorded run (sim.launch record:=true) into the runner's
// files, so plots and reports are made alike from a bag and from a headless run.
//   pioneer_tracking_bag2run BAG OUT_DIR [--scenario FILE]
// Reads /base_pose_ground_truth (the truth, base_link), /tracker/status (reference, commands)
// and /collisions; joins each status to the truth nearest in stamp, within half a control period
// (the scenario's controller.period: a simulator stamps both alike, a wall-time recording of a
// real robot does not); computes the metrics with the core's TrackingMetrics (the scenario's
// metrics parameters when given) and writes OUT_DIR/log.csv and summary.json in the runner's
// format, with the force field's state from the status (excluded samples left out of the
// metrics as in the runner). Columns the bag does not carry (measured state, desired velocities)
// are 0.
// Exit status 2 with one line on a missing/unreadable bag or a bag without those topics.
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <system_error>

#include "pioneer_tracking/CollisionEvent.h"
#include "pioneer_tracking/TrackerStatus.h"
#include "pioneer_tracking/io/run_output.hpp"
#include "pioneer_tracking/io/scenario_loader.hpp"
#include "pioneer_tracking/ros/conversions.hpp"

using namespace pioneer_tracking;

namespace {

/// What a bag holds, by stamp [ns].
struct BagContents {
  std::map<std::int64_t, State> truth;  ///< the controlled point
  std::map<std::int64_t, pioneer_tracking::TrackerStatus> status;
  std::vector<Collision> collisions;
};

Collision toCollision(const pioneer_tracking::CollisionEvent& c) {
  Collision col;
  col.time = c.header.stamp.toSec();
  col.position = Vec2(c.position.x, c.position.y);
  col.robot = c.robot;
  col.obstacle = c.obstacle;
  col.closing_speed = c.closing_speed;
  col.robot_at_fault = c.robot_at_fault;
  return col;
}

/// Throws rosbag::BagException when the bag cannot be read.
BagContents readBag(const std::string& path, double a) {
  BagContents b;
  rosbag::Bag bag(path, rosbag::bagmode::Read);
  rosbag::View view(bag);
  for (const rosbag::MessageInstance& m : view) {
    if (m.getTopic() == "/base_pose_ground_truth") {
      const auto o = m.instantiate<nav_msgs::Odometry>();
      if (!o) continue;
      const Pose2 p = toPose2(o->pose.pose);
      const Vec2 cp = controlledPointFromAxle(p.position(), p.yaw, a);
      b.truth[o->header.stamp.toNSec()] =
          State{cp.x(), cp.y(), p.yaw, o->twist.twist.linear.x, o->twist.twist.angular.z};
    } else if (m.getTopic() == "/tracker/status") {
      const auto s = m.instantiate<pioneer_tracking::TrackerStatus>();
      if (s) b.status[s->header.stamp.toNSec()] = *s;
    } else if (m.getTopic() == "/collisions") {
      const auto c = m.instantiate<pioneer_tracking::CollisionEvent>();
      if (c) b.collisions.push_back(toCollision(*c));
    }
  }
  return b;
}

/// The entry of `m` nearest to `key` within `tolerance` (inclusive; on a tie the earlier one);
/// m.end() when there is none.
template <class V>
typename std::map<std::int64_t, V>::const_iterator nearestWithin(const std::map<std::int64_t, V>& m,
                                                                 std::int64_t key,
                                                                 std::int64_t tolerance) {
  auto best = m.end();
  auto after = m.lower_bound(key);
  if (after != m.end() && after->first - key <= tolerance) best = after;
  if (after != m.begin()) {
    auto before = std::prev(after);
    if (key - before->first <= tolerance &&
        (best == m.end() || key - before->first <= best->first - key)) {
      best = before;
    }
  }
  return best;
}

/// One log sample from a status and the truth joined to it.
ClosedLoopSample toSample(const pioneer_tracking::TrackerStatus& st, const State& truth) {
  ClosedLoopSample smp;
  smp.t = st.t_trajectory;
  smp.state = truth;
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
  return smp;
}

/// The run: every status after the start joined to its truth, and the metrics over them.
ClosedLoopResult join(const BagContents& b, const Scenario& sc) {
  ClosedLoopResult r;
  r.collisions = b.collisions;
  TrackingMetrics metrics(sc.metrics);
  const auto tolerance = static_cast<std::int64_t>(std::llround(0.5 * sc.controller.period * 1e9));
  for (const auto& [ns, st] : b.status) {
    const auto it = nearestWithin(b.truth, ns, tolerance);
    if (it == b.truth.end() || st.mode == "waiting") continue;
    r.log.push_back(toSample(st, it->second));
    const ClosedLoopSample& smp = r.log.back();
    metrics.add(smp.t, smp.reference, smp.state.position(), st.excluded);
  }
  r.summary = metrics.summary();
  return r;
}

int write(const std::string& out, const Scenario& sc, const ClosedLoopResult& r) {
  std::error_code ec;
  std::filesystem::create_directories(out, ec);  // an error shows as the files failing below
  std::ofstream csv(out + "/log.csv");
  writeRunCsv(csv, r);
  std::ofstream js(out + "/summary.json");
  writeRunSummaryJson(js, sc, r);
  if (!csv || !js) {
    std::cerr << out << ": cannot write log.csv / summary.json"
              << (ec ? " (" + ec.message() + ")" : std::string()) << "\n";
    return 1;
  }
  std::cout << runSummaryLine(sc, r) << " -> " << out << "/\n";
  return 0;
}

}  // namespace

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
  BagContents bag;
  try {
    bag = readBag(bag_path, sc.controller.model.a);
  } catch (const rosbag::BagException& e) {
    std::cerr << bag_path << ": " << e.what() << "\n";
    return 2;
  }
  const ClosedLoopResult r = join(bag, sc);
  if (r.log.size() < 2) {
    std::cerr << bag_path
              << ": needs /base_pose_ground_truth and /tracker/status with stamps within half a "
                 "period of each other (record with sim.launch record:=true)\n";
    return 2;
  }
  return write(out, sc, r);
}
