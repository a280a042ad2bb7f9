// Calibration (calibration.hpp): the excitation stays in its box, forward only and within its
// limits, and the identification picks the log's latency and recovers θ of a plant that is not
// the paper's; a log without excitation is not trusted.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <string>
#include <vector>

#include "pioneer_tracking/core/calibration.hpp"
#include "pioneer_tracking/core/dynamic_model.hpp"
#include "pioneer_tracking/sim/profile.hpp"

using namespace pioneer_tracking;

namespace {

Theta fastPlant() {  // the driver-like plant's θ1 = θ2 = 0.1 s (as on RosAria + AMRISim)
  Theta t = Theta::nominal();
  t.theta1 = 0.1;
  t.theta2 = 0.1;
  return t;
}

struct ExcitationRun {
  std::vector<CalibrationSample> log;
  double min_u_moving = 1e9;  ///< the smallest forward command while moving
  double max_abs_u = 0.0, max_abs_omega = 0.0;
  bool left_box = false;
  double beyond = -1e9;  ///< the base's farthest excursion beyond the box's edges [m]
};

// The excitation closed around a θ-model plant (RK4, 10 sub-steps) whose commands act `latency`
// samples after they are sent; odometry noise σ on the measured velocities.
ExcitationRun excite(const Theta& plant, int latency, double noise, std::uint64_t seed = 1,
                     ExcitationParams ep = {}) {
  const double To = 0.1, a = 0.2;
  Excitation ex(ep, To);
  const DynamicModel model(ModelParams{plant, a});
  NoiseSource n(seed);
  State x{a, 0.0, 0.0, 0.0, 0.0};  // the base at the origin, heading +x
  ex.start(Pose2{0.0, 0.0, 0.0});
  std::deque<Command> pipe(static_cast<std::size_t>(latency), Command{});
  ExcitationRun r;
  for (int k = 0; k < 100000; ++k) {
    const Vec2 base = axleFromControlledPoint(x, a);
    const double um = x.u + n.normal(noise), wm = x.omega + n.normal(noise);
    const ExcitationStep s = ex.step(Pose2{base.x(), base.y(), x.psi}, um);
    if (s.phase == ExcitationPhase::kDone) break;
    r.left_box = r.left_box || s.outside;
    // the box: x in [0, L] ahead of the start (the origin, heading +x), |y| <= L / 2
    const double L = ep.box_size;
    r.beyond = std::max({r.beyond, -base.x(), base.x() - L, std::abs(base.y()) - L / 2.0});
    if (s.phase == ExcitationPhase::kExcite || s.phase == ExcitationPhase::kReturn)
      r.min_u_moving = std::min(r.min_u_moving, s.command.u);
    r.max_abs_u = std::max(r.max_abs_u, std::abs(s.command.u));
    r.max_abs_omega = std::max(r.max_abs_omega, std::abs(s.command.omega));
    r.log.push_back({um, wm, s.command.u, s.command.omega});
    pipe.push_back(s.command);
    const Command acting = pipe.front();
    pipe.pop_front();
    x = model.rk4Step(x, acting, To, 10);
  }
  return r;
}

}  // namespace

TEST(Excitation, StaysInTheBoxForwardOnlyWithinItsLimits) {
  // The nominal plant, the fast one with 3 samples of latency and the loaded (slow) one: the
  // robot's centre never leaves the 1.5 m box, never reverses, and the commands keep the limits.
  const ExcitationParams ep;
  for (const auto& [plant, latency] : std::vector<std::pair<Theta, int>>{
           {Theta::nominal(), 0}, {fastPlant(), 3}, {Theta::loaded(), 3}, {Theta::laser(), 5}}) {
    const ExcitationRun r = excite(plant, latency, 0.01);
    EXPECT_FALSE(r.left_box) << "theta1 " << plant.theta1 << " latency " << latency;
    EXPECT_LE(r.beyond, 0.0);  // inside the box itself (kBoxTolerance is for odometry noise)
    EXPECT_GE(r.min_u_moving, ep.u_min - 1e-12);
    EXPECT_LE(r.max_abs_u, ep.u_max + 1e-12);
    EXPECT_LE(r.max_abs_omega, ep.omega_max + 1e-12);
    // rest + duration + rest, one sample each period
    EXPECT_EQ(r.log.size(),
              static_cast<std::size_t>(std::lround((2.0 * ep.rest + ep.duration) / 0.1)));
    RecordProperty("beyond_" + std::to_string(latency), std::to_string(r.beyond));
  }
}

