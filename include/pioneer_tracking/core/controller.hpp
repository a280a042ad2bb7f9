// The linear-algebra trajectory-tracking controller of the paper (Section 3 and Appendix):
// eqs. (A13), (A10), (A14), (15) (the least-squares solution of eqs. 11–14) and (7) (that of
// eqs. 3–6), in closed form, with the limits (A2). Declares ControllerParams (every law's
// parameters), the TrackingController interface the closed loop and the tracker core run (the
// baselines of baselines.hpp and nmpc.hpp implement it too), LinearAlgebraController, and the
// pieces the laws share (eq. 7 and its exact form, the Smith predictor, the limits). The
// deviations from the paper and the options beyond it: docs/algorithm.md.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pioneer_tracking/core/dynamic_model.hpp"
#include "pioneer_tracking/core/identification.hpp"
#include "pioneer_tracking/core/parameters.hpp"
#include "pioneer_tracking/core/trajectory.hpp"
#include "pioneer_tracking/core/types.hpp"

namespace pioneer_tracking {

/// Which tracking law runs (ControllerParams::method; makeController() in baselines.hpp).
enum class TrackingMethod {
  kLinearAlgebra = 0,    ///< the paper's law (this header); kinematic_only: its kinematic part
  kKanayama = 1,         ///< Kanayama et al. (1990), kinematic (baselines.hpp)
  kKanayamaDynamic = 2,  ///< Kanayama's velocities through the paper's eq. (7)
  kPurePursuit = 3,      ///< pure pursuit, Coulter (1992), with a time look-ahead
  kNmpc = 4,             ///< nonlinear MPC on eq. (1), solved by Ipopt (nmpc.hpp)
};

/// All parameters of the tracking controllers. Defaults are the project's default preset.
struct ControllerParams {
  TrackingMethod method = TrackingMethod::kLinearAlgebra;  ///< the law (baselines.hpp)
  ModelParams model;    ///< the controller's internal model (θ and a); nominal θ by default
  double period = 0.1;  ///< To [s], the sample period the law is designed for
  // The default law's gains: tuned by scripts/tune_baselines.py --method linear_algebra on the
  // tuning seeds 1000-1009, never the reported ones (docs/algorithm.md, "Gains"). The paper
  // preset keeps 0.9, 0.9, 0.
  double k_x = 0.8;      ///< weight of the x error, (A13), in (0, 1)
  double k_y = 0.9;      ///< weight of the y error, (A13), in (0, 1)
  double k_psi = 0.3;    ///< weight of the heading error, (A14), in [0, 1)
  double k_u = 1.0;      ///< scale of ud, eq. (15), in (0, 1]
  double k_omega = 1.0;  ///< scale of ωd, eq. (15), in (0, 1]
  double u_max = 0.6;    ///< [m/s] limit on |u| (A2); the paper uses 0.6 (0.4 in the office)
  double omega_max = 60.0 * M_PI / 180.0;  ///< [rad/s] limit on |ω| (A2); the paper: 60 °/s
  bool allow_reverse = false;              ///< allow uc < 0 (the LMS200 sees only forward)
  bool kinematic_only = false;             ///< skip eq. (7): send (ud, ωd) directly (a baseline)
  /// The arc. Over one period with constant (u, ω) the controlled point moves exactly by
  /// Δp = R(ψ + ωTo/2) [u To sinc(ωTo/2); a ω To sinc(ωTo/2)], while eq. (15)'s B uses ψ_k and
  /// the straight segment; on a circle the feedback turns that bias into a steady error
  /// e_ss ≈ u ω To² / (2 (1 − k_x)) to first order (docs/algorithm.md has the exact one). The
  /// option solves eq. (15) with B at the mid-interval heading ψ_m = ψ_k + To ω_d / 2 and divides
  /// by sinc(ω_d To / 2) (the chord of the arc), by fixed-point iteration on ω_d (kArcIterations).
  bool mid_heading = true;
  /// The one-sample lag. The command computed at k fixes the velocity at k+1, so the velocity of
  /// eq. (15) acts over [k+1, k+2]. The option predicts x̂(k+1) with the internal model (RK4 over
  /// one period from x_k, under the command being computed: kPredictPasses fixed-point passes
  /// starting from the previous command) and solves (A13)–(15) from x̂(k+1) against x_ref(k+1),
  /// x_ref(k+2); eq. (7) (or its exact form) still starts from the velocity at k. On the Euler
  /// model this is the paper's e(k+2) = k_x e(k+1) (A28) exactly: k_x = 0 is dead-beat. It
  /// composes with `latency` (the Smith predictor first, then this step).
  bool predict_step = true;
  /// Eq. (7) is the inverse of the Euler step of eq. (2); the plant integrates the ODE. The option
  /// inverts the exact solution of the first-order rows over one period (exactCompensation()), so
  /// that the model reaches (ud, ωd) exactly at k+1.
  bool exact_inverse = true;
  /// With predict_step the velocity of eq. (15) is assumed to hold over [k+1, k+2], but the next
  /// command moves it on within that interval; the option asks v(k+1) for w times the change the
  /// reference implies (w ≈ 0.53, the weight of an interval's end in the velocity row's
  /// transient; the change from the reference seen in the robot's frame, zero on a circle).
  bool velocity_ramp = false;
  double latency = 0.0;  ///< [s] actuation latency to compensate (Smith predictor); 0: none
  /// Estimate the latency online (whole samples, 0 … latency_max) from the velocity response to
  /// the commands sent; `latency` is the value used until the data decide. Every step each
  /// candidate model — latency n samples × θ1 (for u) or θ2 (for ω) scaled by s ∈ kResponseScales
  /// — predicts the velocity just measured with its own observer (the exact one-period solution
  /// of the velocity row from its previous estimate, under the command it says acted, corrected
  /// by kObserverGain of each miss and by a slowly adapting offset, so that a steady-state gain
  /// error does not count as dynamics); the discounted squared miss scores it. The latency with
  /// the clearly smallest score (kLatencyMargin) is adopted once the commands have changed enough
  /// (kLatencyExcitation). Observers rather than one-step predictions from the measured velocity:
  /// the measurement's noise then weighs alike on every candidate instead of favouring the
  /// fastest model.
  bool estimate_latency = true;
  double latency_max = 0.3;  ///< [s] the largest latency estimate_latency considers
  /// With estimate_latency: estimate too how fast the robot answers — θ1 and θ2 each scaled by
  /// one of kResponseScales (0.2× … 3.3×) — from the same velocity data, and run the law (eq. 7,
  /// the predictors) on the scaled θ: a robot (or driver) faster or slower than θ says is not
  /// over- or under-driven into a limit cycle. At the latency adopted, the scale of each channel
  /// moves to the best candidate when it explains the data clearly better than the scale in use
  /// (kScaleMargin).
  bool estimate_response = true;
  /// With estimate_latency: the steady-state offset of each velocity row's response, the affine
  /// term of the candidate in use (its observer's offset, which the latency's and the response's
  /// estimators keep so that a gain error is not taken for dynamics), compensated in eq. (7) and
  /// in the predictors as eq. (3)'s δ: what the scales of θ1, θ2 cannot express (the loaded
  /// robot's θ3 ω², θ5 u ω mismatch, a driver turning at ωc where θ6 says ωc/θ6) at the
  /// operating point. It is measured from the commands sent, compensation included, so it does
  /// not fight the feedforward. Ignored with estimate_disturbance (the δ observer then does this).
  bool estimate_offset = true;
  /// With estimate_offset: each row's offset affine in that row's own velocity, c0 + c1 v, so
  /// that a steady-state gain error is compensated wherever the robot drives (the driver robot
  /// turns at ωc where θ6 says ωc/θ6; the loaded robot's θ4, θ6 are not the nominal ones), not
  /// only at the operating point of the last seconds. Fitted by recursive least squares on the
  /// misses of one observer of the candidate in use (latency and scales as adopted).
  bool offset_slope = true;
  /// estimate_offset: the law's offset follows the observers' by this weight per sample (a slow
  /// mean of theirs, ≈ 3 s at 0.03; tuned like the gains on the seeds 1000-1009).
  double offset_gain = 0.03;
  /// The safety net: when more than kGuardFraction of the commands of the last kGuardWindow
  /// samples were at a limit while the robot was on the path (within kGuardError), and the
  /// command swung meanwhile through more than kGuardSwing × u_max (a turn onto the path holds a
  /// limit, a limit cycle swings between them), the law is in a limit cycle (a plant the
  /// estimates cannot describe): θ1 and θ2 are halved — less inverse dynamics — and after
  /// kGuardLevels trips eq. (7) is off (the kinematic law, which cannot over-drive), until the
  /// next reset; the output says so.
  bool limit_cycle_guard = true;
  /// Estimate eq. (3)'s uncertainty δ (Remark 1 sets it to 0) online as a slowly varying
  /// acceleration on the velocity rows, from the miss of the velocity the model predicted, and
  /// compensate it in eq. (7) and in the predictors: integral action against a plant that is not
  /// θ (a load, worn tyres, another robot).
  bool estimate_disturbance = false;
  double disturbance_gain = 0.2;  ///< the observer's gain per sample, in (0, 1]
  bool adaptive = false;          ///< identify θ online (identification.hpp); used while trusted
  // The baselines' gains (baselines.hpp): tuned by scripts/tune_baselines.py on the tuning seeds
  // 1000-1009, never the reported ones (docs/algorithm.md, history of experiments).
  double kanayama_k_x = 3.0;       ///< K_x [1/s], Kanayama (1990): > 0
  double kanayama_k_y = 16.0;      ///< K_y [1/m²]: > 0
  double kanayama_k_theta = 8.0;   ///< K_θ [1/m]: > 0 (critical damping: 2 √K_y = 8)
  double pursuit_lookahead = 0.8;  ///< [s] look-ahead time T_L on the reference (pure pursuit)
  double pursuit_k_v = 2.0;        ///< [1/s] along-track speed correction (pure pursuit)
  // NMPC (nmpc.hpp): horizon and rate weight tuned by scripts/tune_baselines.py --method nmpc on
  // the tuning seeds 1000-1009 (docs/algorithm.md, history of experiments).
  int nmpc_horizon = 15;              ///< N [samples] of the prediction horizon
  double nmpc_rate_weight = 1e-3;     ///< ρ [s²]: weight of the input-rate penalty
  double nmpc_terminal_weight = 1.0;  ///< extra weight of the horizon's last error
  int nmpc_max_iterations = 100;      ///< iteration cap of one solve (deterministic budget)
  double nmpc_time_budget = 0.05;     ///< [s] CPU time of one solve; 0: no time limit
  bool nmpc_warm_start = true;        ///< start from the previous plan shifted by one sample

