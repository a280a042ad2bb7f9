// Shared by the rostest clients: spin ROS callbacks until a condition holds (wall time appears
// only as a guard against a hung run: false, a failure, never a pass), and read a string
// parameter of the test node.
#pragma once

#include <ros/ros.h>

#include <functional>
#include <string>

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

/// The test node's private string parameter `name` ("" when unset).
inline std::string privateParam(const std::string& name) {
  std::string v;
  ros::NodeHandle("~").getParam(name, v);
  return v;
}

}  // namespace pioneer_tracking
