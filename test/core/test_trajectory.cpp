// Trajectory tests: derivatives against finite differences for every type, the paper's
// parameters, clamping at the ends, and rejection of bad specifications.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>

#include "pioneer_tracking/core/parameters.hpp"
#include "pioneer_tracking/core/trajectory.hpp"

using namespace pioneer_tracking;

namespace {

// Central differences of position and velocity at interior times, avoiding `avoid` (corners).
void expectConsistentDerivatives(const Trajectory& tr, const std::vector<double>& avoid = {}) {
  const double h = 1e-5;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ut(0.01 * tr.duration(), 0.99 * tr.duration());
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    const double t = ut(rng);
    bool near_corner = false;
    for (double c : avoid) near_corner |= std::abs(t - c) < 10 * h;
    if (near_corner) continue;
    const TrajectorySample s = tr.sample(t);
    const Vec2 dp = (tr.sample(t + h).p - tr.sample(t - h).p) / (2 * h);
    const Vec2 dv = (tr.sample(t + h).v - tr.sample(t - h).v) / (2 * h);
    EXPECT_NEAR((dp - s.v).norm(), 0.0, 1e-7) << tr.describe() << " t " << t;
    EXPECT_NEAR((dv - s.a).norm(), 0.0, 1e-6) << tr.describe() << " t " << t;
    ++checked;
  }
  EXPECT_GT(checked, 250);
}

}  // namespace

