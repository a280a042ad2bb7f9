// Shared by the rostest clients: spin ROS callbacks until a condition holds. Wall time appears
// only as a guard against a hung run (false: a failure, never a pass).
#pragma once

#include <ros/ros.h>

#include <functional>

namespace pioneer_tracking {

/// Spins until `pred` holds; false after `wall_limit` seconds.
inline bool spinUntil(const std::function<bool()>& pred, double wall_limit = 90.0) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(wall_limit);
  while (ros::ok() && !pred()) {
    if (ros::WallTime::now() > end) return false;
    ros::spinOnce();
    ros::WallDuration(0.0005).sleep();
  }
  return pred();
}

}  // namespace pioneer_tracking
