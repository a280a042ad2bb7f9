#include "pioneer_tracking/io/scenario_loader.hpp"

#include "pioneer_tracking/io/robot_description.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace pioneer_tracking {

ScenarioError::ScenarioError(const std::string& file, int line, const std::string& key,
                             const std::string& problem)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                         (key.empty() ? std::string() : key + ": ") + problem),
      file_(file),
      key_(key),
      problem_(problem),
      line_(line) {}

namespace {

const char* kDeg = " deg/s";

std::string num(double v) { return formatValue(v); }

// robot.sim keys the scenario takes from elsewhere (substeps is a top-level key).
bool simKeyHidden(const std::string& name) { return name == "substeps"; }

// Controller keys that the scenario takes from elsewhere (robot section) or never exposes.
bool controllerKeyHidden(const std::string& name) {
  return name == "u_max" || name == "omega_max" || name.rfind("model/", 0) == 0;
}

// Keys of nested tables ("obstacles/…"): written as a nested map in the scenario file.
bool nestedKeyHidden(const std::string& name) { return name.find('/') != std::string::npos; }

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

std::vector<ScenarioKey> buildKeys() {
  std::vector<ScenarioKey> k;
  const CircleSpec c;
  const EightSpec e;
  const LineSpec l;
  const PolylineSpec pl;
  k.push_back(
      {"name", "string", "the file name without .yaml", "any", "", "short name, used in output"});
  k.push_back({"description", "string", "\"\"", "any", "", "one line for reports"});
  k.push_back(
      {"duration", "double", "the trajectory's duration", "(0, +inf)", "s", "simulated time"});
  k.push_back(
      {"seed", "int", "0", "[0, 2^63)", "", "seed of the profile's noise (--seed overrides)"});
  k.push_back(
      {"substeps", "int", "10", "[1, 1000]", "", "RK4 sub-steps of the plant per sample period"});

  k.push_back({"trajectory", "map", "required", "", "", "the reference of the controlled point"});
  k.push_back({"trajectory.type", "string", "required", "circle, eight, line, polyline, csv", "",
               "kind of trajectory; decides which other trajectory keys apply"});
  k.push_back({"trajectory.center", "[x, y]", "[0, 0]", "finite", "m", "circle, eight: centre"});
  k.push_back({"trajectory.radius", "double",
               "circle " + num(c.radius) + ", eight " + num(e.radius), "(0, +inf)", "m",
               "circle: radius r; eight: r of x = r sin(w t), y = r cos(w t / 2)"});
  k.push_back({"trajectory.angular_rate", "double",
               "circle " + num(c.angular_rate) + " (38.2" + kDeg + "), eight " +
                   num(e.angular_rate) + " (21.49" + kDeg + ")",
               "finite, non-zero", "rad/s", "circle, eight: w_r (negative: clockwise)"});
  k.push_back({"trajectory.phase", "double", "0", "finite", "rad", "circle: angle at t = 0"});
  k.push_back({"trajectory.duration", "double", "circle: one lap, eight: one eight", "(0, +inf)",
               "s", "circle, eight: how long the reference runs"});
  k.push_back({"trajectory.start", "[x, y]", "[" + num(l.start.x()) + ", " + num(l.start.y()) + "]",
               "finite", "m", "line: first point"});
  k.push_back({"trajectory.end", "[x, y]", "[" + num(l.end.x()) + ", " + num(l.end.y()) + "]",
               "finite, != start", "m", "line: last point"});
  k.push_back({"trajectory.speed", "double",
               num(l.speed) + " (line), " + num(pl.speed) + " (polyline)", "(0, +inf)", "m/s",
               "line, polyline: constant speed along the path"});
  k.push_back({"trajectory.waypoints", "list of [x, y]", "required", ">= 2 points, no repeats", "m",
               "polyline: the corners, in order"});
  k.push_back({"trajectory.file", "string", "required", "a CSV file t, x, y", "",
               "csv: timed points, relative to the scenario file; natural cubic spline"});

  const ControllerParams cd = ControllerParams::defaults();
  const auto& ct = ControllerParams::params();
  auto robotKey = [&](const std::string& key, const std::string& table_name) {
    const ParamSpec<ControllerParams>* s = findParam(ct, table_name);
    k.push_back({"robot." + key, "double", num(s->get(cd)), s->range.str(), s->unit, s->doc});
  };
  k.push_back({"robot", "map", "{}", "", "", "the simulated robot (the plant) and its limits"});
  k.push_back({"robot.theta", "string or map", "auto",
               "auto, nominal, laser, loaded, or "
               "{theta1..theta6}",
               "", "theta of the plant; auto: the profile's (ideal: nominal, lab: laser)"});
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
  k.push_back({"robot.initial", "map", "{x: 0, y: 0, psi: 0, u: 0, omega: 0}",
               "keys x, y, psi, u, omega; finite", "m, m, rad, m/s, rad/s",
               "initial state of the controlled point (eq. 1), as the paper gives x0"});

  k.push_back({"profile", "map", "{name: ideal}", "", "", "realism: noise and latency"});
  k.push_back({"profile.name", "string", "ideal", joinNames(ProfileParams::names()), "",
               "the base profile; the keys below override its values (--profile replaces all)"});
  addTableKeys(k, "profile", ProfileParams::params(), ProfileParams::ideal(), nullptr,
               " (lab: see README)");

  k.push_back({"controller", "map", "{preset: default}", "", "",
               "the tracking controller: the linear-algebra law or a baseline (method)"});
  k.push_back({"controller.preset", "string", "default", "paper, default", "",
               "base values; paper allows reversing as (A2) prints it, default does not"});
  k.push_back({"controller.theta", "string or map", "nominal",
               "nominal, laser, loaded, or {theta1..theta6}", "",
               "the controller's model of the robot (eq. 7)"});
  addTableKeys(k, "controller", ControllerParams::params(), cd, controllerKeyHidden);

  k.push_back({"metrics", "map", "{}", "", "", "tracking metrics (Remarks 5, 6)"});
  addTableKeys(k, "metrics", MetricsParams::params(), MetricsParams{}, nullptr);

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
  k.push_back({"world.obstacles[].type", "string", "required", "segment, box, polygon, circle", "",
               "shape"});
  k.push_back({"world.obstacles[].points", "list of [x, y]", "required for segment/polygon",
               "segment: 2, polygon: >= 3", "m", "segment ends or polygon corners"});
  k.push_back({"world.obstacles[].center", "[x, y]", "[0, 0]", "finite", "m",
               "box, circle: centre (moving: in the obstacle's own frame)"});
  k.push_back({"world.obstacles[].size", "[x, y]", "required for box", "(0, +inf)", "m",
               "box: full length and width"});
  k.push_back(
      {"world.obstacles[].yaw", "double", "0", "finite", "rad", "box: rotation about its centre"});
  k.push_back({"world.obstacles[].radius", "double", "required for circle", "(0, +inf)", "m",
               "circle: radius"});
  k.push_back({"world.obstacles[].path", "map", "none (static)", "", "",
               "makes the obstacle move; its shape is then in its own frame, heading = motion"});
  k.push_back({"world.obstacles[].path.type", "string", "required", "pingpong, circle, loop", "",
               "pingpong: smooth back and forth; circle; loop: closed waypoint polygon"});
  k.push_back({"world.obstacles[].path.points", "list of [x, y]", "required for pingpong/loop",
               "pingpong: 2, loop: >= 2", "m", "end points or waypoints"});
  k.push_back({"world.obstacles[].path.center", "[x, y]", "required for circle", "finite", "m",
               "circle path: centre"});
  k.push_back({"world.obstacles[].path.radius", "double", "required for circle", "(0, +inf)", "m",
               "circle path: radius"});
  k.push_back({"world.obstacles[].path.speed", "double", "required", "(0, +inf)", "m/s",
               "peak (pingpong) or constant speed; > 80 % of u_max warns (assumption A3)"});
  k.push_back({"world.obstacles[].path.phase", "double", "0", "finite", "m",
               "arc length already travelled at t = 0"});
  k.push_back({"avoidance", "map", "{}", "", "",
               "the modified force field (Section 4; runs when the laser is enabled)"});
  addTableKeys(k, "avoidance", ForceFieldParams::params(), ForceFieldParams{}, nestedKeyHidden);
  k.push_back({"avoidance.obstacles", "map", "{}", "", "", "laser returns to obstacles"});
  addTableKeys(k, "avoidance.obstacles", ObstacleParams::params(), ObstacleParams{}, nullptr);
  k.push_back({"avoidance.potential_field", "map", "{}", "", "",
               "method potential_field: Khatib (1986) with a heading controller"});
  addTableKeys(k, "avoidance.potential_field", PotentialFieldParams::params(),
               PotentialFieldParams{}, nullptr);
  k.push_back({"avoidance.dwa", "map", "{}", "", "",
               "method dwa: the dynamic window approach, Fox, Burgard, Thrun (1997)"});
  addTableKeys(k, "avoidance.dwa", DwaParams::params(), DwaParams{}, nullptr);
  return k;
}

// ---------------------------------------------------------------------------------------------
// Parsing helpers. Every error names the file, the line of the offending node and its key.

class Parser {
 public:
  Parser(std::string source, std::string base_dir)
      : source_(std::move(source)), base_dir_(std::move(base_dir)) {}

