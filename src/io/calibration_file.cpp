#include "pioneer_tracking/io/calibration_file.hpp"

#include "pioneer_tracking/core/param_text.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace pioneer_tracking {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') q += '\\';
    q += (c == '\n' ? ' ' : c);
  }
  return q + "\"";
}

[[noreturn]] void fail(const std::string& path, const YAML::Node& n, const std::string& key,
                       const std::string& problem) {
  const int line = n.IsDefined() ? n.Mark().line + 1 : 0;
  throw CalibrationFileError(path + (line > 0 ? ":" + std::to_string(line) : "") + ": " +
                             (key.empty() ? "" : key + ": ") + problem);
}

void onlyKeys(const std::string& path, const YAML::Node& map, const std::string& where,
              const std::set<std::string>& known) {
  if (!map.IsMap()) fail(path, map, where, "must be a map");
  for (const auto& kv : map) {
    const std::string k = kv.first.as<std::string>();
    if (!known.count(k)) {
      std::string list;
      for (const auto& s : known) list += (list.empty() ? "" : ", ") + s;
      fail(path, kv.first, (where.empty() ? "" : where + ".") + k,
           "unknown key (known: " + list + ")");
    }
  }
}

template <class T>
T value(const std::string& path, const YAML::Node& n, const std::string& key, const char* type) {
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    fail(path, n, key, std::string("must be ") + type);
  }
}

}  // namespace

void CalibrationFile::applyTo(ControllerParams& cp) const {
  cp.model.theta = theta;
  cp.latency = latency;
  cp.latency_max = std::max(cp.latency_max, std::max(latency_max, latency));
}

std::string CalibrationFile::describe() const {
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "theta1 %.4g theta2 %.4g theta3 %.4g theta4 %.4g theta5 %.4g theta6 %.4g, latency "
                "%.3g s (%d samples)",
                theta.theta1, theta.theta2, theta.theta3, theta.theta4, theta.theta5, theta.theta6,
                latency, latency_samples);
  return buf;
}

std::string calibrationYaml(const CalibrationResult& r, double period, const std::string& source,
                            const std::string& written_utc) {
  const Theta& t = r.estimate.theta;
  const double latency = r.latency * period;
  const double latency_max = std::max(ControllerParams::defaults().latency_max, latency);
  std::ostringstream os;
  os << "# The robot's calibration: theta of eq. (1) and the actuation latency, identified from "
        "a run.\n"
     << "# The tracker applies it at its next start (tracker.launch / robot.launch "
        "calibration:=FILE,\n"
     << "# by default this file), on top of the scenario's or the parameters' controller "
        "values.\n"
     << "controller:\n"
     << "  latency: " << num(latency) << "\n"
     << "  latency_max: " << num(latency_max) << "\n"
     << "  model:\n";
  const double v[6] = {t.theta1, t.theta2, t.theta3, t.theta4, t.theta5, t.theta6};
  for (int i = 0; i < 6; ++i) os << "    theta" << i + 1 << ": " << num(v[i]) << "\n";
  os << "calibration:\n"
     << "  latency_samples: " << r.latency << "\n"
     << "  period: " << num(period) << "\n"
     << "  trusted: " << (r.trusted ? "true" : "false") << "\n"
     << "  summary: " << quoted(r.summary()) << "\n"
     << "  source: " << quoted(source) << "\n"
     << "  written: " << quoted(written_utc) << "\n";
  return os.str();
}

CalibrationFile loadCalibrationFile(const std::string& path) {
  YAML::Node root;
  {
    std::ifstream f(path);
    if (!f) throw CalibrationFileError(path + ": cannot be read");
    try {
      root = YAML::Load(f);
    } catch (const YAML::Exception& e) {
      throw CalibrationFileError(path + ":" + std::to_string(e.mark.line + 1) +
                                 ": not YAML: " + e.msg);
    }
  }
  if (!root.IsMap()) fail(path, root, "", "not a calibration file (a map with controller:)");
  onlyKeys(path, root, "", {"controller", "calibration"});
  const YAML::Node c = root["controller"];
  if (!c) fail(path, root, "controller", "missing");
  onlyKeys(path, c, "controller", {"latency", "latency_max", "model"});
  CalibrationFile out;
  ControllerParams def = ControllerParams::defaults();
  for (const char* k : {"latency", "latency_max"}) {
    if (!c[k]) {
      if (std::string(k) == "latency") fail(path, c, "controller.latency", "missing");
      continue;
    }
    const double v = value<double>(path, c[k], std::string("controller.") + k, "a number");
    if (!(v >= 0.0 && v <= 1.0))
      fail(path, c[k], std::string("controller.") + k, num(v) + " is out of range: allowed [0, 1]");
    (std::string(k) == "latency" ? out.latency : out.latency_max) = v;
  }
  const YAML::Node m = c["model"];
  if (!m) fail(path, c, "controller.model", "missing (theta1 .. theta6)");
  onlyKeys(path, m, "controller.model",
           {"theta1", "theta2", "theta3", "theta4", "theta5", "theta6"});
  for (const auto& s : Theta::params()) {
    const YAML::Node v = m[s.name];
    if (!v) fail(path, m, "controller.model." + s.name, "missing");
    const double x = value<double>(path, v, "controller.model." + s.name, "a number");
    if (!valueFits(s.type, s.range, x))
      fail(path, v, "controller.model." + s.name,
           num(x) + " is out of range: allowed " + s.range.str());
    s.set(out.theta, x);
  }
  out.period = def.period;
  const YAML::Node info = root["calibration"];
  if (info) {
    onlyKeys(path, info, "calibration",
             {"latency_samples", "period", "trusted", "summary", "source", "written"});
    if (info["trusted"] && !value<bool>(path, info["trusted"], "calibration.trusted", "true/false"))
      fail(path, info["trusted"], "calibration.trusted",
           "false: the calibration was not trusted; calibrate again (or delete the file)");
    if (info["period"])
      out.period = value<double>(path, info["period"], "calibration.period", "a number");
    if (info["summary"])
      out.summary = value<std::string>(path, info["summary"], "calibration.summary", "a string");
    if (info["written"])
      out.written = value<std::string>(path, info["written"], "calibration.written", "a string");
  }
  out.latency_samples =
      out.period > 0.0 ? static_cast<int>(std::lround(out.latency / out.period)) : 0;
  return out;
}

