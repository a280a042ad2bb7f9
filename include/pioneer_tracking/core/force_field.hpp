// The modified force field of the paper (Section 4, eqs. 16–19) for reactive avoidance of the
// obstacles the laser sees, in front of the linear-algebra controller: while an obstacle is near
// and in the way, the controller tracks a *modified* desired point instead of the reference; once
// it is avoided, the robot goes back to the original, time-parameterised trajectory, which never
// waited for it (Remarks 7, 8).
//
//   (16)  |F| = 0 if dist > D,  else c_f η / |d − dist|
//   (17)  η = ρ u / u_max          (u the robot's real speed, 0 < ρ ≤ 1)
//   (19)  α = |F| · s              (s the side to turn to; see below)
//   (18)  xdα(k+1) = xdα(k) + σ R(α) (x_ref(k+1) − x_ref(k)),   0 < σ < 1 while avoiding
//   distn escape (Fig. 10): another obstacle in the normal direction within D adds ±π/2 to α.
//
// How this project reads it (docs/algorithm.md; the README's "Deviations"):
//  * dist is measured from the robot's position as the paper's model defines it — the controlled
//    point (x_k, y_k) of eq. (1), a = 0.2 m ahead of the axle, about the front of the footprint —
//    to the nearest laser return of any obstacle. The paper's "obstacle radius" is zero for a laser
//    return (it lies on the obstacle's surface). Measured from the axle instead, the robot comes
//    0.2 m closer before the field acts, and the modified point (which the *controlled point*
//    tracks) leads the body into the obstacle: tried first, it stalled against Table I's bin.
//  * |F| is used as an angle [rad] as the paper does, bounded by alpha_max (π by default, where the
//    printed formula passes π near 0.45 m: the modified point may turn back — with π/2 the robot
//    slid into the V's arm because a right angle to the reference still pointed into it). At
//    dist ≤ d the deflection is alpha_max — the printed formula would shrink again there — and
//    over the guard band (d, d + guard_band] it is at least a linear ramp up to alpha_max: with
//    eq. (17)'s real speed a robot turning in place has almost no field, and without the ramp α
//    jumped between ~0 and alpha_max at every sample across d (seen in the V shape).
//  * Sign (19): printed, α = |F| sign(sin β) turns the robot *toward* an obstacle at bearing β
//    (counter-clockwise from the heading, REP 103). We turn *away*: s = −sign(sin β). An obstacle
//    within tie_angle of dead ahead (or dead behind) keeps the side already chosen in this
//    avoidance, and the first choice in that band is left (s = +1), as Fig. 6 turns left.
//  * (18) rotates the reference's own displacement (not the feedback-corrected xd), starting from
//    the robot's controlled point when avoidance begins. When the reference is at rest (it ended,
//    or it waits) the displacement is replaced by one toward the look-ahead point at the
//    reference's last speed (at least min_speed), so a robot slowed by σ cannot stall inside D for
//    ever once the reference has ended.
//  * Start and end (Section 4.4, the cosine test): triangle P_r (robot centre), P_d (desired
//    point), P_o (a return), P_r the controlled point; cos φ at P_o < 0 ⇔ P_o lies inside the
//    circle on P_r P_d (Thales): the obstacle is in the way. P_d is the reference t_look seconds
//    ahead (clamped to the trajectory's end), not the next sample — a point a few cm ahead never
//    has an obstacle "in the way" (trap 1). Avoidance starts when a return within D is in the way,
//    and ends when no return within D + zone_hysteresis has cos φ < release_cos (the paper's cos φ
//    > 0 by default), after at least min_hold seconds. While active, |F| uses the nearest return of
//    any obstacle (no "ahead only" filter: dropping F once the obstacle is beside the robot would
//    turn it back into it). A wall running alongside is never in the way (its nearest return is
//    beside the robot), so it does not start avoidance.
//  * distn (Fig. 10): the nearest return within D that does not belong to the principal return's
//    own straight segment and lies within escape_cone of the normal to the principal direction,
//    on the side the robot is turning to. When it is there (≤ D), the turn away from the principal
//    obstacle would lead into the other one — a pocket — and π/2 is added *in the direction of
//    the turn* (so |α| reaches up to π: the modified point heads back out). The paper's words
//    ("another object on its right: +π/2") read with our away-sign and REP 103 would *cancel* the
//    deflection instead: tried first, the robot drove into the V's vertex and stalled there.
//    Once the escape has acted, the side is kept for the rest of that avoidance: inside a V the
//    nearest return jumps from arm to arm, and a side following it chattered (±π/2 each step).
//  * After the avoidance the robot is "returning" until its error to the original reference is
//    below return_distance and has stopped decreasing; the samples of avoiding and returning are
//    the ones Remark 6 excludes from the tracking error.
//
// Two variants (`variant`). Everything above is common; "held" is the earlier reading, with which
// Table I and the V shape were first reproduced: σ applied for the whole avoidance (also where
// |F| = 0 — the robot crawled through clutter at 0.2 u_ref), |F| from every return including the
// remembered ones, eq. (18) on the reference's step, no catch-up. "paced" (the default):
//  * σ_k = 1 − (1 − σ) min(1, |F_k| / sigma_force), sigma_force = alpha_max by default: the
//    paper's σ_k = 1 at |F_k| = 0, and σ_k = σ exactly where the deflection is largest (at d);
//    linear in between, continuous in |F_k|. (Tried: sigma_force = π/2 — in the V the robot,
//    slowed to σ at a turn of only π/2, slid along an arm for a minute.)
//  * |F_k| from the current scan only (the returns the paper's laser sees now), within force_cone
//    of the heading (π: the whole 180° scan); the remembered returns still take part in the
//    cosine test and distn. force_memory brings them back into |F_k| (measured on the tuning
//    seeds: +2 and −3 clutter successes of 100, no consistent difference, so the paper's reading).
//  * The avoidance ends once |F_k| = 0 (dist > D, nothing within d now) and the cosine test passes.
//  * Eq. (18) on the desired point: the step is x_d(k+1) − xdα(k), limited to catch_up·u_max·To —
//    the reference's own step while xdα is on it, and while it lags (the avoidance starts at the
//    robot) the time lost is made up (Remark 8: at up to u_max) — but no faster than the reference
//    while xdα is more than `leash` ahead of the robot. catch_up 0.7: with 1 the point outran the
//    robot in the V and it grazed an arm's tip in 3 of 10 lab seeds; 0.7 also did better in
//    clutter on a tuning seed (96 against 87 of 100).
//  * While |F_k| > 0 the step loses its component toward the nearest return, in proportion to
//    min(1, |F_k| / (π/2)) (it slides along it): α turns the way to x_d, not the way from the
//    obstacle, and in clutter a robot that had turned round was sent back into what it had
//    turned from (it stalled there). In proportion: at rest η = 0, so |F| ≈ 0 inside D, and a full
//    slide then left the point unable to move at all — the robot stood before line's box.
//  * (ux, uy) of eq. (21) are the controlled point's velocity, u(cos ψ, sin ψ) + aω(−sin ψ, cos ψ)
//    (held: the axle's, u(cos ψ, sin ψ)).
//  * Giving way (give_way): a mover heading within give_way_angle of straight at the robot's way
//    whose closest approach (at the robot's own velocity) comes within give_way_time closer than
//    give_way_width + its radius. A person does not avoid the robot, and eq. (16) only acts within
//    D — too late to pass someone walking at you. The robot takes the side with more room (the
//    returns of the scan ahead, the other movers' too, kept wall_margin from; without the others,
//    giving way to one Pioneer of the paper's corridor took the robot into the other's lane), at
//    the person's lateral place ± the width, in a lane change at most lane_angle off the way (a
//    point moved straight aside left the robot standing across the corridor, its rear in the
//    person's lane); the side is kept for that meeting, and held until the closest approach +
//    1.5 s (close by, a person beside a wall merges with it in the scan and stops being tracked).
//    Without the room on the side taken the force field alone answers (eq. 16 with dpred, the
//    pass-behind rule): waiting as far aside as there was room (`yield`, then at yield_speed)
//    stood the robot in the path of the corridor's Pioneers, which ran into it in 6 of 10 lab
//    seeds. While giving way a wall beside does not turn the point (outside the guard band), and
//    there is no distn escape.
#pragma once