  [[noreturn]] void fail(const YAML::Node& n, const std::string& key,
                         const std::string& problem) const {
    const int line = n.IsDefined() && n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
    throw ScenarioError(source_, line, key, problem);
  }

  void requireMap(const YAML::Node& n, const std::string& key) const {
    if (!n.IsMap()) fail(n, key, "must be a map");
  }

  /// Rejects keys of map `n` (named `path`) outside `allowed`.
  void onlyKeys(const YAML::Node& n, const std::string& path, const std::set<std::string>& allowed,
                const std::string& why = "") const {
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      if (!allowed.count(k)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, path.empty() ? k : path + "." + k,
             "unknown key" + why + " (known: " + list + ")");
      }
    }
  }

  double getDouble(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "must be a number");
    double v;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, key, "'" + n.Scalar() + "' is not a number");
    }
    if (!std::isfinite(v)) fail(n, key, "'" + n.Scalar() + "' is not finite");
    return v;
  }

  long long getInt(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "must be an integer");
    try {
      return n.as<long long>();
    } catch (const YAML::Exception&) {
      fail(n, key, "'" + n.Scalar() + "' is not an integer");
    }
  }

  bool getBool(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "must be true or false");
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(n, key, "'" + n.Scalar() + "' is not true or false");
    }
  }

  std::string getString(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "must be a string");
    return n.Scalar();
  }

  std::string getChoice(const YAML::Node& n, const std::string& key,
                        const std::vector<std::string>& choices) const {
    const std::string v = getString(n, key);
    std::string list;
    for (const auto& c : choices) {
      if (c == v) return v;
      list += (list.empty() ? "" : ", ") + c;
    }
    fail(n, key, "'" + v + "' is not one of " + list);
  }

  Vec2 getVec2(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence() || n.size() != 2) fail(n, key, "must be a list [x, y]");
    return Vec2(getDouble(n[0], key + "[0]"), getDouble(n[1], key + "[1]"));
  }

  double getInRange(const YAML::Node& n, const std::string& key, const Range& r) const {
    const double v = getDouble(n, key);
    if (!r.contains(v)) fail(n, key, num(v) + " is out of range: allowed " + r.str());
    return v;
  }

  /// Applies the keys of section `n` that are in `table` to `obj`; other keys are left for the
  /// caller (which rejects what it does not know).
  template <class T>
  void applyTable(const YAML::Node& n, const std::string& section, const ParamTable<T>& table,
                  T& obj, bool (*hidden)(const std::string&) = nullptr) const {
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      const ParamSpec<T>* s = findParam(table, k);
      if (!s || (hidden && hidden(k))) continue;
      const std::string key = section + "." + k;
      double v = 0.0;
      switch (s->type) {
        case ParamType::kBool:
          v = getBool(kv.second, key) ? 1.0 : 0.0;
          break;
        case ParamType::kInt:
          v = static_cast<double>(getInt(kv.second, key));
          break;
        case ParamType::kDouble:
          v = getDouble(kv.second, key);
          break;
        case ParamType::kEnum:
          v = enumValue(*s, getChoice(kv.second, key, s->choices));
          break;
      }
      if (!valueFits(s->type, s->range, v)) {
        fail(kv.second, key, num(v) + " is out of range: allowed " + s->range.str());
      }
      s->set(obj, v);
    }
  }

  Theta getTheta(const YAML::Node& n, const std::string& key, std::string& name) const {
    if (n.IsScalar()) {
      name = getChoice(n, key, Theta::names());
      return Theta::named(name);
    }
    if (!n.IsMap()) fail(n, key, "must be a θ set name or a map theta1..theta6");
    std::set<std::string> allowed;
    for (const auto& s : Theta::params()) allowed.insert(s.name);
    onlyKeys(n, key, allowed);
    Theta t;
    for (const auto& s : Theta::params()) {
      if (!n[s.name]) fail(n, key + "." + s.name, "missing (give all six of theta1..theta6)");
    }
    applyTable(n, key, Theta::params(), t);
    name = "custom";
    return t;
  }

  std::string resolvePath(const std::string& p) const {
    if (!p.empty() && p[0] == '/') return p;
    return base_dir_ + "/" + p;
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
  std::string base_dir_;
};

