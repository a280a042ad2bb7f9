// Robot geometry from a URDF (urdfdom): the footprint is the 2-D projection of base_link's
// collision box, the laser mount is the fixed joint base_link → `laser_link`, the wheel
// separation and radius come from the two continuous joints named *left_wheel* / *right_wheel*
// and their links' collision cylinders. The URDF is the single source of geometry: the core's
// RobotGeometry defaults are checked against urdf/pioneer3dx.urdf by a test.
#pragma once

#include <stdexcept>
#include <string>

#include "pioneer_tracking/core/robot_geometry.hpp"

namespace pioneer_tracking {

/// A URDF that cannot give the geometry: what() names the file (or "robot_description"), the
/// element and the problem, on one line.
class RobotDescriptionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses URDF XML text; `source` names it in messages. Throws RobotDescriptionError.
RobotGeometry parseRobotGeometry(const std::string& urdf_xml, const std::string& source,
                                 const std::string& base_link = "base_link",
                                 const std::string& laser_link = "laser");

/// Reads and parses a URDF file. Throws RobotDescriptionError.
RobotGeometry loadRobotGeometry(const std::string& path, const std::string& base_link = "base_link",
                                const std::string& laser_link = "laser");

}  // namespace pioneer_tracking
