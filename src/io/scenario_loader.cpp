// The scenario format: its key table (every key, its type, default, range, meaning, and which
// `type` of its section it applies to; docs/scenario_format.md is generated from it and the
// parsers take from it what each section allows) and the loader's entry points. The sections are
// parsed in scenario_sections.cpp and scenario_world.cpp, --set is merged in
// scenario_overrides.cpp.
#include <algorithm>
#include <sstream>

#include "scenario_parser.hpp"

namespace pioneer_tracking {

ScenarioError::ScenarioError(const std::string& file, int line, const std::string& key,
                             const std::string& problem)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                         (key.empty() ? std::string() : key + ": ") + problem),
      file_(file),
      key_(key),
      problem_(problem),
      line_(line) {}

namespace scenario_detail {
namespace {

const char* kDeg = " deg/s";

ScenarioKey choice(const std::string& path, const std::string& def,
                   const std::vector<std::string>& choices, const std::string& doc) {
  return {path, "string", def, joinChoices(choices), "", doc, {}, choices};
}

// A map documented in one row (`parent`): its keys (`children`, paths relative to it) are folded
// into the row's default, allowed and unit columns and listed as folded keys after it.
void addFoldedMap(std::vector<ScenarioKey>& keys, ScenarioKey parent,
                  const std::vector<ScenarioKey>& children) {
  std::string def, names, units;
  for (const auto& c : children) {
    def += (def.empty() ? "" : ", ") + c.path + ": " + c.def;
    names += (names.empty() ? "" : ", ") + c.path;
    units += (units.empty() ? "" : ", ") + c.unit;
  }
  parent.def = "{" + def + "}";
  parent.allowed = "keys " + names + "; finite";
  parent.unit = units;
  keys.push_back(parent);
  for (ScenarioKey c : children) {
    c.path = parent.path + "." + c.path;
    c.folded = true;
    keys.push_back(c);
  }
}

template <class T>
void addTableKeys(std::vector<ScenarioKey>& keys, const std::string& section,
                  const ParamTable<T>& table, const T& defaults, bool (*hidden)(const std::string&),
                  const std::string& def_note = "") {
  for (const auto& s : table) {
    if (hidden && hidden(s.name)) continue;
    std::string def, allowed = s.range.str();
    if (s.type == ParamType::kBool) {
      def = s.get(defaults) != 0.0 ? "true" : "false";
      allowed = "true, false";
    } else if (s.type == ParamType::kEnum) {
      def = enumName(s, s.get(defaults));
      allowed = joinChoices(s.choices);
    } else {
      def = num(s.get(defaults));
    }
    keys.push_back(
        {section + "." + s.name, toString(s.type), def + def_note, allowed, s.unit, s.doc});
  }
}

// The top-level keys.
void addTopKeys(std::vector<ScenarioKey>& k) {
  k.push_back(
      {"name", "string", "the file name without .yaml", "any", "", "short name, used in output"});
  k.push_back({"description", "string", "\"\"", "any", "", "one line for reports"});
  k.push_back(
      {"duration", "double", "the trajectory's duration", "(0, +inf)", "s", "simulated time"});
  k.push_back(
      {"seed", "int", "0", "[0, 2^63)", "", "seed of the profile's noise (--seed overrides)"});
  k.push_back(
      {"substeps", "int", "10", "[1, 1000]", "", "RK4 sub-steps of the plant per sample period"});
}

// trajectory: the keys of each type, with the core's defaults.
void addTrajectoryKeys(std::vector<ScenarioKey>& k) {
  using Types = std::vector<std::string>;
  const Types kRound{"circle", "eight"}, kCircle{"circle"}, kLine{"line"},
      kStraight{"line", "polyline"}, kPolyline{"polyline"}, kCsv{"csv"};
  const CircleSpec c;
  const EightSpec e;
  const LineSpec l;
  const PolylineSpec pl;
  k.push_back({"trajectory", "map", "required", "", "", "the reference of the controlled point"});
  k.push_back(choice("trajectory.type", "required", {"circle", "eight", "line", "polyline", "csv"},
                     "kind of trajectory; decides which other trajectory keys apply"));
  k.push_back(
      {"trajectory.center", "[x, y]", "[0, 0]", "finite", "m", "circle, eight: centre", kRound});
  k.push_back({"trajectory.radius", "double",
               "circle " + num(c.radius) + ", eight " + num(e.radius), "(0, +inf)", "m",
               "circle: radius r; eight: r of x = r sin(w t), y = r cos(w t / 2)", kRound});
  k.push_back({"trajectory.angular_rate", "double",
               "circle " + num(c.angular_rate) + " (38.2" + kDeg + "), eight " +
                   num(e.angular_rate) + " (21.49" + kDeg + ")",
               "finite, non-zero", "rad/s", "circle, eight: w_r (negative: clockwise)", kRound});
  k.push_back(
      {"trajectory.phase", "double", "0", "finite", "rad", "circle: angle at t = 0", kCircle});
  k.push_back({"trajectory.duration", "double", "circle: one lap, eight: one eight", "(0, +inf)",
               "s", "circle, eight: how long the reference runs", kRound});
  k.push_back({"trajectory.start", "[x, y]", "[" + num(l.start.x()) + ", " + num(l.start.y()) + "]",
               "finite", "m", "line: first point", kLine});
  k.push_back({"trajectory.end", "[x, y]", "[" + num(l.end.x()) + ", " + num(l.end.y()) + "]",
               "finite, != start", "m", "line: last point", kLine});
  k.push_back({"trajectory.speed", "double",
               num(l.speed) + " (line), " + num(pl.speed) + " (polyline)", "(0, +inf)", "m/s",
               "line, polyline: constant speed along the path", kStraight});
  k.push_back({"trajectory.waypoints", "list of [x, y]", "required", ">= 2 points, no repeats", "m",
               "polyline: the corners, in order", kPolyline});
  k.push_back({"trajectory.file", "string", "required", "a CSV file t, x, y", "",
               "csv: timed points, relative to the scenario file; natural cubic spline", kCsv});
}

// robot: the plant, its limits (controller parameters given with the robot), laser and sim.
void addRobotKeys(std::vector<ScenarioKey>& k) {
  const ControllerParams cd = ControllerParams::defaults();
  const auto& ct = ControllerParams::params();
  auto robotKey = [&](const std::string& key, const std::string& table_name) {
    const ParamSpec<ControllerParams>* s = findParam(ct, table_name);
    k.push_back({"robot." + key, "double", num(s->get(cd)), s->range.str(), s->unit, s->doc});
  };
  k.push_back({"robot", "map", "{}", "", "", "the simulated robot (the plant) and its limits"});
  k.push_back({"robot.theta", "string or map", "auto",
               "auto, nominal, laser, loaded, or {theta1..theta6}", "",
               "theta of the plant; auto: the profile's (ideal: nominal, lab: laser)"});
  robotKey("a", "model/a");
  robotKey("u_max", "u_max");
  robotKey("omega_max", "omega_max");
  k.push_back({"robot.urdf", "string", "\"\" (built-in = urdf/pioneer3dx.urdf)", "a URDF file", "",
               "robot geometry (footprint, laser mount), relative to the scenario file"});
  k.push_back({"robot.laser", "map", "{}", "", "", "the simulated SICK LMS200"});
  k.push_back({"robot.laser.enabled", "bool", "true", "true, false", "",
               "simulate the laser (the runner scans every sample)"});
  addTableKeys(k, "robot.laser", LaserParams::params(), LaserParams{}, nullptr);
  k.push_back({"robot.sim", "map", "{}", "", "", "how the simulated robot behaves behind RosAria"});
  addTableKeys(k, "robot.sim", SimRobotParams::params(), SimRobotParams{}, simKeyHidden);
  k.push_back({"robot.load_change", "map", "none", "", "",
               "a load change during the run: the plant's theta switches (the controller is not "
               "told)"});
  k.push_back({"robot.load_change.time", "double", "required", ">= 0", "s",
               "from the first sample at or after this time"});
  k.push_back({"robot.load_change.theta", "string or map", "loaded",
               "nominal, laser, loaded, or {theta1..theta6}", "", "the plant's theta after it"});
  addFoldedMap(k,
               {"robot.initial", "map", "", "", "",
                "initial state of the controlled point (eq. 1), as the paper gives x0"},
               {{"x", "double", "0", "finite", "m", "x of the controlled point"},
                {"y", "double", "0", "finite", "m", "y of the controlled point"},
                {"psi", "double", "0", "finite", "rad", "heading"},
                {"u", "double", "0", "finite", "m/s", "linear velocity"},
                {"omega", "double", "0", "finite", "rad/s", "angular velocity"}});
}

// profile, controller, metrics: mostly the core's parameter tables.
void addControlKeys(std::vector<ScenarioKey>& k) {
  k.push_back({"profile", "map", "{name: ideal}", "", "", "realism: noise and latency"});
  k.push_back(
      choice("profile.name", "ideal", ProfileParams::names(),
             "the base profile; the keys below override its values (--profile replaces all)"));
  addTableKeys(k, "profile", ProfileParams::params(), ProfileParams::ideal(), nullptr,
               " (lab: see README)");

  const ControllerParams cd = ControllerParams::defaults();
  k.push_back({"controller", "map", "{preset: default}", "", "",
               "the tracking controller: the linear-algebra law or a baseline (method)"});
  k.push_back(choice("controller.preset", "default", {"paper", "default"},
                     "base values; paper allows reversing as (A2) prints it, default does not"));
  k.push_back({"controller.theta", "string or map", "nominal",
               "nominal, laser, loaded, or {theta1..theta6}", "",
               "the controller's model of the robot (eq. 7)"});
  addTableKeys(k, "controller", ControllerParams::params(), cd, controllerKeyHidden);

  k.push_back({"metrics", "map", "{}", "", "", "tracking metrics (Remarks 5, 6)"});
  addTableKeys(k, "metrics", MetricsParams::params(), MetricsParams{}, nullptr);
}

// world: the obstacles, each of a type, static or on a path.
void addWorldKeys(std::vector<ScenarioKey>& k) {
  using Types = std::vector<std::string>;
  const Types kCircle{"circle"}, kPointShapes{"segment", "polygon"}, kCentred{"box", "circle"},
      kBox{"box"}, kPointPaths{"pingpong", "loop"};
  k.push_back(
      {"world", "map", "{}", "", "", "the obstacles (also the format of config/worlds/*.yaml)"});
  k.push_back({"world.file", "string", "\"\"", "a world file", "",
               "load obstacles from this file (relative to the scenario file) first"});
  k.push_back({"world.name", "string", "the file's name", "any", "", "name of the world"});
  k.push_back({"world.description", "string", "\"\"", "any", "", "one line"});
  k.push_back(
      {"world.obstacles", "list of maps", "[]", "", "", "obstacles, appended to the file's"});
  k.push_back({"world.obstacles[].name", "string", "obstacle_N", "unique", "",
               "name (collisions and markers use it)"});
  k.push_back(choice("world.obstacles[].type", "required", {"segment", "box", "polygon", "circle"},
                     "shape"));
  k.push_back({"world.obstacles[].points", "list of [x, y]", "required for segment/polygon",
               "segment: 2, polygon: >= 3", "m", "segment ends or polygon corners", kPointShapes});
  k.push_back({"world.obstacles[].center", "[x, y]", "[0, 0]", "finite", "m",
               "box, circle: centre (moving: in the obstacle's own frame)", kCentred});
  k.push_back({"world.obstacles[].size", "[x, y]", "required for box", "(0, +inf)", "m",
               "box: full length and width", kBox});
  k.push_back({"world.obstacles[].yaw", "double", "0", "finite", "rad",
               "box: rotation about its centre", kBox});
  k.push_back({"world.obstacles[].radius", "double", "required for circle", "(0, +inf)", "m",
               "circle: radius", kCircle});
  k.push_back({"world.obstacles[].path", "map", "none (static)", "", "",
               "makes the obstacle move; its shape is then in its own frame, heading = motion"});
  k.push_back(choice("world.obstacles[].path.type", "required", {"pingpong", "circle", "loop"},
                     "pingpong: smooth back and forth; circle; loop: closed waypoint polygon"));
  k.push_back({"world.obstacles[].path.points", "list of [x, y]", "required for pingpong/loop",
               "pingpong: 2, loop: >= 2", "m", "end points or waypoints", kPointPaths});
  k.push_back({"world.obstacles[].path.center", "[x, y]", "required for circle", "finite", "m",
               "circle path: centre", kCircle});
  k.push_back({"world.obstacles[].path.radius", "double", "required for circle", "(0, +inf)", "m",
               "circle path: radius", kCircle});
  k.push_back({"world.obstacles[].path.speed", "double", "required", "(0, +inf)", "m/s",
               "peak (pingpong) or constant speed; > 80 % of u_max warns (assumption A3)"});
  k.push_back({"world.obstacles[].path.phase", "double", "0", "finite", "m",
               "arc length already travelled at t = 0"});
}

// avoidance: the force field's table and its nested tables.
void addAvoidanceKeys(std::vector<ScenarioKey>& k) {
  k.push_back({"avoidance", "map", "{}", "", "",
               "the modified force field (Section 4; runs when the laser is enabled)"});
  addTableKeys(k, "avoidance", ForceFieldParams::params(), ForceFieldParams{}, nestedKeyHidden);
  k.push_back({"avoidance.obstacles", "map", "{}", "", "", "laser returns to obstacles"});
  addTableKeys(k, "avoidance.obstacles", ObstacleParams::params(), ObstacleParams{}, nullptr);
  k.push_back({"avoidance.tracking", "map", "{}", "", "",
               "obstacle tracking: which clusters move, and how fast (eq. 20)"});
  addTableKeys(k, "avoidance.tracking", TrackingParams::params(), TrackingParams{}, nullptr);
  k.push_back({"avoidance.potential_field", "map", "{}", "", "",
               "method potential_field: Khatib (1986) with a heading controller"});
  addTableKeys(k, "avoidance.potential_field", PotentialFieldParams::params(),
               PotentialFieldParams{}, nullptr);
  k.push_back({"avoidance.dwa", "map", "{}", "", "",
               "method dwa: the dynamic window approach, Fox, Burgard, Thrun (1997)"});
  addTableKeys(k, "avoidance.dwa", DwaParams::params(), DwaParams{}, nullptr);
}

std::vector<ScenarioKey> buildKeys() {
  std::vector<ScenarioKey> k;
  addTopKeys(k);
  addTrajectoryKeys(k);
  addRobotKeys(k);
  addControlKeys(k);
  addWorldKeys(k);
  addAvoidanceKeys(k);
  return k;
}

}  // namespace

std::set<std::string> sectionKeys(const std::string& section, const std::string& variant) {
  const std::string prefix = section.empty() ? "" : section + ".";
  std::set<std::string> names;
  for (const auto& k : scenarioKeys()) {
    if (k.path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string name = k.path.substr(prefix.size());
    if (name.find('.') != std::string::npos) continue;
    if (!variant.empty() && !k.only_for.empty() &&
        std::find(k.only_for.begin(), k.only_for.end(), variant) == k.only_for.end()) {
      continue;
    }
    names.insert(name);
  }
  return names;
}

const std::vector<std::string>& keyChoices(const std::string& path) {
  for (const auto& k : scenarioKeys()) {
    if (k.path == path) return k.choices;
  }
  static const std::vector<std::string> none;
  return none;
}

}  // namespace scenario_detail

const std::vector<ScenarioKey>& scenarioKeys() {
  static const std::vector<ScenarioKey> keys = scenario_detail::buildKeys();
  return keys;
}

std::string scenarioFormatMarkdown() {
  using scenario_detail::num;
  std::ostringstream os;
  os << "# Scenario file format\n\n"
     << "Generated by `pioneer_tracking_run --format` from the loader's own key table "
        "(`src/io/scenario_loader.cpp`); a test checks that this file is up to date. SI units "
        "throughout. Unknown keys, wrong types and values out of range are errors: the runner "
        "prints one line `FILE:LINE: KEY: PROBLEM` and exits with status 2.\n\n"
     << "| key | type | default | allowed | unit | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& k : scenarioKeys()) {
    if (k.folded) continue;
    os << "| `" << k.path << "` | " << k.type << " | " << k.def << " | " << k.allowed << " | "
       << k.unit << " | " << k.doc << " |\n";
  }
  os << "\nThe lab profile's values: position_noise " << num(ProfileParams::lab().position_noise)
     << " m, heading_noise " << num(ProfileParams::lab().heading_noise) << " rad, velocity_noise "
     << num(ProfileParams::lab().velocity_noise) << " m/s, angular_velocity_noise "
     << num(ProfileParams::lab().angular_velocity_noise) << " rad/s, latency_samples "
     << ProfileParams::lab().latency_samples << ", default plant "
     << ProfileParams::lab().default_plant << ".\n";
  return os.str();
}