std::set<std::string> keysOf(std::initializer_list<const char*> l) {
  std::set<std::string> s;
  for (const char* k : l) s.insert(k);
  return s;
}

template <class T>
std::set<std::string> tableKeys(const ParamTable<T>& t, bool (*hidden)(const std::string&)) {
  std::set<std::string> s;
  for (const auto& p : t) {
    if (!hidden || !hidden(p.name)) s.insert(p.name);
  }
  return s;
}

void parseTrajectory(const Parser& P, const YAML::Node& n, Scenario& sc) {
  P.requireMap(n, "trajectory");
  if (!n["type"]) P.fail(n, "trajectory.type", "missing (circle, eight, line, polyline, csv)");
  const std::string type =
      P.getChoice(n["type"], "trajectory.type", {"circle", "eight", "line", "polyline", "csv"});
  sc.trajectory_type = type;
  auto has = [&](const char* k) { return static_cast<bool>(n[k]); };
  try {
    if (type == "circle") {
      P.onlyKeys(n, "trajectory",
                 keysOf({"type", "center", "radius", "angular_rate", "phase", "duration"}),
                 " for a circle");
      CircleSpec c;
      if (has("center")) c.center = P.getVec2(n["center"], "trajectory.center");
      if (has("radius"))
        c.radius = P.getInRange(n["radius"], "trajectory.radius", Range::positive());
      if (has("angular_rate")) {
        c.angular_rate = P.getDouble(n["angular_rate"], "trajectory.angular_rate");
        if (c.angular_rate == 0.0)
          P.fail(n["angular_rate"], "trajectory.angular_rate", "must not be 0");
      }
      if (has("phase")) c.phase = P.getDouble(n["phase"], "trajectory.phase");
      c.duration = 2.0 * M_PI / std::abs(c.angular_rate);
      if (has("duration")) {
        c.duration = P.getInRange(n["duration"], "trajectory.duration", Range::positive());
      }
      sc.trajectory = makeCircle(c);
    } else if (type == "eight") {
      P.onlyKeys(n, "trajectory", keysOf({"type", "center", "radius", "angular_rate", "duration"}),
                 " for an eight");
      EightSpec e;
      if (has("center")) e.center = P.getVec2(n["center"], "trajectory.center");
      if (has("radius"))
        e.radius = P.getInRange(n["radius"], "trajectory.radius", Range::positive());
      if (has("angular_rate")) {
        e.angular_rate = P.getDouble(n["angular_rate"], "trajectory.angular_rate");
        if (e.angular_rate == 0.0)
          P.fail(n["angular_rate"], "trajectory.angular_rate", "must not be 0");
      }
      e.duration = 4.0 * M_PI / std::abs(e.angular_rate);
      if (has("duration")) {
        e.duration = P.getInRange(n["duration"], "trajectory.duration", Range::positive());
      }
      sc.trajectory = makeEight(e);
    } else if (type == "line") {
      P.onlyKeys(n, "trajectory", keysOf({"type", "start", "end", "speed"}), " for a line");
      LineSpec l;
      if (has("start")) l.start = P.getVec2(n["start"], "trajectory.start");
      if (has("end")) l.end = P.getVec2(n["end"], "trajectory.end");
      if (has("speed")) l.speed = P.getInRange(n["speed"], "trajectory.speed", Range::positive());
      if ((l.end - l.start).norm() <= 1e-9) {
        P.fail(has("end") ? n["end"] : n, "trajectory.end", "must differ from trajectory.start");
      }
      sc.trajectory = makeLine(l);
    } else if (type == "polyline") {
      P.onlyKeys(n, "trajectory", keysOf({"type", "waypoints", "speed"}), " for a polyline");
      PolylineSpec pl;
      if (!has("waypoints")) P.fail(n, "trajectory.waypoints", "missing (a list of [x, y])");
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
      if (has("speed")) pl.speed = P.getInRange(n["speed"], "trajectory.speed", Range::positive());
      sc.trajectory = makePolyline(pl);
    } else {  // csv
      P.onlyKeys(n, "trajectory", keysOf({"type", "file"}), " for a csv trajectory");
      if (!has("file")) P.fail(n, "trajectory.file", "missing (a CSV file t, x, y)");
      const std::string file = P.resolvePath(P.getString(n["file"], "trajectory.file"));
      try {
        sc.trajectory = loadCsvTrajectory(file);
      } catch (const std::runtime_error& e) {
        P.fail(n["file"], "trajectory.file", e.what());
      }
    }
  } catch (const InvalidParameter& e) {  // a rule the factories check and the parser did not
    P.fail(n, "trajectory", e.what());
  }
}

