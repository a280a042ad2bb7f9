// Online identification of θ (identification.hpp): recovers a known θ from simulated data, stays
// bounded and untrusted on data that do not excite it, and follows a change of θ.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "pioneer_tracking/core/controller.hpp"
#include "pioneer_tracking/core/identification.hpp"
#include "pioneer_tracking/core/trajectory.hpp"
#include "pioneer_tracking/sim/profile.hpp"

using namespace pioneer_tracking;

namespace {

// The paper's eight tracked by the paper preset on a plant with θ `plant` (RK4, 10 sub-steps),
// feeding the identifier every sample for `seconds`; odometry noise σ (u, ω) when given.
void drive(ThetaIdentifier& id, const Theta& plant, double seconds, double t0 = 0.0,
           State* x_io = nullptr, double noise = 0.0, std::uint64_t seed = 1) {
  LinearAlgebraController c(ControllerParams::paperPreset());
  const DynamicModel model(ModelParams{plant, 0.2});
  const TrajectoryPtr eight = makeEight(EightSpec{});
  NoiseSource n(seed);
  State x = x_io ? *x_io : State{0.5, 0.0, 0.0, 0.0, 0.0};
  double um = x.u + n.normal(noise), wm = x.omega + n.normal(noise);
  for (int k = 0; k < static_cast<int>(seconds / 0.1); ++k) {
    const double t = t0 + 0.1 * k;
    const ControllerOutput o = c.step(x, *eight, std::fmod(t, eight->duration()));
    const State next = model.rk4Step(x, o.command, 0.1, 10);
    const double um2 = next.u + n.normal(noise), wm2 = next.omega + n.normal(noise);
    id.add(um, wm, o.command, um2, wm2);
    x = next;
    um = um2;
    wm = wm2;
  }
  if (x_io) *x_io = x;
}

}  // namespace

TEST(ThetaIdentifier, RecoversALoadedRobotsTheta) {
  ThetaIdentifier id(Theta::nominal(), 0.1);
  drive(id, Theta::loaded(), 60.0);
  const ThetaEstimate e = id.estimate();
  EXPECT_TRUE(e.trusted) << e.trace_u << " " << e.trace_omega;
  RecordProperty("trace_u", std::to_string(e.trace_u));
  RecordProperty("trace_omega", std::to_string(e.trace_omega));
  const Theta& t = Theta::loaded();
  // The discretisation holds the coupling terms over a period: a few per cent on the main ones.
  EXPECT_NEAR(e.theta.theta1, t.theta1, 0.03 * t.theta1);
  EXPECT_NEAR(e.theta.theta2, t.theta2, 0.03 * t.theta2);
  EXPECT_NEAR(e.theta.theta4, t.theta4, 0.03 * t.theta4);
  EXPECT_NEAR(e.theta.theta6, t.theta6, 0.03 * t.theta6);
  EXPECT_NEAR(e.theta.theta3, t.theta3, 0.05);
  EXPECT_NEAR(e.theta.theta5, t.theta5, 0.05);
  RecordProperty("theta1_error_pct",
                 std::to_string(100.0 * std::abs(e.theta.theta1 - t.theta1) / t.theta1));
}

TEST(ThetaIdentifier, NoisyOdometryStillCloseToTheTruth) {
  // lab's odometry noise (0.01 m/s, 0.01 rad/s) on the velocities: within 15 %.
  ThetaIdentifier id(Theta::nominal(), 0.1);
  drive(id, Theta::loaded(), 120.0, 0.0, nullptr, 0.01, 3);
  const ThetaEstimate e = id.estimate();
  const Theta& t = Theta::loaded();
  EXPECT_NEAR(e.theta.theta1, t.theta1, 0.15 * t.theta1);
  EXPECT_NEAR(e.theta.theta4, t.theta4, 0.15 * t.theta4);
  RecordProperty("theta1_noisy", std::to_string(e.theta.theta1));
  RecordProperty("theta1_reported_error", std::to_string(e.error_theta1));
  RecordProperty("trusted", e.trusted ? "yes" : "no");
  // The reported standard error is honest: the true error within 3 of them.
  EXPECT_LE(std::abs(e.theta.theta1 - t.theta1) / t.theta1, 3.0 * e.error_theta1);
}