  /// The "paper" preset: k_x = k_y = 0.9, k_ψ = 0, k_u = k_ω = 1, u_max 0.6 m/s, ω_max 60 °/s,
  /// and |u| ≤ u_max as (A2) prints it (reversing allowed).
  static ControllerParams paperPreset();
  /// The project's default: the paper's limits without reversing (see the README), the law with
  /// mid_heading, predict_step, exact_inverse and estimate_latency, and tuned gains.
  static ControllerParams defaults();

  static const ParamTable<ControllerParams>& params();
  /// Every value in its range (see params()); latency and adaptive only with linear_algebra.
  ParamErrors validate() const;
};

/// The names of TrackingMethod, in order: linear_algebra, kanayama, kanayama_dynamic,
/// pure_pursuit, nmpc (the `method` key of scenarios, ROS parameters and dynamic_reconfigure).
const std::vector<std::string>& trackingMethodNames();
const char* toString(TrackingMethod m);

/// The reference point now and one sample ahead: x_ref(k) and x_ref(k+1).
struct ReferencePair {
  Vec2 now = Vec2::Zero();   ///< x_ref(k) [m]
  Vec2 next = Vec2::Zero();  ///< x_ref(k+1) [m]
  /// x_ref(k+2) [m], for `predict_step`; when not finite (the default), extrapolated at the
  /// velocity of [k, k+1]: 2 next − now.
  Vec2 after = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  /// x_ref(k+2): `after`, or its extrapolation.
  Vec2 afterOrExtrapolated() const { return after.allFinite() ? after : Vec2(2.0 * next - now); }
  /// True when this is the force field's modified point (the robot avoiding), not the
  /// trajectory: the limit-cycle guard does not watch it (the field's own swings and its commands
  /// at the limits inside a V are not the law hunting the path).
  bool modified = false;
};

/// Result of one control step, with the intermediate quantities of the law for logging.
struct ControllerOutput {
  Command command;               ///< (uc, ωc) to send: finite and within the limits
  bool valid = false;            ///< false when the input was not finite (command is then zero)
  Vec2 desired = Vec2::Zero();   ///< (xd, yd), (A13) [m]
  double psi_ez = 0.0;           ///< ψez(k+1), (A10) [rad]
  double psi_d = 0.0;            ///< ψd, (A14) [rad]
  double delta_psi = 0.0;        ///< Δψ = ψd − ψ_k [rad]
  double u_d = 0.0;              ///< ud from eq. (15) before limits [m/s]
  double omega_d = 0.0;          ///< ωd from eq. (15) before limits [rad/s]
  Command raw;                   ///< (uc, ωc) from eq. (7) (or ud, ωd) before the final clamp
  bool saturated_u = false;      ///< a limit acted on the linear channel
  bool saturated_omega = false;  ///< a limit acted on the angular channel
  State predicted;               ///< the state the law was run on (x_k, or x̂(t + latency))
  bool adapted = false;          ///< the law used the identified θ (adaptive, estimate trusted)
  bool degraded = false;         ///< limit_cycle_guard tripped: θ1, θ2 halved (or eq. 7 off)
  double latency = 0.0;          ///< [s] the latency compensated (estimate_latency: the estimate)
  Vec2 response_scale = Vec2::Ones();  ///< the scales of θ1, θ2 in use (estimate_response)
  bool fallback = false;      ///< nmpc: the solve failed or ran out of its budget (safe command)
  int solver_iterations = 0;  ///< nmpc: the solver's iterations for this step
};

/// What every tracking law offers, so that each runs in the same places (runClosedLoop,
/// TrackerCore, hence tracker_node and pioneer_tracking_run). Implemented by
/// LinearAlgebraController and by the baselines (baselines.hpp); made by makeController().
/// No method throws after construction; every command is finite and within the limits (A2).
class TrackingController {
 public:
  virtual ~TrackingController() = default;
  virtual const ControllerParams& params() const = 0;
  /// Live tuning: applied when valid (memories kept) and of the same method, else the errors
  /// and no change.
  virtual ParamErrors setParams(const ControllerParams& params) = 0;
  /// Forgets every memory; call when (re)starting a trajectory.
  virtual void reset() = 0;
  /// One step at trajectory time t for the measured state `x` (controlled point, eq. 1), the
  /// reference being traj shifted by `offset` (TrackerCore's anchor).
  virtual ControllerOutput step(const State& x, const Trajectory& traj, double t,
                                const Vec2& offset) = 0;
  ControllerOutput step(const State& x, const Trajectory& traj, double t) {
    return step(x, traj, t, Vec2::Zero());
  }
  /// One step when only x_ref(k) and x_ref(k+1) are known (the force field's modified reference
  /// while avoiding). For the linear-algebra law this is all it needs.
  virtual ControllerOutput step(const State& x, const ReferencePair& ref) = 0;
  /// The command actually sent for the last step, when the caller changed it (a cap, a stop).
  virtual void sent(const Command& c) { (void)c; }
  /// The online identifier's estimate (linear_algebra with adaptive only).
  virtual std::optional<ThetaEstimate> thetaEstimate() const { return std::nullopt; }
  /// The limits of the linear channel: [0 or −u_max, u_max] [m/s].
  double uMin() const { return params().allow_reverse ? -params().u_max : 0.0; }
  /// The scales of θ1, θ2 the law runs on (estimate_response; 1, 1 otherwise).
  virtual Vec2 responseScale() const { return Vec2(1.0, 1.0); }
  /// The actuation latency the law compensates now [s]: `latency`, or its online estimate. The
  /// reference the law is given must be taken that far ahead (TrackerCore).
  virtual double latencyInUse() const { return params().latency; }
  /// Solves that failed or ran out of their budget since construction (nmpc; 0 for the
  /// closed-form laws), each answered with a safe command.
  virtual std::uint64_t solverFallbacks() const { return 0; }
};

/// Eq. (7) with δ = 0 (Remark 1): the command (uc, ωc) that makes the model of eq. (1) (Euler,
/// period To) reach the desired velocities (ud, ωd) at the next sample from (u, ω) of `x`.
Command dynamicCompensation(const Theta& theta, double To, double ud, double wd, const State& x);

/// The exact counterpart of eq. (7) (`exact_inverse`): the command that makes the first-order
/// rows of eq. (1), integrated exactly over To with the coupling terms frozen at the interval's
/// mean (ω² and u over a ramp from k to k+1), reach (ud, ωd) at the next sample from (u, ω) of
/// `x`:
///     uc = (ud − A_u u_k)/b_u − θ3 (ω_k² + ω_k ωd + ωd²)/3,
///          A_u = exp(−θ4 To/θ1),  b_u = (1 − A_u)/θ4
///     ωc = (ωd − A_ω ω_k)/b_ω,
///          λ = (θ5 ū + θ6)/θ2,  A_ω = exp(−λ To),  b_ω = (1 − A_ω)/(θ2 λ)
/// (b → To/θ when the damping → 0). Eq. (7) reaches only ≈ 82 % of a velocity step on the
/// nominal plant.
Command exactCompensation(const Theta& theta, double To, double ud, double wd, const State& x);

/// The Smith predictor: the state `L` seconds ahead of `x` under the commands `sent` (newest last;
/// the newest was sent one sample ago), with the model of `model_params` (eq. 1, RK4) and the
/// uncertainty `delta`; `x` itself when L is 0. Shared by the linear-algebra law and Kanayama's.
State predictAhead(const ModelParams& model_params, const std::deque<Command>& sent, const State& x,
                   double L, double To, const Disturbance& delta = {});

/// The Smith predictor's memory (predictAhead's `sent`), shared by the laws that use it: appends
/// `c` (the command of this step) and keeps the commands a latency of up to `longest` [s] needs.
void rememberSent(std::deque<Command>& sent, const Command& c, double longest, double To);
/// The caller changed the last command after the step (a cap, a stop): the memory holds what was
/// really sent. Non-finite commands are ignored.
void replaceLastSent(std::deque<Command>& sent, const Command& c);

/// The limits (A2) on the desired velocities out.u_d, out.omega_d (u in [u_min, u_max]), then
/// eq. (7) with `theta` when `dynamic` (else the limited velocities are the command), then the
/// same limits on the command: fills out.raw, out.command and the saturation flags. Shared by the
/// linear-algebra law and the baselines that go through eq. (7).
/// The desired velocities are clamped before eq. (7) because (A2) bounds the robot's velocities,
/// so an unreachable desired velocity is not asked for; the command is clamped again because the
/// dynamic compensation can ask for more than u_max to accelerate. Without allow_reverse the
/// linear command stays ≥ 0 (u_min = 0): the LMS200 sees only forward, so the robot never backs
/// into what it cannot see.
/// `delta`: eq. (3)'s uncertainty as estimated (accelerations on the velocity rows), compensated
/// in eq. (7) by the command θ1 δu, θ2 δω less.
void limitAndCompensate(const ControllerParams& p, const Theta& theta, double u_min, bool dynamic,
                        const State& x, ControllerOutput& out, const Disturbance& delta = {});

/// The paper's law. At every sample k, in closed form and without any matrix inversion:
///
///   (A13)  xd = x_ref(k+1) − k_x (x_ref(k) − x_k),   yd = y_ref(k+1) − k_y (y_ref(k) − y_k)
///          Δx = xd − x_k,   Δy = yd − y_k
///   (A10)  ψez(k+1) = ψ_k + (−Δx sinψ_k + Δy cosψ_k) / a
///   (A14)  ψd = ψez(k+1) − k_ψ wrap(ψez(k) − ψ_k),   Δψ = ψd − ψ_k   (Δψ is NOT wrapped)
///   (15)   ud = k_u (Δx cosψ_k + Δy sinψ_k) / To
///          ωd = k_ω (−a Δx sinψ_k + a Δy cosψ_k + Δψ) / (To (a² + 1))
///          — the least-squares solution of B v = c, eqs. (11)–(14)
///   (7)    uc = θ1 (ud − u_k)/To − θ3 ω_k² + θ4 u_k
///          ωc = θ2 (ωd − ω_k)/To + θ5 u_k ω_k + θ6 ω_k
///          — the least-squares solution of A μ = b, eqs. (3)–(6), with δ = 0 (Remark 1)
///   (A2)   |u| ≤ u_max, |ω| ≤ ω_max on the desired velocities and on the command sent
///
/// One-sample delay, as printed: eq. (15) computes the velocity needed *during* [k, k+1]; eq. (7)
/// reaches it only *at* k+1 (the paper relabels it ud(k+1); proof step A17 assumes it acts at
/// k). On a straight line with the Euler plant and a perfect model the error therefore obeys
/// e(k+2) − e(k+1) + k_u (1 − k_x) e(k) = 0, not e(k+1) = k_x e(k). The paper preset runs it as
/// printed; `predict_step` removes it.
///
/// Angle wrapping: only the heading difference ψez(k) − ψ_k is wrapped. Δψ is left alone: with
/// k_ψ = 0 it is a lateral step divided by a, not an angle difference, and wrapping it would
/// reverse the turn once the lateral error exceeds π·a.
///
/// Bad input never throws: a non-finite state or reference gives a zero command and
/// `valid == false`, and leaves the controller's memory (ψez) untouched.
class LinearAlgebraController : public TrackingController {
 public:
  /// Throws InvalidParameter when `params` does not validate (start-up only).
  explicit LinearAlgebraController(const ControllerParams& params);

