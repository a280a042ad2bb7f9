// The scenario format: every key is read, every rejection names file, line and key.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "pioneer_tracking/io/scenario_loader.hpp"

using namespace pioneer_tracking;

namespace {

std::string sourceDir() { return PT_SOURCE_DIR; }

// The error message of parsing `yaml`, or "accepted".
std::string error(const std::string& yaml, const ScenarioOverrides& ov = {}) {
  try {
    parseScenario(yaml, "s.yaml", ".", ov);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "accepted";
}

const char* kMinimal = "trajectory: {type: circle}\n";

}  // namespace

TEST(ScenarioLoader, MinimalFileGetsExplicitDefaults) {
  const Scenario s = parseScenario(kMinimal, "dir/minimal.yaml", ".");
  EXPECT_EQ(s.name, "minimal");
  EXPECT_EQ(s.trajectory_type, "circle");
  EXPECT_EQ(s.profile_name, "ideal");
  EXPECT_EQ(s.preset, "default");
  EXPECT_EQ(s.plant_name, "auto");
  EXPECT_EQ(s.plant_theta.theta1, Theta::nominal().theta1);  // ideal -> nominal
  EXPECT_FALSE(s.controller.allow_reverse);
  EXPECT_EQ(s.controller.k_x, ControllerParams::defaults().k_x);
  EXPECT_TRUE(s.controller.predict_step);  // the default law, not the paper preset
  EXPECT_EQ(s.substeps, 10);
  EXPECT_EQ(s.seed, 0u);
  EXPECT_LT(s.duration, 0.0);
  EXPECT_NEAR(s.trajectory->duration(), 2 * M_PI / (38.2 * M_PI / 180.0), 1e-9);  // one lap
}

TEST(ScenarioLoader, EveryKeyIsRead) {
  const std::string yaml = R"(
name: all
description: every key
duration: 12.5
seed: 77
substeps: 4
trajectory: {type: circle, center: [1.0, -2.0], radius: 0.7, angular_rate: -0.5, phase: 0.3,
             duration: 20.0}
robot:
  theta: {theta1: 0.3, theta2: 0.31, theta3: -0.01, theta4: 0.98, theta5: 0.02, theta6: 1.05}
  a: 0.15
  u_max: 0.5
  omega_max: 0.9
  initial: {x: 0.1, y: 0.2, psi: 0.3, u: 0.04, omega: 0.05}
profile: {name: lab, position_noise: 0.003, heading_noise: 0.001, velocity_noise: 0.02,
          angular_velocity_noise: 0.03, latency_samples: 2}
controller: {preset: paper, theta: loaded, period: 0.05, k_x: 0.8, k_y: 0.7, k_psi: 0.2,
             k_u: 0.95, k_omega: 0.9, allow_reverse: false, kinematic_only: true}
metrics: {reach_threshold: 0.03, settle_step: 0.0002}
world: {}
avoidance: {}
)";
  const Scenario s = parseScenario(yaml, "all.yaml", ".");
  EXPECT_EQ(s.name, "all");
  EXPECT_EQ(s.description, "every key");
  EXPECT_EQ(s.duration, 12.5);
  EXPECT_EQ(s.seed, 77u);
  EXPECT_EQ(s.substeps, 4);
  EXPECT_NEAR(
      (s.trajectory->position(0.0) - Vec2(1.0 + 0.7 * std::cos(0.3), -2.0 + 0.7 * std::sin(0.3)))
          .norm(),
      0.0, 1e-12);
  EXPECT_EQ(s.trajectory->duration(), 20.0);
  EXPECT_TRUE(s.plant_theta_explicit);
  EXPECT_EQ(s.plant_theta.theta1, 0.3);
  EXPECT_EQ(s.plant_theta.theta6, 1.05);
  EXPECT_EQ(s.controller.model.a, 0.15);
  EXPECT_EQ(s.controller.u_max, 0.5);
  EXPECT_EQ(s.controller.omega_max, 0.9);
  EXPECT_EQ(s.initial.x, 0.1);
  EXPECT_EQ(s.initial.omega, 0.05);
  EXPECT_EQ(s.profile_name, "lab");
  EXPECT_EQ(s.profile.position_noise, 0.003);
  EXPECT_EQ(s.profile.heading_noise, 0.001);
  EXPECT_EQ(s.profile.velocity_noise, 0.02);
  EXPECT_EQ(s.profile.angular_velocity_noise, 0.03);
  EXPECT_EQ(s.profile.latency_samples, 2);
  EXPECT_EQ(s.preset, "paper");
  EXPECT_EQ(s.controller_theta_name, "loaded");
  EXPECT_EQ(s.controller.model.theta.theta1, Theta::loaded().theta1);
  EXPECT_EQ(s.controller.period, 0.05);
  EXPECT_EQ(s.controller.k_x, 0.8);
  EXPECT_EQ(s.controller.k_y, 0.7);
  EXPECT_EQ(s.controller.k_psi, 0.2);
  EXPECT_EQ(s.controller.k_u, 0.95);
  EXPECT_EQ(s.controller.k_omega, 0.9);
  EXPECT_FALSE(s.controller.allow_reverse);  // explicit key beats the paper preset's true
  EXPECT_TRUE(s.controller.kinematic_only);
  EXPECT_EQ(s.metrics.reach_threshold, 0.03);
  EXPECT_EQ(s.metrics.settle_step, 0.0002);
  // The closed-loop configuration carries all of it.
  const ClosedLoopConfig c = s.closedLoopConfig();
  EXPECT_EQ(c.plant.a, 0.15);
  EXPECT_EQ(c.plant.theta.theta2, 0.31);
  EXPECT_EQ(c.robot.substeps, 4);
  EXPECT_EQ(c.seed, 77u);
  EXPECT_EQ(c.profile.latency_samples, 2);
}

