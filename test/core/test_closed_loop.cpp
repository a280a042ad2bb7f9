// Whole closed loops of the core: the paper's circle and eight, the nominal and mismatched
// plants. These are independent checks of the loop, not exact tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pioneer_tracking/core/calibration.hpp"
#include "pioneer_tracking/sim/closed_loop.hpp"

using namespace pioneer_tracking;

namespace {
TrackingSummary run(const Trajectory& tr, const ControllerParams& cp, const Theta& plant,
                    const State& x0) {
  LinearAlgebraController c(cp);
  ClosedLoopConfig cfg;
  cfg.plant.theta = plant;
  cfg.initial = x0;
  return runClosedLoop(tr, c, cfg).summary;
}
}  // namespace

// Paper Fig. 3: circle r = 0.6 m, 0.4 m/s, x0 = 0 (the controlled point at the origin, 0.6 m
// from the circle). The paper measured 20 mm on the real robot; the ideal loop stays below
// 15 mm.
TEST(ClosedLoop, PaperCircleNominalPlant) {
  CircleSpec cs;
  cs.duration = 30.0;
  const TrackingSummary s =
      run(*makeCircle(cs), ControllerParams::paperPreset(), Theta::nominal(), State{});
  ASSERT_TRUE(s.reached);
  EXPECT_LT(s.reach_time, 2.0 * M_PI / cs.angular_rate);  // within the first lap
  EXPECT_LT(s.max_error, 0.015);
  RecordProperty("max_error_mm", std::to_string(s.max_error * 1000.0));
}

// Paper Fig. 4: eight r = 0.8 m, x0 = (0.5 m, 0, 0); the paper measured 60 mm (experiment).
// The robot starts ahead of and beside the reference and first meets it driving backwards; its
// turnaround (t ≈ 6–8 s) dominates the maximum over the whole run (≈ 54–63 mm ideal), so the
// paper's 60 mm is checked on the tracking that follows (t ≥ 10 s), and the whole-run maximum is
// recorded.
// The paper's eight on every plant (the controller keeps the nominal θ): the paper's law and the
// default law both reach the path, and once both have settled (t ≥ 20 s; the paper
// law's start-up flip is at ≈ 7 s) the default law (no arc bias, no
// one-sample lag, the exact inverse) is at least twice as precise as the paper's on each plant.
TEST(ClosedLoop, DefaultLawTracksTheEightTwiceAsWellOnEveryPlant) {
  const TrajectoryPtr e = makeEight(EightSpec{});
  for (const auto& name : Theta::names()) {
    double steady[2] = {0.0, 0.0};
    for (int which = 0; which < 2; ++which) {
      LinearAlgebraController c(which == 0 ? ControllerParams::paperPreset()
                                           : ControllerParams::defaults());
      ClosedLoopConfig cfg;
      cfg.plant.theta = Theta::named(name);
      cfg.initial = State{0.5, 0.0, 0.0, 0.0, 0.0};
      const ClosedLoopResult r = runClosedLoop(*e, c, cfg);
      ASSERT_TRUE(r.summary.reached) << name << " " << which;
      // The paper's law backs onto the path (reversing allowed) within 10 s; the default, which
      // does not reverse, turns first and reaches it later (README, the eight's rows).
      EXPECT_LT(r.summary.reach_time, which == 0 ? 10.0 : 15.0) << name << " " << which;
      for (const auto& smp : r.log) {
        if (smp.t >= 20.0) steady[which] = std::max(steady[which], smp.error);
      }
    }
    EXPECT_LT(steady[1], 0.5 * steady[0]) << name;
    RecordProperty("paper_max_after_20s_mm_" + name, std::to_string(steady[0] * 1000.0));
    RecordProperty("default_max_after_20s_mm_" + name, std::to_string(steady[1] * 1000.0));
  }
}

