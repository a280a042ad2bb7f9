// The texts of a core parameter table entry, formatted in this one place for every document
// generated from the tables (config/tracker.yaml, the dynamic_reconfigure .cfg files,
// config/calibrate.yaml). ROS-free.
#pragma once

#include <string>

#include "pioneer_tracking/core/parameters.hpp"

namespace pioneer_tracking {

/// One table entry as text.
struct ParamText {
  std::string name;     ///< as in the table (nested ones with their prefix, e.g. model/theta1)
  std::string value;    ///< the default as YAML: true / false, an enum's name, or the number
  std::string allowed;  ///< "bool", "one of a, b", or "range " + range
  std::string range;    ///< the range as text, e.g. "[0, 1)"
  std::string unit;     ///< "[m/s]", or "" without a unit
  std::string doc;      ///< the meaning, one sentence without its full stop
};

template <class T>
ParamText paramText(const ParamSpec<T>& s, const T& defaults) {
  const double v = s.get(defaults);
  ParamText t{s.name,
              formatValue(v),
              "range " + s.range.str(),
              s.range.str(),
              s.unit.empty() ? "" : "[" + s.unit + "]",
              s.doc};
  if (s.type == ParamType::kBool) {
    t.allowed = "bool";
    t.value = v != 0.0 ? "true" : "false";
  } else if (s.type == ParamType::kEnum) {
    t.allowed = "one of " + joinChoices(s.choices);
    t.value = enumName(s, v);
  }
  return t;
}

}  // namespace pioneer_tracking
