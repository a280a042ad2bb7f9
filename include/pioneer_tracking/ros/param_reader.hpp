// Reading a node's private parameters strictly: a parameter that is set with the wrong type is an
// error (`nh.param()` would silently fall back to the default), every effective value is
// recorded for the start-up log, and a core ParamTable can be read in one call, so the names,
// defaults and ranges stay those of the core (one source of truth).
#pragma once

#include <ros/node_handle.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "pioneer_tracking/core/parameters.hpp"

namespace pioneer_tracking {

/// A file named by a user's parameter: an absolute path as it is; a relative one as found from the
/// node's working directory, else from $PWD — the directory roslaunch was started in (roslaunch
/// runs its nodes in ROS_HOME, ~/.ros, so `scenario_file:=my.yaml` would not be found there).
/// When neither has it, the path is returned unchanged and `note` says where it was looked for.
inline std::string resolveUserPath(const std::string& path, std::string& note) {
  note.clear();
  if (path.empty() || path[0] == '/' || std::ifstream(path).good()) return path;
  const char* pwd = std::getenv("PWD");
  if (pwd && *pwd) {
    const std::string p = std::string(pwd) + "/" + path;
    if (std::ifstream(p).good()) return p;
  }
  note = " (a relative path: not found in the node's directory nor in $PWD " +
         std::string(pwd ? pwd : "(unset)") + "; give an absolute path)";
  return path;
}

class ParamReader {
 public:
  explicit ParamReader(const ros::NodeHandle& nh) : nh_(nh) {}

  /// Reads `name` into `value` when it is set (keeps the default otherwise). A value of the wrong
  /// type is recorded as an error and `value` keeps its default.
  template <class T>
  void get(const std::string& name, T& value) {
    if (nh_.hasParam(name)) {
      T v;
      if (!nh_.getParam(name, v)) {
        XmlRpc::XmlRpcValue raw;
        std::ostringstream given;
        if (nh_.getParam(name, raw)) {
          switch (raw.getType()) {
            case XmlRpc::XmlRpcValue::TypeString:
              given << " = '" << static_cast<std::string&>(raw) << "'";
              break;
            case XmlRpc::XmlRpcValue::TypeBoolean:
              given << " = " << (static_cast<bool&>(raw) ? "true" : "false");
              break;
            case XmlRpc::XmlRpcValue::TypeInt:
              given << " = " << static_cast<int&>(raw);
              break;
            case XmlRpc::XmlRpcValue::TypeDouble:
              given << " = " << static_cast<double&>(raw);
              break;
            default:
              given << " (a list or map)";
          }
        }
        errors_.push_back("parameter '" + resolved(name) + "'" + given.str() +
                          " has the wrong type (expected " + typeName(value) + ")");
        return;
      }
      value = v;
    }
    std::ostringstream os;
    os << resolved(name) << " = " << text(value);
    effective_.push_back(os.str());
  }

  /// Reads every entry of a core table under `prefix` ("" or "controller/"), checking types and
  /// ranges with the core's own rules. only_set: the entries that are set, nothing else logged
  /// (an overlay on top of values from elsewhere).
  template <class T>
  void getTable(const std::string& prefix, const ParamTable<T>& table, T& obj,
                bool only_set = false) {
    for (const auto& s : table) {
      const std::string name = prefix + s.name;
      if (only_set && !nh_.hasParam(name)) continue;
      double v = s.get(obj);
      if (s.type == ParamType::kBool) {
        bool b = v != 0.0;
        get(name, b);
        v = b ? 1.0 : 0.0;
      } else if (s.type == ParamType::kEnum) {
        std::string name_v = enumName(s, v);
        get(name, name_v);
        v = enumValue(s, name_v);
        if (v < 0.0) {
          errors_.push_back("parameter '" + resolved(name) + "' = '" + name_v + "' is not one of " +
                            joinChoices(s.choices));
          continue;
        }
      } else if (s.type == ParamType::kInt) {
        int i = static_cast<int>(v);
        get(name, i);
        v = i;
      } else {
        get(name, v);
      }
      if (!valueFits(s.type, s.range, v)) {
        errors_.push_back("parameter '" + resolved(name) + "' = " + formatValue(v) +
                          " is out of range: allowed " + s.range.str());
        continue;
      }
      s.set(obj, v);
    }
  }

  void addError(const std::string& e) { errors_.push_back(e); }
  bool ok() const { return errors_.empty(); }
  const std::vector<std::string>& errors() const { return errors_; }
  const std::vector<std::string>& effective() const { return effective_; }
  std::string resolved(const std::string& name) const { return nh_.resolveName(name); }

 private:
  static std::string typeName(double) { return "a number"; }
  static std::string typeName(int) { return "an integer"; }
  static std::string typeName(bool) { return "true or false"; }
  static std::string typeName(const std::string&) { return "a string"; }
  static std::string typeName(const std::vector<std::string>&) { return "a list of strings"; }
  static std::string text(double v) { return formatValue(v); }
  static std::string text(int v) { return std::to_string(v); }
  static std::string text(bool v) { return v ? "true" : "false"; }
  static std::string text(const std::string& v) { return "'" + v + "'"; }
  static std::string text(const std::vector<std::string>& v) {
    std::string out;
    for (const auto& s : v) out += (out.empty() ? "'" : ", '") + s + "'";
    return "[" + out + "]";
  }

  ros::NodeHandle nh_;
  std::vector<std::string> errors_;
  std::vector<std::string> effective_;
};

}  // namespace pioneer_tracking
