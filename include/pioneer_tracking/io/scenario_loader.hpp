// The scenario file format (YAML) and its loader. Outside the core: it needs yaml-cpp.
//
// A scenario file has the sections `trajectory`, `robot`, `profile`, `controller`, `metrics`,
// `world` (the obstacles) and `avoidance` (the force field and the other local planners), plus the
// top-level keys `name`, `description`, `duration`, `seed`, `substeps`. Every key, its type,
// default, range and meaning is listed by scenarioKeys() — the single source from which
// docs/scenario_format.md is generated and against which every file is checked: an unknown key, a
// value of the wrong type or out of range is an error.
//
// Errors are ScenarioError with one line "FILE:LINE: KEY: PROBLEM".
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "pioneer_tracking/sim/scenario.hpp"

namespace pioneer_tracking {

/// A malformed scenario: what() is "FILE:LINE: KEY: PROBLEM" (LINE omitted when unknown).
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(const std::string& file, int line, const std::string& key,
                const std::string& problem);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_, key_, problem_;
  int line_;
};

/// One documented key of the format.
struct ScenarioKey {
  std::string path;     ///< dotted path, e.g. "controller.k_x"
  std::string type;     ///< double, int, bool, string, [x, y], list of [x, y], map
  std::string def;      ///< default, as text
  std::string allowed;  ///< allowed values or range, as text
  std::string unit;     ///< SI unit or empty
  std::string doc;      ///< one line
  /// The values of the section's `type` this key applies to (e.g. circle, eight); empty: all.
  std::vector<std::string> only_for = {};
  /// A choice key's values, in order (`allowed` lists them).
  std::vector<std::string> choices = {};
  /// Documented in its parent's row (robot.initial's x, y, …), not in a row of its own.
  bool folded = false;
};

/// Every key of the format, in documentation order. The loader takes from it which keys each
/// section allows (for each `type` of a trajectory, obstacle or path) and the values of each
/// choice key: a key is spelled here once, and the parsers read what it lists.
const std::vector<ScenarioKey>& scenarioKeys();

/// The format reference as Markdown (what docs/scenario_format.md contains).
std::string scenarioFormatMarkdown();

/// Loads and validates a scenario file. Relative paths inside it (a CSV trajectory) are relative
/// to the file's directory. Throws ScenarioError.
Scenario loadScenario(const std::string& path);

/// Same, from YAML text; `source` names it in messages, `base_dir` resolves relative paths.
Scenario parseScenario(const std::string& yaml, const std::string& source,
                       const std::string& base_dir = ".");

/// Parses a `trajectory` section on its own (YAML text of the map, e.g. from ROS parameters).
/// Throws ScenarioError.
TrajectoryPtr parseTrajectory(const std::string& yaml_map, const std::string& source,
                              const std::string& base_dir = ".");

/// Loads a world file (config/worlds/*.yaml: `name`, `description`, `obstacles`, the same format
/// as a scenario's `world` section without `file`). Throws ScenarioError.
World loadWorld(const std::string& path);

/// Command-line overrides of the runner, applied at the stage where they belong:
///  * profile — replaces the file's whole `profile` section (its keys are dropped), so
///    `--profile ideal` always means ideal;
///  * plant — replaces `robot.theta`;
///  * preset — replaces `controller.preset`; the file's explicit controller keys still apply on
///    top of it, as they would on top of the file's own preset;
///  * seed — replaces `seed`.
struct ScenarioOverrides {
  std::string profile;  ///< "" keeps the file's
  std::string plant;    ///< "" keeps the file's
  std::string preset;   ///< "" keeps the file's
  bool has_seed = false;
  std::uint64_t seed = 0;
};

/// Loads a scenario with overrides. Throws ScenarioError.
Scenario loadScenario(const std::string& path, const ScenarioOverrides& overrides);
/// Same, with `KEY=VALUE` assignments merged into the file first (KEY dotted, e.g.
/// "controller.k_x=0.8"; VALUE is YAML). Every merged key is then checked like the file's.
Scenario loadScenario(const std::string& path, const ScenarioOverrides& overrides,
                      const std::vector<std::string>& sets);
Scenario parseScenario(const std::string& yaml, const std::string& source,
                       const std::string& base_dir, const ScenarioOverrides& overrides);

}  // namespace pioneer_tracking