TEST(Calibration, PicksTheLatencyOfTheLogClearly) {
  // Lab odometry noise (0.01 m/s, 0.01 rad/s); the nominal and the fast plant, 0 … 3 samples.
  for (const Theta& plant : {Theta::nominal(), fastPlant()}) {
    for (int latency = 0; latency <= 3; ++latency) {
      const ExcitationRun run =
          excite(plant, latency, 0.01, static_cast<std::uint64_t>(7 + latency));
      const CalibrationResult r = calibrate(run.log, Theta::nominal(), 0.1);
      EXPECT_EQ(r.latency, latency) << r.summary();
      EXPECT_TRUE(r.latency_clear) << r.summary();
      EXPECT_TRUE(r.trusted) << r.summary() << (r.reasons.empty() ? "" : ": " + r.reasons[0]);
      RecordProperty("ratio_" + std::to_string(plant.theta1 < 0.2) + "_" + std::to_string(latency),
                     std::to_string(r.latency_ratio));
    }
  }
}

TEST(Calibration, ThetaOfTheFastPlantWithinAFewPercent) {
  // θ1 = θ2 = 0.1 s, 3 samples of latency, lab odometry noise. Over 20 seeds the relative error
  // of θ1 had an RMS of 2.5 % (θ2: 0.4 %) and the identifier reported 3.6 % on average: each
  // trusted estimate within 8 % (about 3 RMS) and within 3 of its own reported errors; the mean
  // over 10 seeds within 3 % (a bias, not noise, would show there).
  const Theta t = fastPlant();
  double mean1 = 0.0, mean2 = 0.0;
  int trusted = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const ExcitationRun run = excite(t, 3, 0.01, seed);
    const CalibrationResult r = calibrate(run.log, Theta::nominal(), 0.1);
    EXPECT_EQ(r.latency, 3) << r.summary();
    if (!r.trusted) continue;  // the identifier's own doubt (reported error > 10 %): say so
    ++trusted;
    const Theta& e = r.estimate.theta;
    EXPECT_NEAR(e.theta1, t.theta1, 0.08 * t.theta1) << r.summary();
    EXPECT_NEAR(e.theta2, t.theta2, 0.08 * t.theta2) << r.summary();
    EXPECT_NEAR(e.theta4, t.theta4, 0.05 * t.theta4);
    EXPECT_NEAR(e.theta6, t.theta6, 0.05 * t.theta6);
    EXPECT_LE(std::abs(e.theta1 - t.theta1) / t.theta1, 3.0 * r.estimate.error_theta1);
    mean1 += e.theta1;
    mean2 += e.theta2;
  }
  ASSERT_GE(trusted, 8);
  mean1 /= trusted;
  mean2 /= trusted;
  EXPECT_NEAR(mean1, t.theta1, 0.03 * t.theta1);
  EXPECT_NEAR(mean2, t.theta2, 0.03 * t.theta2);
  RecordProperty("theta1_mean", std::to_string(mean1));
  RecordProperty("theta2_mean", std::to_string(mean2));
  RecordProperty("trusted_of_10", std::to_string(trusted));
}