#include "pioneer_tracking/core/controller.hpp"
#include "pioneer_tracking/core/local_planners.hpp"
#include "pioneer_tracking/core/obstacle_tracking.hpp"
#include "pioneer_tracking/core/obstacles.hpp"
#include "pioneer_tracking/core/parameters.hpp"
#include "pioneer_tracking/core/types.hpp"

namespace pioneer_tracking {

/// Which reading of Section 4 the force field runs (ForceFieldParams::variant).
enum class FieldVariant {
  kPaced,  ///< σ_k of |F_k| (1 at |F_k| = 0), |F_k| from the current scan, leaves at |F| = 0 and
           ///< cos φ ≥ 0, catches up at up to u_max (Remark 8), gives way to oncoming movers
  kHeld,   ///< the earlier reading: σ for the whole avoidance, |F| from every return (also the
           ///< remembered ones), the reference's step, no catch-up (Table I, V shape as printed)
};
const std::vector<std::string>& fieldVariantNames();

struct ForceFieldParams {
  bool enabled = true;  ///< run the avoidance (false: track the reference, stop zone only)
  /// Which avoidance: the paper's force field (below), or a baseline of local_planners.hpp.
  AvoidanceMethod method = AvoidanceMethod::kForceField;
  double d = 0.3;           ///< [m] minimum contact-free distance, eq. (16) (paper 0.3)
  double D = 0.7;           ///< [m] the zone where the field acts, eq. (16) (paper 0.7)
  double c_f = 0.99;        ///< coverage constant, eq. (16) (Table I row 1)
  double rho = 0.467;       ///< ρ of eq. (17), (0, 1] (Table I row 1)
  double sigma = 0.2;       ///< σ of eq. (18) while avoiding, (0, 1) (Table I)
  double alpha_max = M_PI;  ///< [rad] bound of |F| used as the rotation angle
  double guard_band = 0.1;  ///< [m] |F| ≥ alpha_max (d + guard_band − dist) / guard_band
  bool escape = true;       ///< the distn ±π/2 escape from V shapes (Fig. 10)
  double escape_cone = M_PI / 4.0;  ///< [rad] half-angle around the normal where distn looks
  double t_look = 2.0;              ///< [s] P_d of the cosine test: the reference this far ahead
  double way_width = 0.45;          ///< [m] in the way: within this of the straight path to P_d
  double release_cos = 0.0;         ///< avoidance ends when every near return has cos φ ≥ this
  double zone_hysteresis = 0.1;     ///< [m] returns within D + this keep avoidance on
  double min_hold = 0.5;            ///< [s] shortest avoidance
  double tie_angle = 5.0 * M_PI / 180.0;  ///< [rad] "dead ahead" band of the side tie-break
  double return_distance = 0.01;          ///< [m] returning ends when the error is below this
  double end_distance = 0.05;  ///< [m] paced: after the end, back on it within this (unsettled)
  double min_speed = 0.1;      ///< [m/s] displacement of eq. (18) when the reference rests
  bool dynamic = true;         ///< moving obstacles: dpred (eq. 21) and pass behind them
  double predict_time = 1.0;   ///< [s] Tp of eq. (21)
  FieldVariant variant = FieldVariant::kPaced;  ///< paced (default) or held (see FieldVariant)
  double sigma_force = M_PI;  ///< [rad] paced: σ_k = 1 − (1 − σ) min(1, |F_k| / this)
  double force_cone = M_PI;   ///< [rad] paced: only current returns within this bearing
                              ///< of the heading make |F_k| (π: the whole scan)
  bool force_memory = false;  ///< paced: remembered returns (out of view) make |F_k| too
  double catch_up = 0.7;      ///< paced: eq. (18)'s point makes up lost time at up to this × u_max
  double leash = 0.3;         ///< [m] paced: ... but only while it is at most this far ahead
  bool give_way = true;       ///< paced: give way to movers coming at the robot
  double give_way_time = 5.0;          ///< [s] react to a meeting predicted within this time
  double give_way_width = 0.55;        ///< [m] lateral distance of the robot from a mover's centre
  double give_way_angle = M_PI / 6.0;  ///< [rad] … to movers heading this close to straight at it
  double lane_angle = 0.5;             ///< [rad] … in a lane change at most this far off the way
  double wall_margin = 0.35;
  bool yield = false;         ///< … without room: wait aside (false: leave it to the field)
  double yield_speed = 0.05;  ///< [m/s] … without the room for it: the point at most this fast ///<
                              ///< [m] give way no closer than this to a static return
  ObstacleParams obstacles;              ///< scan → clusters → segments
  TrackingParams tracking;               ///< clusters → tracks → velocities (eq. 20)
  PotentialFieldParams potential_field;  ///< method potential_field (Khatib 1986)
  DwaParams dwa;                         ///< method dwa (Fox, Burgard, Thrun 1997)

