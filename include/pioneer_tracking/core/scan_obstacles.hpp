// Perception for the tracker: the laser's scans paired with the odometry by stamp, turned into
// obstacles in the odom frame (extractObstacles), with the returns remembered from before and the
// movers tracked (ObstacleTracker). The force field and the local planners read the result.
// Eigen + std only.
#pragma once

#include <vector>

#include "pioneer_tracking/core/geometry.hpp"
#include "pioneer_tracking/core/obstacle_tracking.hpp"
#include "pioneer_tracking/core/obstacles.hpp"

namespace pioneer_tracking {

/// Keeps the newest scan until the robot's pose at its stamp is known, then turns it into
/// obstacles (pairing scans and odometry by stamp, whichever arrives first).
class ScanObstacles {
 public:
  explicit ScanObstacles(const ObstacleParams& params = {}, const TrackingParams& tracking = {})
      : params_(params), tracker_(tracking) {}
  void setParams(const ObstacleParams& p, const TrackingParams& t) {
    params_ = p;
    tracker_.setParams(t);
  }
  const ObstacleTracker& tracker() const { return tracker_; }
  /// A pose of base_link in odom with the twist at that stamp.
  void addPose(double stamp, const Pose2& base, double u, double omega);
  /// A validated scan (points in the laser frame, beam order) and the laser in base_link.
  void addScan(double stamp, const std::vector<Vec2>& points_laser, double angle_min,
               double angle_max, double angle_increment, const Pose2& laser_in_base);
  /// The same, taking the points' buffer: `points_laser` is left with an old buffer of the class
  /// (contents unspecified, capacity kept), so a caller that refills it every scan allocates
  /// nothing.
  void addScan(double stamp, std::vector<Vec2>&& points_laser, double angle_min, double angle_max,
               double angle_increment, const Pose2& laser_in_base);
  /// Turns the pending scan into obstacles when the pose at its stamp is known, with the returns
  /// remembered from before that are now outside the field of view (rememberObstacles); true
  /// when current() changed. A scan older than the pose history is dropped.
  bool update();
  const ObstacleSet& current() const { return current_; }
  bool haveObstacles() const { return have_current_; }
  void reset();

 private:
  void setPending(double stamp, double angle_min, double angle_max, double angle_increment,
                  const Pose2& laser_in_base);

  ObstacleParams params_;
  ObstacleTracker tracker_;
  PoseHistory history_;
  bool pending_ = false;
  double pending_stamp_ = 0.0, pending_increment_ = 0.0, fov_min_ = 0.0, fov_max_ = 0.0;
  Pose2 pending_mount_;
  std::vector<Vec2> pending_points_;
  ObstacleSet current_, previous_;
  bool have_current_ = false;
  ObstacleWork work_;  ///< extractObstacles' and rememberObstacles' buffers
};

}  // namespace pioneer_tracking