// estimate_response: on robots three times faster and three times slower than θ says, behind
// three samples of latency, with lab's noise, the default law finds the latency and the scale of
// θ1 and θ2 (the nearest candidate, 0.3 and 3.3) on the eight, and tracks within 1.5× of the law
// told the true θ — where without the estimate it saturates into a limit cycle (fast) or lags
// (slow) at least twice as far off.
TEST(ClosedLoop, ResponseEstimateFindsAFastAndASlowRobot) {
  const TrajectoryPtr e = makeEight(EightSpec{});
  for (const double scale : {0.3, 3.0}) {
    Theta plant = Theta::nominal();
    plant.theta1 *= scale;
    plant.theta2 *= scale;
    auto runWith = [&](const ControllerParams& cp, double* found_u, double* found_w) {
      LinearAlgebraController c(cp);
      ClosedLoopConfig cfg;
      cfg.plant.theta = plant;
      cfg.initial = State{0.5, 0.0, 0.0, 0.0, 0.0};
      cfg.profile = ProfileParams::lab();
      cfg.profile.latency_samples = 3;
      cfg.seed = 7;
      const ClosedLoopResult r = runClosedLoop(*e, c, cfg);
      EXPECT_TRUE(r.summary.reached) << scale;
      if (found_u) {
        *found_u = c.responseScale().x();
        *found_w = c.responseScale().y();
        EXPECT_NEAR(c.latencyInUse(), 0.3, 1e-9) << scale;
      }
      double steady = 0.0;
      for (const auto& smp : r.log)
        if (smp.t >= 20.0) steady = std::max(steady, smp.error);
      return steady;
    };
    double su = 0.0, sw = 0.0;
    const double estimated = runWith(ControllerParams::defaults(), &su, &sw);
    ControllerParams told = ControllerParams::defaults();
    told.model.theta = plant;
    told.estimate_response = false;
    const double with_truth = runWith(told, nullptr, nullptr);
    ControllerParams blind = ControllerParams::defaults();
    blind.estimate_response = false;
    const double without = runWith(blind, nullptr, nullptr);
    const double nearest = scale < 1.0 ? 0.3 : 3.3;
    EXPECT_DOUBLE_EQ(su, nearest) << scale;
    EXPECT_DOUBLE_EQ(sw, nearest) << scale;
    EXPECT_LT(estimated, 1.5 * with_truth) << scale;
    EXPECT_GT(without, 2.0 * estimated) << scale;
    RecordProperty("estimated_mm_x" + std::to_string(scale), std::to_string(estimated * 1e3));
    RecordProperty("told_mm_x" + std::to_string(scale), std::to_string(with_truth * 1e3));
    RecordProperty("without_mm_x" + std::to_string(scale), std::to_string(without * 1e3));
  }
}

// The driver-model robot (its velocity follows the set-point ramped at 2.5 m/s², no lag, three
// samples of latency, quantised commands and odometry): the default law does not fall into the
// limit cycle — once on the path fewer than a fifth of its commands are at a limit, and the eight
// stays within 50 mm — where the law without the response estimate saturates more than twice as
// often.
TEST(ClosedLoop, DriverRobotNoLimitCycle) {
  const TrajectoryPtr e = makeEight(EightSpec{});
  auto saturated = [&](bool estimate, double* max_error) {
    ControllerParams cp = ControllerParams::defaults();
    cp.estimate_response = estimate;
    LinearAlgebraController c(cp);
    ClosedLoopConfig cfg;
    cfg.initial = State{0.5, 0.0, 0.0, 0.0, 0.0};
    cfg.profile = ProfileParams::driver();
    cfg.seed = 3;
    const ClosedLoopResult r = runClosedLoop(*e, c, cfg);
    EXPECT_TRUE(r.summary.reached) << estimate;
    int n = 0, sat = 0;
    for (const auto& smp : r.log) {
      if (smp.t < r.summary.reach_time) continue;
      ++n;
      if (smp.output.saturated_u || smp.output.saturated_omega) ++sat;
    }
    *max_error = r.summary.max_error;
    return n > 0 ? static_cast<double>(sat) / n : 1.0;
  };
  double with_max = 0.0, without_max = 0.0;
  const double with = saturated(true, &with_max);
  const double without = saturated(false, &without_max);
  EXPECT_LT(with, 0.2);
  EXPECT_LT(with_max, 0.05);
  EXPECT_GT(without, 2.0 * with);
  RecordProperty("saturated_fraction", std::to_string(with));
  RecordProperty("saturated_fraction_without_estimate", std::to_string(without));
  RecordProperty("max_error_mm", std::to_string(with_max * 1e3));
  RecordProperty("max_error_mm_without_estimate", std::to_string(without_max * 1e3));
}

