#include "pioneer_tracking/core/calibration.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "pioneer_tracking/core/angles.hpp"

namespace pioneer_tracking {

const ParamTable<CalibrationParams>& CalibrationParams::params() {
  using P = CalibrationParams;
  static const ParamTable<P> table = {
      makeParam("latency_max", &P::latency_max, Range::closed(0, 20), "samples",
                "the largest actuation latency the calibration considers"),
      makeParam("latency_margin", &P::latency_margin, Range::open(0.0, 1.0), "",
                "the latency is clear when its cost (the velocity changes its model leaves "
                "unexplained) is below this x every other candidate's"),
      makeParam("min_explained", &P::min_explained, Range::closed(0.0, 1.0), "",
                "trusted only when each velocity row's model explains at least this fraction "
                "of the velocity changes"),
  };
  return table;
}

ParamErrors CalibrationParams::validate() const { return validateTable(*this, params()); }

const ParamTable<ExcitationParams>& ExcitationParams::params() {
  using P = ExcitationParams;
  static const ParamTable<P> table = {
      makeParam("box_size", &P::box_size, Range::closed(0.8, 10.0), "m",
                "side of the square the robot's centre stays in: it begins at the start position "
                "and extends ahead of the robot, half of it to each side"),
      makeParam("edge", &P::edge, Range::closed(0.05, 2.0), "m",
                "the turn back toward the box's centre starts this far inside its inner circle"),
      makeParam("lookahead", &P::lookahead, Range::closed(0.0, 5.0), "s",
                "... for the robot's centre predicted this far ahead at its speed"),
      makeParam("duration", &P::duration, Range::closed(5.0, 600.0), "s",
                "how long the excitation drives (then the robot is stopped)"),
      makeParam("rest", &P::rest, Range::closed(0.0, 10.0), "s",
                "at rest before the excitation and after it (stopping)"),
      makeParam("u_min", &P::u_min, Range::closed(0.05, 0.6), "m/s",
                "the slowest forward speed commanded while moving (never reversing)"),
      makeParam("u_max", &P::u_max, Range::closed(0.05, 0.6), "m/s",
                "the fastest forward speed commanded (the paper's limit: 0.6 m/s)"),
      makeParam("omega_max", &P::omega_max, Range::closed(0.1, 1.0471975511965976), "rad/s",
                "the largest angular velocity commanded (the paper's limit: 60 deg/s)"),
      makeParam("hold_min", &P::hold_min, Range::closed(0.2, 10.0), "s",
                "each step of the commands is held at least this long"),
      makeParam("hold_max", &P::hold_max, Range::closed(0.2, 10.0), "s",
                "... and at most this long"),
      makeParam("seed", &P::seed, Range::closed(0, 1000000), "", "the sequence of the steps"),
  };
  return table;
}

ParamErrors ExcitationParams::validate() const {
  ParamErrors e = validateTable(*this, params());
  if (e.empty() && u_max < u_min)
    e.push_back(
        {"u_max", formatValue(u_max), ">= u_min", "the speed levels lie in [u_min, u_max]"});
  if (e.empty() && hold_max < hold_min)
    e.push_back({"hold_max", formatValue(hold_max), ">= hold_min",
                 "a step is held for a time "
                 "in [hold_min, hold_max]"});
  if (e.empty() && !(box_size / 2.0 - edge > 0.1))
    e.push_back({"edge", formatValue(edge), "< box_size / 2 - 0.1",
                 "the robot needs room to move inside the box's inner circle"});
  return e;
}

namespace {

// The one-step residuals of the identified rows (identification.hpp's exact discretisation) and
// of persistence (the next velocity = this one), over the samples the identifier used.
struct RowFit {
  double res_u = 0.0, res_w = 0.0, pers_u = 0.0, pers_w = 0.0;
};

// The command that acted over [k, k+1] for latency L: the one sent at k − L (zero before the log).
Command acting(const std::vector<CalibrationSample>& log, std::size_t k, int L) {
  if (k < static_cast<std::size_t>(L)) return Command{};
  const CalibrationSample& s = log[k - static_cast<std::size_t>(L)];
  return Command{s.u_c, s.omega_c};
}

bool finite(const CalibrationSample& s) {
  return std::isfinite(s.u) && std::isfinite(s.omega) && std::isfinite(s.u_c) &&
         std::isfinite(s.omega_c);
}

LatencyCandidate identifyAt(const std::vector<CalibrationSample>& log, const Theta& prior,
                            double To, int L, const IdentificationParams& ip) {
  LatencyCandidate c;
  c.latency = L;
  ThetaIdentifier id(prior, To, ip);
  for (std::size_t k = 0; k + 1 < log.size(); ++k) {
    const Command a = acting(log, k, L);
    id.add(log[k].u, log[k].omega, a, log[k + 1].u, log[k + 1].omega);
  }
  c.estimate = id.estimate();
  // The residuals of the rows as estimated, physical or not: a plant that follows its commands
  // within one period (a ≤ 0) is told apart by its latency all the same.
  const Eigen::Vector3d pu = c.estimate.row_u, pw = c.estimate.row_omega;
  RowFit f;
  for (std::size_t k = 0; k + 1 < log.size(); ++k) {
    const CalibrationSample &s = log[k], &n = log[k + 1];
    const Command a = acting(log, k, L);
    if (!finite(s) || !finite(n) || !a.isFinite()) continue;
    // the identifier's own rule: the robot at rest (and commanded so) tells nothing
    if (std::abs(s.u) < ip.min_speed && std::abs(a.u) < ip.min_speed) continue;
    const double eu = n.u - (pu(0) * s.u + pu(1) * a.u + pu(2) * s.omega * s.omega);
    const double ew = n.omega - (pw(0) * s.omega + pw(1) * a.omega + pw(2) * s.u * s.omega);
    f.res_u += eu * eu;
    f.res_w += ew * ew;
    f.pers_u += (n.u - s.u) * (n.u - s.u);
    f.pers_w += (n.omega - s.omega) * (n.omega - s.omega);
  }
  c.explained_u = f.pers_u > 0.0 ? 1.0 - f.res_u / f.pers_u : 0.0;
  c.explained_omega = f.pers_w > 0.0 ? 1.0 - f.res_w / f.pers_w : 0.0;
  if (!std::isfinite(c.explained_u)) c.explained_u = -std::numeric_limits<double>::infinity();
  if (!std::isfinite(c.explained_omega))
    c.explained_omega = -std::numeric_limits<double>::infinity();
  c.cost = (1.0 - c.explained_u) + (1.0 - c.explained_omega);
  return c;
}

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char buf[512];
  std::snprintf(buf, sizeof(buf), f, a, b, c);
  return buf;
}

}  // namespace

