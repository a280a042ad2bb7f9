// The tracking baselines behind the same TrackingController interface as the paper's law
// (controller.hpp), so that each runs in runClosedLoop, TrackerCore, tracker_node and
// pioneer_tracking_run alike: Kanayama's law (kinematic, or through the paper's eq. (7)), pure
// pursuit, and the reference of the axle centre both need. makeController() builds the one
// ControllerParams::method names. All outputs go through the limits of the law (A2).
#pragma once

#include <deque>
#include <memory>

#include "pioneer_tracking/core/controller.hpp"

namespace pioneer_tracking {

/// ψ_r of the reference axle, integrated along the reference.
/// The reference of the axle centre. Our state's (x, y) is the controlled point a distance a
/// ahead of the wheel axle (eq. 1), and the trajectory is that point's. Kanayama's law and pure
/// pursuit are written for the axle centre of a unicycle, so each needs a reference *unicycle*
/// trajectory (q_r, ψ_r) whose point q_r + a (cos ψ_r, sin ψ_r) is exactly the reference p_r(t).
/// Differentiating that constraint gives, with h_r = (cos ψ_r, sin ψ_r), n_r = (−sin ψ_r, cos ψ_r):
///
///   v_r = h_r · ṗ_r,   ω_r = ψ̇_r = n_r · ṗ_r / a,   q_r = p_r − a h_r
///
/// and q̇_r = v_r h_r, i.e. the reference is a feasible unicycle motion (no side slip). ψ_r is the
/// solution of the first-order ODE above (the zero dynamics of the point; for forward motion it
/// settles onto the direction of motion at the rate |ṗ_r| / a). It is integrated with RK4 along
/// the trajectory's exact velocity from ψ_r(0) = the direction of ṗ_r(0) (the robot's heading when
/// the reference is at rest). Only the first derivative of p_r is needed, so the same construction
/// works on the force field's two-point reference (velocity (x_ref(k+1) − x_ref(k)) / To).
class AxleReference {
 public:
  void reset() { have_ = false; }
  bool have() const { return have_; }
  double psi() const { return psi_; }
  /// ψ_r at trajectory time t, integrated from the last call (RK4 on the trajectory's velocity);
  /// (re)initialised at the first call or when t went back. `psi_robot`: the initial value
  /// when the reference is at rest.
  void advance(const Trajectory& traj, double t, double a, double psi_robot);
  /// The same one period To after the last call at constant velocity `v` (the previous step's).
  void advance(const Vec2& v, double To, double a, double psi_robot);
  /// ψ_r `dt` after the last call along traj from t (not stored).
  double ahead(const Trajectory& traj, double t, double dt, double a) const;
  /// ψ_r `dt` ahead at constant velocity v (not stored).
  double ahead(const Vec2& v, double dt, double a) const;
  /// The velocity the state was last advanced to (the pair path's next interval).
  const Vec2& lastVelocity() const { return v_last_; }
  void setLastVelocity(const Vec2& v) { v_last_ = v; }