TEST(ThetaIdentifier, ReportedErrorMatchesTheSpreadOverSeeds) {
  // The relative standard errors the identifier reports (and trusts on) are calibrated: over 30
  // seeds of lab odometry noise, the mean reported error of θ1 and θ2 is within a factor of 2 of
  // the estimates' actual relative spread (the plain-RLS formula σ² P overstated θ1's about 2.5x
  // and never let a good estimate be trusted; a too-small one would trust a bad estimate).
  const int n = 30;
  double m1 = 0, m2 = 0, s1 = 0, s2 = 0, r1 = 0, r2 = 0;
  std::vector<ThetaEstimate> est;
  for (int seed = 1; seed <= n; ++seed) {
    ThetaIdentifier id(Theta::nominal(), 0.1);
    drive(id, Theta::loaded(), 60.0, 0.0, nullptr, 0.01, static_cast<std::uint64_t>(seed));
    est.push_back(id.estimate());
    m1 += est.back().theta.theta1 / n;
    m2 += est.back().theta.theta2 / n;
    r1 += est.back().error_theta1 / n;
    r2 += est.back().error_theta2 / n;
  }
  for (const auto& e : est) {
    s1 += (e.theta.theta1 - m1) * (e.theta.theta1 - m1) / (n - 1);
    s2 += (e.theta.theta2 - m2) * (e.theta.theta2 - m2) / (n - 1);
  }
  const double spread1 = std::sqrt(s1) / m1, spread2 = std::sqrt(s2) / m2;
  RecordProperty("theta1_spread", std::to_string(spread1));
  RecordProperty("theta1_reported", std::to_string(r1));
  RecordProperty("theta2_spread", std::to_string(spread2));
  RecordProperty("theta2_reported", std::to_string(r2));
  EXPECT_GT(r1, 0.5 * spread1);
  EXPECT_LT(r1, 2.0 * spread1);
  EXPECT_GT(r2, 0.5 * spread2);
  EXPECT_LT(r2, 2.0 * spread2);
}

TEST(ThetaIdentifier, BoundedAndUntrustedWithoutExcitation) {
  // A straight line at constant speed: only the steady state uc/θ4 is seen.
  ThetaIdentifier id(Theta::nominal(), 0.1);
  const DynamicModel model(ModelParams{Theta::loaded(), 0.2});
  State x{0.0, 0.0, 0.0, 0.3 / Theta::loaded().theta4 * 1.0, 0.0};
  const Command c{0.3, 0.0};
  for (int k = 0; k < 3000; ++k) {
    const State next = model.rk4Step(x, c, 0.1, 10);
    id.add(x.u, x.omega, c, next.u, next.omega);
    x = next;
  }
  const ThetaEstimate e = id.estimate();
  EXPECT_FALSE(e.trusted);
  EXPECT_LE(e.trace_u, IdentificationParams{}.max_trace * (1.0 + 1e-9));
  EXPECT_TRUE(std::isfinite(e.theta.theta1) && std::isfinite(e.theta.theta4));
  const Theta fallback = id.thetaOrPrior();
  EXPECT_EQ(fallback.theta1, Theta::nominal().theta1);
}

TEST(ThetaIdentifier, FollowsAChangeOfLoad) {
  ThetaIdentifier id(Theta::nominal(), 0.1);
  State x{0.5, 0.0, 0.0, 0.0, 0.0};
  drive(id, Theta::laser(), 60.0, 0.0, &x);
  EXPECT_NEAR(id.estimate().theta.theta1, Theta::laser().theta1, 0.05 * Theta::laser().theta1);
  drive(id, Theta::loaded(), 60.0, 60.0, &x);  // the load goes on at t = 60 s
  const ThetaEstimate e = id.estimate();
  EXPECT_TRUE(e.trusted);
  EXPECT_NEAR(e.theta.theta1, Theta::loaded().theta1, 0.05 * Theta::loaded().theta1);
}

TEST(ThetaIdentifier, RejectsBadParametersAndInput) {
  IdentificationParams p;
  p.forgetting = 1.5;
  EXPECT_THROW(ThetaIdentifier(Theta::nominal(), 0.1, p), InvalidParameter);
  EXPECT_THROW(ThetaIdentifier(Theta::nominal(), 0.0), InvalidParameter);
  ThetaIdentifier id(Theta::nominal(), 0.1);
  id.add(std::nan(""), 0.0, Command{0.3, 0.0}, 0.1, 0.0);
  EXPECT_EQ(id.estimate().samples, 0);
}