TEST(ScenarioLoader, EveryTrajectoryType) {
  EXPECT_EQ(parseScenario("trajectory: {type: eight, radius: 1.0}", "e.yaml", ".").trajectory_type,
            "eight");
  const Scenario l = parseScenario(
      "trajectory: {type: line, start: [0, 0], end: [3, 4], speed: 0.5}", "l.yaml", ".");
  EXPECT_NEAR(l.trajectory->duration(), 10.0, 1e-12);
  const Scenario p = parseScenario(
      "trajectory: {type: polyline, waypoints: [[0, 0], [1, 0], [1, 1]], speed: 0.25}", "p.yaml",
      ".");
  EXPECT_NEAR(p.trajectory->duration(), 8.0, 1e-12);
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream f(dir + "/points.csv");
    f << "t,x,y\n0,0,0\n1,1,0\n2,1,1\n";
  }
  const Scenario c = parseScenario("trajectory: {type: csv, file: points.csv}", "c.yaml", dir);
  EXPECT_NEAR(c.trajectory->duration(), 2.0, 1e-12);
}

TEST(ScenarioLoader, PaperScenarioFilesLoad) {
  // The paper's trajectories with the project's default preset, which never reverses (a scenario
  // may be run on the robot); the paper's law as printed (|u| <= u_max, reversing) on request.
  ScenarioOverrides paper;
  paper.preset = "paper";
  for (const char* name : {"circle", "eight"}) {
    const std::string file = sourceDir() + "/config/scenarios/" + name + ".yaml";
    const Scenario s = loadScenario(file);
    EXPECT_EQ(s.name, name);
    EXPECT_EQ(s.preset, "default");
    EXPECT_FALSE(s.controller.allow_reverse);
    EXPECT_EQ(s.controller.u_max, 0.6);
    EXPECT_NEAR(s.controller.omega_max, M_PI / 3.0, 1e-15);
    const Scenario p = loadScenario(file, paper);
    EXPECT_EQ(p.preset, "paper");
    EXPECT_TRUE(p.controller.allow_reverse);
    EXPECT_EQ(p.controller.u_max, 0.6);
  }
  // No shipped scenario reverses: reproducing the paper's reversing is asked for explicitly.
  int files = 0;
  for (const auto& f :
       std::filesystem::recursive_directory_iterator(sourceDir() + "/config/scenarios")) {
    if (f.path().extension() != ".yaml") continue;
    ++files;
    const Scenario s = loadScenario(f.path().string());
    EXPECT_FALSE(s.controller.allow_reverse) << f.path() << " reverses (preset " << s.preset << ")";
  }
  EXPECT_GE(files, 15);
  const Scenario c = loadScenario(sourceDir() + "/config/scenarios/circle.yaml");
  EXPECT_NEAR(c.trajectory->sample(1.0).v.norm(), 0.4, 1e-3);  // u_ref = 0.4 m/s
  EXPECT_EQ(c.initial.x, 0.0);
  const Scenario e = loadScenario(sourceDir() + "/config/scenarios/eight.yaml");
  EXPECT_EQ(e.initial.x, 0.5);
}

TEST(ScenarioLoader, RejectsUnknownKeysEverywhere) {
  EXPECT_EQ(error("trajectory: {type: circle}\nspeed: 1\n"),
            "s.yaml:2: speed: unknown key (known: avoidance, controller, description, duration, "
            "metrics, name, profile, robot, seed, substeps, trajectory, world)");
  EXPECT_NE(error("trajectory: {type: circle, speed: 1}")
                .find("s.yaml:1: trajectory.speed: unknown key for a circle"),
            std::string::npos);
  EXPECT_NE(error("trajectory: {type: eight, phase: 1}")
                .find("trajectory.phase: unknown key for an eight"),
            std::string::npos);
  EXPECT_NE(error("trajectory: {type: line, radius: 1}")
                .find("trajectory.radius: unknown key for a line"),
            std::string::npos);
  EXPECT_NE(error("trajectory: {type: polyline, waypoints: [[0,0],[1,0]], end: [1, 1]}")
                .find("trajectory.end: unknown key for a polyline"),
            std::string::npos);
  EXPECT_NE(error("trajectory: {type: csv, file: x.csv, speed: 1}")
                .find("trajectory.speed: unknown key for a csv"),
            std::string::npos);
  EXPECT_NE(
      error(std::string(kMinimal) + "robot: {mass: 20}").find("s.yaml:2: robot.mass: unknown key"),
      std::string::npos);
  EXPECT_NE(error(std::string(kMinimal) + "robot: {initial: {z: 1}}")
                .find("robot.initial.z: unknown key"),
            std::string::npos);
  EXPECT_NE(error(std::string(kMinimal) + "profile: {noise: 1}").find("profile.noise: unknown key"),
            std::string::npos);
  EXPECT_NE(
      error(std::string(kMinimal) + "controller: {k_z: 1}").find("controller.k_z: unknown key"),
      std::string::npos);
  // The controller's limits and geometry live in `robot`: one place for each value.
  EXPECT_NE(
      error(std::string(kMinimal) + "controller: {u_max: 1}").find("controller.u_max: unknown key"),
      std::string::npos);
  EXPECT_NE(error(std::string(kMinimal) + "metrics: {threshold: 1}")
                .find("metrics.threshold: unknown key"),
            std::string::npos);
  EXPECT_NE(error(std::string(kMinimal) + "robot: {theta: {theta1: 1, theta2: 1, theta3: 0, "
                                          "theta4: 1, theta5: 0, theta6: 1, theta7: 1}}")
                .find("robot.theta.theta7: unknown key"),
            std::string::npos);
}