  static const ParamTable<ForceFieldParams>& params();
  /// Also checks d < D.
  ParamErrors validate() const;
};

enum class AvoidanceMode {
  kDisabled,   ///< the force field is off
  kFree,       ///< tracking the reference, nothing in the way
  kAvoiding,   ///< tracking the modified desired point of eq. (18)
  kReturning,  ///< avoided: back on the original reference, not yet on it
};
const char* toString(AvoidanceMode m);

/// What one step of the force field decided (for the controller, the status and the markers).
struct ForceFieldOutput {
  ReferencePair reference;  ///< what the controller tracks now
  AvoidanceMode mode = AvoidanceMode::kDisabled;
  bool excluded = false;         ///< avoiding or returning: not a tracking sample (Remark 6)
  bool have_obstacle = false;    ///< a return within D + zone_hysteresis
  Vec2 obstacle = Vec2::Zero();  ///< the nearest return (the paper's (xb, yb)) [m]
  double dist = kInf;            ///< dist_k [m]; dpred of eq. (21) for a moving obstacle
  double dist_now = kInf;        ///< the nearest return's present distance [m]
  bool moving = false;           ///< the principal obstacle is a moving one
  Vec2 obstacle_velocity = Vec2::Zero();  ///< its velocity (eq. 20) [m/s]
  double beta = 0.0;                      ///< its bearing from the heading [rad]
  double cos_phi = 1.0;                   ///< the cosine test of the nearest return
  double force = 0.0;                     ///< |F| (16), bounded by alpha_max [rad]
  double alpha = 0.0;                     ///< α (19) plus the escape [rad]
  int escape = 0;            ///< +1: +π/2 added (other obstacle right), −1: −π/2, 0: none
  double distn = kInf;       ///< distn_k [m]
  double sigma = 1.0;        ///< σ used (1 when not avoiding)
  double give_way = 0.0;     ///< lateral offset given way to an oncoming mover [m] (0: none)
  bool yield = false;        ///< no room to give way: waiting out of its way
  Vec2 look = Vec2::Zero();  ///< P_d of the cosine test [m]
};

/// The force field's state across steps. One instance per robot; never throws after construction.
class ForceField {
 public:
  /// Throws InvalidParameter when `params` does not validate.
  explicit ForceField(const ForceFieldParams& params);
  const ForceFieldParams& params() const { return params_; }
  /// Live tuning: applied when valid (the state is kept), else the errors and no change.
  ParamErrors setParams(const ForceFieldParams& p);
  /// Forgets the avoidance in progress (trajectory restart).
  void reset();
  AvoidanceMode mode() const { return mode_; }

