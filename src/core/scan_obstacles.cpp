#include "pioneer_tracking/core/scan_obstacles.hpp"

#include <algorithm>
#include <utility>

namespace pioneer_tracking {

void ScanObstacles::addPose(double stamp, const Pose2& base, double u, double omega) {
  history_.add(stamp, base, u, omega);
}

void ScanObstacles::addScan(double stamp, const std::vector<Vec2>& points_laser, double angle_min,
                            double angle_max, double angle_increment, const Pose2& laser_in_base) {
  setPending(stamp, angle_min, angle_max, angle_increment, laser_in_base);
  pending_points_ = points_laser;
}

void ScanObstacles::addScan(double stamp, std::vector<Vec2>&& points_laser, double angle_min,
                            double angle_max, double angle_increment, const Pose2& laser_in_base) {
  setPending(stamp, angle_min, angle_max, angle_increment, laser_in_base);
  pending_points_.swap(points_laser);  // the caller gets the old buffer back: no copy
}

void ScanObstacles::setPending(double stamp, double angle_min, double angle_max,
                               double angle_increment, const Pose2& laser_in_base) {
  pending_ = true;
  fov_min_ = std::min(angle_min, angle_max);
  fov_max_ = std::max(angle_min, angle_max);
  pending_stamp_ = stamp;
  pending_increment_ = angle_increment;
  pending_mount_ = laser_in_base;
}

bool ScanObstacles::update() {
  if (!pending_) return false;
  Pose2 base;
  if (!history_.at(pending_stamp_, base)) {
    // Older than the history: it will never be placed. Newer: wait for the next pose.
    if (history_.empty() || pending_stamp_ < history_.newest()) pending_ = false;
    return false;
  }
  std::swap(previous_, current_);
  current_.stamp = pending_stamp_;  // (extractObstacles stamps every return `seen` with it)
  extractObstacles(pending_points_, pending_increment_, base.compose(pending_mount_), params_,
                   current_, fov_min_, fov_max_, &work_);
  tracker_.update(current_);
  if (have_current_) rememberObstacles(previous_, fov_min_, fov_max_, params_, current_, &work_);
  pending_ = false;
  have_current_ = true;
  return true;
}

void ScanObstacles::reset() {
  history_.clear();
  pending_ = false;
  have_current_ = false;
  current_.clear();
  previous_.clear();
  tracker_.reset();
}

}  // namespace pioneer_tracking
