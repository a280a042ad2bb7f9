// Google Benchmark of the core's hot paths: one controller step (the number the README reports),
// one plant step, and a whole headless run of the paper's circle.
//
//   bash scripts/bench.sh          (builds, runs with repetitions, prints the medians)
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include <time.h>

#include <algorithm>
#include <memory>

#include "pioneer_tracking/core/baselines.hpp"
#include "pioneer_tracking/core/local_planners.hpp"
#include "pioneer_tracking/core/nmpc.hpp"
#include "pioneer_tracking/core/validators.hpp"
#include "pioneer_tracking/sim/closed_loop.hpp"

using namespace pioneer_tracking;

namespace {

// A ring of realistic inputs, so the step is not computed on one constant state.
struct Inputs {
  std::vector<State> states;
  std::vector<ReferencePair> refs;
  Inputs() {
    const TrajectoryPtr eight = makeEight(EightSpec{});
    for (int k = 0; k < 256; ++k) {
      const double t = 0.1 * k;
      const Vec2 p = eight->position(t);
      states.push_back(State{p.x() + 0.01 * ((k % 7) - 3), p.y() - 0.01 * ((k % 5) - 2), 0.02 * k,
                             0.3, 0.1 * ((k % 9) - 4)});
      refs.push_back(ReferencePair{eight->position(t), eight->position(t + 0.1)});
    }
  }
};

void BM_ControllerStep(benchmark::State& st) {
  const Inputs in;
  ControllerParams p = ControllerParams::paperPreset();
  p.kinematic_only = st.range(0) != 0;
  LinearAlgebraController c(p);
  size_t i = 0;
  for (auto _ : st) {
    const ControllerOutput out = c.step(in.states[i], in.refs[i]);
    benchmark::DoNotOptimize(out);
    i = (i + 1) & 255;
  }
}
BENCHMARK(BM_ControllerStep)->Arg(0)->Arg(1)->ArgName("kinematic_only");

// The controller step including the two trajectory evaluations (x_ref(k), x_ref(k+1)).
void BM_ControllerStepWithTrajectory(benchmark::State& st) {
  const Inputs in;
  const TrajectoryPtr eight = makeEight(EightSpec{});
  LinearAlgebraController c(ControllerParams::paperPreset());
  size_t i = 0;
  for (auto _ : st) {
    const ControllerOutput out = c.step(in.states[i], *eight, 0.1 * static_cast<double>(i));
    benchmark::DoNotOptimize(out);
    i = (i + 1) & 255;
  }
}
BENCHMARK(BM_ControllerStepWithTrajectory);

// The default law's step (mid_heading, predict_step, exact_inverse, estimate_latency) beside the
// paper's above: what the options cost per cycle.
void BM_DefaultLawStep(benchmark::State& st) {
  const Inputs in;
  const TrajectoryPtr eight = makeEight(EightSpec{});
  LinearAlgebraController c(ControllerParams::defaults());
  size_t i = 0;
  for (auto _ : st) {
    const ControllerOutput out = c.step(in.states[i], *eight, 0.1 * static_cast<double>(i));
    benchmark::DoNotOptimize(out);
    i = (i + 1) & 255;
  }
}
BENCHMARK(BM_DefaultLawStep);

// One control step of a law, CPU time of this thread per step (median and p99 as counters), on
// the measured states of a closed loop of the paper's eight (lab profile, laser plant, seed 1)
// that the same law drove: the NMPC's warm start then follows the path it would follow on the
// robot. The states are replayed in order and the law reset at the end of the recording.
double threadCpu() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void lawStepCpu(benchmark::State& st, const ControllerParams& p) {
  const TrajectoryPtr eight = makeEight(EightSpec{});
  std::vector<State> states;
  {
    const auto c = makeController(p);
    ClosedLoopConfig cfg;
    cfg.plant.theta = Theta::laser();
    cfg.profile = ProfileParams::lab();
    cfg.seed = 1;
    cfg.initial = State{0.0, 0.8, 0.0, 0.0, 0.0};
    for (const auto& s : runClosedLoop(*eight, *c, cfg).log) states.push_back(s.measured);
  }
  const auto c = makeController(p);
  std::vector<double> cpu;
  cpu.reserve(1 << 16);
  std::size_t i = 0;
  for (auto _ : st) {
    if (i == states.size()) {
      i = 0;
      c->reset();
    }
    const double t0 = threadCpu();
    const ControllerOutput out = c->step(states[i], *eight, 0.1 * static_cast<double>(i));
    cpu.push_back(threadCpu() - t0);
    benchmark::DoNotOptimize(out);
    ++i;
  }
  std::sort(cpu.begin(), cpu.end());
  auto q = [&](double f) {
    return cpu.empty() ? 0.0
                       : cpu[std::min(cpu.size() - 1, static_cast<std::size_t>(f * cpu.size()))];
  };
  st.counters["cpu_median_us"] = 1e6 * q(0.5);
  st.counters["cpu_p99_us"] = 1e6 * q(0.99);
  st.counters["fallbacks"] = static_cast<double>(c->solverFallbacks());
}

// The default law's step beside one NMPC solve (below), timed alike.
void BM_DefaultLawStepCpu(benchmark::State& st) { lawStepCpu(st, ControllerParams::defaults()); }
BENCHMARK(BM_DefaultLawStepCpu);

// One NMPC step (nmpc.hpp: one Ipopt solve, warm-started), the default horizon and weights.
void BM_NmpcSolve(benchmark::State& st) {
  ControllerParams p = ControllerParams::defaults();
  p.method = TrackingMethod::kNmpc;
  lawStepCpu(st, p);
}
BENCHMARK(BM_NmpcSolve)->Unit(benchmark::kMillisecond);

void BM_PlantRk4Step(benchmark::State& st) {
  const DynamicModel m(ModelParams{Theta::loaded(), 0.2});
  State x{0.0, 0.0, 0.1, 0.3, 0.2};
  for (auto _ : st) {
    x = m.rk4Step(x, Command{0.3, 0.2}, 0.1, static_cast<int>(st.range(0)));
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(BM_PlantRk4Step)->Arg(10)->ArgName("substeps");

// A whole run of the paper's circle (3 laps, 283 samples, RK4 plant, lab profile).
void BM_HeadlessRunCircle(benchmark::State& st) {
  CircleSpec cs;
  cs.duration *= 3.0;
  const TrajectoryPtr circle = makeCircle(cs);
  ClosedLoopConfig cfg;
  cfg.plant.theta = Theta::laser();
  cfg.profile = ProfileParams::lab();
  for (auto _ : st) {
    LinearAlgebraController c(ControllerParams::paperPreset());
    const ClosedLoopResult r = runClosedLoop(*circle, c, cfg);
    benchmark::DoNotOptimize(r.summary.max_error);
  }
  st.counters["sim_seconds_per_second"] = benchmark::Counter(
      cs.duration * static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_HeadlessRunCircle)->Unit(benchmark::kMicrosecond);

// One DWA decision (avoidance.method dwa, core/local_planners.hpp: 3 × 20 samples, 1.7 s arcs,
// collision-checked against every return within reach) on a 361-beam scan of a cluttered scene:
// 12 boxes and cylinders within 2.5 m ahead. The scan is validated and turned into obstacles as
// the tracker does (checkScan, extractObstacles) once, before the timing; the decision alone is
// timed. Self-contained: the scene is built here.
void BM_DwaCycle(benchmark::State& st) {
  LaserParams lp;
  lp.beams = 361;
  const LaserModel laser(lp);
  std::vector<Shape> shapes;
  for (int i = 0; i < 12; ++i) {
    const double r = 0.5 + 0.17 * i, b = -1.2 + 0.21 * i;
    const Vec2 c(r * std::cos(b), r * std::sin(b));
    shapes.push_back(i % 2 ? Shape::circle(c, 0.15) : Shape::box(c, 0.3, 0.4, 0.3 * i));
  }
  const RobotGeometry g;
  const Pose2 laser_pose = Pose2{-0.2, 0.0, 0.0}.compose(g.laser_mount);
  std::vector<double> ranges;
  laser.castExact(laser_pose, shapes, ranges);
  ScanInput scan = scanHeader(lp);
  scan.ranges.assign(ranges.begin(), ranges.end());
  std::vector<Vec2> pts;
  if (checkScan(scan, pts) != Reject::kNone) st.SkipWithError("scan rejected");
  ObstacleSet obstacles;
  extractObstacles(pts, scan.angle_increment, laser_pose, ObstacleParams{}, obstacles);
  DynamicWindow dwa(DwaParams{}, g);
  PlannerInput in;
  in.x = State{0.0, 0.0, 0.0, 0.3, 0.1};
  in.reference = Vec2(0.1, 0.0);
  in.reference_velocity = Vec2(0.3, 0.0);
  in.goal = Vec2(0.6, 0.0);
  in.obstacles = &obstacles;
  for (auto _ : st) {
    const PlannerDecision d = dwa.decide(in);
    benchmark::DoNotOptimize(d);
  }
  st.counters["returns"] = static_cast<double>(obstacles.points.size());
}
BENCHMARK(BM_DwaCycle)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