TEST(ScenarioLoader, AvoidanceSection) {
  const Scenario sc = parseScenario(
      std::string(kMinimal) +
          "avoidance: {c_f: 0.23, rho: 0.167, enabled: false, obstacles: {wall_length: 1.5}}",
      "test.yaml");
  EXPECT_EQ(sc.avoidance.c_f, 0.23);
  EXPECT_EQ(sc.avoidance.rho, 0.167);
  EXPECT_FALSE(sc.avoidance.enabled);
  EXPECT_EQ(sc.avoidance.obstacles.wall_length, 1.5);
  EXPECT_EQ(sc.closedLoopConfig().avoidance.c_f, 0.23);
  EXPECT_NE(error(std::string(kMinimal) + "avoidance: {c_g: 1}").find("avoidance.c_g"),
            std::string::npos);
  EXPECT_NE(error(std::string(kMinimal) + "avoidance: {rho: 1.5}")
                .find("avoidance.rho: 1.5 is out of range: allowed (0, 1]"),
            std::string::npos);
  EXPECT_NE(error(std::string(kMinimal) + "avoidance: {d: 0.9}").find("greater than d"),
            std::string::npos);
  EXPECT_NE(error(std::string(kMinimal) + "avoidance: {obstacles: {cluster_gap: -1}}")
                .find("avoidance.obstacles.cluster_gap"),
            std::string::npos);
  EXPECT_NE(error(std::string(kMinimal) + "world: [1]").find("world: must be a map"),
            std::string::npos);
  EXPECT_EQ(error(std::string(kMinimal) + "world:\navoidance: {}\n"), "accepted");
}

// The avoidance method by name, and the baselines' own sections.
TEST(ScenarioLoader, AvoidanceMethodAndBaselineSections) {
  EXPECT_EQ(parseScenario(kMinimal, "a.yaml").avoidance.method, AvoidanceMethod::kForceField);
  const Scenario sc = parseScenario(
      std::string(kMinimal) +
          "avoidance: {method: dwa, dwa: {omega_samples: 31, w_goal: 2.5}, potential_field: "
          "{eta: 0.02}}",
      "b.yaml");
  EXPECT_EQ(sc.avoidance.method, AvoidanceMethod::kDwa);
  EXPECT_EQ(sc.avoidance.dwa.omega_samples, 31);
  EXPECT_EQ(sc.avoidance.dwa.w_goal, 2.5);
  EXPECT_EQ(sc.avoidance.potential_field.eta, 0.02);
  EXPECT_EQ(parseScenario(std::string(kMinimal) + "avoidance: {method: potential_field}", "c.yaml")
                .avoidance.method,
            AvoidanceMethod::kPotentialField);
  EXPECT_EQ(error(std::string(kMinimal) + "avoidance: {method: vfh}"),
            "s.yaml:2: avoidance.method: 'vfh' is not one of force_field, potential_field, dwa");
  EXPECT_NE(error(std::string(kMinimal) + "avoidance: {dwa: {v_samples: 0}}")
                .find("avoidance.dwa.v_samples: 0 is out of range: allowed [1, 50]"),
            std::string::npos);
  EXPECT_NE(
      error(std::string(kMinimal) + "avoidance: {dwa: {horizon: 0.5, step: 0.8}}").find("dwa/step"),
      std::string::npos);
  EXPECT_NE(error(std::string(kMinimal) + "avoidance: {potential_field: {rho_0: 1}}")
                .find("avoidance.potential_field.rho_0"),
            std::string::npos);
}

TEST(ScenarioLoader, WorldObstaclesOfEveryKind) {
  const std::string yaml = std::string(kMinimal) + R"(
world:
  name: w
  obstacles:
    - {name: wall, type: segment, points: [[0, 0], [4, 0]]}
    - {name: crate, type: box, center: [1, 2], size: [0.6, 0.4], yaw: 0.5}
    - {name: table, type: polygon, points: [[0, 3], [1, 3], [1, 4]]}
    - {name: pillar, type: circle, center: [3, 3], radius: 0.2}
    - name: person
      type: circle
      radius: 0.25
      path: {type: pingpong, points: [[0, -2], [4, -2]], speed: 0.3, phase: 0.5}
    - name: robot2
      type: box
      size: [0.511, 0.425]
      path: {type: circle, center: [0, 0], radius: 2.0, speed: 0.2}
    - {type: circle, radius: 0.3, path: {type: loop, points: [[5, 5], [6, 5], [6, 6]], speed: 0.4}}
robot:
  laser: {enabled: false, beams: 361, noise_sigma: 0.01}
  sim: {watchdog_timeout: 0.7, accel_limits: true, odom_scale_error: 0.01}
)";
  const Scenario s = parseScenario(yaml, "w.yaml", ".");
  ASSERT_EQ(s.world.obstacles.size(), 7u);
  EXPECT_EQ(s.world.name, "w");
  EXPECT_EQ(s.world.obstacles[0].shape.kind, Shape::Kind::kSegment);
  EXPECT_EQ(s.world.obstacles[1].shape.kind, Shape::Kind::kPolygon);  // a box is a polygon
  EXPECT_EQ(s.world.obstacles[2].shape.points.size(), 3u);
  EXPECT_EQ(s.world.obstacles[3].shape.radius, 0.2);
  EXPECT_TRUE(s.world.obstacles[4].moving);
  EXPECT_EQ(s.world.obstacles[4].path.kind, MotionPath::Kind::kPingPong);
  EXPECT_EQ(s.world.obstacles[4].path.phase, 0.5);
  EXPECT_EQ(s.world.obstacles[5].path.kind, MotionPath::Kind::kCircle);
  EXPECT_EQ(s.world.obstacles[6].path.kind, MotionPath::Kind::kLoop);
  EXPECT_EQ(s.world.obstacles[6].name, "obstacle_6");
  EXPECT_FALSE(s.laser_enabled);
  EXPECT_EQ(s.laser.beams, 361);
  EXPECT_EQ(s.laser.noise_sigma, 0.01);
  EXPECT_EQ(s.sim.watchdog_timeout, 0.7);
  EXPECT_TRUE(s.sim.accel_limits);
  EXPECT_EQ(s.sim.odom_scale_error, 0.01);
  EXPECT_TRUE(s.warnings.empty());
  const ClosedLoopConfig c = s.closedLoopConfig();
  EXPECT_EQ(c.world.obstacles.size(), 7u);
  EXPECT_FALSE(c.laser);
  EXPECT_TRUE(c.robot.accel_limits);
}

