#include "pioneer_tracking/core/obstacle_tracking.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

namespace pioneer_tracking {

const ParamTable<TrackingParams>& TrackingParams::params() {
  using P = TrackingParams;
  static const ParamTable<P> table = {
      makeParam("gate", &P::gate, Range::openClosed(0.0, 5.0), "m",
                "association gate of a cluster to a track (plus max_speed x the time unseen)"),
      makeParam("max_speed", &P::max_speed, Range::openClosed(0.0, 10.0), "m/s",
                "fastest obstacle the association expects"),
      makeParam("window", &P::window, Range::openClosed(0.0, 10.0), "s",
                "eq. (20) smoothed: least-squares slope of the centre over this window"),
      makeParam("confirm", &P::confirm, Range::closed(1, 1000), "",
                "scans before a track's velocity is trusted"),
      makeParam("moving_speed", &P::moving_speed, Range::openClosed(0.0, 10.0), "m/s",
                "a track is moving above this speed, static again below half of it"),
      makeParam("lost_time", &P::lost_time, Range::openClosed(0.0, 60.0), "s",
                "a track not seen for this long is dropped"),
      makeParam("static_match", &P::static_match, Range::openClosed(0.0, 5.0), "m",
                "a cluster whose returns lie this close to its returns of a window ago is static"),
      makeParam("range", &P::range, Range::openClosed(0.0, 100.0), "m",
                "only clusters this close to the laser are tracked (far ones: grazing pieces)"),
      makeParam("size_jump", &P::size_jump, Range::openClosed(0.0, 10.0), "m",
                "a track whose cluster radius changes more than this between scans restarts"),
      makeParam("compact_radius", &P::compact_radius, Range::openClosed(0.0, 10.0), "m",
                "clusters larger than this (and walls) are static, never tracked"),
  };
  return table;
}

ParamErrors TrackingParams::validate() const { return validateTable(*this, params()); }

double ObstacleTrack::heading() const { return std::atan2(velocity.y(), velocity.x()); }

ObstacleTracker::ObstacleTracker(const TrackingParams& params) : params_(params) {
  throwIfInvalid(params_.validate());
}

void ObstacleTracker::reset() {
  for (ObstacleTrack& tr : tracks_) spare_tracks_.push_back(std::move(tr));
  tracks_.clear();
  next_id_ = 1;
}

namespace {
// Least-squares slope of the centre over the history (zero with fewer than 2 samples).
Vec2 slope(const std::vector<std::pair<double, Vec2>>& h) {
  if (h.size() < 2) return Vec2::Zero();
  double tm = 0.0;
  Vec2 pm = Vec2::Zero();
  for (const auto& [t, p] : h) {
    tm += t;
    pm += p;
  }
  tm /= static_cast<double>(h.size());
  pm /= static_cast<double>(h.size());
  double stt = 0.0;
  Vec2 stp = Vec2::Zero();
  for (const auto& [t, p] : h) {
    stt += (t - tm) * (t - tm);
    stp += (t - tm) * (p - pm);
  }
  return stt > 1e-12 ? Vec2(stp / stt) : Vec2::Zero();
}
// The smallest squared distance from q to the points of `old` (kInf when there are none): each
// dx² + dy² as Vec2::squaredNorm computes it, two points at a time (their x and their y side by
// side), in two running minima per lane, combined at the end (a minimum is exact in any order).
double nearestSquared(const Vec2& q, const std::vector<Vec2>& old) {
  using Pair = Eigen::Array2d;
  const std::size_t n = old.size();
  const Vec2* o = old.data();
  const Pair qx = Pair::Constant(q.x()), qy = Pair::Constant(q.y());
  Pair m0 = Pair::Constant(kInf), m1 = Pair::Constant(kInf);
  std::size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    const Pair dx0 = qx - Pair(o[k].x(), o[k + 1].x()), dy0 = qy - Pair(o[k].y(), o[k + 1].y());
    const Pair dx1 = qx - Pair(o[k + 2].x(), o[k + 3].x());
    const Pair dy1 = qy - Pair(o[k + 2].y(), o[k + 3].y());
    m0 = m0.min(dx0 * dx0 + dy0 * dy0);
    m1 = m1.min(dx1 * dx1 + dy1 * dy1);
  }
  double m = std::min(m0.minCoeff(), m1.minCoeff());
  for (; k < n; ++k) m = std::min(m, (q - o[k]).squaredNorm());
  return m;
}
}  // namespace

