#include "pioneer_tracking/core/identification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pioneer_tracking {

const ParamTable<IdentificationParams>& IdentificationParams::params() {
  using P = IdentificationParams;
  static const ParamTable<P> table = {
      makeParam("forgetting", &P::forgetting, Range::openClosed(0.5, 1.0), "",
                "RLS forgetting factor lambda (memory ~ period / (1 - lambda))"),
      makeParam("initial_cov", &P::initial_cov, Range::openClosed(0.0, 1e6), "",
                "initial covariance P(0) = this x I"),
      makeParam("max_trace", &P::max_trace, Range::openClosed(0.0, 1e9), "",
                "cap on the covariance's trace (no wind-up without excitation)"),
      makeParam("trust_error", &P::trust_error, Range::openClosed(0.0, 10.0), "",
                "trusted when the relative standard errors of theta1 and theta2 are below this"),
      makeParam("excitation_trace", &P::excitation_trace, Range::openClosed(0.0, 1e9), "",
                "excited enough when the (a, b) covariance trace of each row is below this"),
      makeParam("min_samples", &P::min_samples, Range::closed(1, 1000000), "",
                "and at least this many samples were used"),
      makeParam("bound_low", &P::bound_low, Range::open(0.0, 1.0), "",
                "theta1, theta2, theta4, theta6 must stay above this x the prior"),
      makeParam("bound_high", &P::bound_high, Range::open(1.0, 100.0), "",
                "... and below this x the prior"),
      makeParam("coupling_max", &P::coupling_max, Range::openClosed(0.0, 10.0), "",
                "|theta3| and |theta5| must stay below this"),
      makeParam("min_speed", &P::min_speed, Range::closed(0.0, 10.0), "m/s",
                "samples with |u| and |uc| below this are skipped (the robot at rest)"),
  };
  return table;
}

ParamErrors IdentificationParams::validate() const { return validateTable(*this, params()); }

namespace {
// p = [a, b, c] of one row from θ's (lead, damping, coupling) = (θ1, θ4, θ3) or (θ2, θ6, −θ5).
Eigen::Vector3d rowFromTheta(double lead, double damping, double coupling, double To) {
  const double a = std::exp(-damping * To / lead);
  const double b = (1.0 - a) / damping;
  return {a, b, b * coupling};
}
// Back: false when p does not map to a physical row (a ∉ (0, 1) or b ≤ 0).
bool thetaFromRow(const Eigen::Vector3d& p, double To, double& lead, double& damping,
                  double& coupling) {
  if (!(p(0) > 0.0 && p(0) < 1.0 && p(1) > 0.0) || !p.allFinite()) return false;
  damping = (1.0 - p(0)) / p(1);
  lead = -damping * To / std::log(p(0));
  coupling = p(2) / p(1);
  return std::isfinite(lead) && std::isfinite(damping) && std::isfinite(coupling);
}
}  // namespace

ThetaIdentifier::ThetaIdentifier(const Theta& prior, double period,
                                 const IdentificationParams& params)
    : prior_(prior), period_(period), params_(params) {
  ParamErrors e = params_.validate();
  if (!(period > 0.0) || !std::isfinite(period))
    e.push_back({"period", formatValue(period), "(0, +inf)", ""});
  throwIfInvalid(e);
  throwIfInvalid(prior_.validate());
  reset();
}

void ThetaIdentifier::reset() {
  for (Row* r : {&ru_, &rw_}) {
    *r = Row{};
    r->P = Mat3::Identity() * params_.initial_cov;
  }
  ru_.p = rowFromTheta(prior_.theta1, prior_.theta4, prior_.theta3, period_);
  rw_.p = rowFromTheta(prior_.theta2, prior_.theta6, -prior_.theta5, period_);
  samples_ = 0;
  have_prev_ = false;
}

void ThetaIdentifier::rls(Row& r, const Vec3& phi, const Vec3& z, double y) const {
  Vec3& p = r.p;
  Mat3& P = r.P;
  // Instrumental-variable RLS: the instrument z is correlated with the regressor phi but not with
  // the noise of the measured velocity in phi (z uses the previous sample's measurement).
  const double lambda = params_.forgetting;
  const Vec3 Pz = P * z;
  const double denom = lambda + phi.dot(Pz);
  if (!(std::abs(denom) > 1e-12) || !std::isfinite(denom)) return;
  const Vec3 K = Pz / denom;
  const double innovation = y - phi.dot(p);
  p += K * innovation;
  P = (P - K * (phi.transpose() * P)) / lambda;
  const double tr = P.trace();
  if (tr > params_.max_trace) P *= params_.max_trace / tr;  // no wind-up
  // The estimate's covariance is P M Pᵀ, the IV sandwich with the forgetting weights squared and a
  // Newey–West middle of lag 1: M = Σ λ^(2(n−i)) [e_i² z_i z_iᵀ + e_i e_(i−1) (z_i z_(i−1)ᵀ +
  // z_(i−1) z_iᵀ)]. The lag-1 term is there because the residual is moving-average: the noise of
  // the measured u(k) is in the regressor and (one sample later) in the target, e(k) = n(k+1) − a
  // n(k)
  // + …, so neighbouring residuals are correlated and largely cancel in the estimate. σ² P, the
  // plain-RLS formula, overstated the spread over seeds 2–3x (√(1 + λ) from the forgetting, the
  // rest from the correlation), so good estimates were never trusted.
  r.M = lambda * lambda * r.M + innovation * innovation * z * z.transpose();
  if (r.has_prev) {
    r.M += innovation * r.e_prev * (z * r.z_prev.transpose() + r.z_prev * z.transpose());
  }
  r.z_prev = z;
  r.e_prev = innovation;
  r.has_prev = true;
}

