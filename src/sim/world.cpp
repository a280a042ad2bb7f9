#include "pioneer_tracking/sim/world.hpp"

#include <cmath>
#include <sstream>

namespace pioneer_tracking {

namespace {
double loopLength(const std::vector<Vec2>& p) {
  double l = 0.0;
  for (size_t i = 0; i < p.size(); ++i) l += (p[(i + 1) % p.size()] - p[i]).norm();
  return l;
}
}  // namespace

double MotionPath::length() const {
  switch (kind) {
    case Kind::kPingPong:
      return points.size() == 2 ? (points[1] - points[0]).norm() : 0.0;
    case Kind::kCircle:
      return 2.0 * M_PI * radius;
    case Kind::kLoop:
      return loopLength(points);
  }
  return 0.0;
}

std::string MotionPath::problem() const {
  if (!std::isfinite(speed) || speed <= 0.0) return "speed must be > 0";
  if (!std::isfinite(phase)) return "phase must be finite";
  switch (kind) {
    case Kind::kPingPong:
      if (points.size() != 2) return "a pingpong path needs exactly 2 points";
      if (length() < 1e-9) return "the 2 points of a pingpong path must differ";
      break;
    case Kind::kCircle:
      if (!std::isfinite(radius) || radius <= 0.0) return "a circle path needs radius > 0";
      if (!center.allFinite()) return "the centre must be finite";
      break;
    case Kind::kLoop:
      if (points.size() < 2) return "a loop path needs at least 2 waypoints";
      for (size_t i = 0; i < points.size(); ++i) {
        if ((points[(i + 1) % points.size()] - points[i]).norm() < 1e-9) {
          return "consecutive waypoints of a loop must differ";
        }
      }
      break;
  }
  for (const auto& p : points) {
    if (!p.allFinite()) return "points must be finite";
  }
  return "";
}

Pose2 MotionPath::at(double t) const {
  const double L = length();
  switch (kind) {
    case Kind::kPingPong: {
      const Vec2 dir = (points[1] - points[0]) / L;
      const double arg = 2.0 * speed * t / L + phase;
      const double s = 0.5 * L * (1.0 - std::cos(arg));
      const Vec2 p = points[0] + s * dir;
      // Heading: the direction of motion (sin(arg) > 0 means toward points[1]).
      const double yaw = std::atan2(dir.y(), dir.x()) + (std::sin(arg) >= 0.0 ? 0.0 : M_PI);
      return {p.x(), p.y(), yaw};
    }
    case Kind::kCircle: {
      const double th = (speed * t + phase) / radius;
      return {center.x() + radius * std::cos(th), center.y() + radius * std::sin(th),
              th + M_PI / 2.0};
    }
    case Kind::kLoop: {
      double s = std::fmod(speed * t + phase, L);
      if (s < 0.0) s += L;
      for (size_t i = 0; i < points.size(); ++i) {
        const Vec2 a = points[i], b = points[(i + 1) % points.size()];
        const double l = (b - a).norm();
        if (s <= l || i + 1 == points.size()) {
          const Vec2 d = (b - a) / l;
          const Vec2 p = a + std::min(s, l) * d;
          return {p.x(), p.y(), std::atan2(d.y(), d.x())};
        }
        s -= l;
      }
      break;
    }
  }
  return {};
}

Vec2 MotionPath::velocity(double t) const {
  const Pose2 p = at(t);
  const Vec2 dir(std::cos(p.yaw), std::sin(p.yaw));
  switch (kind) {
    case Kind::kPingPong: {
      const double arg = 2.0 * speed * t / length() + phase;
      return speed * std::abs(std::sin(arg)) * dir;
    }
    case Kind::kCircle:
    case Kind::kLoop:
      return speed * dir;
  }
  return Vec2::Zero();
}

Shape Obstacle::shapeAt(double t) const { return moving ? shape.transformed(path.at(t)) : shape; }

Vec2 Obstacle::velocityAt(double t) const { return moving ? path.velocity(t) : Vec2::Zero(); }

void World::shapesAt(double t, std::vector<Shape>& out) const {
  out.clear();
  out.reserve(obstacles.size());
  for (const auto& o : obstacles) out.push_back(o.shapeAt(t));
}

double World::maxObstacleSpeed() const {
  double m = 0.0;
  for (const auto& o : obstacles) {
    if (o.moving) m = std::max(m, o.path.speed);
  }
  return m;
}

std::vector<std::string> World::checkAssumptionA3(double u_max) const {
  std::vector<std::string> w;
  for (const auto& o : obstacles) {
    if (o.moving && o.path.speed > 0.8 * u_max) {
      std::ostringstream os;
      os << "moving obstacle '" << o.name << "' at " << o.path.speed
         << " m/s breaks the paper's assumption A3 (at most 80 % of u_max = " << 0.8 * u_max
         << " m/s)";
      w.push_back(os.str());
    }
  }
  return w;
}

}  // namespace pioneer_tracking