TEST(ScenarioLoader, WorldRejections) {
  const std::string w = std::string(kMinimal) + "world:\n  obstacles:\n    - ";
  EXPECT_EQ(
      error(w + "{type: blob}"),
      "s.yaml:4: world.obstacles[0].type: 'blob' is not one of segment, box, polygon, circle");
  EXPECT_EQ(error(w + "{type: circle}"), "s.yaml:4: world.obstacles[0].radius: missing");
  EXPECT_EQ(error(w + "{type: circle, radius: 1, size: [1, 1]}"),
            "s.yaml:4: world.obstacles[0].size: unknown key for a circle (known: center, name, "
            "path, radius, type)");
  EXPECT_EQ(error(w + "{type: segment, points: [[0, 0]]}"),
            "s.yaml:4: world.obstacles[0].points: a segment needs exactly 2 points");
  EXPECT_EQ(error(w + "{type: polygon, points: [[0, 0], [1, 0]]}"),
            "s.yaml:4: world.obstacles[0].points: a polygon needs at least 3 points");
  EXPECT_EQ(error(w + "{type: box, size: [0, 1]}"),
            "s.yaml:4: world.obstacles[0].size: must be positive");
  EXPECT_EQ(
      error(w + "{type: circle, radius: 1, path: {type: pingpong, points: [[0, 0], [1, 0]]}}"),
      "s.yaml:4: world.obstacles[0].path.speed: missing");
  EXPECT_EQ(
      error(w + "{type: circle, radius: 1, path: {type: pingpong, points: [[0, 0]], speed: 1}}"),
      "s.yaml:4: world.obstacles[0].path: a pingpong path needs exactly 2 points");
  EXPECT_EQ(
      error(w + "{type: circle, radius: 1, path: {type: zigzag, speed: 1}}"),
      "s.yaml:4: world.obstacles[0].path.type: 'zigzag' is not one of pingpong, circle, loop");
  EXPECT_EQ(
      error(w + "{name: a, type: circle, radius: 1}\n    - {name: a, type: circle, radius: 1}"),
      "s.yaml:5: world.obstacles[1].name: 'a' is used twice");
  EXPECT_EQ(error(std::string(kMinimal) + "world: {file: /nonexistent/w.yaml}"),
            "s.yaml:2: world.file: /nonexistent/w.yaml: cannot open the world file");
  EXPECT_EQ(error(std::string(kMinimal) + "robot: {laser: {beams: 1}}"),
            "s.yaml:2: robot.laser.beams: 1 is out of range: allowed [2, 10000]");
  EXPECT_EQ(error(std::string(kMinimal) + "robot: {sim: {substeps: 3}}"),
            "s.yaml:2: robot.sim.substeps: unknown key (known: accel_limits, fault_speed, "
            "odom_heading_drift, odom_scale_error, rot_accel, rot_decel, trans_accel, "
            "trans_decel, watchdog_timeout)");
  EXPECT_NE(error(std::string(kMinimal) + "robot: {urdf: /nonexistent.urdf}")
                .find("robot.urdf: /nonexistent.urdf: cannot open the URDF file"),
            std::string::npos);
}

// Assumption A3: a moving obstacle faster than 80 % of u_max is allowed but warned about.
TEST(ScenarioLoader, WarnsWhenAssumptionA3IsBroken) {
  const Scenario s = parseScenario(std::string(kMinimal) + R"(
robot: {u_max: 0.5}
world:
  obstacles:
    - {name: runner, type: circle, radius: 0.2, path: {type: circle, center: [0, 0], radius: 3, speed: 0.45}}
    - {name: walker, type: circle, radius: 0.2, path: {type: circle, center: [0, 0], radius: 3, speed: 0.3}}
)",
                                   "a3.yaml", ".");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("'runner'"), std::string::npos);
  EXPECT_NE(s.warnings[0].find("A3"), std::string::npos);
}

TEST(ScenarioLoader, WorldFilesAndTheirUseFromAScenario) {
  for (const char* name : {"room", "corridor", "empty"}) {
    const World w = loadWorld(sourceDir() + "/config/worlds/" + name + ".yaml");
    EXPECT_EQ(w.name, name);
    EXPECT_FALSE(w.description.empty()) << name;
  }
  const std::string dir = sourceDir() + "/config/scenarios";
  const Scenario s =
      parseScenario(std::string(kMinimal) +
                        "world: {file: ../worlds/room.yaml, obstacles: [{name: extra, "
                        "type: circle, center: [1, 1], radius: 0.1}]}",
                    dir + "/x.yaml", dir);
  EXPECT_EQ(s.world.name, "room");
  EXPECT_EQ(s.world.obstacles.back().name, "extra");
  EXPECT_GT(s.world.obstacles.size(), 5u);
}

