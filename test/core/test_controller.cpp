// Exact tests of the linear-algebra controller against the equations of the paper.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <deque>
#include <map>
#include <random>
#include <string>

#include "pioneer_tracking/core/angles.hpp"
#include "pioneer_tracking/core/controller.hpp"
#include "pioneer_tracking/core/dynamic_model.hpp"
#include "pioneer_tracking/sim/closed_loop.hpp"

using namespace pioneer_tracking;

namespace {

// Controller parameters with limits so wide that they never act (for the exact tests).
ControllerParams unlimited() {
  ControllerParams p = ControllerParams::paperPreset();
  p.u_max = 2.2;
  p.omega_max = 500.0 * M_PI / 180.0;
  p.allow_reverse = true;
  return p;
}

struct RandomCase {
  State x;
  ReferencePair ref;
};

RandomCase randomCase(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> pos(-2.0, 2.0), ang(-M_PI, M_PI), vel(-0.3, 0.3),
      d(-scale, scale);
  RandomCase c;
  c.x = State{pos(rng), pos(rng), ang(rng), vel(rng), vel(rng)};
  c.ref.now = c.x.position() + Vec2(d(rng), d(rng));
  c.ref.next = c.ref.now + Vec2(d(rng), d(rng));
  return c;
}

}  // namespace

// (a) With k_psi = 0 and k_u = k_omega = 1, the velocities of eq. (15) put into the position
// rows of eq. (10) land exactly on the desired point (xd, yd) of (A13).
TEST(LinearAlgebraController, Eq15IntoEq10LandsOnDesiredPoint) {
  std::mt19937 rng(42);
  const ControllerParams p = unlimited();
  const double To = p.period, a = p.model.a;
  for (int i = 0; i < 1000; ++i) {
    LinearAlgebraController ctrl(p);
    const RandomCase c = randomCase(rng, 0.02);
    const ControllerOutput out = ctrl.step(c.x, c.ref);
    ASSERT_TRUE(out.valid);
    const double s = std::sin(c.x.psi), co = std::cos(c.x.psi);
    const double x1 = c.x.x + To * (out.u_d * co - a * out.omega_d * s);
    const double y1 = c.x.y + To * (out.u_d * s + a * out.omega_d * co);
    EXPECT_NEAR(x1, out.desired.x(), 1e-12);
    EXPECT_NEAR(y1, out.desired.y(), 1e-12);
    // (A13) itself
    EXPECT_NEAR(out.desired.x(), c.ref.next.x() - p.k_x * (c.ref.now.x() - c.x.x), 1e-15);
  }
}

// (b) Eq. (7) applied to the velocity rows of the Euler model (2) gives u(k+1) = ud and
// ω(k+1) = ωd exactly (perfect model).
// The limit-cycle guard watches the law on the trajectory: commands at the limits, swinging from
// side to side, with the reference within 0.1 m, trip it within its 5 s window; the same commands
// on the force field's modified point (an avoidance) do not.
TEST(LinearAlgebraController, LimitCycleGuardWatchesTheTrajectoryNotTheFieldsPoint) {
  for (const bool modified : {false, true}) {
    ControllerParams cp = ControllerParams::defaults();
    cp.estimate_latency = cp.estimate_response = false;
    cp.limit_cycle_guard = true;
    LinearAlgebraController c(cp);
    const State x{0.0, 0.0, 0.0, 0.0, 0.0};
    bool degraded = false;
    int saturated = 0;
    for (int k = 0; k < 60; ++k) {
      ReferencePair ref{Vec2(0.05, k % 2 ? 0.05 : -0.05), Vec2(0.08, k % 2 ? 0.05 : -0.05)};
      ref.modified = modified;
      const ControllerOutput out = c.step(x, ref);
      saturated += out.saturated_u || out.saturated_omega;
      degraded = degraded || out.degraded;
    }
    EXPECT_GT(saturated, 50) << "the test's commands must be at the limit";
    EXPECT_EQ(degraded, !modified) << (modified ? "modified point" : "trajectory");
  }
}

TEST(LinearAlgebraController, Eq7OnEulerRowsReachesDesiredVelocities) {
  std::mt19937 rng(7);
  for (const char* set : {"nominal", "laser", "loaded"}) {
    ControllerParams p = unlimited();
    p.model.theta = Theta::named(set);
    const DynamicModel model(p.model);
    for (int i = 0; i < 500; ++i) {
      LinearAlgebraController ctrl(p);
      const RandomCase c = randomCase(rng, 0.01);
      const ControllerOutput out = ctrl.step(c.x, c.ref);
      ASSERT_TRUE(out.valid);
      ASSERT_FALSE(out.saturated_u || out.saturated_omega);
      const State next = model.eulerStep(c.x, out.command, p.period);
      EXPECT_NEAR(next.u, out.u_d, 1e-12) << set;
      EXPECT_NEAR(next.omega, out.omega_d, 1e-12) << set;
    }
  }
}

// (kinematic_only sends eq. (15) itself: Eq15WithScaledGainsAndHeadingWeightByHand below.)

