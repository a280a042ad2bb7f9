#include "pioneer_tracking/core/baselines.hpp"

#include <algorithm>
#include <cmath>

#include "pioneer_tracking/core/angles.hpp"
#include "pioneer_tracking/core/nmpc.hpp"

namespace pioneer_tracking {

namespace {

// ψ̇_r = n_r · ṗ_r / a (baselines.hpp).
double psiRate(double psi, const Vec2& v, double a) {
  return (-std::sin(psi) * v.x() + std::cos(psi) * v.y()) / a;
}

constexpr double kMaxSubstep = 0.05;  // [s] RK4 step of the ψ_r integration (a/|v| ≈ 0.5 s)

// RK4 of ψ̇_r from t0 over dt with the velocity vel(τ).
template <class Vel>
double integratePsi(double psi, double t0, double dt, double a, const Vel& vel) {
  if (!(dt > 0.0)) return psi;
  const int n = std::max(1, static_cast<int>(std::ceil(dt / kMaxSubstep - 1e-9)));
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    const double t = t0 + i * h;
    const Vec2 v0 = vel(t), vm = vel(t + 0.5 * h), v1 = vel(t + h);
    const double k1 = psiRate(psi, v0, a);
    const double k2 = psiRate(psi + 0.5 * h * k1, vm, a);
    const double k3 = psiRate(psi + 0.5 * h * k2, vm, a);
    const double k4 = psiRate(psi + h * k3, v1, a);
    psi += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return psi;
}

double initialPsi(const Vec2& v, double psi_robot) {
  return v.norm() > 1e-9 ? std::atan2(v.y(), v.x()) : psi_robot;
}

// The limits (A2) on the law's (v, ω), then eq. (7) when asked, then the limits on the command.
void finish(const ControllerParams& p, double uMin, bool dynamic, const State& x,
            ControllerOutput& out) {
  limitAndCompensate(p, p.model.theta, uMin, dynamic, x, out);
  out.predicted = x;
  out.valid = out.command.isFinite();
  if (!out.valid) out = ControllerOutput{};
}

ParamErrors checkMethod(const ControllerParams& p, std::initializer_list<TrackingMethod> ok,
                        const char* what) {
  ParamErrors e = p.validate();
  if (!e.empty()) return e;
  for (TrackingMethod m : ok)
    if (p.method == m) return e;
  e.push_back({"method", toString(p.method), what,
               "this controller runs another law (makeController() builds the right one)"});
  return e;
}

}  // namespace

// --- AxleReference --------------------------------------------------------------------------

void AxleReference::advance(const Trajectory& traj, double t, double a, double psi_robot) {
  if (!have_ || t < t_ - 1e-9) {
    // The direction the reference leaves in (a trajectory is at rest at t = 0 itself).
    const Vec2 v = traj.sample(t).v;
    psi_ = initialPsi(v.norm() > 1e-9 ? v : traj.sample(t + 1e-6).v, psi_robot);
    have_ = true;
  } else {
    psi_ = integratePsi(psi_, t_, t - t_, a, [&](double tau) { return traj.sample(tau).v; });
  }
  t_ = t;
}

void AxleReference::advance(const Vec2& v, double To, double a, double psi_robot) {
  if (!have_) {
    psi_ = initialPsi(v, psi_robot);
    have_ = true;
    t_ = 0.0;
    return;
  }
  psi_ = integratePsi(psi_, 0.0, To, a, [&](double) { return v_last_; });
  t_ += To;
}

double AxleReference::ahead(const Trajectory& traj, double t, double dt, double a) const {
  return integratePsi(psi_, t, dt, a, [&](double tau) { return traj.sample(tau).v; });
}

double AxleReference::ahead(const Vec2& v, double dt, double a) const {
  return integratePsi(psi_, 0.0, dt, a, [&](double) { return v; });
}

// --- Kanayama -------------------------------------------------------------------------------

KanayamaController::KanayamaController(const ControllerParams& params) : params_(params) {
  throwIfInvalid(checkMethod(params, {TrackingMethod::kKanayama, TrackingMethod::kKanayamaDynamic},
                             "kanayama, "
                             "kanayama_dynamic"));
}

ParamErrors KanayamaController::setParams(const ControllerParams& params) {
  ParamErrors e = checkMethod(params, {TrackingMethod::kKanayama, TrackingMethod::kKanayamaDynamic},
                              "kanayama, kanayama_dynamic");
  if (e.empty()) params_ = params;
  return e;
}

ControllerOutput KanayamaController::law(const State& x, const Vec2& p_r, const Vec2& v,
                                         double psi_r) const {
  ControllerOutput out;
  const ControllerParams& p = params_;
  const double a = p.model.a;
  const Vec2 h_r(std::cos(psi_r), std::sin(psi_r)), n_r(-h_r.y(), h_r.x());
  const double v_r = h_r.dot(v), w_r = n_r.dot(v) / a;
  const Vec2 q_r = p_r - a * h_r;  // the reference axle centre
  const double c = std::cos(x.psi), s = std::sin(x.psi);
  const Vec2 q(x.x - a * c, x.y - a * s);  // the robot's axle centre
  const Vec2 d = q_r - q;
  const double ex = c * d.x() + s * d.y(), ey = -s * d.x() + c * d.y();
  const double eth = wrapToPi(psi_r - x.psi);
  out.desired = p_r;
  out.psi_ez = out.psi_d = psi_r;
  out.delta_psi = eth;
  out.u_d = v_r * std::cos(eth) + p.kanayama_k_x * ex;
  out.omega_d = w_r + v_r * (p.kanayama_k_y * ey + p.kanayama_k_theta * std::sin(eth));
  finish(p, uMin(), p.method == TrackingMethod::kKanayamaDynamic, x, out);
  return out;
}

ControllerOutput KanayamaController::step(const State& x, const Trajectory& traj, double t,
                                          const Vec2& offset) {
  const double L = params_.latency;
  const TrajectorySample smp = traj.sample(t + L);
  if (!x.isFinite() || !std::isfinite(t) || !smp.p.allFinite() || !smp.v.allFinite() ||
      !offset.allFinite())
    return remember(ControllerOutput{});
  const State xp = predictAhead(params_.model, sent_, x, L, params_.period);
  ref_.advance(traj, t + L, params_.model.a, xp.psi);
  ref_.setLastVelocity(smp.v);
  ControllerOutput out = law(xp, smp.p + offset, smp.v, ref_.psi());
  out.predicted = xp;
  return remember(out);
}

ControllerOutput KanayamaController::step(const State& x, const ReferencePair& ref) {
  // The pair is the reference `latency` ahead already (TrackerCore takes it at latencyInUse()).
  if (!x.isFinite() || !ref.now.allFinite() || !ref.next.allFinite())
    return remember(ControllerOutput{});
  const State xp = predictAhead(params_.model, sent_, x, params_.latency, params_.period);
  const Vec2 v = (ref.next - ref.now) / params_.period;
  ref_.advance(v, params_.period, params_.model.a, xp.psi);
  ref_.setLastVelocity(v);
  ControllerOutput out = law(xp, ref.now, v, ref_.psi());
  out.predicted = xp;
  return remember(out);
}

ControllerOutput KanayamaController::remember(ControllerOutput out) {
  rememberSent(sent_, out.command, params_.latency, params_.period);
  return out;
}

void KanayamaController::sent(const Command& c) { replaceLastSent(sent_, c); }

// --- Pure pursuit ---------------------------------------------------------------------------

PurePursuitController::PurePursuitController(const ControllerParams& params) : params_(params) {
  throwIfInvalid(checkMethod(params, {TrackingMethod::kPurePursuit}, "pure_pursuit"));
}

ParamErrors PurePursuitController::setParams(const ControllerParams& params) {
  ParamErrors e = checkMethod(params, {TrackingMethod::kPurePursuit}, "pure_pursuit");
  if (e.empty()) params_ = params;
  return e;
}

ControllerOutput PurePursuitController::law(const State& x, const Vec2& p_r, const Vec2& v,
                                            double psi_r, const Vec2& goal) const {
  ControllerOutput out;
  const ControllerParams& p = params_;
  const double a = p.model.a;
  const Vec2 h_r(std::cos(psi_r), std::sin(psi_r));
  const double v_r = h_r.dot(v);
  const Vec2 q_r = p_r - a * h_r;
  const double c = std::cos(x.psi), s = std::sin(x.psi);
  const Vec2 q(x.x - a * c, x.y - a * s);
  const Vec2 d = q_r - q, g = goal - q;
  const double ex = c * d.x() + s * d.y();
  const double gx = c * g.x() + s * g.y(), gy = -s * g.x() + c * g.y();
  const double L2 = gx * gx + gy * gy;
  const double gamma = L2 > 1e-12 ? 2.0 * gy / L2 : 0.0;  // Coulter: γ = 2 x / l² (his axes)
  out.desired = p_r;
  out.psi_ez = out.psi_d = psi_r;
  out.delta_psi = wrapToPi(psi_r - x.psi);
  out.u_d = v_r + p.pursuit_k_v * ex;
  // The curvature at the speed actually asked for (after its limit), so that the arc is kept.
  const double v_cmd = std::clamp(out.u_d, uMin(), p.u_max);
  out.omega_d = v_cmd * gamma;
  finish(p, uMin(), false, x, out);
  return out;
}

ControllerOutput PurePursuitController::step(const State& x, const Trajectory& traj, double t,
                                             const Vec2& offset) {
  const TrajectorySample smp = traj.sample(t);
  const double T = params_.pursuit_lookahead, a = params_.model.a;
  const Vec2 p_goal = traj.position(t + T) + offset;
  if (!x.isFinite() || !std::isfinite(t) || !smp.p.allFinite() || !smp.v.allFinite() ||
      !offset.allFinite() || !p_goal.allFinite())
    return ControllerOutput{};
  ref_.advance(traj, t, a, x.psi);
  ref_.setLastVelocity(smp.v);
  const double psi_g = ref_.ahead(traj, t, T, a);
  const Vec2 goal = p_goal - a * Vec2(std::cos(psi_g), std::sin(psi_g));
  return law(x, smp.p + offset, smp.v, ref_.psi(), goal);
}

ControllerOutput PurePursuitController::step(const State& x, const ReferencePair& ref) {
  if (!x.isFinite() || !ref.now.allFinite() || !ref.next.allFinite()) return ControllerOutput{};
  const double T = params_.pursuit_lookahead, a = params_.model.a;
  const Vec2 v = (ref.next - ref.now) / params_.period;
  ref_.advance(v, params_.period, a, x.psi);
  ref_.setLastVelocity(v);
  // Only two reference points: the goal is extrapolated at their velocity.
  const double psi_g = ref_.ahead(v, T, a);
  const Vec2 goal = ref.now + T * v - a * Vec2(std::cos(psi_g), std::sin(psi_g));
  return law(x, ref.now, v, ref_.psi(), goal);
}

// --- Factory --------------------------------------------------------------------------------

std::unique_ptr<TrackingController> makeController(const ControllerParams& params) {
  throwIfInvalid(params.validate());
  switch (params.method) {
    case TrackingMethod::kLinearAlgebra:
      return std::make_unique<LinearAlgebraController>(params);
    case TrackingMethod::kKanayama:
    case TrackingMethod::kKanayamaDynamic:
      return std::make_unique<KanayamaController>(params);
    case TrackingMethod::kPurePursuit:
      return std::make_unique<PurePursuitController>(params);
    case TrackingMethod::kNmpc:
      return std::make_unique<NmpcController>(params);
  }
  throw InvalidParameter({{"method", "?", joinChoices(trackingMethodNames()), "unknown method"}});
}

}  // namespace pioneer_tracking
