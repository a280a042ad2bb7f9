#include "pioneer_tracking/ros/tracker.hpp"

#include <dynamic_reconfigure/Config.h>
#include <geometry_msgs/Twist.h>
#include <std_msgs/Time.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "pioneer_tracking/TrackerStatus.h"
#include "pioneer_tracking/io/calibration_file.hpp"
#include "pioneer_tracking/io/robot_description.hpp"
#include "pioneer_tracking/io/scenario_loader.hpp"
#include "pioneer_tracking/ros/conversions.hpp"
#include "pioneer_tracking/ros/param_reader.hpp"
#include "pioneer_tracking/ros/visualization.hpp"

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

template <class T>
void yamlTable(std::ostringstream& os, const ParamTable<T>& table, const T& def,
               const std::string& indent, bool (*skip)(const std::string&)) {
  for (const auto& s : table) {
    if (skip && skip(s.name)) continue;
    const double v = s.get(def);
    std::string kind = "range " + s.range.str(), text = formatValue(v);
    if (s.type == ParamType::kBool) {
      kind = "bool";
      text = v != 0.0 ? "true" : "false";
    } else if (s.type == ParamType::kEnum) {
      kind = "one of " + joinChoices(s.choices);
      text = enumName(s, v);
    }
    os << indent << "# " << s.doc << ". " << (s.unit.empty() ? "" : "[" + s.unit + "] ") << kind
       << "\n";
    std::string name = s.name;
    std::string ind = indent;
    const auto slash = name.find('/');
    if (slash != std::string::npos) name = name.substr(slash + 1);  // model/a -> under model:
    os << ind << name << ": " << text << "\n";
  }
}

bool isModel(const std::string& n) { return n.rfind("model/", 0) == 0; }
bool notModel(const std::string& n) { return !isModel(n); }
bool isNested(const std::string& n) { return n.find('/') != std::string::npos; }

// A ROS parameter value as YAML flow text (for the trajectory section).
std::string toYaml(const XmlRpc::XmlRpcValue& v) {
  std::ostringstream os;
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      os << (static_cast<bool>(const_cast<XmlRpc::XmlRpcValue&>(v)) ? "true" : "false");
      break;
    case XmlRpc::XmlRpcValue::TypeInt:
      os << static_cast<int>(const_cast<XmlRpc::XmlRpcValue&>(v));
      break;
    case XmlRpc::XmlRpcValue::TypeDouble:
      os << formatValue(static_cast<double>(const_cast<XmlRpc::XmlRpcValue&>(v)));
      break;
    case XmlRpc::XmlRpcValue::TypeString:
      os << "\"" << static_cast<std::string>(const_cast<XmlRpc::XmlRpcValue&>(v)) << "\"";
      break;
    case XmlRpc::XmlRpcValue::TypeArray: {
      os << "[";
      for (int i = 0; i < v.size(); ++i) os << (i ? ", " : "") << toYaml(v[i]);
      os << "]";
      break;
    }
    case XmlRpc::XmlRpcValue::TypeStruct: {
      os << "{";
      bool first = true;
      for (auto it = v.begin(); it != v.end(); ++it) {
        os << (first ? "" : ", ") << it->first << ": " << toYaml(it->second);
        first = false;
      }
      os << "}";
      break;
    }
    default:
      os << "null";
  }
  return os.str();
}

}  // namespace

namespace {
// The parameters tunable live (dynamic_reconfigure), by table: the gains and limits a user tunes
// on the robot, and the safety distances and ramps. Names, defaults and ranges are the tables'.
const char* const kLiveController[] = {"method",
                                       "k_x",
                                       "k_y",
                                       "k_psi",
                                       "k_u",
                                       "k_omega",
                                       "u_max",
                                       "omega_max",
                                       "allow_reverse",
                                       "kanayama_k_x",
                                       "kanayama_k_y",
                                       "kanayama_k_theta",
                                       "pursuit_lookahead",
                                       "pursuit_k_v",
                                       "nmpc_horizon",
                                       "nmpc_rate_weight",
                                       "nmpc_terminal_weight",
                                       "nmpc_max_iterations",
                                       "nmpc_time_budget"};
const char* const kLiveSafety[] = {"stop_distance", "stop_margin",  "decel_linear",
                                   "decel_angular", "odom_timeout", "scan_timeout"};
const char* const kLiveAvoidance[] = {"enabled", "d",         "D",      "c_f",    "rho",
                                      "sigma",   "alpha_max", "escape", "t_look", "guard_band"};

template <class T>
void cfgLines(std::ostringstream& os, const ParamTable<T>& table, const T& def,
              const char* const* names, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    const ParamSpec<T>* s = findParam(table, names[i]);
    const double v = s->get(def);
    if (s->type == ParamType::kBool) {
      os << "gen.add(\"" << s->name << "\", bool_t, 0, \"" << s->doc << "\", "
         << (v != 0.0 ? "True" : "False") << ")\n";
    } else if (s->type == ParamType::kEnum) {
      os << s->name << "_enum = gen.enum([";
      for (std::size_t c = 0; c < s->choices.size(); ++c)
        os << (c ? ",\n    " : "") << "gen.const(\"" << s->choices[c] << "\", int_t, " << c
           << ", \"" << s->choices[c] << "\")";
      os << "], \"" << s->name << "\")\n"
         << "gen.add(\"" << s->name << "\", int_t, 0, \"" << s->doc << "\", " << static_cast<int>(v)
         << ", 0, " << s->choices.size() - 1 << ", edit_method=" << s->name << "_enum)\n";
    } else if (s->type == ParamType::kInt) {
      os << "gen.add(\"" << s->name << "\", int_t, 0, \"" << s->doc
         << (s->unit.empty() ? "" : " [" + s->unit + "]") << "; allowed " << s->range.str()
         << "\", " << static_cast<int>(v) << ", " << static_cast<int>(s->range.lo) << ", "
         << static_cast<int>(s->range.hi) << ")\n";
    } else {
      os << "gen.add(\"" << s->name << "\", double_t, 0, \"" << s->doc
         << (s->unit.empty() ? "" : " [" + s->unit + "]") << "; allowed " << s->range.str()
         << "\", " << formatValue(v) << ", " << formatValue(s->range.lo) << ", "
         << formatValue(s->range.hi) << ")\n";
    }
  }
}
}  // namespace