  const ControllerParams& params() const override { return params_; }

  /// Live tuning: replaces the parameters when they validate (the memory ψez is kept); otherwise
  /// returns the errors and changes nothing. Never throws.
  ParamErrors setParams(const ControllerParams& params) override;

  /// Forgets ψez(k): the next step starts with ψez(0) = ψ_0. Call when (re)starting a trajectory.
  void reset() override;

  /// One control step at sample k for measured state `x` (controlled point) and references.
  /// With `latency` L > 0 (beyond the paper: the law assumes its command acts at once) the law is
  /// run on the state predicted L ahead — the controller's own model (eq. 1, RK4) driven by the
  /// commands already sent that will act during [t, t + L] — and `ref` must then be the reference
  /// at t + L and t + L + To (the Trajectory overload shifts it). Never throws.
  ControllerOutput step(const State& x, const ReferencePair& ref) override;

  /// Same, with x_ref(k) = traj(t + L) and x_ref(k+1) = traj(t + L + To) (L = latency, 0 by
  /// default: the paper's law), each shifted by `offset`.
  ControllerOutput step(const State& x, const Trajectory& traj, double t,
                        const Vec2& offset) override;
  using TrackingController::step;

  /// The state latencyInUse() seconds ahead of `x` under the commands sent before (the Smith
  /// predictor of step()); `x` itself when that is 0.
  State predict(const State& x) const;
  double latencyInUse() const override { return latency_; }
  /// The δ of eq. (3) the law compensates [m/s², rad/s²]: the δ observer's estimate
  /// (estimate_disturbance), or estimate_offset's offsets as a δ; zero without either.
  const Disturbance& disturbance() const { return delta_law_; }
  /// offset_slope: dδu/du [1/s] and dδω/dω [1/s], the slopes of the offsets the law compensates
  /// (the δ at the velocities (u, ω) is disturbance() plus these times u, ω).
  const Vec2& offsetSlope() const { return slope_law_; }
  /// The latency estimator's evidence: per candidate n = 0 … (whole samples), the discounted mean
  /// squared miss of the velocity predicted with the command sent n samples before each step,
  /// normalised by the smallest (1 for the best). Empty without estimate_latency.
  std::vector<double> latencyEvidence() const;

