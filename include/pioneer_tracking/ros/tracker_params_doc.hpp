// The tracker's parameter documents, generated from the core's tables (one source of truth):
// config/tracker.yaml (`tracker_node --print-params`) and the dynamic_reconfigure files
// cfg/*.cfg (`tracker_node --print-cfg NAME`); test_tracker_params checks the committed files
// are current.
#pragma once

#include <string>
#include <vector>

namespace pioneer_tracking {

/// One documented ROS parameter of the tracker that is not in a core table.
struct NodeParamDoc {
  std::string name, type, def, doc;
};
/// The node's own parameters (frames, trajectory source, timer), for config/tracker.yaml.
const std::vector<NodeParamDoc>& trackerNodeParams();
/// config/tracker.yaml as generated from the core tables and trackerNodeParams().
std::string trackerParamsYaml();
/// cfg/Controller.cfg ("Controller"), cfg/Safety.cfg ("Safety") or cfg/Avoidance.cfg
/// ("Avoidance") for dynamic_reconfigure.
std::string dynamicReconfigureCfg(const std::string& which);

}  // namespace pioneer_tracking