std::string dynamicReconfigureCfg(const std::string& which) {
  std::ostringstream body;
  if (which == "Controller") {
    cfgLines(body, ControllerParams::params(), ControllerParams::defaults(), kLiveController,
             sizeof(kLiveController) / sizeof(kLiveController[0]));
  } else if (which == "Avoidance") {
    cfgLines(body, ForceFieldParams::params(), ForceFieldParams{}, kLiveAvoidance,
             sizeof(kLiveAvoidance) / sizeof(kLiveAvoidance[0]));
  } else {
    cfgLines(body, TrackerParams::params(), TrackerParams{}, kLiveSafety,
             sizeof(kLiveSafety) / sizeof(kLiveSafety[0]));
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
  os << "  # method potential_field: Khatib (1986)\n  potential_field:\n";
  yamlTable(os, PotentialFieldParams::params(), PotentialFieldParams{}, "    ", nullptr);
  os << "  # method dwa: the dynamic window approach (Fox, Burgard, Thrun 1997)\n  dwa:\n";
  yamlTable(os, DwaParams::params(), DwaParams{}, "    ", nullptr);
  return os.str();
}

namespace {
// The live-tunable subset, between the core's parameter structs and dynamic_reconfigure's: by the
// names of the live lists above, through the table (the .cfg files are generated from the same
// table and lists, so every name is in both).
template <class P>
struct Live {
  const ParamTable<P>& table;
  const char* const* names;
  std::size_t n;
};
Live<ControllerParams> live(const ControllerParams*) {
  return {ControllerParams::params(), kLiveController,
          sizeof(kLiveController) / sizeof(kLiveController[0])};
}
Live<TrackerParams> live(const TrackerParams*) {
  return {TrackerParams::params(), kLiveSafety, sizeof(kLiveSafety) / sizeof(kLiveSafety[0])};
}
Live<ForceFieldParams> live(const ForceFieldParams*) {
  return {ForceFieldParams::params(), kLiveAvoidance,
          sizeof(kLiveAvoidance) / sizeof(kLiveAvoidance[0])};
}

template <class Cfg, class P>
Cfg toConfig(const P& p) {
  const Live<P> l = live(&p);
  dynamic_reconfigure::Config msg;
  for (std::size_t i = 0; i < l.n; ++i) {
    const ParamSpec<P>* s = findParam(l.table, l.names[i]);
    if (s->type == ParamType::kBool) {
      dynamic_reconfigure::BoolParameter b;
      b.name = s->name;
      b.value = s->get(p) != 0.0;
      msg.bools.push_back(b);
    } else if (s->type == ParamType::kEnum || s->type == ParamType::kInt) {
      dynamic_reconfigure::IntParameter n;
      n.name = s->name;
      n.value = static_cast<int>(s->get(p));
      msg.ints.push_back(n);
    } else {
      dynamic_reconfigure::DoubleParameter d;
      d.name = s->name;
      d.value = s->get(p);
      msg.doubles.push_back(d);
    }
  }
  Cfg cfg = Cfg::__getDefault__();
  cfg.__fromMessage__(msg);
  return cfg;
}

template <class Cfg, class P>
P applied(const Cfg& cfg, P p) {
  const Live<P> l = live(&p);
  dynamic_reconfigure::Config msg;
  cfg.__toMessage__(msg);
  for (const auto& b : msg.bools)
    if (const ParamSpec<P>* s = findParam(l.table, b.name)) s->set(p, b.value ? 1.0 : 0.0);
  for (const auto& d : msg.doubles)
    if (const ParamSpec<P>* s = findParam(l.table, d.name)) s->set(p, d.value);
  for (const auto& i : msg.ints)
    if (const ParamSpec<P>* s = findParam(l.table, i.name)) s->set(p, i.value);
  return p;
}
}  // namespace

bool Tracker::init(ros::NodeHandle nh, ros::NodeHandle pnh) {
  nh_ = nh;
  pnh_ = pnh;
  ParamReader r(pnh_);
  std::string scenario_file, preset = "default", description_param = "robot_description",
                             scenario_preset;
  r.get("scenario", scenario_file);
  r.get("scenario_preset", scenario_preset);
  std::vector<std::string> overrides;
  r.get("scenario_overrides", overrides);
  if (!overrides.empty() && scenario_file.empty()) {
    r.addError("parameter '" + r.resolved("scenario_overrides") + "' needs '" +
               r.resolved("scenario") + "' (it changes a scenario file)");
  }
  r.get("controller/preset", preset);
  r.get("frame", frame_);
  r.get("base_frame", base_frame_);
  r.get("laser_frame", urdf_laser_frame_);
  r.get("timer_rate", timer_rate_);
  r.get("pair_wait", pair_wait_);
  r.get("robot_description_param", description_param);
  std::string calibration_file;
  r.get("calibration", calibration_file);
  if (!(pair_wait_ >= 0.0) || !(pair_wait_ <= 1.0)) {
    r.addError("parameter '" + r.resolved("pair_wait") + "' = " + formatValue(pair_wait_) +
               " must be in [0, 1] (wall seconds)");
  }
  if (!(timer_rate_ > 0.0) || !std::isfinite(timer_rate_)) {
    r.addError("parameter '" + r.resolved("timer_rate") + "' = " + formatValue(timer_rate_) +
               " must be > 0");
  }
  if (preset != "paper" && preset != "default") {
    r.addError("parameter '" + r.resolved("controller/preset") + "' = '" + preset +
               "' must be paper or default");
  }
  if (!scenario_preset.empty() && scenario_preset != "paper" && scenario_preset != "default") {
    r.addError("parameter '" + r.resolved("scenario_preset") + "' = '" + scenario_preset +
               "' must be paper, default or empty (the file's)");
    scenario_preset.clear();
  }
  if (!scenario_preset.empty() && scenario_file.empty()) {
    r.addError("parameter '" + r.resolved("scenario_preset") + "' needs '" +
               r.resolved("scenario") + "' (without a scenario, set ~controller/preset)");
  }
  // A relative scenario path: nodes run in ROS_HOME (~/.ros), not where roslaunch was started.
  std::string scenario_note;
  if (!scenario_file.empty()) scenario_file = resolveUserPath(scenario_file, scenario_note);
  ControllerParams cp =
      preset == "paper" ? ControllerParams::paperPreset() : ControllerParams::defaults();
  TrajectoryPtr traj;
  ForceFieldParams scenario_avoidance;
  bool scenario_controller = false;
  try {
    if (!scenario_file.empty()) {
      ScenarioOverrides ov;
      ov.preset = scenario_preset;
      const Scenario sc = loadScenario(scenario_file, ov, overrides);
      preset = sc.preset;  // the preset in force (the file's or ~scenario_preset)
      cp = sc.controller;
      scenario_avoidance = sc.avoidance;
      traj = sc.trajectory;
      scenario_controller = true;
    } else if (pnh_.hasParam("trajectory")) {
      XmlRpc::XmlRpcValue v;
      pnh_.getParam("trajectory", v);
      if (v.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
        r.addError("parameter '" + r.resolved("trajectory") + "' must be a map (type: ...)");
      } else {
        traj = parseTrajectory(toYaml(v), r.resolved("trajectory"), ".");
      }
    } else {
      traj = makeCircle(CircleSpec{});
    }
  } catch (const ScenarioError& e) {
    // Which parameter led there, then the file's own FILE:LINE: KEY: PROBLEM.
    r.addError(scenario_file.empty()
                   ? std::string(e.what())
                   : "parameter '" + r.resolved("scenario") + "': " + e.what() + scenario_note);
  } catch (const InvalidParameter& e) {
    r.addError(e.what());
  }
  const bool overlay = pnh_.hasParam("overlay");
  if (scenario_controller) {
    ROS_INFO(
        "tracker: controller settings from the scenario (the ~controller/* parameters are "
        "not used%s)",
        overlay ? "; the ~overlay/ keys apply on top" : "");
  } else {
    r.getTable("controller/", ControllerParams::params(), cp);
  }
  TrackerParams tp;
  r.getTable("", TrackerParams::params(), tp);
  ForceFieldParams ap;
  if (scenario_controller) {
    ap = scenario_avoidance;  // the scenario's avoidance section, like its controller
  } else {
    r.getTable("avoidance/", ForceFieldParams::params(), ap);
  }
  // The robot's calibration (calibrate_node) next, whichever way the trajectory was given: its θ
  // and latency (the Smith predictor's, and estimate_latency's initial value). A missing file is
  // no error; one that cannot be used is (one line, and the tracker does not start).
  std::string calibration_note;
  bool calibrated = false;
  if (!calibration_file.empty()) {
    calibration_file = expandHome(calibration_file);
    if (!std::ifstream(calibration_file).good()) {
      calibration_note =
          "no calibration file at " + calibration_file + ": theta and latency as configured";
    } else {
      try {
        const CalibrationFile cal = loadCalibrationFile(calibration_file);
        const bool kanayama =
            cp.method == TrackingMethod::kKanayama || cp.method == TrackingMethod::kKanayamaDynamic;
        if (cp.method == TrackingMethod::kLinearAlgebra || kanayama) {
          cal.applyTo(cp);
        } else {
          cp.model.theta = cal.theta;  // (the latency is compensated by the other laws only)
        }
        calibrated = true;
        calibration_note = "calibration from " + calibration_file + ": " + cal.describe() +
                           (cal.written.empty() ? "" : ", written " + cal.written) +
                           (cp.latency == cal.latency ? "" : " (latency not used by this method)");
      } catch (const CalibrationFileError& e) {
        r.addError("parameter '" + r.resolved("calibration") + "': " + e.what() +
                   " (calibrate again, delete the file, or start with calibration:=\"\")");
      }
    }
  }
  // The overlay last, whichever way the trajectory was given (an identified theta must reach the
  // law with a scenario file too): only the keys it sets.
  if (overlay) {
    r.getTable("overlay/controller/", ControllerParams::params(), cp, /*only_set=*/true);
    r.getTable("overlay/avoidance/", ForceFieldParams::params(), ap, /*only_set=*/true);
    r.getTable("overlay/", TrackerParams::params(), tp, /*only_set=*/true);
  }
  RobotGeometry geometry;
  std::string urdf;
  if (nh_.getParam(description_param, urdf)) {
    try {
      geometry = parseRobotGeometry(urdf, nh_.resolveName(description_param));
      have_urdf_ = true;
      urdf_laser_mount_ = geometry.laser_mount;
    } catch (const RobotDescriptionError& e) {
      r.addError(e.what());
    }
  }
  // Rules across parameters (e.g. avoidance d < D), with the names resolved like the others — only
  // when each value was fine on its own (else validate() would repeat those errors).
  if (r.ok()) {
    auto crossChecks = [&](const std::string& prefix, ParamErrors errors) {
      for (ParamError& e : errors) {
        e.name = r.resolved(prefix + e.name);
        r.addError(e.message());
      }
    };
    if (!scenario_controller || overlay) {
      const std::string base = scenario_controller ? "overlay/" : "";
      crossChecks(base + "controller/", cp.validate());
      crossChecks(base + "avoidance/", ap.validate());
    }
    crossChecks("", tp.validate());
  }
  if (r.ok()) {
    try {
      core_ = std::make_unique<TrackerCore>(cp, tp, traj, geometry, ap);
    } catch (const InvalidParameter& e) {
      r.addError(e.what());
    }
  }
  if (!r.ok()) {
    for (const auto& e : r.errors()) ROS_FATAL("tracker: %s", e.c_str());
    return false;
  }
  preset_ = preset;
  scenario_ = scenario_file;
  calibration_ = calibration_note;
  const Theta& th = cp.model.theta;
  ROS_INFO(
      "tracker: %s, preset %s (%s), reverse %s, frame %s; force field %s (d %g m, D %g m, c_f %g, "
      "rho %g, sigma %g); theta %.4g %.4g %.4g %.4g %.4g %.4g%s",
      traj->describe().c_str(), preset.c_str(),
      scenario_controller ? (scenario_preset.empty() ? "the scenario's" : "~scenario_preset")
                          : "~controller/preset",
      cp.allow_reverse ? "allowed" : "never", frame_.c_str(), ap.enabled ? "on" : "off", ap.d, ap.D,
      ap.c_f, ap.rho, ap.sigma, th.theta1, th.theta2, th.theta3, th.theta4, th.theta5, th.theta6,
      overlay && pnh_.hasParam("overlay/controller/model") ? " (the overlay's)"
      : calibrated                                         ? " (the calibration's)"
                                                           : "");
  if (!calibration_note.empty()) ROS_INFO("tracker: %s", calibration_note.c_str());
  for (const auto& e : r.effective()) ROS_INFO("tracker: %s", e.c_str());

  tf_buffer_ = std::make_unique<tf2_ros::Buffer>();
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh_);
  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("RosAria/cmd_vel", 10);
  // One status per control step; a lockstep simulation runs ~100x real time, and a recorder or a
  // test must not lose steps: a queue of 1000 (about 0.3 MB) holds 1 s of them.
  status_pub_ = pnh_.advertise<pioneer_tracking::TrackerStatus>("status", 1000);
  // When the trajectory's clock started (latched): a simulator judges the run against the same
  // t = 0 as the tracker (its results follow the tracker's start, in every pace).
  start_pub_ = pnh_.advertise<std_msgs::Time>("trajectory_start", 1, /*latch=*/true);
  // A viewer that connects late (RViz after a fast lockstep run) gets the markers of the last
  // step at once: nothing else would draw them once the run has ended.
  markers_pub_ = pnh_.advertise<visualization_msgs::MarkerArray>(
      "markers", 1,
      [this](const ros::SingleSubscriberPublisher& sub) {
        try {
          std::lock_guard<std::mutex> lock(mutex_);
          if (have_last_step_) sub.publish(markers_->build(*core_, last_step_));
        } catch (const std::exception& e) {
          ROS_ERROR_THROTTLE(5.0, "tracker: markers for a new viewer failed: %s", e.what());
        }
      },
      ros::SubscriberStatusCallback());
  markers_ = std::make_unique<TrackerMarkers>(frame_);
  // Everything the callbacks use exists before the first subscription or timer: in a nodelet
  // manager the callbacks run on other threads while this init() is still going on (the watchdog
  // timer once reached a diagnostics updater not yet made and crashed the manager).
  diag_ = std::make_unique<diagnostic_updater::Updater>(nh_, pnh_);
  diag_->setHardwareID("pioneer_tracking");
  diag_->add("tracker", this, &Tracker::diagnose);
  if (pair_wait_ > 0.0) {
    pair_timer_ = nh_.createWallTimer(ros::WallDuration(pair_wait_), &Tracker::onPairTimeout, this,
                                      /*oneshot=*/true, /*autostart=*/false);
  }
  const ros::TransportHints hints = ros::TransportHints().tcpNoDelay();
  scan_sub_ = nh_.subscribe("scan", 10, &Tracker::onScan, this, hints);
  odom_sub_ = nh_.subscribe("RosAria/pose", 10, &Tracker::onOdometry, this, hints);
  start_srv_ = pnh_.advertiseService("start", &Tracker::onStart, this);
  stop_srv_ = pnh_.advertiseService("stop", &Tracker::onStop, this);
  timer_ = nh_.createTimer(ros::Duration(1.0 / timer_rate_), &Tracker::onTimer, this);
  // Before the start, what is missing is reported every wall second (diagnostics) and every 5 s
  // (log), also when sim time stands still (no simulator yet): never a silent wait.
  init_wall_ = ros::WallTime::now();
  wait_timer_ = nh_.createWallTimer(ros::WallDuration(1.0), &Tracker::onWaitTimer, this);
  // Live tuning: the servers start from the effective values (which may come from a scenario),
  // then every update is validated by the core and refused when invalid.
  controller_server_ =
      std::make_unique<dynamic_reconfigure::Server<pioneer_tracking::ControllerConfig>>(
          mutex_dr_, ros::NodeHandle(pnh_, "controller"));
  safety_server_ = std::make_unique<dynamic_reconfigure::Server<pioneer_tracking::SafetyConfig>>(
      mutex_dr_, pnh_);
  avoidance_server_ =
      std::make_unique<dynamic_reconfigure::Server<pioneer_tracking::AvoidanceConfig>>(
          mutex_dr_, ros::NodeHandle(pnh_, "avoidance"));
  avoidance_server_->updateConfig(
      toConfig<pioneer_tracking::AvoidanceConfig>(core_->avoidanceParams()));
  avoidance_server_->setCallback(
      [this](pioneer_tracking::AvoidanceConfig& cfg, uint32_t) { onAvoidanceConfig(cfg); });
  controller_server_->updateConfig(
      toConfig<pioneer_tracking::ControllerConfig>(core_->controllerParams()));
  safety_server_->updateConfig(toConfig<pioneer_tracking::SafetyConfig>(core_->params()));
  controller_server_->setCallback(
      [this](pioneer_tracking::ControllerConfig& cfg, uint32_t) { onControllerConfig(cfg); });
  safety_server_->setCallback(
      [this](pioneer_tracking::SafetyConfig& cfg, uint32_t) { onSafetyConfig(cfg); });
  ok_ = true;
  return true;
}

