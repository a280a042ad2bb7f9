#include "pioneer_tracking/ros/visualization.hpp"

#include <algorithm>
#include <cmath>

#include "pioneer_tracking/ros/conversions.hpp"

namespace pioneer_tracking {

namespace {
geometry_msgs::Point point(const Vec2& v, double z = 0.02) {
  geometry_msgs::Point p;
  p.x = v.x();
  p.y = v.y();
  p.z = z;
  return p;
}

void decimate(std::vector<Vec2>& v, std::size_t max_points) {
  if (v.size() < max_points) return;  // keep every other point: bounded memory, whole path
  std::vector<Vec2> half;
  half.reserve(v.size() / 2 + 1);
  for (std::size_t i = 0; i < v.size(); i += 2) half.push_back(v[i]);
  v.swap(half);
}

void circle(visualization_msgs::Marker& m, const Vec2& c, double r) {
  for (int i = 0; i <= 48; ++i) {
    const double a = 2.0 * M_PI * i / 48;
    m.points.push_back(point(c + r * Vec2(std::cos(a), std::sin(a)), 0.01));
  }
}

}  // namespace

void TrackerMarkers::add(const TrackerStep& s) {
  if (s.mode != TrackerMode::kTracking && s.mode != TrackerMode::kStopping) return;
  // Only steps that measured the robot: a watchdog timer step carries no point (it used to add
  // the origin to the travelled path: straight strokes to (0, 0) in RViz).
  if (s.rejected != Reject::kNone || !s.has_point) return;
  if (!s.point.allFinite()) return;
  const bool avoiding = s.avoidance.mode == AvoidanceMode::kAvoiding;
  if (avoiding && !was_avoiding_) modified_.clear();
  was_avoiding_ = avoiding;
  if (avoiding && s.avoidance.reference.now.allFinite()) {
    modified_.push_back(s.avoidance.reference.now);
    decimate(modified_, max_points_);
  }
  real_.push_back(s.point);
  decimate(real_, max_points_);
}

visualization_msgs::MarkerArray TrackerMarkers::build(const TrackerCore& core,
                                                      const TrackerStep& last) const {
  visualization_msgs::MarkerArray arr;
  addPaths(arr, core, last);
  addZones(arr, core.avoidanceParams(), last);
  addObstacles(arr, core.obstacles(), last.stamp);
  addAvoidance(arr, last);
  return arr;
}

// The desired path (sampled from the trajectory and its anchor), the travelled path, the
// reference and the controlled point.
void TrackerMarkers::addPaths(visualization_msgs::MarkerArray& arr, const TrackerCore& core,
                              const TrackerStep& last) const {
  using M = visualization_msgs::Marker;
  M desired = markerBase(frame_, "desired_path", 0, M::LINE_STRIP, last.stamp, 0.1f, 0.3f, 0.9f);
  desired.scale.x = 0.012;
  const Trajectory& tr = core.trajectory();
  const double T = tr.duration();
  const int n = std::clamp(static_cast<int>(T / 0.05), 2, 4000);
  for (int i = 0; i <= n; ++i) {
    desired.points.push_back(point(tr.position(T * i / n) + core.anchorOffset()));
  }
  arr.markers.push_back(desired);

  M real = markerBase(frame_, "real_path", 0, M::LINE_STRIP, last.stamp, 0.05f, 0.05f, 0.05f);
  real.scale.x = 0.012;
  for (const auto& p : real_) real.points.push_back(point(p, 0.03));
  if (real.points.size() == 1) real.points.push_back(real.points.front());
  if (!real.points.empty()) arr.markers.push_back(real);

  M ref = markerBase(frame_, "reference", 0, M::SPHERE, last.stamp, 0.1f, 0.4f, 1.0f);
  ref.pose.position = point(last.reference, 0.05);
  ref.scale.x = ref.scale.y = ref.scale.z = 0.08;
  arr.markers.push_back(ref);

  M cp = markerBase(frame_, "controlled_point", 0, M::SPHERE, last.stamp, 0.9f, 0.1f, 0.1f);
  cp.pose.position = point(last.point, 0.05);
  cp.scale.x = cp.scale.y = cp.scale.z = 0.07;
  arr.markers.push_back(cp);
}

// The force field's zones: circles of radius d and D round the controlled point.
void TrackerMarkers::addZones(visualization_msgs::MarkerArray& arr, const ForceFieldParams& ap,
                              const TrackerStep& last) const {
  using M = visualization_msgs::Marker;
  M zd = markerBase(frame_, "zone_d", 0, M::LINE_STRIP, last.stamp, 0.9f, 0.2f, 0.2f);
  M zD = markerBase(frame_, "zone_D", 0, M::LINE_STRIP, last.stamp, 0.9f, 0.6f, 0.1f);
  zd.scale.x = zD.scale.x = 0.008;
  if (ap.enabled && last.point.allFinite()) {
    circle(zd, last.point, ap.d);
    circle(zD, last.point, ap.D);
  } else {
    zd.action = zD.action = M::DELETE;
  }
  arr.markers.push_back(zd);
  arr.markers.push_back(zD);
}

// The latest scan's returns (compact clusters, walls) and their fitted segments.
void TrackerMarkers::addObstacles(visualization_msgs::MarkerArray& arr, const ObstacleSet& obs,
                                  double stamp) const {
  using M = visualization_msgs::Marker;
  M compact = markerBase(frame_, "obstacles", 0, M::POINTS, stamp, 1.0f, 0.5f, 0.0f);
  M walls = markerBase(frame_, "obstacles", 1, M::POINTS, stamp, 0.5f, 0.5f, 0.5f);
  compact.scale.x = compact.scale.y = walls.scale.x = walls.scale.y = 0.03;
  for (std::size_t i = 0; i < obs.points.size(); ++i) {
    const bool wall = obs.cluster[i] < obs.clusters.size() && obs.clusters[obs.cluster[i]].wall;
    (wall ? walls : compact).points.push_back(point(obs.points[i], 0.04));
  }
  for (M* m : {&compact, &walls})
    if (m->points.empty()) m->action = M::DELETE;
  arr.markers.push_back(compact);
  arr.markers.push_back(walls);
  M segs = markerBase(frame_, "segments", 0, M::LINE_LIST, stamp, 0.2f, 0.7f, 0.2f);
  segs.scale.x = 0.015;
  for (const auto& sg : obs.segments) {
    if (sg.first == sg.last) continue;
    segs.points.push_back(point(sg.a, 0.05));
    segs.points.push_back(point(sg.b, 0.05));
  }
  if (segs.points.empty()) segs.action = M::DELETE;
  arr.markers.push_back(segs);
}

// The latest avoidance: the modified desired points (eq. 18), the arrow along the reference's
// direction rotated by alpha, and the return the field acts on.
void TrackerMarkers::addAvoidance(visualization_msgs::MarkerArray& arr,
                                  const TrackerStep& last) const {
  using M = visualization_msgs::Marker;
  M mod = markerBase(frame_, "modified_path", 0, M::LINE_STRIP, last.stamp, 0.9f, 0.1f, 0.8f);
  mod.scale.x = 0.015;
  for (const auto& p : modified_) mod.points.push_back(point(p, 0.04));
  if (mod.points.size() == 1) mod.points.push_back(mod.points.front());
  if (mod.points.empty()) mod.action = M::DELETE;
  arr.markers.push_back(mod);

  const ForceFieldOutput& a = last.avoidance;
  M arrow = markerBase(frame_, "alpha", 0, M::ARROW, last.stamp, 0.9f, 0.1f, 0.8f);
  M nearest = markerBase(frame_, "nearest", 0, M::SPHERE, last.stamp, 1.0f, 0.0f, 0.0f);
  const Vec2 dir = a.reference.next - a.reference.now;
  if (a.mode == AvoidanceMode::kAvoiding && dir.norm() > 1e-9 && last.point.allFinite()) {
    arrow.scale.x = 0.02;  // shaft diameter
    arrow.scale.y = 0.05;  // head diameter
    arrow.scale.z = 0.08;  // head length
    arrow.points.push_back(point(last.point, 0.06));
    arrow.points.push_back(point(last.point + 0.5 * dir / dir.norm(), 0.06));
  } else {
    arrow.action = M::DELETE;
  }
  if (a.have_obstacle) {
    nearest.pose.position = point(a.obstacle, 0.06);
    nearest.scale.x = nearest.scale.y = nearest.scale.z = 0.06;
  } else {
    nearest.action = M::DELETE;
  }
  arr.markers.push_back(arrow);
  arr.markers.push_back(nearest);
}

}  // namespace pioneer_tracking
