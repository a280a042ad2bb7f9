// The scenario loader's own parts, shared by its files (not installed, not an API): the key
// table's queries, the YAML helpers that turn every problem into a ScenarioError, and the section
// parsers.
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

#include "pioneer_tracking/io/scenario_loader.hpp"

namespace pioneer_tracking {
namespace scenario_detail {

inline std::string num(double v) { return formatValue(v); }

// --- What the format hides of the core's parameter tables -------------------------------------

/// robot.sim keys the scenario takes from elsewhere (substeps is a top-level key).
bool simKeyHidden(const std::string& name);
/// Controller keys that the scenario takes from elsewhere (robot section) or never exposes.
bool controllerKeyHidden(const std::string& name);
/// Keys of nested tables ("obstacles/…"): written as a nested map in the scenario file.
bool nestedKeyHidden(const std::string& name);

// --- The key table (scenario_loader.cpp), which the parsers ask what a section allows ---------

/// The names of the keys directly under `section` (a dotted path; "" is the top level) that the
/// table lists for `variant` (the value of the section's `type`; "" for every key).
std::set<std::string> sectionKeys(const std::string& section, const std::string& variant = "");
/// The values of a choice key (e.g. "trajectory.type"), in the table's order.
const std::vector<std::string>& keyChoices(const std::string& path);

// --- YAML in, ScenarioError out -------------------------------------------------------------

/// The 1-based line of a yaml-cpp mark, 0 when it has none.
inline int lineOf(const YAML::Mark& m) { return m.line >= 0 ? m.line + 1 : 0; }

/// Where a yaml-cpp error names its line: at its mark, or nowhere (for text that is not the
/// file's, e.g. a --set value).
enum class YamlLine { kMark, kNone };

/// A file's text; "cannot open the " + `what` when it cannot be read.
std::string readFile(const std::string& path, const std::string& what);

/// YAML text as a node; a syntax error is a ScenarioError on `key`: `prefix` + "YAML syntax: …".
YAML::Node loadYaml(const std::string& text, const std::string& source, const std::string& key,
                    const std::string& prefix = "", YamlLine line = YamlLine::kMark);

/// Runs `parse`, turning a yaml-cpp exception that escaped the checks into a ScenarioError on
/// `key` (a ScenarioError passes as it is).
template <class F>
auto reportYamlErrors(const std::string& source, const std::string& key, YamlLine line, F&& parse)
    -> decltype(parse()) {
  try {
    return parse();
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source, line == YamlLine::kMark ? lineOf(e.mark) : 0, key, e.msg);
  }
}

// --- The parser: typed reads, each error naming the file, the node's line and its key ---------

class Parser {
 public:
  Parser(std::string source, std::string base_dir)
      : source_(std::move(source)), base_dir_(std::move(base_dir)) {}

  [[noreturn]] void fail(const YAML::Node& n, const std::string& key,
                         const std::string& problem) const;
  void requireMap(const YAML::Node& n, const std::string& key) const;
  /// Rejects keys of map `n` (named `path`) outside `allowed`.
  void onlyKeys(const YAML::Node& n, const std::string& path, const std::set<std::string>& allowed,
                const std::string& why = "") const;
  /// requireMap, then onlyKeys with what the key table lists under `path`.
  void checkSection(const YAML::Node& n, const std::string& path) const;

  double getDouble(const YAML::Node& n, const std::string& key) const;
  long long getInt(const YAML::Node& n, const std::string& key) const;
  bool getBool(const YAML::Node& n, const std::string& key) const;
  std::string getString(const YAML::Node& n, const std::string& key) const;
  std::string getChoice(const YAML::Node& n, const std::string& key,
                        const std::vector<std::string>& choices) const;
  /// The `type` of section `n` (named `key`; `table_path` is its path in the key table, e.g.
  /// "world.obstacles[]") must be given: else "missing (CHOICES)".
  void requireType(const YAML::Node& n, const std::string& key,
                   const std::string& table_path) const;
  /// That `type`, one of the table's choices.
  std::string getType(const YAML::Node& n, const std::string& key,
                      const std::string& table_path) const;
  Vec2 getVec2(const YAML::Node& n, const std::string& key) const;
  double getInRange(const YAML::Node& n, const std::string& key, const Range& r) const;
  /// A θ set by name, or a map of all six theta1..theta6 (`name` is then "custom").
  Theta getTheta(const YAML::Node& n, const std::string& key, std::string& name) const;

