// The footprint guard: not in the paper. The paper's field steers the controlled point, and the
// stop zone caps the forward speed for what lies ahead of the front; neither looks at the rest of
// the body. A differential-drive robot turning swings its rear and its front corners through an
// annulus around the axle that the laser, looking ahead, does not cover: a turn beside a door
// jamb or a box swung a corner into it, and the bumper held the robot there (pinned: the law kept
// asking for the same turn). The guard moves the footprint along the arc of the command (u, ω)
// over the next `time` seconds and checks it against every known return — the scan's and those
// remembered out of view. A command that would bring the body closer than `margin` to one (and
// closer than it is now: moving away from a contact is never held) is replaced by the first safe
// one of: straight on without the turn (at least the law's desired speed, up to `creep_speed`),
// the turn in place, standing still. Eigen + std only.
#pragma once

#include <vector>

#include "pioneer_tracking/core/geometry.hpp"
#include "pioneer_tracking/core/types.hpp"

namespace pioneer_tracking {

/// True when moving `footprint` (in the frame of `base`, the axle) along the arc of (u, omega)
/// for `time` seconds (checked at a third, two thirds and all of it) brings it closer than
/// `margin` to one of `points` (world frame) while also closer than it is now. Points out of the
/// motion's reach are skipped on their squared distance. Never throws; non-finite input holds
/// nothing (false).
bool motionBringsInto(const Shape& footprint, const Pose2& base, double u, double omega,
                      double time, const std::vector<Vec2>& points, double margin);

/// The guarded command (see above): `c` when it is safe, else straight on at
/// max(c.u, min(creep_speed, wanted_u)) when that is, else the turn alone, else zero.
/// `forward_blocked`: the stop zone holds the front (no forward speed is offered then).
Command footprintGuard(const Shape& footprint, const Pose2& base, const Command& c, double wanted_u,
                       bool forward_blocked, double time, const std::vector<Vec2>& points,
                       double margin, double creep_speed, bool& held);

}  // namespace pioneer_tracking