// (c) On a straight line, Euler plant, perfect model, the position error obeys
// e(k+2) − e(k+1) + k_u (1 − k_x) e(k) = 0: fit the recurrence to the simulated error sequence
// and compare its characteristic roots with those of z² − z + k_u (1 − k_x).
TEST(LinearAlgebraController, StraightLineErrorDecaysAtPredictedRoots) {
  for (double kx : {0.5, 0.9}) {
    ControllerParams p = unlimited();
    p.k_x = p.k_y = kx;
    LinearAlgebraController ctrl(p);
    const DynamicModel plant(p.model);
    const double v = 0.2, To = p.period;
    // Robot on the line, 5 cm behind the reference, at rest.
    State x{-0.05, 0.0, 0.0, 0.0, 0.0};
    std::vector<double> e;
    for (int k = 0; k < 40; ++k) {
      const double t = k * To;
      const ReferencePair ref{Vec2(v * t, 0.0), Vec2(v * (t + To), 0.0)};
      e.push_back(ref.now.x() - x.x);
      const ControllerOutput out = ctrl.step(x, ref);
      ASSERT_FALSE(out.saturated_u);
      EXPECT_NEAR(out.command.omega, 0.0, 1e-15);
      x = plant.eulerStep(x, out.command, To);
    }
    // The recurrence itself holds to rounding.
    const double c = p.k_u * (1.0 - kx);
    for (size_t k = 0; k + 2 < e.size(); ++k) {
      EXPECT_NEAR(e[k + 2] - e[k + 1] + c * e[k], 0.0, 1e-12) << "k_x " << kx << " k " << k;
    }
    // Least-squares fit of e(k+2) = p1 e(k+1) + p0 e(k) over the first 20 samples.
    double s11 = 0, s10 = 0, s00 = 0, r1 = 0, r0 = 0;
    for (size_t k = 0; k + 2 < 22; ++k) {
      s11 += e[k + 1] * e[k + 1];
      s10 += e[k + 1] * e[k];
      s00 += e[k] * e[k];
      r1 += e[k + 2] * e[k + 1];
      r0 += e[k + 2] * e[k];
    }
    const double det = s11 * s00 - s10 * s10;
    const double p1 = (r1 * s00 - r0 * s10) / det;
    const double p0 = (s11 * r0 - s10 * r1) / det;
    // Roots of z² − p1 z − p0 against the roots of z² − z + c.
    auto roots = [](double b, double cc) {  // z² + b z + cc
      const std::complex<double> disc = std::sqrt(std::complex<double>(b * b - 4.0 * cc, 0.0));
      return std::pair<std::complex<double>, std::complex<double>>((-b + disc) / 2.0,
                                                                   (-b - disc) / 2.0);
    };
    const auto fit = roots(-p1, -p0);
    const auto expect = roots(-1.0, c);
    EXPECT_NEAR(std::abs(fit.first - expect.first), 0.0, 1e-3) << "k_x " << kx;
    EXPECT_NEAR(std::abs(fit.second - expect.second), 0.0, 1e-3) << "k_x " << kx;
    // The dominant decay rate: 0.887 for k_x = 0.9, 0.707 for k_x = 0.5.
    const double rate = std::max(std::abs(expect.first), std::abs(expect.second));
    EXPECT_NEAR(rate, kx == 0.9 ? 0.8873 : std::sqrt(0.5), 1e-3);
    if (kx == 0.9) {  // real roots: the error ratio settles on the dominant root
      EXPECT_NEAR(e[30] / e[29], rate, 1e-3);
    }
  }
}

// k_x = 0 puts the roots on the unit circle: the error does not decay (a reason why the paper's
// range 0 < k_x < 1 is not enough on its own, and why k_x = 0 is rejected).
TEST(LinearAlgebraController, KxZeroIsRejected) {
  ControllerParams p = unlimited();
  p.k_x = 0.0;
  EXPECT_THROW(LinearAlgebraController{p}, InvalidParameter);
}

// Limits (A2) are never exceeded, whatever the input; no reversing unless allowed.
TEST(LinearAlgebraController, LimitsNeverExceeded) {
  std::mt19937 rng(3);
  for (bool reverse : {false, true}) {
    ControllerParams p = ControllerParams::paperPreset();
    p.allow_reverse = reverse;
    LinearAlgebraController ctrl(p);
    int saturated = 0;
    for (int i = 0; i < 20000; ++i) {
      RandomCase c = randomCase(rng, 5.0);
      std::uniform_real_distribution<double> big(-3.0, 3.0);
      c.x.u = big(rng);
      c.x.omega = big(rng);
      const ControllerOutput out = ctrl.step(c.x, c.ref);
      ASSERT_TRUE(out.valid);
      ASSERT_TRUE(out.command.isFinite());
      EXPECT_LE(out.command.u, p.u_max);
      EXPECT_GE(out.command.u, reverse ? -p.u_max : 0.0);
      EXPECT_LE(std::abs(out.command.omega), p.omega_max);
      saturated += out.saturated_u || out.saturated_omega;
    }
    EXPECT_GT(saturated, 1000);  // the limits were really exercised
  }
}

