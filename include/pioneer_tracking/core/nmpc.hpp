// Nonlinear model predictive control on the robot's own dynamic model (method `nmpc`, eq. (1)
// with the velocity rows of eq. (2), limits A2): the strongest baseline for precision, against
// which the closed-form law's accuracy and cost are measured. Declares NmpcController (behind the
// TrackingController interface of controller.hpp, so it runs wherever the other laws run) and
// NmpcSolveInfo. Its tuning is described in docs/algorithm.md (history of experiments).
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

#include "pioneer_tracking/core/controller.hpp"

namespace pioneer_tracking {

/// What the last solve did (for tests and benchmarks).
struct NmpcSolveInfo {
  bool solved = false;     ///< the solver converged (its solution was used)
  bool fallback = false;   ///< the safe command was sent instead
  int iterations = 0;      ///< interior-point iterations
  int status = 0;          ///< Ipopt's ApplicationReturnStatus (0: Solve_Succeeded)
  double cpu_time = 0.0;   ///< [s] CPU time of the solve (this thread)
  double objective = 0.0;  ///< J at the solution (or at the last iterate)
};

/// NMPC behind the TrackingController interface. The problem solved at every sample k, from the
/// measured state x_k (or the state predicted `latency` ahead, predictAhead(), as for the other
/// laws), over a horizon of N samples:
///
///     min over c_0 … c_{N−1} (c_j = (uc_j, ωc_j))
///       J = Σ_{j=1..N} w_j |p_j − r_j|² / ℓ²
///         + ρ Σ_{j=0..N−1} ((uc_j − uc_{j−1})² + a² (ωc_j − ωc_{j−1})²) / ℓ²
///     s.t. x_{j+1} = F(x_j, c_j)       eq. (1) integrated over To by RK4 (kSubsteps), x_0 = x_k
///          uc_j ∈ [u_min, u_max], |ωc_j| ≤ ω_max          (A2) on the command; u_min = 0 unless
///          |u_j| ≤ u_max, |ω_j| ≤ ω_max  (j = 1..N)        allow_reverse; (A2) on the velocities
///
/// p_j = (x_j, y_j) the controlled point, r_j = x_ref(t + L + j To) (shifted by TrackerCore's
/// offset), w_j = 1 and 1 + nmpc_terminal_weight at j = N, ρ = nmpc_rate_weight [s²], c_{−1} the
/// command sent last (a rate penalty on the first move too), ℓ = kLengthScale (J is O(1)). The
/// same θ, a and To as the other laws (ControllerParams::model, period). The first input c_0 is
/// sent; the solution shifted by one sample (its last input repeated) starts the next solve.
///
/// Choices:
///  * Single shooting: the decision variables are the 2N inputs only, the states are the
///    rollout's. The problem is small and dense (2N variables, 2N constraints), the model's
///    velocity rows are damped and its position rows integrate them (nothing unstable to shoot
///    through over 1–2 s), and the warm start is simply the shifted input sequence — multiple
///    shooting would add 5N variables and 5N equality constraints to solve the same problem.
///  * Exact first derivatives: the Jacobians A_j = ∂F/∂x, B_j = ∂F/∂c of the discrete model (RK4
///    differentiated stage by stage, not finite differences); the objective's gradient by the
///    adjoint recursion λ_j = ∂J/∂x_j + A_jᵀ λ_{j+1}, the constraints' Jacobian (the velocities
///    u_j, ω_j against every earlier input) by forward sensitivities S_{j,i} = A_{j−1} S_{j−1,i}.
///    The Hessian is Ipopt's limited-memory quasi-Newton (L-BFGS) approximation.
///  * Solver: Ipopt (Debian's coinor-libipopt-dev, MUMPS), behind a pimpl: no Ipopt type in this
///    header. One solve at a time per process (a mutex: the sequential MUMPS is not re-entrant).
///  * Budget: at most nmpc_max_iterations interior-point iterations and nmpc_time_budget seconds
///    of CPU time (Ipopt's max_cpu_time; 0: no time limit). The iteration cap is deterministic
///    (the tests use it); the time budget is a safety net on a loaded machine.
///  * The velocity constraints are hard: a state whose velocity the inputs cannot bring back
///    within (A2) in one period (e.g. |u| > u_max / e^(−θ4 To/θ1) without reversing) makes the
///    problem infeasible, and the fallback acts (see step()).
///
/// Never throws after construction.
class NmpcController : public TrackingController {
 public:
  /// Throws InvalidParameter unless `params` validates with method nmpc.
  explicit NmpcController(const ControllerParams& params);
  ~NmpcController() override;
  NmpcController(const NmpcController&) = delete;
  NmpcController& operator=(const NmpcController&) = delete;

