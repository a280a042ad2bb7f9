// The obstacles: a scenario's `world` section and a world file (config/worlds/*.yaml), the same
// format but for `file`.
#include "scenario_parser.hpp"

namespace pioneer_tracking {
namespace scenario_detail {
namespace {

// `k`: a list of [x, y] (PATH.k[i] in messages).
std::vector<Vec2> readPoints(const Section& o, const std::string& k) {
  if (!o.has(k) || !o[k].IsSequence()) {
    o.parser().fail(o.node(), o.key(k), "missing (a list of [x, y])");
  }
  std::vector<Vec2> pts;
  for (size_t i = 0; i < o[k].size(); ++i) {
    pts.push_back(o.parser().getVec2(o[k][i], o.key(k) + "[" + std::to_string(i) + "]"));
  }
  return pts;
}

// The points of a segment or polygon, checked by kind.
Shape parsePointShape(const Section& o, const std::string& type) {
  const std::vector<Vec2> pts = readPoints(o, "points");
  if (type == "segment") {
    if (pts.size() != 2) o.fail("points", "a segment needs exactly 2 points");
    if ((pts[1] - pts[0]).norm() < 1e-9) o.fail("points", "the 2 points must differ");
    return Shape::segment(pts[0], pts[1]);
  }
  if (pts.size() < 3) o.fail("points", "a polygon needs at least 3 points");
  return Shape::polygon(pts);
}

Shape parseShape(const Parser& P, const YAML::Node& n, const std::string& key) {
  const std::string type = P.getType(n, key, "world.obstacles[]");
  P.onlyKeys(n, key, sectionKeys("world.obstacles[]", type), " for a " + type);
  const Section o(P, n, key);
  if (type == "segment" || type == "polygon") return parsePointShape(o, type);
  Vec2 center = Vec2::Zero();
  if (type == "box") {
    o.require("size", "[length, width]");
    Vec2 size;
    o.read("size", size);
    if (!(size.x() > 0.0 && size.y() > 0.0)) o.fail("size", "must be positive");
    double yaw = 0.0;
    o.read("yaw", yaw);
    o.read("center", center);
    return Shape::box(center, size.x(), size.y(), yaw);
  }
  o.require("radius");
  double r = 0.0;
  o.readInRange("radius", r, Range::positive());
  o.read("center", center);
  return Shape::circle(center, r);
}

MotionPath parsePath(const Parser& P, const YAML::Node& n, const std::string& key) {
  P.requireMap(n, key);
  MotionPath m;
  P.requireType(n, key, "world.obstacles[].path");
  const std::string type = P.getType(n, key, "world.obstacles[].path");
  P.onlyKeys(n, key, sectionKeys("world.obstacles[].path", type), " for a " + type + " path");
  const Section p(P, n, key);
  if (type == "circle") {
    m.kind = MotionPath::Kind::kCircle;
    p.require("center");
    p.require("radius");
    p.read("center", m.center);
    p.readInRange("radius", m.radius, Range::positive());
  } else {
    m.kind = type == "pingpong" ? MotionPath::Kind::kPingPong : MotionPath::Kind::kLoop;
    m.points = readPoints(p, "points");
  }
  p.require("speed");
  p.readInRange("speed", m.speed, Range::positive());
  p.read("phase", m.phase);
  const std::string problem = m.problem();
  if (!problem.empty()) P.fail(n, key, problem);
  return m;
}

void parseObstacles(const Parser& P, const YAML::Node& list, const std::string& key, World& w) {
  if (!list.IsSequence()) P.fail(list, key, "must be a list of obstacles");
  for (size_t i = 0; i < list.size(); ++i) {
    const YAML::Node n = list[i];
    const std::string k = key + "[" + std::to_string(i) + "]";
    P.requireMap(n, k);
    P.requireType(n, k, "world.obstacles[]");
    const Section o(P, n, k);
    Obstacle ob;
    ob.name = "obstacle_" + std::to_string(w.obstacles.size());
    o.read("name", ob.name);
    for (const auto& other : w.obstacles) {
      if (other.name == ob.name)
        P.fail(o.has("name") ? o["name"] : n, o.key("name"), "'" + ob.name + "' is used twice");
    }
    ob.moving = o.has("path");
    ob.shape = parseShape(P, n, k);
    if (ob.moving) ob.path = parsePath(P, o["path"], o.key("path"));
    w.obstacles.push_back(ob);
  }
}

}  // namespace

World parseWorldMap(const Parser& P, const YAML::Node& n, const std::string& key,
                    const std::string& default_name) {
  World w;
  w.name = default_name;
  if (n.IsNull()) return w;
  P.requireMap(n, key.empty() ? "world" : key);
  P.onlyKeys(n, key, sectionKeys("world"));
  const Section s(P, n, key);
  std::string file;
  if (s.read("file", file)) {
    try {
      w = loadWorld(P.resolvePath(file));
    } catch (const ScenarioError& e) {
      s.fail("file", e.what());
    }
  }
  s.read("name", w.name);
  s.read("description", w.description);
  if (s.has("obstacles")) parseObstacles(P, s["obstacles"], s.key("obstacles"), w);
  return w;
}

}  // namespace scenario_detail
}  // namespace pioneer_tracking
