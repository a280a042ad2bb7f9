#include "pioneer_tracking/ros/visualization.hpp"

#include <algorithm>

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

}  // namespace

void TrackerMarkers::add(const TrackerStep& s) {
  if (s.mode != TrackerMode::kTracking && s.mode != TrackerMode::kStopping) return;
  if (s.rejected != Reject::kNone) return;  // no measured point
  if (!s.point.allFinite()) return;
  real_.push_back(s.point);
  if (real_.size() >= max_points_) {  // keep every other point: bounded memory, whole path
    std::vector<Vec2> half;
    half.reserve(real_.size() / 2 + 1);
    for (std::size_t i = 0; i < real_.size(); i += 2) half.push_back(real_[i]);
    real_.swap(half);
  }
}

visualization_msgs::MarkerArray TrackerMarkers::build(const TrackerCore& core,
                                                      const TrackerStep& last) const {
  visualization_msgs::MarkerArray arr;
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
  return arr;
}

}  // namespace pioneer_tracking
