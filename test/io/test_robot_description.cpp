// The URDF is the single source of geometry: urdf/pioneer3dx.urdf parses to exactly the core's
// RobotGeometry defaults (which the headless runner uses when no URDF is named), and a URDF that
// cannot give the geometry is refused with one line naming the element.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "pioneer_tracking/io/robot_description.hpp"

using namespace pioneer_tracking;

namespace {
std::string urdfPath() { return std::string(PT_SOURCE_DIR) + "/urdf/pioneer3dx.urdf"; }
std::string readUrdf() {
  std::ifstream f(urdfPath());
  std::stringstream b;
  b << f.rdbuf();
  return b.str();
}
std::string error(const std::string& xml) {
  try {
    parseRobotGeometry(xml, "robot_description");
  } catch (const RobotDescriptionError& e) {
    return e.what();
  }
  return "accepted";
}
}  // namespace

TEST(RobotDescription, UrdfMatchesTheCoreDefaults) {
  const RobotGeometry u = loadRobotGeometry(urdfPath());
  const RobotGeometry d;
  ASSERT_EQ(u.footprint.points.size(), d.footprint.points.size());
  for (size_t i = 0; i < d.footprint.points.size(); ++i) {
    EXPECT_NEAR((u.footprint.points[i] - d.footprint.points[i]).norm(), 0.0, 1e-12) << i;
  }
  EXPECT_NEAR(u.laser_mount.x, d.laser_mount.x, 1e-12);
  EXPECT_NEAR(u.laser_mount.y, d.laser_mount.y, 1e-12);
  EXPECT_NEAR(u.laser_mount.yaw, d.laser_mount.yaw, 1e-12);
  EXPECT_NEAR(u.wheel_separation, d.wheel_separation, 1e-12);
  EXPECT_NEAR(u.wheel_radius, d.wheel_radius, 1e-12);
  // The Pioneer 3-DX body: 0.511 m long (0.210 ahead of the axle, 0.301 behind), 0.425 m wide.
  double minx = 1e9, maxx = -1e9, miny = 1e9, maxy = -1e9;
  for (const auto& p : u.footprint.points) {
    minx = std::min(minx, p.x());
    maxx = std::max(maxx, p.x());
    miny = std::min(miny, p.y());
    maxy = std::max(maxy, p.y());
  }
  EXPECT_NEAR(maxx, 0.210, 1e-9);
  EXPECT_NEAR(minx, -0.301, 1e-9);
  EXPECT_NEAR(maxy - miny, 0.425, 1e-9);
}

TEST(RobotDescription, BadUrdfRefusedWithOneLine) {
  EXPECT_EQ(error(""), "robot_description: robot: empty robot description");
  EXPECT_EQ(error("<robot name='x'><link"),
            "robot_description: robot: not a valid URDF (urdfdom could not parse it)");
  std::string no_laser = readUrdf();
  const auto a = no_laser.find("<link name=\"laser\">");
  const auto b = no_laser.find("</robot>");
  no_laser = no_laser.substr(0, a) + no_laser.substr(b);
  EXPECT_EQ(error(no_laser), "robot_description: link 'laser': missing (the LMS200)");
  std::string sphere = readUrdf();
  const auto c =
      sphere.find("<geometry><box size=\"0.511 0.425 0.237\"/></geometry>\n    </collision>");
  ASSERT_NE(c, std::string::npos);
  sphere.replace(c, std::string("<geometry><box size=\"0.511 0.425 0.237\"/></geometry>").size(),
                 "<geometry><sphere radius=\"0.3\"/></geometry>");
  EXPECT_EQ(error(sphere),
            "robot_description: link 'base_link'/collision: needs a <box> collision geometry (the "
            "footprint)");
}