namespace {

// The candidate of least cost becomes the latency; clear when the runner-up explains the data
// clearly worse (or when there was only one candidate).
void chooseLatency(CalibrationResult& r, const CalibrationParams& params) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < r.candidates.size(); ++i)
    if (r.candidates[i].cost < r.candidates[best].cost) best = i;
  const LatencyCandidate& b = r.candidates[best];
  r.latency = b.latency;
  r.estimate = b.estimate;
  r.explained_u = b.explained_u;
  r.explained_omega = b.explained_omega;
  if (r.candidates.size() == 1) {
    r.latency_clear = true;
  } else {
    double second = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < r.candidates.size(); ++i) {
      if (i != best && r.candidates[i].cost < second) {
        second = r.candidates[i].cost;
        r.runner_up = r.candidates[i].latency;
      }
    }
    r.latency_ratio = second > 0.0 ? b.cost / second : 1.0;
    r.latency_clear = std::isfinite(b.cost) && r.latency_ratio < params.latency_margin;
  }
}

// A robot whose velocities follow the commands within one period (its firmware ramps the
// set-point, no lag: a ≤ a_fast) is described by the fastest row eq. (1) holds at this period —
// θ1, θ2 = kFastLead × To, i.e. a = e^(−θ4/0.4) ≈ 0.08 — with the steady-state gains
// θ4 = (1 − a)/b, θ6 and the couplings as fitted: the law then asks for the velocity itself
// (eq. 7 adds almost no lead) and keeps the robot's gains. True when r.estimate got such a fit.
bool fitFastRobot(CalibrationResult& r, const Theta& prior, double period,
                  const IdentificationParams& ip) {
  const ThetaEstimate& e = r.estimate;
  const double a_fast = 0.1;
  const bool fast_u = e.row_u(0) <= a_fast && e.row_u(1) > 0.0;
  const bool fast_w = e.row_omega(0) <= a_fast && e.row_omega(1) > 0.0;
  if (!(fast_u || fast_w)) return false;
  // One row to (lead, damping, coupling): the fastest row when a ≤ a_fast, else the first-order
  // lag it describes; false when it describes neither.
  auto toTheta = [&](const Eigen::Vector3d& row, double& lead, double& damping, double& coupling) {
    if (!row.allFinite() || !(row(1) > 0.0) || !(row(0) < 1.0)) return false;
    const double a = std::max(0.0, row(0));
    damping = (1.0 - a) / row(1);
    lead = a <= a_fast ? kFastLead * period * damping : -damping * period / std::log(a);
    coupling = row(2) / row(1);
    return std::isfinite(lead) && lead > 0.0 && std::isfinite(damping);
  };
  Theta t = prior;
  double c5 = 0.0;
  const bool ok = toTheta(e.row_u, t.theta1, t.theta4, t.theta3) &&
                  toTheta(e.row_omega, t.theta2, t.theta6, c5);
  t.theta5 = -c5;
  auto within = [&](double v, double p) { return v >= ip.bound_low * p && v <= ip.bound_high * p; };
  if (ok && within(t.theta4, prior.theta4) && within(t.theta6, prior.theta6) &&
      std::abs(t.theta3) <= ip.coupling_max && std::abs(t.theta5) <= ip.coupling_max) {
    r.estimate.theta = r.estimate.fitted = t;
    r.fast = true;
    return true;
  }
  r.reasons.push_back(fmt("the velocities follow the commands within one period, but the "
                          "fit gives theta4 %.4g, theta6 %.4g, theta3 %.3g",
                          t.theta4, t.theta6, t.theta3) +
                      fmt(", theta5 %.3g: outside the plausible range", t.theta5));
  return false;
}

