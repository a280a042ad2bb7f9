#include "pioneer_tracking/ros/conversions.hpp"

#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>

#include <cmath>

namespace pioneer_tracking {

geometry_msgs::Pose toPoseMsg(const Pose2& p) {
  geometry_msgs::Pose m;
  m.position.x = p.x;
  m.position.y = p.y;
  m.orientation.z = std::sin(0.5 * p.yaw);
  m.orientation.w = std::cos(0.5 * p.yaw);
  return m;
}

geometry_msgs::Transform toTransformMsg(const Pose2& p) {
  geometry_msgs::Transform t;
  t.translation.x = p.x;
  t.translation.y = p.y;
  t.rotation.z = std::sin(0.5 * p.yaw);
  t.rotation.w = std::cos(0.5 * p.yaw);
  return t;
}

double yawOf(const geometry_msgs::Quaternion& q) {
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

Pose2 toPose2(const geometry_msgs::Pose& p) {
  return {p.position.x, p.position.y, yawOf(p.orientation)};
}

Pose2 toPose2(const geometry_msgs::Transform& t) {
  const tf2::Quaternion q(t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w);
  return {t.translation.x, t.translation.y, tf2::getYaw(q)};
}

Pose2 inverse(const Pose2& p) {
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  return {-(c * p.x + s * p.y), -(-s * p.x + c * p.y), -p.yaw};
}

geometry_msgs::Twist toTwist(const Command& c) {
  geometry_msgs::Twist t;
  t.linear.x = c.u;
  t.angular.z = c.omega;
  return t;
}

Command toCommand(const geometry_msgs::Twist& t) { return {t.linear.x, t.angular.z}; }

OdometryInput toOdometryInput(const nav_msgs::Odometry& msg) {
  OdometryInput in;
  in.stamp = msg.header.stamp.toSec();
  in.x = msg.pose.pose.position.x;
  in.y = msg.pose.pose.position.y;
  in.z = msg.pose.pose.position.z;
  in.qx = msg.pose.pose.orientation.x;
  in.qy = msg.pose.pose.orientation.y;
  in.qz = msg.pose.pose.orientation.z;
  in.qw = msg.pose.pose.orientation.w;
  in.u = msg.twist.twist.linear.x;
  in.omega = msg.twist.twist.angular.z;
  return in;
}

ScanInput toScanInput(const sensor_msgs::LaserScan& msg) {
  ScanInput in;
  in.stamp = msg.header.stamp.toSec();
  in.angle_min = msg.angle_min;
  in.angle_max = msg.angle_max;
  in.angle_increment = msg.angle_increment;
  in.range_min = msg.range_min;
  in.range_max = msg.range_max;
  in.ranges = msg.ranges;
  in.intensities = msg.intensities.size();
  return in;
}

ros::Time toRosTime(double t) { return t > 0.0 ? ros::Time(t) : ros::Time(0, 0); }

void fillScan(const LaserParams& p, const std::vector<double>& ranges, const std::string& frame,
              double stamp, sensor_msgs::LaserScan& msg) {
  msg.header.frame_id = frame;
  msg.header.stamp = toRosTime(stamp);
  msg.angle_min = static_cast<float>(p.angle_min);
  msg.angle_max = static_cast<float>(p.angle_max);
  msg.angle_increment = static_cast<float>(p.angleIncrement());
  msg.scan_time = static_cast<float>(1.0 / p.rate);
  msg.time_increment = 0.0f;  // all beams at the scan's instant (the world is sampled at once)
  msg.range_min = static_cast<float>(p.range_min);
  msg.range_max = static_cast<float>(p.range_max);
  msg.ranges.resize(ranges.size());
  for (size_t i = 0; i < ranges.size(); ++i) msg.ranges[i] = static_cast<float>(ranges[i]);
  msg.intensities.clear();
}

visualization_msgs::Marker markerBase(const std::string& frame, const std::string& ns, int id,
                                      int type, double stamp, float r, float g, float b) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.header.stamp = toRosTime(stamp);
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.color.r = r;
  m.color.g = g;
  m.color.b = b;
  m.color.a = 1.0f;
  return m;
}

visualization_msgs::Marker shapeMarker(const Shape& s, const std::string& frame,
                                       const std::string& ns, int id, double stamp, float r,
                                       float g, float b) {
  visualization_msgs::Marker m = markerBase(frame, ns, id, 0, stamp, r, g, b);
  auto point = [](const Vec2& v) {
    geometry_msgs::Point p;
    p.x = v.x();
    p.y = v.y();
    return p;
  };
  switch (s.kind) {
    case Shape::Kind::kCircle:
      m.type = visualization_msgs::Marker::CYLINDER;
      m.pose.position = point(s.center);
      m.pose.position.z = 0.25;
      m.scale.x = m.scale.y = 2.0 * s.radius;
      m.scale.z = 0.5;
      break;
    case Shape::Kind::kPolygon:
      m.type = visualization_msgs::Marker::LINE_STRIP;
      m.scale.x = 0.04;
      for (const auto& v : s.points) m.points.push_back(point(v));
      if (!s.points.empty()) m.points.push_back(point(s.points.front()));
      break;
    case Shape::Kind::kSegment:
      m.type = visualization_msgs::Marker::LINE_LIST;
      m.scale.x = 0.05;
      for (const auto& v : s.points) m.points.push_back(point(v));
      break;
  }
  return m;
}

}  // namespace pioneer_tracking