Tracker::~Tracker() {
  if (ok_ && ros::ok()) publishZero();
}

void Tracker::publishZero() {
  if (cmd_pub_) cmd_pub_.publish(toTwist(Command{}));
}

void Tracker::onOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
  try {
    std::lock_guard<std::mutex> lock(mutex_);
    ++odom_received_;
    last_odom_wall_ = ros::WallTime::now().toSec();
    // Before the first scan the robot cannot start (blind). The first odometry is held until a
    // scan of at least its instant arrives (odometry and scan of one instant travel on two
    // connections; whichever comes first, the first step then sees both) — or replaced by newer
    // odometry. Only before the start: afterwards every odometry is answered at once.
    if (core_->params().require_scan && !core_->haveScan() &&
        core_->mode() == TrackerMode::kWaiting) {
      held_odom_ = msg;
      return;
    }
    // Afterwards, with a source that stamps scans and odometry alike (the simulator: the last
    // kPairEvidence odometry messages each found their scan of the same stamp), an odometry whose
    // scan has not arrived yet waits for it (at most ~pair_wait), so the step sees the obstacles
    // of its own instant, as the headless runner does. A real robot's stamps never coincide: no
    // wait there.
    if (held_odom_) handleOdometry(releaseHeld());
    if (pair_timer_.isValid() && paired_ >= kPairEvidence &&
        core_->lastScanStamp() < msg->header.stamp.toSec() - 1e-9) {
      held_odom_ = msg;
      pair_timer_.stop();
      pair_timer_.start();
      return;
    }
    handleOdometry(msg);
  } catch (const std::exception& e) {  // never out of a callback; send zero instead
    ROS_ERROR_THROTTLE(5.0, "tracker: odometry callback failed: %s", e.what());
    publishZero();
  }
}

