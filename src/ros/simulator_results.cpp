// simulator_node's results (results_dir): the true state of every observation, judged at the end
// against the trajectory as the tracker ran it, written by the runner's own writers (io/run_output:
// the same columns and number formatting as pioneer_tracking_run's log.csv and summary.json).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "pioneer_tracking/io/run_output.hpp"
#include "pioneer_tracking/ros/simulator_node.hpp"

namespace pioneer_tracking {

/// The observation just published, for results_dir (judged at the end, writeResults): the true
/// and measured state, the nearest laser return, the footprint's clearance. t: sim time.
void SimulatorNode::record() {
  const double t = sim_->time();
  for (size_t i = 0; i < robots_.size(); ++i) {
    RobotIo& io = *robots_[i];
    if (!io.metrics) continue;
    const SimRobot& r = sim_->robot(i);
    ClosedLoopSample smp;
    smp.t = t;
    smp.state = r.trueState();
    smp.measured = io.measured;
    smp.min_range = io.min_range;
    smp.clearance = std::min(smp.clearance, sim_->clearanceOf(i, shapes_));
    io.commands_at_observation = io.commands - io.rejected;
    io.samples.push_back(smp);
  }
}

/// After the step: the last command accepted (valid: a finite one arrived for this observation)
/// and the set-point that drove the robot over the step, as the runner logs them.
void SimulatorNode::recordStep() {
  for (size_t i = 0; i < robots_.size(); ++i) {
    RobotIo& io = *robots_[i];
    if (!io.metrics || io.samples.empty()) continue;
    ClosedLoopSample& smp = io.samples.back();
    smp.output.command = io.command;
    smp.output.valid = io.commands - io.rejected != io.commands_at_observation;
    smp.applied = sim_->robot(i).setpoint();
  }
}

/// The run as the runner reports one: t in trajectory time (t − the tracker's start; 0 in
/// lockstep, where the tracker starts at the t = 0 observation). Before the start the reference
/// is the trajectory's first point; the metrics count from the start to its end, the cover
/// distance and where the robot ended come from the whole run.
ClosedLoopResult SimulatorNode::judge(const RobotIo& io) const {
  const Trajectory& traj = *io.scenario.trajectory;
  TrackingMetrics metrics(io.scenario.metrics);
  ClosedLoopResult res;
  res.log.reserve(io.samples.size());
  for (const auto& recorded : io.samples) {
    ClosedLoopSample s = recorded;
    s.t = recorded.t - io.start;
    s.reference = traj.position(std::max(s.t, 0.0));
    s.error = (s.reference - s.state.position()).norm();
    if (s.t >= -1e-9 && s.t <= traj.duration() + 1e-9) {
      metrics.add(s.t, s.reference, s.state.position());
    }
    res.min_clearance = std::min(res.min_clearance, s.clearance);
    res.log.push_back(s);
  }
  res.summary = metrics.summary();
  for (const auto& c : sim_->collisions()) {
    if (c.robot == io.name) res.collisions.push_back(c);
  }
  return res;
}

void SimulatorNode::writeResults(size_t i) {
  RobotIo& io = *robots_[i];
  if (!io.metrics) return;
  std::error_code ec;
  std::filesystem::create_directories(io.results_dir, ec);
  if (ec) {
    ROS_ERROR("simulator_node: cannot create %s: %s", io.results_dir.c_str(), ec.message().c_str());
    return;
  }
  if (!io.have_start) {
    ROS_WARN("simulator_node: %sno trajectory start from the tracker on %s: judged from t = 0",
             io.prefix.empty() ? "" : (io.name + ": ").c_str(), io.start_sub.getTopic().c_str());
  }
  const ClosedLoopResult res = judge(io);
  std::ofstream csv(io.results_dir + "/truth.csv");
  writeRunCsv(csv, res);
  std::ofstream js(io.results_dir + "/summary.json");
  writeRunSummaryJson(js, io.scenario, res);
  if (!csv || !js) {
    ROS_ERROR("simulator_node: cannot write %s/{truth.csv,summary.json}", io.results_dir.c_str());
    return;
  }
  ROS_INFO("simulator_node: %s%s -> %s/{truth.csv,summary.json}",
           io.prefix.empty() ? "" : (io.name + ": ").c_str(),
           runSummaryLine(io.scenario, res).c_str(), io.results_dir.c_str());
}

}  // namespace pioneer_tracking
