// RViz markers of the tracker, from one class: the whole desired path, the path travelled, the
// current reference point and the controlled point, with stable namespaces and ids (ns
// "desired_path", "real_path", "reference", "controlled_point"; id 0 each), and the force field's:
// "zone_d" and "zone_D" (circles of radius d and D round the controlled point), "obstacles" (the
// latest scan's returns, id 0 compact clusters orange, id 1 walls grey), "segments" (their fitted
// segments), "modified_path" (the modified desired points of eq. 18 of the latest avoidance) and
// "alpha" (an arrow from the controlled point along the reference's direction rotated by α; deleted
// when not avoiding), "nearest" (the return the field acts on). Building the array costs
// nothing when nobody subscribes: the caller only calls build() when there is a subscriber; the
// travelled path is kept regardless (bounded: decimated by 2 when it reaches max_points).
#pragma once

#include <visualization_msgs/MarkerArray.h>

#include <string>
#include <vector>

#include "pioneer_tracking/core/tracker.hpp"

namespace pioneer_tracking {

class TrackerMarkers {
 public:
  explicit TrackerMarkers(std::string frame, std::size_t max_points = 5000)
      : frame_(std::move(frame)), max_points_(max_points) {}

  /// Records one control step (the controlled point joins the travelled path).
  void add(const TrackerStep& s);
  /// Forgets the travelled path (a restart).
  void reset() {
    real_.clear();
    modified_.clear();
  }
  /// The markers now; `desired` is sampled from the tracker's trajectory and anchor.
  visualization_msgs::MarkerArray build(const TrackerCore& core, const TrackerStep& last) const;
  std::size_t travelledPoints() const { return real_.size(); }

 private:
  void addPaths(visualization_msgs::MarkerArray& arr, const TrackerCore& core,
                const TrackerStep& last) const;
  void addZones(visualization_msgs::MarkerArray& arr, const ForceFieldParams& ap,
                const TrackerStep& last) const;
  void addObstacles(visualization_msgs::MarkerArray& arr, const ObstacleSet& obs,
                    double stamp) const;
  void addAvoidance(visualization_msgs::MarkerArray& arr, const TrackerStep& last) const;

  std::string frame_;
  std::size_t max_points_;
  std::vector<Vec2> real_;
  std::vector<Vec2> modified_;  ///< xd_alpha of the latest avoidance
  bool was_avoiding_ = false;
};

}  // namespace pioneer_tracking
