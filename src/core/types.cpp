#include "pioneer_tracking/core/types.hpp"

#include <cmath>

#include "pioneer_tracking/core/angles.hpp"

namespace pioneer_tracking {

bool State::isFinite() const {
  return std::isfinite(x) && std::isfinite(y) && std::isfinite(psi) && std::isfinite(u) &&
         std::isfinite(omega);
}

bool Command::isFinite() const { return std::isfinite(u) && std::isfinite(omega); }

Vec2 axleFromControlledPoint(const State& s, double a) {
  return {s.x - a * std::cos(s.psi), s.y - a * std::sin(s.psi)};
}

Vec2 controlledPointFromAxle(const Vec2& axle, double psi, double a) {
  return {axle.x() + a * std::cos(psi), axle.y() + a * std::sin(psi)};
}

double wrapToPi(double angle) {
  if (!std::isfinite(angle)) return angle;
  // std::remainder gives [-π, π]; fold +π onto -π so the interval is half-open.
  double w = std::remainder(angle, 2.0 * M_PI);
  if (w >= M_PI) w -= 2.0 * M_PI;
  return w;
}

}  // namespace pioneer_tracking