void ThetaIdentifier::add(double u, double omega, const Command& c, double u_next,
                          double omega_next) {
  if (!std::isfinite(u) || !std::isfinite(omega) || !c.isFinite() || !std::isfinite(u_next) ||
      !std::isfinite(omega_next))
    return;
  if (std::abs(u) < params_.min_speed && std::abs(c.u) < params_.min_speed) {
    have_prev_ = false;
    return;
  }
  if (have_prev_) {
    rls(ru_, Vec3(u, c.u, omega * omega), Vec3(u_prev_, c.u, w_prev_ * w_prev_), u_next);
    rls(rw_, Vec3(omega, c.omega, u * omega), Vec3(w_prev_, c.omega, u_prev_ * w_prev_),
        omega_next);
    ++samples_;
  }
  u_prev_ = u;
  w_prev_ = omega;
  have_prev_ = true;
}

ThetaEstimate ThetaIdentifier::estimate() const {
  ThetaEstimate e;
  e.theta = prior_;
  // Confidence in the parameters that matter (a, b: lead and damping); the coupling terms' (θ3,
  // θ5, tiny on a Pioneer) regressors ω², u ω are small and stay uncertain for long.
  e.trace_u = ru_.P(0, 0) + ru_.P(1, 1);
  e.trace_omega = rw_.P(0, 0) + rw_.P(1, 1);
  e.samples = samples_;
  e.row_u = ru_.p;
  e.row_omega = rw_.p;
  e.excited = e.trace_u < params_.excitation_trace && e.trace_omega < params_.excitation_trace;
  Theta t = prior_;
  double c5 = 0.0;
  const bool ok_u = thetaFromRow(ru_.p, period_, t.theta1, t.theta4, t.theta3);
  const bool ok_w = thetaFromRow(rw_.p, period_, t.theta2, t.theta6, c5);
  t.theta5 = -c5;
  e.fitted = prior_;
  if (!ok_u || !ok_w) return e;
  e.physical = true;
  e.fitted = t;
  e.theta = t;
  auto within = [&](double v, double p) {
    const double lo = std::min(params_.bound_low * p, params_.bound_high * p);
    const double hi = std::max(params_.bound_low * p, params_.bound_high * p);
    return v >= lo && v <= hi;
  };
  const bool bounded = within(t.theta1, prior_.theta1) && within(t.theta2, prior_.theta2) &&
                       within(t.theta4, prior_.theta4) && within(t.theta6, prior_.theta6) &&
                       std::abs(t.theta3) <= params_.coupling_max &&
                       std::abs(t.theta5) <= params_.coupling_max;
  // Relative standard errors of θ1 and θ2 by the delta method on (a, b) with their covariance
  // C = (P M Pᵀ)_ab (see rls()): θ1 = −θ4 To / ln a with θ4 = (1 − a) / b, so
  //   ln θ1 = ln(1 − a) − ln b − ln(−ln a) + ln To,
  //   ∂ln θ1/∂a = −1/(1 − a) − 1/(a ln a),   ∂ln θ1/∂b = −1/b.
  // Both a and b move θ1 (a's variance alone, δθ1/θ1 ≈ δa/(a |ln a|), ignores θ4's share); the
  // spread over seeds is the check (test_identification: ReportedErrorMatchesTheSpreadOverSeeds).
  auto rel = [](const Row& r) {
    const double a = r.p(0), b = r.p(1);
    const double la = std::log(a);
    if (!(a > 0.0 && a < 1.0) || !(b > 0.0) || std::abs(la) < 1e-12)
      return std::numeric_limits<double>::infinity();
    const Eigen::Vector2d g(-1.0 / (1.0 - a) - 1.0 / (a * la), -1.0 / b);
    const Mat3 cov = r.P * r.M * r.P.transpose();
    const double v = g.dot(cov.topLeftCorner<2, 2>() * g);
    return std::sqrt(std::max(v, 0.0));
  };
  e.error_theta1 = rel(ru_);
  e.error_theta2 = rel(rw_);
  // Excited: the residuals say nothing on data that do not excite the model (a straight line at
  // constant speed fits any a on the ridge b = (1 − a)/θ4 exactly), so P itself must be small too.
  const bool excited = e.excited;
  e.bounded = bounded;
  e.trusted = bounded && excited && samples_ >= params_.min_samples &&
              e.error_theta1 <= params_.trust_error && e.error_theta2 <= params_.trust_error;
  if (!bounded) e.theta = prior_;
  return e;
}

Theta ThetaIdentifier::thetaOrPrior() const {
  const ThetaEstimate e = estimate();
  return e.trusted ? e.theta : prior_;
}

}  // namespace pioneer_tracking