nav_msgs::Odometry::ConstPtr Tracker::releaseHeld() {
  nav_msgs::Odometry::ConstPtr m = held_odom_;
  held_odom_.reset();
  if (pair_timer_.isValid()) pair_timer_.stop();
  return m;
}

void Tracker::onPairTimeout(const ros::WallTimerEvent&) {
  try {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!held_odom_ || core_->mode() == TrackerMode::kWaiting) return;
    paired_ = 0;  // the scan did not come: stop waiting for pairs until they match again
    ++pair_timeouts_;
    handleOdometry(releaseHeld());
  } catch (const std::exception& e) {
    ROS_ERROR_THROTTLE(5.0, "tracker: pairing timer failed: %s", e.what());
    publishZero();
  }
}

void Tracker::handleOdometry(const nav_msgs::Odometry::ConstPtr& msg) {
  {
    ++odom_count_;
    const double st = msg->header.stamp.toSec();
    if (core_->haveScan() && std::abs(core_->lastScanStamp() - st) < 1e-9)
      paired_ = std::min(paired_ + 1, kPairEvidence);
    OdometryInput in = toOdometryInput(*msg);
    if (frame_ != msg->header.frame_id && std::isfinite(in.stamp)) {
      // The trajectory lives in another frame: move the base pose there (tf2, latest transform).
      try {
        const geometry_msgs::TransformStamped t =
            tf_buffer_->lookupTransform(frame_, msg->header.frame_id, ros::Time(0));
        tf2::Quaternion q(t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z,
                          t.transform.rotation.w);
        const Pose2 T{t.transform.translation.x, t.transform.translation.y, tf2::getYaw(q)};
        const Pose2 base{in.x, in.y, yawOf(msg->pose.pose.orientation)};
        const Pose2 b = T.compose(base);
        in.x = b.x;
        in.y = b.y;
        in.qx = in.qy = 0.0;
        in.qz = std::sin(0.5 * b.yaw);
        in.qw = std::cos(0.5 * b.yaw);
      } catch (const tf2::TransformException& e) {
        ROS_WARN_THROTTLE(5.0, "tracker: no transform %s <- %s: %s", frame_.c_str(),
                          msg->header.frame_id.c_str(), e.what());
        in.x = NAN;  // rejected as non-finite: a safe command goes out
      }
    }
    if (std::isfinite(in.stamp)) {
      if (last_odom_stamp_ >= 0.0) {
        last_jitter_ = std::abs((in.stamp - last_odom_stamp_) - core_->controllerParams().period);
        max_jitter_ = std::max(max_jitter_, last_jitter_);
      }
      last_odom_stamp_ = in.stamp;
    }
    const TrackerStep s = core_->onOdometry(in);
    if (s.rejected != Reject::kNone) {
      ROS_WARN_THROTTLE(5.0, "tracker: rejected odometry (%s); %zu rejected so far",
                        toString(s.rejected), core_->rejectedOdometry().total());
    }
    publish(s);
  }
}