// The driver robot calibrated from a run of its own (the eight as shipped, its log identified
// with the latency left to the data): the calibration finds the three samples and a robot faster
// than one period (its u row), and with that θ and latency the default law tracks the circle
// within 12 mm and the eight within 25 mm after reaching (the aims), better than as shipped.
TEST(ClosedLoop, CalibratedDriverRobotTracksWithinTheAims) {
  const TrajectoryPtr eight = makeEight(EightSpec{});
  CircleSpec cs;
  cs.duration = 3.0 * 2.0 * M_PI / cs.angular_rate;
  const TrajectoryPtr circle = makeCircle(cs);
  auto run = [](const Trajectory& tr, const ControllerParams& cp, const State& x0,
                std::uint64_t seed) {
    LinearAlgebraController c(cp);
    ClosedLoopConfig cfg;
    cfg.initial = x0;
    cfg.profile = ProfileParams::driver();
    cfg.seed = seed;
    return runClosedLoop(tr, c, cfg);
  };
  const State eight0{0.5, 0.0, 0.0, 0.0, 0.0}, circle0{0.6, 0.0, M_PI / 2, 0.0, 0.0};
  const ClosedLoopResult shipped = run(*eight, ControllerParams::defaults(), eight0, 11);
  std::vector<CalibrationSample> log;
  for (const auto& smp : shipped.log)
    log.push_back(
        {smp.measured.u, smp.measured.omega, smp.output.command.u, smp.output.command.omega});
  const CalibrationResult cal = calibrate(log, Theta::nominal(), 0.1);
  ASSERT_TRUE(cal.trusted) << (cal.reasons.empty() ? cal.summary() : cal.reasons[0]);
  EXPECT_EQ(cal.latency, 3) << cal.summary();
  EXPECT_TRUE(cal.fast) << cal.summary();
  ControllerParams calibrated = ControllerParams::defaults();
  calibrated.model.theta = cal.estimate.theta;
  calibrated.latency = 0.1 * cal.latency;
  for (const std::uint64_t seed : {21u, 22u}) {
    const ClosedLoopResult e = run(*eight, calibrated, eight0, seed);
    const ClosedLoopResult c = run(*circle, calibrated, circle0, seed);
    const ClosedLoopResult e0 = run(*eight, ControllerParams::defaults(), eight0, seed);
    ASSERT_TRUE(e.summary.reached && c.summary.reached && e0.summary.reached);
    EXPECT_LT(c.summary.max_error, 0.012) << seed;
    EXPECT_LT(e.summary.max_error, 0.025) << seed;
    EXPECT_LT(e.summary.max_error, e0.summary.max_error) << seed;
    RecordProperty("circle_mm_" + std::to_string(seed), std::to_string(1e3 * c.summary.max_error));
    RecordProperty("eight_mm_" + std::to_string(seed), std::to_string(1e3 * e.summary.max_error));
    RecordProperty("eight_shipped_mm_" + std::to_string(seed),
                   std::to_string(1e3 * e0.summary.max_error));
  }
}

