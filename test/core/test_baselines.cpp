// The tracking baselines (baselines.hpp): Kanayama et al. (1990) with and without eq. (7), and
// pure pursuit (Coulter 1992), behind the TrackingController interface; the factory; the
// `method` parameter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "pioneer_tracking/core/angles.hpp"
#include "pioneer_tracking/core/baselines.hpp"
#include "pioneer_tracking/sim/closed_loop.hpp"

using namespace pioneer_tracking;

namespace {

ControllerParams withMethod(TrackingMethod m) {
  ControllerParams p = ControllerParams::defaults();
  p.method = m;
  return p;
}

ControllerParams kanayamaHand() {
  ControllerParams p = withMethod(TrackingMethod::kKanayama);
  p.model.a = 0.2;
  p.kanayama_k_x = 2.0;
  p.kanayama_k_y = 16.0;
  p.kanayama_k_theta = 8.0;
  return p;
}

const TrackingMethod kBaselines[] = {TrackingMethod::kKanayama, TrackingMethod::kKanayamaDynamic,
                                     TrackingMethod::kPurePursuit};

// The error over the last `tail` seconds of the run and at its start.
struct Convergence {
  double start = 0.0, tail_max = 0.0;
};
Convergence converge(const Trajectory& tr, TrackingMethod m, const State& x0, double tail) {
  const auto c = makeController(withMethod(m));
  ClosedLoopConfig cfg;
  cfg.initial = x0;
  const ClosedLoopResult r = runClosedLoop(tr, *c, cfg);
  Convergence out;
  out.start = r.log.front().error;
  const double t_end = tr.duration();
  for (const auto& s : r.log)
    if (s.t >= t_end - tail && s.t <= t_end) out.tail_max = std::max(out.tail_max, s.error);
  return out;
}

}  // namespace

// Values computed by hand (independently of the code) from Kanayama's law with the axle
// reference of baselines.hpp: a = 0.2 m, K_x = 2, K_y = 16, K_θ = 8.
TEST(Kanayama, HandComputedValues) {
  const KanayamaController c(kanayamaHand());
  {
    // Robot at the origin heading +x; the reference point 5 cm to the left moving at 0.4 m/s
    // along +x, ψ_r = 0: e = (0, 0.05, 0), v = v_r = 0.4, ω = v_r K_y e_y = 0.4·16·0.05 = 0.32.
    const ControllerOutput o = c.law(State{}, Vec2(0.0, 0.05), Vec2(0.4, 0.0), 0.0);
    ASSERT_TRUE(o.valid);
    EXPECT_NEAR(o.u_d, 0.4, 1e-12);
    EXPECT_NEAR(o.omega_d, 0.32, 1e-12);
    EXPECT_NEAR(o.command.u, 0.4, 1e-12);
    EXPECT_NEAR(o.command.omega, 0.32, 1e-12);
  }
  {
    const ControllerOutput o =
        c.law(State{1.0, 0.5, 0.3, 0.2, 0.1}, Vec2(1.1, 0.52), Vec2(0.3, 0.1), 0.2);
    EXPECT_NEAR(o.u_d, 0.517205219306318, 1e-12);
    EXPECT_NEAR(o.omega_d, -0.0108436790348585, 1e-12);
    EXPECT_NEAR(o.delta_psi, -0.1, 1e-12);
  }
  {
    // Heading error across ±π (ψ = 3, ψ_r = −3: e_θ = 2π − 6), v < 0 is clamped to 0 (no reverse).
    const ControllerOutput o =
        c.law(State{0, 0, 3.0, 0, 0}, Vec2(0.02, 0.0), Vec2(0.2, 0.05), -3.0);
    EXPECT_NEAR(o.delta_psi, 0.283185307179586, 1e-12);
    EXPECT_NEAR(o.u_d, -0.220555052302224, 1e-12);
    EXPECT_NEAR(o.omega_d, -0.372136127391753, 1e-12);
    EXPECT_EQ(o.command.u, 0.0);
    EXPECT_TRUE(o.saturated_u);
    EXPECT_NEAR(o.command.omega, -0.372136127391753, 1e-12);
  }
}

