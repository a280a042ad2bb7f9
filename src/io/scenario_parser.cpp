#include "scenario_parser.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace pioneer_tracking {
namespace scenario_detail {

bool simKeyHidden(const std::string& name) { return name == "substeps"; }

bool controllerKeyHidden(const std::string& name) {
  return name == "u_max" || name == "omega_max" || name.rfind("model/", 0) == 0;
}

bool nestedKeyHidden(const std::string& name) { return name.find('/') != std::string::npos; }

std::string readFile(const std::string& path, const std::string& what) {
  std::ifstream f(path);
  if (!f) throw ScenarioError(path, 0, "", "cannot open the " + what);
  std::stringstream buf;
  buf << f.rdbuf();
  return buf.str();
}

YAML::Node loadYaml(const std::string& text, const std::string& source, const std::string& key,
                    const std::string& prefix, YamlLine line) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source, line == YamlLine::kMark ? lineOf(e.mark) : 0, key,
                        prefix + "YAML syntax: " + e.msg);
  }
}

std::string stem(const std::string& path) {
  std::string base = path.substr(path.find_last_of('/') + 1);
  const auto dot = base.rfind('.');
  return dot == std::string::npos ? base : base.substr(0, dot);
}

std::string dirOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

void Parser::fail(const YAML::Node& n, const std::string& key, const std::string& problem) const {
  throw ScenarioError(source_, n.IsDefined() ? lineOf(n.Mark()) : 0, key, problem);
}

void Parser::requireMap(const YAML::Node& n, const std::string& key) const {
  if (!n.IsMap()) fail(n, key, "must be a map");
}

void Parser::onlyKeys(const YAML::Node& n, const std::string& path,
                      const std::set<std::string>& allowed, const std::string& why) const {
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    if (!allowed.count(k)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(kv.first, path.empty() ? k : path + "." + k,
           "unknown key" + why + " (known: " + list + ")");
    }
  }
}

void Parser::checkSection(const YAML::Node& n, const std::string& path) const {
  requireMap(n, path);
  onlyKeys(n, path, sectionKeys(path));
}

double Parser::getDouble(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(n, key, "must be a number");
  double v;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(n, key, "'" + n.Scalar() + "' is not a number");
  }
  if (!std::isfinite(v)) fail(n, key, "'" + n.Scalar() + "' is not finite");
  return v;
}

long long Parser::getInt(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(n, key, "must be an integer");
  try {
    return n.as<long long>();
  } catch (const YAML::Exception&) {
    fail(n, key, "'" + n.Scalar() + "' is not an integer");
  }
}

bool Parser::getBool(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(n, key, "must be true or false");
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(n, key, "'" + n.Scalar() + "' is not true or false");
  }
}

std::string Parser::getString(const YAML::Node& n, const std::string& key) const {
  if (!n.IsScalar()) fail(n, key, "must be a string");
  return n.Scalar();
}

std::string Parser::getChoice(const YAML::Node& n, const std::string& key,
                              const std::vector<std::string>& choices) const {
  const std::string v = getString(n, key);
  std::string list;
  for (const auto& c : choices) {
    if (c == v) return v;
    list += (list.empty() ? "" : ", ") + c;
  }
  fail(n, key, "'" + v + "' is not one of " + list);
}

void Parser::requireType(const YAML::Node& n, const std::string& key,
                         const std::string& table_path) const {
  if (!n["type"]) {
    fail(n, key + ".type", "missing (" + joinChoices(keyChoices(table_path + ".type")) + ")");
  }
}

std::string Parser::getType(const YAML::Node& n, const std::string& key,
                            const std::string& table_path) const {
  return getChoice(n["type"], key + ".type", keyChoices(table_path + ".type"));
}

Vec2 Parser::getVec2(const YAML::Node& n, const std::string& key) const {
  if (!n.IsSequence() || n.size() != 2) fail(n, key, "must be a list [x, y]");
  return Vec2(getDouble(n[0], key + "[0]"), getDouble(n[1], key + "[1]"));
}

double Parser::getInRange(const YAML::Node& n, const std::string& key, const Range& r) const {
  const double v = getDouble(n, key);
  if (!r.contains(v)) fail(n, key, num(v) + " is out of range: allowed " + r.str());
  return v;
}

Theta Parser::getTheta(const YAML::Node& n, const std::string& key, std::string& name) const {
  if (n.IsScalar()) {
    name = getChoice(n, key, Theta::names());
    return Theta::named(name);
  }
  if (!n.IsMap()) fail(n, key, "must be a θ set name or a map theta1..theta6");
  std::set<std::string> allowed;
  for (const auto& s : Theta::params()) allowed.insert(s.name);
  onlyKeys(n, key, allowed);
  Theta t;
  for (const auto& s : Theta::params()) {
    if (!n[s.name]) fail(n, key + "." + s.name, "missing (give all six of theta1..theta6)");
  }
  applyTable(n, key, Theta::params(), t);
  name = "custom";
  return t;
}

std::string Parser::resolvePath(const std::string& p) const {
  if (!p.empty() && p[0] == '/') return p;
  return base_dir_ + "/" + p;
}

}  // namespace scenario_detail
}  // namespace pioneer_tracking
