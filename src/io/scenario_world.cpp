// The obstacles: a scenario's `world` section and a world file (config/worlds/*.yaml), the same
// format but for `file`.
#include "scenario_parser.hpp"

namespace pioneer_tracking {
namespace scenario_detail {
namespace {

// The points of a segment or polygon, checked by kind.
Shape parsePointShape(const Parser& P, const YAML::Node& o, const std::string& key,
                      const std::string& type) {
  if (!o["points"] || !o["points"].IsSequence()) {
    P.fail(o, key + ".points", "missing (a list of [x, y])");
  }
  std::vector<Vec2> pts;
  for (size_t i = 0; i < o["points"].size(); ++i) {
    pts.push_back(P.getVec2(o["points"][i], key + ".points[" + std::to_string(i) + "]"));
  }
  if (type == "segment") {
    if (pts.size() != 2) P.fail(o["points"], key + ".points", "a segment needs exactly 2 points");
    if ((pts[1] - pts[0]).norm() < 1e-9)
      P.fail(o["points"], key + ".points", "the 2 points must differ");
    return Shape::segment(pts[0], pts[1]);
  }
  if (pts.size() < 3) P.fail(o["points"], key + ".points", "a polygon needs at least 3 points");
  return Shape::polygon(pts);
}

Shape parseShape(const Parser& P, const YAML::Node& o, const std::string& key) {
  const std::string type = P.getType(o, key, "world.obstacles[]");
  auto vec2 = [&](const char* k, const Vec2& def) {
    return o[k] ? P.getVec2(o[k], key + "." + k) : def;
  };
  P.onlyKeys(o, key, sectionKeys("world.obstacles[]", type), " for a " + type);
  if (type == "segment" || type == "polygon") return parsePointShape(P, o, key, type);
  if (type == "box") {
    if (!o["size"]) P.fail(o, key + ".size", "missing ([length, width])");
    const Vec2 size = P.getVec2(o["size"], key + ".size");
    if (!(size.x() > 0.0 && size.y() > 0.0)) P.fail(o["size"], key + ".size", "must be positive");
    const double yaw = o["yaw"] ? P.getDouble(o["yaw"], key + ".yaw") : 0.0;
    return Shape::box(vec2("center", Vec2::Zero()), size.x(), size.y(), yaw);
  }
  if (!o["radius"]) P.fail(o, key + ".radius", "missing");
  const double r = P.getInRange(o["radius"], key + ".radius", Range::positive());
  return Shape::circle(vec2("center", Vec2::Zero()), r);
}

MotionPath parsePath(const Parser& P, const YAML::Node& n, const std::string& key) {
  P.requireMap(n, key);
  MotionPath m;
  P.requireType(n, key, "world.obstacles[].path");
  const std::string type = P.getType(n, key, "world.obstacles[].path");
  P.onlyKeys(n, key, sectionKeys("world.obstacles[].path", type), " for a " + type + " path");
  if (type == "circle") {
    m.kind = MotionPath::Kind::kCircle;
    if (!n["center"]) P.fail(n, key + ".center", "missing");
    if (!n["radius"]) P.fail(n, key + ".radius", "missing");
    m.center = P.getVec2(n["center"], key + ".center");
    m.radius = P.getInRange(n["radius"], key + ".radius", Range::positive());
  } else {
    m.kind = type == "pingpong" ? MotionPath::Kind::kPingPong : MotionPath::Kind::kLoop;
    if (!n["points"] || !n["points"].IsSequence())
      P.fail(n, key + ".points", "missing (a list of [x, y])");
    for (size_t i = 0; i < n["points"].size(); ++i) {
      m.points.push_back(P.getVec2(n["points"][i], key + ".points[" + std::to_string(i) + "]"));
    }
  }
  if (!n["speed"]) P.fail(n, key + ".speed", "missing");
  m.speed = P.getInRange(n["speed"], key + ".speed", Range::positive());
  if (n["phase"]) m.phase = P.getDouble(n["phase"], key + ".phase");
  const std::string problem = m.problem();
  if (!problem.empty()) P.fail(n, key, problem);
  return m;
}

void parseObstacles(const Parser& P, const YAML::Node& list, const std::string& key, World& w) {
  if (!list.IsSequence()) P.fail(list, key, "must be a list of obstacles");
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node o = list[i];
    const std::string k = key + "[" + std::to_string(i) + "]";
    P.requireMap(o, k);
    P.requireType(o, k, "world.obstacles[]");
    Obstacle ob;
    ob.name = o["name"] ? P.getString(o["name"], k + ".name")
                        : "obstacle_" + std::to_string(w.obstacles.size());
    for (const auto& other : w.obstacles) {
      if (other.name == ob.name)
        P.fail(o["name"] ? o["name"] : o, k + ".name", "'" + ob.name + "' is used twice");
    }
    ob.moving = static_cast<bool>(o["path"]);
    ob.shape = parseShape(P, o, k);
    if (ob.moving) ob.path = parsePath(P, o["path"], k + ".path");
    w.obstacles.push_back(ob);
  }
}

}  // namespace

World parseWorldMap(const Parser& P, const YAML::Node& n, const std::string& key,
                    const std::string& default_name) {
  auto sub = [&](const char* k) { return key.empty() ? std::string(k) : key + "." + k; };
  World w;
  w.name = default_name;
  if (n.IsNull()) return w;
  P.requireMap(n, key.empty() ? "world" : key);
  P.onlyKeys(n, key, sectionKeys("world"));
  if (n["file"]) {
    const std::string path = P.resolvePath(P.getString(n["file"], sub("file")));
    try {
      w = loadWorld(path);
    } catch (const ScenarioError& e) {
      P.fail(n["file"], sub("file"), e.what());
    }
  }
  if (n["name"]) w.name = P.getString(n["name"], sub("name"));
  if (n["description"]) w.description = P.getString(n["description"], sub("description"));
  if (n["obstacles"]) parseObstacles(P, n["obstacles"], sub("obstacles"), w);
  return w;
}

}  // namespace scenario_detail
}  // namespace pioneer_tracking