void parseRobot(const Parser& P, const YAML::Node& n, Scenario& sc) {
  P.requireMap(n, "robot");
  P.onlyKeys(n, "robot",
             keysOf({"theta", "a", "u_max", "omega_max", "initial", "urdf", "laser", "sim",
                     "load_change"}));
  if (n["urdf"]) {
    sc.urdf = P.resolvePath(P.getString(n["urdf"], "robot.urdf"));
    try {
      sc.geometry = loadRobotGeometry(sc.urdf);
    } catch (const RobotDescriptionError& e) {
      P.fail(n["urdf"], "robot.urdf", e.what());
    }
  }
  if (n["laser"]) {
    const YAML::Node l = n["laser"];
    P.requireMap(l, "robot.laser");
    std::set<std::string> allowed = tableKeys(LaserParams::params(), nullptr);
    allowed.insert("enabled");
    P.onlyKeys(l, "robot.laser", allowed);
    if (l["enabled"]) sc.laser_enabled = P.getBool(l["enabled"], "robot.laser.enabled");
    P.applyTable(l, "robot.laser", LaserParams::params(), sc.laser);
    const ParamErrors e = sc.laser.validate();
    if (!e.empty()) P.fail(l, "robot.laser", joinMessages(e));
  }
  if (n["sim"]) {
    P.requireMap(n["sim"], "robot.sim");
    P.onlyKeys(n["sim"], "robot.sim", tableKeys(SimRobotParams::params(), simKeyHidden));
    P.applyTable(n["sim"], "robot.sim", SimRobotParams::params(), sc.sim, simKeyHidden);
  }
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
  if (n["load_change"]) {
    const YAML::Node c = n["load_change"];
    P.requireMap(c, "robot.load_change");
    P.onlyKeys(c, "robot.load_change", keysOf({"time", "theta"}));
    if (!c["time"]) P.fail(c, "robot.load_change.time", "missing");
    const double t = P.getDouble(c["time"], "robot.load_change.time");
    if (!(t >= 0.0)) P.fail(c["time"], "robot.load_change.time", num(t) + " must be >= 0");
    sc.load_change_time = t;
    if (c["theta"]) {
      sc.load_change_theta = P.getTheta(c["theta"], "robot.load_change.theta", sc.load_change_name);
    }
  }
  if (n["initial"]) {
    const YAML::Node i = n["initial"];
    P.requireMap(i, "robot.initial");
    P.onlyKeys(i, "robot.initial", keysOf({"x", "y", "psi", "u", "omega"}));
    if (i["x"]) sc.initial.x = P.getDouble(i["x"], "robot.initial.x");
    if (i["y"]) sc.initial.y = P.getDouble(i["y"], "robot.initial.y");
    if (i["psi"]) sc.initial.psi = P.getDouble(i["psi"], "robot.initial.psi");
    if (i["u"]) sc.initial.u = P.getDouble(i["u"], "robot.initial.u");
    if (i["omega"]) sc.initial.omega = P.getDouble(i["omega"], "robot.initial.omega");
  }
}