using scenario_detail::dirOf;
using scenario_detail::loadYaml;
using scenario_detail::Parser;
using scenario_detail::readFile;
using scenario_detail::reportYamlErrors;
using scenario_detail::stem;
using scenario_detail::YamlLine;

TrajectoryPtr parseTrajectory(const std::string& yaml_map, const std::string& source,
                              const std::string& base_dir) {
  const Parser P(source, base_dir);
  const YAML::Node n = loadYaml(yaml_map, source, "trajectory");
  Scenario sc;
  reportYamlErrors(source, "trajectory", YamlLine::kNone,
                   [&] { scenario_detail::parseTrajectory(P, n, sc); });
  return sc.trajectory;
}

World loadWorld(const std::string& path) {
  const std::string text = readFile(path, "world file");
  const Parser P(path, dirOf(path));
  const YAML::Node root = loadYaml(text, path, "");
  if (!root.IsMap())
    P.fail(root, "", "a world file must be a YAML map (name, description, obstacles)");
  if (root["file"]) P.fail(root["file"], "file", "a world file cannot include another");
  return reportYamlErrors(path, "", YamlLine::kMark,
                          [&] { return scenario_detail::parseWorldMap(P, root, "", stem(path)); });
}

Scenario parseScenario(const std::string& yaml, const std::string& source,
                       const std::string& base_dir, const ScenarioOverrides& overrides) {
  const Parser P(source, base_dir);
  const YAML::Node root = loadYaml(yaml, source, "");
  try {
    return reportYamlErrors(source, "", YamlLine::kMark, [&] {
      return scenario_detail::parseRoot(root, P, stem(source), overrides);
    });
  } catch (const InvalidParameter& e) {
    throw ScenarioError(source, 0, "", e.what());
  }
}

Scenario parseScenario(const std::string& yaml, const std::string& source,
                       const std::string& base_dir) {
  return parseScenario(yaml, source, base_dir, ScenarioOverrides{});
}

Scenario loadScenario(const std::string& path, const ScenarioOverrides& overrides) {
  return parseScenario(readFile(path, "scenario file"), path, dirOf(path), overrides);
}

Scenario loadScenario(const std::string& path) { return loadScenario(path, ScenarioOverrides{}); }

}  // namespace pioneer_tracking