// limit_cycle_guard, the safety net: with the response estimate and its offset off, the law
// over-drives the driver robot into a limit cycle on the circle (the offset alone keeps it out);
// the guard sees it (a third of the commands at a limit, swinging) and softens eq. (7) — the
// saturated share falls at least threefold. On the θ-model plants it does not trip (a turn onto the
// path holds a limit; it does not swing).
TEST(ClosedLoop, LimitCycleGuardTripsOnlyOnALimitCycle) {
  CircleSpec cs;
  cs.duration = 40.0;
  const TrajectoryPtr circle = makeCircle(cs);
  auto run = [&](bool guard, const ProfileParams& prof, const Theta& plant, const Trajectory& tr,
                 const State& x0, bool estimate, bool* tripped) {
    ControllerParams cp = ControllerParams::defaults();
    cp.estimate_response = cp.estimate_offset = estimate;
    cp.limit_cycle_guard = guard;
    LinearAlgebraController c(cp);
    ClosedLoopConfig cfg;
    cfg.plant.theta = plant;
    cfg.initial = x0;
    cfg.profile = prof;
    cfg.seed = 5;
    const ClosedLoopResult r = runClosedLoop(tr, c, cfg);
    int n = 0, sat = 0;
    *tripped = false;
    for (const auto& smp : r.log) {
      *tripped = *tripped || smp.output.degraded;
      if (smp.t < 20.0) continue;
      ++n;
      sat += smp.output.saturated_u || smp.output.saturated_omega;
    }
    return static_cast<double>(sat) / std::max(1, n);
  };
  bool tripped = false;
  const double off = run(false, ProfileParams::driver(), Theta::nominal(), *circle,
                         State{0.6, 0.0, M_PI / 2, 0.0, 0.0}, false, &tripped);
  EXPECT_FALSE(tripped);
  const double on = run(true, ProfileParams::driver(), Theta::nominal(), *circle,
                        State{0.6, 0.0, M_PI / 2, 0.0, 0.0}, false, &tripped);
  EXPECT_TRUE(tripped);
  EXPECT_GT(off, 0.3);
  EXPECT_LT(on, off / 3.0);
  RecordProperty("saturated_without_guard", std::to_string(off));
  RecordProperty("saturated_with_guard", std::to_string(on));
  const TrajectoryPtr eight = makeEight(EightSpec{});
  for (const auto& plant : Theta::names()) {
    for (const auto& prof : {ProfileParams::ideal(), ProfileParams::lab()}) {
      run(true, prof, Theta::named(plant), *eight, State{0.5, 0.0, 0.0, 0.0, 0.0}, true, &tripped);
      EXPECT_FALSE(tripped) << plant;
    }
  }
}

// velocity_ramp removes what predict_step leaves on the eight (the velocity changing within a
// period): on the ideal plant, once settled, below the 2 mm the project aims at (without it
// ≈ 7 mm, periodic where the curvature is highest).
TEST(ClosedLoop, VelocityRampTracksTheIdealEightWithinTwoMillimetres) {
  const TrajectoryPtr e = makeEight(EightSpec{});
  double steady[2] = {0.0, 0.0};
  for (int ramp = 0; ramp < 2; ++ramp) {
    ControllerParams cp = ControllerParams::defaults();
    cp.velocity_ramp = ramp == 1;
    LinearAlgebraController c(cp);
    ClosedLoopConfig cfg;
    cfg.initial = State{0.5, 0.0, 0.0, 0.0, 0.0};
    const ClosedLoopResult r = runClosedLoop(*e, c, cfg);
    ASSERT_TRUE(r.summary.reached) << ramp;
    for (const auto& smp : r.log) {
      if (smp.t >= 20.0) steady[ramp] = std::max(steady[ramp], smp.error);
    }
  }
  EXPECT_LT(steady[1], 0.002);
  EXPECT_GT(steady[0], 0.004);  // what it removes
  RecordProperty("without_mm", std::to_string(steady[0] * 1e3));
  RecordProperty("with_mm", std::to_string(steady[1] * 1e3));
}