  const ControllerParams& params() const override { return params_; }
  /// Live tuning: a new horizon starts the plan over. Never throws.
  ParamErrors setParams(const ControllerParams& params) override;
  void reset() override;
  /// One solve at time `t` [s] from the measured state `x` against `traj` shifted by `offset`
  /// [m]. The output: desired = r_1 (the reference one sample ahead), (u_d, omega_d) = c_0 (the
  /// optimal first input), raw = the same, psi_d = psi_ez = the predicted heading at k+1,
  /// solver_iterations the iterations of this solve. A solve that fails (infeasible, numerical
  /// trouble) or runs out of its budget is not used: the command is the previous plan shifted by
  /// one (its input for this sample), or zero when none is left, within the limits, and the
  /// failure is counted (solverFallbacks(), ControllerOutput::fallback). A non-finite input gives
  /// a zero command with valid == false and leaves the plan untouched.
  ControllerOutput step(const State& x, const Trajectory& traj, double t,
                        const Vec2& offset) override;
  /// With only x_ref(k), x_ref(k+1) (and x_ref(k+2)) known, the reference over the horizon is
  /// extrapolated at the velocity of its last interval.
  ControllerOutput step(const State& x, const ReferencePair& ref) override;
  using TrackingController::step;
  void sent(const Command& c) override;
  std::uint64_t solverFallbacks() const override { return fallbacks_; }

  const NmpcSolveInfo& lastSolve() const { return info_; }
  /// The RK4 sub-steps of the internal model over one period. One is enough: the velocity rows'
  /// time constant is θ1/θ4 ≈ 0.24 s, so the truncation is far below a micrometre per period
  /// against the plant's finer integration; the exact Hessian costs one dual-number gradient
  /// per input (2N), which is why the sub-steps are kept at one.
  static constexpr int kSubsteps = 1;
  /// [m] the length scale ℓ of the objective (a scale: J is O(1)).
  static constexpr double kLengthScale = 0.01;

 private:
  /// The solve from the state `xp` (already predicted over the latency) against r_1 … r_N.
  ControllerOutput solve(const State& xp, const std::vector<Vec2>& refs);
  /// solve: the problem from xp and refs, the previous plan shifted as the first guess.
  void setUpProblem(const State& xp, const std::vector<Vec2>& refs);
  /// solve: Ipopt on the problem (info_ filled); true when it gave a finite solution.
  bool runSolver();
  /// solve: the command of the plan (or the safe fallback), limited, and what it predicts.
  ControllerOutput outputOf(const State& xp, const std::vector<Vec2>& refs, bool solved);
  ControllerOutput remember(ControllerOutput out);
  ControllerParams params_;
  std::deque<Command> sent_;   ///< the last commands sent, newest last (the predictor's input)
  std::vector<Command> plan_;  ///< the last plan c_0 … c_{N−1} (empty: none)
  std::uint64_t fallbacks_ = 0;
  NmpcSolveInfo info_;
  struct Solver;
  std::unique_ptr<Solver> solver_;
};

}  // namespace pioneer_tracking
