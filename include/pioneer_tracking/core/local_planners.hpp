// The avoidance baselines of the benchmark, beside the paper's modified force field
// (force_field.hpp, Section 4): two classic reactive local planners, Khatib's potential field and
// Fox, Burgard and Thrun's dynamic window, that turn the same laser returns (the ObstacleSet of
// ScanObstacles, odom frame) and the same time-parameterised reference into a command (u, ω)
// directly. TrackerCore runs the one chosen by ForceFieldParams::method, so tracker_node and the
// headless runner run them identically; the stop zone, validation, faults and finishing logic stay
// the tracker's, and so does the "returning" after an avoidance (the force field's rule, Remark 6).
#pragma once

#include <string>
#include <vector>

#include "pioneer_tracking/core/obstacles.hpp"
#include "pioneer_tracking/core/parameters.hpp"
#include "pioneer_tracking/core/robot_geometry.hpp"
#include "pioneer_tracking/core/types.hpp"

namespace pioneer_tracking {

/// Which avoidance TrackerCore runs (ForceFieldParams::method).
enum class AvoidanceMethod {
  kForceField = 0,      ///< the paper's modified force field (force_field.hpp)
  kPotentialField = 1,  ///< Khatib (1986)
  kDwa = 2,             ///< Fox, Burgard, Thrun (1997)
};
const char* toString(AvoidanceMethod m);
/// The names in index order: force_field, potential_field, dwa.
const std::vector<std::string>& avoidanceMethodNames();

struct PotentialFieldParams {
  // Defaults tuned on seed 2 of scripts/bench_avoidance.py (scripts/tune_avoidance.py; the
  // benchmark reports seed 1): docs/benchmarks.md, "How the baselines were tuned".
  double eta = 0.03;           ///< [m³/s] η of the repulsion, per laser return
  double rho0 = 0.8;           ///< [m] ρ0: returns further than this do not repel
  double k_att = 1.0;          ///< [1/s] attraction toward x_ref(t)
  double feedforward = 1.0;    ///< weight of ẋ_ref(t) in the attraction
  double k_heading = 3.0;      ///< [1/s] heading controller gain
  double max_repulsion = 2.0;  ///< [m/s] bound of |F_rep|

  static const ParamTable<PotentialFieldParams>& params();
  ParamErrors validate() const;
};

struct DwaParams {
  int v_samples = 3;           ///< linear velocity samples over the window
  int omega_samples = 20;      ///< angular velocity samples over the window
  double horizon = 1.7;        ///< [s] each sample's constant-(v, ω) arc
  double step = 0.1;           ///< [s] poses along the arc checked for collision
  double accel_linear = 1.0;   ///< [m/s²] the dynamic window's half-width / period, linear
  double accel_angular = 3.0;  ///< [rad/s²] … angular
  double margin = 0.05;        ///< [m] the footprint's inflation in the collision check
  // The weights are tuned on seed 2 (scripts/tune_avoidance.py): docs/benchmarks.md, "How the
  // baselines were tuned", says what each choice was measured against.
  double w_goal = 1.0;       ///< weight: end of the arc close to x_ref(t + horizon)
  double w_heading = 0.0;    ///< weight: heading at the arc's end toward that point (Fox)
  double w_clearance = 1.0;  ///< weight: Fox's dist, the free length along the arc
  double w_velocity = 0.05;  ///< weight: speed (Fox's velocity)
  double dist_max = 2.0;     ///< [m] Fox's dist: the arc is followed this far at most

  static const ParamTable<DwaParams>& params();
  /// Also checks step ≤ horizon.
  ParamErrors validate() const;
};

/// What a planner is given each period (odom frame).
struct PlannerInput {
  State x;                                 ///< measured state of the controlled point
  Vec2 reference = Vec2::Zero();           ///< x_ref(t)
  Vec2 reference_velocity = Vec2::Zero();  ///< ẋ_ref(t) [m/s]
  Vec2 goal = Vec2::Zero();                ///< DWA: x_ref(t + horizon)
  const ObstacleSet* obstacles = nullptr;
  double a = 0.2;                                       ///< [m] controlled point ahead of the axle
  double u_min = 0.0, u_max = 0.6, omega_max = 1.0472;  ///< the controller's limits
  double period = 0.1;                                  ///< [s] To
};

struct PlannerDecision {
  Command command;                ///< finite, inside the limits
  bool engaged = false;           ///< the obstacles shaped this command
  Vec2 force = Vec2::Zero();      ///< potential field: F (att + rep) [m/s]
  Vec2 repulsion = Vec2::Zero();  ///< potential field: F_rep [m/s]
  int admissible = 0;             ///< DWA: admissible samples
  double clearance = kInf;        ///< DWA: the chosen arc's clearance [m]
  double nearest = kInf;          ///< nearest return from the controlled point [m]
  Vec2 nearest_point = Vec2::Zero();
};

/// Khatib's potential field with a heading controller (method potential_field):
/// O. Khatib, "Real-time obstacle avoidance for manipulators and mobile robots",
///   Int. J. Robotics Research 5(1), 1986. At the controlled point p (a ahead of the axle, where
///   the paper's law and the force field measure too):
///     F_att = k_att (x_ref(t) − p) + feedforward · ẋ_ref(t)          [m/s]
///     F_rep = Σ_q η (1/ρ − 1/ρ0) / ρ² · (p − q)/ρ  over the returns q with ρ = |p − q| ≤ ρ0
///   (Khatib's FIRAS repulsion, the gradient of η/2 (1/ρ − 1/ρ0)², here one term per laser return,
///   so η depends on the scan's angular resolution: tuned for the LMS200's 1°), |F_rep| bounded by
///   max_repulsion. Khatib's attraction is a spring to a fixed goal; the goal here moves, and
///   without the reference's own velocity as feed-forward the spring lags u_ref/k_att behind it.
///   F → (u, ω) by a heading controller: ψ_F = atan2 F, e = wrap(ψ_F − ψ), ω = k_heading e,
///   u = |F| cos e (≥ 0: it turns in place when F points behind), both clamped to the controller's
///   limits. Known failure (Koren & Borenstein, "Potential field methods and their inherent
///   limitations for mobile robot navigation", ICRA 1991): local minima — an obstacle dead ahead,
///   symmetric about the line to the goal, gives a repulsion straight against the attraction and no
///   side force, so the robot stops in front of it (until noise, or the moving reference's growing
///   pull, breaks the symmetry); and oscillation in narrow passages (the repulsions of the two
///   sides alternate). Avoiding: while a return is within ρ0 (the repulsion acts).
/// Stateless; never throws after construction.
class PotentialField {
 public:
  explicit PotentialField(const PotentialFieldParams& p);
  const PotentialFieldParams& params() const { return p_; }
  ParamErrors setParams(const PotentialFieldParams& p);
  /// The command for one period from `in` (finite, inside the limits), and what shaped it.
  PlannerDecision decide(const PlannerInput& in) const;

