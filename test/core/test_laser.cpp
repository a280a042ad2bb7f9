// Tests of the laser model: exact ranges against analytic distances, the angular culling against
// a brute-force cast, the noise statistics and determinism, and parameter validation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "pioneer_tracking/sim/laser.hpp"

using namespace pioneer_tracking;

namespace {

// Square room |x| ≤ h, |y| ≤ h made of 4 wall segments.
std::vector<Shape> squareRoom(double h) {
  return {Shape::segment({-h, -h}, {h, -h}), Shape::segment({h, -h}, {h, h}),
          Shape::segment({h, h}, {-h, h}), Shape::segment({-h, h}, {-h, -h})};
}

// Analytic distance from p along d to the walls of the square room: (wall − p) / cos, per axis.
double roomDistance(double h, const Vec2& p, const Vec2& d) {
  double t = kInf;
  if (d.x() > 0.0) t = std::min(t, (h - p.x()) / d.x());
  if (d.x() < 0.0) t = std::min(t, (-h - p.x()) / d.x());
  if (d.y() > 0.0) t = std::min(t, (h - p.y()) / d.y());
  if (d.y() < 0.0) t = std::min(t, (-h - p.y()) / d.y());
  return t;
}

// Analytic first hit of the ray p + t·d on a circle, +inf when it misses (p outside).
double circleDistance(const Vec2& c, double r, const Vec2& p, const Vec2& d) {
  const Vec2 v = c - p;
  const double b = v.dot(d);
  const double h = v.x() * d.y() - v.y() * d.x();
  if (b <= 0.0 || std::abs(h) > r) return kInf;
  return b - std::sqrt(r * r - h * h);
}

// The definition of castExact without any culling: every beam against every shape.
std::vector<double> bruteForce(const LaserModel& m, const Pose2& pose,
                               const std::vector<Shape>& shapes) {
  std::vector<double> out(m.params().beams, kInf);
  for (int i = 0; i < m.params().beams; ++i) {
    const Vec2 d = m.beamDirection(pose, i);
    for (const Shape& s : shapes) out[i] = std::min(out[i], rayCast(pose.position(), d, s));
    if (out[i] > m.params().range_max) out[i] = kInf;
  }
  return out;
}

std::string rejectionMessage(const LaserParams& p) {
  try {
    LaserModel m(p);
  } catch (const InvalidParameter& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST(LaserParams, DefaultsValidateAndTableIsDocumented) {
  EXPECT_TRUE(LaserParams{}.validate().empty());
  const auto& table = LaserParams::params();
  ASSERT_EQ(table.size(), 7u);
  for (const auto& s : table) {
    EXPECT_FALSE(s.doc.empty()) << s.name;
    for (const auto& other : table) {
      if (&other != &s) {
        EXPECT_NE(other.name, s.name);
      }
    }
  }
  EXPECT_EQ(findParam(table, "beams")->type, ParamType::kInt);
  EXPECT_EQ(findParam(table, "range_max")->unit, "m");
  EXPECT_EQ(findParam(table, "angle_min")->unit, "rad");
  EXPECT_EQ(findParam(table, "rate")->unit, "Hz");
}

TEST(LaserParams, InvalidParametersRejectedWithTheirName) {
  LaserParams p;
  p.beams = 1;
  EXPECT_TRUE(contains(rejectionMessage(p), "'beams'")) << rejectionMessage(p);
  p = LaserParams{};
  p.beams = 10001;
  EXPECT_TRUE(contains(rejectionMessage(p), "'beams'"));

  for (const double amin : {1.0, 0.5}) {
    p = LaserParams{};
    p.angle_min = amin;
    p.angle_max = 0.5;
    const std::string m = rejectionMessage(p);
    EXPECT_TRUE(contains(m, "'angle_max'") && contains(m, "angle_min")) << m;
  }
  p = LaserParams{};
  p.angle_min = -4.0;
  EXPECT_TRUE(contains(rejectionMessage(p), "'angle_min'"));

  for (const double rmax : {4.0, 5.0}) {
    p = LaserParams{};
    p.range_min = 5.0;
    p.range_max = rmax;
    const std::string m = rejectionMessage(p);
    EXPECT_TRUE(contains(m, "'range_max'") && contains(m, "range_min")) << m;
  }
  p = LaserParams{};
  p.range_max = 0.0;
  EXPECT_TRUE(contains(rejectionMessage(p), "'range_max'"));

  // NaN in every floating-point parameter is rejected and named.
  for (const auto& spec : LaserParams::params()) {
    if (spec.type != ParamType::kDouble) continue;
    p = LaserParams{};
    spec.set(p, std::nan(""));
    const std::string m = rejectionMessage(p);
    EXPECT_TRUE(contains(m, "'" + spec.name + "'") && contains(m, "nan")) << spec.name << ": " << m;
  }
  EXPECT_THROW(LaserModel{p}, InvalidParameter);
}

TEST(LaserModel, SquareRoomRangesAreAnalytic) {
  const double h = 5.0;
  const std::vector<Shape> room = squareRoom(h);
  for (const bool full_circle : {false, true}) {
    LaserParams p;
    p.beams = 361;
    p.range_max = 20.0;
    if (full_circle) {
      p.angle_min = -M_PI;
      p.angle_max = M_PI;
    }
    const LaserModel m(p);
    for (const Pose2& pose : {Pose2{1.0, -0.5, 0.3}, Pose2{-3.2, 4.1, -2.7}, Pose2{0, 0, 7.0}}) {
      std::vector<double> ranges;
      m.castExact(pose, room, ranges);
      ASSERT_EQ(ranges.size(), 361u);
      for (int i = 0; i < p.beams; ++i) {
        // The analytic direction: yaw + angle_min + i·increment.
        const double a = pose.yaw + p.angle_min + i * p.angleIncrement();
        const Vec2 d(std::cos(a), std::sin(a));
        EXPECT_NEAR(ranges[i], roomDistance(h, pose.position(), d), 1e-9) << "beam " << i;
      }
    }
  }
}

TEST(LaserModel, BeamsBeyondRangeMaxAreInf) {
  const double h = 5.0;
  LaserParams p;
  p.beams = 361;
  p.angle_min = -M_PI;
  p.angle_max = M_PI;
  p.range_max = 6.0;
  const LaserModel m(p);
  const Pose2 pose{0.0, 0.0, 0.1};
  std::vector<double> ranges;
  m.castExact(pose, squareRoom(h), ranges);
  int inf = 0;
  int finite = 0;
  for (int i = 0; i < p.beams; ++i) {
    const double a = pose.yaw + p.angle_min + i * p.angleIncrement();
    const double t = roomDistance(h, pose.position(), {std::cos(a), std::sin(a)});
    if (std::abs(t - p.range_max) < 1e-9) continue;
    if (t > p.range_max) {
      EXPECT_EQ(ranges[i], kInf) << "beam " << i;
      ++inf;
    } else {
      EXPECT_NEAR(ranges[i], t, 1e-9) << "beam " << i;
      ++finite;
    }
  }
  // Towards the corners (5√2 ≈ 7.07 m) beams are beyond 6 m; towards the faces they are not.
  EXPECT_GT(inf, 50);
  EXPECT_GT(finite, 50);
  // An empty world: nothing in range anywhere.
  m.castExact(pose, {}, ranges);
  for (double r : ranges) EXPECT_EQ(r, kInf);
}

TEST(LaserModel, CircleObstacleGivesAnalyticRange) {
  const double h = 5.0;
  std::vector<Shape> world = squareRoom(h);
  const Pose2 pose{0.5, -1.0, 0.2};
  const Vec2 c = pose.apply({2.0, 0.0});  // 2 m straight ahead of the laser
  const double r = 0.3;
  world.push_back(Shape::circle(c, r));
  LaserParams p;  // 181 beams over [−π/2, π/2]: beam 90 looks straight ahead
  const LaserModel m(p);
  std::vector<double> ranges;
  m.castExact(pose, world, ranges);
  EXPECT_NEAR(ranges[90], 2.0 - r, 1e-9);
  int on_circle = 0;
  for (int i = 0; i < p.beams; ++i) {
    const Vec2 d = m.beamDirection(pose, i);
    const double tc = circleDistance(c, r, pose.position(), d);
    const Vec2 v = c - pose.position();
    if (std::abs(std::abs(v.x() * d.y() - v.y() * d.x()) - r) < 1e-6) continue;  // tangent
    if (tc < kInf) ++on_circle;
    EXPECT_NEAR(ranges[i], std::min(tc, roomDistance(h, pose.position(), d)), 1e-9) << i;
  }
  // The circle subtends 2·asin(0.3 / 2) ≈ 17.3°: 17 one-degree beams.
  EXPECT_EQ(on_circle, 17);
}

// A circle moved by the caller between two scans: the range follows the analytic distance.
TEST(LaserModel, MovingCircleFollowedBetweenScans) {
  LaserParams p;
  const LaserModel m(p);
  const Pose2 pose{0.0, 0.0, 0.0};
  std::vector<double> ranges;
  for (const double t : {0.0, 1.5}) {
    const Shape c = Shape::circle({3.0 - 0.8 * t, 0.1 * t}, 0.25);
    m.castExact(pose, {c}, ranges);
    EXPECT_NEAR(ranges[90], c.center.x() - std::sqrt(0.25 * 0.25 - c.center.y() * c.center.y()),
                1e-9);
  }
}

TEST(LaserModel, CullingMatchesBruteForce) {
  std::mt19937_64 rng(12345);
  auto uni = [&](double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng); };
  int culled_worlds_with_hits = 0;
  for (int trial = 0; trial < 400; ++trial) {
    LaserParams p;
    p.beams = std::uniform_int_distribution<>(2, 400)(rng);
    double a0 = uni(-M_PI, M_PI);
    double a1 = uni(-M_PI, M_PI);
    if (a0 > a1) std::swap(a0, a1);
    if (trial % 5 == 0) {
      a0 = -M_PI;
      a1 = M_PI;
    }
    if (a1 - a0 < 1e-3) continue;
    p.angle_min = a0;
    p.angle_max = a1;
    p.range_max = uni(1.0, 20.0);
    const LaserModel m(p);

    const double hx = uni(2.0, 8.0);
    const double hy = uni(2.0, 8.0);
    std::vector<Shape> world = {
        Shape::segment({-hx, -hy}, {hx, -hy}), Shape::segment({hx, -hy}, {hx, hy}),
        Shape::segment({hx, hy}, {-hx, hy}), Shape::segment({-hx, hy}, {-hx, -hy})};
    const int boxes = std::uniform_int_distribution<>(0, 4)(rng);
    for (int k = 0; k < boxes; ++k) {
      world.push_back(
          Shape::box({uni(-hx, hx), uni(-hy, hy)}, uni(0.1, 2.0), uni(0.1, 2.0), uni(-M_PI, M_PI)));
    }
    const int circles = std::uniform_int_distribution<>(0, 10)(rng);
    for (int k = 0; k < circles; ++k) {
      world.push_back(Shape::circle({uni(-hx, hx), uni(-hy, hy)}, uni(0.05, 1.0)));
    }
    world.push_back(Shape::segment({uni(-hx, hx), uni(-hy, hy)}, {uni(-hx, hx), uni(-hy, hy)}));
    world.push_back(Shape::polygon({{uni(-hx, hx), uni(-hy, hy)},
                                    {uni(-hx, hx), uni(-hy, hy)},
                                    {uni(-hx, hx), uni(-hy, hy)}}));
    // Also far outside the room, and with an unwrapped yaw.
    const Pose2 pose{uni(-hx - 3.0, hx + 3.0), uni(-hy - 3.0, hy + 3.0), uni(-10.0, 10.0)};

    std::vector<double> ranges;
    m.castExact(pose, world, ranges);
    const std::vector<double> expected = bruteForce(m, pose, world);
    ASSERT_EQ(ranges.size(), expected.size());
    bool any_finite = false;
    for (size_t i = 0; i < ranges.size(); ++i) {
      EXPECT_EQ(ranges[i], expected[i]) << "trial " << trial << " beam " << i;
      any_finite = any_finite || std::isfinite(ranges[i]);
    }
    if (any_finite) ++culled_worlds_with_hits;
  }
  EXPECT_GT(culled_worlds_with_hits, 300);
}

// The special cases of the culling: the laser on a wall, on its line, at or near an end point,
// inside a box or a circle, on their boundaries.
TEST(LaserModel, CullingMatchesBruteForceInContact) {
  LaserParams p;
  p.beams = 361;
  p.angle_min = -M_PI;
  p.angle_max = M_PI;
  p.range_max = 30.0;
  const LaserModel m(p);
  const std::vector<Shape> world = {
      Shape::segment({-2.0, 1.0}, {3.0, 1.0}), Shape::segment({3.0, 1.0}, {3.0, 4.0}),
      Shape::segment({-1.0, -1.0}, {2.0, 2.0}), Shape::box({-3.0, -2.0}, 1.0, 2.0, 0.5),
      Shape::circle({4.0, -2.0}, 0.7)};
  const std::vector<Vec2> origins = {
      {0.0, 1.0},  {3.0, 1.0},        {-2.0, 1.0},        {-5.0, 1.0},
      {8.0, 1.0},  {0.0, 1.0 + 1e-7}, {3.0 + 1e-4, 1.0},  {3.0 + 1e-2, 1.0 - 1e-2},
      {0.5, 0.5},  {5.0, 5.0},        {-3.0, -2.0},       {-3.5, -2.0},
      {4.0, -2.0}, {4.7, -2.0},       {3.0, 4.0 + 1e-12}, {-1.0 - 1e-3, -1.0}};
  for (const Vec2& o : origins) {
    for (const double yaw : {0.0, 0.25, M_PI / 2.0, -3.0}) {
      const Pose2 pose{o.x(), o.y(), yaw};
      std::vector<double> ranges;
      m.castExact(pose, world, ranges);
      const std::vector<double> expected = bruteForce(m, pose, world);
      for (size_t i = 0; i < ranges.size(); ++i) {
        EXPECT_EQ(ranges[i], expected[i]) << o.transpose() << " yaw " << yaw << " beam " << i;
      }
    }
  }
}

TEST(LaserModel, ScanNoiseHasZeroMeanAndSigma) {
  LaserParams p;
  p.beams = 361;
  p.noise_sigma = 0.01;
  p.range_max = 20.0;
  const LaserModel m(p);
  const Pose2 pose{0.3, 0.2, 0.4};
  std::vector<Shape> world = squareRoom(5.0);
  world.push_back(Shape::circle({2.0, 2.0}, 0.4));
  std::vector<double> exact;
  m.castExact(pose, world, exact);
  NoiseSource noise(7);
  std::vector<double> ranges;
  double sum = 0.0;
  double sum2 = 0.0;
  long n = 0;
  for (int k = 0; k < 300; ++k) {
    m.scan(pose, world, noise, ranges);
    for (size_t i = 0; i < ranges.size(); ++i) {
      ASSERT_TRUE(std::isfinite(exact[i]));
      const double e = ranges[i] - exact[i];
      sum += e;
      sum2 += e * e;
      ++n;
    }
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_LT(std::abs(mean), 5.0 * p.noise_sigma / std::sqrt(n)) << mean;
  EXPECT_LT(std::abs(sd - p.noise_sigma), 5.0 * p.noise_sigma / std::sqrt(2.0 * n)) << sd;
}

// Exactly one draw per finite beam, in beam order; +inf beams draw nothing and stay +inf; noisy
// ranges are clamped to [range_min, range_max].
TEST(LaserModel, ScanDrawsOnePerFiniteBeamAndClamps) {
  LaserParams p;
  p.noise_sigma = 0.5;
  p.range_min = 0.2;
  p.range_max = 3.0;
  const LaserModel m(p);
  // A wall 0.25 m ahead on the left, one just below range_max on the right, nothing elsewhere.
  const std::vector<Shape> world = {Shape::segment({0.25, 0.0}, {0.25, 0.15}),
                                    Shape::segment({2.9, -3.0}, {2.9, -0.1})};
  const Pose2 pose{0.0, 0.0, 0.0};
  std::vector<double> exact;
  m.castExact(pose, world, exact);
  NoiseSource noise(99);
  NoiseSource reference(99);
  std::vector<double> ranges;
  m.scan(pose, world, noise, ranges);
  int finite = 0;
  bool clamped_low = false;
  bool clamped_high = false;
  for (size_t i = 0; i < ranges.size(); ++i) {
    if (!std::isfinite(exact[i])) {
      EXPECT_EQ(ranges[i], kInf);
      continue;
    }
    ++finite;
    const double raw = exact[i] + p.noise_sigma * reference.normal();
    EXPECT_EQ(ranges[i], std::clamp(raw, p.range_min, p.range_max));
    clamped_low = clamped_low || raw < p.range_min;
    clamped_high = clamped_high || raw > p.range_max;
  }
  EXPECT_GT(finite, 10);
  EXPECT_LT(finite, p.beams - 10);
  EXPECT_TRUE(clamped_low);
  EXPECT_TRUE(clamped_high);
  // Both sources are at the same point of their sequences.
  EXPECT_EQ(noise.normal(), reference.normal());
}

TEST(LaserModel, SameSeedGivesIdenticalScan) {
  LaserParams p;
  p.beams = 361;
  const LaserModel m(p);
  std::vector<Shape> world = squareRoom(3.0);
  world.push_back(Shape::box({1.0, 0.5}, 0.4, 0.6, 0.3));
  const Pose2 pose{-0.5, 0.1, 0.2};
  NoiseSource a(2024);
  NoiseSource b(2024);
  NoiseSource c(2025);
  std::vector<double> ra, rb, rc;
  for (int k = 0; k < 3; ++k) {
    m.scan(pose, world, a, ra);
    m.scan(pose, world, b, rb);
    m.scan(pose, world, c, rc);
    EXPECT_EQ(ra, rb);
    EXPECT_NE(ra, rc);
  }
}