void parseProfile(const Parser& P, const YAML::Node& n, Scenario& sc) {
  P.requireMap(n, "profile");
  std::set<std::string> allowed = tableKeys(ProfileParams::params(), nullptr);
  allowed.insert("name");
  P.onlyKeys(n, "profile", allowed);
  if (n["name"]) sc.profile_name = P.getChoice(n["name"], "profile.name", ProfileParams::names());
  sc.profile = ProfileParams::named(sc.profile_name);
  P.applyTable(n, "profile", ProfileParams::params(), sc.profile);
}

void parseController(const Parser& P, const YAML::Node& n, Scenario& sc,
                     const std::string& preset_override) {
  P.requireMap(n, "controller");
  std::set<std::string> allowed = tableKeys(ControllerParams::params(), controllerKeyHidden);
  allowed.insert("preset");
  allowed.insert("theta");
  P.onlyKeys(n, "controller", allowed);
  if (n["preset"]) sc.preset = P.getChoice(n["preset"], "controller.preset", {"paper", "default"});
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

Shape parseShape(const Parser& P, const YAML::Node& o, const std::string& key) {
  const std::string type =
      P.getChoice(o["type"], key + ".type", {"segment", "box", "polygon", "circle"});
  auto vec2 = [&](const char* k, const Vec2& def) {
    return o[k] ? P.getVec2(o[k], key + "." + k) : def;
  };
  std::set<std::string> allowed = keysOf({"name", "type", "path"});
  if (type == "segment" || type == "polygon") {
    allowed.insert("points");
  } else if (type == "box") {
    for (const char* k : {"center", "size", "yaw"}) allowed.insert(k);
  } else {
    for (const char* k : {"center", "radius"}) allowed.insert(k);
  }
  P.onlyKeys(o, key, allowed, " for a " + type);
  if (type == "segment" || type == "polygon") {
    if (!o["points"] || !o["points"].IsSequence()) {
      P.fail(o, key + ".points", "missing (a list of [x, y])");
    }
    std::vector<Vec2> pts;
    for (size_t i = 0; i < o["points"].size(); ++i) {
      pts.push_back(P.getVec2(o["points"][i], key + ".points[" + std::to_string(i) + "]"));
    }
    if (type == "segment") {
      if (pts.size() != 2) P.fail(o["points"], key + ".points", "a segment needs exactly 2 points");
      if ((pts[1] - pts[0]).norm() < 1e-9)
        P.fail(o["points"], key + ".points", "the 2 points must differ");
      return Shape::segment(pts[0], pts[1]);
    }
    if (pts.size() < 3) P.fail(o["points"], key + ".points", "a polygon needs at least 3 points");
    return Shape::polygon(pts);
  }
  if (type == "box") {
    if (!o["size"]) P.fail(o, key + ".size", "missing ([length, width])");
    const Vec2 size = P.getVec2(o["size"], key + ".size");
    if (!(size.x() > 0.0 && size.y() > 0.0)) P.fail(o["size"], key + ".size", "must be positive");
    const double yaw = o["yaw"] ? P.getDouble(o["yaw"], key + ".yaw") : 0.0;
    return Shape::box(vec2("center", Vec2::Zero()), size.x(), size.y(), yaw);
  }
  if (!o["radius"]) P.fail(o, key + ".radius", "missing");
  const double r = P.getInRange(o["radius"], key + ".radius", Range::positive());
  return Shape::circle(vec2("center", Vec2::Zero()), r);
}

MotionPath parsePath(const Parser& P, const YAML::Node& n, const std::string& key) {
  P.requireMap(n, key);
  MotionPath m;
  if (!n["type"]) P.fail(n, key + ".type", "missing (pingpong, circle, loop)");
  const std::string type = P.getChoice(n["type"], key + ".type", {"pingpong", "circle", "loop"});
  if (type == "circle") {
    P.onlyKeys(n, key, keysOf({"type", "center", "radius", "speed", "phase"}),
               " for a circle path");
    m.kind = MotionPath::Kind::kCircle;
    if (!n["center"]) P.fail(n, key + ".center", "missing");
    if (!n["radius"]) P.fail(n, key + ".radius", "missing");
    m.center = P.getVec2(n["center"], key + ".center");
    m.radius = P.getInRange(n["radius"], key + ".radius", Range::positive());
  } else {
    P.onlyKeys(n, key, keysOf({"type", "points", "speed", "phase"}), " for a " + type + " path");
    m.kind = type == "pingpong" ? MotionPath::Kind::kPingPong : MotionPath::Kind::kLoop;
    if (!n["points"] || !n["points"].IsSequence())
      P.fail(n, key + ".points", "missing (a list of [x, y])");
    for (size_t i = 0; i < n["points"].size(); ++i) {
      m.points.push_back(P.getVec2(n["points"][i], key + ".points[" + std::to_string(i) + "]"));
    }
  }
  if (!n["speed"]) P.fail(n, key + ".speed", "missing");
  m.speed = P.getInRange(n["speed"], key + ".speed", Range::positive());
  if (n["phase"]) m.phase = P.getDouble(n["phase"], key + ".phase");
  const std::string problem = m.problem();
  if (!problem.empty()) P.fail(n, key, problem);
  return m;
}

void parseObstacles(const Parser& P, const YAML::Node& list, const std::string& key, World& w) {
  if (!list.IsSequence()) P.fail(list, key, "must be a list of obstacles");
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node o = list[i];
    const std::string k = key + "[" + std::to_string(i) + "]";
    P.requireMap(o, k);
    if (!o["type"]) P.fail(o, k + ".type", "missing (segment, box, polygon, circle)");
    Obstacle ob;
    ob.name = o["name"] ? P.getString(o["name"], k + ".name")
                        : "obstacle_" + std::to_string(w.obstacles.size());
    for (const auto& other : w.obstacles) {
      if (other.name == ob.name)
        P.fail(o["name"] ? o["name"] : o, k + ".name", "'" + ob.name + "' is used twice");
    }
    ob.moving = static_cast<bool>(o["path"]);
    ob.shape = parseShape(P, o, k);
    if (ob.moving) ob.path = parsePath(P, o["path"], k + ".path");
    w.obstacles.push_back(ob);
  }
}