// Non-finite input: zero command, invalid, and the controller's memory is not poisoned.
TEST(LinearAlgebraController, NonFiniteInputGivesZeroCommand) {
  LinearAlgebraController ctrl(ControllerParams::paperPreset());
  const ReferencePair ref{Vec2(0.1, 0.0), Vec2(0.14, 0.0)};
  for (double bad : {NAN, INFINITY, -INFINITY}) {
    for (int field = 0; field < 5; ++field) {
      State x{0.0, 0.0, 0.0, 0.1, 0.0};
      double* f[] = {&x.x, &x.y, &x.psi, &x.u, &x.omega};
      *f[field] = bad;
      const ControllerOutput out = ctrl.step(x, ref);
      EXPECT_FALSE(out.valid);
      EXPECT_EQ(out.command.u, 0.0);
      EXPECT_EQ(out.command.omega, 0.0);
    }
    const ControllerOutput o2 = ctrl.step(State{}, ReferencePair{Vec2(bad, 0.0), Vec2(0.0, 0.0)});
    EXPECT_FALSE(o2.valid);
  }
  // After the bad input, a good step behaves exactly as on a fresh controller.
  LinearAlgebraController fresh(ControllerParams::paperPreset());
  const State good{0.0, 0.0, 0.2, 0.1, 0.0};
  const ControllerOutput a = ctrl.step(good, ref);
  const ControllerOutput b = fresh.step(good, ref);
  EXPECT_EQ(a.command.u, b.command.u);
  EXPECT_EQ(a.command.omega, b.command.omega);
}

// A heading that jumps from +π to −π between two samples (odometry wraps) gives no 2π jump in
// ω: the whole closed loop is identical whether the measured heading is wrapped or not.
TEST(LinearAlgebraController, HeadingWrapGivesNoOmegaJump) {
  ControllerParams p = ControllerParams::paperPreset();
  p.k_psi = 0.5;  // exercise the wrapped term of (A14)
  LinearAlgebraController wrapped(p), unwrapped(p);
  const DynamicModel plant(p.model);
  CircleSpec cs;
  cs.phase = M_PI / 2.0;  // start at (0, r), heading −π... crosses ±π during the lap
  cs.duration = 20.0;
  const TrajectoryPtr traj = makeCircle(cs);
  State x{0.0, cs.radius, M_PI, 0.0, 0.0};
  int crossings = 0;
  double prev_wrapped = wrapToPi(x.psi);
  for (int k = 0; k < 200; ++k) {
    const double t = k * p.period;
    State xw = x;
    xw.psi = wrapToPi(x.psi);
    if (std::abs(xw.psi - prev_wrapped) > M_PI) ++crossings;
    prev_wrapped = xw.psi;
    const ControllerOutput ow = wrapped.step(xw, *traj, t);
    const ControllerOutput ou = unwrapped.step(x, *traj, t);
    ASSERT_TRUE(ow.valid && ou.valid);
    EXPECT_NEAR(ow.command.omega, ou.command.omega, 1e-9) << "k " << k;
    EXPECT_NEAR(ow.command.u, ou.command.u, 1e-9) << "k " << k;
    x = plant.rk4Step(x, ou.command, p.period, 10);
  }
  EXPECT_GE(crossings, 1);  // the wrapped heading really jumped
}

// Δψ is not wrapped: a lateral error larger than π·a still turns the robot toward the path.
TEST(LinearAlgebraController, DeltaPsiNotWrapped) {
  ControllerParams p = unlimited();
  LinearAlgebraController ctrl(p);
  const State x{0.0, 0.0, 0.0, 0.0, 0.0};
  // Reference 1 m to the left (π·a ≈ 0.63 m): Δψ = 1/0.2·(1 − k_y)… > π when unwrapped.
  const ControllerOutput out = ctrl.step(x, ReferencePair{Vec2(0.0, 8.0), Vec2(0.0, 8.0)});
  ASSERT_TRUE(out.valid);
  EXPECT_GT(out.delta_psi, M_PI);  // a wrapped Δψ would be negative here
  EXPECT_GT(out.omega_d, 0.0);     // turn left, toward the reference
  EXPECT_GT(out.command.omega, 0.0);
}

// ψez(k) is remembered from the previous step and forgotten by reset().
TEST(LinearAlgebraController, ResetForgetsPsiEz) {
  ControllerParams p = unlimited();
  p.k_psi = 0.5;
  LinearAlgebraController ctrl(p), fresh(p);
  const State x{0.0, 0.0, 0.0, 0.1, 0.0};
  const ReferencePair ref{Vec2(0.02, 0.03), Vec2(0.06, 0.05)};
  const ControllerOutput first = ctrl.step(x, ref);
  const ControllerOutput second = ctrl.step(x, ref);
  EXPECT_NE(first.psi_d, second.psi_d);  // ψez(k) now differs from ψ_k
  EXPECT_NEAR(second.psi_d, second.psi_ez - p.k_psi * wrapToPi(first.psi_ez - x.psi), 1e-15);
  ctrl.reset();
  EXPECT_EQ(ctrl.step(x, ref).psi_d, fresh.step(x, ref).psi_d);
}

