// Conversions between ROS messages and the core's types — the only place where both meet.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <sensor_msgs/LaserScan.h>
#include <visualization_msgs/Marker.h>

#include <string>
#include <vector>

#include "pioneer_tracking/core/geometry.hpp"
#include "pioneer_tracking/core/types.hpp"
#include "pioneer_tracking/core/validators.hpp"
#include "pioneer_tracking/sim/laser.hpp"

namespace pioneer_tracking {

/// A planar pose as a 3-D pose (z = 0, rotation about z).
geometry_msgs::Pose toPoseMsg(const Pose2& p);
geometry_msgs::Transform toTransformMsg(const Pose2& p);
/// Yaw of a quaternion (assumed vertical-axis); the caller validates the quaternion first.
double yawOf(const geometry_msgs::Quaternion& q);
Pose2 toPose2(const geometry_msgs::Pose& p);
/// A transform (from tf2) as a planar pose: its translation's x, y and its rotation's yaw.
Pose2 toPose2(const geometry_msgs::Transform& t);
/// The inverse of a planar pose.
Pose2 inverse(const Pose2& p);

/// A Twist carrying (uc, ωc); every other field zero.
geometry_msgs::Twist toTwist(const Command& c);
/// The (linear.x, angular.z) of a Twist.
Command toCommand(const geometry_msgs::Twist& t);

/// The tracker's inputs from the messages, field by field and unchecked (TrackerCore validates
/// them): what tracker_node passes on before any transform to the trajectory's frame, and what
/// the fuzz target (test/fuzz/fuzz_tracker_cycle.cpp) feeds the core.
OdometryInput toOdometryInput(const nav_msgs::Odometry& msg);
ScanInput toScanInput(const sensor_msgs::LaserScan& msg);

/// Sim time in seconds to ros::Time (clamped at 0).
ros::Time toRosTime(double t);

/// A LaserScan message from the laser model's parameters and ranges (+inf stays +inf).
void fillScan(const LaserParams& p, const std::vector<double>& ranges, const std::string& frame,
              double stamp, sensor_msgs::LaserScan& msg);

/// A marker with its header, namespace, id, type and colour set (ADD, identity orientation).
visualization_msgs::Marker markerBase(const std::string& frame, const std::string& ns, int id,
                                      int type, double stamp, float r, float g, float b);

/// A marker drawing a shape (circle: cylinder; polygon: closed line strip; segment: line list).
visualization_msgs::Marker shapeMarker(const Shape& s, const std::string& frame,
                                       const std::string& ns, int id, double stamp, float r,
                                       float g, float b);

}  // namespace pioneer_tracking