// kanayama_dynamic sends eq. (7) of Kanayama's (v, ω): the same as dynamicCompensation().
// kanayama_dynamic puts Kanayama's velocities through the same inverse dynamics as the
// linear-algebra law: eq. (7) as printed, or its exact form with exact_inverse (the default).
TEST(Kanayama, DynamicIsEq7OfTheKinematicLaw) {
  for (bool exact : {false, true}) {
    ControllerParams pd = kanayamaHand();
    pd.method = TrackingMethod::kKanayamaDynamic;
    pd.exact_inverse = exact;
    const KanayamaController kin(kanayamaHand()), dyn(pd);
    const State x{0.1, -0.02, 0.05, 0.3, 0.1};
    const ControllerOutput ok = kin.law(x, Vec2(0.15, 0.0), Vec2(0.35, 0.02), 0.0);
    const ControllerOutput od = dyn.law(x, Vec2(0.15, 0.0), Vec2(0.35, 0.02), 0.0);
    const Command c7 =
        exact ? exactCompensation(pd.model.theta, pd.period, ok.command.u, ok.command.omega, x)
              : dynamicCompensation(pd.model.theta, pd.period, ok.command.u, ok.command.omega, x);
    EXPECT_NEAR(od.raw.u, c7.u, 1e-12) << exact;
    EXPECT_NEAR(od.raw.omega, c7.omega, 1e-12) << exact;
    EXPECT_NE(od.raw.u, ok.raw.u);
  }
}

// The reference axle heading ψ_r of a circle settles where the axle runs on its own circle of
// radius √(r² − a²) with the point a ahead on the reference: ψ_r = direction of motion − atan(a/
// √(r² − a²)), and then Kanayama's ω_r is the circle's rate.
TEST(AxleReference, CircleSteadyState) {
  CircleSpec cs;
  cs.radius = 0.6;
  cs.duration = 60.0;
  const TrajectoryPtr tr = makeCircle(cs);
  AxleReference ref;
  const double a = 0.2;
  for (int k = 0; k <= 400; ++k) ref.advance(*tr, 0.1 * k, a, 0.0);
  const TrajectorySample s = tr->sample(40.0);
  const double motion = std::atan2(s.v.y(), s.v.x());
  const double expected = motion - std::atan(a / std::sqrt(cs.radius * cs.radius - a * a));
  EXPECT_NEAR(wrapToPi(ref.psi() - expected), 0.0, 1e-6);
  const Vec2 n(-std::sin(ref.psi()), std::cos(ref.psi()));
  EXPECT_NEAR(n.dot(s.v) / a, cs.angular_rate, 1e-6);
}

// Each baseline converges from an offset start: on a straight line (0.3 m/s, start 0.3 m to the
// side, heading 0.5 rad off) the error over the last 5 s is below 5 mm; on the paper's circle
// (start at its centre, 0.6 m off) below 15 mm over the last lap's final 10 s (ideal profile,
// nominal plant).
TEST(Baselines, ConvergeOnLineAndCircle) {
  LineSpec ls;
  ls.start = Vec2(0.0, 0.0);
  ls.end = Vec2(6.0, 0.0);
  ls.speed = 0.3;
  const TrajectoryPtr line = makeLine(ls);
  CircleSpec cs;
  cs.duration = 40.0;
  const TrajectoryPtr circle = makeCircle(cs);
  for (TrackingMethod m : kBaselines) {
    const Convergence l = converge(*line, m, State{0.0, 0.3, 0.5, 0.0, 0.0}, 5.0);
    EXPECT_GT(l.start, 0.25) << toString(m);
    EXPECT_LT(l.tail_max, 0.005) << toString(m);
    const Convergence c = converge(*circle, m, State{}, 10.0);
    EXPECT_GT(c.start, 0.55) << toString(m);
    EXPECT_LT(c.tail_max, 0.015) << toString(m);
    RecordProperty(std::string("line_tail_mm_") + toString(m), std::to_string(l.tail_max * 1e3));
    RecordProperty(std::string("circle_tail_mm_") + toString(m), std::to_string(c.tail_max * 1e3));
  }
}