World parseWorldMap(const Parser& P, const YAML::Node& n, const std::string& key,
                    const std::string& default_name) {
  auto sub = [&](const char* k) { return key.empty() ? std::string(k) : key + "." + k; };
  World w;
  w.name = default_name;
  if (n.IsNull()) return w;
  P.requireMap(n, key.empty() ? "world" : key);
  P.onlyKeys(n, key, keysOf({"file", "name", "description", "obstacles"}));
  if (n["file"]) {
    const std::string path = P.resolvePath(P.getString(n["file"], sub("file")));
    try {
      w = loadWorld(path);
    } catch (const ScenarioError& e) {
      P.fail(n["file"], sub("file"), e.what());
    }
  }
  if (n["name"]) w.name = P.getString(n["name"], sub("name"));
  if (n["description"]) w.description = P.getString(n["description"], sub("description"));
  if (n["obstacles"]) parseObstacles(P, n["obstacles"], sub("obstacles"), w);
  return w;
}

void parseAvoidance(const Parser& P, const YAML::Node& n, Scenario& sc) {
  if (n.IsNull()) return;
  P.requireMap(n, "avoidance");
  std::set<std::string> allowed = tableKeys(ForceFieldParams::params(), nestedKeyHidden);
  allowed.insert("obstacles");
  allowed.insert("potential_field");
  allowed.insert("dwa");
  P.onlyKeys(n, "avoidance", allowed);
  P.applyTable(n, "avoidance", ForceFieldParams::params(), sc.avoidance, nestedKeyHidden);
  if (n["obstacles"]) {
    const YAML::Node o = n["obstacles"];
    P.requireMap(o, "avoidance.obstacles");
    P.onlyKeys(o, "avoidance.obstacles", tableKeys(ObstacleParams::params(), nullptr));
    P.applyTable(o, "avoidance.obstacles", ObstacleParams::params(), sc.avoidance.obstacles);
  }
  if (n["potential_field"]) {
    const YAML::Node o = n["potential_field"];
    P.requireMap(o, "avoidance.potential_field");
    P.onlyKeys(o, "avoidance.potential_field", tableKeys(PotentialFieldParams::params(), nullptr));
    P.applyTable(o, "avoidance.potential_field", PotentialFieldParams::params(),
                 sc.avoidance.potential_field);
  }
  if (n["dwa"]) {
    const YAML::Node o = n["dwa"];
    P.requireMap(o, "avoidance.dwa");
    P.onlyKeys(o, "avoidance.dwa", tableKeys(DwaParams::params(), nullptr));
    P.applyTable(o, "avoidance.dwa", DwaParams::params(), sc.avoidance.dwa);
  }
  const ParamErrors e = sc.avoidance.validate();
  if (!e.empty()) P.fail(n, "avoidance", joinMessages(e));
}

