// The obstacle extraction's shortcuts change no bit: extractObstacles and rememberObstacles (which
// skip square roots and atan2 where the answer is already certain, and find the end-point fit's
// furthest return without a division per return) against the plain algorithm written out here —
// every norm, distance and bearing computed — on random scenes, poses, fields of view (narrower
// and wider than π) and parameters. Equality is bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <utility>
#include <vector>

#include "pioneer_tracking/core/angles.hpp"
#include "pioneer_tracking/core/obstacles.hpp"
#include "pioneer_tracking/core/validators.hpp"
#include "pioneer_tracking/sim/laser.hpp"

using namespace pioneer_tracking;

namespace {

// ---- The plain algorithm (the reference) ----

void plainFit(ObstacleSet& s, std::size_t first, std::size_t last, double tol) {
  std::vector<std::pair<std::size_t, std::size_t>> todo{{first, last}}, done;
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    double worst = -1.0;
    std::size_t at = i;
    const Vec2 a = s.points[i];
    const Vec2 d = s.points[j] - a;
    const double n = d.norm();
    for (std::size_t k = i + 1; k < j; ++k) {
      const Vec2& p = s.points[k];
      const double e = n < 1e-12 ? (p - a).norm()
                                 : std::abs(d.x() * (p.y() - a.y()) - d.y() * (p.x() - a.x())) / n;
      if (e > worst) {
        worst = e;
        at = k;
      }
    }
    if (worst > tol && at > i && at < j) {
      todo.push_back({at, j});
      todo.push_back({i, at});
    } else {
      done.push_back({i, j});
    }
  }
  for (const auto& [i, j] : done) {
    ObstacleSegment seg;
    seg.first = i;
    seg.last = j;
    seg.a = s.points[i];
    seg.b = s.points[j];
    for (std::size_t k = i; k <= j; ++k) {
      if (k == i && k > first && s.segment[k] != static_cast<std::size_t>(-1)) continue;
      s.segment[k] = s.segments.size();
    }
    s.segments.push_back(seg);
  }
}

bool plainCut(const ObstacleSet& out, const std::vector<Vec2>& laser,
              const std::vector<double>& range, std::size_t begin, std::size_t k, double inc,
              const ObstacleParams& p) {
  const double gap = std::max(p.cluster_gap, p.gap_beams * inc * std::max(range[k], range[k - 1]));
  const double step = (out.points[k] - out.points[k - 1]).norm();
  bool cut = step > gap;
  const auto bearing = [&](std::size_t i) { return std::atan2(laser[i].y(), laser[i].x()); };
  if (cut && k >= begin + 2 && step <= p.wall_length &&
      std::abs(bearing(k) - bearing(k - 1)) <= 1.5 * inc + 1e-9) {
    const Vec2& a = out.points[k - 2];
    const Vec2& b = out.points[k - 1];
    const Vec2 d = b - a;
    const double len = d.norm();
    if (len > 1e-6) {
      const Vec2& q = out.points[k];
      const double off = std::abs(d.x() * (q.y() - a.y()) - d.y() * (q.x() - a.x())) / len;
      if ((q - b).dot(d) > 0.0 && off <= p.split_distance) cut = false;
    }
  }
  return cut;
}

void plainExtract(const std::vector<Vec2>& points_laser, double angle_increment,
                  const Pose2& laser_in_odom, const ObstacleParams& p, ObstacleSet& out,
                  double fov_min, double fov_max) {
  out.clear();
  out.laser_pose = laser_in_odom;
  const double inc = std::isfinite(angle_increment) ? std::abs(angle_increment) : 0.0;
  std::vector<double> range;
  std::vector<Vec2> laser;  // the kept returns in the laser frame
  const PoseTransform to_odom(laser_in_odom);
  for (const Vec2& pl : points_laser) {
    const double r = pl.norm();
    if (!pl.allFinite() || r > p.max_range) continue;
    out.points.push_back(to_odom.apply(pl));
    range.push_back(r);
    laser.push_back(pl);
  }
  const double edge = 2.0 * inc + 1e-9;
  const double lo = fov_min + edge, hi = fov_max - edge;
  const std::size_t n = out.points.size();
  out.segment.assign(n, static_cast<std::size_t>(-1));
  out.cluster.assign(n, 0);
  out.seen.assign(n, out.stamp);
  std::size_t begin = 0;
  for (std::size_t k = 1; k <= n; ++k) {
    if (k != n && !plainCut(out, laser, range, begin, k, inc, p)) continue;
    ObstacleCluster c;
    c.begin = begin;
    c.end = k;
    c.seg_begin = out.segments.size();
    plainFit(out, begin, k - 1, p.split_distance);
    c.seg_end = out.segments.size();
    Vec2 sum = Vec2::Zero();
    for (std::size_t i = begin; i < k; ++i) sum += out.points[i];
    c.centre = sum / static_cast<double>(k - begin);
    for (std::size_t i = begin; i < k; ++i) {
      c.radius = std::max(c.radius, (out.points[i] - c.centre).norm());
      out.cluster[i] = out.clusters.size();
    }
    for (std::size_t s = c.seg_begin; s < c.seg_end; ++s)
      c.wall = c.wall || out.segments[s].length() >= p.wall_length;
    for (std::size_t i = begin; i < k && !c.truncated; ++i) {
      const double b = std::atan2(laser[i].y(), laser[i].x());
      c.truncated = b <= lo || b >= hi;
    }
    out.clusters.push_back(c);
    begin = k;
  }
}