void Tracker::onScan(const sensor_msgs::LaserScan::ConstPtr& msg) {
  try {
    std::lock_guard<std::mutex> lock(mutex_);
    ++scan_count_;
    last_scan_wall_ = ros::WallTime::now().toSec();
    ScanInput in = toScanInput(*msg);
    Pose2 mount;
    try {
      const geometry_msgs::TransformStamped t =
          tf_buffer_->lookupTransform(base_frame_, msg->header.frame_id, ros::Time(0));
      tf2::Quaternion q(t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z,
                        t.transform.rotation.w);
      mount = Pose2{t.transform.translation.x, t.transform.translation.y, tf2::getYaw(q)};
    } catch (const tf2::TransformException& e) {
      if (have_urdf_ && msg->header.frame_id == urdf_laser_frame_) {
        // Until tf2 has the static transform (robot_state_publisher starts alongside), the same
        // transform straight from the URDF it publishes: no start-up race.
        mount = urdf_laser_mount_;
      } else {
        // Counted as what it is (unknown_frame), with the likely cause: no URDF, or another frame.
        core_->rejectScan(Reject::kUnknownFrame);
        const std::string hint =
            !have_urdf_ ? "no robot_description was set when the tracker started: start "
                          "robot_state_publisher with the URDF (robot.launch does), or publish "
                          "the laser's transform"
            : msg->header.frame_id != urdf_laser_frame_
                ? "the URDF's laser frame is '" + urdf_laser_frame_ +
                      "': set the driver's frame_id (robot.launch laser_frame:=) or ~laser_frame"
                : std::string("waiting for tf");
        ROS_WARN_THROTTLE(5.0,
                          "tracker: rejected scan (unknown_frame): on %s in frame '%s', no "
                          "transform to '%s' (%s): %s",
                          scan_sub_.getTopic().c_str(), msg->header.frame_id.c_str(),
                          base_frame_.c_str(), hint.c_str(), e.what());
        return;
      }
    }
    const Reject r = core_->onScan(in, mount);
    if (r != Reject::kNone) {
      ROS_WARN_THROTTLE(5.0, "tracker: rejected scan (%s)", toString(r));
    }
    // Evidence of a source that stamps scans and odometry alike, in either arrival order.
    if (r == Reject::kNone && last_odom_stamp_ >= 0.0 &&
        std::abs(in.stamp - last_odom_stamp_) < 1e-9)
      paired_ = std::min(paired_ + 1, kPairEvidence);
    // The held odometry waited for this scan (the first one, or its same-stamp pair).
    if (held_odom_ && core_->haveScan() &&
        (core_->mode() == TrackerMode::kWaiting ||
         core_->lastScanStamp() >= held_odom_->header.stamp.toSec() - 1e-9)) {
      handleOdometry(releaseHeld());
    }
  } catch (const std::exception& e) {
    ROS_ERROR_THROTTLE(5.0, "tracker: scan callback failed: %s", e.what());
  }
}

