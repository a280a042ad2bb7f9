// The parameters tunable live (dynamic_reconfigure), between the core's parameter structs and
// the generated Config types: by name, through the core's tables. The same name lists make the
// .cfg files (tracker_params_doc.hpp), so every name is in both, with the tables' defaults and
// ranges.
#pragma once

#include <dynamic_reconfigure/Config.h>

#include <string>
#include <vector>

#include "pioneer_tracking/core/tracker.hpp"

namespace pioneer_tracking {

/// The entries of a core table that are tunable live.
template <class P>
struct LiveParams {
  const ParamTable<P>& table;
  const std::vector<std::string>& names;
};

/// Controller: the gains and limits a user tunes on the robot (under ~controller/).
LiveParams<ControllerParams> liveParams(const ControllerParams*);
/// Safety: the stop distances, ramps and time-outs (in the node's private namespace).
LiveParams<TrackerParams> liveParams(const TrackerParams*);
/// Avoidance: the force field (under ~avoidance/).
LiveParams<ForceFieldParams> liveParams(const ForceFieldParams*);

/// The live subset of `p` as a Config (what the server reports as in force).
template <class Cfg, class P>
Cfg toConfig(const P& p) {
  const LiveParams<P> l = liveParams(&p);
  dynamic_reconfigure::Config msg;
  for (const std::string& name : l.names) {
    const ParamSpec<P>* s = findParam(l.table, name);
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

/// `p` with the values of `cfg` set (unvalidated: the core validates the result).
template <class Cfg, class P>
P applied(const Cfg& cfg, P p) {
  const LiveParams<P> l = liveParams(&p);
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

}  // namespace pioneer_tracking
