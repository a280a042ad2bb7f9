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
Spec parseRound(const Section& t, double turn, Between between) {
  Spec s;
  t.read("center", s.center);
  t.readInRange("radius", s.radius, Range::positive());
  if (t.read("angular_rate", s.angular_rate) && s.angular_rate == 0.0) {
    t.fail("angular_rate", "must not be 0");
  }
  between(s);
  s.duration = turn / std::abs(s.angular_rate);
  t.readInRange("duration", s.duration, Range::positive());
  return s;
}

TrajectoryPtr parseLine(const Section& t) {
  LineSpec l;
  t.read("start", l.start);
  t.read("end", l.end);
  t.readInRange("speed", l.speed, Range::positive());
  if ((l.end - l.start).norm() <= 1e-9) {
    t.parser().fail(t.has("end") ? t["end"] : t.node(), t.key("end"),
                    "must differ from " + t.key("start"));
  }
  return makeLine(l);
}

TrajectoryPtr parsePolyline(const Section& t) {
  PolylineSpec pl;
  t.require("waypoints", "a list of [x, y]");
  const YAML::Node w = t["waypoints"];
  if (!w.IsSequence() || w.size() < 2) {
    t.fail("waypoints", "must be a list of at least 2 points [x, y]");
  }
  for (size_t i = 0; i < w.size(); ++i) {
    const std::string key = t.key("waypoints") + "[" + std::to_string(i) + "]";
    pl.waypoints.push_back(t.parser().getVec2(w[i], key));
    if (i > 0 && (pl.waypoints[i] - pl.waypoints[i - 1]).norm() <= 1e-9) {
      t.parser().fail(w[i], key, "repeats the previous point");
    }
  }
  t.readInRange("speed", pl.speed, Range::positive());
  return makePolyline(pl);
}

TrajectoryPtr parseCsv(const Section& t) {
  t.require("file", "a CSV file t, x, y");
  std::string file;
  t.read("file", file);
  try {
    return loadCsvTrajectory(t.parser().resolvePath(file));
  } catch (const std::runtime_error& e) {
    t.fail("file", e.what());
  }
}

// The words after "unknown key" for a trajectory of this type.
std::string forTrajectory(const std::string& type) {
  if (type == "csv") return " for a csv trajectory";
  return type == "eight" ? " for an eight" : " for a " + type;
}

// --- robot -------------------------------------------------------------------------------------

void parseLaser(const Parser& P, const YAML::Node& n, Scenario& sc) {
  P.checkSection(n, "robot.laser");
  Section(P, n, "robot.laser").read("enabled", sc.laser_enabled);
  P.applyTable(n, "robot.laser", LaserParams::params(), sc.laser);
  const ParamErrors e = sc.laser.validate();
  if (!e.empty()) P.fail(n, "robot.laser", joinMessages(e));
}

void parseLoadChange(const Parser& P, const YAML::Node& n, Scenario& sc) {
  P.checkSection(n, "robot.load_change");
  const Section c(P, n, "robot.load_change");
  c.require("time");
  double t = 0.0;
  c.read("time", t);
  if (!(t >= 0.0)) c.fail("time", num(t) + " must be >= 0");
  sc.load_change_time = t;
  if (c.has("theta")) {
    sc.load_change_theta = P.getTheta(c["theta"], c.key("theta"), sc.load_change_name);
  }
}

void parseInitial(const Parser& P, const YAML::Node& n, Scenario& sc) {
  P.checkSection(n, "robot.initial");
  const Section i(P, n, "robot.initial");
  i.read("x", sc.initial.x);
  i.read("y", sc.initial.y);
  i.read("psi", sc.initial.psi);
  i.read("u", sc.initial.u);
  i.read("omega", sc.initial.omega);
}

// robot.a, robot.u_max, robot.omega_max: controller parameters (`table_name` in its table) that
// the scenario gives with the robot.
void parseLimits(const Section& r, ControllerParams& c) {
  auto limit = [&](const char* key, const char* table_name, double& v) {
    if (!r.has(key)) return;
    const ParamSpec<ControllerParams>* s = findParam(ControllerParams::params(), table_name);
    r.read(key, v);
    if (!valueFits(s->type, s->range, v)) {
      r.fail(key, num(v) + " is out of range: allowed " + s->range.str());
    }
  };
  limit("a", "model/a", c.model.a);
  limit("u_max", "u_max", c.u_max);
  limit("omega_max", "omega_max", c.omega_max);
}

void parseRobot(const Parser& P, const YAML::Node& n, Scenario& sc) {
  P.checkSection(n, "robot");
  const Section r(P, n, "robot");
  if (r.read("urdf", sc.urdf)) {
    sc.urdf = P.resolvePath(sc.urdf);
    try {
      sc.geometry = loadRobotGeometry(sc.urdf);
    } catch (const RobotDescriptionError& e) {
      r.fail("urdf", e.what());
    }
  }
  if (r.has("laser")) parseLaser(P, r["laser"], sc);
  if (r.has("sim")) {
    P.tableSection(r["sim"], r.key("sim"), SimRobotParams::params(), sc.sim, simKeyHidden);
  }
  if (r.has("theta")) {
    if (r["theta"].IsScalar() && r["theta"].Scalar() == "auto") {
      sc.plant_name = "auto";
    } else {
      std::string name;
      sc.plant_theta = P.getTheta(r["theta"], r.key("theta"), name);
      sc.plant_name = name;
      sc.plant_theta_explicit = (name == "custom");
    }
  }
  parseLimits(r, sc.controller);
  if (r.has("load_change")) parseLoadChange(P, r["load_change"], sc);
  if (r.has("initial")) parseInitial(P, r["initial"], sc);
}

