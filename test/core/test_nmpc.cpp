// The NMPC baseline (nmpc.hpp): tracking on the ideal plant against bounds that follow from the
// problem (not from its own output), the limits (A2) and no reverse, bad input, the fallback and
// its count, the warm start, the latency predictor shared with the other laws.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pioneer_tracking/core/baselines.hpp"
#include "pioneer_tracking/core/nmpc.hpp"
#include "pioneer_tracking/core/tracker.hpp"
#include "pioneer_tracking/sim/closed_loop.hpp"

using namespace pioneer_tracking;

namespace {

ControllerParams nmpcParams() {
  ControllerParams p = ControllerParams::defaults();
  p.method = TrackingMethod::kNmpc;
  p.nmpc_time_budget = 0.0;  // the tests never depend on the machine's speed: iteration cap only
  return p;
}

// The largest error after `from` seconds, up to the trajectory's end.
double maxErrorAfter(const ClosedLoopResult& r, double from, double to) {
  double e = 0.0;
  for (const auto& s : r.log)
    if (s.t >= from && s.t <= to) e = std::max(e, s.error);
  return e;
}

}  // namespace

// The ideal plant is the controller's own model (eq. 1, nominal θ), integrated more finely: the
// predictions differ from the plant by the RK4 discretisation only (well below a micrometre per
// period). On a circle at its steady state the optimal inputs are constant, so the rate penalty
// costs nothing at exact tracking, and the optimum is exact tracking: what remains is the
// solver's tolerance. On the eight the inputs must change and the rate penalty trades a little
// error for smoothness. The bounds are the ones issue-independent targets ask of the closed-form
// law on the same ideal plant (≤ 1 mm circle, ≤ 2 mm eight): an optimum over the exact model
// that does worse than those has a bug.
TEST(Nmpc, TracksTheIdealCircleAndEight) {
  CircleSpec cs;
  cs.duration = 2.0 * cs.duration;
  const TrajectoryPtr circle = makeCircle(cs);
  const TrajectoryPtr eight = makeEight(EightSpec{});
  {
    NmpcController c(nmpcParams());
    ClosedLoopConfig cfg;
    cfg.initial = State{0.6, 0.0, M_PI / 2.0, 0.0, 0.0};
    const ClosedLoopResult r = runClosedLoop(*circle, c, cfg);
    ASSERT_TRUE(r.summary.reached);
    const double tail = maxErrorAfter(r, 5.0, circle->duration());
    EXPECT_LT(tail, 1e-3);
    EXPECT_EQ(c.solverFallbacks(), 0u);
    RecordProperty("circle_max_um", std::to_string(tail * 1e6));
  }
  {
    NmpcController c(nmpcParams());
    ClosedLoopConfig cfg;
    cfg.initial = State{0.0, 0.8, 0.0, 0.0, 0.0};
    const ClosedLoopResult r = runClosedLoop(*eight, c, cfg);
    ASSERT_TRUE(r.summary.reached);
    const double tail = maxErrorAfter(r, 5.0, eight->duration());
    EXPECT_LT(tail, 2e-3);
    EXPECT_EQ(c.solverFallbacks(), 0u);
    RecordProperty("eight_max_um", std::to_string(tail * 1e6));
  }
}

// A reference too fast for (A2) (1 m/s on a 1 m circle, u_max 0.6 m/s) that starts behind the
// robot: every command stays in [0, u_max] × [−ω_max, ω_max] without allow_reverse, the robot's
// velocities (the plant is the model) within |u| ≤ u_max, |ω| ≤ ω_max; with allow_reverse the
// same start backs up (the no-reverse bound is what kept it forward).
TEST(Nmpc, RespectsTheLimitsAndDoesNotReverse) {
  CircleSpec cs;
  cs.radius = 1.0;
  cs.angular_rate = 1.0;
  cs.phase = M_PI;  // starts at (−1, 0): behind a robot at the origin heading +x
  cs.duration = 8.0;
  const TrajectoryPtr fast = makeCircle(cs);
  for (const bool reverse : {false, true}) {
    ControllerParams p = nmpcParams();
    p.allow_reverse = reverse;
    NmpcController c(p);
    ClosedLoopConfig cfg;
    cfg.initial = State{0.2, 0.0, 0.0, 0.0, 0.0};
    const ClosedLoopResult r = runClosedLoop(*fast, c, cfg);
    double u_min = 0.0;
    for (const auto& s : r.log) {
      ASSERT_TRUE(s.output.command.isFinite());
      EXPECT_LE(s.output.command.u, p.u_max + 1e-12);
      EXPECT_GE(s.output.command.u, reverse ? -p.u_max - 1e-12 : 0.0);
      EXPECT_LE(std::abs(s.output.command.omega), p.omega_max + 1e-12);
      EXPECT_LE(std::abs(s.state.u), p.u_max + 1e-4);
      EXPECT_LE(std::abs(s.state.omega), p.omega_max + 1e-4);
      u_min = std::min(u_min, s.output.command.u);
    }
    if (reverse)
      EXPECT_LT(u_min, -0.05);
    else
      EXPECT_GE(u_min, 0.0);
  }
}