void Tracker::onTimer(const ros::TimerEvent&) {
  try {
    std::lock_guard<std::mutex> lock(mutex_);
    // One command per timer period at most: when an odometry was just answered (e.g. a rejected
    // one, with a decelerating command), the watchdog adds nothing. Two commands for one instant
    // were two answers to one observation — a lockstep simulator stepped twice and ran ahead.
    const double now = ros::Time::now().toSec();
    const bool just_sent = last_publish_ >= 0.0 && now >= last_publish_ &&
                           now - last_publish_ < 1.0 / timer_rate_ - 1e-9;
    if (!just_sent) {
      const TrackerStep s = core_->onTimer(now);
      if (s.publish) publish(s);
    }
    diag_->update();
  } catch (const std::exception& e) {
    ROS_ERROR_THROTTLE(5.0, "tracker: timer failed: %s", e.what());
    publishZero();
  }
}

bool Tracker::onStart(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  std::lock_guard<std::mutex> lock(mutex_);
  core_->start();
  start_called_ = true;
  ROS_INFO("tracker: start requested: the trajectory starts at the next valid odometry");
  return true;
}

bool Tracker::onStop(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  std::lock_guard<std::mutex> lock(mutex_);
  core_->stop();
  publishZero();
  ROS_INFO("tracker: stopped");
  return true;
}

void Tracker::onControllerConfig(pioneer_tracking::ControllerConfig& cfg) {
  std::lock_guard<std::mutex> lock(mutex_);
  const ParamErrors e = core_->setControllerParams(applied(cfg, core_->controllerParams()));
  const ControllerParams& now = core_->controllerParams();
  if (!e.empty()) {
    ROS_ERROR("tracker: refused update: %s", joinMessages(e).c_str());
  } else {
    ROS_INFO(
        "tracker: controller updated: k_x %g k_y %g k_psi %g k_u %g k_omega %g u_max %g "
        "omega_max %g allow_reverse %d",
        now.k_x, now.k_y, now.k_psi, now.k_u, now.k_omega, now.u_max, now.omega_max,
        now.allow_reverse);
  }
  cfg = toConfig<pioneer_tracking::ControllerConfig>(
      now);  // report what is in force (refused values replaced by the current ones)
}

void Tracker::onSafetyConfig(pioneer_tracking::SafetyConfig& cfg) {
  std::lock_guard<std::mutex> lock(mutex_);
  const ParamErrors e = core_->setParams(applied(cfg, core_->params()));
  if (!e.empty()) ROS_ERROR("tracker: refused update: %s", joinMessages(e).c_str());
  cfg = toConfig<pioneer_tracking::SafetyConfig>(core_->params());
}

void Tracker::onAvoidanceConfig(pioneer_tracking::AvoidanceConfig& cfg) {
  std::lock_guard<std::mutex> lock(mutex_);
  const ParamErrors e = core_->setAvoidanceParams(applied(cfg, core_->avoidanceParams()));
  if (!e.empty()) ROS_ERROR("tracker: refused update: %s", joinMessages(e).c_str());
  cfg = toConfig<pioneer_tracking::AvoidanceConfig>(core_->avoidanceParams());
}