// On the eight with the loaded plant (controller keeps the nominal θ), dynamic compensation
// tracks better than the kinematic-only baseline: ≈ 26 mm vs ≈ 74 mm once the
// start-up is over; measured here over t ≥ 10 s, and over the whole run after reaching.
TEST(LinearAlgebraController, DynamicBeatsKinematicOnLoadedEight) {
  const TrajectoryPtr eight = makeEight(EightSpec{});
  ClosedLoopConfig cfg;
  cfg.plant.theta = Theta::loaded();
  cfg.initial = State{0.5, 0.0, 0.0, 0.0, 0.0};
  ControllerParams dyn = ControllerParams::paperPreset();
  ControllerParams kin = dyn;
  kin.kinematic_only = true;
  LinearAlgebraController cd(dyn), ck(kin);
  const ClosedLoopResult rd = runClosedLoop(*eight, cd, cfg);
  const ClosedLoopResult rk = runClosedLoop(*eight, ck, cfg);
  ASSERT_TRUE(rd.summary.reached);
  ASSERT_TRUE(rk.summary.reached);
  EXPECT_LT(rd.summary.max_error, rk.summary.max_error);
  EXPECT_LT(rd.summary.rms_error, rk.summary.rms_error);
  auto steadyMax = [](const ClosedLoopResult& r) {
    double m = 0.0;
    for (const auto& s : r.log) {
      if (s.t >= 10.0) m = std::max(m, s.error);
    }
    return m;
  };
  const double sd = steadyMax(rd), sk = steadyMax(rk);
  EXPECT_LT(sd, 0.5 * sk);  // clearly, not marginally, better
  RecordProperty("dynamic_max_error_after_10s_mm", std::to_string(sd * 1000.0));
  RecordProperty("kinematic_max_error_after_10s_mm", std::to_string(sk * 1000.0));
}

// ---------------------------------------------------------------------------------------------
// Latency compensation (beyond the paper): the Smith predictor of LinearAlgebraController.

namespace {
// The paper's circle under the controller's own model as the plant, with `plant_latency` whole
// samples of actuation latency; returns the max error after 20 s.
double circleWithLatency(int plant_latency, double compensate, State* predicted_vs_true = nullptr) {
  ControllerParams cp = ControllerParams::paperPreset();
  cp.latency = compensate;
  LinearAlgebraController c(cp);
  const DynamicModel plant(cp.model);
  CircleSpec cs;
  cs.duration = 60.0;
  const TrajectoryPtr traj = makeCircle(cs);
  State x{0.1, -0.05, 0.3, 0.0, 0.0};
  std::deque<Command> queue(static_cast<std::size_t>(plant_latency), Command{});
  double worst = 0.0, worst_prediction = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double t = 0.1 * k;
    if (t > 20.0) worst = std::max(worst, (traj->position(t) - x.position()).norm());
    const ControllerOutput o = c.step(x, *traj, t);
    queue.push_back(o.command);
    // The true state `plant_latency` samples ahead, under the commands already in the queue.
    State ahead = x;
    for (const Command& q : queue) {
      if (&q == &queue.back()) break;
      ahead = plant.rk4Step(ahead, q, 0.1, 10);
    }
    if (plant_latency > 0 && std::abs(compensate - 0.1 * plant_latency) < 1e-12) {
      worst_prediction =
          std::max(worst_prediction, (o.predicted.position() - ahead.position()).norm());
    }
    x = plant.rk4Step(x, queue.front(), 0.1, 10);
    queue.pop_front();
  }
  if (predicted_vs_true) predicted_vs_true->x = worst_prediction;
  return worst;
}
}  // namespace

TEST(LatencyCompensation, PredictorReproducesThePlantExactly) {
  for (int n = 1; n <= 3; ++n) {
    State err;
    circleWithLatency(n, 0.1 * n, &err);
    EXPECT_LT(err.x, 1e-12) << n << " samples";
  }
}

TEST(LatencyCompensation, RestoresTheTrackingOfNoLatency) {
  const double none = circleWithLatency(0, 0.0);
  for (int n = 2; n <= 3; ++n) {
    const double uncompensated = circleWithLatency(n, 0.0);
    const double compensated = circleWithLatency(n, 0.1 * n);
    EXPECT_GT(uncompensated, none + 0.001) << n;  // the latency hurts …
    EXPECT_NEAR(compensated, none, 1e-6) << n;    // … and the predictor undoes it exactly
  }
  // Off by default: the paper's law.
  EXPECT_EQ(ControllerParams::paperPreset().latency, 0.0);
  EXPECT_EQ(ControllerParams::defaults().latency, 0.0);
}

TEST(LatencyCompensation, SentCommandReplacesTheLast) {
  ControllerParams cp = ControllerParams::paperPreset();
  cp.latency = 0.1;
  LinearAlgebraController c(cp);
  const State x{0.0, 0.0, 0.0, 0.0, 0.0};
  c.step(x, ReferencePair{Vec2(0.05, 0.0), Vec2(0.1, 0.0)});
  // The caller stopped the robot instead: the prediction must be the model under zero.
  c.sent(Command{});
  const State p = c.predict(x);
  EXPECT_NEAR(p.x, 0.0, 1e-12);
  EXPECT_NEAR(p.u, 0.0, 1e-12);
}