TEST(Trajectory, CircleDerivativesAndPaperSpeed) {
  const TrajectoryPtr c = makeCircle(CircleSpec{});
  expectConsistentDerivatives(*c);
  // Paper, Fig. 3: r = 0.6 m, ω_r = 38.2 °/s → u_ref = r·ω_r ≈ 0.4 m/s, ω_ref = ω_r.
  const ReferenceVelocities rv = referenceVelocities(c->sample(3.0));
  EXPECT_NEAR(rv.u, 0.6 * 38.2 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR(rv.u, 0.4, 0.001);
  EXPECT_NEAR(rv.omega, 38.2 * M_PI / 180.0, 1e-12);
  EXPECT_NEAR((c->position(0.0) - Vec2(0.6, 0.0)).norm(), 0.0, 1e-15);
}

TEST(Trajectory, EightDerivativesAndShape) {
  const TrajectoryPtr e = makeEight(EightSpec{});
  expectConsistentDerivatives(*e);
  // x = r sin(ω t), y = r cos(ω t / 2): starts at (0, r), one eight in 4π/ω.
  EXPECT_NEAR((e->position(0.0) - Vec2(0.0, 0.8)).norm(), 0.0, 1e-15);
  const double w = 21.49 * M_PI / 180.0;
  EXPECT_NEAR(e->duration(), 4 * M_PI / w, 1e-12);
  EXPECT_NEAR((e->position(M_PI / w) - Vec2(0.0, 0.0)).norm(), 0.0, 1e-12);  // the crossing
}

TEST(Trajectory, LineDerivativesAndEnd) {
  const TrajectoryPtr l = makeLine(LineSpec{Vec2(0, 0), Vec2(5.5, 5.5), 0.4});
  expectConsistentDerivatives(*l);
  const double len = std::sqrt(2.0) * 5.5;
  EXPECT_NEAR(l->duration(), len / 0.4, 1e-12);
  EXPECT_NEAR(l->sample(1.0).v.norm(), 0.4, 1e-12);
  EXPECT_TRUE(l->sample(1.0).a.isZero());
  // Held at the end with zero velocity; held at the start before t = 0.
  const TrajectorySample end = l->sample(l->duration() + 5.0);
  EXPECT_NEAR((end.p - Vec2(5.5, 5.5)).norm(), 0.0, 1e-12);
  EXPECT_TRUE(end.v.isZero());
  EXPECT_TRUE(l->sample(-1.0).v.isZero());
  EXPECT_TRUE(l->sample(NAN).p.allFinite());
  EXPECT_TRUE(l->finished(l->duration()));
  EXPECT_FALSE(l->finished(0.5 * l->duration()));
}

TEST(Trajectory, PolylineDerivativesAwayFromCorners) {
  PolylineSpec s;
  s.waypoints = {Vec2(0, 0), Vec2(2, 0), Vec2(2, 1), Vec2(0, 3)};
  s.speed = 0.25;
  const TrajectoryPtr p = makePolyline(s);
  const double l1 = 2.0, l2 = 1.0, l3 = std::sqrt(8.0);
  EXPECT_NEAR(p->duration(), (l1 + l2 + l3) / 0.25, 1e-12);
  expectConsistentDerivatives(*p, {l1 / 0.25, (l1 + l2) / 0.25});
  EXPECT_NEAR((p->position(l1 / 0.25) - Vec2(2, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((p->position((l1 + l2) / 0.25 + 1.0) -
               Vec2(2.0 - 0.25 / std::sqrt(2.0), 1.0 + 0.25 / std::sqrt(2.0)))
                  .norm(),
              0.0, 1e-12);
}

TEST(Trajectory, CsvSplineDerivativesAndInterpolation) {
  // Samples of a smooth curve; the spline passes through them and is C2.
  std::string csv = "# t, x, y\nt,x,y\n";
  for (int i = 0; i <= 40; ++i) {
    const double t = 0.5 * i;
    csv += std::to_string(t) + ", " + std::to_string(std::sin(0.2 * t)) + ", " +
           std::to_string(0.1 * t) + "\n";
  }
  const auto pts = parseTrajectoryCsv(csv, "inline");
  ASSERT_EQ(pts.size(), 41u);
  const TrajectoryPtr s = makeSpline(pts, "inline");
  expectConsistentDerivatives(*s);
  for (const auto& p : pts) EXPECT_NEAR((s->position(p.t) - p.p).norm(), 0.0, 1e-12);
  EXPECT_NEAR(s->duration(), 20.0, 1e-12);
  // Close to the underlying curve between the knots.
  EXPECT_NEAR(s->position(5.25).x(), std::sin(0.2 * 5.25), 1e-4);
}

TEST(Trajectory, CsvFromFileAndTimeShift) {
  const std::string path = ::testing::TempDir() + "/traj.csv";
  {
    std::ofstream f(path);
    f << "10.0,0,0\n11.0,1,0\r\n12.0,1,1\n";
  }
  const TrajectoryPtr s = loadCsvTrajectory(path);
  EXPECT_NEAR(s->duration(), 2.0, 1e-12);  // starts at the first time, shifted to 0
  EXPECT_NEAR((s->position(1.0) - Vec2(1, 0)).norm(), 0.0, 1e-12);
  EXPECT_THROW(loadCsvTrajectory(path + ".missing"), std::runtime_error);
}

TEST(Trajectory, CsvRejectsMalformedInput) {
  auto message = [](const std::string& text) {
    try {
      parseTrajectoryCsv(text, "f.csv");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("0,0,0\n1,1,x\n"), "f.csv:2: not a number in '1,1,x' (expected t, x, y)");
  EXPECT_EQ(message("0,0,0\n1,1\n"), "f.csv:2: expected 3 columns t, x, y, found 2");
  EXPECT_EQ(message("0,0,0\n1,nan,0\n"), "f.csv:2: value is not finite");
  EXPECT_EQ(message("0,0,0\n0,1,0\n"), "f.csv:2: time 0 s is not after the previous 0 s");
  EXPECT_EQ(message("t,x,y\n0,0,0\n"), "f.csv:2: need at least 2 data rows t, x, y, found 1");
  EXPECT_EQ(message(""), "f.csv:1: need at least 2 data rows t, x, y, found 0");
}

TEST(Trajectory, FactoriesRejectBadSpecsNamingTheField) {
  auto message = [](auto fn) {
    try {
      fn();
    } catch (const InvalidParameter& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CircleSpec c;
  c.radius = -1.0;
  EXPECT_NE(message([&] { makeCircle(c); }).find("circle/radius"), std::string::npos);
  c = CircleSpec{};
  c.angular_rate = 0.0;
  EXPECT_NE(message([&] { makeCircle(c); }).find("circle/angular_rate"), std::string::npos);
  c = CircleSpec{};
  c.duration = NAN;
  EXPECT_NE(message([&] { makeCircle(c); }).find("circle/duration"), std::string::npos);
  EightSpec e;
  e.radius = 0.0;
  EXPECT_NE(message([&] { makeEight(e); }).find("eight/radius"), std::string::npos);
  LineSpec l;
  l.end = l.start;
  EXPECT_NE(message([&] { makeLine(l); }).find("line/end"), std::string::npos);
  l = LineSpec{};
  l.speed = 0.0;
  EXPECT_NE(message([&] { makeLine(l); }).find("line/speed"), std::string::npos);
  PolylineSpec p;
  p.waypoints = {Vec2(0, 0)};
  EXPECT_NE(message([&] { makePolyline(p); }).find("polyline/waypoints"), std::string::npos);
  p.waypoints = {Vec2(0, 0), Vec2(0, 0)};
  EXPECT_NE(message([&] { makePolyline(p); }).find("polyline/waypoints[1]"), std::string::npos);
  EXPECT_NE(message([&] {
              makeSpline({{0.0, Vec2(0, 0)}, {0.0, Vec2(1, 0)}});
            }).find("spline"),
            std::string::npos);
}

TEST(Trajectory, ReferenceVelocitiesAtRestAreZero) {
  const ReferenceVelocities r = referenceVelocities(TrajectorySample{});
  EXPECT_EQ(r.u, 0.0);
  EXPECT_EQ(r.omega, 0.0);
  EXPECT_EQ(r.psi, 0.0);
}
