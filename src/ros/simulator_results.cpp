// simulator_node's results (results_dir): the true state of every observation, judged at the end
// against the trajectory as the tracker ran it.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "pioneer_tracking/io/run_output.hpp"
#include "pioneer_tracking/ros/simulator_node.hpp"

namespace pioneer_tracking {

/// The true state of each observation, for results_dir (judged at the end, writeResults).
void SimulatorNode::record() {
  const double t = sim_->time();
  for (size_t i = 0; i < robots_.size(); ++i) {
    RobotIo& io = *robots_[i];
    if (!io.metrics) continue;
    const SimRobot& r = sim_->robot(i);
    io.samples.push_back({t, r.trueState(), r.setpoint().u});
    sim_->shapesFor(i, shapes_, nullptr);
    const Shape fp = r.footprintNow();
    for (const auto& sh : shapes_) io.min_clearance = std::min(io.min_clearance, clearance(fp, sh));
  }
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
  // Ground truth against the trajectory as the tracker ran it: t_trajectory = t − start (start
  // 0 in lockstep, where the tracker starts at the t = 0 observation). Before the start the
  // reference is the trajectory's first point; the metrics count from the start to its end.
  if (!io.have_start) {
    ROS_WARN("simulator_node: %sno trajectory start from the tracker on %s: judged from t = 0",
             io.prefix.empty() ? "" : (io.name + ": ").c_str(), io.start_sub.getTopic().c_str());
  }
  const Trajectory& traj = *io.scenario.trajectory;
  TrackingMetrics metrics(io.scenario.metrics);
  ClosedLoopResult res;
  std::ofstream csv(io.results_dir + "/truth.csv");
  csv << "t,x,y,psi,u,omega,x_ref,y_ref,error,u_setpoint\n";
  char line[512];
  for (const auto& smp : io.samples) {
    const double tt = smp.t - io.start;
    const Vec2 ref = traj.position(std::max(tt, 0.0));
    const State& x = smp.x;
    if (tt >= -1e-9 && tt <= traj.duration() + 1e-9) metrics.add(tt, ref, x.position());
    ClosedLoopSample cs;  // the whole run's true path (cover distance, where it ended)
    cs.t = tt;
    cs.state = x;
    res.log.push_back(cs);
    std::snprintf(line, sizeof(line),
                  "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", smp.t, x.x, x.y,
                  x.psi, x.u, x.omega, ref.x(), ref.y(), (ref - x.position()).norm(),
                  smp.u_setpoint);
    csv << line;
  }
  res.summary = metrics.summary();
  for (const auto& c : sim_->collisions()) {
    if (c.robot == io.name) res.collisions.push_back(c);
  }
  res.min_clearance = io.min_clearance;
  std::ofstream js(io.results_dir + "/summary.json");
  writeRunSummaryJson(js, io.scenario, res);
  ROS_INFO("simulator_node: %s%s -> %s/{truth.csv,summary.json}",
           io.prefix.empty() ? "" : (io.name + ": ").c_str(),
           runSummaryLine(io.scenario, res).c_str(), io.results_dir.c_str());
}

}  // namespace pioneer_tracking
