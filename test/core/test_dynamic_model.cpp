// Tests of the dynamic model, eqs. (1) and (2), and of its integrators.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include "pioneer_tracking/core/dynamic_model.hpp"

using namespace pioneer_tracking;

TEST(Theta, NamedSetsHaveThePublishedValues) {
  const Theta n = Theta::named("nominal");
  EXPECT_EQ(n.theta1, 0.24089);
  EXPECT_EQ(n.theta2, 0.2424);
  EXPECT_EQ(n.theta3, -0.00093603);
  EXPECT_EQ(n.theta4, 0.99629);
  EXPECT_EQ(n.theta5, -0.0037256);
  EXPECT_EQ(n.theta6, 1.0915);
  const Theta l = Theta::named("laser");
  EXPECT_EQ(l.theta1, 0.2604);
  EXPECT_EQ(l.theta5, 0.0026);
  const Theta h = Theta::named("loaded");
  EXPECT_EQ(h.theta1, 0.5338);
  EXPECT_EQ(h.theta6, 1.0590);
  for (const auto& name : Theta::names()) EXPECT_TRUE(Theta::named(name).validate().empty());
  EXPECT_THROW(Theta::named("heavy"), InvalidParameter);
}

// Eq. (1) term by term, with the erratum applied (1/θ2 in the ω row).
// Eq. (1) at one state against values worked out by hand (nominal θ, a = 0.2 m; state
// x = y = ψ = 0, u = 0.4 m/s, ω = 0.5 rad/s; command uc = 0.5 m/s, ωc = 0.6 rad/s):
//   ẋ = u cos 0 − a ω sin 0 = 0.4,  ẏ = u sin 0 + a ω cos 0 = 0.1,  ψ̇ = 0.5,
//   u̇ = (θ3 ω² − θ4 u + uc)/θ1 = (−0.00093603·0.25 − 0.99629·0.4 + 0.5)/0.24089
//     = 0.420316295819669,
//   ω̇ = (−θ5 u ω − θ6 ω + ωc)/θ2 = (0.0037256·0.2 − 1.0915·0.5 + 0.6)/0.2424 = 0.226877557755776;
// and the disturbance of eq. (1) adds as it is.
TEST(DynamicModel, DerivativeMatchesHandValues) {
  const DynamicModel m(ModelParams{});
  const State r = m.derivative(State{0.0, 0.0, 0.0, 0.4, 0.5}, Command{0.5, 0.6});
  EXPECT_NEAR(r.x, 0.4, 1e-15);
  EXPECT_NEAR(r.y, 0.1, 1e-15);
  EXPECT_NEAR(r.psi, 0.5, 1e-15);
  EXPECT_NEAR(r.u, 0.420316295819669, 1e-13);
  EXPECT_NEAR(r.omega, 0.226877557755776, 1e-13);
  const State rd = m.derivative(State{0.0, 0.0, 0.0, 0.4, 0.5}, Command{0.5, 0.6},
                                Disturbance{0.01, -0.02, 0.03, -0.04});
  EXPECT_NEAR(rd.x - r.x, 0.01, 1e-15);
  EXPECT_NEAR(rd.y - r.y, -0.02, 1e-15);
  EXPECT_NEAR(rd.u - r.u, 0.03, 1e-15);
  EXPECT_NEAR(rd.omega - r.omega, -0.04, 1e-15);
  // At ψ = π/2 the point's velocity turns with the heading: ẋ = −a ω, ẏ = u.
  const State q = m.derivative(State{0.0, 0.0, M_PI / 2.0, 0.4, 0.5}, Command{});
  EXPECT_NEAR(q.x, -0.1, 1e-15);
  EXPECT_NEAR(q.y, 0.4, 1e-15);
}

