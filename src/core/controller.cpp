#include "pioneer_tracking/core/controller.hpp"

#include <algorithm>
#include <cmath>

#include "pioneer_tracking/core/angles.hpp"

namespace pioneer_tracking {

ControllerParams ControllerParams::paperPreset() {
  ControllerParams p;
  p.model = ModelParams{};
  p.period = 0.1;
  p.k_x = p.k_y = 0.9;
  p.k_psi = 0.0;
  p.k_u = p.k_omega = 1.0;
  p.u_max = 0.6;
  p.omega_max = 60.0 * M_PI / 180.0;
  p.allow_reverse = true;  // (A2) is symmetric: |u| <= u_max
  p.kinematic_only = false;
  p.mid_heading = p.predict_step = p.exact_inverse = false;  // the law as printed
  p.estimate_latency = p.estimate_response = p.limit_cycle_guard = false;
  p.velocity_ramp = false;
  p.estimate_disturbance = false;
  p.estimate_offset = p.offset_slope = false;
  return p;
}

ControllerParams ControllerParams::defaults() { return ControllerParams{}; }

const std::vector<std::string>& trackingMethodNames() {
  static const std::vector<std::string> names = {"linear_algebra", "kanayama", "kanayama_dynamic",
                                                 "pure_pursuit", "nmpc"};
  return names;
}

const char* toString(TrackingMethod m) {
  const int i = static_cast<int>(m);
  const auto& n = trackingMethodNames();
  return i >= 0 && i < static_cast<int>(n.size()) ? n[static_cast<std::size_t>(i)].c_str() : "?";
}

const ParamTable<ControllerParams>& ControllerParams::params() {
  using P = ControllerParams;
  static const ParamTable<P> table = [] {
    ParamTable<P> t = {
        makeEnumParam("method", &P::method, trackingMethodNames(),
                      "the tracking law: linear_algebra (the paper's), or a baseline: kanayama "
                      "(Kanayama et al. 1990), kanayama_dynamic (the same through eq. 7), "
                      "pure_pursuit (Coulter 1992), nmpc (nonlinear MPC on eq. 1, Ipopt)"),
        makeParam("period", &P::period, Range::openClosed(0.0, 1.0), "s",
                  "sample period To the law is designed for (the odometry period)"),
        makeParam("k_x", &P::k_x, Range::open(0.0, 1.0), "",
                  "weight of the x error in the desired point, eq. (A13)"),
        makeParam("k_y", &P::k_y, Range::open(0.0, 1.0), "",
                  "weight of the y error in the desired point, eq. (A13)"),
        makeParam("k_psi", &P::k_psi, Range::closedOpen(0.0, 1.0), "",
                  "weight of the heading error, eq. (A14); 0 in the paper preset"),
        makeParam("k_u", &P::k_u, Range::openClosed(0.0, 1.0), "",
                  "scale of the desired linear velocity, eq. (15); < 1 leaves a lag"),
        makeParam("k_omega", &P::k_omega, Range::openClosed(0.0, 1.0), "",
                  "scale of the desired angular velocity, eq. (15)"),
        makeParam("u_max", &P::u_max, Range::openClosed(0.0, 2.2), "m/s",
                  "limit on |u| and |uc| (A2); the Pioneer 3-DX's absolute maximum is 2.2 m/s"),
        makeParam("omega_max", &P::omega_max, Range::openClosed(0.0, 500.0 * M_PI / 180.0), "rad/s",
                  "limit on |omega| and |omega_c| (A2); absolute maximum 500 deg/s"),
        makeParam("allow_reverse", &P::allow_reverse, Range{}, "",
                  "allow negative linear commands (the LMS200 sees only forward)"),
        makeParam("kinematic_only", &P::kinematic_only, Range{}, "",
                  "skip the dynamic compensation of eq. (7) (kinematic baseline)"),
        makeParam("mid_heading", &P::mid_heading, Range{}, "",
                  "solve eq. (15) for the arc the point drives (B at the mid-interval heading, "
                  "the chord's length) instead of the straight step at psi_k: removes the "
                  "steady error on curves (false in the paper preset)"),
        makeParam("predict_step", &P::predict_step, Range{}, "",
                  "solve eqs. (A13)-(15) from the state predicted one period ahead against "
                  "x_ref(k+2), since the velocity of eq. (15) is reached only at k+1: removes "
                  "the law's one-sample lag (false in the paper preset)"),
        makeParam("exact_inverse", &P::exact_inverse, Range{}, "",
                  "invert the exact one-period solution of the velocity rows of eq. (1) instead "
                  "of their Euler step, eq. (7) (false in the paper preset)"),
        makeParam("adaptive", &P::adaptive, Range{}, "",
                  "identify theta online (instrumental-variable RLS); the law uses the estimate "
                  "while it is trusted, the configured theta otherwise"),
        makeParam("latency", &P::latency, Range::closed(0.0, 1.0), "s",
                  "actuation latency to compensate: the law runs on the state predicted this far "
                  "ahead (Smith predictor; 0: the paper's law)"),
        makeParam("velocity_ramp", &P::velocity_ramp, Range{}, "",
                  "with predict_step: ask the velocity at k+1 for the change of eq. (15)'s "
                  "velocities that the next command will make within [k+1, k+2] (false in the "
                  "paper preset)"),
        makeParam("estimate_latency", &P::estimate_latency, Range{}, "",
                  "estimate the actuation latency online (whole samples up to latency_max) from "
                  "how the measured velocities answer the commands; latency is used until the "
                  "data decide (false in the paper preset)"),
        makeParam("latency_max", &P::latency_max, Range::closed(0.0, 1.0), "s",
                  "the largest latency estimate_latency considers"),
        makeParam("limit_cycle_guard", &P::limit_cycle_guard, Range{}, "",
                  "a limit cycle (over 30 % of the last 5 s of commands at a limit on the path, "
                  "swinging through 20 u_max): theta1, theta2 halved (the third time: eq. 7 off) "
                  "until the next start"),
        makeParam("estimate_response", &P::estimate_response, Range{}, "",
                  "with estimate_latency: estimate how fast the robot answers too (theta1, "
                  "theta2 scaled 0.2x to 3.3x) and run the law on it"),
        makeParam("estimate_offset", &P::estimate_offset, Range{}, "",
                  "with estimate_latency: estimate the steady-state offset of each velocity "
                  "row's response (the affine term of the response estimate) and compensate it "
                  "in eq. (7) and the predictors; ignored with estimate_disturbance (false in the "
                  "paper preset)"),
        makeParam("offset_slope", &P::offset_slope, Range{}, "",
                  "estimate_offset: the offset of each velocity row affine in its own velocity "
                  "(c0 + c1 v, recursive least squares): a steady-state gain error is "
                  "compensated at every speed (false in the paper preset)"),
        makeParam("offset_gain", &P::offset_gain, Range::openClosed(0.0, 1.0), "",
                  "estimate_offset: the weight per sample with which the law's offset follows "
                  "the observers' (smaller: slower, less noise)"),
        makeParam("estimate_disturbance", &P::estimate_disturbance, Range{}, "",
                  "estimate eq. (3)'s uncertainty delta online (Remark 1 sets it to 0) from the "
                  "miss of the predicted velocity, and compensate it: integral action against a "
                  "plant that differs from theta (false in the paper preset)"),
        makeParam("disturbance_gain", &P::disturbance_gain, Range::openClosed(0.0, 1.0), "",
                  "gain per sample of the delta observer (smaller: slower, less noise)"),
        makeParam("kanayama_k_x", &P::kanayama_k_x, Range::openClosed(0.0, 100.0), "1/s",
                  "Kanayama (1990) K_x: gain of the along-track error in v (stable for any "
                  "K_x, K_y, K_theta > 0)"),
        makeParam("kanayama_k_y", &P::kanayama_k_y, Range::openClosed(0.0, 1000.0), "1/m^2",
                  "Kanayama (1990) K_y: gain of the cross-track error in omega"),
        makeParam("kanayama_k_theta", &P::kanayama_k_theta, Range::openClosed(0.0, 100.0), "1/m",
                  "Kanayama (1990) K_theta: gain of the heading error in omega (critical damping "
                  "of the linearised loop: 2 sqrt(K_y))"),
        makeParam("pursuit_lookahead", &P::pursuit_lookahead, Range::openClosed(0.0, 10.0), "s",
                  "pure pursuit: the goal point is the reference this far ahead in time"),
        makeParam("pursuit_k_v", &P::pursuit_k_v, Range::closed(0.0, 100.0), "1/s",
                  "pure pursuit: speed = reference speed + this times the along-track error"),
        makeParam("nmpc_horizon", &P::nmpc_horizon, Range::closed(2.0, 50.0), "samples",
                  "nmpc: the prediction horizon N in sample periods"),
        makeParam("nmpc_rate_weight", &P::nmpc_rate_weight, Range::closed(0.0, 100.0), "s^2",
                  "nmpc: weight of the input-rate penalty (change of uc and a*omega_c per "
                  "sample, squared) against the squared position error"),
        makeParam("nmpc_terminal_weight", &P::nmpc_terminal_weight, Range::closed(0.0, 1000.0), "",
                  "nmpc: extra weight of the position error at the horizon's end"),
        makeParam("nmpc_max_iterations", &P::nmpc_max_iterations, Range::closed(1.0, 10000.0), "",
                  "nmpc: iteration cap of one solve; a solve that reaches it is not used (the "
                  "safe command is sent and counted)"),
        makeParam("nmpc_time_budget", &P::nmpc_time_budget, Range::closed(0.0, 10.0), "s",
                  "nmpc: CPU-time budget of one solve (0: none); a solve over it is not used "
                  "(the safe command is sent and counted)"),
        makeParam("nmpc_warm_start", &P::nmpc_warm_start, Range{}, "",
                  "nmpc: start each solve from the previous plan shifted by one sample (else "
                  "from the last command held)"),
    };
    for (auto& s : nestParams(ModelParams::params(), "model/", &P::model)) t.push_back(s);
    return t;
  }();
  return table;
}

ParamErrors ControllerParams::validate() const {
  ParamErrors e = validateTable(*this, params());
  // The Smith predictor and the online identifier belong to the linear-algebra law.
  // (estimate_latency, on by default, is the linear-algebra law's: the baselines ignore it.)
  const bool kanayama = method == TrackingMethod::kKanayama ||
                        method == TrackingMethod::kKanayamaDynamic ||
                        method == TrackingMethod::kNmpc;  // the same predictor
  if (e.empty() && method != TrackingMethod::kLinearAlgebra &&
      ((latency > 0.0 && !kanayama) || adaptive)) {
    e.push_back({"method", toString(method), "linear_algebra",
                 !adaptive ? "latency compensation is implemented for linear_algebra, the "
                             "kanayama laws and nmpc only"
                           : "adaptive is implemented for linear_algebra only"});
  }
  if (e.empty() && method != TrackingMethod::kLinearAlgebra && kinematic_only) {
    e.push_back({"kinematic_only", "true", "false with a baseline method",
                 "kinematic_only selects the kinematic part of linear_algebra (use kanayama for "
                 "Kanayama's kinematic law)"});
  }
  return e;
}

Command dynamicCompensation(const Theta& th, double To, double ud, double wd, const State& x) {
  // (7), δ = 0 (Remark 1)
  return Command{th.theta1 * (ud - x.u) / To - th.theta3 * x.omega * x.omega + th.theta4 * x.u,
                 th.theta2 * (wd - x.omega) / To + th.theta5 * x.u * x.omega + th.theta6 * x.omega};
}

namespace {
/// (1 − e^(−z)) / z, continuous at z = 0 (series below |z| < 1e-4).
double phi1(double z) {
  return std::abs(z) < 1e-4 ? 1.0 - z / 2.0 + z * z / 6.0 : -std::expm1(-z) / z;
}

/// (u, ω) after To under command c: the velocity rows of eq. (1), RK4 in 4 sub-steps.
Vec2 velocityRows(const Theta& th, double u, double w, const Command& c, double To) {
  auto f = [&](const Vec2& v) {
    return Vec2((th.theta3 * v.y() * v.y() - th.theta4 * v.x() + c.u) / th.theta1,
                (-th.theta5 * v.x() * v.y() - th.theta6 * v.y() + c.omega) / th.theta2);
  };
  constexpr int kSub = 4;
  const double h = To / kSub;
  Vec2 v(u, w);
  for (int i = 0; i < kSub; ++i) {
    const Vec2 k1 = f(v), k2 = f(v + 0.5 * h * k1), k3 = f(v + 0.5 * h * k2), k4 = f(v + h * k3);
    v += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return v;
}
}  // namespace

Command exactCompensation(const Theta& th, double To, double ud, double wd, const State& x) {
  // u̇ = −(θ4/θ1) u + (uc + θ3 ω²)/θ1 over To: u(To) = A u0 + b (uc + θ3 ω̄²), b = To φ(θ4 To/θ1)/θ1
  // ω ramps from ω_k to ωd: the mean of ω² over the interval
  const double w2_mean = (x.omega * x.omega + x.omega * wd + wd * wd) / 3.0;
  const double zu = th.theta4 * To / th.theta1;
  const double Au = std::exp(-zu), bu = To * phi1(zu) / th.theta1;
  // ω̇ = −((θ5 ū + θ6)/θ2) ω + ωc/θ2 over To, ū frozen at the interval's mean
  const double u_mean = 0.5 * (x.u + ud);
  const double zw = (th.theta5 * u_mean + th.theta6) * To / th.theta2;
  const double Aw = std::exp(-zw), bw = To * phi1(zw) / th.theta2;
  Command c{(ud - Au * x.u) / bu - th.theta3 * w2_mean, (wd - Aw * x.omega) / bw};
  // One correction for what freezing the coupling terms left: integrate the velocity rows of
  // eq. (1) (RK4) under c and remove the miss through b (the remainder is then second order in
  // θ3, θ5, far below a mm/s).
  const Vec2 v1 = velocityRows(th, x.u, x.omega, c, To);
  c.u += (ud - v1.x()) / bu;
  c.omega += (wd - v1.y()) / bw;
  return c;
}

LinearAlgebraController::LinearAlgebraController(const ControllerParams& params)
    : params_(params), prior_(params.model.theta) {
  throwIfInvalid(params_.validate());
  if (params_.method != TrackingMethod::kLinearAlgebra)
    throw InvalidParameter({{"method", toString(params_.method), "linear_algebra",
                             "LinearAlgebraController runs the linear-algebra law"}});
  if (params_.adaptive) identifier_.emplace(prior_, params_.period);
  latency_ = params_.latency;
}

ParamErrors LinearAlgebraController::setParams(const ControllerParams& params) {
  ParamErrors e = params.validate();
  if (e.empty() && params.method != TrackingMethod::kLinearAlgebra)
    e.push_back({"method", toString(params.method), "linear_algebra",
                 "this controller runs the linear-algebra law (makeController() for another)"});
  if (!e.empty()) return e;
  // Live tuning: an identification in progress survives a change of gains; a new prior, period
  // or switching it off or on starts it over.
  const bool restart =
      params.adaptive != params_.adaptive || params.period != params_.period ||
      !(params.model.theta.theta1 == prior_.theta1 && params.model.theta.theta2 == prior_.theta2 &&
        params.model.theta.theta3 == prior_.theta3 && params.model.theta.theta4 == prior_.theta4 &&
        params.model.theta.theta5 == prior_.theta5 && params.model.theta.theta6 == prior_.theta6);
  const Theta in_use = params_.model.theta;
  if (params.latency != params_.latency || params.estimate_latency != params_.estimate_latency ||
      params.estimate_response != params_.estimate_response ||
      params.latency_max != params_.latency_max || params.period != params_.period || restart) {
    latency_ = params.latency;  // a new prior: the estimate starts over
    forgetResponse();
  }
  params_ = params;
  if (restart) {
    prior_ = params.model.theta;
    identifier_.reset();
    if (params_.adaptive) identifier_.emplace(prior_, params_.period);
    have_prev_ = false;
  } else if (identifier_) {
    params_.model.theta = in_use;  // keep the estimate in force
  }
  return e;
}

void LinearAlgebraController::reset() {
  has_psi_ez_ = false;
  psi_ez_ = 0.0;
  sent_.clear();
  have_prev_ = false;
  params_.model.theta = prior_;
  if (identifier_) identifier_->reset();
  latency_ = params_.latency;
  forgetResponse();
  delta_ = delta_law_ = Disturbance{};
  slope_law_ = Vec2::Zero();
  affine_of_ = {-1, -1, -1};
  guard_.clear();
  degrade_level_ = 0;
}

void LinearAlgebraController::updateDisturbance(const State& measured) {
  const double To = params_.period;
  const Theta& th = params_.model.theta;
  const int n = static_cast<int>(std::lround(latency_ / To));
  const int i = static_cast<int>(sent_.size()) - (n + 1);
  const Command acting = i >= 0 ? sent_[static_cast<std::size_t>(i)] : Command{};
  // The velocity the model (with the δ in force) predicted for now, and the miss.
  const Command with_delta{acting.u + th.theta1 * delta_.du,
                           acting.omega + th.theta2 * delta_.domega};
  const Vec2 v = velocityRows(th, prev_.u, prev_.omega, with_delta, To);
  // A constant δ moves the velocity by θ b δ over one period (b of exactCompensation).
  const double bu = To * phi1(th.theta4 * To / th.theta1);
  const double bw = To * phi1((th.theta5 * prev_.u + th.theta6) * To / th.theta2);
  const double g = params_.disturbance_gain;
  delta_.du += g * (measured.u - v.x()) / bu;
  delta_.domega += g * (measured.omega - v.y()) / bw;
  // Bounded: a δ worth more than a quarter of the limits is not a model error but a robot held
  // or pushed; it must not wind up.
  const double du_max = 0.25 * params_.u_max / th.theta1;
  const double dw_max = 0.25 * params_.omega_max / th.theta2;
  delta_.du = std::clamp(delta_.du, -du_max, du_max);
  delta_.domega = std::clamp(delta_.domega, -dw_max, dw_max);
}

void LinearAlgebraController::updateLawDelta(const State& measured) {
  if (params_.estimate_disturbance) {
    delta_law_ = delta_;
    slope_law_ = Vec2::Zero();
  } else if (params_.estimate_offset) {
    // The observers' offsets follow every miss within ≈ 2 s; the law takes their slow mean
    // (offset_gain per sample), so that noise and the transients of a turn are not compensated.
    Disturbance o;
    Vec2 slope = Vec2::Zero();
    if (params_.offset_slope)
      updateAffine(measured, o, slope);
    else
      o = responseOffset();
    const double g = params_.offset_gain;
    delta_law_.du += g * (o.du - delta_law_.du);
    delta_law_.domega += g * (o.domega - delta_law_.domega);
    slope_law_ += g * (slope - slope_law_);
  } else {
    delta_law_ = Disturbance{};
    slope_law_ = Vec2::Zero();
  }
}

void LinearAlgebraController::updateAffine(const State& measured, Disturbance& at_zero,
                                           Vec2& slope) {
  if (!params_.estimate_latency || !latency_decided_ || observe_u_.empty() ||
      params_.kinematic_only)
    return;
  const double To = params_.period;
  const int n = std::min(static_cast<int>(observe_u_.size()) - 1,
                         static_cast<int>(std::lround(latency_ / To)));
  const Theta th = scaledTheta();
  const double zu = th.theta4 * To / th.theta1;
  const double Au = std::exp(-zu), bu = To * phi1(zu) / th.theta1;
  const double zw = (th.theta5 * prev_.u + th.theta6) * To / th.theta2;
  const double Aw = std::exp(-zw), bw = To * phi1(zw) / th.theta2;
  const double vs_u = params_.u_max, vs_w = params_.omega_max;  // φ's scale
  if (affine_of_ != std::array<int, 3>{n, scale_u_, scale_w_}) {
    // A new candidate in use: start from the measurement, its observer's offset, no slope.
    affine_of_ = {n, scale_u_, scale_w_};
    const auto& ou = observe_u_[static_cast<std::size_t>(n)][static_cast<std::size_t>(scale_u_)];
    const auto& ow = observe_w_[static_cast<std::size_t>(n)][static_cast<std::size_t>(scale_w_)];
    affine_[0] = AffineRow{measured.u, ou.offset, 0.0, kAffineP, 0.0, kAffineP};
    affine_[1] = AffineRow{measured.omega, ow.offset, 0.0, kAffineP, 0.0, kAffineP};
  } else {
    const Command c = sentAgo(n + 1);
    auto fit = [](AffineRow& o, double A, double b, double input, double meas, double vs) {
      const double x1 = o.v / vs;
      const double pred = A * o.v + b * input + o.c0 + o.c1 * x1;
      const double r = meas - pred;
      const double q0 = o.p00 + o.p01 * x1, q1 = o.p01 + o.p11 * x1;  // P φ
      const double den = kLatencyForgetting + q0 + x1 * q1;
      const double k0 = q0 / den, k1 = q1 / den;
      o.c0 += k0 * r;
      o.c1 += k1 * r;
      o.p00 = (o.p00 - k0 * q0) / kLatencyForgetting;
      o.p01 = (o.p01 - k0 * q1) / kLatencyForgetting;
      o.p11 = (o.p11 - k1 * q1) / kLatencyForgetting;
      const double trace = o.p00 + o.p11;  // a direction the data do not excite must not wind up
      if (trace > 2.0 * kAffineP) {
        const double f = 2.0 * kAffineP / trace;
        o.p00 *= f;
        o.p01 *= f;
        o.p11 *= f;
      }
      o.v = pred + kObserverGain * r;
    };
    fit(affine_[0], Au, bu, c.u + prior_.theta3 * prev_.omega * prev_.omega, measured.u, vs_u);
    fit(affine_[1], Aw, bw, c.omega, measured.omega, vs_w);
  }
  // An offset o per period is a δ of o / (To φ(z)) (eq. 3's δ enters as θ δ beside c).
  const double su = To * phi1(zu), sw = To * phi1(zw);
  at_zero.du = affine_[0].c0 / su;
  at_zero.domega = affine_[1].c0 / sw;
  slope = Vec2(affine_[0].c1 / (vs_u * su), affine_[1].c1 / (vs_w * sw));
}

Disturbance LinearAlgebraController::deltaAt(const State& x) const {
  if (!params_.offset_slope || params_.estimate_disturbance) return delta_law_;
  Disturbance d = delta_law_;
  d.du += slope_law_.x() * x.u;
  d.domega += slope_law_.y() * x.omega;
  // Bounded like the δ observer: more than a quarter of the limits is a robot held or pushed.
  const Theta& th = params_.model.theta;
  const double du_max = 0.25 * params_.u_max / th.theta1;
  const double dw_max = 0.25 * params_.omega_max / th.theta2;
  d.du = std::clamp(d.du, -du_max, du_max);
  d.domega = std::clamp(d.domega, -dw_max, dw_max);
  return d;
}

Disturbance LinearAlgebraController::responseOffset() const {
  Disturbance d;
  if (!params_.estimate_offset || !params_.estimate_latency || !latency_decided_ ||
      observe_u_.empty() || params_.kinematic_only)
    return d;
  // The observers' rows: v(k) = A v(k−1) + b (c + coupling) + offset, b = To φ(z)/θ: an offset
  // held over a period is a δ of offset / (To φ(z)) (eq. 3's δ enters as θ δ beside c).
  const double To = params_.period;
  const std::size_t n =
      std::min(observe_u_.size() - 1, static_cast<std::size_t>(std::lround(latency_ / To)));
  const Theta th = scaledTheta();
  const double zu = th.theta4 * To / th.theta1;
  const double zw = (th.theta5 * prev_.u + th.theta6) * To / th.theta2;
  d.du = observe_u_[n][static_cast<std::size_t>(scale_u_)].offset / (To * phi1(zu));
  d.domega = observe_w_[n][static_cast<std::size_t>(scale_w_)].offset / (To * phi1(zw));
  // Bounded like the δ observer: more than a quarter of the limits is a robot held or pushed.
  const double du_max = 0.25 * params_.u_max / th.theta1;
  const double dw_max = 0.25 * params_.omega_max / th.theta2;
  d.du = std::clamp(d.du, -du_max, du_max);
  d.domega = std::clamp(d.domega, -dw_max, dw_max);
  return d;
}

std::vector<double> LinearAlgebraController::latencyEvidence() const {
  if (latency_miss_.empty()) return {};
  const double best = *std::min_element(latency_miss_.begin(), latency_miss_.end());
  std::vector<double> r;
  for (double m : latency_miss_) r.push_back(best > 0.0 ? m / best : 1.0);
  return r;
}

void LinearAlgebraController::forgetResponse() {
  latency_decided_ = false;
  latency_miss_.clear();
  latency_excitation_ = 0.0;
  observe_u_.clear();
  observe_w_.clear();
  scale_u_ = scale_w_ = kPriorScale;
}

double LinearAlgebraController::scaledLead(double lead, double damping, int i) const {
  // Never below the fastest row this period resolves (a calibrated fast robot scaled down).
  return std::max(lead * kResponseScales[static_cast<std::size_t>(i)],
                  kFastestLead * params_.period * std::abs(damping));
}

Theta LinearAlgebraController::scaledTheta() const {
  Theta th = prior_;
  th.theta1 = scaledLead(prior_.theta1, prior_.theta4, scale_u_);
  th.theta2 = scaledLead(prior_.theta2, prior_.theta6, scale_w_);
  return th;
}

void LinearAlgebraController::updateLatency(const State& measured) {
  const double To = params_.period;
  const int n_max = static_cast<int>(std::floor(params_.latency_max / To + 1e-9));
  const std::size_t n_count = static_cast<std::size_t>(n_max + 1);
  // The candidate scales: all of them with estimate_response, else θ as configured.
  const int lo = params_.estimate_response ? 0 : kPriorScale;
  const int hi = params_.estimate_response ? kScales - 1 : kPriorScale;
  if (observe_u_.size() != n_count) {
    // Every observer starts at the previous measurement, no offset, no score.
    RowObserver u0, w0;
    u0.v = prev_.u;
    w0.v = prev_.omega;
    std::array<RowObserver, kScales> us, ws;
    us.fill(u0);
    ws.fill(w0);
    observe_u_.assign(n_count, us);
    observe_w_.assign(n_count, ws);
    latency_miss_.assign(n_count, 0.0);
  }
  advanceObservers(measured, lo, hi);
  decideLatency(lo, hi);
}

Command LinearAlgebraController::sentAgo(int j) const {
  // sent_.back() was sent one sample ago; the command sent n samples before that acted over the
  // last period if the latency is n samples.
  const int i = static_cast<int>(sent_.size()) - j;
  return i >= 0 ? sent_[static_cast<std::size_t>(i)] : Command{};
}

int LinearAlgebraController::bestScale(const std::array<RowObserver, kScales>& row, int lo,
                                       int hi) {
  int b = lo;
  for (int i = lo; i <= hi; ++i)
    if (row[static_cast<std::size_t>(i)].miss < row[static_cast<std::size_t>(b)].miss) b = i;
  return b;
}

void LinearAlgebraController::advanceObservers(const State& measured, int lo, int hi) {
  const double To = params_.period;
  const std::size_t n_count = observe_u_.size();
  const Theta& th = prior_;
  // The exact one-period solution of each velocity row with the coupling terms frozen at the
  // previous sample (the identifier's form), per scale: v(k) = A v(k−1) + b (c + coupling).
  auto advance = [&](RowObserver& o, double A, double b, double input, double meas) {
    const double pred = A * o.v + b * input + o.offset;
    const double r = meas - pred;
    o.miss = kLatencyForgetting * o.miss + r * r;
    o.v = pred + kObserverGain * r;
    o.offset += kOffsetGain * r;
  };
  const double coupling = th.theta3 * prev_.omega * prev_.omega;
  for (int i = lo; i <= hi; ++i) {
    const double t1 = scaledLead(th.theta1, th.theta4, i), t2 = scaledLead(th.theta2, th.theta6, i);
    const double zu = th.theta4 * To / t1;
    const double Au = std::exp(-zu), bu = To * phi1(zu) / t1;
    const double zw = (th.theta5 * prev_.u + th.theta6) * To / t2;
    const double Aw = std::exp(-zw), bw = To * phi1(zw) / t2;
    for (std::size_t n = 0; n < n_count; ++n) {
      const Command c = sentAgo(static_cast<int>(n) + 1);
      advance(observe_u_[n][static_cast<std::size_t>(i)], Au, bu, c.u + coupling, measured.u);
      advance(observe_w_[n][static_cast<std::size_t>(i)], Aw, bw, c.omega, measured.omega);
    }
  }
}

void LinearAlgebraController::decideLatency(int lo, int hi) {
  const double To = params_.period;
  const double a = params_.model.a;
  const std::size_t n_count = observe_u_.size();
  // Each latency's score: its best scale per row, the ω row in m/s at the controlled point's
  // lever arm so that both weigh alike.
  for (std::size_t n = 0; n < n_count; ++n) {
    latency_miss_[n] =
        observe_u_[n][static_cast<std::size_t>(bestScale(observe_u_[n], lo, hi))].miss +
        a * a * observe_w_[n][static_cast<std::size_t>(bestScale(observe_w_[n], lo, hi))].miss;
  }
  const Command c1 = sentAgo(1), c2 = sentAgo(2);
  const double dc = c1.u - c2.u, dcw = a * (c1.omega - c2.omega);
  latency_excitation_ = kLatencyForgetting * latency_excitation_ + dc * dc + dcw * dcw;
  // A candidate is adopted when it explains the data clearly better than every other one (its
  // miss below kLatencyMargin times theirs) and the commands have changed enough to tell.
  if (latency_excitation_ < kLatencyExcitation) return;
  const auto best = std::min_element(latency_miss_.begin(), latency_miss_.end());
  bool clear = true;
  for (auto it = latency_miss_.begin(); it != latency_miss_.end(); ++it)
    if (it != best && !(*best < kLatencyMargin * *it)) clear = false;
  if (clear) {
    latency_ = static_cast<double>(best - latency_miss_.begin()) * To;
    latency_decided_ = true;
  }
  if (!latency_decided_ || !params_.estimate_response) return;
  // At the latency in use, each row's scale moves to its best candidate once that one explains
  // the data clearly better than the scale in use (at once: a scale held back while the robot is
  // over-driven costs more than a wrong one for a while — on the driver robot's random
  // trajectories a 2 s hold took the p95 max from 19 to 46 mm).
  const std::size_t n = std::min(n_count - 1, static_cast<std::size_t>(std::lround(latency_ / To)));
  auto rescale = [&](const std::array<RowObserver, kScales>& row, int& in_use) {
    const int b = bestScale(row, lo, hi);
    if (row[static_cast<std::size_t>(b)].miss <
        kScaleMargin * row[static_cast<std::size_t>(in_use)].miss)
      in_use = b;
  };
  rescale(observe_u_[n], scale_u_);
  rescale(observe_w_[n], scale_w_);
}

std::optional<ThetaEstimate> LinearAlgebraController::thetaEstimate() const {
  if (!identifier_) return std::nullopt;
  return identifier_->estimate();
}

State predictAhead(const ModelParams& model_params, const std::deque<Command>& sent, const State& x,
                   double L, double To, const Disturbance& delta) {
  if (!(L > 0.0)) return x;
  // L = n To + f: the command sent n+1 samples ago acts for the first f, then those sent n … 1
  // samples ago for To each (commands before the first step: zero, the robot at rest).
  const int n = static_cast<int>(std::floor(L / To + 1e-9));
  const double f = L - n * To;
  auto sentAgo = [&](int j) {  // the command sent j samples ago (j ≥ 1)
    const int i = static_cast<int>(sent.size()) - j;
    return i >= 0 ? sent[static_cast<std::size_t>(i)] : Command{};
  };
  const DynamicModel model(model_params);
  State s = x;
  constexpr int kSub = 10;  // the plant's default RK4 sub-steps per period
  if (f > 1e-12)
    s = model.rk4Step(s, sentAgo(n + 1), f,
                      std::max(1, static_cast<int>(std::ceil(kSub * f / To - 1e-9))), delta);
  for (int j = n; j >= 1; --j) s = model.rk4Step(s, sentAgo(j), To, kSub, delta);
  return s;
}

State LinearAlgebraController::predict(const State& x) const {
  return predictAhead(params_.model, sent_, x, latency_, params_.period, deltaAt(x));
}

void rememberSent(std::deque<Command>& sent, const Command& c, double longest, double To) {
  sent.push_back(c);
  const std::size_t keep = static_cast<std::size_t>(std::ceil(longest / To + 1e-9)) + 2;
  while (sent.size() > keep) sent.pop_front();
}

void replaceLastSent(std::deque<Command>& sent, const Command& c) {
  if (!sent.empty() && c.isFinite()) sent.back() = c;
}

void LinearAlgebraController::sent(const Command& c) { replaceLastSent(sent_, c); }

namespace {
double clampTo(double v, double lo, double hi, bool& saturated) {
  if (v < lo) {
    saturated = true;
    return lo;
  }
  if (v > hi) {
    saturated = true;
    return hi;
  }
  return v;
}
}  // namespace

void limitAndCompensate(const ControllerParams& p, const Theta& theta, double u_min, bool dynamic,
                        const State& x, ControllerOutput& out, const Disturbance& delta) {
  const double ud = clampTo(out.u_d, u_min, p.u_max, out.saturated_u);
  const double wd = clampTo(out.omega_d, -p.omega_max, p.omega_max, out.saturated_omega);
  out.raw = !dynamic          ? Command{ud, wd}
            : p.exact_inverse ? exactCompensation(theta, p.period, ud, wd, x)
                              : dynamicCompensation(theta, p.period, ud, wd, x);  // (7)
  if (dynamic) {  // eq. (3)'s δ acts like a command θ δ: send that much less
    out.raw.u -= theta.theta1 * delta.du;
    out.raw.omega -= theta.theta2 * delta.domega;
  }
  out.command.u = clampTo(out.raw.u, u_min, p.u_max, out.saturated_u);
  out.command.omega = clampTo(out.raw.omega, -p.omega_max, p.omega_max, out.saturated_omega);
}

ControllerOutput LinearAlgebraController::step(const State& measured, const ReferencePair& ref) {
  ControllerOutput out;
  if (!measured.isFinite() || !ref.now.allFinite() || !ref.next.allFinite()) return out;
  // Online identification: the step from the previous measurement to this one, under the command
  // that acted meanwhile (sent `latency` before it, rounded to samples).
  if (params_.estimate_latency && have_prev_) updateLatency(measured);
  // δ only once the latency is known (configured, or decided by the data): under a wrong latency
  // the misses are the latency's, and δ would wind up on them.
  if (params_.estimate_disturbance && have_prev_ && !params_.kinematic_only &&
      (!params_.estimate_latency || latency_decided_))
    updateDisturbance(measured);
  updateLawDelta(measured);
  // The θ the law runs on: the configured one (with the response's scales), or the identifier's
  // while trusted; each trip of the limit-cycle guard halves θ1 and θ2 (less inverse dynamics).
  Theta in_use = params_.estimate_latency && params_.estimate_response ? scaledTheta() : prior_;
  if (identifier_) {
    if (have_prev_) {
      const int n = static_cast<int>(std::lround(latency_ / params_.period));
      const int i = static_cast<int>(sent_.size()) - (n + 1);
      const Command acting = i >= 0 ? sent_[static_cast<std::size_t>(i)] : Command{};
      identifier_->add(prev_.u, prev_.omega, acting, measured.u, measured.omega);
    }
    const ThetaEstimate e = identifier_->estimate();
    if (e.trusted) in_use = e.theta;
    out.adapted = e.trusted;
  }
  const double soften = std::ldexp(1.0, -degrade_level_);
  in_use.theta1 *= soften;
  in_use.theta2 *= soften;
  params_.model.theta = in_use;
  prev_ = measured;
  have_prev_ = true;
  const State predicted = predict(measured);  // (RK4 over the latency: once per step)
  const bool adapted = out.adapted;
  out = params_.predict_step ? lawPredicted(predicted, ref)
                             : law(predicted, predicted, ref.now, ref.next);
  out.predicted = predicted;
  out.adapted = adapted;
  if (params_.limit_cycle_guard && out.valid && degrade_level_ < kGuardLevels && !ref.modified &&
      (ref.now - predicted.position()).norm() < kGuardError) {
    const Command before = sent_.empty() ? Command{} : sent_.back();  // the previous command
    const double swing = std::abs(out.command.u - before.u) +
                         params_.model.a * std::abs(out.command.omega - before.omega);
    guard_.emplace_back(out.saturated_u || out.saturated_omega, swing);
    if (guard_.size() > static_cast<std::size_t>(kGuardWindow)) guard_.pop_front();
    int at_limit = 0;
    double swung = 0.0;
    for (const auto& g : guard_) {
      at_limit += g.first;
      swung += g.second;
    }
    if (guard_.size() == static_cast<std::size_t>(kGuardWindow) &&
        at_limit > kGuardFraction * kGuardWindow && swung > kGuardSwing * params_.u_max) {
      ++degrade_level_;  // from the next step on; the next level needs a new window of evidence
      guard_.clear();
    }
  }
  out.degraded = degrade_level_ > 0;
  out.latency = latency_;
  out.response_scale = responseScale();
  // The predictor's memory: what this step sends (zero when the law could not run).
  rememberSent(sent_, out.command,
               std::max(latency_, params_.estimate_latency ? params_.latency_max : 0.0),
               params_.period);
  return out;
}

ControllerOutput LinearAlgebraController::law(const State& x, const State& from,
                                              const Vec2& ref_now, const Vec2& ref_next) {
  ControllerOutput out;
  if (!x.isFinite() || !from.isFinite()) return out;

  const ControllerParams& p = params_;
  const double To = p.period;
  const double a = p.model.a;
  const Theta& th = p.model.theta;

  // (A13) desired next position
  out.desired = Vec2(ref_next.x() - p.k_x * (ref_now.x() - from.x),
                     ref_next.y() - p.k_y * (ref_now.y() - from.y));
  const double dx = out.desired.x() - from.x;
  const double dy = out.desired.y() - from.y;
  const double psi_ez_k = has_psi_ez_ ? psi_ez_ : from.psi;

  // (A10), (A14), (15) with B at heading `psi`; the paper: psi = ψ_k
  auto solve = [&](double psi) {
    const double c = std::cos(psi);
    const double s = std::sin(psi);
    out.psi_ez = from.psi + (-dx * s + dy * c) / a;
    out.psi_d = out.psi_ez - p.k_psi * wrapToPi(psi_ez_k - from.psi);
    out.delta_psi = out.psi_d - from.psi;
    out.u_d = p.k_u * (dx * c + dy * s) / To;
    out.omega_d = p.k_omega * (-a * dx * s + a * dy * c + out.delta_psi) / (To * (a * a + 1.0));
  };
  solve(from.psi);
  if (p.mid_heading) {
    // The arc: B at the mid-interval heading, and the chord of an arc of turn ω To is
    // sinc(ω To/2) times its length; a fixed point in ω_d (contracts by ≈ To/2 per pass).
    for (int i = 0; i < kArcIterations; ++i) {
      const double half = 0.5 * To * std::clamp(out.omega_d, -p.omega_max, p.omega_max);
      solve(from.psi + half);
      const double sinc = std::abs(half) < 1e-6 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
      out.u_d /= sinc;
      out.omega_d /= sinc;
    }
  }

  // (A2) the desired velocities must be reachable; then (7) unless kinematic-only
  limitAndCompensate(p, th, uMin(), !p.kinematic_only && degrade_level_ < kGuardLevels, x, out,
                     deltaAt(x));

  if (!out.command.isFinite() || !std::isfinite(out.psi_ez)) {  // cannot happen for finite input
    return ControllerOutput{};
  }
  out.valid = true;
  psi_ez_ = out.psi_ez;
  has_psi_ez_ = true;
  return out;
}

ControllerOutput LinearAlgebraController::lawPredicted(const State& x, const ReferencePair& ref) {
  // x̂(k+1) under the command of this step, which is not known yet: start from the previous one
  // (zero at the first step) and pass twice (the position over one period depends on the command
  // only through the velocity's transient, a small part).
  const DynamicModel model(params_.model);
  Command guess = sent_.empty() ? Command{} : sent_.back();
  const bool had = has_psi_ez_;
  const double psi_ez = psi_ez_;
  ControllerOutput out;
  State next = x;
  for (int pass = 0; pass < kPredictPasses; ++pass) {
    has_psi_ez_ = had;  // each pass starts from the same memory
    psi_ez_ = psi_ez;
    next = model.rk4Step(x, guess, params_.period, kPredictSubsteps, deltaAt(x));
    out = law(x, next, ref.next, ref.afterOrExtrapolated());
    if (!out.valid) break;
    guess = out.command;
  }
  if (!out.valid || !params_.velocity_ramp) return out;
  // velocity_ramp: the velocity reached at k+1 does not hold over [k+1, k+2] — the next command
  // moves it on, and the step over that interval is ((1 − w) v(k+1) + w v(k+2)) To, w the weight
  // of the interval's end in the velocity row's transient (0.53 on the nominal robot, 1/2 when
  // the damping vanishes). v(k+2) − v(k+1) is taken from the reference alone (not from the
  // feedback, so that a wrong model does not feed it): the point's velocity V over [k+1, k+2],
  // the same one sample later (V + its last change ΔV), each seen from the robot's frame at the
  // middle of its interval — (u, a ω) = R(−ψ) V of eq. (10) — and differenced: zero on a
  // circle tracked at its rate.
  const double To = params_.period, a = params_.model.a;
  const Vec2 after = ref.afterOrExtrapolated();
  const Vec2 V1 = (after - ref.next) / To, dV = (after - 2.0 * ref.next + ref.now) / To;
  const double turn = out.omega_d * To;
  const double psi_m = next.psi + 0.5 * turn;  // mid-heading of [k+1, k+2]
  auto body = [](double psi, const Vec2& v) {
    return Vec2(std::cos(psi) * v.x() + std::sin(psi) * v.y(),
                -std::sin(psi) * v.x() + std::cos(psi) * v.y());
  };
  const Vec2 d = body(psi_m + turn, V1 + dV) - body(psi_m, V1);  // change of (u, a ω)
  const Vec2 change(d.x(), d.y() / a);
  const Theta& th = params_.model.theta;
  const double z = th.theta4 * params_.period / th.theta1;
  const double w = std::abs(z) < 1e-6 ? 0.5 : (1.0 - phi1(z)) / -std::expm1(-z);
  out.u_d -= w * change.x();
  out.omega_d -= w * change.y();
  out.saturated_u = out.saturated_omega = false;
  limitAndCompensate(params_, th, uMin(), !params_.kinematic_only && degrade_level_ < kGuardLevels,
                     x, out, deltaAt(x));
  if (!out.command.isFinite()) return ControllerOutput{};
  return out;
}

ControllerOutput LinearAlgebraController::step(const State& x, const Trajectory& traj, double t,
                                               const Vec2& offset) {
  const double tl = t + latency_, To = params_.period;
  ReferencePair ref{traj.position(tl) + offset, traj.position(tl + To) + offset,
                    traj.position(tl + 2.0 * To) + offset};
  // At the trajectory's end (a velocity jump to rest that no robot follows) look no further ahead
  // than the paper's law, which brakes once x_ref(k+1) is the end at rest: while x_ref(k+1) is
  // still on the way, x_ref(k+2) is the trajectory continued beyond its end (second order, from
  // its velocity and acceleration there), so that braking starts at the same sample.
  const double te = traj.duration(), t2 = tl + 2.0 * To;
  if (t2 > te && tl + To <= te + 1e-9) {
    const TrajectorySample end = traj.sample(te - 1e-9);
    const double d = t2 - te;
    ref.after = traj.position(te) + end.v * d + 0.5 * end.a * d * d + offset;
  }
  return step(x, ref);
}

}  // namespace pioneer_tracking