// ---------------------------------------------------------------------------------------------
// Online θ inside the controller (adaptive): on a plant heavier than its model, the estimate is
// trusted after a while and the law uses it, and the tracking improves on the plain law.

namespace {
double eightRms(bool adaptive, bool* trusted = nullptr) {
  ControllerParams cp = ControllerParams::paperPreset();
  cp.adaptive = adaptive;
  LinearAlgebraController c(cp);
  const DynamicModel plant(ModelParams{Theta::loaded(), 0.2});
  EightSpec es;
  es.duration = 120.0;
  const TrajectoryPtr eight = makeEight(es);
  State x{0.5, 0.0, 0.0, 0.0, 0.0};
  double sq = 0.0;
  int n = 0;
  for (int k = 0; k < 1200; ++k) {
    const double t = 0.1 * k;
    if (t > 60.0) {
      sq += (eight->position(t) - x.position()).squaredNorm();
      ++n;
    }
    x = plant.rk4Step(x, c.step(x, *eight, t).command, 0.1, 10);
  }
  if (trusted) *trusted = c.thetaEstimate() && c.thetaEstimate()->trusted;
  return std::sqrt(sq / n);
}
}  // namespace

TEST(AdaptiveController, UsesTheIdentifiedThetaAndTracksBetter) {
  bool trusted = false;
  const double adaptive = eightRms(true, &trusted);
  const double plain = eightRms(false);
  EXPECT_TRUE(trusted);
  EXPECT_LT(adaptive, plain);
  RecordProperty("rms_plain_mm", std::to_string(1000 * plain));
  RecordProperty("rms_adaptive_mm", std::to_string(1000 * adaptive));
  // Off: no identifier at all.
  EXPECT_FALSE(LinearAlgebraController(ControllerParams::paperPreset()).thetaEstimate());
}

// ---------------------------------------------------------------------------------------------
// Eq. (15) as printed with gains that the exact tests above leave at their neutral values:
// k_u, k_omega < 1 and k_psi > 0, two steps (the second uses the psi_ez stored by the first),
// against values computed by hand (a = 0.2 m, To = 0.1 s):
//   step 1: x = (0, 0, 0.1), ref (0.02, 0.01) -> (0.06, 0.015), k_x 0.6, k_y 0.7:
//           xd = 0.06 - 0.6 (0.02 - 0) = 0.048, yd = 0.015 - 0.7 (0.01 - 0) = 0.008;
//           psi_ez = 0.1 + (-0.048 sin 0.1 + 0.008 cos 0.1)/0.2 = 0.115840146615882, psi_ez(k) =
//           psi_0, so psi_d = psi_ez; ud = 0.8 (0.048 cos 0.1 + 0.008 sin 0.1)/0.1 =
//           0.388470938132159; wd = 0.7 (-0.2*0.048 sin 0.1 + 0.2*0.008 cos 0.1 + 0.015840146...)
//           / (0.1 * 1.04) = 0.110881026311176.
//   step 2: x = (0.03, 0.004, 0.12), ref (0.065, 0.02) -> (0.1, 0.03): xd = 0.079, yd = 0.0188,
//           psi_ez = 0.164138348267401, psi_d = psi_ez - 0.5 (0.115840146615882 - 0.12) =
//           0.16621827495946, ud = 0.403354910597724, wd = 0.322967944452971.
TEST(LinearAlgebraController, Eq15WithScaledGainsAndHeadingWeightByHand) {
  ControllerParams p = unlimited();
  p.k_x = 0.6;
  p.k_y = 0.7;
  p.k_psi = 0.5;
  p.k_u = 0.8;
  p.k_omega = 0.7;
  p.kinematic_only = true;  // the kinematic solution itself is the command
  LinearAlgebraController ctrl(p);
  const ControllerOutput o1 = ctrl.step(State{0.0, 0.0, 0.1, 0.1, 0.05},
                                        ReferencePair{Vec2(0.02, 0.01), Vec2(0.06, 0.015)});
  ASSERT_TRUE(o1.valid);
  EXPECT_NEAR(o1.desired.x(), 0.048, 1e-15);
  EXPECT_NEAR(o1.desired.y(), 0.008, 1e-15);
  EXPECT_NEAR(o1.psi_ez, 0.115840146615882, 1e-13);
  EXPECT_NEAR(o1.psi_d, 0.115840146615882, 1e-13);
  EXPECT_NEAR(o1.u_d, 0.388470938132159, 1e-13);
  EXPECT_NEAR(o1.omega_d, 0.110881026311176, 1e-13);
  const ControllerOutput o2 = ctrl.step(State{0.03, 0.004, 0.12, 0.2, 0.1},
                                        ReferencePair{Vec2(0.065, 0.02), Vec2(0.1, 0.03)});
  ASSERT_TRUE(o2.valid);
  EXPECT_NEAR(o2.desired.x(), 0.079, 1e-15);
  EXPECT_NEAR(o2.desired.y(), 0.0188, 1e-15);
  EXPECT_NEAR(o2.psi_ez, 0.164138348267401, 1e-13);
  EXPECT_NEAR(o2.psi_d, 0.16621827495946, 1e-13);
  EXPECT_NEAR(o2.u_d, 0.403354910597724, 1e-13);
  EXPECT_NEAR(o2.omega_d, 0.322967944452971, 1e-13);
  EXPECT_DOUBLE_EQ(o2.command.u, o2.u_d);  // kinematic_only sends eq. (15) itself
  EXPECT_DOUBLE_EQ(o2.command.omega, o2.omega_d);
}