// Random states, references and velocities (also far off and fast): every command is finite and
// within the limits, never reversing; a non-finite input gives a zero, invalid output.
TEST(Baselines, OutputsFiniteAndLimited) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-20.0, 20.0), ang(-10.0, 10.0), vel(-3.0, 3.0);
  CircleSpec cs;
  const TrajectoryPtr circle = makeCircle(cs);
  for (TrackingMethod m : kBaselines) {
    const ControllerParams p = withMethod(m);
    const auto c = makeController(p);
    for (int i = 0; i < 2000; ++i) {
      const State x{pos(rng), pos(rng), ang(rng), vel(rng), vel(rng)};
      const ReferencePair ref{Vec2(pos(rng), pos(rng)), Vec2(pos(rng), pos(rng))};
      const ControllerOutput o = i % 2 ? c->step(x, ref) : c->step(x, *circle, 0.1 * i);
      ASSERT_TRUE(o.valid) << toString(m);
      ASSERT_TRUE(o.command.isFinite()) << toString(m);
      EXPECT_GE(o.command.u, 0.0);
      EXPECT_LE(o.command.u, p.u_max);
      EXPECT_LE(std::abs(o.command.omega), p.omega_max);
    }
    const ControllerOutput bad = c->step(State{NAN, 0, 0, 0, 0}, *circle, 1.0);
    EXPECT_FALSE(bad.valid);
    EXPECT_EQ(bad.command.u, 0.0);
    EXPECT_EQ(bad.command.omega, 0.0);
    EXPECT_FALSE(c->step(State{}, ReferencePair{Vec2(INFINITY, 0), Vec2::Zero()}).valid);
  }
}

// The two-point reference (the force field's) and the trajectory give the same Kanayama law on
// a straight line at constant speed (the velocity is exact either way) from the second sample on
// (at t = 0 itself the trajectory reports the velocity of rest, the pair its first step's).
TEST(Kanayama, PairAndTrajectoryAgreeOnALine) {
  LineSpec ls;
  ls.end = Vec2(3.0, 1.0);
  const TrajectoryPtr line = makeLine(ls);
  KanayamaController a(withMethod(TrackingMethod::kKanayama)),
      b(withMethod(TrackingMethod::kKanayama));
  const State x{0.1, -0.1, 0.2, 0.1, 0.0};
  for (int k = 0; k < 20; ++k) {
    const double t = 0.1 * k;
    const ControllerOutput oa = a.step(x, *line, t);
    const ControllerOutput ob =
        b.step(x, ReferencePair{line->position(t), line->position(t + 0.1)});
    if (k == 0) continue;
    EXPECT_NEAR(oa.command.u, ob.command.u, 1e-9) << k;
    EXPECT_NEAR(oa.command.omega, ob.command.omega, 1e-9) << k;
  }
}

// kanayama_dynamic with the same Smith predictor as the linear-algebra law: on the paper's eight
// behind one sample of actuation latency (the controller's own model as plant otherwise), told
// the latency, it tracks as it does without any latency (the predictor is exact on a perfect
// model), and better than untold. (Not on a circle: at constant velocity the latency does not
// show in Kanayama's law, whose feedforward is the reference's velocity.)
TEST(Kanayama, LatencyPredictorRestoresTheTrackingOfNoLatency) {
  const TrajectoryPtr eight = makeEight(EightSpec{});
  auto run = [&](int plant_latency, double told) {
    ControllerParams p = ControllerParams::defaults();
    p.method = TrackingMethod::kKanayamaDynamic;
    p.latency = told;
    KanayamaController c(p);
    ClosedLoopConfig cfg;
    cfg.profile.latency_samples = plant_latency;
    cfg.initial = State{0.5, 0.0, 0.0, 0.0, 0.0};
    const ClosedLoopResult r = runClosedLoop(*eight, c, cfg);
    double late = 0.0;
    for (const auto& s : r.log)
      if (s.t >= 15.0 && s.t <= 32.0) late = std::max(late, s.error);
    return late;
  };
  const double none = run(0, 0.0), untold = run(1, 0.0), told = run(1, 0.1);
  EXPECT_NEAR(told, none, 0.02 * none);
  EXPECT_GT(untold, told + 1e-3);  // untold, the latency costs more than a millimetre
  RecordProperty("no_latency_um", std::to_string(none * 1e6));
  RecordProperty("untold_um", std::to_string(untold * 1e6));
  RecordProperty("told_um", std::to_string(told * 1e6));
}

