#include "pioneer_tracking/ros/tracker_params_doc.hpp"

#include <sstream>

#include "pioneer_tracking/core/param_text.hpp"
#include "pioneer_tracking/core/tracker.hpp"
#include "pioneer_tracking/ros/reconfigure.hpp"

namespace pioneer_tracking {

const std::vector<NodeParamDoc>& trackerNodeParams() {
  static const std::vector<NodeParamDoc> p = {
      {"scenario", "string", "\"\"",
       "scenario file: its trajectory and all its controller settings (then the controller/ "
       "keys below are not used)"},
      {"scenario_preset", "string", "\"\"",
       "paper or default: replaces the scenario's controller.preset (the file's explicit "
       "controller keys still apply on top, as with pioneer_tracking_run --preset); \"\" keeps "
       "the file's"},
      {"scenario_overrides", "list", "[]",
       "KEY=VALUE assignments merged into the scenario file first, as pioneer_tracking_run "
       "--set does (e.g. ['avoidance.method=dwa', 'controller.k_x=0.8'])"},
      {"trajectory", "map", "{type: circle}",
       "the trajectory when no scenario is given: the scenario format's trajectory section "
       "(docs/scenario_format.md)"},
      {"controller/preset", "string", "default", "paper or default: the base of controller/*"},
      {"frame", "string", "odom", "frame of the trajectory (odometry is transformed via tf2)"},
      {"base_frame", "string", "base_link", "the robot's frame (its laser transform via tf2)"},
      {"laser_frame", "string", "laser",
       "the scans' frame: until tf2 has its transform, the URDF's laser mount stands in for it"},
      {"timer_rate", "double", "20", "[Hz] the watchdog timer that catches stale odometry"},
      {"pair_wait", "double", "0.1",
       "[wall s] with a source that stamps scan and odometry alike (a simulator), an odometry "
       "whose same-stamp scan has not arrived yet waits this long for it (0: never)"},
      {"robot_description_param", "string", "robot_description",
       "the URDF (footprint for the stop zone); the built-in Pioneer 3-DX when unset"},
      {"calibration", "string", "\"\"",
       "the robot's calibration file (calibrate_node; tracker.launch and robot.launch: "
       "~/.ros/pioneer_tracking/calibration.yaml): when it exists, its theta and latency apply on "
       "top of the scenario's or the parameters' controller values (under the overlay); a file "
       "that cannot be used is refused with one line; \"\": none"},
      {"overlay", "map", "{}",
       "a parameter file loaded under ~overlay/ (tracker.launch overlay:=FILE, e.g. the "
       "theta.yaml of pioneer_tracking_identify): its controller/*, avoidance/* and safety keys "
       "apply last, on top of the scenario's or the parameters' values"},
  };
  return p;
}

namespace {

// The rows of a table as YAML: "# doc. [unit] allowed" above "name: default"; a nested name
// (model/theta1) by its leaf, under the section the caller opened.
template <class T>
void yamlTable(std::ostringstream& os, const ParamTable<T>& table, const T& def,
               const std::string& indent, bool (*skip)(const std::string&)) {
  for (const auto& s : table) {
    if (skip && skip(s.name)) continue;
    const ParamText t = paramText(s, def);
    os << indent << "# " << t.doc << ". " << (t.unit.empty() ? "" : t.unit + " ") << t.allowed
       << "\n";
    const auto slash = t.name.find('/');
    os << indent << (slash == std::string::npos ? t.name : t.name.substr(slash + 1)) << ": "
       << t.value << "\n";
  }
}

bool isModel(const std::string& n) { return n.rfind("model/", 0) == 0; }
bool notModel(const std::string& n) { return !isModel(n); }
bool isNested(const std::string& n) { return n.find('/') != std::string::npos; }

// The live entries of a table as dynamic_reconfigure gen.add() lines.
template <class T>
void cfgLines(std::ostringstream& os, const T& def) {
  const LiveParams<T> live = liveParams(&def);
  for (const std::string& name : live.names) {
    const ParamSpec<T>* s = findParam(live.table, name);
    const ParamText t = paramText(*s, def);
    const double v = s->get(def);
    const std::string described =
        t.doc + (t.unit.empty() ? "" : " " + t.unit) + "; allowed " + t.range;
    if (s->type == ParamType::kBool) {
      os << "gen.add(\"" << t.name << "\", bool_t, 0, \"" << t.doc << "\", "
         << (v != 0.0 ? "True" : "False") << ")\n";
    } else if (s->type == ParamType::kEnum) {
      os << t.name << "_enum = gen.enum([";
      for (std::size_t c = 0; c < s->choices.size(); ++c)
        os << (c ? ",\n    " : "") << "gen.const(\"" << s->choices[c] << "\", int_t, " << c
           << ", \"" << s->choices[c] << "\")";
      os << "], \"" << t.name << "\")\n"
         << "gen.add(\"" << t.name << "\", int_t, 0, \"" << t.doc << "\", " << static_cast<int>(v)
         << ", 0, " << s->choices.size() - 1 << ", edit_method=" << t.name << "_enum)\n";
    } else if (s->type == ParamType::kInt) {
      os << "gen.add(\"" << t.name << "\", int_t, 0, \"" << described << "\", "
         << static_cast<int>(v) << ", " << static_cast<int>(s->range.lo) << ", "
         << static_cast<int>(s->range.hi) << ")\n";
    } else {
      os << "gen.add(\"" << t.name << "\", double_t, 0, \"" << described << "\", " << t.value
         << ", " << formatValue(s->range.lo) << ", " << formatValue(s->range.hi) << ")\n";
    }
  }
}

}  // namespace

std::string dynamicReconfigureCfg(const std::string& which) {
  std::ostringstream body;
  if (which == "Controller") {
    cfgLines(body, ControllerParams::defaults());
  } else if (which == "Avoidance") {
    cfgLines(body, ForceFieldParams{});
  } else {
    cfgLines(body, TrackerParams{});
  }
  const bool ints = body.str().find("int_t") != std::string::npos;  // an enum among them
  std::ostringstream os;
  os << "#!/usr/bin/python3\n"
     << "# dynamic_reconfigure for tracker_node: generated from the core's parameter tables by\n"
     << "# `tracker_node --print-cfg " << which << "`; a test checks that this file is current.\n"
     << "# Same names, defaults and ranges as config/tracker.yaml. An open bound such as k_x < 1\n"
     << "# cannot be written here: the node validates every update and refuses invalid ones.\n"
     << "PACKAGE = \"pioneer_tracking\"\n"
     << "from dynamic_reconfigure.parameter_generator_catkin import ParameterGenerator, bool_t, "
        "double_t"
     << (ints ? ", int_t" : "") << "\n\ngen = ParameterGenerator()\n"
     << body.str();
  os << "exit(gen.generate(PACKAGE, \"tracker_node\", \"" << which << "\"))\n";
  return os.str();
}

std::string trackerParamsYaml() {
  std::ostringstream os;
  os << "# tracker_node / TrackerNodelet parameters: every one, with its default, range and "
        "meaning.\n"
     << "# Generated from the core's parameter tables (TrackerParams, ControllerParams,\n"
     << "# ForceFieldParams) by\n"
     << "# `rosrun pioneer_tracking tracker_node --print-params`; a test checks that this file is\n"
     << "# current. Load it into the node's private namespace (launch/tracker.launch does).\n\n";
  for (const auto& p : trackerNodeParams()) {
    if (p.name.find('/') != std::string::npos || p.type == "map") continue;
    os << "# " << p.doc << ". (" << p.type << ")\n" << p.name << ": " << p.def << "\n";
  }
  os << "# the trajectory when no scenario is given (docs/scenario_format.md, `trajectory`)\n"
     << "trajectory: {type: circle, radius: 0.6, angular_rate: 0.6667157742618339, duration: "
        "28.272251308900522}\n\n";
  yamlTable(os, TrackerParams::params(), TrackerParams{}, "", nullptr);
  os << "\ncontroller:\n  # paper or default: the base values the keys below override. (string)\n"
     << "  preset: default\n";
  yamlTable(os, ControllerParams::params(), ControllerParams::defaults(), "  ", isModel);
  os << "  model:\n";
  yamlTable(os, ControllerParams::params(), ControllerParams::defaults(), "    ", notModel);
  os << "\n# the modified force field (Section 4; the scenario's avoidance section when a scenario "
        "is given)\navoidance:\n";
  yamlTable(os, ForceFieldParams::params(), ForceFieldParams{}, "  ", isNested);
  os << "  obstacles:\n";
  yamlTable(os, ObstacleParams::params(), ObstacleParams{}, "    ", nullptr);
  os << "  # which clusters move, and how fast (eq. 20)\n  tracking:\n";
  yamlTable(os, TrackingParams::params(), TrackingParams{}, "    ", nullptr);
  os << "  # method potential_field: Khatib (1986)\n  potential_field:\n";
  yamlTable(os, PotentialFieldParams::params(), PotentialFieldParams{}, "    ", nullptr);
  os << "  # method dwa: the dynamic window approach (Fox, Burgard, Thrun 1997)\n  dwa:\n";
  yamlTable(os, DwaParams::params(), DwaParams{}, "    ", nullptr);
  return os.str();
}

}  // namespace pioneer_tracking