  /// One step at sample time `t` [s]: `x` the measured state of the controlled point, `ref` the
  /// original references x_ref(k), x_ref(k+1), `look`
  /// the reference t_look ahead, `obstacles` the latest scan's obstacles (odom frame), `u_max`
  /// the controller's limit, `period` To.
  /// `a` the controlled point's distance ahead of the axle (its velocity in eq. 21).
  ForceFieldOutput step(double t, const State& x, const ReferencePair& ref, const Vec2& look,
                        const ObstacleSet& obstacles, double u_max, double period, double a = 0.0);

 private:
  ForceFieldParams params_;
  AvoidanceMode mode_ = AvoidanceMode::kFree;
  Vec2 xd_alpha_ = Vec2::Zero();
  double t_enter_ = 0.0;
  int side_ = 0;
  bool pocket_ = false;       ///< the escape acted in this avoidance: side_ is kept
  double last_error_ = kInf;  ///< |x_ref − point| at the previous step
  double last_step_ = 0.0;    ///< the reference's last displacement per period while it moved
  int gw_side_ = 0;           ///< giving way: +1 left, −1 right, 0 not
  double gw_offset_ = 0.0;    ///< … to this lateral offset from the reference [m]
  double gw_until_ = -kInf;   ///< … until this time (held after the last threat) [s]
  bool gw_yield_ = false;     ///< … without room: waiting
  int gw_track_ = -1;         ///< … to this mover's track
  /// The nearest predicted meeting with a mover coming at the robot (giveWay).
  struct GiveWayMeeting {
    bool threat = false;           ///< a mover to give way to
    double best_t = kInf;          ///< [s] until the closest approach
    double mover_lat = 0.0;        ///< [m] its lateral place from the reference's path
    double need = 0.0;             ///< [m] the lateral distance to keep from it
    Vec2 mover_at = Vec2::Zero();  ///< [m] where it is now
    double mover_reach = 0.0;      ///< [m] its returns: within this of mover_at
  };
  /// The give-way decision of one step (paced): updates gw_*; true while giving way.
  bool giveWay(double t, const State& x, const ReferencePair& ref, const ObstacleSet& obs,
               double period, const Vec2& vr);
  /// giveWay: the nearest meeting along the robot's way `dir` (sets gw_track_ to its mover).
  GiveWayMeeting nearestMeeting(const Vec2& pr, const ReferencePair& ref, const ObstacleSet& obs,
                                const Vec2& dir, const Vec2& vr);
  /// giveWay: the side and lateral offset for meeting `m` from the room the static returns
  /// leave; false when there is no room and yielding is off (giving way is then cancelled).
  bool takeGiveWaySide(double t, const State& x, const ReferencePair& ref, const ObstacleSet& obs,
                       const Vec2& dir, double vref, const GiveWayMeeting& m);