Scenario parseRoot(const YAML::Node& root, const Parser& P, const std::string& default_name,
                   const ScenarioOverrides& ov) {
  if (!root.IsMap()) P.fail(root, "", "a scenario file must be a YAML map of sections");
  P.onlyKeys(root, "",
             keysOf({"name", "description", "duration", "seed", "substeps", "trajectory", "robot",
                     "profile", "controller", "metrics", "world", "avoidance"}));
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
  if (root["controller"]) {
    parseController(P, root["controller"], sc, ov.preset);
  } else {
    parseController(P, YAML::Node(YAML::NodeType::Map), sc, ov.preset);
  }
  if (root["metrics"]) {
    P.requireMap(root["metrics"], "metrics");
    P.onlyKeys(root["metrics"], "metrics", tableKeys(MetricsParams::params(), nullptr));
    P.applyTable(root["metrics"], "metrics", MetricsParams::params(), sc.metrics);
  }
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

std::string stem(const std::string& path) {
  std::string base = path.substr(path.find_last_of('/') + 1);
  const auto dot = base.rfind('.');
  return dot == std::string::npos ? base : base.substr(0, dot);
}

std::string dirOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

}  // namespace

const std::vector<ScenarioKey>& scenarioKeys() {
  static const std::vector<ScenarioKey> keys = buildKeys();
  return keys;
}