TEST(MakeController, BuildsTheMethodsLaw) {
  EXPECT_NE(dynamic_cast<LinearAlgebraController*>(
                makeController(withMethod(TrackingMethod::kLinearAlgebra)).get()),
            nullptr);
  EXPECT_NE(dynamic_cast<KanayamaController*>(
                makeController(withMethod(TrackingMethod::kKanayama)).get()),
            nullptr);
  EXPECT_NE(dynamic_cast<KanayamaController*>(
                makeController(withMethod(TrackingMethod::kKanayamaDynamic)).get()),
            nullptr);
  EXPECT_NE(dynamic_cast<PurePursuitController*>(
                makeController(withMethod(TrackingMethod::kPurePursuit)).get()),
            nullptr);
  for (const auto& name : trackingMethodNames()) {
    ControllerParams p;
    const ParamSpec<ControllerParams>* s = findParam(ControllerParams::params(), "method");
    ASSERT_NE(s, nullptr);
    s->set(p, enumValue(*s, name));
    EXPECT_EQ(makeController(p)->params().method, p.method) << name;
    EXPECT_EQ(toString(p.method), name);
  }
}

// Bad input is rejected naming the parameter: an unknown method, a gain out of range, the
// linear-algebra-only options with a baseline, a controller of the wrong kind.
TEST(MakeController, RejectsBadInputByName) {
  auto firstName = [](const ControllerParams& p) -> std::string {
    try {
      makeController(p);
    } catch (const InvalidParameter& e) {
      return e.errors().empty() ? "" : e.errors()[0].name;
    }
    return "(accepted)";
  };
  ControllerParams p;
  findParam(ControllerParams::params(), "method")->set(p, 7.0);
  EXPECT_EQ(firstName(p), "method");
  findParam(ControllerParams::params(), "method")->set(p, NAN);
  EXPECT_EQ(firstName(p), "method");
  p = withMethod(TrackingMethod::kKanayama);
  p.kanayama_k_y = 0.0;
  EXPECT_EQ(firstName(p), "kanayama_k_y");
  p = withMethod(TrackingMethod::kKanayama);
  p.kanayama_k_theta = -1.0;
  EXPECT_EQ(firstName(p), "kanayama_k_theta");
  p = withMethod(TrackingMethod::kPurePursuit);
  p.pursuit_lookahead = 0.0;
  EXPECT_EQ(firstName(p), "pursuit_lookahead");
  p = withMethod(TrackingMethod::kPurePursuit);
  p.latency = 0.1;
  EXPECT_EQ(firstName(p), "method");
  p = withMethod(TrackingMethod::kKanayamaDynamic);
  p.adaptive = true;
  EXPECT_EQ(firstName(p), "method");
  p = withMethod(TrackingMethod::kKanayama);
  p.kinematic_only = true;
  EXPECT_EQ(firstName(p), "kinematic_only");
  EXPECT_THROW(KanayamaController{withMethod(TrackingMethod::kPurePursuit)}, InvalidParameter);
  EXPECT_THROW(LinearAlgebraController{withMethod(TrackingMethod::kKanayama)}, InvalidParameter);
  // Live tuning to another law is refused by the controller (TrackerCore replaces it instead).
  KanayamaController k(withMethod(TrackingMethod::kKanayama));
  const ParamErrors e = k.setParams(withMethod(TrackingMethod::kPurePursuit));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].name, "method");
  EXPECT_EQ(k.params().method, TrackingMethod::kKanayama);
}

// The tracker core runs any method and switches law on live tuning.
TEST(TrackerCoreMethods, RunsAndSwitchesMethod) {
  CircleSpec cs;
  TrackerParams tp;
  tp.require_scan = false;
  TrackerCore core(withMethod(TrackingMethod::kPurePursuit), tp, makeCircle(cs));
  EXPECT_EQ(core.controllerParams().method, TrackingMethod::kPurePursuit);
  OdometryInput od;
  od.stamp = 1.0;
  od.qw = 1.0;
  TrackerStep s = core.onOdometry(od);
  EXPECT_EQ(s.mode, TrackerMode::kTracking);
  EXPECT_TRUE(s.output.valid);
  EXPECT_TRUE(core.setControllerParams(withMethod(TrackingMethod::kKanayama)).empty());
  EXPECT_EQ(core.controllerParams().method, TrackingMethod::kKanayama);
  ControllerParams bad = withMethod(TrackingMethod::kKanayamaDynamic);
  bad.kanayama_k_x = -1.0;
  EXPECT_FALSE(core.setControllerParams(bad).empty());
  EXPECT_EQ(core.controllerParams().method, TrackingMethod::kKanayama);
  od.stamp = 1.1;
  s = core.onOdometry(od);
  EXPECT_TRUE(s.output.valid);
  EXPECT_TRUE(s.command.isFinite());
}