TEST(ScenarioLoader, RejectsWrongTypes) {
  EXPECT_EQ(error(std::string(kMinimal) + "controller: {k_x: abc}"),
            "s.yaml:2: controller.k_x: 'abc' is not a number");
  EXPECT_EQ(error(std::string(kMinimal) + "controller: {k_x: [1]}"),
            "s.yaml:2: controller.k_x: must be a number");
  EXPECT_EQ(error(std::string(kMinimal) + "controller: {allow_reverse: 3}"),
            "s.yaml:2: controller.allow_reverse: '3' is not true or false");
  EXPECT_EQ(error(std::string(kMinimal) + "profile: {latency_samples: 1.5}"),
            "s.yaml:2: profile.latency_samples: '1.5' is not an integer");
  EXPECT_EQ(error(std::string(kMinimal) + "robot: {initial: {x: .nan}}"),
            "s.yaml:2: robot.initial.x: '.nan' is not finite");
  EXPECT_EQ(error(std::string(kMinimal) + "robot: {initial: 3}"),
            "s.yaml:2: robot.initial: must be a map");
  EXPECT_EQ(error("trajectory: {type: circle, center: [1]}"),
            "s.yaml:1: trajectory.center: must be a list [x, y]");
  EXPECT_EQ(error("trajectory: {type: circle, center: [1, x]}"),
            "s.yaml:1: trajectory.center[1]: 'x' is not a number");
  EXPECT_EQ(error(std::string(kMinimal) + "seed: -1"), "s.yaml:2: seed: -1 must be >= 0");
  EXPECT_EQ(error(std::string(kMinimal) + "substeps: 0"),
            "s.yaml:2: substeps: 0 is out of range: allowed [1, 1000]");
  EXPECT_EQ(error("trajectory: 5"), "s.yaml:1: trajectory: must be a map");
  EXPECT_EQ(error("- 1\n- 2\n"), "s.yaml:1: a scenario file must be a YAML map of sections");
}

TEST(ScenarioLoader, RejectsValuesOutOfRange) {
  EXPECT_EQ(error(std::string(kMinimal) + "controller: {k_x: 1.5}"),
            "s.yaml:2: controller.k_x: 1.5 is out of range: allowed (0, 1)");
  EXPECT_EQ(error(std::string(kMinimal) + "controller: {period: 0}"),
            "s.yaml:2: controller.period: 0 is out of range: allowed (0, 1]");
  EXPECT_EQ(error(std::string(kMinimal) + "robot: {u_max: 3}"),
            "s.yaml:2: robot.u_max: 3 is out of range: allowed (0, 2.2]");
  EXPECT_EQ(error(std::string(kMinimal) + "robot: {a: -0.2}"),
            "s.yaml:2: robot.a: -0.2 is out of range: allowed (0, 1]");
  EXPECT_EQ(error(std::string(kMinimal) + "profile: {position_noise: -1}"),
            "s.yaml:2: profile.position_noise: -1 is out of range: allowed [0, 1]");
  EXPECT_EQ(error(std::string(kMinimal) + "metrics: {reach_threshold: 0}"),
            "s.yaml:2: metrics.reach_threshold: 0 is out of range: allowed (0, 10]");
  EXPECT_EQ(
      error(std::string(kMinimal) +
            "robot: {theta: {theta1: -1, theta2: 1, theta3: 0, theta4: 1, theta5: 0, theta6: 1}}"),
      "s.yaml:2: robot.theta.theta1: -1 is out of range: allowed (0, +inf)");
  EXPECT_EQ(error("trajectory: {type: circle, radius: 0}"),
            "s.yaml:1: trajectory.radius: 0 is out of range: allowed (0, +inf)");
  EXPECT_EQ(error("trajectory: {type: circle, angular_rate: 0}"),
            "s.yaml:1: trajectory.angular_rate: must not be 0");
  EXPECT_EQ(error("trajectory: {type: line, start: [1, 1], end: [1, 1]}"),
            "s.yaml:1: trajectory.end: must differ from trajectory.start");
  EXPECT_EQ(error("trajectory: {type: polyline, waypoints: [[0, 0], [0, 0]]}"),
            "s.yaml:1: trajectory.waypoints[1]: repeats the previous point");
  EXPECT_EQ(error(std::string(kMinimal) + "duration: -3"),
            "s.yaml:2: duration: -3 is out of range: allowed (0, +inf)");
  EXPECT_EQ(error(std::string(kMinimal) + "robot: {load_change: {time: -1}}"),
            "s.yaml:2: robot.load_change.time: -1 must be >= 0");
  EXPECT_EQ(error(std::string(kMinimal) + "robot: {load_change: {theta: loaded}}"),
            "s.yaml:2: robot.load_change.time: missing");
  EXPECT_EQ(error(std::string(kMinimal) + "robot: {load_change: {time: 3, theta: heavy}}"),
            "s.yaml:2: robot.load_change.theta: 'heavy' is not one of nominal, laser, loaded");
  Scenario sc =
      parseScenario(std::string(kMinimal) + "robot: {load_change: {time: 30}}", "s.yaml", ".", {});
  EXPECT_DOUBLE_EQ(sc.closedLoopConfig().load_change_time, 30.0);
  EXPECT_DOUBLE_EQ(sc.closedLoopConfig().load_change_theta.theta1, Theta::loaded().theta1);
}