TEST(Calibration, TheGivenLatencyIsUsedAsGiven) {
  const ExcitationRun run = excite(fastPlant(), 3, 0.01, 4);
  const CalibrationResult wrong = calibrate(run.log, Theta::nominal(), 0.1, {}, 1);
  EXPECT_EQ(wrong.latency, 1);
  EXPECT_EQ(wrong.candidates.size(), 1u);
  const CalibrationResult right = calibrate(run.log, Theta::nominal(), 0.1, {}, 3);
  EXPECT_LT(right.candidates[0].cost, wrong.candidates[0].cost);
}

TEST(Calibration, NotTrustedWithoutExcitation) {
  // A straight line at constant speed: the steady state only.
  std::vector<CalibrationSample> log;
  NoiseSource n(5);
  for (int k = 0; k < 600; ++k) log.push_back({0.3 + n.normal(0.01), n.normal(0.01), 0.3, 0.0});
  const CalibrationResult r = calibrate(log, Theta::nominal(), 0.1);
  EXPECT_FALSE(r.trusted);
  ASSERT_FALSE(r.reasons.empty());
  bool excitation = false;
  for (const auto& s : r.reasons) excitation = excitation || s.find("excitation") == 0;
  EXPECT_TRUE(excitation) << r.reasons[0];
  // The robot at rest: nothing to identify.
  const std::vector<CalibrationSample> rest(300);
  const CalibrationResult z = calibrate(rest, Theta::nominal(), 0.1);
  EXPECT_FALSE(z.trusted);
}

TEST(Calibration, AJitteringLatencyIsAmbiguous) {
  // Each command acts 1 or 2 samples late at random (a jittering pipeline): neither candidate
  // explains the data clearly, and the result must say so rather than pick one.
  const double To = 0.1, a = 0.2;
  const Theta t = fastPlant();
  const DynamicModel model(ModelParams{t, a});
  Excitation ex(ExcitationParams{}, To);
  ex.start(Pose2{});
  NoiseSource n(11);
  State x{a, 0.0, 0.0, 0.0, 0.0};
  std::vector<CalibrationSample> log;
  std::deque<Command> sent(3, Command{});
  for (int k = 0; k < 100000; ++k) {
    const Vec2 base = axleFromControlledPoint(x, a);
    const ExcitationStep s = ex.step(Pose2{base.x(), base.y(), x.psi}, x.u);
    if (s.phase == ExcitationPhase::kDone) break;
    log.push_back({x.u + n.normal(0.01), x.omega + n.normal(0.01), s.command.u, s.command.omega});
    sent.push_back(s.command);
    sent.pop_front();  // sent[2] now, sent[1] one sample ago, sent[0] two
    x = model.rk4Step(x, n.uniform() < 0.0 ? sent[1] : sent[0], To, 10);
  }
  const CalibrationResult r = calibrate(log, Theta::nominal(), To);
  EXPECT_FALSE(r.latency_clear) << r.summary();
  EXPECT_FALSE(r.trusted);
  RecordProperty("ratio", std::to_string(r.latency_ratio));
}

