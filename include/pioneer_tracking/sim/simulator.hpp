// The simulator core: a world, one or more SimRobots with an LMS200 each, sim time, the realism
// profile (odometry noise, actuation latency), and the collision record. The ROS node
// `simulator_node` and the headless runner both drive this class, so a scenario gives the same
// motion with or without ROS. Eigen + std only.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "pioneer_tracking/sim/laser.hpp"
#include "pioneer_tracking/sim/profile.hpp"
#include "pioneer_tracking/sim/sim_robot.hpp"
#include "pioneer_tracking/sim/world.hpp"

namespace pioneer_tracking {

struct SimulatorParams {
  double period = 0.1;  ///< [s] one step (the robot's odometry cycle, ≈ 10 Hz)

  static const ParamTable<SimulatorParams>& params();
  ParamErrors validate() const;
};

/// What a robot's sensors report at the current sim time.
///
/// Measurement noise (the profile's σ) is added to the controlled point's state (x, y, ψ, u, ω),
/// exactly as the headless loop always did; the ROS node converts that to the base_link pose it
/// publishes, and the tracker converts back, so both see the same numbers. Odometry noise and laser
/// noise come from two independent seeded streams: adding a laser does not change the odometry
/// noise of a run.
struct Measurement {
  double time = 0.0;  ///< [s]
  State truth;        ///< ground truth, controlled point (eq. 1)
  State measured;     ///< truth + profile noise (what odometry reports, controlled point)
  Pose2 odom_base;    ///< base_link pose from the robot's odometry (drift), + the same noise
  Pose2 true_base;    ///< base_link ground truth
};

class Simulator {
 public:
  /// Throws InvalidParameter for bad parameters.
  Simulator(World world, const SimulatorParams& params, const ProfileParams& profile,
            std::uint64_t seed);

  /// Adds a robot; returns its index. `initial` is its state of eq. (1) (controlled point).
  std::size_t addRobot(const std::string& name, const ModelParams& model,
                       const SimRobotParams& params, const RobotGeometry& geometry,
                       const LaserParams& laser, const State& initial);

  std::size_t robotCount() const { return robots_.size(); }
  const SimRobot& robot(std::size_t i) const { return *robots_.at(i).robot; }
  /// Index of the robot called `name`, or -1.
  int findRobot(const std::string& name) const;
  const World& world() const { return world_; }
  double time() const { return time_; }
  double period() const { return params_.period; }

  /// A command for robot i received now; it acts after the profile's latency. Returns false
  /// (counted by the robot) when not finite.
  bool command(std::size_t i, const Command& c);
  /// Advances sim time by one period (the control period): the commands whose latency has
  /// expired are handed to their robots, every robot is integrated against the obstacles at the
  /// step's start time and against the other robots' footprints, and obstacles move with time.
  void step();

  /// Odometry of robot i now (draws the profile's noise: call once per published message).
  Measurement measure(std::size_t i);
  /// A laser scan of robot i now (draws laser noise), ranges per beam (+inf: nothing in range).
  void scan(std::size_t i, std::vector<double>& ranges);
  /// The same without noise (for tests and markers).
  void scanExact(std::size_t i, std::vector<double>& ranges) const;

  /// Every collision so far, in order.
  const std::vector<Collision>& collisions() const { return collisions_; }

  /// Back to time 0: robots at their initial states, queues and collisions cleared, noise
  /// streams re-seeded (a reset run repeats the first one exactly).
  void reset();
  /// Changes robot i's plant θ from now on (a load change; reset() restores the initial θ).
  /// Returns false for an unknown index; throws InvalidParameter for an invalid θ.
  bool setRobotTheta(std::size_t i, const Theta& theta);
  /// Teleports robot i (base_link pose, at rest). Returns false for an unknown index.
  bool setRobotPose(std::size_t i, const Pose2& base_pose);
  /// Moves a static obstacle to `pose` (its shape's first point or centre goes there, rotated by
  /// yaw about it), or shifts a moving obstacle's whole path by the offset from its current
  /// position. Returns false for an unknown name.
  bool setObstaclePose(const std::string& name, const Pose2& pose);

  /// World shapes seen by robot i now: every obstacle and every other robot's footprint.
  void shapesFor(std::size_t i, std::vector<Shape>& shapes, std::vector<std::string>* names) const;
  /// [m] Clearance of robot i's footprint to the nearest of those shapes now (+inf when there
  /// are none); `scratch` holds the shapes meanwhile (reused to spare an allocation per call).
  double clearanceOf(std::size_t i, std::vector<Shape>& scratch) const;

 private:
  struct Entry {
    std::unique_ptr<SimRobot> robot;
    LaserModel laser;
    State initial;
    std::deque<std::pair<double, Command>> queue;  ///< (time to act, command)
    Theta initial_theta;                           ///< the plant's θ at the start
  };
  World world_;
  World initial_world_;
  SimulatorParams params_;
  /// The profile's odometry resolution applied to a measurement (nothing when its steps are 0).
  void quantiseOdometry(Measurement& m, double a) const;
  ProfileParams profile_;
  std::uint64_t seed_;
  NoiseSource odom_noise_;
  NoiseSource laser_noise_;
  NoiseSource
      latency_noise_;  ///< the latency jitter (a third stream: adding it changes nothing else)
  double time_ = 0.0;
  std::vector<Entry> robots_;
  std::vector<Collision> collisions_;
  std::vector<Shape> scratch_shapes_;
  std::vector<std::string> scratch_names_;
};

}  // namespace pioneer_tracking
