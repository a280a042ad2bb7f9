#include "pioneer_tracking/core/footprint_guard.hpp"

#include <algorithm>
#include <cmath>

namespace pioneer_tracking {

bool motionBringsInto(const Shape& footprint, const Pose2& base, double u, double omega,
                      double time, const std::vector<Vec2>& points, double margin) {
  if (!(std::isfinite(u) && std::isfinite(omega) && std::isfinite(time) && time > 0.0 &&
        std::isfinite(base.x) && std::isfinite(base.y) && std::isfinite(base.yaw) &&
        std::isfinite(margin)) ||
      (u == 0.0 && omega == 0.0))
    return false;
  // The body's poses along the arc, in the frame of the body now: (dx, dy, θ) at τ = time·k/3.
  constexpr int kSteps = 3;
  double px[kSteps], py[kSteps], pc[kSteps], ps[kSteps];
  for (int k = 0; k < kSteps; ++k) {
    const double tau = time * (k + 1) / kSteps, th = omega * tau;
    if (std::abs(omega) > 1e-9) {
      px[k] = u * std::sin(th) / omega;
      py[k] = u * (1.0 - std::cos(th)) / omega;
    } else {
      px[k] = u * tau;
      py[k] = 0.0;
    }
    pc[k] = std::cos(th);
    ps[k] = std::sin(th);
  }
  const double m = std::max(margin, 0.0);
  // Every point of the footprint lies within |c| + r of the axle (its enclosing circle).
  Vec2 bc;
  double br = 0.0;
  footprint.boundingCircle(bc, br);
  const double reach = bc.norm() + br + std::abs(u) * time + m;
  const Vec2 origin(base.x, base.y);
  const double c = std::cos(base.yaw), s = std::sin(base.yaw);
  for (const Vec2& p : points) {
    const Vec2 d = p - origin;
    if (!d.allFinite() || d.squaredNorm() > reach * reach) continue;
    const Vec2 q(c * d.x() + s * d.y(), -s * d.x() + c * d.y());  // in the body's frame now
    const double now = distanceToPoint(footprint, q);
    for (int k = 0; k < kSteps; ++k) {
      // ... and as the moved body sees it: R(−θ)(q − (dx, dy)).
      const double ex = q.x() - px[k], ey = q.y() - py[k];
      const Vec2 moved(pc[k] * ex + ps[k] * ey, -ps[k] * ex + pc[k] * ey);
      const double after = distanceToPoint(footprint, moved);
      if (after < m && after < now - 1e-9) return true;
    }
  }
  return false;
}

Command footprintGuard(const Shape& footprint, const Pose2& base, const Command& c, double wanted_u,
                       bool forward_blocked, double time, const std::vector<Vec2>& points,
                       double margin, double creep_speed, bool& held) {
  held = false;
  if (!(time > 0.0) || !motionBringsInto(footprint, base, c.u, c.omega, time, points, margin))
    return c;
  held = true;
  const double want = std::isfinite(wanted_u) ? wanted_u : 0.0;
  const Command straight{
      forward_blocked ? std::min(c.u, 0.0) : std::max(c.u, std::min(creep_speed, want)), 0.0};
  if (!motionBringsInto(footprint, base, straight.u, 0.0, time, points, margin)) return straight;
  const Command turn{0.0, c.omega};
  if (!motionBringsInto(footprint, base, 0.0, c.omega, time, points, margin)) return turn;
  return Command{};
}

}  // namespace pioneer_tracking
