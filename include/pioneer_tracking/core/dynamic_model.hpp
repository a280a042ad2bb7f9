// The dynamic model of the unicycle-like Pioneer 3-DX, eqs. (1) and (2) of
//   "Trajectory tracking of mobile robots in dynamic environments — a linear algebra approach",
//   Robotica 27 (2009); identification of θ from De la Cruz & Carelli (2008). Declares Theta,
// ModelParams and DynamicModel (eq. 1 as a plant or as the controller's internal model). Inputs
// (uc, ωc) are the reference velocities of the robot's own PID loops (RosAria cmd_vel). SI units
// throughout; θ are identified for SI velocities.
#pragma once

#include <string>
#include <vector>

#include "pioneer_tracking/core/parameters.hpp"
#include "pioneer_tracking/core/types.hpp"

namespace pioneer_tracking {

/// The six identified parameters θ1..θ6 of eq. (1).
struct Theta {
  double theta1 = 0.24089;      ///< [s]   effective mass term; must be > 0
  double theta2 = 0.2424;       ///< [s]   effective inertia term; must be > 0
  double theta3 = -0.00093603;  ///< [s·m/rad²] centripetal coupling into u̇
  double theta4 = 0.99629;      ///< [-]   linear velocity gain/damping
  double theta5 = -0.0037256;   ///< [s/m] coupling of u·ω into ω̇
  double theta6 = 1.0915;       ///< [-]   angular velocity gain/damping

  /// The paper's identification of the Pioneer 3-DX (De la Cruz & Carelli 2008).
  static Theta nominal();
  /// A second published identification of the same robot with a laser mounted.
  static Theta laser();
  /// A heavily loaded Pioneer 3-DX.
  static Theta loaded();
  /// The named set ("nominal", "laser", "loaded"); throws InvalidParameter for another name.
  static Theta named(const std::string& name);
  /// The names accepted by named().
  static std::vector<std::string> names();

  static const ParamTable<Theta>& params();
  /// θ finite, θ1 > 0, θ2 > 0.
  ParamErrors validate() const;
};

/// The fastest velocity row eq. (1) describes at a sample period To, in periods: θ1/θ4 and
/// θ2/θ6 below kFastestLead × To answer a command within one period (e^(−1/0.4) ≈ 8 % left), a
/// robot whose firmware ramps its set-point with no lag; the controller and the calibration do
/// not go below it (and the predictors' RK4 steps stay stable).
constexpr double kFastestLead = 0.4;

/// Parameters of the dynamic model.
struct ModelParams {
  Theta theta;     ///< identified dynamics
  double a = 0.2;  ///< [m] distance of the controlled point ahead of the axle centre

  static const ParamTable<ModelParams>& params();
  ParamErrors validate() const;
};

/// Eq. (1) as a plant or as the controller's internal model.
///
/// Continuous model, eq. (1), with the controlled point (x, y) a distance `a` ahead of the axle:
///
///   ẋ = u cosψ − a ω sinψ + δx
///   ẏ = u sinψ + a ω cosψ + δy
///   ψ̇ = ω
///   u̇ = (θ3/θ1) ω² − (θ4/θ1) u + uc/θ1 + δu
///   ω̇ = −(θ5/θ2) u ω − (θ6/θ2) ω + ωc/θ2 + δω
///
/// Erratum: eq. (1) prints 1/θ1 in the ω row of the input matrix; eqs. (2) and (6) show 1/θ2,
/// which is what is implemented. "θ4⁰" in the paper is θ4.
///
class DynamicModel {
 public:
  /// Throws InvalidParameter when `params` does not validate.
  explicit DynamicModel(const ModelParams& params);

  const ModelParams& params() const { return params_; }

  /// The right-hand side of eq. (1): the time derivative of `s` under input `cmd`.
  State derivative(const State& s, const Command& cmd, const Disturbance& d = {}) const;

  /// One Euler step of length `dt`, eq. (2): x(k+1) = x(k) + dt·f(x(k), cmd). This is the
  /// discretisation the controller is designed on; it is exact for the velocity rows in the sense
  /// of eq. (7).
  State eulerStep(const State& s, const Command& cmd, double dt, const Disturbance& d = {}) const;

  /// Integrates eq. (1) over `dt` with `substeps` classical Runge–Kutta (RK4) steps, holding
  /// `cmd` and `d` constant (zero-order hold over one sample period), for use as a plant.
  /// `substeps` < 1 is treated as 1.
  State rk4Step(const State& s, const Command& cmd, double dt, int substeps,
                const Disturbance& d = {}) const;

 private:
  ModelParams params_;
};

}  // namespace pioneer_tracking
