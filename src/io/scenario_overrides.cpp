// `--set KEY=VALUE`: values merged into the scenario file's YAML before it is checked, so that a
// merged key is checked like the file's own.
#include "scenario_parser.hpp"

namespace pioneer_tracking {
namespace {

using scenario_detail::dirOf;
using scenario_detail::lineOf;
using scenario_detail::loadYaml;
using scenario_detail::readFile;

// Puts `value` at the dotted `key` of `root`, creating the maps on the way; yaml-cpp nodes are
// references into the tree.
void setAt(YAML::Node root, const std::string& key, const YAML::Node& value,
           const std::string& path) {
  std::vector<YAML::Node> chain{root};
  std::string rest = key;
  while (true) {
    const auto dot = rest.find('.');
    const std::string part = rest.substr(0, dot);
    if (dot == std::string::npos) {
      chain.back()[part] = value;
      return;
    }
    YAML::Node next = chain.back()[part];
    if (!next.IsDefined() || next.IsNull()) {
      chain.back()[part] = YAML::Node(YAML::NodeType::Map);
      next = chain.back()[part];
    } else if (!next.IsMap()) {
      // e.g. controller.theta.theta1 where the file says `theta: nominal`: no key to set.
      const std::string at = key.substr(0, key.size() - rest.size() + part.size());
      throw ScenarioError(path, lineOf(next.Mark()), key,
                          "--set: '" + at + "' is not a map in the scenario; set it whole, " +
                              "e.g. --set '" + at + "={...}'");
    }
    chain.push_back(next);
    rest = rest.substr(dot + 1);
  }
}

// One KEY=VALUE (VALUE is YAML) merged into `root`.
void mergeSet(YAML::Node root, const std::string& kv, const std::string& path) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ScenarioError(path, 0, kv, "--set needs KEY=VALUE (KEY dotted, e.g. controller.k_x)");
  }
  const std::string key = kv.substr(0, eq);
  const YAML::Node value =
      loadYaml(kv.substr(eq + 1), path, key, "--set value: ", scenario_detail::YamlLine::kNone);
  setAt(root, key, value, path);
}

}  // namespace

Scenario loadScenario(const std::string& path, const ScenarioOverrides& overrides,
                      const std::vector<std::string>& sets) {
  if (sets.empty()) return loadScenario(path, overrides);
  YAML::Node root = loadYaml(readFile(path, "scenario file"), path, "");
  for (const auto& kv : sets) mergeSet(root, kv, path);
  YAML::Emitter out;
  out << root;
  // Line numbers in messages refer to the file with the --set values merged in.
  return parseScenario(out.c_str(), path, dirOf(path), overrides);
}

}  // namespace pioneer_tracking