// The reasons not to trust a fit (physical, bounded, certain, explaining, a clear latency).
void explainRefusals(CalibrationResult& r, bool fast_fit, const CalibrationParams& params,
                     const IdentificationParams& ip) {
  const ThetaEstimate& e = r.estimate;
  if (fast_fit) {
    // (θ1, θ2 are set, not estimated: no standard error to check)
  } else if (!e.physical) {
    const bool fast = !(e.row_u(0) > 0.0) || !(e.row_omega(0) > 0.0);
    r.reasons.push_back(
        fast ? fmt("no physical fit: the velocities follow the commands within one period (a_u "
                   "%.3g, a_omega %.3g <= 0), faster than eq. (1) describes at this period "
                   "(controller.kinematic_only may suit this robot)",
                   e.row_u(0), e.row_omega(0))
             : fmt("no physical fit: the velocities do not answer the commands as a first-order "
                   "lag (a_u %.3g, a_omega %.3g in (0, 1) and b > 0 needed)",
                   e.row_u(0), e.row_omega(0)));
  } else if (!e.bounded) {
    const Theta& f = e.fitted;
    r.reasons.push_back(
        fmt("theta outside the plausible range: theta1 %.4g s, theta2 %.4g s, theta4 %.4g",
            f.theta1, f.theta2, f.theta4) +
        fmt(", theta6 %.4g, theta3 %.3g, theta5 %.3g", f.theta6, f.theta3, f.theta5) +
        fmt(" (theta1, 2, 4, 6 within %.3g to %.3g x the prior's, |theta3|, |theta5| <= %.3g)",
            ip.bound_low, ip.bound_high, ip.coupling_max));
  }
  if (!fast_fit && e.physical &&
      (e.error_theta1 > ip.trust_error || e.error_theta2 > ip.trust_error))
    r.reasons.push_back(
        fmt("theta uncertain: relative standard errors theta1 %.0f %%, theta2 "
            "%.0f %% (at most %.0f %%)",
            100.0 * e.error_theta1, 100.0 * e.error_theta2, 100.0 * ip.trust_error));
  if (r.explained_u < params.min_explained || r.explained_omega < params.min_explained)
    r.reasons.push_back(
        fmt("residual too large: the model explains %.0f %% (u) and %.0f %% "
            "(omega) of the velocity changes, at least %.0f %% needed",
            100.0 * r.explained_u, 100.0 * r.explained_omega, 100.0 * params.min_explained));
  if (!r.latency_clear)
    r.reasons.push_back(fmt("latency ambiguous: %.0f samples explain the data only %.2f x as "
                            "well as ",
                            r.latency, r.latency_ratio) +
                        fmt("%.0f (clear below %.2f)", r.runner_up, params.latency_margin));
}

}  // namespace

