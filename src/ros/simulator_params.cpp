// simulator_node's parameter table: reading, checking and the generated config/simulator.yaml.
#include <algorithm>
#include <cctype>
#include <sstream>

#include "pioneer_tracking/ros/param_reader.hpp"
#include "pioneer_tracking/ros/simulator_node.hpp"
#include "pioneer_tracking/sim/profile.hpp"

namespace pioneer_tracking {

namespace {

using Spec = SimulatorParamSpec;
using Kind = SimulatorParamSpec::Kind;
using P = SimulatorNodeParams;

Spec text(std::string name, std::string P::*m, std::string doc, std::string allowed = "",
          std::function<bool(const P&)> fits = nullptr) {
  Spec s;
  s.name = std::move(name);
  s.kind = Kind::kString;
  s.text = m;
  s.doc = std::move(doc);
  s.allowed = std::move(allowed);
  s.fits = std::move(fits);
  return s;
}

Spec number(std::string name, double P::*m, std::string unit, std::string doc,
            std::string allowed = "", std::function<bool(const P&)> fits = nullptr) {
  Spec s;
  s.name = std::move(name);
  s.kind = Kind::kDouble;
  s.number = m;
  s.unit = std::move(unit);
  s.doc = std::move(doc);
  s.allowed = std::move(allowed);
  s.fits = std::move(fits);
  return s;
}

Spec integer(std::string name, int P::*m, std::string doc) {
  Spec s;
  s.name = std::move(name);
  s.kind = Kind::kInt;
  s.integer = m;
  s.doc = std::move(doc);
  return s;
}

Spec list(std::string name, Kind kind, std::vector<std::string> P::*m, std::string doc,
          std::string allowed = "", std::function<bool(const P&)> fits = nullptr) {
  Spec s;
  s.name = std::move(name);
  s.kind = kind;
  s.list = m;
  s.doc = std::move(doc);
  s.allowed = std::move(allowed);
  s.fits = std::move(fits);
  return s;
}

Spec docOnly(std::string name, std::string type_and_default, std::string doc) {
  Spec s;
  s.name = std::move(name);
  s.kind = Kind::kDocOnly;
  s.default_text = std::move(type_and_default);
  s.doc = std::move(doc);
  return s;
}

bool oneOf(const std::string& v, const std::vector<std::string>& choices) {
  return std::find(choices.begin(), choices.end(), v) != choices.end();
}

const std::vector<std::string>& waitTopics() {
  static const std::vector<std::string> t = {"base_pose_ground_truth", "scan", "RosAria/pose",
                                             "collisions", "obstacles"};
  return t;
}

std::string quoted(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "'" : ", '") + s + "'";
  return "[" + out + "]";
}

/// The value of entry `s` in `p` as YAML / log text.
std::string valueText(const Spec& s, const P& p) {
  switch (s.kind) {
    case Kind::kString:
      return (p.*s.text).empty() ? "\"\"" : p.*s.text;
    case Kind::kStrings:
    case Kind::kNames:
      return quoted(p.*s.list);
    case Kind::kDouble:
      return formatValue(p.*s.number);
    case Kind::kInt:
      return std::to_string(p.*s.integer);
    case Kind::kDocOnly:
      break;
  }
  return s.default_text;
}

const char* typeText(Kind k) {
  switch (k) {
    case Kind::kString:
      return "string";
    case Kind::kStrings:
    case Kind::kNames:
      return "list of strings";
    case Kind::kDouble:
      return "double";
    case Kind::kInt:
      return "int";
    case Kind::kDocOnly:
      break;
  }
  return "";
}

std::vector<Spec> makeTable() {
  std::vector<Spec> t;
  t.push_back(text("scenario", &P::scenario,
                   "a scenario file: plant theta, profile, laser, robot behaviour, seed, initial "
                   "state, world (\"\": the built-in defaults, no trajectory)"));
  t.push_back(list("scenario_overrides", Kind::kStrings, &P::scenario_overrides,
                   "KEY=VALUE assignments merged into every scenario file first, as "
                   "pioneer_tracking_run --set does"));
  t.push_back(text("world", &P::world,
                   "a world file (config/worlds/*.yaml): replaces the scenario's world"));
  t.push_back(text("pace", &P::pace,
                   "realtime, factor (x rate_factor), fast (as fast as it can) or lockstep (each "
                   "step waits for every robot's command)",
                   "one of realtime, factor, fast, lockstep", [](const P& p) {
                     return oneOf(p.pace, {"realtime", "factor", "fast", "lockstep"});
                   }));
  t.push_back(number("rate_factor", &P::rate_factor, "", "the speed-up of pace factor", "> 0",
                     [](const P& p) { return p.rate_factor > 0.0; }));
  t.push_back(number("lockstep_timeout", &P::lockstep_timeout, "wall s",
                     "lockstep: how long to wait for the controllers' commands before stepping on",
                     "> 0", [](const P& p) { return p.lockstep_timeout > 0.0; }));
  t.push_back(number("startup_timeout", &P::startup_timeout, "wall s",
                     "lockstep: how long to hold t = 0 for the controllers to connect"));
  t.push_back(number("duration", &P::duration, "s",
                     "sim time to run, then exit (0: forever; -1: the scenario's duration from "
                     "the tracker's trajectory start)",
                     ">= 0, or -1",
                     [](const P& p) { return p.duration >= 0.0 || p.duration == -1.0; }));
  t.push_back(text("profile", &P::profile, "replaces the scenario's realism profile (\"\": keep)",
                   "one of " + joinNames(ProfileParams::names()) + " or empty", [](const P& p) {
                     return p.profile.empty() || oneOf(p.profile, ProfileParams::names());
                   }));
  t.push_back(text("plant", &P::plant, "replaces the scenario's plant theta (\"\": keep)",
                   "one of nominal, laser, loaded or empty", [](const P& p) {
                     return oneOf(p.plant, {"", "nominal", "laser", "loaded"});
                   }));
  t.push_back(text("scenario_preset", &P::scenario_preset,
                   "replaces the scenario's controller.preset (reported in summary.json)",
                   "one of paper, default or empty", [](const P& p) {
                     return oneOf(p.scenario_preset, {"", "paper", "default"});
                   }));
  t.push_back(integer("seed", &P::seed, "replaces the scenario's noise seed when >= 0 (-1: keep)"));
  t.push_back(text("map_frame", &P::map_frame, "the world's frame (no leading /)"));
  t.push_back(text("odom_frame", &P::odom_frame,
                   "the odometry's frame (with robots: prefixed by the robot's namespace)"));
  t.push_back(text("base_frame", &P::base_frame, "the robot's frame (prefixed like odom_frame)"));
  t.push_back(text("laser_frame", &P::laser_frame, "the scans' frame (prefixed like odom_frame)"));
  t.push_back(text("robot_description_param", &P::robot_description_param,
                   "where the URDF is (required: footprint, laser mount and wheels come from "
                   "it; with robots: under each robot's namespace)"));
  t.push_back(text("results_dir", &P::results_dir,
                   "at the end write truth.csv (the runner's log.csv columns, t from the "
                   "tracker's trajectory start) and summary.json there (with robots: one folder "
                   "per robot; \"\": none)"));
  t.push_back(text("trajectory_start_topic", &P::trajectory_start_topic,
                   "where the tracker says when its trajectory started (per robot, under its "
                   "namespace): the results are judged from there"));
  t.push_back(list("robots", Kind::kNames, &P::robots,
                   "robot namespaces, e.g. [robot_0, robot_1]: several robots in one world "
                   "([]: one robot with the names above)",
                   "a list of robot namespaces"));
  t.push_back(list("wait_for", Kind::kNames, &P::wait_for,
                   "lockstep: topics that must have a subscriber for every robot before t = 0",
                   "a list of " + joinNames(waitTopics()), [](const P& p) {
                     for (const auto& w : p.wait_for)
                       if (!oneOf(w, waitTopics())) return false;
                     return true;
                   }));
  t.push_back(docOnly("initial_pose", "[x, y, yaw]",
                      "of base_link in the map frame: replaces the scenario's initial state "
                      "(unset: the scenario's; not with robots)"));
  t.push_back(docOnly("ROBOT/scenario", "FILE",
                      "with robots: each robot's scenario file (required; the first robot's "
                      "gives the world, profile and seed)"));
  t.push_back(docOnly("ROBOT/initial_pose", "[x, y, yaw]",
                      "with robots: each robot's optional initial pose"));
  return t;
}

}  // namespace