  /// The command actually sent for the last step, when the caller changed it after step() (a cap,
  /// a stop): the predictor must know what the robot will do. Never throws.
  void sent(const Command& c) override;

 private:
  /// Eqs. (A13)–(15) from the position and heading of `from` against `ref`, then (7) (or its
  /// exact form) from the velocities of `x` (the same state unless predict_step). Stores ψez.
  ControllerOutput law(const State& x, const State& from, const Vec2& ref_now,
                       const Vec2& ref_next);
  /// law() with predict_step: x̂(k+1) under the command being computed (fixed point).
  ControllerOutput lawPredicted(const State& x, const ReferencePair& ref);
  static constexpr double kLatencyForgetting = 0.98;  ///< memory ≈ 5 s at 10 Hz
  static constexpr double kLatencyMargin = 0.5;       ///< the winner's miss below this × others'
  static constexpr double kLatencyExcitation = 1e-3;  ///< [m²/s²] discounted Σ command change²
  static constexpr int kArcIterations = 3;            ///< mid_heading's fixed-point passes
  static constexpr int kPredictPasses = 2;            ///< predict_step's fixed-point passes
  static constexpr int kPredictSubsteps = 2;  ///< RK4 sub-steps of predict_step's one period
  static constexpr int kScales = 8;           ///< estimate_response's candidate scales of θ1, θ2
  static constexpr std::array<double, kScales> kResponseScales = {0.2, 0.3, 0.45, 0.67,
                                                                  1.0, 1.5, 2.2,  3.3};
  static constexpr int kPriorScale = 4;         ///< the index of 1.0: θ as configured
  static constexpr double kObserverGain = 0.3;  ///< fraction of a miss fed back per sample
  static constexpr double kOffsetGain = 0.05;   ///< the offset's adaptation per sample
  static constexpr double kScaleMargin = 0.7;   ///< a new scale's score below this × the old
  /// One candidate's observer of one velocity row: estimate, offset, discounted squared miss.
  struct RowObserver {
    double v = 0.0, offset = 0.0, miss = 0.0;
  };
  /// Per latency candidate n, per scale: the u row's and the ω row's observers.
  std::vector<std::array<RowObserver, kScales>> observe_u_, observe_w_;
  int scale_u_ = kPriorScale;  ///< the scale of θ1 in use (index into kResponseScales)
  int scale_w_ = kPriorScale;  ///< the scale of θ2 in use
 public:
  /// The scales of θ1 and θ2 in use (1, 1 unless estimate_response found otherwise).
  Vec2 responseScale() const override {
    return Vec2(kResponseScales[static_cast<std::size_t>(scale_u_)],
                kResponseScales[static_cast<std::size_t>(scale_w_)]);
  }
  static constexpr int kGuardWindow = 50;        ///< limit_cycle_guard: samples watched (5 s)
  static constexpr double kGuardFraction = 0.3;  ///< ... at a limit in more than this of them
  static constexpr double kGuardError = 0.1;     ///< [m] ... counted while this close to the path
  static constexpr double kGuardSwing = 20.0;    ///< ... and the command swinging through more than
                                                 ///< this × u_max in them (|Δu_c| + a |Δω_c|)
  /// The last samples on the path: at a limit or not, and the command's swing since the one
  /// before (a start-up turn is at a limit too, but holds it).
  std::deque<std::pair<bool, double>> guard_;
  static constexpr int kGuardLevels = 3;  ///< trips until eq. (7) is off (θ1, θ2 halved before)
  int degrade_level_ = 0;                 ///< the guard's trips since the reset