void Tracker::publish(const TrackerStep& s) {
  if (!s.publish) return;
  cmd_pub_.publish(toTwist(s.command));
  ++cmd_count_;
  last_publish_ = ros::Time::now().toSec();
  if (core_->starts() != starts_published_) {
    starts_published_ = core_->starts();
    std_msgs::Time t;
    t.data = toRosTime(core_->startStamp());
    start_pub_.publish(t);
    ROS_INFO("tracker: trajectory started at stamp %.3f s (odometry on %s, scans on %s)",
             core_->startStamp(), odom_sub_.getTopic().c_str(), scan_sub_.getTopic().c_str());
  }
  if (s.avoidance.mode == AvoidanceMode::kAvoiding && last_avoidance_ != AvoidanceMode::kAvoiding)
    ++avoidances_;
  if (s.avoidance.mode != last_avoidance_ && s.rejected == Reject::kNone &&
      s.mode == TrackerMode::kTracking) {
    ROS_INFO("tracker: avoidance %s -> %s (obstacle at %.2f m)", toString(last_avoidance_),
             toString(s.avoidance.mode), s.avoidance.dist);
    last_avoidance_ = s.avoidance.mode;
  }
  markers_->add(s);
  last_step_ = s;
  have_last_step_ = true;
  if (markers_pub_.getNumSubscribers() > 0) markers_pub_.publish(markers_->build(*core_, s));
  reportAdaptation(s);
  if (s.mode == TrackerMode::kFinished && last_mode_ != TrackerMode::kFinished) {
    if (core_->finishReason() == "stalled" || core_->finishReason() == "timeout") {
      ROS_WARN("tracker: finished (%s) %.3f m from the end: stopped rather than hunting it",
               core_->finishReason().c_str(), s.error);
    } else {
      ROS_INFO("tracker: finished (%s) %.3f m from the end", core_->finishReason().c_str(),
               s.error);
    }
  }
  last_mode_ = s.mode;
  if (s.fault != last_fault_) {
    if (!s.fault.empty()) ROS_WARN("tracker: %s: decelerating to zero", s.fault.c_str());
    last_fault_ = s.fault;
  }
  if (s.output.fallback)  // nmpc: the solve failed or ran out of its budget
    ROS_WARN_THROTTLE(5.0,
                      "tracker: the NMPC solve failed or exceeded its budget: sent the "
                      "fallback command (%llu so far)",
                      static_cast<unsigned long long>(core_->solverFallbacks()));
  if (status_pub_.getNumSubscribers() == 0) return;
  pioneer_tracking::TrackerStatus st;
  st.header.stamp = toRosTime(s.stamp);
  st.header.frame_id = frame_;
  st.mode = toString(s.mode);
  st.fault = s.fault;
  st.t_trajectory = s.t_trajectory;
  st.reference.x = s.reference.x();
  st.reference.y = s.reference.y();
  st.desired.x = s.output.desired.x();
  st.desired.y = s.output.desired.y();
  st.controlled_point.x = s.point.x();
  st.controlled_point.y = s.point.y();
  st.error = s.error;
  st.u_cmd = s.command.u;
  st.omega_cmd = s.command.omega;
  st.u_desired = s.output.u_d;
  st.omega_desired = s.output.omega_d;
  st.saturated = s.output.saturated_u || s.output.saturated_omega;
  st.obstacle_ahead = s.obstacle_ahead;
  st.rejected_odometry = core_->rejectedOdometry().total();
  st.rejected_scans = core_->rejectedScans().total();
  st.period_jitter = last_jitter_;
  const ForceFieldOutput& a = s.avoidance;
  st.avoidance = toString(a.mode);
  st.excluded = a.excluded;
  st.modified_reference.x = a.reference.now.x();
  st.modified_reference.y = a.reference.now.y();
  st.obstacle_near = a.have_obstacle;
  st.obstacle.x = a.obstacle.x();
  st.obstacle.y = a.obstacle.y();
  st.obstacle_distance = a.dist;
  st.force = a.force;
  st.alpha = a.alpha;
  st.escape = static_cast<int8_t>(a.escape);
  st.obstacle_clusters = static_cast<uint32_t>(core_->obstacles().clusters.size());
  const Theta& th = core_->controllerParams().model.theta;  // what the law uses now
  st.theta = {th.theta1, th.theta2, th.theta3, th.theta4, th.theta5, th.theta6};
  if (const auto est = core_->thetaEstimate()) {
    st.theta_adaptive = true;
    st.theta_trusted = est->trusted;
    st.theta1_error = est->error_theta1;
    st.theta2_error = est->error_theta2;
  }
  status_pub_.publish(st);
}

std::string Tracker::adaptationWarning(const ControllerOutput& o) {
  const Vec2 sc = o.response_scale;
  std::string w;
  if (o.degraded) w = "limit cycle at the limits: inverse dynamics softened (limit_cycle_guard)";
  if (sc.x() < 0.5 || sc.x() > 2.0 || sc.y() < 0.5 || sc.y() > 2.0) {
    char b[200];
    std::snprintf(b, sizeof(b),
                  "the robot answers unlike theta: running on theta1 x%.2f, theta2 x%.2f, "
                  "latency %.1f s; calibrate it for the best tracking",
                  sc.x(), sc.y(), o.latency);
    w += (w.empty() ? "" : "; ") + std::string(b);
  }
  return w;
}

void Tracker::reportAdaptation(const TrackerStep& s) {
  if (s.mode != TrackerMode::kTracking) return;
  const std::string w = adaptationWarning(s.output);
  if (w != adaptation_warning_ && !w.empty()) ROS_WARN("tracker: %s", w.c_str());
  adaptation_warning_ = w;
  last_output_ = s.output;
}

