// The scenario's sections, parsed in the order that keeps what each one sets: trajectory, robot
// (geometry, limits), profile, controller (preset and gains, keeping the robot's limits), metrics,
// the top-level numbers, world, avoidance; then the cross-checks.
#include <cmath>

#include "pioneer_tracking/io/robot_description.hpp"
#include "scenario_parser.hpp"

namespace pioneer_tracking {
namespace scenario_detail {
namespace {

// --- trajectory ------------------------------------------------------------------------------

// What the circle and the eight share: centre, radius, angular rate (≠ 0); then the duration,
// `turn` radians of the angular rate by default (a circle 2π, an eight 4π). `between` reads what
// comes after the rate and before the duration (the circle's phase).
template <class Spec, class Between>
Spec parseRound(const Parser& P, const YAML::Node& n, double turn, Between between) {
  Spec s;
  if (n["center"]) s.center = P.getVec2(n["center"], "trajectory.center");
  if (n["radius"]) s.radius = P.getInRange(n["radius"], "trajectory.radius", Range::positive());
  if (n["angular_rate"]) {
    s.angular_rate = P.getDouble(n["angular_rate"], "trajectory.angular_rate");
    if (s.angular_rate == 0.0)
      P.fail(n["angular_rate"], "trajectory.angular_rate", "must not be 0");
  }
  between(s);
  s.duration = turn / std::abs(s.angular_rate);
  if (n["duration"]) {
    s.duration = P.getInRange(n["duration"], "trajectory.duration", Range::positive());
  }
  return s;
}

TrajectoryPtr parseLine(const Parser& P, const YAML::Node& n) {
  LineSpec l;
  if (n["start"]) l.start = P.getVec2(n["start"], "trajectory.start");
  if (n["end"]) l.end = P.getVec2(n["end"], "trajectory.end");
  if (n["speed"]) l.speed = P.getInRange(n["speed"], "trajectory.speed", Range::positive());
  if ((l.end - l.start).norm() <= 1e-9) {
    P.fail(n["end"] ? n["end"] : n, "trajectory.end", "must differ from trajectory.start");
  }
  return makeLine(l);
}

TrajectoryPtr parsePolyline(const Parser& P, const YAML::Node& n) {
  PolylineSpec pl;
  if (!n["waypoints"]) P.fail(n, "trajectory.waypoints", "missing (a list of [x, y])");
  const YAML::Node w = n["waypoints"];
  if (!w.IsSequence() || w.size() < 2) {
    P.fail(w, "trajectory.waypoints", "must be a list of at least 2 points [x, y]");
  }
  for (size_t i = 0; i < w.size(); ++i) {
    const std::string key = "trajectory.waypoints[" + std::to_string(i) + "]";
    pl.waypoints.push_back(P.getVec2(w[i], key));
    if (i > 0 && (pl.waypoints[i] - pl.waypoints[i - 1]).norm() <= 1e-9) {
      P.fail(w[i], key, "repeats the previous point");
    }
  }
  if (n["speed"]) pl.speed = P.getInRange(n["speed"], "trajectory.speed", Range::positive());
  return makePolyline(pl);
}

TrajectoryPtr parseCsv(const Parser& P, const YAML::Node& n) {
  if (!n["file"]) P.fail(n, "trajectory.file", "missing (a CSV file t, x, y)");
  const std::string file = P.resolvePath(P.getString(n["file"], "trajectory.file"));
  try {
    return loadCsvTrajectory(file);
  } catch (const std::runtime_error& e) {
    P.fail(n["file"], "trajectory.file", e.what());
  }
}

// The words after "unknown key" for a trajectory of this type.
std::string forTrajectory(const std::string& type) {
  if (type == "csv") return " for a csv trajectory";
  return type == "eight" ? " for an eight" : " for a " + type;
}

// --- robot -------------------------------------------------------------------------------------

void parseLaser(const Parser& P, const YAML::Node& l, Scenario& sc) {
  P.checkSection(l, "robot.laser");
  if (l["enabled"]) sc.laser_enabled = P.getBool(l["enabled"], "robot.laser.enabled");
  P.applyTable(l, "robot.laser", LaserParams::params(), sc.laser);
  const ParamErrors e = sc.laser.validate();
  if (!e.empty()) P.fail(l, "robot.laser", joinMessages(e));
}

void parseLoadChange(const Parser& P, const YAML::Node& c, Scenario& sc) {
  P.checkSection(c, "robot.load_change");
  if (!c["time"]) P.fail(c, "robot.load_change.time", "missing");
  const double t = P.getDouble(c["time"], "robot.load_change.time");
  if (!(t >= 0.0)) P.fail(c["time"], "robot.load_change.time", num(t) + " must be >= 0");
  sc.load_change_time = t;
  if (c["theta"]) {
    sc.load_change_theta = P.getTheta(c["theta"], "robot.load_change.theta", sc.load_change_name);
  }
}

void parseInitial(const Parser& P, const YAML::Node& i, Scenario& sc) {
  P.checkSection(i, "robot.initial");
  if (i["x"]) sc.initial.x = P.getDouble(i["x"], "robot.initial.x");
  if (i["y"]) sc.initial.y = P.getDouble(i["y"], "robot.initial.y");
  if (i["psi"]) sc.initial.psi = P.getDouble(i["psi"], "robot.initial.psi");
  if (i["u"]) sc.initial.u = P.getDouble(i["u"], "robot.initial.u");
  if (i["omega"]) sc.initial.omega = P.getDouble(i["omega"], "robot.initial.omega");
}

// robot.a, robot.u_max, robot.omega_max: controller parameters (`table_name` in its table) that
// the scenario gives with the robot.
void parseLimits(const Parser& P, const YAML::Node& n, Scenario& sc) {
  const auto& ct = ControllerParams::params();
  auto tableValue = [&](const char* key, const char* table_name) {
    const ParamSpec<ControllerParams>* s = findParam(ct, table_name);
    const double v = P.getDouble(n[key], std::string("robot.") + key);
    if (!valueFits(s->type, s->range, v)) {
      P.fail(n[key], std::string("robot.") + key,
             num(v) + " is out of range: allowed " + s->range.str());
    }
    return v;
  };
  if (n["a"]) sc.controller.model.a = tableValue("a", "model/a");
  if (n["u_max"]) sc.controller.u_max = tableValue("u_max", "u_max");
  if (n["omega_max"]) sc.controller.omega_max = tableValue("omega_max", "omega_max");
}

void parseRobot(const Parser& P, const YAML::Node& n, Scenario& sc) {
  P.checkSection(n, "robot");
  if (n["urdf"]) {
    sc.urdf = P.resolvePath(P.getString(n["urdf"], "robot.urdf"));
    try {
      sc.geometry = loadRobotGeometry(sc.urdf);
    } catch (const RobotDescriptionError& e) {
      P.fail(n["urdf"], "robot.urdf", e.what());
    }
  }
  if (n["laser"]) parseLaser(P, n["laser"], sc);
  if (n["sim"])
    P.tableSection(n["sim"], "robot.sim", SimRobotParams::params(), sc.sim, simKeyHidden);
  if (n["theta"]) {
    if (n["theta"].IsScalar() && n["theta"].Scalar() == "auto") {
      sc.plant_name = "auto";
    } else {
      std::string name;
      sc.plant_theta = P.getTheta(n["theta"], "robot.theta", name);
      sc.plant_name = name;
      sc.plant_theta_explicit = (name == "custom");
    }
  }
  parseLimits(P, n, sc);
  if (n["load_change"]) parseLoadChange(P, n["load_change"], sc);
  if (n["initial"]) parseInitial(P, n["initial"], sc);
}

// --- profile, controller, avoidance ------------------------------------------------------------

void parseProfile(const Parser& P, const YAML::Node& n, Scenario& sc) {
  P.checkSection(n, "profile");
  if (n["name"])
    sc.profile_name = P.getChoice(n["name"], "profile.name", keyChoices("profile.name"));
  sc.profile = ProfileParams::named(sc.profile_name);
  P.applyTable(n, "profile", ProfileParams::params(), sc.profile);
}

void parseController(const Parser& P, const YAML::Node& n, Scenario& sc,
                     const std::string& preset_override) {
  P.checkSection(n, "controller");
  if (n["preset"]) {
    sc.preset = P.getChoice(n["preset"], "controller.preset", keyChoices("controller.preset"));
  }
  if (!preset_override.empty()) sc.preset = preset_override;
  // The preset is the base; the robot's geometry and limits were set before and are kept.
  const ControllerParams base =
      sc.preset == "paper" ? ControllerParams::paperPreset() : ControllerParams::defaults();
  const double a = sc.controller.model.a, umax = sc.controller.u_max,
               wmax = sc.controller.omega_max;
  sc.controller = base;
  sc.controller.model.a = a;
  sc.controller.u_max = umax;
  sc.controller.omega_max = wmax;
  if (n["theta"]) {
    sc.controller.model.theta =
        P.getTheta(n["theta"], "controller.theta", sc.controller_theta_name);
  }
  P.applyTable(n, "controller", ControllerParams::params(), sc.controller, controllerKeyHidden);
}

void parseAvoidance(const Parser& P, const YAML::Node& n, Scenario& sc) {
  if (n.IsNull()) return;
  P.checkSection(n, "avoidance");
  P.applyTable(n, "avoidance", ForceFieldParams::params(), sc.avoidance, nestedKeyHidden);
  if (n["obstacles"]) {
    P.tableSection(n["obstacles"], "avoidance.obstacles", ObstacleParams::params(),
                   sc.avoidance.obstacles);
  }
  if (n["potential_field"]) {
    P.tableSection(n["potential_field"], "avoidance.potential_field",
                   PotentialFieldParams::params(), sc.avoidance.potential_field);
  }
  if (n["dwa"]) P.tableSection(n["dwa"], "avoidance.dwa", DwaParams::params(), sc.avoidance.dwa);
  const ParamErrors e = sc.avoidance.validate();
  if (!e.empty()) P.fail(n, "avoidance", joinMessages(e));
}

// --- the top level -----------------------------------------------------------------------------

// duration, seed, substeps (the command line's seed replaces the file's).
void parseNumbers(const Parser& P, const YAML::Node& root, Scenario& sc,
                  const ScenarioOverrides& ov) {
  if (root["duration"]) sc.duration = P.getInRange(root["duration"], "duration", Range::positive());
  if (root["seed"]) {
    const long long s = P.getInt(root["seed"], "seed");
    if (s < 0) P.fail(root["seed"], "seed", num(static_cast<double>(s)) + " must be >= 0");
    sc.seed = static_cast<std::uint64_t>(s);
  }
  if (ov.has_seed) sc.seed = ov.seed;
  if (root["substeps"]) {
    const long long s = P.getInt(root["substeps"], "substeps");
    if (s < 1 || s > 1000)
      P.fail(root["substeps"], "substeps",
             std::to_string(s) + " is out of range: allowed [1, 1000]");
    sc.substeps = static_cast<int>(s);
  }
}

}  // namespace

void parseTrajectory(const Parser& P, const YAML::Node& n, Scenario& sc) {
  P.requireMap(n, "trajectory");
  P.requireType(n, "trajectory", "trajectory");
  const std::string type = P.getType(n, "trajectory", "trajectory");
  sc.trajectory_type = type;
  try {
    P.onlyKeys(n, "trajectory", sectionKeys("trajectory", type), forTrajectory(type));
    if (type == "circle") {
      sc.trajectory = makeCircle(parseRound<CircleSpec>(P, n, 2.0 * M_PI, [&](CircleSpec& c) {
        if (n["phase"]) c.phase = P.getDouble(n["phase"], "trajectory.phase");
      }));
    } else if (type == "eight") {
      sc.trajectory = makeEight(parseRound<EightSpec>(P, n, 4.0 * M_PI, [](EightSpec&) {}));
    } else if (type == "line") {
      sc.trajectory = parseLine(P, n);
    } else if (type == "polyline") {
      sc.trajectory = parsePolyline(P, n);
    } else {
      sc.trajectory = parseCsv(P, n);
    }
  } catch (const InvalidParameter& e) {  // a rule the factories check and the parser did not
    P.fail(n, "trajectory", e.what());
  }
}

Scenario parseRoot(const YAML::Node& root, const Parser& P, const std::string& default_name,
                   const ScenarioOverrides& ov) {
  if (!root.IsMap()) P.fail(root, "", "a scenario file must be a YAML map of sections");
  P.onlyKeys(root, "", sectionKeys(""));
  Scenario sc;
  sc.source = P.source();
  sc.name = root["name"] ? P.getString(root["name"], "name") : default_name;
  if (root["description"]) sc.description = P.getString(root["description"], "description");
  if (!root["trajectory"]) P.fail(root, "trajectory", "missing (every scenario needs one)");
  parseTrajectory(P, root["trajectory"], sc);
  // Order matters: robot (geometry, limits) before controller (preset + gains), which keeps them.
  if (root["robot"]) parseRobot(P, root["robot"], sc);
  if (root["profile"]) parseProfile(P, root["profile"], sc);  // checked even when replaced
  if (!ov.profile.empty()) {
    sc.profile_name = ov.profile;
    sc.profile = ProfileParams::named(ov.profile);
  }
  parseController(P, root["controller"] ? root["controller"] : YAML::Node(YAML::NodeType::Map), sc,
                  ov.preset);
  if (root["metrics"]) {
    P.tableSection(root["metrics"], "metrics", MetricsParams::params(), sc.metrics);
  }
  parseNumbers(P, root, sc, ov);
  if (root["world"]) sc.world = parseWorldMap(P, root["world"], "world", sc.name);
  sc.warnings = sc.world.checkAssumptionA3(sc.controller.u_max);
  if (root["avoidance"]) parseAvoidance(P, root["avoidance"], sc);
  if (!ov.plant.empty()) {
    if (ov.plant != "auto") Theta::named(ov.plant);  // validates the name
    sc.plant_name = ov.plant;
    sc.plant_theta_explicit = false;
  }
  sc.resolvePlant();
  // Cross-checks of the assembled parameters (every value was range-checked on its own).
  const ParamErrors errors = sc.controller.validate();
  if (!errors.empty()) P.fail(root, "controller", joinMessages(errors));
  return sc;
}

}  // namespace scenario_detail
}  // namespace pioneer_tracking