void ObstacleTracker::update(ObstacleSet& set) {
  const double now = set.stamp;
  if (!std::isfinite(now)) return;
  for (const auto& tr : tracks_) {
    if (now < tr.last_seen - 1e-9) {  // time went back (a reset, a replayed bag)
      reset();
      break;
    }
  }
  selectCandidates(set);
  associate(set);
  for (std::size_t c : cand_) {
    ObstacleTrack& tr = tracks_[static_cast<std::size_t>(track_of_[c])];
    updateTrack(tr, set, c);
    ObstacleCluster& out = set.clusters[c];
    out.track = tr.id;
    out.moving = tr.moving;
    out.velocity = tr.moving ? tr.velocity : Vec2::Zero();
  }
  // Tracks not seen for lost_time are dropped (the others keep their order); their buffers are
  // kept for the tracks born later (newTrack).
  std::size_t kept = 0;
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    if (now - tracks_[t].last_seen > params_.lost_time + 1e-9) {
      spare_tracks_.push_back(std::move(tracks_[t]));
    } else {
      if (kept != t) tracks_[kept] = std::move(tracks_[t]);
      ++kept;
    }
  }
  tracks_.resize(kept);
}

ObstacleTrack ObstacleTracker::newTrack() {
  ObstacleTrack tr;
  if (spare_tracks_.empty()) return tr;
  ObstacleTrack& old = spare_tracks_.back();
  for (auto& shape : old.shapes) spare_shapes_.push_back(std::move(shape.second));
  old.shapes.clear();
  old.history.clear();
  tr.history = std::move(old.history);  // (empty, with its capacity)
  tr.shapes = std::move(old.shapes);
  spare_tracks_.pop_back();
  return tr;
}

void ObstacleTracker::selectCandidates(const ObstacleSet& set) {
  // The fresh compact clusters (remembered returns are not measurements).
  const double now = set.stamp;
  std::vector<std::size_t>& cand = cand_;
  cand.clear();
  for (std::size_t c = 0; c < set.clusters.size(); ++c) {
    const ObstacleCluster& cl = set.clusters[c];
    if (cl.size() == 0 || cl.wall || cl.truncated || cl.radius > params_.compact_radius) continue;
    if ((cl.centre - set.laser_pose.position()).norm() > params_.range) continue;
    if (cl.begin < set.seen.size() && std::abs(set.seen[cl.begin] - now) > 1e-9) continue;
    cand.push_back(c);
  }
}