namespace {
// The paper's circle (r 0.6 m, 0.4 m/s) under the controller's own model as the plant (RK4),
// started on the reference at the reference's velocity; the mean error over t in [40, 60] s and
// the max error over [20, 55] s (the reference stops dead at 60 s: no law follows that exactly).
struct CircleSteady {
  double mean_late = 0.0, max_after_10 = 0.0;
};
CircleSteady idealCircle(const ControllerParams& cp) {
  CircleSpec cs;
  cs.duration = 60.0;
  const TrajectoryPtr traj = makeCircle(cs);
  LinearAlgebraController c(cp);
  ClosedLoopConfig cfg;
  cfg.plant = cp.model;
  const Vec2 p0 = traj->sample(0.0).p, v0 = traj->sample(0.0).v;
  cfg.initial = State{p0.x(), p0.y(), std::atan2(v0.y(), v0.x()), v0.norm(), cs.angular_rate};
  const ClosedLoopResult r = runClosedLoop(*traj, c, cfg);
  CircleSteady out;
  int n = 0;
  for (const auto& s : r.log) {
    if (s.t >= 20.0 && s.t <= 55.0) out.max_after_10 = std::max(out.max_after_10, s.error);
    if (s.t >= 40.0) {
      out.mean_late += s.error;
      ++n;
    }
  }
  out.mean_late /= std::max(1, n);
  return out;
}
}  // namespace

// The paper's law on a circle has a steady error from the arc, not from its one-sample delay
// (at constant velocity that delay does nothing). Independent closed form: in steady state the
// error e (complex, in the frame turning with the reference) satisfies
//   e^{iΩTo} e = e + Δ − M (Δ + (1 − k_x) e),  M = sinc(φ) e^{iφ}, φ = Ω To / 2,
// because the point moves along an arc: by the intended step rotated by φ and shortened by
// sinc(φ); |Δ| = 2 r sin(φ) is the reference's chord. So |e| = |(1 − M) Δ| / |e^{iΩTo} − 1 +
// (1 − k_x) M| — ≈ u ω To² / (2 (1 − k_x)) to first order (13 mm at k_x = 0.9; the exact 11.1).
TEST(LinearAlgebraController, PaperCircleSteadyErrorIsTheArcBias) {
  for (double kx : {0.5, 0.7, 0.9}) {
    ControllerParams cp = ControllerParams::paperPreset();
    cp.k_x = cp.k_y = kx;
    const CircleSteady got = idealCircle(cp);
    const CircleSpec cs;
    const double W = cs.angular_rate, To = cp.period, phi = W * To / 2.0;
    using C = std::complex<double>;
    const C M = std::sin(phi) / phi * std::exp(C(0.0, phi));
    const double chord = 2.0 * cs.radius * std::sin(phi);
    const double expected =
        std::abs((1.0 - M) * chord) / std::abs(std::exp(C(0.0, W * To)) - 1.0 + (1.0 - kx) * M);
    EXPECT_NEAR(got.mean_late, expected, 0.02 * expected) << "k_x " << kx;
    RecordProperty("kx" + std::to_string(kx) + "_steady_mm", std::to_string(got.mean_late * 1e3));
  }
}

// The default law (arc, predicted step, exact inverse) on the same ideal circle: below 0.1 mm
// (the paper's law: 11 mm), and each fix alone removes what it targets.
TEST(LinearAlgebraController, DefaultLawIdealCircleBelowATenthOfAMillimetre) {
  const CircleSteady def = idealCircle(ControllerParams::defaults());
  EXPECT_LT(def.max_after_10, 1e-4);
  RecordProperty("default_max_after_10s_um", std::to_string(def.max_after_10 * 1e6));
  // mid_heading alone removes the arc bias: the paper's gains, below 1 mm instead of 11.
  ControllerParams arc = ControllerParams::paperPreset();
  arc.allow_reverse = false;
  arc.mid_heading = true;
  EXPECT_LT(idealCircle(arc).mean_late, 1e-3);
}

