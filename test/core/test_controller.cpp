// Exact tests of the linear-algebra controller against the equations of the paper.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <deque>
#include <random>

#include "pioneer_tracking/core/angles.hpp"
#include "pioneer_tracking/core/closed_loop.hpp"
#include "pioneer_tracking/core/controller.hpp"
#include "pioneer_tracking/core/dynamic_model.hpp"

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

// The kinematic-only mode sends eq. (15) directly.
TEST(LinearAlgebraController, KinematicOnlySendsDesiredVelocities) {
  ControllerParams p = unlimited();
  p.kinematic_only = true;
  LinearAlgebraController ctrl(p);
  const State x{0.0, 0.0, 0.3, 0.2, 0.1};
  const ControllerOutput out = ctrl.step(x, ReferencePair{Vec2(0.01, 0.02), Vec2(0.05, 0.04)});
  ASSERT_TRUE(out.valid);
  EXPECT_DOUBLE_EQ(out.command.u, out.u_d);
  EXPECT_DOUBLE_EQ(out.command.omega, out.omega_d);
}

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
    // The dominant decay rate: 0.887 for k_x = 0.9, 0.707 for k_x = 0.5 (algorithm.md).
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
// tracks better than the kinematic-only baseline. algorithm.md: ≈ 26 mm vs ≈ 74 mm once the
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