TEST(ScenarioLoader, RejectsUnknownChoicesAndMissingKeys) {
  EXPECT_EQ(error("trajectory: {type: spiral}"),
            "s.yaml:1: trajectory.type: 'spiral' is not one of circle, eight, line, polyline, csv");
  EXPECT_EQ(error(std::string(kMinimal) + "profile: {name: field}"),
            "s.yaml:2: profile.name: 'field' is not one of ideal, lab, lab_jitter, driver");
  EXPECT_EQ(error(std::string(kMinimal) + "controller: {preset: fast}"),
            "s.yaml:2: controller.preset: 'fast' is not one of paper, default");
  EXPECT_EQ(error(std::string(kMinimal) + "robot: {theta: heavy}"),
            "s.yaml:2: robot.theta: 'heavy' is not one of nominal, laser, loaded");
  EXPECT_EQ(error(std::string(kMinimal) + "controller: {theta: heavy}"),
            "s.yaml:2: controller.theta: 'heavy' is not one of nominal, laser, loaded");
  EXPECT_EQ(error("name: x\n"), "s.yaml:1: trajectory: missing (every scenario needs one)");
  EXPECT_EQ(error("trajectory: {radius: 1}"),
            "s.yaml:1: trajectory.type: missing (circle, eight, line, polyline, csv)");
  EXPECT_EQ(error("trajectory: {type: polyline}"),
            "s.yaml:1: trajectory.waypoints: missing (a list of [x, y])");
  EXPECT_EQ(error("trajectory: {type: csv}"),
            "s.yaml:1: trajectory.file: missing (a CSV file t, x, y)");
  EXPECT_EQ(error(std::string(kMinimal) + "robot: {theta: {theta1: 1}}"),
            "s.yaml:2: robot.theta.theta2: missing (give all six of theta1..theta6)");
  EXPECT_EQ(error("trajectory: {type: csv, file: /nonexistent/t.csv}"),
            "s.yaml:1: trajectory.file: /nonexistent/t.csv: cannot open trajectory file");
}

// controller.method selects the law by name (a baseline, with its gains); unknown names, a
// number, and the linear-algebra-only options with a baseline are refused naming the key.
TEST(ScenarioLoader, ControllerMethod) {
  const Scenario s =
      parseScenario(std::string(kMinimal) + "controller: {method: kanayama, kanayama_k_y: 20.5}\n",
                    "m.yaml", ".");
  EXPECT_EQ(s.controller.method, TrackingMethod::kKanayama);
  EXPECT_EQ(s.controller.kanayama_k_y, 20.5);
  EXPECT_EQ(parseScenario(kMinimal, "m.yaml", ".").controller.method,
            TrackingMethod::kLinearAlgebra);
  EXPECT_EQ(error(std::string(kMinimal) + "controller: {method: pid}"),
            "s.yaml:2: controller.method: 'pid' is not one of linear_algebra, kanayama, "
            "kanayama_dynamic, pure_pursuit, nmpc");
  EXPECT_NE(error(std::string(kMinimal) + "controller: {method: 1}").find("controller.method"),
            std::string::npos);
  EXPECT_NE(
      error(std::string(kMinimal) + "controller: {method: pure_pursuit, latency: 0.1}")
          .find("latency compensation is implemented for linear_algebra, the kanayama laws and "
                "nmpc only"),
      std::string::npos);
  EXPECT_NE(error(std::string(kMinimal) + "controller: {method: pure_pursuit, pursuit_k_v: -1}")
                .find("controller.pursuit_k_v"),
            std::string::npos);
}

TEST(ScenarioLoader, SyntaxErrorsAndMissingFiles) {
  const std::string e = error("trajectory: {type: circle\nrobot: [");
  EXPECT_EQ(e.rfind("s.yaml:", 0), 0u) << e;
  EXPECT_NE(e.find("YAML syntax"), std::string::npos) << e;
  try {
    loadScenario("/nonexistent/s.yaml");
    FAIL();
  } catch (const ScenarioError& ex) {
    EXPECT_EQ(std::string(ex.what()), "/nonexistent/s.yaml: cannot open the scenario file");
  }
}

TEST(ScenarioLoader, OverridesApplyAtTheirStage) {
  const std::string yaml =
      std::string(kMinimal) +
      "profile: {name: lab, latency_samples: 3}\n"
      "controller: {preset: default, k_x: 0.8}\nrobot: {theta: loaded}\nseed: 5\n";
  ScenarioOverrides ov;
  ov.profile = "ideal";
  ov.preset = "paper";
  ov.plant = "laser";
  ov.has_seed = true;
  ov.seed = 9;
  const Scenario s = parseScenario(yaml, "o.yaml", ".", ov);
  EXPECT_EQ(s.profile_name, "ideal");
  EXPECT_TRUE(s.profile.isIdeal());  // the file's latency override is dropped with its profile
  EXPECT_EQ(s.preset, "paper");
  EXPECT_TRUE(s.controller.allow_reverse);  // from the paper preset
  EXPECT_EQ(s.controller.k_x, 0.8);         // the file's explicit key still applies
  EXPECT_EQ(s.plant_name, "laser");
  EXPECT_EQ(s.plant_theta.theta1, Theta::laser().theta1);
  EXPECT_EQ(s.seed, 9u);
  // Without overrides the file's values hold; lab's default plant is laser.
  const Scenario f = parseScenario(std::string(kMinimal) + "profile: {name: lab}", "f.yaml", ".");
  EXPECT_EQ(f.plant_theta.theta1, Theta::laser().theta1);
  EXPECT_EQ(f.profile.latency_samples, 1);
  // A file's bad profile is still reported when --profile replaces it.
  ov = ScenarioOverrides{};
  ov.profile = "lab";
  EXPECT_NE(error(std::string(kMinimal) + "profile: {name: foo}", ov).find("profile.name"),
            std::string::npos);
}

