// Calibration in one run (beyond the paper): a safe excitation of the robot inside a small box
// (Excitation), and the identification of θ of eq. (1) *and* of the actuation latency (whole
// samples) from the log it produces (calibrate()). Eigen + std only; the ROS shell is
// calibrate_node, the offline one pioneer_tracking_identify --latency auto.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "pioneer_tracking/core/geometry.hpp"
#include "pioneer_tracking/core/identification.hpp"
#include "pioneer_tracking/core/parameters.hpp"
#include "pioneer_tracking/core/robot_geometry.hpp"
#include "pioneer_tracking/core/types.hpp"

namespace pioneer_tracking {

/// One sample of a calibration log: the velocities measured at k (odometry) and the command sent
/// at k (it acts from k + latency).
struct CalibrationSample {
  double u = 0.0;
  double omega = 0.0;
  double u_c = 0.0;
  double omega_c = 0.0;
};

struct CalibrationParams {
  int latency_max = 5;          ///< [samples] the largest latency considered
  double latency_margin = 0.7;  ///< clear when the best cost < this × every other candidate's
  double min_explained = 0.5;   ///< each row's model explains at least this of the changes

  static const ParamTable<CalibrationParams>& params();
  ParamErrors validate() const;
};

/// One latency candidate's identification.
struct LatencyCandidate {
  int latency = 0;           ///< [samples]
  ThetaEstimate estimate;    ///< the identification with the commands shifted by `latency`
  double explained_u = 0.0;  ///< 1 − Σ e_u² / Σ Δu² (1: every change explained)
  double explained_omega = 0.0;
  double cost = 0.0;  ///< (1 − explained_u) + (1 − explained_omega)
};

struct CalibrationResult {
  bool trusted = false;
  std::vector<std::string> reasons;  ///< why not trusted (empty when trusted)
  int latency = 0;                   ///< [samples] the chosen (or the given) latency
  bool latency_clear = false;        ///< the latency explains the data clearly best
  double latency_ratio = 0.0;        ///< the best cost / the runner-up's (< margin: clear)
  int runner_up = -1;                ///< the second best candidate (-1: a given latency)
  ThetaEstimate estimate;            ///< at the chosen latency
  /// The velocities follow the commands within one period (a driver that ramps its set-point,
  /// no lag): θ1, θ2 are set to kFastLead × To (the fastest row eq. 1 holds at this period), the
  /// gains θ4, θ6 and the couplings fitted; estimate.theta is that θ.
  bool fast = false;
  double explained_u = 0.0, explained_omega = 0.0;
  std::vector<LatencyCandidate> candidates;  ///< every candidate, by latency
  /// One line: the latency and its decision, θ1, θ2 with their errors, the explained fractions.
  std::string summary() const;
};

/// θ1/θ4, θ2/θ6 of a robot faster than one period, in periods (CalibrationResult::fast).
constexpr double kFastLead = kFastestLead;

/// θ and the latency from a log at `period`. fixed_latency ≥ 0: only that candidate (the latency
/// is given, then always "clear"). Throws InvalidParameter on invalid params or period ≤ 0.
///
/// Latency. The command sent at sample k acts from k + L (L whole samples: the driver, its cycle,
/// the robot's status packet). For each candidate L = 0 … latency_max the velocity rows of eq. (1)
/// are identified (ThetaIdentifier without forgetting: instrumental-variable least squares over
/// the whole log) with the command sent L samples before the one that acted; the candidate's cost
/// is how much of the velocity changes its identified model leaves unexplained,
///
///   cost(L) = Σ e_u² / Σ (u(k+1) − u(k))² + Σ e_ω² / Σ (ω(k+1) − ω(k))²,
///
/// e the one-step residual of the exact discretisation (identification.hpp) with the θ identified
/// for L. The latency is the candidate of least cost; it is *clear* when that cost is below
/// latency_margin × every other candidate's (the neighbours of a fractional or jittering latency
/// explain the data almost alike: then it is ambiguous, and the result is not trusted).
///
/// Trusted when the latency is clear, the identification at that latency is trusted
/// (identification.hpp: excited, θ within the bounds, relative errors of θ1, θ2 small), and each
/// row's model explains at least min_explained of the velocity changes (else the plant is not of
/// eq. (1)'s kind, or the log is mostly noise).
CalibrationResult calibrate(const std::vector<CalibrationSample>& log, const Theta& prior,
                            double period, const CalibrationParams& params = {},
                            int fixed_latency = -1,
                            const IdentificationParams& identification = {});

struct ExcitationParams {
  double box_size = 1.5;   ///< [m] side of the square the robot's centre stays in
  double edge = 0.35;      ///< [m] the turn back starts this far inside the box's inner circle
  double lookahead = 0.8;  ///< [s] … for the centre predicted this far ahead at its speed
  double duration = 90.0;  ///< [s] of excitation (then zero)
  double rest = 1.0;       ///< [s] at rest before (and, stopping, after) the excitation
  double u_min = 0.1;      ///< [m/s] the slowest forward speed while moving (never below)
  double u_max = 0.35;     ///< [m/s] the fastest
  double omega_max = 0.8;  ///< [rad/s] the largest |ωc|
  double hold_min = 0.8;   ///< [s] a step is held at least this long …
  double hold_max = 2.0;   ///< … and at most this long
  int seed = 1;            ///< the steps' sequence

