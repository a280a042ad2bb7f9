#include "pioneer_tracking/core/obstacles.hpp"

#include <algorithm>
#include <cmath>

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
  };
  return table;
}

ParamErrors ObstacleParams::validate() const { return validateTable(*this, params()); }

void ObstacleSet::clear() {
  points.clear();
  segment.clear();
  cluster.clear();
  segments.clear();
  clusters.clear();
}

namespace {

double distanceToLine(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double n = d.norm();
  if (n < 1e-12) return (p - a).norm();
  return std::abs(d.x() * (p.y() - a.y()) - d.y() * (p.x() - a.x())) / n;
}

// Iterative end-point fit of returns [first, last]: the return furthest from the chord splits the
// range while it lies further than `tol`. An explicit stack, no recursion.
void fitSegments(ObstacleSet& s, std::size_t first, std::size_t last, double tol) {
  std::vector<std::pair<std::size_t, std::size_t>> todo{{first, last}};
  std::vector<std::pair<std::size_t, std::size_t>> done;
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    double worst = -1.0;
    std::size_t at = i;
    for (std::size_t k = i + 1; k < j; ++k) {
      const double e = distanceToLine(s.points[k], s.points[i], s.points[j]);
      if (e > worst) {
        worst = e;
        at = k;
      }
    }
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
    // A return shared by two pieces (the split point) belongs to the first.
    for (std::size_t k = i; k <= j; ++k) {
      if (k == i && k > first && s.segment[k] != static_cast<std::size_t>(-1)) continue;
      s.segment[k] = s.segments.size();
    }
    s.segments.push_back(seg);
  }
}

}  // namespace

void extractObstacles(const std::vector<Vec2>& points_laser, double angle_increment,
                      const Pose2& laser_in_odom, const ObstacleParams& p, ObstacleSet& out) {
  out.clear();
  out.laser_pose = laser_in_odom;
  const double inc = std::isfinite(angle_increment) ? std::abs(angle_increment) : 0.0;
  out.points.reserve(points_laser.size());
  std::vector<double> range;
  range.reserve(points_laser.size());
  for (const Vec2& pl : points_laser) {
    const double r = pl.norm();
    if (!pl.allFinite() || r > p.max_range) continue;
    out.points.push_back(laser_in_odom.apply(pl));
    range.push_back(r);
  }
  const std::size_t n = out.points.size();
  out.segment.assign(n, static_cast<std::size_t>(-1));
  out.cluster.assign(n, 0);
  std::size_t begin = 0;
  for (std::size_t k = 1; k <= n; ++k) {
    bool cut = k == n;
    if (!cut) {
      const double gap =
          std::max(p.cluster_gap, p.gap_beams * inc * std::max(range[k], range[k - 1]));
      cut = (out.points[k] - out.points[k - 1]).norm() > gap;
    }
    if (!cut) continue;
    ObstacleCluster c;
    c.begin = begin;
    c.end = k;
    c.seg_begin = out.segments.size();
    fitSegments(out, begin, k - 1, p.split_distance);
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
    out.clusters.push_back(c);
    begin = k;
  }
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
