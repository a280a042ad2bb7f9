// simulator_node's messages: /clock, per robot the scan, odometry, ground truth, tf and joint
// states of one observation, the obstacles' markers and the collision events.
#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <sensor_msgs/LaserScan.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>

#include "pioneer_tracking/CollisionEvent.h"
#include "pioneer_tracking/ros/conversions.hpp"
#include "pioneer_tracking/ros/simulator_node.hpp"

namespace pioneer_tracking {

void SimulatorNode::publishClock() {
  rosgraph_msgs::Clock c;
  c.clock = toRosTime(sim_->time());
  clock_pub_.publish(c);
}

void SimulatorNode::publishObservation() {
  publishClock();
  const double t = sim_->time();
  for (size_t i = 0; i < robots_.size(); ++i) publishObservation(i, t);
  if (markers_pub_.getNumSubscribers() > 0) publishMarkers(t);
}

void SimulatorNode::publishObservation(size_t i, double t) {
  RobotIo& io = *robots_[i];
  const ros::Time stamp = toRosTime(t);
  // The scan first, then the odometry: a controller stepping on odometry then has the scan of
  // the same instant. Like the real driver, the laser publishes whether or not anybody listens
  // (and the noise stream stays the same either way).
  sim_->scan(i, ranges_);
  sensor_msgs::LaserScan scan;
  fillScan(io.scenario.laser, ranges_, io.laser_frame, t, scan);
  io.scan_pub.publish(scan);
  const Measurement m = sim_->measure(i);
  io.measured = m.measured;  // for the results (record())
  io.min_range = kInf;
  for (double r : ranges_) io.min_range = std::min(io.min_range, r);

  auto odometry = [&](const std::string& frame, const Pose2& pose, const State& vel) {
    nav_msgs::Odometry o;
    o.header.stamp = stamp;
    o.header.frame_id = frame;
    o.child_frame_id = io.base_frame;
    o.pose.pose = toPoseMsg(pose);
    o.twist.twist.linear.x = vel.u;
    o.twist.twist.angular.z = vel.omega;
    return o;
  };
  const nav_msgs::Odometry odom = odometry(io.odom_frame, m.odom_base, m.measured);
  io.pose_pub.publish(odom);
  io.truth_pub.publish(odometry(p_.map_frame, m.true_base, m.truth));

  geometry_msgs::TransformStamped tf_odom;
  tf_odom.header = odom.header;
  tf_odom.child_frame_id = io.base_frame;
  tf_odom.transform = toTransformMsg(m.odom_base);
  // map -> odom such that map -> odom -> base_link is the ground truth (REP 105).
  geometry_msgs::TransformStamped tf_map;
  tf_map.header.stamp = stamp;
  tf_map.header.frame_id = p_.map_frame;
  tf_map.child_frame_id = io.odom_frame;
  tf_map.transform = toTransformMsg(m.true_base.compose(inverse(m.odom_base)));
  tf_.sendTransform({tf_map, tf_odom});
  publishJoints(i, t, m.truth);
}

// Wheel angles for robot_state_publisher (RViz's robot model): integrated from the true motion,
// v_wheel = u ∓ ω·separation/2.
void SimulatorNode::publishJoints(size_t i, double t, const State& truth) {
  RobotIo& io = *robots_[i];
  const RobotGeometry& g = sim_->robot(i).geometry();
  const double dt = t - io.last_joint_time;
  if (dt > 0.0) {
    io.wheel_left += (truth.u - 0.5 * g.wheel_separation * truth.omega) * dt / g.wheel_radius;
    io.wheel_right += (truth.u + 0.5 * g.wheel_separation * truth.omega) * dt / g.wheel_radius;
  }
  io.last_joint_time = t;
  sensor_msgs::JointState js;
  js.header.stamp = toRosTime(t);
  js.name = {g.left_wheel_joint, g.right_wheel_joint};
  js.position = {io.wheel_left, io.wheel_right};
  io.joints_pub.publish(js);
}

void SimulatorNode::publishMarkers(double t) {
  visualization_msgs::MarkerArray arr;
  const World& w = sim_->world();
  for (size_t i = 0; i < w.obstacles.size(); ++i) {
    const Obstacle& o = w.obstacles[i];
    arr.markers.push_back(shapeMarker(o.shapeAt(t), p_.map_frame, o.moving ? "moving" : "static",
                                      static_cast<int>(i), t, o.moving ? 0.9f : 0.4f, 0.4f,
                                      o.moving ? 0.1f : 0.4f));
  }
  markers_pub_.publish(arr);
}

void SimulatorNode::publishCollisions() {
  const auto& all = sim_->collisions();
  for (; collisions_published_ < all.size(); ++collisions_published_) {
    const Collision& c = all[collisions_published_];
    pioneer_tracking::CollisionEvent msg;
    msg.header.stamp = toRosTime(c.time);
    msg.header.frame_id = p_.map_frame;
    msg.robot = c.robot;
    msg.obstacle = c.obstacle;
    msg.position.x = c.position.x();
    msg.position.y = c.position.y();
    msg.closing_speed = c.closing_speed;
    msg.robot_at_fault = c.robot_at_fault;
    collision_pub_.publish(msg);
    for (const auto& io : robots_) {
      if (io->collision_pub && io->name == c.robot) io->collision_pub.publish(msg);
    }
    ROS_WARN(
        "simulator_node: collision at t = %.2f s%s%s with '%s' at (%.2f, %.2f), closing "
        "%.3f m/s%s",
        c.time, robots_.size() > 1 ? " of " : "", robots_.size() > 1 ? c.robot.c_str() : "",
        c.obstacle.c_str(), c.position.x(), c.position.y(), c.closing_speed,
        c.robot_at_fault ? " (robot at fault)" : "");
  }
}

}  // namespace pioneer_tracking