 private:
  bool have_ = false;
  double psi_ = 0.0, t_ = 0.0;
  Vec2 v_last_ = Vec2::Zero();
};

/// Kanayama et al. (1990), kinematic (method kanayama) or through eq. (7) (kanayama_dynamic).
/// Kanayama, Kimura, Miyazaki, Noguchi, "A stable tracking control method for an autonomous mobile
/// robot", Proc. IEEE ICRA 1990, pp. 384–389: with the error in the robot frame
///
///   [e_x, e_y] = R(−ψ) (q_r − q),   e_θ = wrap(ψ_r − ψ),   q = (x, y) − a (cos ψ, sin ψ)
///   v = v_r cos e_θ + K_x e_x
///   ω = ω_r + v_r (K_y e_y + K_θ sin e_θ)
///
/// the reference (e = 0) is uniformly asymptotically stable for v_r > 0 and any K_x, K_y, K_θ > 0
/// (Lyapunov function V = (e_x² + e_y²)/2 + (1 − cos e_θ)/K_y); linearised about e = 0 the lateral
/// loop is critically damped at K_θ = 2 √K_y (the paper's recommendation). `kanayama` sends (v, ω)
/// directly (a kinematic controller, as published); `kanayama_dynamic` feeds them as the desired
/// velocities (ud, ωd) through the paper's inverse-dynamics step, eq. (7), as the linear-algebra
/// law does with its own (dynamicCompensation()).
class KanayamaController : public TrackingController {
 public:
  /// Throws InvalidParameter unless `params` validates with method kanayama or kanayama_dynamic.
  explicit KanayamaController(const ControllerParams& params);
  const ControllerParams& params() const override { return params_; }
  ParamErrors setParams(const ControllerParams& params) override;
  void reset() override {
    ref_.reset();
    sent_.clear();
  }
  ControllerOutput step(const State& x, const Trajectory& traj, double t,
                        const Vec2& offset) override;
  ControllerOutput step(const State& x, const ReferencePair& ref) override;
  using TrackingController::step;
  /// The command actually sent (the latency predictor's memory).
  void sent(const Command& c) override;

  /// The law itself for a reference point p_r, its velocity v and the axle heading ψ_r.
  ControllerOutput law(const State& x, const Vec2& p_r, const Vec2& v, double psi_r) const;

 private:
  /// With `latency` > 0: the law on the state predicted that far ahead (predictAhead(), the same
  /// Smith predictor as the linear-algebra law's) — against the reference of that instant.
  ControllerOutput remember(ControllerOutput out);
  ControllerParams params_;
  AxleReference ref_;
  std::deque<Command> sent_;  ///< the last commands sent, newest last
};

/// Pure pursuit (Coulter 1992) on the time-parameterised reference (method pure_pursuit).
/// Pure pursuit, R. C. Coulter, "Implementation of the pure pursuit path tracking algorithm",
/// CMU-RI-TR-92-01 (1992): the axle is steered on the arc through a goal point a look-ahead ahead
/// on the path, curvature γ = 2 g_y / L² with (g_x, g_y) the goal in the robot frame and L its
/// distance (Coulter's eq. for the arc). Our path is time-parameterised, so the goal is the
/// reference axle point at t + T_L (`pursuit_lookahead`, a look-ahead distance of v_r T_L), and
/// the speed keeps pace with the reference in time: v = v_r(t) + k_v e_x (`pursuit_k_v`, e_x the
/// along-track error of the axle as above; Coulter's vehicle drives at a set speed). ω = v γ.
class PurePursuitController : public TrackingController {
 public:
  explicit PurePursuitController(const ControllerParams& params);
  const ControllerParams& params() const override { return params_; }
  ParamErrors setParams(const ControllerParams& params) override;
  void reset() override { ref_.reset(); }
  ControllerOutput step(const State& x, const Trajectory& traj, double t,
                        const Vec2& offset) override;
  ControllerOutput step(const State& x, const ReferencePair& ref) override;
  using TrackingController::step;

  /// The law for the reference point p_r, its velocity v, ψ_r, and the goal (axle) point.
  ControllerOutput law(const State& x, const Vec2& p_r, const Vec2& v, double psi_r,
                       const Vec2& goal) const;

 private:
  ControllerParams params_;
  AxleReference ref_;
};

/// The controller of `params.method`. Throws InvalidParameter when `params` does not validate.
///
/// The baselines' outputs: all outputs go through the limits of the law (A2): |ω| ≤ ω_max, 0 ≤ v ≤
/// u_max (−u_max ≤ v with allow_reverse), on the desired velocities and again on the command (eq. 7
/// may ask for more). ControllerOutput: desired = x_ref(t) (the point), psi_d = psi_ez = ψ_r,
/// delta_psi = e_θ, (u_d, omega_d) = the law's (v, ω) before limits. Never throws after
/// construction; a non-finite input gives a zero command with valid == false and leaves the memory
/// untouched.
std::unique_ptr<TrackingController> makeController(const ControllerParams& params);

}  // namespace pioneer_tracking