  // The phases of step(), one per equation of the paper's Section 4.
  /// dist_k, with dpred of eq. (21) for a moving obstacle: the nearest return (into out: dist,
  /// dist_now, obstacle, beta, moving…), and the zone tests (`start`: in the way within D;
  /// `hold`: still in the way). Returns the nearest return's index.
  std::size_t eq21Nearest(const State& x, const Vec2& look, const ObstacleSet& obs, const Vec2& vr,
                          bool& start, bool& hold, ForceFieldOutput& out) const;
  /// The mode changes: `enter` starts an avoidance, without `keep` it ends (after min_hold); back
  /// on the trajectory it is over.
  void updateMode(double t, const Vec2& pr, const ReferencePair& ref, bool enter, bool keep,
                  ForceFieldOutput& out);
  /// η of eq. (17) at the robot's speed u.
  double eq17Eta(double u, double u_max) const;
  /// |F| of eq. (16), bounded by alpha_max, with the guard band at d.
  double eq16Force(double u, double u_max, double dist, double dist_now) const;
  /// α of eq. (19): the side to turn to (away, or behind a crossing mover), times |F|.
  void eq19Alpha(double psi, bool giving, ForceFieldOutput& out);
  /// distn_k: another obstacle normal to the principal one adds ±π/2 to α (the pocket escape).
  void distnEscape(const Vec2& centre, const ObstacleSet& obs, std::size_t nearest,
                   ForceFieldOutput& out);
  /// The desired step of eq. (18) before its rotation, and σ_k (into out.sigma).
  Vec2 eq18DesiredStep(const ReferencePair& ref, const Vec2& look, const Vec2& pr, const Vec2& head,
                       double u_max, double period, bool giving, ForceFieldOutput& out);
  /// eq. (18): xdα(k+1) = xdα(k) + σ_k R(α_k) b, into out.reference.
  void eq18Advance(const Vec2& pr, const Vec2& b, bool field_on, ForceFieldOutput& out);
};

}  // namespace pioneer_tracking