CalibrationResult calibrate(const std::vector<CalibrationSample>& log, const Theta& prior,
                            double period, const CalibrationParams& params, int fixed_latency,
                            const IdentificationParams& identification) {
  ParamErrors errors = params.validate();
  if (!(period > 0.0) || !std::isfinite(period))
    errors.push_back({"period", formatValue(period), "(0, +inf)", ""});
  if (fixed_latency > 1000)
    errors.push_back({"latency", formatValue(fixed_latency), "[0, 1000]", ""});
  throwIfInvalid(errors);
  IdentificationParams ip = identification;
  ip.forgetting = 1.0;  // the whole log counts alike
  CalibrationResult r;
  const int lo = fixed_latency >= 0 ? fixed_latency : 0;
  const int hi = fixed_latency >= 0 ? fixed_latency : params.latency_max;
  for (int L = lo; L <= hi; ++L) r.candidates.push_back(identifyAt(log, prior, period, L, ip));
  chooseLatency(r, params);
  const ThetaEstimate& e = r.estimate;
  if (e.samples < ip.min_samples) {
    r.reasons.push_back("excitation too small: " + std::to_string(e.samples) +
                        " moving samples, at least " + std::to_string(ip.min_samples) +
                        " needed (drive longer)");
    return r;  // nothing else to say about so little
  }
  if (!e.excited)
    r.reasons.push_back(
        fmt("excitation too small: the data do not pin theta down (covariance "
            "traces %.3g, %.3g; below %.3g needed: more speed steps and turns)",
            e.trace_u, e.trace_omega, ip.excitation_trace));
  const bool fast_fit = fitFastRobot(r, prior, period, ip);
  explainRefusals(r, fast_fit, params, ip);
  r.trusted = r.reasons.empty() && (r.estimate.trusted || (fast_fit && r.estimate.excited));
  if (r.reasons.empty() && !r.trusted) r.reasons.push_back("the identification is not trusted");
  return r;
}

std::string CalibrationResult::summary() const {
  std::string s = "latency " + std::to_string(latency) + " samples (";
  if (runner_up < 0)
    s += "given";
  else
    s += std::string(latency_clear ? "clear" : "AMBIGUOUS") +
         fmt(": cost %.3g x the runner-up's, ", latency_ratio) + std::to_string(runner_up) +
         " samples";
  s += ")";
  if (fast)
    s += fmt(", faster than one period: theta1 %.4f s, theta2 %.4f s set (the fastest row at "
             "this period)",
             estimate.fitted.theta1, estimate.fitted.theta2) +
         fmt(", theta4 %.4f, theta6 %.4f", estimate.fitted.theta4, estimate.fitted.theta6);
  else if (estimate.physical)
    s += fmt(", theta1 %.4f s (+-%.0f %%)", estimate.fitted.theta1, 100.0 * estimate.error_theta1) +
         fmt(", theta2 %.4f s (+-%.0f %%)", estimate.fitted.theta2, 100.0 * estimate.error_theta2) +
         fmt(", theta4 %.4f, theta6 %.4f", estimate.fitted.theta4, estimate.fitted.theta6);
  s += fmt(", explained %.0f %% (u) %.0f %% (omega), %.0f samples", 100.0 * explained_u,
           100.0 * explained_omega, static_cast<double>(estimate.samples));
  s += trusted ? ": trusted" : ": NOT trusted";
  return s;
}

const char* toString(ExcitationPhase p) {
  switch (p) {
    case ExcitationPhase::kRest:
      return "rest";
    case ExcitationPhase::kExcite:
      return "excite";
    case ExcitationPhase::kReturn:
      return "return";
    case ExcitationPhase::kStopping:
      return "stopping";
    case ExcitationPhase::kDone:
      return "done";
  }
  return "?";
}