TEST(ScenarioLoader, SetIntoAScalarIsAClearError) {
  // --set controller.theta.theta1=0.1 where the file names a set (theta: nominal): there is no
  // map to put the key in; it was an uncaught yaml-cpp exception (the runner aborted).
  const std::string path =
      (std::filesystem::temp_directory_path() / "pt_set_into_scalar.yaml").string();
  {
    std::ofstream f(path);
    f << kMinimal << "controller: {theta: nominal}\n";
  }
  try {
    loadScenario(path, ScenarioOverrides{}, {"controller.theta.theta1=0.1"});
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'controller.theta' is not a map"), std::string::npos) << m;
  }
  // Set whole, it applies.
  const Scenario s = loadScenario(
      path, ScenarioOverrides{},
      {"controller.theta={theta1: 0.1, theta2: 0.1, theta3: 0, theta4: 1, theta5: 0, theta6: 1}"});
  EXPECT_EQ(s.controller.model.theta.theta1, 0.1);
  std::filesystem::remove(path);
}

TEST(ScenarioLoader, SetMergesValuesIntoTheFileBeforeTheChecks) {
  const std::string path = (std::filesystem::temp_directory_path() / "pt_set_merge.yaml").string();
  {
    std::ofstream f(path);
    f << kMinimal << "controller: {k_x: 0.5}\n";
  }
  auto load = [&](const std::vector<std::string>& sets) {
    return loadScenario(path, ScenarioOverrides{}, sets);
  };
  auto message = [&](const std::vector<std::string>& sets) -> std::string {
    try {
      load(sets);
    } catch (const ScenarioError& e) {
      return e.what();
    }
    return "accepted";
  };
  // A key the file has is replaced, maps the file lacks are made, a flow map takes a new key.
  const Scenario s = load({"controller.k_x=0.8", "robot.initial.x=0.25", "trajectory.radius=1.5"});
  EXPECT_EQ(s.controller.k_x, 0.8);
  EXPECT_EQ(s.initial.x, 0.25);
  EXPECT_NE(s.trajectory->describe().find("r 1.5 m"), std::string::npos)
      << s.trajectory->describe();
  EXPECT_EQ(load({"controller.k_x=0.7", "controller.k_x=0.9"}).controller.k_x, 0.9);  // last wins
  EXPECT_EQ(load({}).controller.k_x, 0.5);
  // A merged value is checked like the file's own.
  EXPECT_NE(message({"controller.k_x=1.5"}).find("controller.k_x: 1.5 is out of range"),
            std::string::npos);
  EXPECT_NE(message({"controller.bogus=1"}).find("controller.bogus: unknown key"),
            std::string::npos);
  EXPECT_EQ(message({"nokey"}),
            path + ": nokey: --set needs KEY=VALUE (KEY dotted, e.g. controller.k_x)");
  EXPECT_NE(message({"controller.k_x={"}).find(path + ": controller.k_x: --set value: YAML syntax"),
            std::string::npos);
  std::filesystem::remove(path);
}

TEST(ScenarioLoader, DriverProfile) {
  const Scenario s =
      parseScenario(std::string(kMinimal) + "profile: {name: driver}", "d.yaml", ".");
  EXPECT_EQ(s.profile.dynamics, PlantDynamics::kDriver);
  EXPECT_EQ(s.profile.latency_samples, 3);
  EXPECT_FALSE(s.profile.isIdeal());
  // Its keys override like any profile key.
  const Scenario o = parseScenario(
      std::string(kMinimal) + "profile: {name: driver, driver_accel: 0.3, dynamics: theta}",
      "o.yaml", ".");
  EXPECT_EQ(o.profile.driver_accel, 0.3);
  EXPECT_EQ(o.profile.dynamics, PlantDynamics::kTheta);
  EXPECT_NE(error(std::string(kMinimal) + "profile: {name: driver, dynamics: ramp}")
                .find("profile.dynamics"),
            std::string::npos);
}

TEST(ScenarioFormat, EveryKeyDocumentedAndDocUpToDate) {
  std::set<std::string> paths;
  for (const auto& k : scenarioKeys()) {
    EXPECT_TRUE(paths.insert(k.path).second) << "duplicate " << k.path;
    EXPECT_FALSE(k.doc.empty()) << k.path;
    EXPECT_FALSE(k.def.empty()) << k.path;
  }
  // Every parameter of the core tables that the format exposes is documented.
  for (const auto& p : ControllerParams::params()) {
    if (p.name == "u_max" || p.name == "omega_max") {
      EXPECT_TRUE(paths.count("robot." + p.name)) << p.name;
    } else if (p.name == "model/a") {
      EXPECT_TRUE(paths.count("robot.a"));
    } else if (p.name.rfind("model/", 0) != 0) {
      EXPECT_TRUE(paths.count("controller." + p.name)) << p.name;
    }
  }
  for (const auto& p : ProfileParams::params()) EXPECT_TRUE(paths.count("profile." + p.name));
  for (const auto& p : MetricsParams::params()) EXPECT_TRUE(paths.count("metrics." + p.name));
  // docs/scenario_format.md is generated from this table (pioneer_tracking_run --format).
  std::ifstream f(sourceDir() + "/docs/scenario_format.md");
  ASSERT_TRUE(f) << "docs/scenario_format.md is missing";
  std::stringstream buf;
  buf << f.rdbuf();
  EXPECT_EQ(buf.str(), scenarioFormatMarkdown())
      << "regenerate: pioneer_tracking_run --format > docs/scenario_format.md";
}