void plainRemember(const ObstacleSet& before, double fov_min, double fov_max,
                   const ObstacleParams& p, ObstacleSet& now) {
  if (p.memory_time <= 0.0 || before.points.empty()) return;
  const Pose2& L = now.laser_pose;
  const Vec2 at = L.position();
  const std::size_t first_point = now.points.size(), first_cluster = now.clusters.size();
  std::vector<std::size_t> seg_map(before.segments.size(), static_cast<std::size_t>(-1));
  std::vector<std::size_t> clu_map(before.clusters.size(), static_cast<std::size_t>(-1));
  for (std::size_t i = 0; i < before.points.size(); ++i) {
    const Vec2& q = before.points[i];
    const double seen = i < before.seen.size() ? before.seen[i] : before.stamp;
    if (!(now.stamp - seen <= p.memory_time) || (q - at).norm() > p.memory_range) continue;
    const double bearing = wrapToPi(std::atan2(q.y() - at.y(), q.x() - at.x()) - L.yaw);
    if (bearing >= fov_min && bearing <= fov_max) continue;
    const std::size_t oc = before.cluster[i], os = before.segment[i];
    if (oc < before.clusters.size() && before.clusters[oc].moving) continue;
    if (oc < clu_map.size() && clu_map[oc] == static_cast<std::size_t>(-1)) {
      clu_map[oc] = now.clusters.size();
      ObstacleCluster c;
      c.begin = c.end = now.points.size();
      c.seg_begin = c.seg_end = now.segments.size();
      c.wall = before.clusters[oc].wall;
      now.clusters.push_back(c);
    }
    if (os < seg_map.size() && seg_map[os] == static_cast<std::size_t>(-1)) {
      seg_map[os] = now.segments.size();
      ObstacleSegment sg;
      sg.first = sg.last = now.points.size();
      sg.a = sg.b = q;
      now.segments.push_back(sg);
    }
    const std::size_t nc = oc < clu_map.size() ? clu_map[oc] : now.clusters.size() - 1;
    const std::size_t ns = os < seg_map.size() ? seg_map[os] : now.segments.size() - 1;
    now.segments[ns].last = now.points.size();
    now.segments[ns].b = q;
    now.push(q, ns, nc, seen);
    now.clusters[nc].end = now.points.size();
    now.clusters[nc].seg_end = std::max(now.clusters[nc].seg_end, ns + 1);
  }
  const std::size_t count = now.clusters.size() - first_cluster;
  std::vector<Vec2> sums(count, Vec2::Zero());
  std::vector<std::size_t> sizes(count, 0);
  for (std::size_t i = first_point; i < now.points.size(); ++i) {
    sums[now.cluster[i] - first_cluster] += now.points[i];
    ++sizes[now.cluster[i] - first_cluster];
  }
  for (std::size_t k = 0; k < count; ++k)
    now.clusters[first_cluster + k].centre =
        sums[k] / static_cast<double>(std::max<std::size_t>(sizes[k], 1));
  for (std::size_t i = first_point; i < now.points.size(); ++i) {
    ObstacleCluster& c = now.clusters[now.cluster[i]];
    c.radius = std::max(c.radius, (now.points[i] - c.centre).norm());
  }
}

// ---- Bit-for-bit comparison ----

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

#define EXPECT_BITS(a, b) EXPECT_EQ(bits(a), bits(b)) << (a) << " vs " << (b)