// A non-finite state or reference gives a zero command and valid == false, without throwing;
// the next finite step runs normally.
TEST(Nmpc, NonFiniteInputGivesZeroWithoutThrowing) {
  NmpcController c(nmpcParams());
  const TrajectoryPtr circle = makeCircle(CircleSpec{});
  ControllerOutput o;
  EXPECT_NO_THROW(o = c.step(State{NAN, 0.0, 0.0, 0.0, 0.0}, *circle, 1.0));
  EXPECT_FALSE(o.valid);
  EXPECT_EQ(o.command.u, 0.0);
  EXPECT_EQ(o.command.omega, 0.0);
  EXPECT_NO_THROW(o = c.step(State{0.6, 0.0, INFINITY, 0.0, 0.0}, ReferencePair{}));
  EXPECT_FALSE(o.valid);
  EXPECT_EQ(o.command.u, 0.0);
  ReferencePair bad{Vec2(NAN, 0.0), Vec2::Zero()};
  EXPECT_NO_THROW(o = c.step(State{}, bad));
  EXPECT_FALSE(o.valid);
  EXPECT_NO_THROW(o = c.step(State{0.6, 0.0, M_PI / 2.0, 0.0, 0.0}, *circle, 0.0, Vec2(NAN, 0)));
  EXPECT_FALSE(o.valid);
  o = c.step(State{0.6, 0.0, M_PI / 2.0, 0.0, 0.0}, *circle, 0.0);
  EXPECT_TRUE(o.valid);
  EXPECT_FALSE(o.fallback);
  EXPECT_GT(o.command.u, 0.0);
  EXPECT_EQ(c.solverFallbacks(), 0u);
}

// A solve that reaches the iteration cap is not used: with a cap of 1 the solves fall back and
// are counted, and the commands stay finite and limited (the previous plan's next input, else
// zero). A state the inputs cannot bring within (A2) in one period (u = 1.2 m/s with u_max 0.6,
// no reverse: e^(−θ4 To/θ1) 1.2 ≈ 0.79 > 0.6) makes the problem infeasible: counted too; the
// first step has no previous plan, so the command is zero.
TEST(Nmpc, FallbackIsCountedAtTheIterationCapAndWhenInfeasible) {
  const TrajectoryPtr circle = makeCircle(CircleSpec{});
  {
    ControllerParams p = nmpcParams();
    p.nmpc_max_iterations = 1;
    NmpcController c(p);
    ClosedLoopConfig cfg;
    cfg.initial = State{0.6, 0.0, M_PI / 2.0, 0.0, 0.0};
    const ClosedLoopResult r = runClosedLoop(*circle, c, cfg);
    std::size_t flagged = 0;
    for (const auto& s : r.log) {
      ASSERT_TRUE(s.output.command.isFinite());
      EXPECT_GE(s.output.command.u, 0.0);
      EXPECT_LE(s.output.command.u, p.u_max);
      EXPECT_LE(std::abs(s.output.command.omega), p.omega_max);
      flagged += s.output.fallback ? 1 : 0;
    }
    EXPECT_GT(flagged, r.log.size() / 2);
    EXPECT_EQ(c.solverFallbacks(), flagged);
    RecordProperty("fallbacks_of", std::to_string(flagged) + "/" + std::to_string(r.log.size()));
  }
  {
    NmpcController c(nmpcParams());
    const ControllerOutput o = c.step(State{0.6, 0.0, M_PI / 2.0, 1.2, 0.0}, *circle, 0.0);
    EXPECT_TRUE(o.valid);
    EXPECT_TRUE(o.fallback);
    EXPECT_TRUE(c.lastSolve().fallback);
    EXPECT_EQ(c.solverFallbacks(), 1u);
    EXPECT_EQ(o.command.u, 0.0);
    EXPECT_EQ(o.command.omega, 0.0);
    // A reachable state again: solved, the count stays.
    const ControllerOutput ok = c.step(State{0.6, 0.0, M_PI / 2.0, 0.3, 0.0}, *circle, 0.1);
    EXPECT_FALSE(ok.fallback);
    EXPECT_EQ(c.solverFallbacks(), 1u);
  }
}