namespace {

// `value` at the dotted `path`, as nested YAML maps: "robot.laser.enabled" -> "robot: {laser:
// {enabled: VALUE}}".
std::string nested(const std::string& path, const std::string& value) {
  const auto dot = path.find('.');
  if (dot == std::string::npos) return path + ": " + value;
  return path.substr(0, dot) + ": {" + nested(path.substr(dot + 1), value) + "}";
}

const ScenarioKey* findKey(const std::string& path) {
  for (const auto& k : scenarioKeys()) {
    if (k.path == path) return &k;
  }
  return nullptr;
}

}  // namespace

TEST(ScenarioFormat, EveryScalarKeyOfTheTableIsRead) {
  // A map where the table says number, integer or true/false is an error naming the key: the
  // loader reads every such key the table lists (outside the sections whose keys depend on their
  // type, tested below).
  int checked = 0;
  for (const auto& k : scenarioKeys()) {
    if (k.type != "double" && k.type != "int" && k.type != "bool") continue;
    if (k.path.rfind("trajectory.", 0) == 0 || k.path.rfind("world.", 0) == 0) continue;
    const std::string e = error(std::string(kMinimal) + nested(k.path, "{bad: 1}") + "\n");
    EXPECT_NE(e.find(": " + k.path + ": "), std::string::npos) << k.path << ": " << e;
    EXPECT_EQ(e.find("unknown key"), std::string::npos) << k.path << ": " << e;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(ScenarioFormat, EachTypeTakesTheKeysTheTableListsForIt) {
  // For each type of a trajectory, an obstacle and an obstacle's path: every key the table lists
  // for that type is read (a map as its value is an error naming it), every other key of the
  // section is unknown for that type.
  using Keys = std::vector<std::pair<std::string, std::string>>;  // name, a valid value
  struct Section {
    std::string table;                                    // path in the key table
    std::string key;                                      // as messages name it
    std::function<std::string(const std::string&)> yaml;  // the section's map body -> a file
    std::map<std::string, Keys> required;                 // type -> the keys it needs
  };
  const std::string csv = (std::filesystem::temp_directory_path() / "pt_keys.csv").string();
  {
    std::ofstream f(csv);
    f << "t,x,y\n0,0,0\n1,1,0\n2,2,1\n";
  }
  const std::vector<Section> sections = {
      {"trajectory",
       "trajectory",
       [](const std::string& b) { return "trajectory: {" + b + "}\n"; },
       {{"polyline", {{"waypoints", "[[0, 0], [1, 0]]"}}}, {"csv", {{"file", csv}}}}},
      {"world.obstacles[]",
       "world.obstacles[0]",
       [](const std::string& b) {
         return std::string(kMinimal) + "world: {obstacles: [{" + b + "}]}\n";
       },
       {{"segment", {{"points", "[[0, 0], [1, 0]]"}}},
        {"polygon", {{"points", "[[0, 0], [1, 0], [0, 1]]"}}},
        {"box", {{"size", "[1, 1]"}}},
        {"circle", {{"radius", "0.1"}}}}},
      {"world.obstacles[].path",
       "world.obstacles[0].path",
       [](const std::string& b) {
         return std::string(kMinimal) + "world: {obstacles: [{type: circle, radius: 0.1, path: {" +
                b + "}}]}\n";
       },
       {{"pingpong", {{"points", "[[0, 0], [1, 0]]"}, {"speed", "0.1"}}},
        {"circle", {{"center", "[0, 0]"}, {"radius", "1"}, {"speed", "0.1"}}},
        {"loop", {{"points", "[[0, 0], [1, 0]]"}, {"speed", "0.1"}}}}},
  };
  // "type: T" and the keys T needs, but for `skip`.
  auto body = [](const std::string& t, const Keys& required, const std::string& skip) {
    std::string b = "type: " + t;
    for (const auto& kv : required) {
      if (kv.first != skip) b += ", " + kv.first + ": " + kv.second;
    }
    return b;
  };
  for (const auto& s : sections) {
    const ScenarioKey* type = findKey(s.table + ".type");
    ASSERT_TRUE(type) << s.table;
    ASSERT_GE(type->choices.size(), 3u) << s.table;
    for (const auto& t : type->choices) {
      const Keys required = s.required.count(t) ? s.required.at(t) : Keys{};
      EXPECT_EQ(error(s.yaml(body(t, required, ""))), "accepted") << "a valid " << t;
      const std::string prefix = s.table + ".";
      for (const auto& k : scenarioKeys()) {
        if (k.path.rfind(prefix, 0) != 0 || k.path == type->path) continue;
        const std::string name = k.path.substr(prefix.size());
        if (name.find('.') != std::string::npos) continue;
        const std::string e = error(s.yaml(body(t, required, name) + ", " + name + ": {bad: 1}"));
        const bool listed = k.only_for.empty() ||
                            std::find(k.only_for.begin(), k.only_for.end(), t) != k.only_for.end();
        if (listed) {
          EXPECT_NE(e.find(": " + s.key + "." + name), std::string::npos)
              << t << " " << name << ": " << e;
          EXPECT_EQ(e.find("unknown key"), std::string::npos) << t << " " << name << ": " << e;
        } else {
          EXPECT_NE(e.find(": " + s.key + "." + name + ": unknown key for a"), std::string::npos)
              << t << " " << name << ": " << e;
        }
      }
    }
  }
  std::filesystem::remove(csv);
}