// --- profile, controller, avoidance ------------------------------------------------------------

void parseProfile(const Parser& P, const YAML::Node& n, Scenario& sc) {
  P.checkSection(n, "profile");
  Section(P, n, "profile").readChoice("name", sc.profile_name);
  sc.profile = ProfileParams::named(sc.profile_name);
  P.applyTable(n, "profile", ProfileParams::params(), sc.profile);
}

void parseController(const Parser& P, const YAML::Node& n, Scenario& sc,
                     const std::string& preset_override) {
  P.checkSection(n, "controller");
  const Section c(P, n, "controller");
  c.readChoice("preset", sc.preset);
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
  if (c.has("theta")) {
    sc.controller.model.theta = P.getTheta(c["theta"], c.key("theta"), sc.controller_theta_name);
  }
  P.applyTable(n, "controller", ControllerParams::params(), sc.controller, controllerKeyHidden);
}

void parseAvoidance(const Parser& P, const YAML::Node& n, Scenario& sc) {
  if (n.IsNull()) return;
  P.checkSection(n, "avoidance");
  const Section a(P, n, "avoidance");
  P.applyTable(n, "avoidance", ForceFieldParams::params(), sc.avoidance, nestedKeyHidden);
  if (a.has("obstacles")) {
    P.tableSection(a["obstacles"], a.key("obstacles"), ObstacleParams::params(),
                   sc.avoidance.obstacles);
  }
  if (a.has("tracking")) {
    P.tableSection(a["tracking"], a.key("tracking"), TrackingParams::params(),
                   sc.avoidance.tracking);
  }
  if (a.has("potential_field")) {
    P.tableSection(a["potential_field"], a.key("potential_field"), PotentialFieldParams::params(),
                   sc.avoidance.potential_field);
  }
  if (a.has("dwa")) {
    P.tableSection(a["dwa"], a.key("dwa"), DwaParams::params(), sc.avoidance.dwa);
  }
  const ParamErrors e = sc.avoidance.validate();
  if (!e.empty()) P.fail(n, "avoidance", joinMessages(e));
}

// --- the top level -----------------------------------------------------------------------------

// An integer key of the top level, or nothing when it is not given.
bool readInt(const Section& top, const std::string& k, long long& v) {
  if (!top.has(k)) return false;
  v = top.parser().getInt(top[k], top.key(k));
  return true;
}

// duration, seed, substeps (the command line's seed replaces the file's).
void parseNumbers(const Section& top, Scenario& sc, const ScenarioOverrides& ov) {
  top.readInRange("duration", sc.duration, Range::positive());
  long long s = 0;
  if (readInt(top, "seed", s)) {
    if (s < 0) top.fail("seed", num(static_cast<double>(s)) + " must be >= 0");
    sc.seed = static_cast<std::uint64_t>(s);
  }
  if (ov.has_seed) sc.seed = ov.seed;
  if (readInt(top, "substeps", s)) {
    if (s < 1 || s > 1000) {
      top.fail("substeps", std::to_string(s) + " is out of range: allowed [1, 1000]");
    }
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
    const Section t(P, n, "trajectory");
    if (type == "circle") {
      sc.trajectory = makeCircle(
          parseRound<CircleSpec>(t, 2.0 * M_PI, [&](CircleSpec& c) { t.read("phase", c.phase); }));
    } else if (type == "eight") {
      sc.trajectory = makeEight(parseRound<EightSpec>(t, 4.0 * M_PI, [](EightSpec&) {}));
    } else if (type == "line") {
      sc.trajectory = parseLine(t);
    } else if (type == "polyline") {
      sc.trajectory = parsePolyline(t);
    } else {
      sc.trajectory = parseCsv(t);
    }
  } catch (const InvalidParameter& e) {  // a rule the factories check and the parser did not
    P.fail(n, "trajectory", e.what());
  }
}

Scenario parseRoot(const YAML::Node& root, const Parser& P, const std::string& default_name,
                   const ScenarioOverrides& ov) {
  if (!root.IsMap()) P.fail(root, "", "a scenario file must be a YAML map of sections");
  P.onlyKeys(root, "", sectionKeys(""));
  const Section top(P, root, "");
  Scenario sc;
  sc.source = P.source();
  sc.name = default_name;
  top.read("name", sc.name);
  top.read("description", sc.description);
  top.require("trajectory", "every scenario needs one");
  parseTrajectory(P, top["trajectory"], sc);
  // Order matters: robot (geometry, limits) before controller (preset + gains), which keeps them.
  if (top.has("robot")) parseRobot(P, top["robot"], sc);
  if (top.has("profile")) parseProfile(P, top["profile"], sc);  // checked even when replaced
  if (!ov.profile.empty()) {
    sc.profile_name = ov.profile;
    sc.profile = ProfileParams::named(ov.profile);
  }
  parseController(P, top.has("controller") ? top["controller"] : YAML::Node(YAML::NodeType::Map),
                  sc, ov.preset);
  if (top.has("metrics")) {
    P.tableSection(top["metrics"], top.key("metrics"), MetricsParams::params(), sc.metrics);
  }
  parseNumbers(top, sc, ov);
  if (top.has("world")) sc.world = parseWorldMap(P, top["world"], top.key("world"), sc.name);
  sc.warnings = sc.world.checkAssumptionA3(sc.controller.u_max);
  if (top.has("avoidance")) parseAvoidance(P, top["avoidance"], sc);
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
