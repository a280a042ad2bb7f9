#include "pioneer_tracking/core/obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "pioneer_tracking/core/angles.hpp"

namespace pioneer_tracking {

const ParamTable<ObstacleParams>& ObstacleParams::params() {
  using P = ObstacleParams;
  static const ParamTable<P> table = {
      makeParam("cluster_gap", &P::cluster_gap, Range::openClosed(0.0, 5.0), "m",
                "consecutive laser returns further apart than this start a new cluster"),
      makeParam("gap_beams", &P::gap_beams, Range::closed(0.0, 100.0), "",
                "... or further apart than this many beam spacings at their range"),
      makeParam("split_distance", &P::split_distance, Range::openClosed(0.0, 1.0), "m",
                "segment fit: a return further than this from its segment splits it"),
      makeParam("wall_length", &P::wall_length, Range::openClosed(0.0, 100.0), "m",
                "a cluster with a fitted segment at least this long is a wall"),
      makeParam("max_range", &P::max_range, Range::openClosed(0.0, 100.0), "m",
                "laser returns further than this are not turned into obstacles"),
      makeParam("memory_time", &P::memory_time, Range::closed(0.0, 60.0), "s",
                "returns that left the laser's field of view are remembered this long"),
      makeParam("memory_range", &P::memory_range, Range::closed(0.0, 100.0), "m",
                "... while they are within this distance of the laser"),
  };
  return table;
}

ParamErrors ObstacleParams::validate() const { return validateTable(*this, params()); }

void ObstacleSet::clear() {
  points.clear();
  segment.clear();
  cluster.clear();
  seen.clear();
  segments.clear();
  clusters.clear();
}

void ObstacleSet::push(const Vec2& p, std::size_t seg, std::size_t clu, double when) {
  points.push_back(p);
  segment.push_back(seg);
  cluster.push_back(clu);
  seen.push_back(when);
}

namespace {

// The return of (i, j) furthest from the line through returns i and j, as the first of a loop
// over them keeping the strictly larger distance would find it: `worst` its distance (−1 when
// there is none), `at` its index (i when there is none). `tol`: where the distance exceeds it (a
// split), `at` is exact; elsewhere only `worst` is used.
void furthestFromChord(const ObstacleSet& s, std::size_t i, std::size_t j, double tol,
                       double& worst, std::size_t& at) {
  worst = -1.0;
  at = i;
  // The distance of each return to the line through returns i and j (the chord's length once).
  const Vec2 a = s.points[i];
  const Vec2 d = s.points[j] - a;
  const double n = d.norm();
  if (n < 1e-12) {
    for (std::size_t k = i + 1; k < j; ++k) {
      const double e = (s.points[k] - a).norm();
      if (e > worst) {
        worst = e;
        at = k;
      }
    }
  } else {
    // The distance is |d × (p − a)| / n. Division by n is monotone (correctly rounded), so the
    // largest distance is the largest cross product over n: one division, not one per return.
    const auto cross = [&](std::size_t k) {
      const Vec2& p = s.points[k];
      return std::abs(d.x() * (p.y() - a.y()) - d.y() * (p.x() - a.x()));
    };
    // The largest cross product first: four running maxima, no index kept (a maximum is exact in
    // any order). Most chords split nothing, and need no more.
    double t0 = -1.0, t1 = -1.0, t2 = -1.0, t3 = -1.0;
    std::size_t k = i + 1;
    for (; k + 3 < j; k += 4) {
      t0 = std::max(t0, cross(k));
      t1 = std::max(t1, cross(k + 1));
      t2 = std::max(t2, cross(k + 2));
      t3 = std::max(t3, cross(k + 3));
    }
    for (; k < j; ++k) t0 = std::max(t0, cross(k));
    const double top = std::max(std::max(t0, t1), std::max(t2, t3));
    if (top >= 0.0) worst = top / n;
    // Where it splits: the first return whose distance, as divided, is the largest — the first of
    // the largest cross product, or an earlier one a few ulp below it that rounds to the same.
    if (worst > tol) {
      const double near = top * (1.0 - 1e-15);
      for (std::size_t e = i + 1; e < j; ++e) {
        const double c = cross(e);
        if (c >= near && c / n == worst) {
          at = e;
          break;
        }
      }
    }
  }
}

// Iterative end-point fit of returns [first, last]: the return furthest from the chord splits the
// range while it lies further than `tol`. An explicit stack (the caller's buffers), no recursion.
void fitSegments(ObstacleSet& s, std::size_t first, std::size_t last, double tol,
                 ObstacleWork& work) {
  using Range = std::pair<std::size_t, std::size_t>;
  std::vector<Range>& todo = work.todo;
  std::vector<Range>& done = work.done;
  todo.assign(1, Range{first, last});
  done.clear();
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    double worst = -1.0;
    std::size_t at = i;
    furthestFromChord(s, i, j, tol, worst, at);
    if (worst > tol && at > i && at < j) {
      todo.push_back({at, j});  // the later piece is processed second: beam order kept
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
    // A return shared by two pieces (the split point) belongs to the first. (The pieces come in
    // beam order, so every piece but the first starts at the previous one's end, written already.)
    const bool shared = i > first;
    std::fill(s.segment.begin() + static_cast<long>(shared ? i + 1 : i),
              s.segment.begin() + static_cast<long>(j + 1), s.segments.size());
    s.segments.push_back(seg);
  }
}

// Whether a point of the laser frame lies, beyond doubt, strictly inside the bearings (lo, hi):
// then atan2 of it is inside too and need not be computed (it is the costly part of a cluster's
// edge test). Used only where the answer is certain: lo and hi inside (−π, π) less a margin of
// 1e-6 rad, less than π apart, and the point clearly on the inner side of both bounding rays
// (cross products well above their rounding); anything else is "not sure" and the caller computes
// atan2 exactly as before. The margin dwarfs atan2's and the cross products' rounding (~1e-15).
struct BearingWindow {
  bool usable = false;
  double ca = 0.0, sa = 0.0, cb = 0.0, sb = 0.0;
  BearingWindow(double lo, double hi) {
    const double m = 1e-6;
    const double a = lo + m, b = hi - m;
    usable =
        std::isfinite(a) && std::isfinite(b) && a > -M_PI && b < M_PI && a < b && b - a < M_PI - m;
    if (!usable) return;
    ca = std::cos(a);
    sa = std::sin(a);
    cb = std::cos(b);
    sb = std::sin(b);
  }
  bool surelyInside(const Vec2& p) const {
    if (!usable) return false;
    const double tol = 1e-12 * (std::abs(p.x()) + std::abs(p.y()));
    return tol > 0.0 && ca * p.y() - sa * p.x() > tol && p.x() * sb - p.y() * cb > tol;
  }
  /// Whether surelyInside holds for every point within `rho` of `c`: both cross products of c
  /// exceed rho (a unit ray's cross product changes by at most the distance) plus the points'
  /// tolerances and roundings, with room to spare.
  bool surelyInsideDisk(const Vec2& c, double rho) const {
    if (!usable || !(rho >= 0.0)) return false;
    const double slack =
        rho * (1.0 + 1e-9) + 2e-12 * (std::abs(c.x()) + std::abs(c.y()) + 2.0 * rho) + 1e-9;
    return ca * c.y() - sa * c.x() > slack && c.x() * sb - c.y() * cb > slack;
  }
};

// The truncated test of a cluster (a return with a bearing outside (lo, hi)), with the laser's
// pose in odom to bring a cluster's centre into the laser's frame: a cluster whose disk (centre,
// radius, both from its returns in odom) lies surely inside needs no test per return. The margin
// on the radius (1 nm plus 1e-12 of the coordinates) covers the rounding of the returns' transform
// to odom, of their mean and of this transform back, all below 1e-13 of the coordinates.
struct EdgeTest {
  double lo, hi;
  BearingWindow inside;
  double x, y, c, s;
  EdgeTest(double lo_, double hi_, const Pose2& laser)
      : lo(lo_),
        hi(hi_),
        inside(lo_, hi_),
        x(laser.x),
        y(laser.y),
        c(std::cos(laser.yaw)),
        s(std::sin(laser.yaw)) {}
  bool clusterInside(const Vec2& centre, double radius) const {
    const double dx = centre.x() - x, dy = centre.y() - y;
    const Vec2 in_laser(c * dx + s * dy, c * dy - s * dx);
    const double scale =
        std::abs(x) + std::abs(y) + std::abs(in_laser.x()) + std::abs(in_laser.y()) + radius;
    return std::isfinite(scale) && inside.surelyInsideDisk(in_laser, radius + 1e-9 + 1e-12 * scale);
  }
};

// The opposite certainty: a point of the laser frame lies, beyond doubt, outside the bearings
// [lo, hi] (then atan2 of it, and of the same vector in odom less the yaw, wrapped, is outside
// too). The window is widened by the same 1e-6 rad margin and must stay inside (−π, π), and not
// within the margin of π wide: narrower than π it is the intersection of the two half-planes of
// its bounding rays, so outside one of them is outside it; wider, it is their union, so the point
// must be outside both. Anything else is "not sure".
struct OutsideWindow {
  bool usable = false, wide = false;
  double ca = 0.0, sa = 0.0, cb = 0.0, sb = 0.0;
  OutsideWindow(double lo, double hi) {
    const double m = 1e-6;
    const double a = lo - m, b = hi + m;
    usable = std::isfinite(a) && std::isfinite(b) && a > -M_PI && b < M_PI && a < b &&
             std::abs(b - a - M_PI) > m;
    if (!usable) return;
    wide = b - a > M_PI;
    ca = std::cos(a);
    sa = std::sin(a);
    cb = std::cos(b);
    sb = std::sin(b);
  }
  bool surelyOutside(const Vec2& p) const {
    if (!usable) return false;
    const double tol = 1e-12 * (std::abs(p.x()) + std::abs(p.y()));
    if (!(tol > 0.0)) return false;
    const bool before_a = ca * p.y() - sa * p.x() < -tol;  // clockwise of the ray at a
    const bool after_b = p.x() * sb - p.y() * cb < -tol;   // counter-clockwise of the ray at b
    return wide ? before_a && after_b : before_a || after_b;
  }
};

// Whether |v| > r exactly as `v.norm() > r` decides it, the square root taken only where the
// squared norm lies within a relative 1e-12 of r² (elsewhere the answer is certain: sqrt is
// correctly rounded, and that margin is far above the rounding of r² and of the bounds).
struct NormAbove {
  double r, below2, above2;
  explicit NormAbove(double radius)
      : r(radius),
        below2(radius * radius * (1.0 - 1e-12)),
        above2(radius * radius * (1.0 + 1e-12)) {
    if (!(r >= 0.0 && above2 < kInf)) below2 = -1.0, above2 = kInf;  // always the exact test
  }
  /// Certainly not above r (false: not sure, or NaN).
  bool surelyWithin(const Vec2& v) const { return v.squaredNorm() < below2; }
  bool operator()(const Vec2& v) const {
    const double d2 = v.squaredNorm();
    if (d2 < below2) return false;
    if (d2 > above2) return true;
    return std::sqrt(d2) > r;
  }
};

// The bearing of kept return k (atan2 of its point in the laser frame).
double bearingOf(const std::vector<Vec2>& points_laser, const ObstacleWork& work, std::size_t k) {
  const Vec2& pl = points_laser[work.source[k]];
  return std::atan2(pl.y(), pl.x());
}

// Whether a cluster ends between kept returns k − 1 and k (k < n); `begin` is the cluster's first.
// `near_gap`: a step surely not above cluster_gap (the usual case), which is never a cut.
bool isCut(const ObstacleSet& out, const std::vector<Vec2>& points_laser, const ObstacleWork& work,
           std::size_t begin, std::size_t k, double inc, const ObstacleParams& p,
           const NormAbove& near_gap) {
  const Vec2 jump = out.points[k] - out.points[k - 1];
  if (!near_gap(jump)) return false;  // step ≤ cluster_gap ≤ gap
  // The ranges of the two returns (norms in the laser frame) only where a cut is possible.
  const double range_k = points_laser[work.source[k]].norm();
  const double range_km1 = points_laser[work.source[k - 1]].norm();
  const double gap = std::max(p.cluster_gap, p.gap_beams * inc * std::max(range_k, range_km1));
  const double step = jump.norm();
  bool cut = step > gap;
  // A wall seen at grazing incidence: its returns are further apart than the gap, but each
  // comes from the next beam and continues the straight run of the two before it (within
  // split_distance): not a cut, up to wall_length apart. (A doorway leaves beams without a
  // return, or with a far one, between its sides: still a cut.)
  if (cut && k >= begin + 2 && step <= p.wall_length &&
      std::abs(bearingOf(points_laser, work, k) - bearingOf(points_laser, work, k - 1)) <=
          1.5 * inc + 1e-9) {
    const Vec2& a = out.points[k - 2];
    const Vec2& b = out.points[k - 1];
    const Vec2 d = b - a;
    const double len = d.norm();
    if (len > 1e-6) {
      const Vec2& q = out.points[k];
      const double off = std::abs(d.x() * (q.y() - a.y()) - d.y() * (q.x() - a.x())) / len;
      const bool ahead = (q - b).dot(d) > 0.0;
      if (ahead && off <= p.split_distance) cut = false;
    }
  }
  return cut;
}

// The cluster of kept returns [begin, k): its segments, centre, radius, wall and truncated flags
// (truncated: a return at the field of view's edge, bearings outside (lo, hi)), appended to out.
void closeCluster(ObstacleSet& out, const std::vector<Vec2>& points_laser, ObstacleWork& work,
                  std::size_t begin, std::size_t k, const Vec2& sum, const EdgeTest& edge,
                  const ObstacleParams& p) {
  ObstacleCluster c;
  c.begin = begin;
  c.end = k;
  c.seg_begin = out.segments.size();
  fitSegments(out, begin, k - 1, p.split_distance, work);
  c.seg_end = out.segments.size();
  c.centre = sum / static_cast<double>(k - begin);
  // The largest distance from the centre: one square root of the largest squared distance (sqrt
  // is correctly rounded, hence monotone: the same value as the largest of the distances), two
  // running maxima (a maximum is exact in any order).
  double radius2 = 0.0, radius2_odd = 0.0;
  const std::size_t index = out.clusters.size();
  const Vec2* pts = out.points.data();
  std::size_t* cluster = out.cluster.data();
  std::size_t r = begin;
  for (; r + 1 < k; r += 2) {
    radius2 = std::max(radius2, (pts[r] - c.centre).squaredNorm());
    radius2_odd = std::max(radius2_odd, (pts[r + 1] - c.centre).squaredNorm());
    cluster[r] = cluster[r + 1] = index;
  }
  if (r < k) {
    radius2 = std::max(radius2, (pts[r] - c.centre).squaredNorm());
    cluster[r] = index;
  }
  c.radius = std::sqrt(std::max(radius2, radius2_odd));
  for (std::size_t s = c.seg_begin; s < c.seg_end; ++s)
    c.wall = c.wall || out.segments[s].length() >= p.wall_length;
  if (edge.clusterInside(c.centre, c.radius)) {
    out.clusters.push_back(c);  // (not truncated: every return surely inside)
    return;
  }
  // Truncated: any return outside. The returns run with the beams, so a cluster at the edge has
  // its edge return first or last: those two are tested first (an "or" in any order is the same).
  const auto outside = [&](std::size_t i) {
    if (edge.inside.surelyInside(points_laser[work.source[i]])) return false;
    const double b = bearingOf(points_laser, work, i);
    return b <= edge.lo || b >= edge.hi;
  };
  c.truncated = outside(k - 1) || outside(begin);
  for (std::size_t i = begin + 1; i + 1 < k && !c.truncated; ++i) c.truncated = outside(i);
  out.clusters.push_back(c);
}

// The returns of `before` that rememberObstacles must look at, in order, into `out`: measured at
// most memory_time before `now` and within memory_range of the laser at L, and not surely inside
// the field of view `in_view` (in the laser's frame, a rotation by −yaw with rounding ~1e-16 m,
// clearly within it: see BearingWindow). A loop that writes nothing else, over every return.
void memoryCandidates(const ObstacleSet& before, double now, const Pose2& L,
                      const BearingWindow& in_view, const ObstacleParams& p,
                      std::vector<std::size_t>& out) {
  out.clear();
  const Vec2 at = L.position();
  const NormAbove too_far(p.memory_range);
  const double cy = std::cos(L.yaw), sy = std::sin(L.yaw);
  const std::size_t n = before.points.size(), n_seen = before.seen.size();
  const Vec2* points = before.points.data();
  const double* seen = before.seen.data();
  for (std::size_t i = 0; i < n; ++i) {
    // Surely beyond memory_range (the usual return): decided on the squared distance alone.
    const Vec2 v = points[i] - at;
    if (v.squaredNorm() > too_far.above2) continue;
    const double age = now - (i < n_seen ? seen[i] : before.stamp);
    if (!(age <= p.memory_time) || too_far(v)) continue;
    if (in_view.surelyInside(Vec2(cy * v.x() + sy * v.y(), cy * v.y() - sy * v.x()))) continue;
    out.push_back(i);
  }
}

// Centres and radii of the clusters of `now` from `first_cluster` on, remembered returns from
// `first_point` on (rememberObstacles): sums over their returns in index order.
void finishRemembered(ObstacleSet& now, std::size_t first_point, std::size_t first_cluster,
                      ObstacleWork& work) {
  // Centres and radii of the remembered clusters: sums over their returns in index order.
  const std::size_t count = now.clusters.size() - first_cluster;
  if (count == 0) return;
  std::vector<Vec2>& sums = work.sums;
  std::vector<std::size_t>& sizes = work.sizes;
  sums.assign(count, Vec2::Zero());
  sizes.assign(count, 0);
  const std::size_t n = now.points.size();
  const Vec2* pts = now.points.data();
  const std::size_t* cluster = now.cluster.data();
  for (std::size_t i = first_point; i < n; ++i) {
    sums[cluster[i] - first_cluster] += pts[i];
    ++sizes[cluster[i] - first_cluster];
  }
  for (std::size_t k = 0; k < count; ++k)
    now.clusters[first_cluster + k].centre =
        sums[k] / static_cast<double>(std::max<std::size_t>(sizes[k], 1));
  // Radii: the root of the largest squared distance (sqrt is monotone: the largest distance).
  std::vector<double>& radius2 = work.radius2;
  radius2.assign(count, 0.0);
  const ObstacleCluster* clusters = now.clusters.data();
  double* r2 = radius2.data();
  for (std::size_t i = first_point; i < n; ++i)
    r2[cluster[i] - first_cluster] = std::max(r2[cluster[i] - first_cluster],
                                              (pts[i] - clusters[cluster[i]].centre).squaredNorm());
  for (std::size_t k = 0; k < count; ++k)
    now.clusters[first_cluster + k].radius =
        std::max(now.clusters[first_cluster + k].radius, std::sqrt(radius2[k]));
}

}  // namespace

void extractObstacles(const std::vector<Vec2>& points_laser, double angle_increment,
                      const Pose2& laser_in_odom, const ObstacleParams& p, ObstacleSet& out,
                      double fov_min, double fov_max, ObstacleWork* work_buffers) {
  out.points.clear();
  out.segments.clear();
  out.clusters.clear();
  out.laser_pose = laser_in_odom;
  const double inc = std::isfinite(angle_increment) ? std::abs(angle_increment) : 0.0;
  out.points.reserve(points_laser.size());
  // Per kept return: its index in points_laser (its range and bearing, the norm and atan2 of it,
  // are computed only where a test needs them). Kept between calls: no allocation per scan.
  ObstacleWork local;
  ObstacleWork& work = work_buffers ? *work_buffers : local;
  std::vector<std::size_t>& source = work.source;
  source.resize(points_laser.size());
  out.points.resize(points_laser.size());
  const PoseTransform to_odom(laser_in_odom);
  const Vec2 origin(to_odom.x, to_odom.y), cs(to_odom.c, to_odom.s), sc(-to_odom.s, to_odom.c);
  const NormAbove too_far(p.max_range);
  std::size_t kept = 0;
  const std::size_t beams = points_laser.size();
  const Vec2* in = points_laser.data();
  Vec2* odom = out.points.data();
  std::size_t* from = source.data();
  for (std::size_t i = 0; i < beams; ++i) {
    const Vec2& pl = in[i];
    // (A squared norm surely below max_range² is finite: the usual return needs no more tests.)
    if (!too_far.surelyWithin(pl) && (!pl.allFinite() || too_far(pl))) continue;
    // (x + c·lx − s·ly, y + s·lx + c·ly) as PoseTransform::apply computes it, in two-wide steps.
    odom[kept] = (origin + cs * pl.x()) + sc * pl.y();
    from[kept] = i;
    ++kept;
  }
  out.points.resize(kept);
  source.resize(kept);
  const double margin = 2.0 * inc + 1e-9;
  const EdgeTest edge(fov_min + margin, fov_max - margin, laser_in_odom);
  const std::size_t n = out.points.size();
  // Every return's segment and cluster are written below (fitSegments, closeCluster): resized only.
  out.segment.resize(n);
  out.cluster.resize(n);
  out.seen.assign(n, out.stamp);
  const NormAbove near_gap(p.cluster_gap);
  std::size_t begin = 0;
  // The cluster's sum so far, in order, kept in registers: only a copy's address is passed on.
  Vec2 sum = Vec2::Zero();
  const Vec2* pts = out.points.data();  // (closeCluster writes other arrays, never the points)
  for (std::size_t k = 1; k <= n; ++k) {
    sum += pts[k - 1];
    // A step surely not above cluster_gap (the usual one) is never a cut: decided here, inline.
    if (k != n && (pts[k] - pts[k - 1]).squaredNorm() < near_gap.below2) continue;
    if (k != n && !isCut(out, points_laser, work, begin, k, inc, p, near_gap)) continue;
    const Vec2 total = sum;
    closeCluster(out, points_laser, work, begin, k, total, edge, p);
    begin = k;
    sum = Vec2::Zero();
  }
}

void rememberObstacles(const ObstacleSet& before, double fov_min, double fov_max,
                       const ObstacleParams& p, ObstacleSet& now, ObstacleWork* work_buffers) {
  if (p.memory_time <= 0.0 || before.points.empty()) return;
  const Pose2& L = now.laser_pose;
  const Vec2 at = L.position();
  // The remembered returns and clusters are appended after the scan's own (whose cluster indices
  // all lie below `first_cluster`, as extractObstacles makes them).
  const std::size_t first_point = now.points.size(), first_cluster = now.clusters.size();
  // A return surely inside the field of view needs no atan2 (memoryCandidates drops it), and
  // And a return surely outside it needs none either (OutsideWindow): most remembered ones.
  const OutsideWindow out_of_view(fov_min, fov_max);
  const double cy = std::cos(L.yaw), sy = std::sin(L.yaw);
  // Old cluster/segment index -> new one (only those with a remembered return).
  ObstacleWork local;
  ObstacleWork& work = work_buffers ? *work_buffers : local;
  memoryCandidates(before, now.stamp, L, BearingWindow(fov_min, fov_max), p, work.candidates);
  std::vector<std::size_t>& seg_map = work.seg_map;
  std::vector<std::size_t>& clu_map = work.clu_map;
  const std::size_t n_clusters = before.clusters.size(), n_segments = before.segments.size();
  const std::size_t none = static_cast<std::size_t>(-1), n_seen = before.seen.size();
  seg_map.assign(n_segments, none);
  clu_map.assign(n_clusters, none);
  const std::size_t room = first_point + work.candidates.size();  // (no-ops once grown)
  now.points.reserve(room);
  now.segment.reserve(room);
  now.cluster.reserve(room);
  now.seen.reserve(room);
  for (const std::size_t i : work.candidates) {
    const Vec2& q = before.points[i];
    const Vec2 v = q - at;
    const Vec2 in_laser(cy * v.x() + sy * v.y(), cy * v.y() - sy * v.x());
    if (!out_of_view.surelyOutside(in_laser)) {
      const double bearing = wrapToPi(std::atan2(q.y() - at.y(), q.x() - at.x()) - L.yaw);
      if (bearing >= fov_min && bearing <= fov_max) continue;  // in view: the new scan has it
    }
    const std::size_t oc = before.cluster[i], os = before.segment[i];
    if (oc < n_clusters && before.clusters[oc].moving) continue;  // it has moved on
    if (oc < n_clusters && clu_map[oc] == none) {
      clu_map[oc] = now.clusters.size();
      ObstacleCluster c;
      c.begin = c.end = now.points.size();
      c.seg_begin = c.seg_end = now.segments.size();
      c.wall = before.clusters[oc].wall;
      now.clusters.push_back(c);
    }
    if (os < n_segments && seg_map[os] == none) {
      seg_map[os] = now.segments.size();
      ObstacleSegment sg;
      sg.first = sg.last = now.points.size();
      sg.a = sg.b = q;
      now.segments.push_back(sg);
    }
    const std::size_t nc = oc < n_clusters ? clu_map[oc] : now.clusters.size() - 1;
    const std::size_t ns = os < n_segments ? seg_map[os] : now.segments.size() - 1;
    ObstacleSegment& sg = now.segments[ns];
    sg.last = now.points.size();
    sg.b = q;
    now.points.push_back(q);
    now.segment.push_back(ns);
    now.cluster.push_back(nc);
    now.seen.push_back(i < n_seen ? before.seen[i] : before.stamp);
    ObstacleCluster& c = now.clusters[nc];
    c.end = now.points.size();
    c.seg_end = std::max(c.seg_end, ns + 1);
  }
  finishRemembered(now, first_point, first_cluster, work);
}

void PoseHistory::add(double stamp, const Pose2& pose, double u, double omega) {
  if (!std::isfinite(stamp) || (!entries_.empty() && stamp <= entries_.back().stamp)) return;
  entries_.push_back({stamp, pose, u, omega});
  // Keep `span` seconds (and at least two poses); the history is short, erase from the front.
  std::size_t drop = 0;
  while (drop + 2 < entries_.size() && entries_[drop + 1].stamp < stamp - span_) ++drop;
  if (drop > 0) entries_.erase(entries_.begin(), entries_.begin() + static_cast<long>(drop));
}

bool PoseHistory::at(double stamp, Pose2& pose) const {
  if (entries_.empty() || !std::isfinite(stamp) || stamp < entries_.front().stamp - 1e-9)
    return false;
  const Entry& last = entries_.back();
  if (stamp >= last.stamp) {
    const double dt = stamp - last.stamp;
    if (dt > max_extrapolation_ + 1e-9) return false;
    // Constant twist over dt (midpoint heading): short enough that the arc is a line.
    const double mid = last.pose.yaw + 0.5 * last.omega * dt;
    pose = Pose2{last.pose.x + last.u * dt * std::cos(mid),
                 last.pose.y + last.u * dt * std::sin(mid), last.pose.yaw + last.omega * dt};
    return true;
  }
  if (stamp <= entries_.front().stamp) {
    pose = entries_.front().pose;
    return true;
  }
  const auto it = std::upper_bound(entries_.begin(), entries_.end(), stamp,
                                   [](double s, const Entry& e) { return s < e.stamp; });
  const Entry& b = *it;
  const Entry& a = *(it - 1);
  const double w = (stamp - a.stamp) / (b.stamp - a.stamp);
  pose = Pose2{a.pose.x + w * (b.pose.x - a.pose.x), a.pose.y + w * (b.pose.y - a.pose.y),
               a.pose.yaw + w * wrapToPi(b.pose.yaw - a.pose.yaw)};
  return true;
}

}  // namespace pioneer_tracking