std::string expandHome(const std::string& path) {
  if (path == "~" || path.rfind("~/", 0) == 0) {
    const char* home = std::getenv("HOME");
    return std::string(home ? home : "") + path.substr(1);
  }
  return path;
}

std::string defaultCalibrationPath() {
  const char* ros_home = std::getenv("ROS_HOME");
  const std::string base = ros_home && *ros_home ? std::string(ros_home) : expandHome("~/.ros");
  return base + "/pioneer_tracking/calibration.yaml";
}

}  // namespace pioneer_tracking

namespace pioneer_tracking {

const std::vector<CalibrateNodeParam>& calibrateNodeParams() {
  static const std::vector<CalibrateNodeParam> p = {
      {"output", "string", "~/.ros/pioneer_tracking/calibration.yaml",
       "where a trusted result is written (the tracker's calibration file); an untrusted one "
       "writes nothing there"},
      {"log", "string", "\"\"",
       "the run's log (CSV: t, u_c, omega_c, u_meas, omega_meas, x, y, psi, phase: 0 rest, 1 "
       "steps, 2 turning back, 3 stopping; pioneer_tracking_identify reads it); \"\": "
       "calibration_log.csv beside output"},
      {"prior", "string", "nominal",
       "the theta the bounds refer to: nominal, laser or loaded (plausible: 0.3 to 3 x it)"},
      {"period", "double", "0.1", "[s] the odometry period the latency is counted in"},
      {"start_delay", "double", "3",
       "[s] after odometry and a scan have come, the robot stands this long (announced in the "
       "log) before it moves"},
      {"stop_distance", "double", "0.3",
       "[m] a laser return this close ahead of the footprint's front stops the run"},
      {"stop_margin", "double", "0.05", "[m] the stop zone's extra width on each side"},
      {"require_scan", "bool", "true",
       "without scans the robot does not move, and a scan older than scan_timeout stops the run"},
      {"scan_timeout", "double", "0.5", "[s] a scan older than this stops the run"},
      {"odom_timeout", "double", "0.3", "[s] odometry older than this stops the run"},
  };
  return p;
}

namespace {
template <class T>
void yamlRows(std::ostringstream& os, const ParamTable<T>& table, const T& def,
              const std::string& indent) {
  for (const auto& s : table) {
    const ParamText t = paramText(s, def);
    os << indent << "# " << t.doc << ". " << (t.unit.empty() ? "" : t.unit + " ") << t.allowed
       << "\n"
       << indent << t.name << ": " << t.value << "\n";
  }
}
}  // namespace

std::string calibrateParamsYaml() {
  std::ostringstream os;
  os << "# calibrate_node parameters: every one, with its default, range and meaning.\n"
     << "# Generated from the core's tables (ExcitationParams, CalibrationParams) by\n"
     << "# `rosrun pioneer_tracking calibrate_node --print-params`; a test checks that this file "
        "is\n"
     << "# current. launch/calibrate.launch loads it into the node's private namespace.\n\n";
  for (const auto& p : calibrateNodeParams())
    os << "# " << p.doc << ". (" << p.type << ")\n" << p.name << ": " << p.def << "\n";
  os << "\n# the latency decision and the trust (core/calibration.hpp)\n";
  yamlRows(os, CalibrationParams::params(), CalibrationParams{}, "");
  os << "\n# the excitation: steps of (uc, omega_c), forward only, inside the box\nexcitation:\n";
  yamlRows(os, ExcitationParams::params(), ExcitationParams{}, "  ");
  return os.str();
}

}  // namespace pioneer_tracking
