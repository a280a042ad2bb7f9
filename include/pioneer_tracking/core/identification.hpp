// Online identification of the dynamic model's θ (beyond the paper): rows 4 and 5 of eq. (1),
// discretised exactly over one period, estimated by instrumental-variable recursive least squares
// with forgetting, with the guards that decide when the estimate is trusted. Declares
// IdentificationParams, ThetaEstimate and ThetaIdentifier. Eigen + std only.
#pragma once

#include <Eigen/Core>

#include "pioneer_tracking/core/dynamic_model.hpp"
#include "pioneer_tracking/core/parameters.hpp"
#include "pioneer_tracking/core/types.hpp"

namespace pioneer_tracking {

struct IdentificationParams {
  double forgetting = 0.995;     ///< λ of the RLS: memory ≈ To / (1 − λ) = 20 s at 10 Hz
  double initial_cov = 1e3;      ///< P(0) = this × I: a weak prior (a strong one, 1, held θ1 18 %
                                 ///< off along the poorly excited a–b ridge on noise-free data)
  double max_trace = 1e4;        ///< the covariance's trace is capped here (no wind-up)
  double trust_error = 0.1;      ///< trusted when the relative standard errors of θ1, θ2 are
                                 ///< below this (from the residual variance and P)
  int min_samples = 100;         ///< … and at least this many samples were used
  double excitation_trace = 50;  ///< … and each row's (a, b) covariance trace is below this (the
                                 ///< eight gives 4–5; a straight line at constant speed: the cap)
  double bound_low = 0.3;        ///< θ1, θ2, θ4, θ6 within [low, high] × the prior …
  double bound_high = 3.0;
  double coupling_max = 0.5;  ///< … and |θ3|, |θ5| ≤ this
  double min_speed = 0.02;    ///< [m/s] samples with |u| and |uc| below this are skipped

  static const ParamTable<IdentificationParams>& params();
  ParamErrors validate() const;
};

/// What the identifier says now.
struct ThetaEstimate {
  Theta theta;           ///< the estimate (the prior until trusted data came)
  bool trusted = false;  ///< excited enough and within the bounds
  double trace_u = 0.0;  ///< covariance of (a, b) per row, its trace (smaller: more confident)
  double trace_omega = 0.0;
  long samples = 0;           ///< samples used
  double error_theta1 = 0.0;  ///< relative standard error of θ1 (and θ2) of the estimate
  double error_theta2 = 0.0;
  bool physical = false;  ///< both rows map to a θ (a ∈ (0, 1), b > 0)
  bool bounded = false;   ///< … and that θ lies within the bounds (else `theta` is the prior)
  bool excited = false;   ///< the (a, b) covariance traces are below excitation_trace
  Theta fitted;           ///< the θ the data fit, bounded or not (the prior when not physical)
  /// The rows' parameters as estimated, physical or not: [a_u, b_u, b_u θ3], [a_ω, b_ω, −b_ω θ5].
  Eigen::Vector3d row_u = Eigen::Vector3d::Zero();
  Eigen::Vector3d row_omega = Eigen::Vector3d::Zero();
};

/// Online identification of θ. Rows 4 and 5 of eq. (1) are linear in the parameters; over one
/// sample period To, holding the command and the small coupling terms (θ3 ω², θ5 u ω) constant,
/// they discretise exactly to
///
///   u(k+1) = a_u u(k) + b_u (uc(k) + θ3 ω(k)²),      a_u = exp(−θ4 To / θ1), b_u = (1 − a_u) / θ4
///   ω(k+1) = a_ω ω(k) + b_ω (ωc(k) − θ5 u(k) ω(k)),  a_ω = exp(−θ6 To / θ2), b_ω = (1 − a_ω) / θ6
///
/// — linear in p_u = [a_u, b_u, b_u θ3] with regressor [u, uc, ω²], and in p_ω = [a_ω, b_ω, −b_ω
/// θ5] with regressor [ω, ωc, u ω]. Written this way the measurement noise is in the target (the
/// next velocity), not in a differentiated regressor (u̇ from 10 Hz odometry would be ±0.14 m/s² of
/// noise and bias the estimate toward zero). Each row is estimated by recursive least squares
/// with exponential forgetting (λ) — instrumental-variable RLS, the instruments being the previous
/// sample's measured velocities, since the noisy u(k) is both regressor and (shifted) target and
/// plain RLS is biased (docs/algorithm.md, history of experiments) — and θ is recovered: θ4 = (1 −
/// a_u)/b_u, θ1 = −θ4 To / ln a_u, θ3 = p_u3 / b_u (and likewise θ6, θ2, θ5).
///
/// Guards, because a wrong θ in eq. (7) is worse than the nominal one: the covariance's trace is
/// capped (no wind-up while the data do not excite the model, e.g. a straight line at constant
/// speed); the estimate is *trusted* only when the relative standard errors of θ1 and θ2 —
/// from the estimate's covariance (an IV sandwich, lag-1 Newey–West) by the delta method — are
/// below trust_error and θ lies within [bound_low, bound_high] × the prior (θ1, θ2, θ4, θ6) and
/// |θ3|, |θ5| ≤ coupling_max. The caller falls back to the prior when it is not trusted.
class ThetaIdentifier {
 public:
  /// Throws InvalidParameter when `params` does not validate or `period` ≤ 0.
  ThetaIdentifier(const Theta& prior, double period, const IdentificationParams& params = {});
  /// One sample: the velocities (u, ω) at k and at k+1 and the command that acted between them.
  /// Non-finite input is ignored. Never throws.
  void add(double u, double omega, const Command& acting, double u_next, double omega_next);
  ThetaEstimate estimate() const;
  /// The estimate when trusted, else the prior.
  Theta thetaOrPrior() const;
  void reset();

 private:
  using Vec3 = Eigen::Vector3d;
  using Mat3 = Eigen::Matrix3d;
  /// One row of the model (u or ω): the IV-RLS state and what its covariance needs.
  struct Row {
    Vec3 p = Vec3::Zero();       ///< the parameters [a, b, b·coupling]
    Mat3 P = Mat3::Identity();   ///< (Σ λ^(n−i) z φᵀ)⁻¹ (plus the weak prior)
    Mat3 M = Mat3::Zero();       ///< the middle of the estimate's covariance P M Pᵀ (see rls())
    Vec3 z_prev = Vec3::Zero();  ///< the previous instrument and innovation (lag-1 term)
    double e_prev = 0.0;
    bool has_prev = false;
  };
  void rls(Row& r, const Vec3& phi, const Vec3& z, double y) const;
  Theta prior_;
  double period_;
  IdentificationParams params_;
  Row ru_, rw_;
  long samples_ = 0;
  bool have_prev_ = false;
  double u_prev_ = 0.0, w_prev_ = 0.0;  ///< the previous sample's measured velocities (instruments)
};

}  // namespace pioneer_tracking