  /// Applies the keys of section `n` that are in `table` to `obj`; other keys are left for the
  /// caller (which rejects what it does not know).
  template <class T>
  void applyTable(const YAML::Node& n, const std::string& section, const ParamTable<T>& table,
                  T& obj, bool (*hidden)(const std::string&) = nullptr) const;
  /// checkSection, then applyTable: a section that is one parameter table.
  template <class T>
  void tableSection(const YAML::Node& n, const std::string& section, const ParamTable<T>& table,
                    T& obj, bool (*hidden)(const std::string&) = nullptr) const {
    checkSection(n, section);
    applyTable(n, section, table, obj, hidden);
  }

  std::string resolvePath(const std::string& p) const;
  const std::string& source() const { return source_; }

 private:
  std::string source_;
  std::string base_dir_;
};

/// A map section being read: its node and its dotted path, so that a reader names each key once
/// (messages name key `k` as PATH.k).
class Section {
 public:
  Section(const Parser& P, const YAML::Node& n, std::string path)
      : P_(P), n_(n), path_(std::move(path)) {}

  const YAML::Node& node() const { return n_; }
  const Parser& parser() const { return P_; }
  bool has(const std::string& k) const { return static_cast<bool>(n_[k]); }
  YAML::Node operator[](const std::string& k) const { return n_[k]; }
  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }

  /// Fails on key `k`, at its line.
  [[noreturn]] void fail(const std::string& k, const std::string& problem) const {
    P_.fail(n_[k], key(k), problem);
  }
  /// Key `k` must be given: else "missing" (+ " (DETAIL)"), at the section's line.
  void require(const std::string& k, const std::string& detail = "") const {
    if (!has(k)) P_.fail(n_, key(k), detail.empty() ? "missing" : "missing (" + detail + ")");
  }

  /// Each reads key `k` into `v` when it is given (else leaves `v` as it is) and says whether it
  /// was.
  bool read(const std::string& k, double& v) const { return readWith(k, v, &Parser::getDouble); }
  bool read(const std::string& k, bool& v) const { return readWith(k, v, &Parser::getBool); }
  bool read(const std::string& k, std::string& v) const {
    return readWith(k, v, &Parser::getString);
  }
  bool read(const std::string& k, Vec2& v) const { return readWith(k, v, &Parser::getVec2); }
  /// A choice key of the key table (PATH.k): one of its values.
  bool readChoice(const std::string& k, std::string& v) const {
    if (!has(k)) return false;
    v = P_.getChoice(n_[k], key(k), keyChoices(key(k)));
    return true;
  }
  bool readInRange(const std::string& k, double& v, const Range& r) const {
    if (!has(k)) return false;
    v = P_.getInRange(n_[k], key(k), r);
    return true;
  }

 private:
  template <class V>
  bool readWith(const std::string& k, V& v,
                V (Parser::*get)(const YAML::Node&, const std::string&) const) const {
    if (!has(k)) return false;
    v = (P_.*get)(n_[k], key(k));
    return true;
  }

  const Parser& P_;
  const YAML::Node n_;
  std::string path_;
};

template <class T>
void Parser::applyTable(const YAML::Node& n, const std::string& section, const ParamTable<T>& table,
                        T& obj, bool (*hidden)(const std::string&)) const {
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    const ParamSpec<T>* s = findParam(table, k);
    if (!s || (hidden && hidden(k))) continue;
    const std::string key = section + "." + k;
    double v = 0.0;
    switch (s->type) {
      case ParamType::kBool:
        v = getBool(kv.second, key) ? 1.0 : 0.0;
        break;
      case ParamType::kInt:
        v = static_cast<double>(getInt(kv.second, key));
        break;
      case ParamType::kDouble:
        v = getDouble(kv.second, key);
        break;
      case ParamType::kEnum:
        v = enumValue(*s, getChoice(kv.second, key, s->choices));
        break;
    }
    if (!valueFits(s->type, s->range, v)) {
      fail(kv.second, key, num(v) + " is out of range: allowed " + s->range.str());
    }
    s->set(obj, v);
  }
}

// --- Section parsers (scenario_loader.cpp, scenario_world.cpp) --------------------------------

/// A whole scenario file's root map, with the command line's overrides.
Scenario parseRoot(const YAML::Node& root, const Parser& P, const std::string& default_name,
                   const ScenarioOverrides& ov);
void parseTrajectory(const Parser& P, const YAML::Node& n, Scenario& sc);
/// A `world` section (`key` "world") or a world file's root (`key` "").
World parseWorldMap(const Parser& P, const YAML::Node& n, const std::string& key,
                    const std::string& default_name);

/// The file name without directory and extension; the directory ("." when none).
std::string stem(const std::string& path);
std::string dirOf(const std::string& path);

}  // namespace scenario_detail
}  // namespace pioneer_tracking
