// A scenario: everything one run needs — trajectory, robot (plant), realism profile, controller,
// metrics and run settings — as plain data. The YAML format and its loader live outside the core
// (pioneer_tracking_io); the simulator, the tracker node, the runner and the benchmarks all build
// their runs from this struct.
#pragma once

#include <cstdint>
#include <string>

#include "pioneer_tracking/core/controller.hpp"
#include "pioneer_tracking/core/dynamic_model.hpp"
#include "pioneer_tracking/core/force_field.hpp"
#include "pioneer_tracking/core/trajectory.hpp"
#include "pioneer_tracking/sim/closed_loop.hpp"
#include "pioneer_tracking/sim/laser.hpp"
#include "pioneer_tracking/sim/metrics.hpp"
#include "pioneer_tracking/sim/profile.hpp"
#include "pioneer_tracking/sim/sim_robot.hpp"
#include "pioneer_tracking/sim/world.hpp"

namespace pioneer_tracking {

struct Scenario {
  std::string name;         ///< short name, used in output file names
  std::string description;  ///< one line for reports
  std::string source;       ///< where it was loaded from (file path), for messages

  TrajectoryPtr trajectory;     ///< the reference of the controlled point
  std::string trajectory_type;  ///< circle | eight | line | polyline | csv

  std::string plant_name = "auto";    ///< θ set of the plant: auto (profile decides) or a name
  Theta plant_theta;                  ///< the resolved θ of the plant (see resolvePlant())
  bool plant_theta_explicit = false;  ///< θ given as numbers rather than by name
  double load_change_time = -1.0;     ///< [s] the plant's θ switches then (< 0: never)
  std::string load_change_name = "loaded";
  Theta load_change_theta = Theta::loaded();
  State initial;      ///< initial state of the controlled point (eq. 1)
  int substeps = 10;  ///< RK4 sub-steps per sample period

  std::string profile_name = "ideal";  ///< ideal | lab
  ProfileParams profile = ProfileParams::ideal();

  std::string preset = "default";  ///< paper | default: the base of `controller`
  std::string controller_theta_name = "nominal";
  ControllerParams controller = ControllerParams::defaults();  ///< includes a, u_max, ω_max

  MetricsParams metrics;

  ForceFieldParams avoidance;  ///< the modified force field (runs with the laser on)
  World world;                 ///< obstacles (empty: free space)
  bool laser_enabled = true;   ///< simulate the LMS200 (scans every sample)
  LaserParams laser;
  SimRobotParams sim;                 ///< watchdog, acceleration limits, drift (substeps above)
  RobotGeometry geometry;             ///< from robot.urdf, or the defaults (= urdf/pioneer3dx.urdf)
  std::string urdf;                   ///< the URDF the geometry came from ("" for the defaults)
  std::vector<std::string> warnings;  ///< e.g. assumption A3 broken by a moving obstacle

  double duration = -1.0;  ///< [s]; < 0: the trajectory's duration
  std::uint64_t seed = 0;

  /// The closed-loop configuration this scenario describes (plant θ resolved, profile, seed).
  ClosedLoopConfig closedLoopConfig() const;
  /// Chooses the plant's θ: an explicit set, else the named one, else ("auto") the profile's
  /// default plant. Call after changing plant_name or the profile.
  void resolvePlant();
};

}  // namespace pioneer_tracking