void expectSame(const ObstacleSet& fast, const ObstacleSet& plain, const char* what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(fast.points.size(), plain.points.size());
  ASSERT_EQ(fast.segment.size(), plain.segment.size());
  ASSERT_EQ(fast.cluster.size(), plain.cluster.size());
  ASSERT_EQ(fast.seen.size(), plain.seen.size());
  ASSERT_EQ(fast.segments.size(), plain.segments.size());
  ASSERT_EQ(fast.clusters.size(), plain.clusters.size());
  for (std::size_t i = 0; i < fast.points.size(); ++i) {
    EXPECT_BITS(fast.points[i].x(), plain.points[i].x());
    EXPECT_BITS(fast.points[i].y(), plain.points[i].y());
    EXPECT_EQ(fast.segment[i], plain.segment[i]) << i;
    EXPECT_EQ(fast.cluster[i], plain.cluster[i]) << i;
    EXPECT_BITS(fast.seen[i], plain.seen[i]);
  }
  for (std::size_t s = 0; s < fast.segments.size(); ++s) {
    const ObstacleSegment &f = fast.segments[s], &g = plain.segments[s];
    EXPECT_EQ(f.first, g.first);
    EXPECT_EQ(f.last, g.last);
    EXPECT_BITS(f.a.x(), g.a.x());
    EXPECT_BITS(f.a.y(), g.a.y());
    EXPECT_BITS(f.b.x(), g.b.x());
    EXPECT_BITS(f.b.y(), g.b.y());
  }
  for (std::size_t c = 0; c < fast.clusters.size(); ++c) {
    const ObstacleCluster &f = fast.clusters[c], &g = plain.clusters[c];
    EXPECT_EQ(f.begin, g.begin);
    EXPECT_EQ(f.end, g.end);
    EXPECT_EQ(f.seg_begin, g.seg_begin);
    EXPECT_EQ(f.seg_end, g.seg_end);
    EXPECT_BITS(f.centre.x(), g.centre.x());
    EXPECT_BITS(f.centre.y(), g.centre.y());
    EXPECT_BITS(f.radius, g.radius);
    EXPECT_EQ(f.wall, g.wall);
    EXPECT_EQ(f.truncated, g.truncated) << c;
  }
}

// ---- Random scenes ----

struct Scene {
  std::vector<Shape> shapes;
  LaserParams laser;
};

Scene randomScene(std::mt19937& rng, double fov, int beams) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Scene s;
  s.laser.beams = beams;
  s.laser.angle_min = -0.5 * fov;
  s.laser.angle_max = 0.5 * fov;
  s.laser.range_min = 0.02;  // (beams nearer than this are "too close": points at range_min)
  const double w = 3.0 + 2.0 * std::abs(U(rng)), h = 2.0 + 1.5 * std::abs(U(rng));
  s.shapes.push_back(Shape::segment({-w, -h}, {w, -h}));  // a room, and things in it
  s.shapes.push_back(Shape::segment({w, -h}, {w, h}));
  s.shapes.push_back(Shape::segment({w, h}, {-w, h}));
  s.shapes.push_back(Shape::segment({-w, h}, {-w, -h}));
  for (int k = 0; k < 6; ++k) {
    const Vec2 c(w * U(rng), h * U(rng));
    if (c.norm() < 0.35) continue;
    if (k % 3 == 0) {
      s.shapes.push_back(Shape::circle(c, 0.05 + 0.2 * std::abs(U(rng))));
    } else if (k % 3 == 1) {
      s.shapes.push_back(Shape::box(c, 0.1 + 0.5 * std::abs(U(rng)), 0.1 + 0.5 * std::abs(U(rng))));
    } else {
      s.shapes.push_back(Shape::segment(c, c + Vec2(U(rng), U(rng))));
    }
  }
  return s;
}

// The points checkScan gives for the scan of `scene` from a laser at `pose` (noisy ranges).
std::vector<Vec2> scanPoints(const Scene& scene, const Pose2& pose, NoiseSource& noise) {
  LaserModel model(scene.laser);
  std::vector<double> r;
  model.scan(pose, scene.shapes, noise, r);
  ScanInput in = scanHeader(scene.laser);
  in.ranges.assign(r.begin(), r.end());
  if (in.ranges.size() > 8) in.ranges[3] = 0.0f;  // a "too close" beam
  std::vector<Vec2> pts;
  EXPECT_EQ(checkScan(in, pts), Reject::kNone);
  return pts;
}