 private:
  /// One step of the latency estimator (estimate_latency): each candidate predicts (u, ω) at k
  /// from the previous measurement and the command it says acted; the clear winner is adopted.
  void updateLatency(const State& measured);
  /// updateLatency: every candidate's observers (latency n, scale lo..hi) one period on.
  void advanceObservers(const State& measured, int lo, int hi);
  /// updateLatency: each latency's score, the clear winner adopted, the response's scales.
  void decideLatency(int lo, int hi);
  /// The command sent j samples ago (j ≥ 1; zero before the first).
  Command sentAgo(int j) const;
  /// The scale in lo..hi with the least miss in `row`.
  static int bestScale(const std::array<RowObserver, kScales>& row, int lo, int hi);
  /// Forgets the latency's and the response's estimates (a restart, a new prior).
  void forgetResponse();
  /// θ as configured with θ1, θ2 scaled by the response's estimate.
  Theta scaledTheta() const;
  /// `lead` (θ1 or θ2) times scale i, not below kFastestLead × To × `damping` (θ4 or θ6).
  double scaledLead(double lead, double damping, int i) const;
  ControllerParams params_;
  double latency_ = 0.0;              ///< the latency in use [s]
  std::vector<double> latency_miss_;  ///< per candidate: discounted squared miss
  double latency_excitation_ = 0.0;   ///< discounted squared change of the commands
  bool latency_decided_ = false;      ///< the estimator has adopted a candidate
  Disturbance delta_;                 ///< eq. (3)'s δ as estimated (du, domega only)
  Disturbance delta_law_;  ///< the δ the law compensates: delta_, or estimate_offset's offsets
  /// estimate_offset: the offsets of the candidate in use, as eq. (3)'s δ (bounded).
  Disturbance responseOffset() const;
  /// delta_law_ for this step: the δ observer's, estimate_offset's slow mean, or zero.
  void updateLawDelta(const State& measured);
  /// offset_slope: one row's observer with the affine offset c0 + c1 v/v_s and its recursive
  /// least squares (φ = (1, v/v_s), forgetting kLatencyForgetting, P bounded by kAffineP).
  struct AffineRow {
    double v = 0.0, c0 = 0.0, c1 = 0.0, p00 = 0.0, p01 = 0.0, p11 = 0.0;
  };
  static constexpr double kAffineP = 1.0;        ///< the initial P (and the bound of its trace / 2)
  std::array<AffineRow, 2> affine_;              ///< the u row's and the ω row's
  std::array<int, 3> affine_of_ = {-1, -1, -1};  ///< the candidate followed: latency, scales
  Vec2 slope_law_ = Vec2::Zero();                ///< dδ/du, dδ/dω in use (offset_slope)
  /// offset_slope: the affine observers one period on; the δ (at v = 0) and its slope per row.
  void updateAffine(const State& measured, Disturbance& at_zero, Vec2& slope);
  /// The δ the law compensates at the velocities of `x` (delta_law_ plus the slopes).
  Disturbance deltaAt(const State& x) const;
  /// One step of the δ observer (estimate_disturbance).
  void updateDisturbance(const State& measured);
  bool has_psi_ez_ = false;
  double psi_ez_ = 0.0;       ///< ψez(k), stored from the previous step
  std::deque<Command> sent_;  ///< the last commands sent, newest last (the predictor's input)
  Theta prior_;               ///< the configured θ (adaptive: the fallback)
  std::optional<ThetaIdentifier> identifier_;  ///< when adaptive
  bool have_prev_ = false;
  State prev_;  ///< the previous measured state (the identifier's u(k), ω(k))
 public:
  /// The identifier's estimate (adaptive only; nullopt otherwise).
  std::optional<ThetaEstimate> thetaEstimate() const override;

 private:
};

}  // namespace pioneer_tracking