void ObstacleTracker::associate(const ObstacleSet& set) {
  // Greedy nearest-neighbour association within the gates.
  const double now = set.stamp;
  const std::vector<std::size_t>& cand = cand_;
  auto& pairs = pairs_;  // (distance, track, cluster)
  pairs.clear();
  for (std::size_t t = 0; t < tracks_.size(); ++t) {
    const ObstacleTrack& tr = tracks_[t];
    const double dt = now - tr.last_seen;
    const Vec2 predicted = tr.position + tr.velocity * dt;
    const double gate = params_.gate + params_.max_speed * dt;
    for (std::size_t c : cand) {
      const double d = (set.clusters[c].centre - predicted).norm();
      if (d <= gate) pairs.emplace_back(d, t, c);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<int>& track_of = track_of_;
  std::vector<bool>& track_used = track_used_;
  track_of.assign(set.clusters.size(), -1);
  track_used.assign(tracks_.size(), false);
  for (const auto& [d, t, c] : pairs) {
    if (track_used[t] || track_of[c] >= 0) continue;
    track_used[t] = true;
    track_of[c] = static_cast<int>(t);
  }
  for (std::size_t c : cand) {
    if (track_of[c] >= 0) continue;
    ObstacleTrack tr = newTrack();
    tr.id = next_id_++;
    tr.position = set.clusters[c].centre;
    tr.last_seen = now;
    track_of[c] = static_cast<int>(tracks_.size());
    tracks_.push_back(std::move(tr));
    track_used.push_back(false);  // updated below like the others
  }
}

void ObstacleTracker::updateTrack(ObstacleTrack& tr, const ObstacleSet& set, std::size_t c) {
  const double now = set.stamp;
  const Vec2& centre = set.clusters[c].centre;
  tr.history.emplace_back(now, centre);
  std::size_t old = 0;  // entries older than the window (keeping at least two)
  while (tr.history.size() - old > 2 && tr.history[old].first < now - params_.window - 1e-9) ++old;
  tr.history.erase(tr.history.begin(), tr.history.begin() + static_cast<long>(old));
  // A cluster whose size jumps (a piece of a wall sliding into view, a box showing another
  // face) moves its centre without moving: its velocity is not trusted until the size settles.
  const double radius = set.clusters[c].radius;
  if (tr.hits > 0 && std::abs(radius - tr.radius) > params_.size_jump) {
    tr.history.clear();
    tr.history.emplace_back(now, centre);
    for (auto& shape : tr.shapes) spare_shapes_.push_back(std::move(shape.second));
    tr.shapes.clear();
    tr.hits = 0;
    tr.moving = false;
  }
  tr.radius = radius;
  ++tr.hits;
  tr.last_seen = now;
  tr.position = centre;
  tr.velocity = slope(tr.history);
  if (tr.speed() > params_.max_speed) {  // an association jump, not a motion: start over
    tr.history.clear();
    tr.history.emplace_back(now, centre);
    tr.velocity = Vec2::Zero();
    tr.hits = 1;
    tr.moving = false;
  }
  updateDisplacement(tr, set, c);
  if (tr.hits >= params_.confirm) {
    if (tr.speed() > params_.moving_speed && tr.displaced > params_.static_match) tr.moving = true;
    if (tr.speed() < 0.5 * params_.moving_speed || tr.displaced < 0.5 * params_.static_match)
      tr.moving = false;
  }
}

void ObstacleTracker::updateDisplacement(ObstacleTrack& tr, const ObstacleSet& set, std::size_t c) {
  // The surface test: the first quartile of the distances from each return now to the nearest
  // return of the oldest shape in the window. (Quartile of the squared distances, then one square
  // root: sqrt is correctly rounded, hence monotone, so it is the same value.)
  const double now = set.stamp;
  const ObstacleCluster& cl = set.clusters[c];
  std::vector<Vec2> pts;
  if (!spare_shapes_.empty()) {  // a buffer of a shape that left its window: no allocation
    pts = std::move(spare_shapes_.back());
    spare_shapes_.pop_back();
  }
  pts.assign(set.points.begin() + static_cast<long>(cl.begin),
             set.points.begin() + static_cast<long>(cl.end));
  tr.displaced = 0.0;
  if (!tr.shapes.empty()) {
    const std::vector<Vec2>& old = tr.shapes.front().second;
    std::vector<double>& near = near_;
    near.clear();
    for (const Vec2& q : pts) near.push_back(nearestSquared(q, old));
    std::nth_element(near.begin(), near.begin() + static_cast<long>(near.size() / 4), near.end());
    tr.displaced = std::sqrt(near[near.size() / 4]);
  }
  tr.shapes.emplace_back(now, std::move(pts));
  std::size_t gone = 0;  // shapes older than the window (keeping at least two)
  while (tr.shapes.size() - gone > 2 && tr.shapes[gone].first < now - params_.window - 1e-9) {
    spare_shapes_.push_back(std::move(tr.shapes[gone].second));
    ++gone;
  }
  tr.shapes.erase(tr.shapes.begin(), tr.shapes.begin() + static_cast<long>(gone));
}

}  // namespace pioneer_tracking