  static const ParamTable<ExcitationParams>& params();
  ParamErrors validate() const;
};

enum class ExcitationPhase { kRest, kExcite, kReturn, kStopping, kDone };
const char* toString(ExcitationPhase p);

/// [m] the robot's centre counts as outside the box only this far beyond its edges (the
/// odometry's jitter at the start must not stop a run).
constexpr double kBoxTolerance = 0.1;

struct ExcitationStep {
  Command command;
  ExcitationPhase phase = ExcitationPhase::kRest;
  bool outside = false;  ///< the robot's centre is outside the box: stop (the caller reports it)
};

/// Excitation. Forward only (u ≥ u_min > 0 while moving: the laser sees ahead; never reversing
/// blind): steps of (uc, ωc) held for hold_min … hold_max, drawn from a few levels within the
/// limits (a fixed seed: every run alike), inside a square of side box_size that begins at the
/// robot's start position and extends ahead of it. When the robot's centre, predicted lookahead
/// ahead at its present speed, would leave the circle of radius box_size/2 − edge around the box's
/// centre while heading outward, it turns back at u_min toward the centre (those turns are
/// excitation too). Leaving the box itself (by more than kBoxTolerance) is reported (the caller
/// stops).
class Excitation {
 public:
  /// Throws InvalidParameter when `params` does not validate or `period` ≤ 0.
  Excitation(const ExcitationParams& params, double period);
  /// The box lies ahead of this pose (the robot's base frame in odometry).
  void start(const Pose2& base);
  /// One sample: the robot's base pose and measured forward speed now; the command to send.
  ExcitationStep step(const Pose2& base, double u_measured);
  /// The box's centre (odometry frame) and whether `p` is inside the box (by kBoxTolerance).
  Vec2 boxCenter() const { return center_; }
  bool inside(const Vec2& p) const;
  double elapsed() const { return k_ * period_; }

 private:
  void drawStep();
  std::uint64_t next();
  ExcitationParams params_;
  double period_;
  Pose2 start_;
  Vec2 center_ = Vec2::Zero();
  long k_ = 0;          ///< samples since start()
  long hold_left_ = 0;  ///< samples the present step still lasts
  Command current_;
  bool returning_ = false;
  std::uint64_t state_ = 0;
};

/// True when a return of `points_base` (base frame) lies in the stop zone: ahead of the
/// footprint's front edge by at most `distance`, within its half-width plus `margin` to the sides
/// (TrackerCore's rule).
bool inStopZone(const std::vector<Vec2>& points_base, const Shape& footprint, double distance,
                double margin);

}  // namespace pioneer_tracking