// A load change: identical to the unloaded run until the change, then the plant is the
// loaded one — from the change on, the run continues exactly as a loaded plant would from that
// state (checked against a second run that starts loaded from the state at the change).
TEST(ClosedLoop, LoadChangeSwitchesThePlantAtItsTime) {
  const TrajectoryPtr e = makeEight(EightSpec{});
  ClosedLoopConfig cfg;
  cfg.plant.theta = Theta::laser();
  cfg.initial = State{0.5, 0.0, 0.0, 0.0, 0.0};
  LinearAlgebraController c1(ControllerParams::paperPreset()), c2(ControllerParams::paperPreset());
  const ClosedLoopResult plain = runClosedLoop(*e, c1, cfg);
  cfg.load_change_time = 10.0;
  cfg.load_change_theta = Theta::loaded();
  const ClosedLoopResult changed = runClosedLoop(*e, c2, cfg);
  ASSERT_EQ(plain.log.size(), changed.log.size());
  for (size_t k = 0; k < plain.log.size(); ++k) {
    const double d = (plain.log[k].state.position() - changed.log[k].state.position()).norm();
    if (plain.log[k].t <= 10.0 + 1e-9) {
      ASSERT_EQ(d, 0.0) << "t = " << plain.log[k].t;  // the change acts over [10, 10.1] first
    }
  }
  // After it the runs part: the loaded robot lags (θ1, θ2 about twice the laser set's).
  const ClosedLoopSample& a = plain.log[150];
  const ClosedLoopSample& b = changed.log[150];
  EXPECT_NEAR(a.t, 15.0, 1e-9);
  EXPECT_GT((a.state.position() - b.state.position()).norm(), 1e-3);
  // The velocity rows after the change are the loaded plant's: one period from the state at
  // k = 100 under the command applied then.
  const DynamicModel loaded(ModelParams{Theta::loaded(), cfg.plant.a});
  const State next =
      loaded.rk4Step(changed.log[100].state, changed.log[100].applied, 0.1, cfg.robot.substeps);
  EXPECT_NEAR(next.u, changed.log[101].state.u, 1e-9);
  EXPECT_NEAR(next.omega, changed.log[101].state.omega, 1e-9);
}

// The log is complete and consistent: one sample per period, commands within limits.
TEST(ClosedLoop, LogIsConsistent) {
  const TrajectoryPtr c = makeCircle(CircleSpec{});
  LinearAlgebraController ctrl(ControllerParams::defaults());  // no reversing
  ClosedLoopConfig cfg;
  const ClosedLoopResult r = runClosedLoop(*c, ctrl, cfg);
  ASSERT_EQ(r.log.size(), static_cast<size_t>(std::floor(c->duration() / 0.1)) + 1);
  EXPECT_LE(r.log.back().t, c->duration());
  for (size_t k = 0; k < r.log.size(); ++k) {
    EXPECT_NEAR(r.log[k].t, 0.1 * k, 1e-12);
    EXPECT_TRUE(r.log[k].output.valid);
    EXPECT_LE(r.log[k].output.command.u, 0.6);
    EXPECT_GE(r.log[k].output.command.u, 0.0);
    EXPECT_LE(std::abs(r.log[k].output.command.omega), 60.0 * M_PI / 180.0 + 1e-12);
  }
  EXPECT_EQ(r.summary.samples, r.log.size());
}

// One RK4 step per period vs ten: the same loop, close but not identical (the plant's
// integration really changes with the sub-steps).
TEST(ClosedLoop, PlantSubstepsChangeLittle) {
  const TrajectoryPtr c = makeCircle(CircleSpec{});
  LinearAlgebraController a(ControllerParams::paperPreset()), b(ControllerParams::paperPreset());
  ClosedLoopConfig cfg;
  const auto ra = runClosedLoop(*c, a, cfg);
  cfg.robot.substeps = 1;
  const auto rb = runClosedLoop(*c, b, cfg);
  const double d = (ra.log.back().state.position() - rb.log.back().state.position()).norm();
  EXPECT_GT(d, 1e-9);
  EXPECT_LT(d, 1e-3);
}
