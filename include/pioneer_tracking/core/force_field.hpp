// The modified force field of the paper (Section 4, eqs. 16–21) for reactive avoidance of the
// obstacles the laser sees: while an obstacle is near and in the way the controller tracks a
// modified desired point instead of the reference, and afterwards returns to the original,
// time-parameterised trajectory (Remarks 7, 8). Declares ForceFieldParams, ForceField (one step
// per sample, one private phase per equation: (16) |F|, (17) η, (19) α and the distn escape of
// Fig. 10, (18) xdα, (21) dpred) and its output. How each equation is read, and the experiments
// behind each choice: docs/algorithm.md ("The modified force field", deviations 8–23 and the
// history of experiments).
#pragma once

#include <cmath>

#include "pioneer_tracking/core/controller.hpp"
#include "pioneer_tracking/core/local_planners.hpp"
#include "pioneer_tracking/core/obstacle_tracking.hpp"
#include "pioneer_tracking/core/obstacles.hpp"
#include "pioneer_tracking/core/parameters.hpp"
#include "pioneer_tracking/core/robot_geometry.hpp"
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
  /// Avoidance ends when no return within D + zone_hysteresis has cos φ below this (the cosine
  /// test of Section 4.4: cos φ at the return < 0 ⇔ it lies inside the circle on P_r P_d).
  double release_cos = 0.0;
  double zone_hysteresis = 0.1;           ///< [m] returns within D + this keep avoidance on
  double min_hold = 0.5;                  ///< [s] shortest avoidance
  double tie_angle = 5.0 * M_PI / 180.0;  ///< [rad] "dead ahead" band of the side tie-break
  /// [m] returning ends when the error to the original reference is below this and has stopped
  /// decreasing; until then the samples are excluded from the tracking error (Remark 6).
  double return_distance = 0.01;
  double end_distance = 0.05;  ///< [m] paced: after the end, back on it within this (unsettled)
  /// [m/s] when the reference rests (ended, or waiting), eq. (18)'s displacement heads for the
  /// look-ahead point at the reference's last speed, at least this.
  double min_speed = 0.1;
  bool dynamic = true;        ///< moving obstacles: dpred (eq. 21) and pass behind them
  double predict_time = 1.0;  ///< [s] Tp of eq. (21)
  FieldVariant variant = FieldVariant::kPaced;  ///< paced (default) or held (see FieldVariant)
  /// [rad] paced: σ_k = 1 − (1 − σ) min(1, |F_k| / this): 1 at |F_k| = 0, σ where the
  /// deflection is largest (at d with the default alpha_max), linear in between.
  double sigma_force = M_PI;
  double force_cone = M_PI;   ///< [rad] paced: only current returns within this bearing
                              ///< of the heading make |F_k| (π: the whole scan)
  bool force_memory = false;  ///< paced: remembered returns (out of view) make |F_k| too
  /// paced: eq. (18)'s step is x_d(k+1) − xdα(k), at most this × u_max × To (the lost time made
  /// up, Remark 8); while |F_k| > 0 it loses its component toward the nearest return in
  /// proportion to min(1, |F_k| / (π/2)).
  double catch_up = 0.7;
  double leash = 0.3;            ///< [m] paced: ... but only while it is at most this far ahead
  bool give_way = true;          ///< paced: give way to movers coming at the robot
  double give_way_time = 5.0;    ///< [s] react to a meeting predicted within this time
  int give_way_confirm = 1;      ///< … predicted in this many consecutive cycles (1: at once)
  double give_way_width = 0.55;  ///< [m] lateral distance of the robot from a mover's centre
  double give_way_angle = M_PI / 6.0;  ///< [rad] … to movers heading this close to straight at it
  double lane_angle = 0.5;             ///< [rad] … in a lane change at most this far off the way
  double wall_margin = 0.35;           ///< [m] give way no closer than this to a static return
  bool cross_hold = false;             ///< a mover crossing ahead: wait short of its lane
  double cross_margin = 0.1;           ///< [m] … this far from the band it sweeps
  double give_way_clearance = 0.05;    ///< [m] … or, where that does not fit, the body's edges
                                       ///< at least this far from the mover and the wall
  bool yield = false;         ///< … without room: wait aside (false: leave it to the field)
  double yield_speed = 0.05;  ///< [m/s] … without the room for it: the point at most this fast
  ObstacleParams obstacles;   ///< scan → clusters → segments
  TrackingParams tracking;    ///< clusters → tracks → velocities (eq. 20)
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
  bool cross_hold = false;   ///< waiting short of a crossing mover's band (cross_hold)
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
  /// The robot body's half-width across its heading [m] (RobotGeometry::halfWidth): giving way
  /// in a narrow passage, the free width beside a mover is shared between the mover and the wall
  /// by the body's edges, not its centre line. Default: the Pioneer 3-DX's (RobotGeometry{}).
  void setBodyHalfWidth(double w) { body_half_width_ = std::isfinite(w) && w > 0.0 ? w : 0.0; }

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
  bool pocket_ = false;        ///< the escape acted in this avoidance: side_ is kept
  double last_error_ = kInf;   ///< |x_ref − point| at the previous step
  double last_step_ = 0.0;     ///< the reference's last displacement per period while it moved
  int gw_side_ = 0;            ///< giving way: +1 left, −1 right, 0 not
  double gw_offset_ = 0.0;     ///< … to this lateral offset from the reference [m]
  double gw_until_ = -kInf;    ///< … until this time (held after the last threat) [s]
  bool gw_yield_ = false;      ///< … without room: waiting
  int gw_track_ = -1;          ///< … to this mover's track
  int gw_pending_track_ = -1;  ///< a threat not yet confirmed: its track …
  int gw_pending_count_ = 0;   ///< … and the consecutive cycles it was predicted
  double body_half_width_ = RobotGeometry{}.halfWidth();  ///< [m] setBodyHalfWidth
  /// The nearest predicted meeting with a mover coming at the robot (giveWay).
  struct GiveWayMeeting {
    bool threat = false;           ///< a mover to give way to
    double best_t = kInf;          ///< [s] until the closest approach
    double mover_lat = 0.0;        ///< [m] its lateral place from the reference's path
    double need = 0.0;             ///< [m] the lateral distance to keep from it
    double radius = 0.0;           ///< [m] its radius
    Vec2 mover_at = Vec2::Zero();  ///< [m] where it is now
    double mover_reach = 0.0;      ///< [m] its returns: within this of mover_at
  };
  /// The give-way decision of one step (paced): updates gw_*; true while giving way. The side is
  /// kept for one meeting and held until its closest approach + 1.5 s; while giving way a wall
  /// beside does not turn the point (outside the guard band) and there is no distn escape.
  bool giveWay(double t, const State& x, const ReferencePair& ref, const ObstacleSet& obs,
               double period, const Vec2& vr);
  /// giveWay: the nearest meeting along the robot's way `dir` (sets gw_track_ to its mover).
  GiveWayMeeting nearestMeeting(const Vec2& pr, const ReferencePair& ref, const ObstacleSet& obs,
                                const Vec2& dir, const Vec2& vr);
  /// giveWay: the side and lateral offset for meeting `m` from the room the static returns
  /// leave; false when there is no room and yielding is off (giving way is then cancelled).
  bool takeGiveWaySide(double t, const State& x, const ReferencePair& ref, const ObstacleSet& obs,
                       const Vec2& dir, double vref, const GiveWayMeeting& m);
  /// takeGiveWaySide: the lateral place beside the mover on side `s` (+1 left) with the nearest
  /// static return of that side at `wall` (unsigned lateral distance from the reference's path):
  /// give_way_width from the mover and wall_margin from the wall where both fit; where they do
  /// not but the body fits beside it with give_way_clearance at both edges up to `squeeze_wall`
  /// (the nearest wall's return a little further ahead; −inf: not a wall), the free width shared
  /// in the proportion of the two margins. `fits` false: no room on that side; `spare`: the free
  /// width beyond the least clearances.
  struct GiveWayPlace {
    bool fits = false;
    double y = 0.0;      ///< [m] the controlled point's lateral place (signed, left > 0)
    double spare = 0.0;  ///< [m] free width beside the body beyond the least clearances
  };
  GiveWayPlace placeBeside(int s, const GiveWayMeeting& m, double wall, double squeeze_wall) const;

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
  /// |F| of eq. (16) [rad], bounded by alpha_max: alpha_max at dist ≤ d, at least the linear ramp
  /// alpha_max (d + guard_band − dist) / guard_band over the guard band, 0 beyond D.
  double eq16Force(double u, double u_max, double dist, double dist_now) const;
  /// α of eq. (19): the side to turn to (away: s = −sign(sin β); within tie_angle of dead ahead
  /// the side already chosen, first left; behind a crossing mover), times |F|.
  void eq19Alpha(double psi, bool giving, ForceFieldOutput& out);
  /// distn_k: another obstacle normal to the principal one adds ±π/2 to α (the pocket escape).
  void distnEscape(const Vec2& centre, const Vec2& head, const ObstacleSet& obs,
                   std::size_t nearest, ForceFieldOutput& out);
  /// The desired step of eq. (18) before its rotation, and σ_k (into out.sigma).
  Vec2 eq18DesiredStep(const ReferencePair& ref, const Vec2& look, const Vec2& pr, const Vec2& head,
                       double u_max, double period, bool giving, ForceFieldOutput& out);
  /// eq. (18): xdα(k+1) = xdα(k) + σ_k R(α_k) b, into out.reference.
  void eq18Advance(const Vec2& pr, const Vec2& b, bool field_on, ForceFieldOutput& out);
  /// Paced, cross_hold: the farthest the modified point may advance along the way `dir` from the
  /// controlled point `pr` — short of the band a mover crossing ahead sweeps (its radius, the
  /// body's half-width and cross_margin about its path) while it is in or coming into the way
  /// and the robot, at `speed`, would not be through before it; +inf when nothing holds it.
  double crossingLimit(const Vec2& pr, const Vec2& dir, double speed, const ObstacleSet& obs) const;
};

}  // namespace pioneer_tracking