TEST(DynamicModel, EulerStepIsEquationTwo) {
  const DynamicModel m(ModelParams{});
  const State s{0.1, 0.2, -0.3, 0.4, 0.5};
  const Command c{0.3, -0.2};
  const double To = 0.1;
  const State r = m.derivative(s, c);
  const State n = m.eulerStep(s, c, To);
  EXPECT_DOUBLE_EQ(n.x, s.x + To * r.x);
  EXPECT_DOUBLE_EQ(n.y, s.y + To * r.y);
  EXPECT_DOUBLE_EQ(n.psi, s.psi + To * r.psi);
  EXPECT_DOUBLE_EQ(n.u, s.u + To * r.u);
  EXPECT_DOUBLE_EQ(n.omega, s.omega + To * r.omega);
}

// RK4 against the closed-form solution for ω = 0 and a constant uc:
//   u(t) = uc/θ4 + (u0 − uc/θ4) e^{−θ4 t/θ1},
//   x(t) = x0 + (uc/θ4) t + (u0 − uc/θ4)(θ1/θ4)(1 − e^{−θ4 t/θ1})   (ψ = 0).
// RK4's local error on this linear ODE is ≈ (λh)^5/120 per sub-step with λ = θ4/θ1 ≈ 4.1 /s:
// ≈ 1e-9 of |u| for h = 10 ms and 1e4 times smaller for h = 1 ms, hence the two tolerances.
TEST(DynamicModel, Rk4MatchesClosedFormStraightLine) {
  for (const auto& name : Theta::names()) {
    for (const auto& [substeps, tol] : {std::pair<int, double>{10, 1e-8}, {100, 1e-12}}) {
      ModelParams mp;
      mp.theta = Theta::named(name);
      const DynamicModel m(mp);
      const double t1 = mp.theta.theta1, t4 = mp.theta.theta4;
      const double uc = 0.4, u0 = 0.1, x0 = -0.3;
      State s{x0, 0.0, 0.0, u0, 0.0};
      const double To = 0.1;
      for (int k = 1; k <= 50; ++k) {
        s = m.rk4Step(s, Command{uc, 0.0}, To, substeps);
        const double t = k * To;
        const double uinf = uc / t4, e = std::exp(-t4 * t / t1);
        EXPECT_NEAR(s.u, uinf + (u0 - uinf) * e, tol) << name << " t " << t;
        EXPECT_NEAR(s.x, x0 + uinf * t + (u0 - uinf) * (t1 / t4) * (1.0 - e), tol)
            << name << " t " << t;
        EXPECT_EQ(s.y, 0.0);
        EXPECT_EQ(s.omega, 0.0);
      }
    }
  }
}

// RK4 is fourth order: halving the sub-step shrinks the error ~16×; Euler (eq. 2) only ~2×.
TEST(DynamicModel, Rk4ConvergesAtFourthOrder) {
  const DynamicModel m(ModelParams{});
  const State s0{0.0, 0.0, 0.3, 0.2, 0.4};
  const Command c{0.5, -0.6};
  const State ref = m.rk4Step(s0, c, 2.0, 4000);
  auto err = [&](int n) {
    const State r = m.rk4Step(s0, c, 2.0, n);
    return std::hypot(r.x - ref.x, r.y - ref.y);
  };
  // Observed order log2(e(n)/e(2n)) on the way to the asymptotic 4.
  const double order = std::log2(err(40) / err(80));
  EXPECT_GT(order, 3.8);
  EXPECT_LT(order, 4.2);
  // Euler (eq. 2) for comparison is first order.
  auto euler = [&](int n) {
    State r = s0;
    for (int i = 0; i < n; ++i) r = m.eulerStep(r, c, 2.0 / n);
    return std::hypot(r.x - ref.x, r.y - ref.y);
  };
  const double euler_order = std::log2(euler(400) / euler(800));
  EXPECT_GT(euler_order, 0.9);
  EXPECT_LT(euler_order, 1.1);
}

TEST(DynamicModel, RejectsInvalidParameters) {
  ModelParams mp;
  mp.a = 0.0;
  EXPECT_THROW(DynamicModel{mp}, InvalidParameter);
  mp = ModelParams{};
  mp.theta.theta2 = -0.1;
  try {
    DynamicModel m(mp);
    FAIL() << "accepted theta2 < 0";
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("theta2"), std::string::npos) << e.what();
  }
}