std::string scenarioFormatMarkdown() {
  std::ostringstream os;
  os << "# Scenario file format\n\n"
     << "Generated by `pioneer_tracking_run --format` from the loader's own key table "
        "(`src/io/scenario_loader.cpp`); a test checks that this file is up to date. SI units "
        "throughout. Unknown keys, wrong types and values out of range are errors: the runner "
        "prints one line `FILE:LINE: KEY: PROBLEM` and exits with status 2.\n\n"
     << "| key | type | default | allowed | unit | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& k : scenarioKeys()) {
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

TrajectoryPtr parseTrajectory(const std::string& yaml_map, const std::string& source,
                              const std::string& base_dir) {
  const Parser P(source, base_dir);
  YAML::Node n;
  try {
    n = YAML::Load(yaml_map);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source, e.mark.line >= 0 ? e.mark.line + 1 : 0, "trajectory",
                        "YAML syntax: " + e.msg);
  }
  Scenario sc;
  try {
    parseTrajectory(P, n, sc);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source, 0, "trajectory", e.msg);
  }
  return sc.trajectory;
}

World loadWorld(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw ScenarioError(path, 0, "", "cannot open the world file");
  std::stringstream buf;
  buf << f.rdbuf();
  const Parser P(path, dirOf(path));
  YAML::Node root;
  try {
    root = YAML::Load(buf.str());
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "YAML syntax: " + e.msg);
  }
  if (!root.IsMap())
    P.fail(root, "", "a world file must be a YAML map (name, description, obstacles)");
  if (root["file"]) P.fail(root["file"], "file", "a world file cannot include another");
  try {
    return parseWorldMap(P, root, "", stem(path));
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", e.msg);
  }
}

Scenario parseScenario(const std::string& yaml, const std::string& source,
                       const std::string& base_dir, const ScenarioOverrides& overrides) {
  const Parser P(source, base_dir);
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source, e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                        "YAML syntax: " + e.msg);
  }
  try {
    return parseRoot(root, P, stem(source), overrides);
  } catch (const ScenarioError&) {
    throw;
  } catch (const InvalidParameter& e) {
    throw ScenarioError(source, 0, "", e.what());
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", e.msg);
  }
}

Scenario parseScenario(const std::string& yaml, const std::string& source,
                       const std::string& base_dir) {
  return parseScenario(yaml, source, base_dir, ScenarioOverrides{});
}

Scenario loadScenario(const std::string& path, const ScenarioOverrides& overrides) {
  std::ifstream f(path);
  if (!f) throw ScenarioError(path, 0, "", "cannot open the scenario file");
  std::stringstream buf;
  buf << f.rdbuf();
  return parseScenario(buf.str(), path, dirOf(path), overrides);
}

Scenario loadScenario(const std::string& path) { return loadScenario(path, ScenarioOverrides{}); }

Scenario loadScenario(const std::string& path, const ScenarioOverrides& overrides,
                      const std::vector<std::string>& sets) {
  if (sets.empty()) return loadScenario(path, overrides);
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ScenarioError(path, 0, "", "cannot open the scenario file");
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "YAML syntax: " + e.msg);
  }
  for (const auto& kv : sets) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw ScenarioError(path, 0, kv, "--set needs KEY=VALUE (KEY dotted, e.g. controller.k_x)");
    }
    const std::string key = kv.substr(0, eq);
    YAML::Node value;
    try {
      value = YAML::Load(kv.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw ScenarioError(path, 0, key, "--set value: YAML syntax: " + e.msg);
    }
    // Walk (and create) the dotted path; yaml-cpp nodes are references into the tree.
    std::vector<YAML::Node> chain{root};
    std::string rest = key;
    while (true) {
      const auto dot = rest.find('.');
      const std::string part = rest.substr(0, dot);
      if (dot == std::string::npos) {
        chain.back()[part] = value;
        break;
      }
      YAML::Node next = chain.back()[part];
      if (!next.IsDefined() || next.IsNull()) {
        chain.back()[part] = YAML::Node(YAML::NodeType::Map);
        next = chain.back()[part];
      } else if (!next.IsMap()) {
        // e.g. controller.theta.theta1 where the file says `theta: nominal`: no key to set.
        const std::string at = key.substr(0, key.size() - rest.size() + part.size());
        throw ScenarioError(path, next.Mark().line >= 0 ? next.Mark().line + 1 : 0, key,
                            "--set: '" + at + "' is not a map in the scenario; set it whole, " +
                                "e.g. --set '" + at + "={...}'");
      }
      chain.push_back(next);
      rest = rest.substr(dot + 1);
    }
  }
  YAML::Emitter out;
  out << root;
  // Line numbers in messages refer to the file with the --set values merged in.
  return parseScenario(out.c_str(), path, dirOf(path), overrides);
}

}  // namespace pioneer_tracking