// exactCompensation reaches the desired velocities on the plant (RK4, the controller's own model)
// at the next sample; eq. (7), Euler's inverse, reaches only part of a velocity step.
TEST(LinearAlgebraController, ExactInverseReachesTheStepEq7DoesNot) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> v(-0.4, 0.4), w(-0.8, 0.8);
  std::map<std::string, double> eq7_fraction;
  for (const char* set : {"nominal", "laser", "loaded"}) {
    ModelParams mp;
    mp.theta = Theta::named(set);
    const DynamicModel model(mp);
    double worst_exact = 0.0, eq7_fraction_max = 0.0;
    for (int i = 0; i < 300; ++i) {
      const State x{0.0, 0.0, 0.0, v(rng), w(rng)};
      const double ud = x.u + 0.1, wd = x.omega + 0.2;  // a step in both
      const State e = model.rk4Step(x, exactCompensation(mp.theta, 0.1, ud, wd, x), 0.1, 10);
      worst_exact = std::max({worst_exact, std::abs(e.u - ud), std::abs(e.omega - wd)});
      const State p = model.rk4Step(x, dynamicCompensation(mp.theta, 0.1, ud, wd, x), 0.1, 10);
      eq7_fraction_max = std::max(eq7_fraction_max, (p.u - x.u) / 0.1);
    }
    // With the correction pass the remainder is far below 0.1 mm/s (without it: 0.2 mm/s, loaded).
    EXPECT_LT(worst_exact, 1e-5) << set << " " << worst_exact;
    eq7_fraction[set] = eq7_fraction_max;
  }
  // Euler's inverse on the exact solution reaches θ1/(θ4 To) (1 − e^(−θ4 To/θ1)) of the step:
  // 0.82 for the nominal θ (time constant 0.24 s), 0.92 for the loaded one (0.56 s).
  for (const auto& [set, frac] : eq7_fraction) {
    const Theta th = Theta::named(set);
    const double z = th.theta4 * 0.1 / th.theta1;
    EXPECT_NEAR(frac, (1.0 - std::exp(-z)) / z, 0.01) << set;
  }
  EXPECT_LT(eq7_fraction["nominal"], 0.85);
}

// predict_step removes the law's one-sample lag: on a straight line from a lateral offset the
// error then shrinks without changing sign and settles; the paper's law (the roots of
// z² − z + (1 − k_x), complex for k_x < 0.75) overshoots the line and rings. (On the Euler model
// the decay would be exactly k_x per sample; on the continuous plant the velocity's transient
// within a period makes it ≈ 0.6 at k_x = 0.5.)
TEST(LinearAlgebraController, PredictedStepDecaysAtKxWithoutOvershoot) {
  for (double kx : {0.3, 0.5}) {
    ControllerParams p = unlimited();
    p.k_x = p.k_y = kx;
    p.exact_inverse = p.predict_step = true;
    ControllerParams paper = p;
    paper.predict_step = paper.exact_inverse = false;
    LineSpec ls;
    ls.start = Vec2(0.0, 0.0);
    ls.end = Vec2(20.0, 0.0);
    ls.speed = 0.3;
    const TrajectoryPtr line = makeLine(ls);
    auto lateral = [&](const ControllerParams& cp) {
      LinearAlgebraController c(cp);
      const DynamicModel plant(cp.model);
      State x{0.0, 0.02, 0.0, 0.3, 0.0};  // 2 cm beside the line, at the reference's speed
      std::vector<double> ys;
      for (int k = 0; k < 40; ++k) {
        ys.push_back(x.y);
        x = plant.rk4Step(x, c.step(x, *line, 0.1 * k).command, 0.1, 10);
      }
      return ys;
    };
    const std::vector<double> ours = lateral(p), theirs = lateral(paper);
    double min_ours = 1.0, min_theirs = 1.0, late_ours = 0.0, late_theirs = 0.0;
    for (std::size_t k = 0; k < ours.size(); ++k) {
      min_ours = std::min(min_ours, ours[k]);
      min_theirs = std::min(min_theirs, theirs[k]);
      if (k >= 15 && k <= 20) {
        late_ours = std::max(late_ours, std::abs(ours[k]));
        late_theirs = std::max(late_theirs, std::abs(theirs[k]));
      }
    }
    EXPECT_GT(min_ours, -1e-4) << "k_x " << kx;    // no overshoot beyond 0.1 mm
    EXPECT_LT(min_theirs, -1e-3) << "k_x " << kx;  // the paper's law overshoots by > 1 mm
    // Settled within 0.05 mm of the line (0.25 % of the offset) from 1.5 s on; the paper's law
    // is still ringing then.
    EXPECT_LT(late_ours, 5e-5) << "k_x " << kx;
    EXPECT_GT(late_theirs, 5e-5) << "k_x " << kx;
  }
}

// ---------------------------------------------------------------------------------------------
// estimate_offset: the steady-state offset of each velocity row's response.

