#include "pioneer_tracking/io/robot_description.hpp"

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace pioneer_tracking {

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& element,
                       const std::string& problem) {
  throw RobotDescriptionError(source + ": " + element + ": " + problem);
}

double yawOf(const urdf::Rotation& r) {
  double roll, pitch, yaw;
  r.getRPY(roll, pitch, yaw);
  return yaw;
}

}  // namespace

RobotGeometry parseRobotGeometry(const std::string& xml, const std::string& source,
                                 const std::string& base_link, const std::string& laser_link) {
  if (xml.empty()) fail(source, "robot", "empty robot description");
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) fail(source, "robot", "not a valid URDF (urdfdom could not parse it)");
  RobotGeometry g;

  urdf::LinkConstSharedPtr base = model->getLink(base_link);
  if (!base) fail(source, "link '" + base_link + "'", "missing");
  if (!base->collision || !base->collision->geometry ||
      base->collision->geometry->type != urdf::Geometry::BOX) {
    fail(source, "link '" + base_link + "'/collision",
         "needs a <box> collision geometry (the footprint)");
  }
  const auto* box = static_cast<const urdf::Box*>(base->collision->geometry.get());
  if (!(box->dim.x > 0.0) || !(box->dim.y > 0.0)) {
    fail(source, "link '" + base_link + "'/collision/box", "size must be positive");
  }
  const urdf::Pose& bo = base->collision->origin;
  g.footprint =
      Shape::box(Vec2(bo.position.x, bo.position.y), box->dim.x, box->dim.y, yawOf(bo.rotation));

  urdf::LinkConstSharedPtr laser = model->getLink(laser_link);
  if (!laser) fail(source, "link '" + laser_link + "'", "missing (the LMS200)");
  urdf::JointConstSharedPtr lj = laser->parent_joint;
  if (!lj || lj->parent_link_name != base_link) {
    fail(source, "joint to '" + laser_link + "'", "must be a joint from '" + base_link + "'");
  }
  const urdf::Pose& lo = lj->parent_to_joint_origin_transform;
  g.laser_mount = Pose2{lo.position.x, lo.position.y, yawOf(lo.rotation)};

  urdf::JointConstSharedPtr left, right;
  for (const auto& kv : model->joints_) {
    if (kv.second->type != urdf::Joint::CONTINUOUS) continue;
    if (kv.first.find("left_wheel") != std::string::npos) left = kv.second;
    if (kv.first.find("right_wheel") != std::string::npos) right = kv.second;
  }
  if (!left || !right) {
    fail(source, "joints *left_wheel* / *right_wheel*", "two continuous wheel joints are needed");
  }
  g.left_wheel_joint = left->name;
  g.right_wheel_joint = right->name;
  g.wheel_separation = std::abs(left->parent_to_joint_origin_transform.position.y -
                                right->parent_to_joint_origin_transform.position.y);
  if (!(g.wheel_separation > 0.0)) fail(source, "wheel joints", "wheel separation must be > 0");
  urdf::LinkConstSharedPtr wheel = model->getLink(left->child_link_name);
  if (wheel && wheel->collision && wheel->collision->geometry &&
      wheel->collision->geometry->type == urdf::Geometry::CYLINDER) {
    g.wheel_radius = static_cast<const urdf::Cylinder*>(wheel->collision->geometry.get())->radius;
  } else {
    fail(source, "link '" + left->child_link_name + "'/collision",
         "needs a <cylinder> (the wheel)");
  }
  return g;
}

RobotGeometry loadRobotGeometry(const std::string& path, const std::string& base_link,
                                const std::string& laser_link) {
  std::ifstream f(path);
  if (!f) throw RobotDescriptionError(path + ": cannot open the URDF file");
  std::stringstream buf;
  buf << f.rdbuf();
  return parseRobotGeometry(buf.str(), path, base_link, laser_link);
}

}  // namespace pioneer_tracking