std::string Tracker::waitingFor() const {
  if (core_->mode() != TrackerMode::kWaiting) return "";
  const double now = ros::WallTime::now().toSec();
  auto age = [&](std::uint64_t n, double last) {
    char b[96];
    if (n == 0) {
      std::snprintf(b, sizeof(b), "none received in %.0f s", now - init_wall_.toSec());
    } else {
      std::snprintf(b, sizeof(b), "%llu received, the last %.1f s ago",
                    static_cast<unsigned long long>(n), now - last);
    }
    return std::string(b);
  };
  auto publishers = [](const ros::Subscriber& sub) {
    const std::uint32_t n = sub.getNumPublishers();
    return n == 0 ? std::string(", no publisher") : "";
  };
  std::string missing;
  auto add = [&](const std::string& m) { missing += (missing.empty() ? "" : "; ") + m; };
  if (!core_->haveOdometry() && !held_odom_) {
    add("odometry on " + odom_sub_.getTopic() + " (" + age(odom_received_, last_odom_wall_) +
        (odom_received_ ? ", all rejected" : "") + publishers(odom_sub_) + ")");
  }
  if (core_->params().require_scan && !core_->haveScan()) {
    std::string why;
    if (scan_count_ > 0) {
      for (size_t i = 1; i < static_cast<size_t>(Reject::kCount); ++i) {
        const Reject r = static_cast<Reject>(i);
        if (core_->rejectedScans().get(r))
          why += std::string(why.empty() ? ", rejected: " : ", ") + toString(r);
      }
    }
    add("a scan on " + scan_sub_.getTopic() + " (" + age(scan_count_, last_scan_wall_) + why +
        publishers(scan_sub_) + ")");
  }
  if (missing.empty() && !core_->params().start_on_odometry && !start_called_)
    add("a call of " + start_srv_.getService() + " (start_on_odometry is false)");
  if (!missing.empty() && (core_->haveOdometry() || held_odom_)) {
    missing +=
        "; odometry on " + odom_sub_.getTopic() + ": " + age(odom_received_, last_odom_wall_);
  }
  return missing;
}

void Tracker::onWaitTimer(const ros::WallTimerEvent&) {
  try {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::string missing = waitingFor();
    if (missing.empty()) return;
    const ros::WallTime now = ros::WallTime::now();
    // The first report after 2 s (a normal start connects within them), then every 5 s.
    if ((now - init_wall_).toSec() >= 2.0 &&
        (last_wait_log_.isZero() || (now - last_wait_log_).toSec() >= 5.0 - 1e-3)) {
      ROS_WARN("tracker: not started: waiting for %s", missing.c_str());
      last_wait_log_ = now;
    }
    diag_->force_update();
  } catch (const std::exception& e) {
    ROS_ERROR_THROTTLE(5.0, "tracker: waiting report failed: %s", e.what());
  }
}

void Tracker::diagnose(diagnostic_updater::DiagnosticStatusWrapper& stat) {
  const double now = ros::Time::now().toSec();
  const TrackerMode m = core_->mode();
  const std::string missing = waitingFor();
  if (m == TrackerMode::kStopping) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "stopping: " + last_fault_);
  } else if (!missing.empty()) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, "waiting for " + missing);
  } else if (!adaptation_warning_.empty()) {
    stat.summary(diagnostic_msgs::DiagnosticStatus::WARN, adaptation_warning_);
  } else {
    stat.summary(diagnostic_msgs::DiagnosticStatus::OK, toString(m));
  }
  stat.add("mode", toString(m));
  stat.add("waiting for", missing.empty() ? "-" : missing);
  stat.add("odometry topic", odom_sub_.getTopic());
  stat.add("scan topic", scan_sub_.getTopic());
  stat.add("command topic", cmd_pub_.getTopic());
  stat.add("controller preset", preset_);
  stat.add("scenario", scenario_.empty() ? "-" : scenario_);
  stat.add("calibration", calibration_.empty() ? "-" : calibration_);
  stat.add("latency configured [s]", core_->controllerParams().latency);
  stat.add("odometry received", odom_received_);
  stat.add("odometry messages", odom_count_);
  // The stamp of the last odometry handled: the instant the two counters above belong to (the
  // diagnostics' own stamp is the node's clock, which can be a step off the odometry handled).
  stat.addf("last odometry stamp", "%.3f", core_->lastOdometryStamp());
  stat.add("scan messages", scan_count_);
  stat.add("commands sent", cmd_count_);
  stat.add("odometry age [s]", core_->haveOdometry() ? now - core_->lastOdometryStamp() : -1.0);
  stat.add("scan age [s]", core_->haveScan() ? now - core_->lastScanStamp() : -1.0);
  stat.add("max period jitter [s]", max_jitter_);
  stat.add("odometry paired with its scan", paired_ >= kPairEvidence ? "yes" : "no");
  stat.add("pairing timeouts", pair_timeouts_);
  if (const auto est = core_->thetaEstimate()) {
    stat.add("theta identified (trusted)", est->trusted ? "yes" : "no");
    stat.add("theta1 identified", est->theta.theta1);
    stat.add("theta1 relative error", est->error_theta1);
  }
  stat.addf("latency in use [s]", "%.2f", last_output_.latency);
  stat.addf("response scale theta1, theta2", "%.2f, %.2f", last_output_.response_scale.x(),
            last_output_.response_scale.y());
  stat.add("limit cycle guard tripped", last_output_.degraded ? "yes" : "no");
  if (core_->controllerParams().method == TrackingMethod::kNmpc)
    stat.add("nmpc solver fallbacks", core_->solverFallbacks());
  stat.add("avoidance", toString(last_avoidance_));
  stat.add("avoidances started", avoidances_);
  stat.add("obstacle clusters in the latest scan", core_->obstacles().clusters.size());
  for (size_t i = 1; i < static_cast<size_t>(Reject::kCount); ++i) {
    const Reject r = static_cast<Reject>(i);
    if (core_->rejectedOdometry().get(r)) {
      stat.add(std::string("rejected odometry: ") + toString(r), core_->rejectedOdometry().get(r));
    }
    if (core_->rejectedScans().get(r)) {
      stat.add(std::string("rejected scans: ") + toString(r), core_->rejectedScans().get(r));
    }
  }
}

}  // namespace pioneer_tracking