Excitation::Excitation(const ExcitationParams& params, double period)
    : params_(params), period_(period) {
  ParamErrors e = params_.validate();
  if (!(period > 0.0) || !std::isfinite(period))
    e.push_back({"period", formatValue(period), "(0, +inf)", ""});
  throwIfInvalid(e);
  start(Pose2{});
}

void Excitation::start(const Pose2& base) {
  start_ = base;
  center_ = base.apply(Vec2(params_.box_size / 2.0, 0.0));
  k_ = 0;
  hold_left_ = 0;
  current_ = Command{};
  returning_ = false;
  state_ = 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(params_.seed + 1);
}

bool Excitation::inside(const Vec2& p) const {
  const Vec2 d = p - start_.position();
  const double c = std::cos(start_.yaw), s = std::sin(start_.yaw);
  const double x = c * d.x() + s * d.y(), y = -s * d.x() + c * d.y();
  const double tol = kBoxTolerance;  // odometry noise at the start, the position's own jitter
  return x >= -tol && x <= params_.box_size + tol && std::abs(y) <= params_.box_size / 2.0 + tol;
}

std::uint64_t Excitation::next() {  // splitmix64: the same sequence on every platform
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

void Excitation::drawStep() {
  // Three speed levels in [u_min, u_max], five turn rates in [−omega_max, omega_max]; a step
  // always changes something (else it would be no step).
  const Command old = current_;
  for (int tries = 0; tries < 16; ++tries) {
    const double fu = static_cast<double>(next() % 3) / 2.0;
    const double fw = static_cast<double>(next() % 5) / 2.0 - 1.0;
    current_ =
        Command{params_.u_min + fu * (params_.u_max - params_.u_min), fw * params_.omega_max};
    if (current_.u != old.u || current_.omega != old.omega) break;
  }
  const long lo = std::max(1L, std::lround(params_.hold_min / period_));
  const long hi = std::max(lo, std::lround(params_.hold_max / period_));
  hold_left_ = lo + static_cast<long>(next() % static_cast<std::uint64_t>(hi - lo + 1));
}

ExcitationStep Excitation::step(const Pose2& base, double u_measured) {
  ExcitationStep s;
  const long rest = std::lround(params_.rest / period_);
  const long moving = std::lround(params_.duration / period_);
  const long k = k_++;
  s.outside = !inside(base.position());
  if (k < rest) {
    s.phase = ExcitationPhase::kRest;
    return s;
  }
  if (k >= rest + moving) {
    s.phase = k >= 2 * rest + moving ? ExcitationPhase::kDone : ExcitationPhase::kStopping;
    return s;
  }
  // Turn back toward the centre when the centre predicted ahead would leave the inner circle
  // heading outward; go on with the steps once heading within 30 degrees of the centre.
  const Vec2 heading(std::cos(base.yaw), std::sin(base.yaw));
  const Vec2 ahead = base.position() + std::max(0.0, u_measured) * params_.lookahead * heading;
  const Vec2 to_center = center_ - base.position();
  const double r_free = params_.box_size / 2.0 - params_.edge;
  const double bearing =
      wrapToPi(std::atan2(to_center.y(), to_center.x()) - base.yaw);  // to the centre
  if (!returning_ && (ahead - center_).norm() > r_free && heading.dot(-to_center) > 0.0)
    returning_ = true;
  if (returning_ && std::abs(bearing) < M_PI / 6.0) {
    returning_ = false;
    hold_left_ = 0;  // a new step now
  }
  if (returning_) {
    s.phase = ExcitationPhase::kReturn;
    s.command = Command{params_.u_min, bearing >= 0.0 ? params_.omega_max : -params_.omega_max};
    current_ = s.command;
    return s;
  }
  if (hold_left_ <= 0) drawStep();
  --hold_left_;
  s.phase = ExcitationPhase::kExcite;
  s.command = current_;
  return s;
}

bool inStopZone(const std::vector<Vec2>& points_base, const Shape& footprint, double distance,
                double margin) {
  double front = -1e9, half_width = 0.0;
  for (const auto& p : footprint.points) {
    front = std::max(front, p.x());
    half_width = std::max(half_width, std::abs(p.y()));
  }
  for (const auto& p : points_base) {
    if (p.x() >= front - 1e-9 && p.x() <= front + distance &&
        std::abs(p.y()) <= half_width + margin)
      return true;
  }
  return false;
}

}  // namespace pioneer_tracking