TEST(Calibration, ADriverThatFollowsWithinAPeriodGetsItsLatencyAndTheFastestRow) {
  // A driver-like plant: the set-point ramps at 2.5 m/s², 5 rad/s² (robot.launch's RosAria
  // settings) toward the command that acts 3 samples after it was sent, the velocity is the
  // set-point (no lag), commands quantised as the robot's protocol sends them (mm/s, deg/s). The
  // velocity reaches each command within one period: no first-order lag of eq. (1) describes
  // it (a <= 0). The latency is still found, clearly, and the u row is the fastest row eq. (1)
  // holds at this period (θ1 = 0.4 To θ4) with this robot's gains: 1 (the velocity is the
  // command), against the nominal θ6 = 1.09.
  const double To = 0.1;
  Excitation ex(ExcitationParams{}, To);
  ex.start(Pose2{});
  NoiseSource n(1);
  double x = 0.0, y = 0.0, psi = 0.0, u = 0.0, w = 0.0;
  std::deque<Command> pipe(3, Command{});
  std::vector<CalibrationSample> log;
  for (int k = 0; k < 100000; ++k) {
    const double um = u + n.normal(0.01), wm = w + n.normal(0.01);
    const ExcitationStep s = ex.step(Pose2{x, y, psi}, um);
    if (s.phase == ExcitationPhase::kDone) break;
    log.push_back({um, wm, s.command.u, s.command.omega});
    pipe.push_back({std::round(s.command.u * 1000.0) / 1000.0,
                    std::round(s.command.omega * 180.0 / M_PI) * M_PI / 180.0});
    const Command a = pipe.front();
    pipe.pop_front();
    for (int i = 0; i < 100; ++i) {
      const double dt = To / 100.0;
      u += std::clamp(a.u - u, -2.5 * dt, 2.5 * dt);
      w += std::clamp(a.omega - w, -5.0 * dt, 5.0 * dt);
      x += u * std::cos(psi) * dt;
      y += u * std::sin(psi) * dt;
      psi += w * dt;
    }
  }
  const CalibrationResult r = calibrate(log, Theta::nominal(), To);
  EXPECT_EQ(r.latency, 3) << r.summary();
  EXPECT_TRUE(r.latency_clear) << r.summary();
  EXPECT_TRUE(r.trusted) << (r.reasons.empty() ? r.summary() : r.reasons[0]);
  EXPECT_TRUE(r.fast);
  EXPECT_NEAR(r.estimate.theta.theta1, kFastLead * To * r.estimate.theta.theta4, 1e-12);
  // The ω row: the excitation's turns (up to 0.8 rad/s steps) meet the 5 rad/s² ramp, which
  // reads as a lag there — faster than the nominal robot's, not below the fastest row.
  EXPECT_LT(r.estimate.theta.theta2, Theta::nominal().theta2) << r.summary();
  EXPECT_GE(r.estimate.theta.theta2, kFastLead * To * r.estimate.theta.theta6 - 1e-12);
  EXPECT_NEAR(r.estimate.theta.theta4, 1.0, 0.05) << r.summary();
  EXPECT_NEAR(r.estimate.theta.theta6, 1.0, 0.05) << r.summary();
  EXPECT_NE(r.summary().find("faster than one period"), std::string::npos) << r.summary();
  RecordProperty("ratio", std::to_string(r.latency_ratio));
  RecordProperty("theta4", std::to_string(r.estimate.theta.theta4));
  RecordProperty("theta6", std::to_string(r.estimate.theta.theta6));
}

TEST(Calibration, StopZoneIsAheadOfTheFootprint) {
  const Shape fp = RobotGeometry{}.footprint;  // front edge at 0.21 m, half-width 0.2125 m
  EXPECT_TRUE(inStopZone({Vec2(0.21 + 0.29, 0.0)}, fp, 0.3, 0.05));
  EXPECT_FALSE(inStopZone({Vec2(0.21 + 0.31, 0.0)}, fp, 0.3, 0.05));
  EXPECT_TRUE(inStopZone({Vec2(0.3, 0.2125 + 0.049)}, fp, 0.3, 0.05));
  EXPECT_FALSE(inStopZone({Vec2(0.3, -(0.2125 + 0.051))}, fp, 0.3, 0.05));
  EXPECT_FALSE(inStopZone({Vec2(-0.5, 0.0)}, fp, 0.3, 0.05));  // behind: not the stop zone's
}

TEST(Calibration, RejectsBadParameters) {
  CalibrationParams p;
  p.latency_margin = 1.5;
  EXPECT_THROW(calibrate({}, Theta::nominal(), 0.1, p), InvalidParameter);
  ExcitationParams e;
  e.u_max = 0.05;  // below u_min
  EXPECT_THROW(Excitation(e, 0.1), InvalidParameter);
  e = ExcitationParams{};
  e.edge = 0.7;  // no room inside the 1.5 m box
  EXPECT_THROW(Excitation(e, 0.1), InvalidParameter);
}
