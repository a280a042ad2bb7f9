// Tracker::init(): reading the parameters, building the core, connecting — in that order, and
// every callback's object made before the first subscription or timer.
#include <geometry_msgs/Twist.h>
#include <std_msgs/Time.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "pioneer_tracking/io/calibration_file.hpp"
#include "pioneer_tracking/io/robot_description.hpp"
#include "pioneer_tracking/io/scenario_loader.hpp"
#include "pioneer_tracking/ros/param_reader.hpp"
#include "pioneer_tracking/ros/reconfigure.hpp"
#include "pioneer_tracking/ros/tracker.hpp"

namespace pioneer_tracking {

namespace {

// A ROS parameter value as YAML flow text (for the trajectory section).
std::string toYaml(const XmlRpc::XmlRpcValue& v) {
  std::ostringstream os;
  auto& m = const_cast<XmlRpc::XmlRpcValue&>(v);
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      os << (static_cast<bool>(m) ? "true" : "false");
      break;
    case XmlRpc::XmlRpcValue::TypeInt:
      os << static_cast<int>(m);
      break;
    case XmlRpc::XmlRpcValue::TypeDouble:
      os << formatValue(static_cast<double>(m));
      break;
    case XmlRpc::XmlRpcValue::TypeString:
      os << "\"" << static_cast<std::string>(m) << "\"";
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

bool isPreset(const std::string& p) { return p == "paper" || p == "default"; }

}  // namespace

bool Tracker::init(ros::NodeHandle nh, ros::NodeHandle pnh) {
  nh_ = nh;
  pnh_ = pnh;
  ParamReader r(pnh_);
  Setup s;
  readNodeParams(r, s);
  readTrajectory(r, s);
  readTables(r, s);
  readCalibration(r, s);
  readOverlay(r, s);
  readRobotDescription(r, s);
  // Rules across parameters only when each value was fine on its own (else validate() would
  // repeat those errors).
  if (r.ok()) crossCheck(r, s);
  if (!build(r, s)) return false;
  advertise();
  subscribe();
  startReconfigure();
  ok_ = true;
  return true;
}

void Tracker::readNodeParams(ParamReader& r, Setup& s) {
  r.get("scenario", s.scenario_file);
  r.get("scenario_preset", s.scenario_preset);
  r.get("scenario_overrides", s.overrides);
  if (!s.overrides.empty() && s.scenario_file.empty()) {
    r.addError("parameter '" + r.resolved("scenario_overrides") + "' needs '" +
               r.resolved("scenario") + "' (it changes a scenario file)");
  }
  r.get("controller/preset", s.preset);
  r.get("frame", frame_);
  r.get("base_frame", base_frame_);
  r.get("laser_frame", urdf_laser_frame_);
  r.get("timer_rate", timer_rate_);
  r.get("pair_wait", pair_wait_);
  r.get("robot_description_param", s.description_param);
  r.get("calibration", s.calibration_file);
  if (!(pair_wait_ >= 0.0) || !(pair_wait_ <= 1.0)) {
    r.addError("parameter '" + r.resolved("pair_wait") + "' = " + formatValue(pair_wait_) +
               " must be in [0, 1] (wall seconds)");
  }
  if (!(timer_rate_ > 0.0) || !std::isfinite(timer_rate_)) {
    r.addError("parameter '" + r.resolved("timer_rate") + "' = " + formatValue(timer_rate_) +
               " must be > 0");
  }
  if (!isPreset(s.preset)) {
    r.addError("parameter '" + r.resolved("controller/preset") + "' = '" + s.preset +
               "' must be paper or default");
  }
  if (!s.scenario_preset.empty() && !isPreset(s.scenario_preset)) {
    r.addError("parameter '" + r.resolved("scenario_preset") + "' = '" + s.scenario_preset +
               "' must be paper, default or empty (the file's)");
    s.scenario_preset.clear();
  }
  if (!s.scenario_preset.empty() && s.scenario_file.empty()) {
    r.addError("parameter '" + r.resolved("scenario_preset") + "' needs '" +
               r.resolved("scenario") + "' (without a scenario, set ~controller/preset)");
  }
  // A relative scenario path: nodes run in ROS_HOME (~/.ros), not where roslaunch was started.
  if (!s.scenario_file.empty()) s.scenario_file = resolveUserPath(s.scenario_file, s.scenario_note);
}

void Tracker::readTrajectory(ParamReader& r, Setup& s) {
  s.cp = s.preset == "paper" ? ControllerParams::paperPreset() : ControllerParams::defaults();
  try {
    if (!s.scenario_file.empty()) {
      ScenarioOverrides ov;
      ov.preset = s.scenario_preset;
      const Scenario sc = loadScenario(s.scenario_file, ov, s.overrides);
      s.preset = sc.preset;  // the preset in force (the file's or ~scenario_preset)
      s.cp = sc.controller;
      s.ap = sc.avoidance;  // the scenario's avoidance section, like its controller
      s.trajectory = sc.trajectory;
      s.scenario_controller = true;
    } else if (pnh_.hasParam("trajectory")) {
      XmlRpc::XmlRpcValue v;
      pnh_.getParam("trajectory", v);
      if (v.getType() != XmlRpc::XmlRpcValue::TypeStruct) {
        r.addError("parameter '" + r.resolved("trajectory") + "' must be a map (type: ...)");
      } else {
        s.trajectory = parseTrajectory(toYaml(v), r.resolved("trajectory"), ".");
      }
    } else {
      s.trajectory = makeCircle(CircleSpec{});
    }
  } catch (const ScenarioError& e) {
    // Which parameter led there, then the file's own FILE:LINE: KEY: PROBLEM.
    r.addError(s.scenario_file.empty()
                   ? std::string(e.what())
                   : "parameter '" + r.resolved("scenario") + "': " + e.what() + s.scenario_note);
  } catch (const InvalidParameter& e) {
    r.addError(e.what());
  }
}

void Tracker::readTables(ParamReader& r, Setup& s) {
  s.overlay = pnh_.hasParam("overlay");
  if (s.scenario_controller) {
    ROS_INFO(
        "tracker: controller settings from the scenario (the ~controller/* parameters are "
        "not used%s)",
        s.overlay ? "; the ~overlay/ keys apply on top" : "");
  } else {
    r.getTable("controller/", ControllerParams::params(), s.cp);
  }
  r.getTable("", TrackerParams::params(), s.tp);
  if (!s.scenario_controller) r.getTable("avoidance/", ForceFieldParams::params(), s.ap);
}

// The robot's calibration (calibrate_node), whichever way the trajectory was given: its θ and
// latency (the Smith predictor's, and estimate_latency's initial value). A missing file is no
// error; one that cannot be used is (one line, and the tracker does not start).
void Tracker::readCalibration(ParamReader& r, Setup& s) {
  if (s.calibration_file.empty()) return;
  s.calibration_file = expandHome(s.calibration_file);
  if (!std::ifstream(s.calibration_file).good()) {
    s.calibration_note =
        "no calibration file at " + s.calibration_file + ": theta and latency as configured";
    return;
  }
  try {
    const CalibrationFile cal = loadCalibrationFile(s.calibration_file);
    ControllerParams& cp = s.cp;
    const bool kanayama =
        cp.method == TrackingMethod::kKanayama || cp.method == TrackingMethod::kKanayamaDynamic;
    if (cp.method == TrackingMethod::kLinearAlgebra || kanayama) {
      cal.applyTo(cp);
    } else {
      cp.model.theta = cal.theta;  // (the latency is compensated by the other laws only)
    }
    s.calibrated = true;
    s.calibration_note = "calibration from " + s.calibration_file + ": " + cal.describe() +
                         (cal.written.empty() ? "" : ", written " + cal.written) +
                         (cp.latency == cal.latency ? "" : " (latency not used by this method)");
  } catch (const CalibrationFileError& e) {
    r.addError("parameter '" + r.resolved("calibration") + "': " + e.what() +
               " (calibrate again, delete the file, or start with calibration:=\"\")");
  }
}

// The overlay last, whichever way the trajectory was given (an identified theta must reach the
// law with a scenario file too): only the keys it sets.
void Tracker::readOverlay(ParamReader& r, Setup& s) {
  if (!s.overlay) return;
  r.getTable("overlay/controller/", ControllerParams::params(), s.cp, /*only_set=*/true);
  r.getTable("overlay/avoidance/", ForceFieldParams::params(), s.ap, /*only_set=*/true);
  r.getTable("overlay/", TrackerParams::params(), s.tp, /*only_set=*/true);
}

void Tracker::readRobotDescription(ParamReader& r, Setup& s) {
  std::string urdf;
  if (!nh_.getParam(s.description_param, urdf)) return;
  try {
    s.geometry = parseRobotGeometry(urdf, nh_.resolveName(s.description_param));
    have_urdf_ = true;
    urdf_laser_mount_ = s.geometry.laser_mount;
  } catch (const RobotDescriptionError& e) {
    r.addError(e.what());
  }
}

// Rules across parameters (e.g. avoidance d < D), with the names resolved like the others.
void Tracker::crossCheck(ParamReader& r, const Setup& s) {
  auto check = [&](const std::string& prefix, ParamErrors errors) {
    for (ParamError& e : errors) {
      e.name = r.resolved(prefix + e.name);
      r.addError(e.message());
    }
  };
  if (!s.scenario_controller || s.overlay) {
    const std::string base = s.scenario_controller ? "overlay/" : "";
    check(base + "controller/", s.cp.validate());
    check(base + "avoidance/", s.ap.validate());
  }
  check("", s.tp.validate());
}

bool Tracker::build(ParamReader& r, const Setup& s) {
  if (r.ok()) {
    try {
      core_ = std::make_unique<TrackerCore>(s.cp, s.tp, s.trajectory, s.geometry, s.ap);
    } catch (const InvalidParameter& e) {
      r.addError(e.what());
    }
  }
  if (!r.ok()) {
    for (const auto& e : r.errors()) ROS_FATAL("tracker: %s", e.c_str());
    return false;
  }
  preset_ = s.preset;
  scenario_ = s.scenario_file;
  calibration_ = s.calibration_note;
  const ControllerParams& cp = s.cp;
  const ForceFieldParams& ap = s.ap;
  const Theta& th = cp.model.theta;
  ROS_INFO(
      "tracker: %s, preset %s (%s), reverse %s, frame %s; force field %s (d %g m, D %g m, c_f %g, "
      "rho %g, sigma %g); theta %.4g %.4g %.4g %.4g %.4g %.4g%s",
      s.trajectory->describe().c_str(), s.preset.c_str(),
      s.scenario_controller ? (s.scenario_preset.empty() ? "the scenario's" : "~scenario_preset")
                            : "~controller/preset",
      cp.allow_reverse ? "allowed" : "never", frame_.c_str(), ap.enabled ? "on" : "off", ap.d, ap.D,
      ap.c_f, ap.rho, ap.sigma, th.theta1, th.theta2, th.theta3, th.theta4, th.theta5, th.theta6,
      s.overlay && pnh_.hasParam("overlay/controller/model") ? " (the overlay's)"
      : s.calibrated                                         ? " (the calibration's)"
                                                             : "");
  if (!s.calibration_note.empty()) ROS_INFO("tracker: %s", s.calibration_note.c_str());
  for (const auto& e : r.effective()) ROS_INFO("tracker: %s", e.c_str());
  PairingHost<OdometryPtr>& host = *this;
  pairing_ = std::make_unique<InputPairing<OdometryPtr>>(host, pair_wait_ > 0.0);
  return true;
}

void Tracker::advertise() {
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
}

void Tracker::subscribe() {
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
}

// Live tuning: the servers start from the effective values (which may come from a scenario),
// then every update is validated by the core and refused when invalid.
void Tracker::startReconfigure() {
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
}

}  // namespace pioneer_tracking