 private:
  PotentialFieldParams p_;
};

/// The dynamic window approach (method dwa):
/// D. Fox, W. Burgard, S. Thrun, "The dynamic window approach to collision avoidance", IEEE
///   Robotics & Automation Magazine 4(1), 1997. Every period: the dynamic window is the velocities
///   reachable within one period from the measured (u, ω) with accelerations accel_linear,
///   accel_angular, cut to the limits (u ≥ 0 unless reversing is allowed); v_samples ×
///   omega_samples (3 × 20) evenly spaced (v, ω) of it are each rolled out `horizon` (1.7 s) as a
///   constant-(v, ω) arc of the axle, sampled every `step`; along each arc the clearance of the
///   footprint (RobotGeometry's box) to every return is computed. Admissible: clearance > margin at
///   every sampled pose after the start (or, when the robot is already within the margin, never
///   closer than now: it may back out of it). Fox's objective, adapted to a moving goal:
///     G = w_goal (1 − |p_T − g|/s) + w_heading (1 − |wrap(atan2(g − p_T) − ψ_T)|/π)
///       + w_clearance dist/dist_max + w_velocity v/u_max,
///   dist (Fox's) the free length along the arc continued past the horizon (up to dist_max, or one
///   turn) before the footprint comes within the margin of a return — an arc heading at an
///   obstacle scores low long before it becomes inadmissible;
///   with g = x_ref(t + horizon) (clamped to the trajectory's end), p_T, ψ_T the controlled point
///   and heading at the arc's end, s = u_max · horizon. Fox's heading term alone makes a robot
///   overtake a moving goal; the goal-distance term (as in ROS's dwa_local_planner) is what makes
///   it keep pace with the reference, so it tracks while nothing is near. No normalisation over the
///   window (Fox's smoothing): each term is scaled to about [0, 1] (the goal term is left unbounded
///   below, so that a robot fallen far behind the reference still has a gradient toward it). The
///   best admissible sample is sent; none admissible → stop (0, 0). Avoiding: while the obstacles
///   change the choice (the best sample without the clearance term and the admissibility test is
///   another one), or none is admissible.
/// Never throws after construction.
class DynamicWindow {
 public:
  DynamicWindow(const DwaParams& p, const RobotGeometry& geometry);
  const DwaParams& params() const { return p_; }
  ParamErrors setParams(const DwaParams& p);
  /// The best admissible sample of the window for `in`; none admissible: stop (0, 0).
  PlannerDecision decide(const PlannerInput& in);

  /// The footprint's clearance [m] to the nearest of `pts` (odom) with the axle at `pose`
  /// (0 when a point is inside); +inf without points. With a finite `cap`: min(clearance, cap)
  /// (returns that cannot matter are skipped).
  double footprintClearance(const Pose2& axle, const std::vector<Vec2>& pts,
                            double cap = kInf) const;
  /// The axle's pose after time `tau` on the constant-(v, ω) arc from `start`.
  static Pose2 arcPose(const Pose2& start, double v, double omega, double tau);
  /// Fox's dist: the length along the (continued) arc to the first pose within the margin of a
  /// return, dist_max when none; 0 without translation (turning on the spot earns no dist).
  double arcDistance(const Pose2& axle, double v, double omega, const std::vector<Vec2>& pts) const;
  /// The smallest clearance over the arc's sampled poses after the start (as the admissibility
  /// test sees it).
  double arcClearance(const Pose2& axle, double v, double omega, const std::vector<Vec2>& pts,
                      double cap = kInf) const;

 private:
  DwaParams p_;
  double cx_ = 0.0, hl_ = 0.25, hw_ = 0.21;  ///< footprint box in base_link: centre x, half sizes
  double radius_ = 0.33;                     ///< its circumscribed circle about (cx_, 0)
  std::vector<Vec2> near_;                   ///< scratch: the returns within reach
};

}  // namespace pioneer_tracking