ObstacleParams variant(int v) {
  ObstacleParams p;
  if (v == 1) {
    p.max_range = 8.0;
    p.gap_beams = 12.0;
    p.cluster_gap = 0.05;
    p.memory_range = 4.0;
  } else if (v == 2) {
    p.split_distance = 0.005;
    p.wall_length = 0.3;
    p.memory_time = 10.0;
    p.memory_range = 0.0;  // (only returns at the laser itself)
  }
  return p;
}

}  // namespace

TEST(ObstacleShortcuts, ExtractionIsThePlainAlgorithmBitForBit) {
  std::mt19937 rng(11);
  NoiseSource noise(5);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int clusters = 0, truncated = 0;
  for (const double fov : {1.7, M_PI, 1.5 * M_PI, 2.0 * M_PI - 0.02}) {
    for (int trial = 0; trial < 12; ++trial) {
      const Scene scene = randomScene(rng, fov, trial % 2 ? 361 : 181);
      const Pose2 pose{0.3 * U(rng), 0.3 * U(rng), M_PI * U(rng)};
      const std::vector<Vec2> pts = scanPoints(scene, pose, noise);
      const ScanInput h = scanHeader(scene.laser);
      const ObstacleParams p = variant(trial % 3);
      ObstacleSet fast, plain;
      ObstacleWork work;
      fast.stamp = plain.stamp = 0.25 * trial;
      extractObstacles(pts, h.angle_increment, pose, p, fast, h.angle_min, h.angle_max, &work);
      plainExtract(pts, h.angle_increment, pose, p, plain, h.angle_min, h.angle_max);
      expectSame(fast, plain, "extract");
      clusters += static_cast<int>(plain.clusters.size());
      for (const auto& c : plain.clusters) truncated += c.truncated;
      // With unknown edges (the defaults), and again into the same buffers.
      extractObstacles(pts, h.angle_increment, pose, p, fast, -kInf, kInf, &work);
      plainExtract(pts, h.angle_increment, pose, p, plain, -kInf, kInf);
      expectSame(fast, plain, "extract, no edges");
    }
  }
  EXPECT_GT(clusters, 200);  // the scenes exercise the tests
  EXPECT_GT(truncated, 20);
}

TEST(ObstacleShortcuts, MemoryIsThePlainAlgorithmBitForBit) {
  std::mt19937 rng(12);
  NoiseSource noise(6);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::size_t remembered = 0;
  for (const double fov : {1.7, M_PI, 1.5 * M_PI, 2.0 * M_PI - 0.02}) {
    for (int trial = 0; trial < 12; ++trial) {
      const Scene scene = randomScene(rng, fov, 181);
      const ScanInput h = scanHeader(scene.laser);
      const double fov_min = std::min(h.angle_min, h.angle_max);
      const double fov_max = std::max(h.angle_min, h.angle_max);
      const ObstacleParams p = variant(trial % 3);
      ObstacleWork work;
      // Three scans, the laser turning and moving between them; the memory chained (the second
      // scan's remembered returns are remembered again from the third).
      ObstacleSet before_fast, before_plain;
      Pose2 pose{0.2 * U(rng), 0.2 * U(rng), M_PI * U(rng)};
      for (int step = 0; step < 3; ++step) {
        const std::vector<Vec2> pts = scanPoints(scene, pose, noise);
        ObstacleSet now_fast, now_plain;
        now_fast.stamp = now_plain.stamp = 0.5 * step;
        extractObstacles(pts, h.angle_increment, pose, p, now_fast, fov_min, fov_max, &work);
        plainExtract(pts, h.angle_increment, pose, p, now_plain, fov_min, fov_max);
        if (!now_fast.clusters.empty())  // a mover is never remembered
          now_fast.clusters[trial % now_fast.clusters.size()].moving =
              now_plain.clusters[trial % now_plain.clusters.size()].moving = step == 1;
        if (step > 0) {
          const std::size_t own = now_plain.points.size();
          rememberObstacles(before_fast, fov_min, fov_max, p, now_fast, &work);
          plainRemember(before_plain, fov_min, fov_max, p, now_plain);
          expectSame(now_fast, now_plain, "remember");
          remembered += now_plain.points.size() - own;
        }
        before_fast = std::move(now_fast);
        before_plain = std::move(now_plain);
        pose = Pose2{pose.x + 0.3 * U(rng), pose.y + 0.3 * U(rng), pose.yaw + 1.2 * U(rng)};
      }
    }
  }
  EXPECT_GT(remembered, 500u);  // the scenes exercise the memory
}