namespace {
// The paper's circle on the controller's own model with eq. (3)'s δ = (δu, δω) added (a plant
// the scales of θ1, θ2 cannot express); returns the max error over the last 20 s of 60 and the
// law's δ at the end.
double circleWithDelta(bool estimate_offset, const Disturbance& delta, Disturbance* in_use) {
  ControllerParams cp = ControllerParams::defaults();
  cp.estimate_offset = estimate_offset;
  LinearAlgebraController c(cp);
  const DynamicModel plant(cp.model);
  CircleSpec cs;
  cs.duration = 60.0;
  const TrajectoryPtr traj = makeCircle(cs);
  State x{0.1, -0.05, 0.3, 0.0, 0.0};
  double worst = 0.0;
  for (int k = 0; k < 600; ++k) {
    const double t = 0.1 * k;
    if (t > 40.0) worst = std::max(worst, (traj->position(t) - x.position()).norm());
    const ControllerOutput o = c.step(x, *traj, t);
    x = plant.rk4Step(x, o.command, 0.1, 10, delta);
  }
  if (in_use) {  // the δ compensated at the robot's velocities (offset_slope: plus the slopes)
    *in_use = c.disturbance();
    in_use->du += c.offsetSlope().x() * x.u;
    in_use->domega += c.offsetSlope().y() * x.omega;
  }
  return worst;
}
}  // namespace

// A constant δ on both velocity rows is an offset of their one-period response of To φ(z) δ: the
// law's estimate must come out as the δ put into the plant (an independent value), and
// compensating it must take the circle's steady error from the offset's to below a millimetre.
TEST(ResponseOffset, EstimatesAConstantDeltaAndRemovesItsError) {
  const Disturbance delta{0.0, 0.0, 0.05, -0.1};  // [m/s², rad/s²]
  Disturbance est;
  const double with = circleWithDelta(true, delta, &est);
  const double without = circleWithDelta(false, delta, nullptr);
  EXPECT_NEAR(est.du, delta.du, 0.05 * std::abs(delta.du));
  EXPECT_NEAR(est.domega, delta.domega, 0.05 * std::abs(delta.domega));
  EXPECT_LT(with, 1e-3);
  EXPECT_GT(without, 3e-3);  // the δ is worth millimetres without the option
  RecordProperty("with_offset_mm", std::to_string(with * 1e3));
  RecordProperty("without_offset_mm", std::to_string(without * 1e3));
  RecordProperty("estimated_du", std::to_string(est.du));
  RecordProperty("estimated_domega", std::to_string(est.domega));
}

// Without δ the offset stays at zero (nothing to compensate on the model's own plant), and the
// paper preset never estimates it.
TEST(ResponseOffset, ZeroOnTheModelsOwnPlantAndOffInThePaperPreset) {
  Disturbance est;
  circleWithDelta(true, Disturbance{}, &est);
  EXPECT_NEAR(est.du, 0.0, 1e-3);
  EXPECT_NEAR(est.domega, 0.0, 1e-3);
  EXPECT_FALSE(ControllerParams::paperPreset().estimate_offset);
  EXPECT_TRUE(ControllerParams::defaults().estimate_offset);
}

// offset_slope: a robot whose angular velocity settles elsewhere than θ says — θ6 of the plant
// 1.0 against the model's 1.09, as the driver robot turns at ωc where θ6 says ωc/1.09 — has an
// offset linear in ω, δω = −(θ6' − θ6) ω / θ2: the slope the law estimates on two eights (ω
// sweeps both ways) must be that closed form (and the u row's zero), and compensating it must
// track the second eight better (RMS) than the offset alone.
TEST(ResponseOffset, SlopeIsTheClosedFormOfAGainError) {
  EightSpec es;
  es.duration *= 2.0;
  const TrajectoryPtr eight = makeEight(es);
  auto run = [&](bool slope, Vec2* estimate) {
    ControllerParams cp = ControllerParams::defaults();
    cp.offset_slope = slope;
    LinearAlgebraController c(cp);
    ModelParams plant_params = cp.model;
    plant_params.theta.theta6 = 1.0;
    const DynamicModel plant(plant_params);
    State x{0.5, 0.0, 0.0, 0.0, 0.0};
    double sq = 0.0;
    int n = 0;
    Vec2 scale = Vec2::Ones();
    for (int k = 0; k < 600; ++k) {
      const double t = 0.1 * k;
      if (t > 34.0) {
        sq += (eight->position(t) - x.position()).squaredNorm();
        ++n;
      }
      const ControllerOutput o = c.step(x, *eight, t);
      scale = o.response_scale;
      x = plant.rk4Step(x, o.command, 0.1, 10);
    }
    EXPECT_EQ(scale, Vec2(1.0, 1.0));  // the scales are not what is wrong
    if (estimate) *estimate = c.offsetSlope();
    return std::sqrt(sq / n);  // the RMS error over the second eight
  };
  const double expected = -(1.0 - Theta::nominal().theta6) / Theta::nominal().theta2;
  Vec2 est;
  const double with = run(true, &est), without = run(false, nullptr);
  EXPECT_NEAR(est.y(), expected, 0.05 * std::abs(expected));
  EXPECT_NEAR(est.x(), 0.0, 0.05 * std::abs(expected));
  EXPECT_LT(with, without);
  RecordProperty("slope_u", std::to_string(est.x()));
  RecordProperty("slope_omega", std::to_string(est.y()));
  RecordProperty("with_slope_rms_mm", std::to_string(with * 1e3));
  RecordProperty("without_slope_rms_mm", std::to_string(without * 1e3));
}