// The warm start (the previous plan shifted by one sample) needs fewer iterations over a run of
// the eight than a start from the last command held, for the same tracking.
TEST(Nmpc, WarmStartNeedsFewerIterations) {
  const TrajectoryPtr eight = makeEight(EightSpec{});
  auto run = [&](bool warm, double& err) {
    ControllerParams p = nmpcParams();
    p.nmpc_warm_start = warm;
    NmpcController c(p);
    ClosedLoopConfig cfg;
    cfg.initial = State{0.0, 0.8, 0.0, 0.0, 0.0};
    cfg.duration = 15.0;
    const ClosedLoopResult r = runClosedLoop(*eight, c, cfg);
    long it = 0;
    for (const auto& s : r.log) it += s.output.solver_iterations;
    err = maxErrorAfter(r, 5.0, 15.0);
    EXPECT_EQ(c.solverFallbacks(), 0u) << (warm ? "warm" : "cold");
    return it;
  };
  double e_warm = 0.0, e_cold = 0.0;
  const long warm = run(true, e_warm), cold = run(false, e_cold);
  EXPECT_LT(warm, cold);
  EXPECT_LT(e_warm, 2e-3);
  EXPECT_LT(e_cold, 2e-3);
  RecordProperty("iterations_warm", std::to_string(warm));
  RecordProperty("iterations_cold", std::to_string(cold));
}

// The same Smith predictor as the other laws (predictAhead()): on the eight behind one sample of
// actuation latency (the model as plant otherwise), told the latency it tracks as without any
// (the prediction is exact on a perfect model), and better than untold.
TEST(Nmpc, LatencyPredictorRestoresTheTrackingOfNoLatency) {
  const TrajectoryPtr eight = makeEight(EightSpec{});
  auto run = [&](int plant_latency, double told) {
    ControllerParams p = nmpcParams();
    p.latency = told;
    NmpcController c(p);
    ClosedLoopConfig cfg;
    cfg.profile.latency_samples = plant_latency;
    cfg.initial = State{0.5, 0.0, 0.0, 0.0, 0.0};
    const ClosedLoopResult r = runClosedLoop(*eight, c, cfg);
    return maxErrorAfter(r, 15.0, 32.0);
  };
  const double none = run(0, 0.0), untold = run(1, 0.0), told = run(1, 0.1);
  EXPECT_NEAR(told, none, 0.02 * none + 1e-5);
  EXPECT_GT(untold, told + 1e-3);  // untold, the latency costs more than a millimetre
  RecordProperty("no_latency_um", std::to_string(none * 1e6));
  RecordProperty("untold_um", std::to_string(untold * 1e6));
  RecordProperty("told_um", std::to_string(told * 1e6));
}

// makeController() builds it; the tracker core runs it and reports its fallbacks.
TEST(Nmpc, RunsInTheTrackerCoreWhichCountsTheFallbacks) {
  ControllerParams p = nmpcParams();
  EXPECT_NE(dynamic_cast<NmpcController*>(makeController(p).get()), nullptr);
  p.nmpc_max_iterations = 1;
  TrackerParams tp;
  tp.require_scan = false;
  TrackerCore core(p, tp, makeCircle(CircleSpec{}));
  OdometryInput od;
  od.qw = 1.0;
  std::size_t flagged = 0;
  for (int k = 0; k < 10; ++k) {
    od.stamp = 1.0 + 0.1 * k;
    const TrackerStep s = core.onOdometry(od);
    EXPECT_TRUE(s.command.isFinite());
    flagged += s.output.fallback ? 1 : 0;
  }
  EXPECT_GT(flagged, 0u);
  EXPECT_EQ(core.solverFallbacks(), flagged);
  // Another method: a closed-form law never falls back.
  p.method = TrackingMethod::kKanayama;
  EXPECT_TRUE(core.setControllerParams(p).empty());
  EXPECT_EQ(core.solverFallbacks(), 0u);
}

// The CPU-time budget is per solve: a budget of a second (a solve takes milliseconds) never acts
// over a whole run, however long the run's total (Ipopt's re-solve entry point kept one clock for
// all solves, and every solve after the first second fell back).
TEST(Nmpc, TimeBudgetAppliesToEachSolve) {
  ControllerParams p = nmpcParams();
  p.nmpc_time_budget = 1.0;
  NmpcController c(p);
  const TrajectoryPtr eight = makeEight(EightSpec{});
  ClosedLoopConfig cfg;
  cfg.initial = State{0.0, 0.8, 0.0, 0.0, 0.0};
  std::size_t n = 0;
  for (const auto& s : runClosedLoop(*eight, c, cfg).log) {
    EXPECT_FALSE(s.output.fallback) << s.t;
    ++n;
  }
  EXPECT_EQ(c.solverFallbacks(), 0u);
  RecordProperty("solves", std::to_string(n));
}
