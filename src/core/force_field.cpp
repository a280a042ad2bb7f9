#include "pioneer_tracking/core/force_field.hpp"

#include <algorithm>
#include <cmath>

#include "pioneer_tracking/core/angles.hpp"

namespace pioneer_tracking {

const ParamTable<ForceFieldParams>& ForceFieldParams::params() {
  using P = ForceFieldParams;
  static const ParamTable<P> table = [] {
    ParamTable<P> t = {
        makeParam("enabled", &P::enabled, Range{}, "",
                  "run the avoidance (false: the reference and the stop zone only)"),
        makeEnumParam("method", &P::method, avoidanceMethodNames(),
                      "force_field (the paper's, Section 4), or a baseline: potential_field "
                      "(Khatib 1986), dwa (Fox, Burgard, Thrun 1997)"),
        makeParam("d", &P::d, Range::openClosed(0.0, 5.0), "m",
                  "eq. (16) d: minimum contact-free distance, robot centre to a laser return"),
        makeParam("D", &P::D, Range::openClosed(0.0, 10.0), "m",
                  "eq. (16) D: the zone where the force field acts (> d)"),
        makeParam("c_f", &P::c_f, Range::openClosed(0.0, 100.0), "",
                  "eq. (16) c_f: coverage constant of the force field"),
        makeParam("rho", &P::rho, Range::openClosed(0.0, 1.0), "", "eq. (17) rho, in (0, 1]"),
        makeParam("sigma", &P::sigma, Range::open(0.0, 1.0), "",
                  "eq. (18) sigma: speed scale of the modified desired point while avoiding"),
        makeParam("alpha_max", &P::alpha_max, Range::openClosed(0.0, M_PI), "rad",
                  "bound of |F| used as the rotation angle alpha (and its value at dist <= d)"),
        makeParam("guard_band", &P::guard_band, Range::closed(0.0, 5.0), "m",
                  "|F| rises linearly to alpha_max over the last guard_band before d, whatever "
                  "the speed"),
        makeParam("escape", &P::escape, Range{}, "",
                  "the distn +-pi/2 escape from V-shaped obstacles (Fig. 10)"),
        makeParam("escape_cone", &P::escape_cone, Range::openClosed(0.0, M_PI / 2.0), "rad",
                  "half-angle around the normal direction in which distn looks"),
        makeParam("t_look", &P::t_look, Range::closed(0.0, 60.0), "s",
                  "cosine test: the desired point P_d is the reference this far ahead"),
        makeParam("way_width", &P::way_width, Range::openClosed(0.0, 10.0), "m",
                  "a return is in the way only this close to the straight path to P_d"),
        makeParam("release_cos", &P::release_cos, Range::closed(-1.0, 1.0), "",
                  "avoidance ends when every near return has cos(phi) >= this"),
        makeParam("zone_hysteresis", &P::zone_hysteresis, Range::closed(0.0, 5.0), "m",
                  "returns within D + this keep an avoidance going"),
        makeParam("min_hold", &P::min_hold, Range::closed(0.0, 60.0), "s", "shortest avoidance"),
        makeParam("tie_angle", &P::tie_angle, Range::closed(0.0, M_PI / 2.0), "rad",
                  "an obstacle this close to dead ahead keeps the side chosen (first: left)"),
        makeParam("return_distance", &P::return_distance, Range::openClosed(0.0, 10.0), "m",
                  "after avoiding, back on the trajectory when the error is below this"),
        makeParam("end_distance", &P::end_distance, Range::openClosed(0.0, 10.0), "m",
                  "paced: after the trajectory's end, back on it once the error is below this "
                  "(settled or not: nothing is counted after the end)"),
        makeParam("dynamic", &P::dynamic, Range{}, "",
                  "moving obstacles: predicted distance (eq. 21) and passing behind them"),
        makeParam("predict_time", &P::predict_time, Range::closed(0.0, 10.0), "s",
                  "Tp of eq. (21): how far ahead a moving obstacle's distance is predicted"),
        makeParam("min_speed", &P::min_speed, Range::closed(0.0, 5.0), "m/s",
                  "eq. (18): while the reference rests, P_d is approached at its last speed, "
                  "at least this"),
        makeEnumParam(
            "variant", &P::variant, fieldVariantNames(),
            "paced: sigma_k a function of the force F_k (1 at F_k = 0), F_k from the current "
            "scan, ends at F_k = 0 and cos(phi) >= 0, catches up at up to u_max, gives "
            "way to movers coming at the robot; held: the earlier reading (sigma for the "
            "whole avoidance, as Table I and the V shape were reproduced)"),
        makeParam("sigma_force", &P::sigma_force, Range::openClosed(0.0, M_PI), "rad",
                  "paced: sigma_k = 1 - (1 - sigma) min(1, F_k / sigma_force), F_k the force of "
                  "eq. (16) as an angle"),
        makeParam("force_cone", &P::force_cone, Range::openClosed(0.0, M_PI), "rad",
                  "paced: only returns of the current scan within this bearing of the heading "
                  "make the force F_k (pi: the whole scan)"),
        makeParam("force_memory", &P::force_memory, Range{}, "",
                  "paced: the returns remembered out of view make the force F_k too (false: "
                  "the current scan only)"),
        makeParam("catch_up", &P::catch_up, Range::closed(0.0, 1.0), "",
                  "paced: the modified point makes up lost time toward x_d at up to this x u_max "
                  "(Remark 8; 0: the reference's own step)"),
        makeParam(
            "leash", &P::leash, Range::openClosed(0.0, 10.0), "m",
            "paced: ... but faster than the reference only while at most this far ahead "
            "of the robot along its way to x_d (a point behind or beside it always catches up)"),
        makeParam("give_way", &P::give_way, Range{}, "",
                  "paced: give way to a mover whose predicted path meets the robot's"),
        makeParam("give_way_time", &P::give_way_time, Range::closed(0.0, 30.0), "s",
                  "give way to a meeting predicted within this time"),
        makeParam("give_way_confirm", &P::give_way_confirm, Range::closed(1, 100), "",
                  "... a new meeting predicted in this many consecutive cycles (1: at once; a "
                  "track's velocity glitches for a scan or two)"),
        makeParam("give_way_width", &P::give_way_width, Range::openClosed(0.0, 5.0), "m",
                  "giving way: lateral distance of the controlled point from the mover's centre"),
        makeParam("give_way_angle", &P::give_way_angle, Range::closed(0.0, M_PI / 2.0), "rad",
                  "giving way: only to a mover heading within this of straight at the robot's "
                  "way (crossing movers are passed behind)"),
        makeParam("yield", &P::yield, Range{}, "",
                  "giving way without the room for it: wait as far aside as there is room "
                  "(false: leave it to the force field)"),
        makeParam("yield_speed", &P::yield_speed, Range::closed(0.0, 5.0), "m/s",
                  "giving way without the room for it: the modified point moves at most this "
                  "fast"),
        makeParam("lane_angle", &P::lane_angle, Range::open(0.0, M_PI / 2.0), "rad",
                  "giving way: the lane change to the side at most this far off the way"),
        makeParam("wall_margin", &P::wall_margin, Range::closed(0.0, 5.0), "m",
                  "giving way: no closer than this to a static return at the side"),
        makeParam("cross_hold", &P::cross_hold, Range{}, "",
                  "paced: a mover crossing ahead - the modified point waits short of the band "
                  "it sweeps until it has passed (passing behind it, Section 4.2)"),
        makeParam("cross_margin", &P::cross_margin, Range::closed(0.0, 2.0), "m",
                  "... this far from that band (its radius + the body's half-width)"),
        makeParam("give_way_clearance", &P::give_way_clearance, Range::closed(0.0, 1.0), "m",
                  "giving way where give_way_width and wall_margin do not fit: the body's edges "
                  "at least this far from the mover and the wall (the free width shared in "
                  "their proportion)"),
    };
    for (auto& s : nestParams(ObstacleParams::params(), "obstacles/", &P::obstacles))
      t.push_back(s);
    for (auto& s : nestParams(TrackingParams::params(), "tracking/", &P::tracking)) t.push_back(s);
    for (auto& s :
         nestParams(PotentialFieldParams::params(), "potential_field/", &P::potential_field))
      t.push_back(s);
    for (auto& s : nestParams(DwaParams::params(), "dwa/", &P::dwa)) t.push_back(s);
    return t;
  }();
  return table;
}

ParamErrors ForceFieldParams::validate() const {
  ParamErrors e = validateTable(*this, params());
  for (const auto& x : dwa.validate())  // the cross-parameter rule (the table has the rest)
    if (x.name == "step" && !x.reason.empty())
      e.push_back({"dwa/step", x.value, x.allowed, x.reason});
  if (!(d < D))
    e.push_back({"D", formatValue(D), "> d", "must be greater than d = " + formatValue(d)});
  return e;
}

const std::vector<std::string>& fieldVariantNames() {
  static const std::vector<std::string> names = {"paced", "held"};
  return names;
}

const char* toString(AvoidanceMode m) {
  switch (m) {
    case AvoidanceMode::kDisabled:
      return "disabled";
    case AvoidanceMode::kFree:
      return "free";
    case AvoidanceMode::kAvoiding:
      return "avoiding";
    case AvoidanceMode::kReturning:
      return "returning";
  }
  return "?";
}

ForceField::ForceField(const ForceFieldParams& params) : params_(params) {
  throwIfInvalid(params_.validate());
  reset();
}

ParamErrors ForceField::setParams(const ForceFieldParams& p) {
  ParamErrors e = p.validate();
  if (e.empty()) {
    params_ = p;
    if (!p.enabled) mode_ = AvoidanceMode::kDisabled;
    if (p.enabled && mode_ == AvoidanceMode::kDisabled) mode_ = AvoidanceMode::kFree;
  }
  return e;
}

void ForceField::reset() {
  mode_ = params_.enabled ? AvoidanceMode::kFree : AvoidanceMode::kDisabled;
  side_ = 0;
  pocket_ = false;
  last_error_ = kInf;
  t_enter_ = 0.0;
  last_step_ = 0.0;
  xd_alpha_ = Vec2::Zero();
  gw_side_ = 0;
  gw_offset_ = 0.0;
  gw_until_ = -kInf;
  gw_yield_ = false;
  gw_track_ = -1;
  gw_pending_track_ = -1;
  gw_pending_count_ = 0;
}

namespace {

// cos of the angle at P_o in the triangle P_r P_d P_o; −1 (in the way) when P_o coincides with
// either corner.
double cosPhi(const Vec2& pr, const Vec2& pd, const Vec2& po) {
  const Vec2 a = pr - po, b = pd - po;
  const double na = a.norm(), nb = b.norm();
  if (na < 1e-9 || nb < 1e-9) return -1.0;
  return a.dot(b) / (na * nb);
}

// Whether any cluster of `obs` is a confirmed mover.
bool hasMover(const ObstacleSet& obs) {
  for (const ObstacleCluster& c : obs.clusters)
    if (c.moving) return true;
  return false;
}

Vec2 rotate(const Vec2& v, double ang) {
  const double c = std::cos(ang), s = std::sin(ang);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

}  // namespace

bool ForceField::giveWay(double t, const State& x, const ReferencePair& ref, const ObstacleSet& obs,
                         double period, const Vec2& vr) {
  // The robot's way: the reference's direction (its heading when the reference rests).
  Vec2 dir = ref.next - ref.now;
  const double vref = dir.norm() / period;
  if (vref < 1e-3)
    dir = Vec2(std::cos(x.psi), std::sin(x.psi));
  else
    dir /= dir.norm();
  const int track_before = gw_track_;
  GiveWayMeeting m = nearestMeeting(x.position(), ref, obs, dir, vr);
  // A new threat counts once predicted in give_way_confirm consecutive cycles: a track's velocity
  // glitches for a scan or two (a box turning shows the laser another face, and its centre
  // jumps), and with a longer tracking range such a glitch made a Pioneer on a parallel circle
  // 2.4 m away a mover coming at the robot.
  if (m.threat && gw_side_ == 0) {
    gw_pending_count_ = gw_track_ == gw_pending_track_ ? gw_pending_count_ + 1 : 1;
    gw_pending_track_ = gw_track_;
    if (gw_pending_count_ < params_.give_way_confirm) {
      m.threat = false;
      gw_track_ = track_before;
    }
  } else if (!m.threat) {
    gw_pending_count_ = 0;
    gw_pending_track_ = -1;
  }
  if (m.threat && !takeGiveWaySide(t, x, ref, obs, dir, vref, m)) return false;
  if (gw_side_ != 0 && t > gw_until_) {
    gw_side_ = 0;
    gw_offset_ = 0.0;
    gw_yield_ = false;
  }
  return gw_side_ != 0;
}

ForceField::GiveWayMeeting ForceField::nearestMeeting(const Vec2& pr, const ReferencePair& ref,
                                                      const ObstacleSet& obs, const Vec2& dir,
                                                      const Vec2& vr) {
  const ForceFieldParams& p = params_;
  const Vec2 left(-dir.y(), dir.x());
  // The nearest predicted meeting with a mover coming at the robot: closest approach, at the
  // robot's own velocity (a robot that stopped aside is not where the reference is), within
  // give_way_time and closer than give_way_width + the mover's radius; the mover heading against
  // the robot's way (crossings are passed behind, Section 4.2). A mover given way to stays a
  // threat until it is past the robot.
  GiveWayMeeting m;
  for (const ObstacleCluster& c : obs.clusters) {
    if (!c.moving || c.size() == 0) continue;
    const Vec2 vo = c.velocity;
    // Coming at the robot: heading within give_way_angle of the robot's way, against it.
    if (vo.norm() < 1e-9 || -vo.dot(dir) < std::cos(p.give_way_angle) * vo.norm()) continue;
    const Vec2 r = c.centre - pr, w = vo - vr;
    const double w2 = w.squaredNorm();
    const double width = p.give_way_width + c.radius;
    double tc = w2 > 1e-6 ? -r.dot(w) / w2 : 0.0;
    const bool known = gw_side_ != 0 && c.track == gw_track_;
    const bool ahead = r.dot(dir) > -c.radius;  // not yet past the controlled point
    if (known && ahead) {
      tc = std::max(tc, 0.0);
    } else {
      if (tc <= 0.0 || tc > p.give_way_time) continue;
      if ((r + w * tc).norm() >= width) continue;
    }
    if (tc < m.best_t) {
      m.best_t = tc;
      m.threat = true;
      gw_track_ = c.track;
      // Its lateral place, from the reference's path: where it is now (a person walking at the
      // robot keeps to its lane; the lateral part of a 2-s prediction is mostly velocity noise).
      m.mover_lat = (c.centre - ref.now).dot(left);
      m.need = width;
      m.radius = c.radius;
      m.mover_at = c.centre;
      m.mover_reach = c.radius + 0.3;
    }
  }
  return m;
}

bool ForceField::takeGiveWaySide(double t, const State& x, const ReferencePair& ref,
                                 const ObstacleSet& obs, const Vec2& dir, double vref,
                                 const GiveWayMeeting& m) {
  const ForceFieldParams& p = params_;
  const Vec2 pr = x.position();
  const Vec2 left(-dir.y(), dir.x());
  // Room at each side of the reference's path: the static returns of the current scan ahead
  // (within the meeting's distance + 1 m) and beside the robot.
  // A squeezed place (placeBeside) must stay clear for longer: its lane is checked 1.5 m further
  // and only a wall may bound it.
  double room_l = kInf, room_r = kInf;
  double far_l = kInf, far_r = kInf;    // the same, up to 1.5 m further ahead
  bool wall_l = false, wall_r = false;  // the nearest return of that side (far) is a wall's
  const double ahead = std::max(vref, x.u) * m.best_t + 1.5;
  for (std::size_t i = 0; i < obs.points.size(); ++i) {
    // Not the mover given way to (also where it is not tracked as moving: merged with a wall
    // close by); other movers do bound the room — giving way to one Pioneer in the paper's
    // corridor took the robot into the other's lane.
    if ((obs.points[i] - m.mover_at).norm() < m.mover_reach) continue;
    const Vec2 v = obs.points[i] - pr;
    const double along = v.dot(dir);
    if (along < -0.3 || along > ahead + 1.5) continue;
    const double lat = (obs.points[i] - ref.now).dot(left);
    if (lat == 0.0) continue;
    const std::size_t ci = i < obs.cluster.size() ? obs.cluster[i] : obs.clusters.size();
    const bool wall = ci < obs.clusters.size() && obs.clusters[ci].wall;
    double& room = lat > 0.0 ? room_l : room_r;
    double& far = lat > 0.0 ? far_l : far_r;
    bool& far_wall = lat > 0.0 ? wall_l : wall_r;
    if (along <= ahead) room = std::min(room, std::abs(lat));
    if (std::abs(lat) < far) {
      far = std::abs(lat);
      far_wall = wall;
    }
  }
  const GiveWayPlace place_l = placeBeside(+1, m, room_l, wall_l ? far_l : -kInf),
                     place_r = placeBeside(-1, m, room_r, wall_r ? far_r : -kInf);
  int side = 0;
  if (gw_side_ != 0) {
    side = gw_side_;  // the side taken is kept for this meeting (crossing back is the danger)
  } else if (place_l.fits && place_r.fits) {
    side = place_l.spare > place_r.spare ? +1 : -1;  // the side with more room to spare
  } else if (place_l.fits) {
    side = +1;
  } else if (place_r.fits) {
    side = -1;
  } else {  // no room: as far out of its way as the room allows, and wait there
    side = room_l - m.mover_lat > m.mover_lat + room_r ? +1 : -1;
  }
  const bool ok_l = place_l.fits, ok_r = place_r.fits;
  const double hi = room_l - p.wall_margin, lo = -(room_r - p.wall_margin);
  gw_yield_ = side > 0 ? !ok_l : !ok_r;
  if (gw_yield_ && !p.yield) {
    // No room on the side to give way to: left to the force field (eq. 16 with dpred, the
    // pass-behind rule). Waiting as far aside as there was room stood the robot in the path of
    // the Pioneers of the paper's corridor, which ran into it (6 of 10 lab seeds).
    gw_side_ = 0;
    gw_offset_ = 0.0;
    gw_yield_ = false;
    gw_until_ = -kInf;
    return false;
  }
  const double target = side > 0 ? (ok_l ? place_l.y : hi) : (ok_r ? place_r.y : lo);
  // Never less of a shift than already taken for this meeting (no creeping back into it).
  if (gw_side_ == side)
    gw_offset_ = side > 0 ? std::max(gw_offset_, target) : std::min(gw_offset_, target);
  else
    gw_offset_ = target;
  // … but never toward the mover's side of the path.
  gw_offset_ = side > 0 ? std::max(gw_offset_, 0.0) : std::min(gw_offset_, 0.0);
  gw_side_ = side;
  // Held until the mover is predicted past (the closest approach + 1.5 s): close by, a person
  // beside a wall merges with it in the scan and is no longer tracked as moving.
  gw_until_ = std::max(gw_until_, t + m.best_t + 1.5);
  return true;
}

ForceField::GiveWayPlace ForceField::placeBeside(int s, const GiveWayMeeting& m, double wall,
                                                 double squeeze_wall) const {
  const ForceFieldParams& p = params_;
  const double hw = body_half_width_;
  // Unsigned, from the mover's edge on side s to the wall: the free width E beside the body.
  const double edge = s * m.mover_lat + m.radius;
  const double free_width = wall - edge - 2.0 * hw;
  // The clearances wanted at the body's edges: give_way_width (from the mover's edge to the
  // controlled point) and wall_margin, less the half-width.
  const double want_m = std::max(0.0, p.give_way_width - hw);
  const double want_w = std::max(0.0, p.wall_margin - hw);
  GiveWayPlace out;
  out.spare = free_width - 2.0 * p.give_way_clearance;
  double gap_m = want_m;  // the clearance kept to the mover
  if (free_width < want_m + want_w) {
    // Squeezed only along a wall: beside a box or a pillar the field turns the point off its
    // place (seen: between a Pioneer and a box of the paper's corridor, into the slot behind it).
    const double squeeze_width = squeeze_wall - edge - 2.0 * hw;
    out.spare = squeeze_width - 2.0 * p.give_way_clearance;
    if (out.spare < 0.0) return out;
    const double share = want_m + want_w > 0.0 ? want_m / (want_m + want_w) : 0.5;
    gap_m = std::clamp(share * squeeze_width, p.give_way_clearance,
                       squeeze_width - p.give_way_clearance);
  }
  out.fits = true;
  out.y = s * (edge + hw + gap_m);
  return out;
}

ForceFieldOutput ForceField::step(double t, const State& x, const ReferencePair& ref,
                                  const Vec2& look, const ObstacleSet& obs, double u_max,
                                  double period, double a) {
  ForceFieldOutput out;
  out.reference = ref;
  out.look = look;
  if (!params_.enabled) {
    mode_ = AvoidanceMode::kDisabled;
    out.mode = mode_;
    return out;
  }
  if (mode_ == AvoidanceMode::kDisabled) mode_ = AvoidanceMode::kFree;
  const ForceFieldParams& p = params_;
  const bool paced = p.variant == FieldVariant::kPaced;
  // The paper's robot position (x_k, y_k) is the controlled point of eq. (1).
  const Vec2 pr = x.position();
  const bool sane = x.isFinite() && ref.now.allFinite() && ref.next.allFinite() &&
                    look.allFinite() && std::isfinite(t) && std::isfinite(a);
  if (!sane) {  // nothing to decide on: keep the state, pass the reference through
    out.mode = mode_;
    out.excluded = mode_ == AvoidanceMode::kAvoiding || mode_ == AvoidanceMode::kReturning;
    return out;
  }
  // (ux, uy) of eq. (21): the velocity of the controlled point (paced; held: the axle's).
  const Vec2 head(std::cos(x.psi), std::sin(x.psi));
  const Vec2 vr =
      paced ? Vec2(x.u * head + a * x.omega * Vec2(-head.y(), head.x())) : Vec2(x.u * head);
  bool start = false, hold = false;
  const std::size_t nearest = eq21Nearest(x, look, obs, vr, start, hold, out);
  // Paced: |F| > 0 (eq. 16) — the field acts; giving way to a mover coming at the robot.
  const bool field_on = out.dist <= p.D || out.dist_now <= p.d;
  const bool giving = paced && p.give_way && p.dynamic && giveWay(t, x, ref, obs, period, vr);
  // A mover crossing ahead that the robot would meet in its band: wait short of it.
  const Vec2 way = ref.next - ref.now;
  const Vec2 dir = way.norm() > 1e-9 ? Vec2(way / way.norm()) : head;
  const double cross_limit = paced && p.cross_hold && p.dynamic && !giving
                                 ? crossingLimit(pr, dir, std::max(x.u, 0.0), obs)
                                 : kInf;
  const bool crossing = cross_limit < p.D + p.t_look * std::max(x.u, 0.0);
  updateMode(t, pr, ref, start || giving || crossing,
             hold || crossing || (paced && (field_on || giving)), out);
  if (mode_ != AvoidanceMode::kAvoiding) return out;

  if (field_on) out.force = eq16Force(x.u, u_max, out.dist, out.dist_now);
  eq19Alpha(x.psi, giving, out);
  // distn: another obstacle in the normal direction (not the principal return's own segment).
  // (Not while giving way: a mover beside a wall is not a pocket to turn back out of.)
  if (p.escape && !giving && out.have_obstacle && out.dist <= p.D)
    distnEscape(pr, head, obs, nearest, out);
  const Vec2 b = eq18DesiredStep(ref, look, pr, head, u_max, period, giving, out);
  eq18Advance(pr, b, field_on, out);
  const double along = (out.reference.next - pr).dot(dir);
  if (along > cross_limit) {  // held short of a crossing mover's band
    const Vec2 held = out.reference.next - (along - cross_limit) * dir;
    out.reference.next = held;
    xd_alpha_ = held;
    out.cross_hold = true;
  }
  return out;
}

std::size_t ForceField::eq21Nearest(const State& x, const Vec2& look, const ObstacleSet& obs,
                                    const Vec2& vr, bool& start, bool& hold,
                                    ForceFieldOutput& out) const {
  // The nearest return (by the predicted distance of eq. 21 for a moving obstacle), and the
  // cosine test of every return near enough to matter — for a mover also at its predicted place.
  // Paced: only the current scan's returns (within force_cone of the heading) make |F|; the
  // remembered ones still take part in the cosine test.
  const ForceFieldParams& p = params_;
  const bool paced = p.variant == FieldVariant::kPaced;
  const Vec2 centre = x.position();
  const Vec2 head(std::cos(x.psi), std::sin(x.psi));
  const double zone_hold = p.D + p.zone_hysteresis;
  const double cone_cos = std::cos(p.force_cone);
  const bool use_cone = paced && p.force_cone < M_PI;
  std::size_t nearest = 0;
  auto inWay = [&](const Vec2& q, double cos_limit, double width) {
    return cosPhi(centre, look, q) < cos_limit && pointSegmentDistance(centre, look, q) < width;
  };
  // A static return further than both the nearest so far and the zone changes nothing: skipped on
  // its squared distance (with a margin of 1e-12, far above the rounding, so that only returns
  // whose distance is surely ≥ the nearest so far and > zone_hold are skipped: the same
  // decisions). The nearest so far in locals, the arrays through pointers (the loop writes none):
  // the usual return costs a squared distance and a comparison (a mover is looked up if any).
  const double zone_hold2 = zone_hold * zone_hold;
  const std::size_t n = obs.points.size(), n_cluster = obs.cluster.size(),
                    n_clusters = obs.clusters.size();
  const Vec2* points = obs.points.data();
  const std::size_t* cluster = obs.cluster.data();
  const ObstacleCluster* clusters = obs.clusters.data();
  const bool any_mover = p.dynamic && hasMover(obs);
  double best = out.dist, best_now = out.dist_now;
  double skip2 = std::max(best * best, zone_hold2) * (1.0 + 1e-12);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& q = points[i];
    const double sq = (q - centre).squaredNorm();
    if (sq > skip2 && !any_mover) continue;
    const std::size_t ci = i < n_cluster ? cluster[i] : n_clusters;
    const bool mover = any_mover && ci < n_clusters && clusters[ci].moving;
    if (!mover && sq > skip2) continue;
    const Vec2 vo = mover ? clusters[ci].velocity : Vec2::Zero();
    const double now_dist = std::sqrt(sq);
    const double dist =
        mover ? ((q + vo * p.predict_time) - (centre + vr * p.predict_time)).norm() : now_dist;
    bool counts = true;
    if (paced) {
      counts = p.force_memory || i >= obs.seen.size() || std::abs(obs.seen[i] - obs.stamp) < 1e-9;
      if (counts && use_cone && now_dist > 1e-9)
        counts = (q - centre).dot(head) >= cone_cos * now_dist;
    }
    if (counts && dist < best) {
      best = dist;
      best_now = now_dist;
      nearest = i;
      skip2 = std::max(best * best, zone_hold2) * (1.0 + 1e-12);
    }
    if (std::min(dist, now_dist) > zone_hold) continue;
    const Vec2 qp = q + vo * p.predict_time;
    // (Once a flag is set, its tests are not evaluated again: they cannot unset it.)
    if (!start && dist <= p.D &&
        (inWay(q, 0.0, p.way_width) || (mover && inWay(qp, 0.0, p.way_width))))
      start = true;
    const double w = p.way_width + p.zone_hysteresis;
    if (!hold && (inWay(q, p.release_cos, w) || (mover && inWay(qp, p.release_cos, w))))
      hold = true;
  }
  out.dist = best;
  out.dist_now = best_now;
  out.have_obstacle = std::min(out.dist, out.dist_now) <= zone_hold;
  if (out.have_obstacle) {
    out.obstacle = obs.points[nearest];
    out.cos_phi = cosPhi(centre, look, out.obstacle);
    out.beta =
        wrapToPi(std::atan2(out.obstacle.y() - centre.y(), out.obstacle.x() - centre.x()) - x.psi);
    const std::size_t ci =
        nearest < obs.cluster.size() ? obs.cluster[nearest] : obs.clusters.size();
    out.moving = p.dynamic && ci < obs.clusters.size() && obs.clusters[ci].moving;
    if (out.moving) out.obstacle_velocity = obs.clusters[ci].velocity;
  }
  return nearest;
}

void ForceField::updateMode(double t, const Vec2& pr, const ReferencePair& ref, bool enter,
                            bool keep, ForceFieldOutput& out) {
  const ForceFieldParams& p = params_;
  const bool paced = p.variant == FieldVariant::kPaced;
  if (mode_ != AvoidanceMode::kAvoiding && enter) {
    mode_ = AvoidanceMode::kAvoiding;
    xd_alpha_ = pr;
    t_enter_ = t;
    side_ = 0;
    pocket_ = false;
    last_step_ = 0.0;
  } else if (mode_ == AvoidanceMode::kAvoiding && !keep && t - t_enter_ >= p.min_hold - 1e-9) {
    mode_ = AvoidanceMode::kReturning;
  }
  // Back on the trajectory: close to the reference, and no longer closing in on it (the error has
  // stopped decreasing — "reached" as the metrics define it, so the counted error starts settled).
  const double err = (ref.now - pr).norm();
  if (mode_ == AvoidanceMode::kReturning && err < p.return_distance && err >= last_error_ - 1e-4)
    mode_ = AvoidanceMode::kFree;
  // Paced: after the trajectory's end (the reference rests) nothing is counted any more, and a
  // robot catching up is stopped by the tracker before it has settled: back within end_distance.
  if (paced && mode_ == AvoidanceMode::kReturning && (ref.next - ref.now).norm() < 1e-12 &&
      err < p.end_distance)
    mode_ = AvoidanceMode::kFree;
  last_error_ = err;
  out.mode = mode_;
  out.excluded = mode_ == AvoidanceMode::kAvoiding || mode_ == AvoidanceMode::kReturning;
}

double ForceField::eq17Eta(double u, double u_max) const {
  return params_.rho * std::min(std::abs(u), u_max) / u_max;
}

double ForceField::eq16Force(double u, double u_max, double dist, double dist_now) const {
  // (16), (17): the magnitude, bounded, used as an angle (dist: dpred for a mover, eq. 21; what
  // is already within d now gets the full deflection whatever its prediction).
  const ForceFieldParams& p = params_;
  if (dist <= p.d || dist_now <= p.d) return p.alpha_max;
  double force = std::min(p.alpha_max, p.c_f * eq17Eta(u, u_max) / (dist - p.d));
  // The guard band: at dist → d the force reaches alpha_max whatever the speed (a slow robot
  // has a weak field, eq. 17, and would otherwise jump between ~0 and alpha_max at d).
  if (p.guard_band > 0.0)
    force = std::max(
        force, p.alpha_max * std::clamp((p.d + p.guard_band - dist) / p.guard_band, 0.0, 1.0));
  return force;
}

void ForceField::eq19Alpha(double psi, bool giving, ForceFieldOutput& out) {
  // (19) with the sign pinned to turn away, and the dead-ahead tie-break; for a moving obstacle
  // the side that passes behind it: toward where it comes from (Section 4.2, Fig. 6). Giving way,
  // the side given way to.
  const ForceFieldParams& p = params_;
  const Vec2 robot_left(-std::sin(psi), std::cos(psi));
  const double crossing = out.obstacle_velocity.dot(robot_left);
  if (giving && out.have_obstacle && out.moving) {
    side_ = gw_side_;
  } else if (out.have_obstacle && out.moving && !pocket_ &&
             std::abs(crossing) > 0.5 * p.tracking.moving_speed) {
    side_ = crossing > 0.0 ? -1 : +1;
  } else if (out.have_obstacle) {
    const double sb = std::sin(out.beta);
    if (pocket_) {
      // In a pocket the nearest return jumps between its two sides: keep the side chosen.
    } else if (std::abs(sb) >= std::sin(p.tie_angle) && p.tie_angle < M_PI / 2.0) {
      side_ = sb > 0.0 ? -1 : +1;
    } else if (side_ == 0) {
      side_ = +1;
    }
  }
  out.alpha = (side_ == 0 ? 1 : side_) * out.force;
  // Giving way, a static return beside (a wall) does not turn the point back toward the mover's
  // lane — the place given way to already keeps wall_margin from it — unless it is within the
  // guard band of d.
  if (giving && !out.moving && out.dist > p.d + p.guard_band) out.alpha = 0.0;
}

void ForceField::distnEscape(const Vec2& centre, const Vec2& head, const ObstacleSet& obs,
                             std::size_t nearest, ForceFieldOutput& out) {
  const ForceFieldParams& p = params_;
  const Vec2 n = (out.obstacle - centre) / std::max(out.dist, 1e-9);
  const Vec2 left(-n.y(), n.x());
  const double cone = std::cos(p.escape_cone);
  const std::size_t own = obs.segment.size() > nearest ? obs.segment[nearest] : 0;
  double dl = kInf, dr = kInf;
  const double D2 = p.D * p.D * (1.0 + 1e-12);
  bool left_of_robot = false, right_of_robot = false;  // returns within D on either side
  for (std::size_t i = 0; i < obs.points.size(); ++i) {
    const Vec2 v = obs.points[i] - centre;
    if (v.squaredNorm() > D2) continue;  // surely r > D (see above): skipped unrooted
    const double r = v.norm();
    if (r > p.D || r < 1e-9) continue;
    const double across = head.x() * v.y() - head.y() * v.x();
    left_of_robot = left_of_robot || across > 0.0;
    right_of_robot = right_of_robot || across < 0.0;
    if (i < obs.segment.size() && obs.segment[i] == own) continue;
    const double lat = v.dot(left) / r;
    if (lat >= cone) dl = std::min(dl, r);
    if (-lat >= cone) dr = std::min(dr, r);
  }
  // Turning away from the principal obstacle (side_) leads into the other one: deepen the turn
  // by π/2 in the same direction, so the modified point heads back out of the pocket.
  const int s = side_ == 0 ? 1 : side_;
  const double toward = s > 0 ? dl : dr;
  if (toward <= p.D) {
    out.escape = s;
    out.distn = toward;
    side_ = s;
    pocket_ = true;
  } else if (p.variant == FieldVariant::kPaced && !(left_of_robot && right_of_robot)) {
    // Paced: nothing on the side turned to, and no longer flanked within D on both sides — out
    // of the pocket: the side is chosen afresh. (Kept for the rest of the avoidance, which in
    // clutter lasts long, the pocket's side turned the robot into the next obstacle it passed on
    // that side, and the point, losing its step toward it, stalled there. Released as soon as
    // distn finds nothing, the side flipped inside the paper's V between two escapes: a loop.)
    pocket_ = false;
  }
  out.alpha = std::clamp(out.alpha + out.escape * M_PI / 2.0, -M_PI, M_PI);
}

Vec2 ForceField::eq18DesiredStep(const ReferencePair& ref, const Vec2& look, const Vec2& pr,
                                 const Vec2& head, double u_max, double period, bool giving,
                                 ForceFieldOutput& out) {
  const ForceFieldParams& p = params_;
  Vec2 b = ref.next - ref.now;
  if (p.variant != FieldVariant::kPaced) {
    // (18): the modified desired point, σ for the whole avoidance, on the reference's step.
    out.sigma = p.sigma;
    const double floor = p.min_speed * period;
    if (b.norm() >= floor) {
      last_step_ = std::max(last_step_, b.norm());  // the largest of this avoidance (the last
                                                    // step of a trajectory is a partial one)
    } else {
      // The reference rests (it ended): keep going toward P_d at the reference's last speed.
      const Vec2 to = look - xd_alpha_;
      const double len = std::max(floor, last_step_);
      b = to.norm() > len ? Vec2(to / to.norm() * len) : to;
    }
    return b;
  }
  // σ_k (18): 1 at |F_k| = 0, down to σ as |F_k| reaches sigma_force (a turn of π/2: the point
  // no longer advances toward the reference).
  out.sigma = 1.0 - (1.0 - p.sigma) * std::min(1.0, out.force / p.sigma_force);
  // Built on the desired point: the step from xdα(k) to x_d(k+1) (the reference's own step
  // when xdα is on it), at up to catch_up·u_max while the point lags (Remark 8) — faster than
  // the reference only while the point is within `leash` of the robot. Giving way, x_d is
  // offset sideways by the lateral place chosen.
  const double len_ref = b.norm();
  Vec2 g = ref.next - xd_alpha_;
  double len_max = p.catch_up * u_max * period;
  // (Ahead along its way to x_d: a point left behind or beside the robot — its escape turned it
  // back, then the way cleared — always catches up; with the test on the distance, such a point
  // after the trajectory's end, where the reference's step is 0, never moved again: the robot
  // waited behind nothing until the timeout.)
  const double gn0 = g.norm();
  if (gn0 > 1e-9 && (xd_alpha_ - pr).dot(g) / gn0 > p.leash) len_max = len_ref;
  len_max = std::max(len_max, len_ref);
  if (!giving) {
    const double gn = g.norm();
    return gn > len_max ? Vec2(g * (len_max / gn)) : g;
  }
  // A lane change to the place given way to, at most lane_angle off the way (the body, not
  // only the controlled point, must be out of the mover's lane: a point moved straight aside
  // left the robot standing across the corridor, its rear in the lane); without the room
  // for it, slowly (yield_speed).
  const Vec2 dir = len_ref > 1e-9 ? Vec2(b / len_ref) : head;
  const Vec2 lft(-dir.y(), dir.x());
  const double lat_to = (ref.next + gw_offset_ * lft - xd_alpha_).dot(lft);
  // Until aside, as fast along as the lane change needs (up to len_max); then at the
  // reference's pace — or, without the room, at yield_speed.
  const double tl = std::tan(p.lane_angle);
  double along = g.dot(dir);
  if (std::abs(lat_to) > 0.02)
    along = std::max(along, std::abs(lat_to) / tl);
  else if (gw_yield_)
    along = std::min(along, p.yield_speed * period);
  along = std::clamp(along, 0.0, len_max);
  const double lat_max = tl * std::max(along, p.min_speed * period);
  b = along * dir + std::clamp(lat_to, -lat_max, lat_max) * lft;
  out.give_way = gw_offset_;
  out.yield = gw_yield_;
  return b;
}

double ForceField::crossingLimit(const Vec2& pr, const Vec2& dir, double speed,
                                 const ObstacleSet& obs) const {
  const ForceFieldParams& p = params_;
  const Vec2 left(-dir.y(), dir.x());
  double limit = kInf;
  for (const ObstacleCluster& c : obs.clusters) {
    if (!c.moving || c.size() == 0) continue;
    const Vec2 vo = c.velocity;
    const double v = vo.norm(), v_lat = vo.dot(left);
    // Crossing: at least 30° across the way (coming at the robot is given way to, not this).
    if (v < 1e-6 || std::abs(v_lat) < 0.5 * v) continue;
    const Vec2 r = c.centre - pr;
    const double lat = r.dot(left);
    if (lat * v_lat >= 0.0 && std::abs(lat) > c.radius + body_half_width_) continue;  // leaving
    // The band it sweeps, as the way meets it: where its path crosses the way (s_x ahead of the
    // controlled point, at the body's front), ± (its radius + margin) across its path, widened
    // along the way by the body's half-width where the path is oblique.
    const double w = c.radius + body_half_width_ + p.cross_margin;
    const double sin_a = std::abs(v_lat) / v, cot_a = std::abs(vo.dot(dir)) / std::abs(v_lat);
    const double s_x = r.dot(dir) - lat * vo.dot(dir) / v_lat;
    const double half = (c.radius + p.cross_margin) / sin_a + body_half_width_ * cot_a;
    // It is in the way from t_in to t_out (its centre within w of the way line).
    const double t_out = (-lat + std::copysign(w, v_lat)) / v_lat;
    if (t_out <= 0.0) continue;
    // The front already in its path (without the margin): going on is the way out; the field
    // answers. Short of it: as close to the margin as the robot can still stop.
    if (s_x - (half - p.cross_margin / sin_a) <= 0.0) continue;
    const double entry = std::max(0.0, s_x - half);
    // Through before it comes: the whole body (a + the rear) past the band by t_in.
    const double t_in = std::max(0.0, (-lat - std::copysign(w, v_lat)) / v_lat);
    const double clear = s_x + half + 0.6;  // + the controlled point to the rear (0.5 m), 0.1 m
    if (speed > 1e-3 && clear / speed < t_in) continue;
    limit = std::min(limit, entry);
  }
  return limit;
}

void ForceField::eq18Advance(const Vec2& pr, const Vec2& b, bool field_on, ForceFieldOutput& out) {
  const bool paced = params_.variant == FieldVariant::kPaced;
  Vec2 v = out.sigma * rotate(b, out.alpha);
  // Paced: never a step toward the nearest return while the field acts — α turns the way to x_d,
  // not the way from the obstacle, and once the robot has turned round in clutter a rotation by
  // up to π pointed the point back into what it had turned from (seen: stalled against it at the
  // stop zone). The component toward it is dropped: the point slides along it.
  // (In proportion to |F| up to π/2: at rest η = 0 and |F| ≈ 0 within D, and a point that could
  // move neither toward the return nor, unturned, anywhere else kept the robot at rest — a
  // deadlock in front of line's box.)
  if (paced && out.have_obstacle && field_on && out.force > 0.0) {
    const Vec2 to = out.obstacle - pr;
    const double n = to.norm();
    if (n > 1e-9) {
      const Vec2 u = to / n;
      const double toward = v.dot(u);
      if (toward > 0.0) v -= std::min(1.0, out.force / (M_PI / 2.0)) * toward * u;
    }
  }
  const Vec2 next = xd_alpha_ + v;
  out.reference = ReferencePair{xd_alpha_, next};
  xd_alpha_ = next;
}

}  // namespace pioneer_tracking