bool validRobotName(const std::string& n) {
  if (n.empty() || !std::isalpha(static_cast<unsigned char>(n[0]))) return false;
  for (char c : n) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  }
  return true;
}

const std::vector<SimulatorParamSpec>& simulatorNodeParams() {
  static const std::vector<SimulatorParamSpec> t = makeTable();
  return t;
}

void readSimulatorParams(ParamReader& r, const ros::NodeHandle& pnh, SimulatorNodeParams& p) {
  for (const auto& s : simulatorNodeParams()) {
    switch (s.kind) {
      case Kind::kString:
        r.get(s.name, p.*s.text);
        break;
      case Kind::kStrings:
        r.get(s.name, p.*s.list);
        break;
      case Kind::kDouble:
        r.get(s.name, p.*s.number);
        break;
      case Kind::kInt:
        r.get(s.name, p.*s.integer);
        break;
      case Kind::kNames:
        if (pnh.hasParam(s.name) && !pnh.getParam(s.name, p.*s.list)) {
          r.addError("parameter '" + r.resolved(s.name) + "' must be " + s.allowed);
        }
        break;
      case Kind::kDocOnly:
        break;
    }
  }
}

void checkSimulatorParams(ParamReader& r, const SimulatorNodeParams& p) {
  for (const auto& s : simulatorNodeParams()) {
    if (!s.fits || s.fits(p)) continue;
    const std::string v = s.kind == Kind::kString ? "'" + p.*s.text + "'" : valueText(s, p);
    r.addError("parameter '" + r.resolved(s.name) + "' = " + v + " must be " + s.allowed);
  }
}

std::string simulatorParamsYaml() {
  std::ostringstream os;
  os << "# simulator_node parameters: every one, with its default, allowed values and meaning.\n"
     << "# Generated from the node's parameter table (src/ros/simulator_params.cpp) by\n"
     << "# `rosrun pioneer_tracking simulator_node --print-params`; a test checks that this file "
        "is\n"
     << "# current. It can be loaded into the node's private namespace (rosparam load); the\n"
     << "# commented entries have no default (set them or leave them out).\n\n";
  const SimulatorNodeParams def;
  for (const auto& s : simulatorNodeParams()) {
    os << "# " << s.doc << ". ";
    if (!s.unit.empty()) os << "[" << s.unit << "] ";
    if (s.kind == Kind::kDocOnly) {
      os << "(not set by default)\n# " << s.name << ": " << s.default_text << "\n";
      continue;
    }
    os << "(" << typeText(s.kind) << (s.allowed.empty() ? "" : "; " + s.allowed) << ")\n"
       << s.name << ": " << valueText(s, def) << "\n";
  }
  return os.str();
}

}  // namespace pioneer_tracking
