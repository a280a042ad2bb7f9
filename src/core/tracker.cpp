#include "pioneer_tracking/core/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <utility>

namespace pioneer_tracking {

const ParamTable<TrackerParams>& TrackerParams::params() {
  using P = TrackerParams;
  static const ParamTable<P> table = {
      makeParam("odom_timeout", &P::odom_timeout, Range::openClosed(0.0, 10.0), "s",
                "odometry older than this, or further apart than this, is stale: decelerate to "
                "zero"),
      makeParam("scan_timeout", &P::scan_timeout, Range::openClosed(0.0, 10.0), "s",
                "a laser scan older than this, or scans further apart than this (a dropped "
                "rate), is stale: blind, so decelerate to zero"),
      makeParam("require_scan", &P::require_scan, Range{}, "",
                "without a fresh scan the robot does not move (never 'blind = free')"),
      makeParam("stop_distance", &P::stop_distance, Range::closed(0.0, 5.0), "m",
                "a laser return this close ahead of the footprint's front caps u at 0"),
      makeParam("stop_margin", &P::stop_margin, Range::closed(0.0, 1.0), "m",
                "extra width of the stop zone on each side of the footprint"),
      makeParam("max_jump_speed", &P::max_jump_speed, Range::openClosed(0.0, 100.0), "m/s",
                "odometry implying a faster jump between two messages is rejected"),
      makeParam("decel_linear", &P::decel_linear, Range::openClosed(0.0, 10.0), "m/s^2",
                "ramp of the linear command to zero on a fault"),
      makeParam("decel_angular", &P::decel_angular, Range::openClosed(0.0, 50.0), "rad/s^2",
                "ramp of the angular command to zero on a fault"),
      makeParam("start_on_odometry", &P::start_on_odometry, Range{}, "",
                "start the trajectory at the first valid odometry (else wait for ~start)"),
      makeParam("anchor_at_robot", &P::anchor_at_robot, Range{}, "",
                "shift the trajectory so that it starts at the robot's controlled point"),
      makeParam("finish_distance", &P::finish_distance, Range::openClosed(0.0, 10.0), "m",
                "after the trajectory's end, finished once the controlled point is this close"),
      makeParam("finish_speed", &P::finish_speed, Range::openClosed(0.0, 10.0), "m/s",
                "... and at most this fast (a robot catching up must not coast past the end)"),
      makeParam("arrival_decel", &P::arrival_decel, Range::closed(0.0, 10.0), "m/s^2",
                "after the trajectory's end, u is capped at sqrt(2 arrival_decel error) (0: off)"),
      makeParam("finish_behind", &P::finish_behind, Range::closed(0.0, 10.0), "m",
                "... or, not reversing, stopped just past it with the end this close behind"),
      makeParam("finish_timeout", &P::finish_timeout, Range::closed(0.0, 3600.0), "s",
                "... or this long after the end (when an avoidance delayed the robot)"),
      makeParam("finish_stall_time", &P::finish_stall_time, Range::closed(0.0, 3600.0), "s",
                "... or once the error has not fallen (by 10 %, at least 5 mm) for this long "
                "after the end: hunting the end point, stop (0: off)"),
      makeParam("guard_time", &P::guard_time, Range::closed(0.0, 5.0), "s",
                "footprint guard: a command whose arc would bring the footprint into a known "
                "return (seen or remembered) within this time is replaced (0: off)"),
      makeParam("guard_margin", &P::guard_margin, Range::closed(0.0, 0.5), "m",
                "... closer than this to the return (and closer than now)"),
      makeParam("guard_creep", &P::guard_creep, Range::closed(0.0, 1.0), "m/s",
                "... by straight on without the turn, at the law's desired speed up to this "
                "(else the turn alone, else zero)"),
  };
  return table;
}

ParamErrors TrackerParams::validate() const { return validateTable(*this, params()); }

const char* toString(TrackerMode m) {
  switch (m) {
    case TrackerMode::kWaiting:
      return "waiting";
    case TrackerMode::kTracking:
      return "tracking";
    case TrackerMode::kStopping:
      return "stopping";
    case TrackerMode::kStopped:
      return "stopped";
    case TrackerMode::kFinished:
      return "finished";
  }
  return "?";
}

TrackerCore::TrackerCore(const ControllerParams& controller, const TrackerParams& params,
                         TrajectoryPtr trajectory, const RobotGeometry& geometry,
                         const ForceFieldParams& avoidance)
    : controller_(makeController(controller)),
      field_(avoidance),
      potential_field_(avoidance.potential_field),
      dwa_(avoidance.dwa, geometry),
      obstacles_(avoidance.obstacles, avoidance.tracking),
      params_(params),
      trajectory_(std::move(trajectory)),
      geometry_(geometry),
      odom_check_(params.max_jump_speed) {
  throwIfInvalid(params_.validate());
  if (!trajectory_) throw InvalidParameter({{"trajectory", "none", "a trajectory", "missing"}});
  start_requested_ = params_.start_on_odometry;
  field_.setBodyHalfWidth(geometry_.halfWidth());
}

ParamErrors TrackerCore::setControllerParams(const ControllerParams& p) {
  if (p.method == controller_->params().method) return controller_->setParams(p);
  ParamErrors e = p.validate();
  if (e.empty()) controller_ = makeController(p);
  return e;
}

ParamErrors TrackerCore::setParams(const TrackerParams& p) {
  ParamErrors e = p.validate();
  if (e.empty()) {
    params_ = p;
    odom_check_ = OdometryValidator(p.max_jump_speed);
  }
  return e;
}

ParamErrors TrackerCore::setAvoidanceParams(const ForceFieldParams& p) {
  ParamErrors e = field_.setParams(p);
  if (e.empty()) {
    obstacles_.setParams(p.obstacles, p.tracking);
    potential_field_.setParams(p.potential_field);  // (validated with p's table above)
    dwa_.setParams(p.dwa);
  }
  return e;
}

void TrackerCore::start() {
  start_requested_ = true;
  if (mode_ != TrackerMode::kTracking) mode_ = TrackerMode::kWaiting;
}

void TrackerCore::stop() {
  start_requested_ = false;
  mode_ = TrackerMode::kStopped;
  last_cmd_ = Command{};
}

bool TrackerCore::passedEnd(const Vec2& end, const Vec2& point, double yaw) const {
  // The end point lies behind the controlled point, close: a robot that does not reverse would
  // have to turn round for the last centimetres (it stopped just past it).
  const Vec2 d = end - point;
  return !controller_->params().allow_reverse && d.norm() <= params_.finish_behind &&
         d.x() * std::cos(yaw) + d.y() * std::sin(yaw) < 0.0;
}

Command TrackerCore::limited(const Command& c) const {
  const ControllerParams& p = controller_->params();
  if (!c.isFinite()) return Command{};
  return Command{std::clamp(c.u, controller_->uMin(), p.u_max),
                 std::clamp(c.omega, -p.omega_max, p.omega_max)};
}

Command TrackerCore::decelerate(double dt) const {
  const double du = params_.decel_linear * dt, dw = params_.decel_angular * dt;
  Command c;
  c.u = last_cmd_.u > 0.0 ? std::max(0.0, last_cmd_.u - du) : std::min(0.0, last_cmd_.u + du);
  c.omega = last_cmd_.omega > 0.0 ? std::max(0.0, last_cmd_.omega - dw)
                                  : std::min(0.0, last_cmd_.omega + dw);
  return limited(c);
}

TrackerStep TrackerCore::onOdometry(const OdometryInput& in) {
  TrackerStep s;
  s.publish = true;
  s.stamp = in.stamp;
  s.avoidance.mode = field_.mode();  // (the step below fills the rest when it runs)
  const double period = controller_->params().period;
  restartIfTimeWentBack(in.stamp);
  double yaw = 0.0;
  const Reject r = odom_check_.check(in, yaw);
  if (r != Reject::kNone) {
    odom_rejects_.add(r);
    s.rejected = r;
    s.fault = std::string("rejected_odometry_") + toString(r);
    s.command = have_odom_ ? decelerate(period) : Command{};
    last_cmd_ = s.command;
    s.mode = mode_;
    return s;
  }
  // The gap to the previous odometry: after an outage (or at a rate too low to steer by) the
  // first fresh message does not drive; the next one, in time, does (resume only after
  // fresh, valid input — one message is not yet a stream).
  const double odom_gap = have_odom_ ? in.stamp - last_odom_stamp_ : 0.0;
  have_odom_ = true;
  last_odom_stamp_ = in.stamp;
  last_cmd_stamp_ = in.stamp;
  const double a = controller_->params().model.a;
  const Vec2 cp = controlledPointFromAxle(Vec2(in.x, in.y), yaw, a);
  const State x{cp.x(), cp.y(), yaw, in.u, in.omega};
  s.point = cp;
  s.has_point = true;
  obstacles_.addPose(in.stamp, Pose2{in.x, in.y, yaw}, in.u, in.omega);
  obstacles_.update();
  startIfRequested(in.stamp, cp);
  if (mode_ == TrackerMode::kWaiting || mode_ == TrackerMode::kStopped ||
      mode_ == TrackerMode::kFinished) {
    s.mode = mode_;
    last_cmd_ = s.command = Command{};
    return s;
  }
  const double t = in.stamp - start_stamp_;
  s.t_trajectory = t;
  s.reference = trajectory_->position(t) + anchor_;
  s.error = (s.reference - cp).norm();
  if (t >= trajectory_->duration() - 1e-9) checkFinish(t, x, s.reference, s.error);
  if (!finish_reason_.empty()) {
    mode_ = TrackerMode::kFinished;
    s.mode = mode_;
    last_cmd_ = s.command = Command{};
    return s;
  }
  if (const char* fault = inputFault(in.stamp, odom_gap)) {
    mode_ = TrackerMode::kStopping;
    s.mode = mode_;
    s.fault = fault;
    last_cmd_ = s.command = have_scan_ ? decelerate(period) : Command{};
    return s;
  }
  mode_ = TrackerMode::kTracking;
  const Command c = control(t, x, s);
  s.mode = mode_;
  last_cmd_ = s.command = guarded(capped(t, c, s), Pose2{in.x, in.y, yaw}, s);
  controller_->sent(s.command);  // the predictor must know what the robot was told
  return s;
}

void TrackerCore::restartIfTimeWentBack(double stamp) {
  // Time went back by more than a second (a simulator reset, a replayed bag): everything that
  // remembers time starts over — the validator, the controller's ψez, the trajectory clock.
  if (!(have_odom_ && std::isfinite(stamp) && stamp < last_odom_stamp_ - 1.0)) return;
  odom_check_.reset();
  controller_->reset();
  field_.reset();
  baseline_mode_ = AvoidanceMode::kFree;
  baseline_last_error_ = kInf;
  obstacles_.reset();
  have_odom_ = have_scan_ = false;
  last_cmd_ = Command{};
  if (mode_ != TrackerMode::kStopped) {
    mode_ = TrackerMode::kWaiting;
    start_requested_ = params_.start_on_odometry || start_requested_;
  }
}

void TrackerCore::startIfRequested(double stamp, const Vec2& cp) {
  // The trajectory's clock starts at the first valid odometry from which the robot can move: with
  // require_scan, once a scan has been seen (a blind robot does not start).
  const bool can_move = !params_.require_scan || have_scan_;
  if (!(start_requested_ && can_move && mode_ != TrackerMode::kTracking)) return;
  start_requested_ = false;
  start_stamp_ = stamp;
  ++starts_;
  controller_->reset();
  field_.reset();
  baseline_mode_ = AvoidanceMode::kFree;
  baseline_last_error_ = kInf;
  anchor_ = params_.anchor_at_robot ? Vec2(cp - trajectory_->position(0.0)) : Vec2::Zero();
  mode_ = TrackerMode::kTracking;
  end_best_error_ = kInf;
  finish_reason_.clear();
}

void TrackerCore::checkFinish(double t, const State& x, const Vec2& reference, double error) {
  // After the end: arrived (slow and close, or stopped just past it), timed out, or stalled —
  // the error no longer falling, a robot hunting the end point rather than arriving.
  // (An avoidance going round something is not hunting: its time does not count.)
  const double t_end = trajectory_->duration();
  const bool avoiding =
      field_.mode() == AvoidanceMode::kAvoiding || field_.mode() == AvoidanceMode::kReturning ||
      baseline_mode_ == AvoidanceMode::kAvoiding || baseline_mode_ == AvoidanceMode::kReturning;
  if (!(end_best_error_ < kInf) || avoiding ||
      error < end_best_error_ - std::max(0.005, 0.1 * end_best_error_)) {
    end_best_error_ = error;
    end_best_time_ = t;
  }
  const bool slow = std::abs(x.u) <= params_.finish_speed;
  if (slow && error <= params_.finish_distance) {
    finish_reason_ = "arrived";
  } else if (slow && passedEnd(reference, Vec2(x.x, x.y), x.psi)) {
    finish_reason_ = "passed_end";
  } else if (!slow && params_.finish_stall_time > 0.0 &&
             t >= end_best_time_ + params_.finish_stall_time - 1e-9) {
    // (moving: a robot waiting for a person to pass is slow, and still arrives)
    finish_reason_ = "stalled";
  } else if (t >= t_end + params_.finish_timeout - 1e-9) {
    finish_reason_ = "timeout";
  }
}

const char* TrackerCore::inputFault(double stamp, double odom_gap) const {
  // Blind without a fresh scan — or with scans too far apart, a rate dropped below 1/scan_timeout
  // (fresh for a moment after each one, blind between: never "blind = free") — decelerate to
  // zero (the trajectory clock keeps running). Odometry too far apart: the same.
  const double scan_age = stamp - last_scan_stamp_;
  if (params_.require_scan &&
      (!have_scan_ || scan_age > params_.scan_timeout || scan_age < -params_.scan_timeout)) {
    return have_scan_ ? "stale_scan" : "no_scan";
  } else if (params_.require_scan && scan_gap_ > params_.scan_timeout) {
    return "scan_rate";
  } else if (odom_gap > params_.odom_timeout) {
    return "odometry_rate";
  }
  return nullptr;
}

Command TrackerCore::control(double t, const State& x, TrackerStep& s) {
  // The field works on the measured robot and the reference of now; with latency compensation
  // the law runs on the state predicted `latency` ahead, so the field's two-point reference is
  // handed to it shifted by the reference's own motion over that time (controller.hpp). (Given
  // the reference of t + latency, the field compared the robot of now with a reference one
  // latency ahead — 4 cm at 0.4 m/s — and never saw it back on the trajectory.)
  const double period = controller_->params().period;
  const double t_end = trajectory_->duration();
  const double tl = t + controller_->latencyInUse();
  const ReferencePair ref{trajectory_->position(t) + anchor_,
                          trajectory_->position(t + period) + anchor_};
  const Vec2 shift = trajectory_->position(tl) - trajectory_->position(t);
  const ForceFieldParams& ap = field_.params();
  Command c;
  if (!ap.enabled || ap.method == AvoidanceMethod::kForceField) {
    const Vec2 look = trajectory_->position(std::min(t + ap.t_look, t_end)) + anchor_;
    s.avoidance = field_.step(t, x, ref, look, obstacles_.current(), controller_->params().u_max,
                              period, controller_->params().model.a);
    // The field's two-point reference while it avoids; the trajectory itself otherwise (the same
    // for the linear-algebra law; the tracking baselines use its velocity and look further ahead).
    ReferencePair field_ref{s.avoidance.reference.now + shift, s.avoidance.reference.next + shift};
    field_ref.modified = true;
    s.output = s.avoidance.mode == AvoidanceMode::kAvoiding
                   ? controller_->step(x, field_ref)
                   : controller_->step(x, *trajectory_, t, anchor_);
    c = s.output.command;
  } else {
    // A baseline (local_planners.hpp) commands (u, omega) itself, toward the reference of now.
    const ReferencePair now{trajectory_->position(t) + anchor_,
                            trajectory_->position(t + period) + anchor_};
    const Vec2 goal = trajectory_->position(std::min(t + ap.dwa.horizon, t_end)) + anchor_;
    s.avoidance = baselineStep(t, x, now, goal, c);
    s.output = ControllerOutput{};
    s.output.valid = x.isFinite();
    s.output.desired = now.now;
    s.output.command = s.output.raw = c;
    s.output.u_d = c.u;
    s.output.omega_d = c.omega;
    s.output.predicted = x;
  }
  return c;
}

Command TrackerCore::guarded(Command c, const Pose2& base, TrackerStep& s) const {
  const Command g = footprintGuard(geometry_.footprint, base, c, s.output.u_d, obstacle_ahead_,
                                   params_.guard_time, obstacles_.current().points,
                                   params_.guard_margin, params_.guard_creep, s.turn_held);
  return s.turn_held ? limited(g) : c;
}

Command TrackerCore::capped(double t, Command c, TrackerStep& s) const {
  // After the trajectory's end the reference rests at its end point: brake into it (a robot
  // catching up at u_max would otherwise shoot past and, not reversing, have to turn round).
  if (t >= trajectory_->duration() - 1e-9 && params_.arrival_decel > 0.0)
    c.u = std::min(c.u, std::sqrt(2.0 * params_.arrival_decel * s.error));
  if (obstacle_ahead_ && c.u > 0.0) {
    c.u = 0.0;
    s.obstacle_ahead = true;
  }
  return limited(c);
}

ForceFieldOutput TrackerCore::baselineStep(double /*t*/, const State& x, const ReferencePair& ref,
                                           const Vec2& goal, Command& command) {
  const ForceFieldParams& ap = field_.params();
  const ControllerParams& cp = controller_->params();
  PlannerInput in;
  in.x = x;
  in.reference = ref.now;
  in.reference_velocity = (ref.next - ref.now) / cp.period;
  in.goal = goal;
  in.obstacles = &obstacles_.current();
  in.a = cp.model.a;
  in.u_min = controller_->uMin();
  in.u_max = cp.u_max;
  in.omega_max = cp.omega_max;
  in.period = cp.period;
  const PlannerDecision d =
      ap.method == AvoidanceMethod::kDwa ? dwa_.decide(in) : potential_field_.decide(in);
  command = d.command;
  // Avoiding while the obstacles shape the command; then returning until back on the reference
  // (the force field's rule: error below return_distance and no longer decreasing).
  const double err = (ref.now - x.position()).norm();
  if (d.engaged) {
    baseline_mode_ = AvoidanceMode::kAvoiding;
  } else if (baseline_mode_ == AvoidanceMode::kAvoiding) {
    baseline_mode_ = AvoidanceMode::kReturning;
  } else if (baseline_mode_ == AvoidanceMode::kReturning && err < ap.return_distance &&
             err >= baseline_last_error_ - 1e-4) {
    baseline_mode_ = AvoidanceMode::kFree;
  }
  baseline_last_error_ = err;
  ForceFieldOutput o;
  o.reference = ref;
  o.mode = baseline_mode_;
  o.excluded = baseline_mode_ != AvoidanceMode::kFree;
  o.have_obstacle = d.nearest <= ap.D + ap.zone_hysteresis;
  o.obstacle = d.nearest_point;
  o.dist = o.dist_now = d.nearest;
  o.look = goal;  // (force, alpha, escape: the force field's own, left at zero)
  return o;
}

Reject TrackerCore::onScan(const ScanInput& scan, const Pose2& laser_in_base) {
  double nearest = kInf;  // the smallest range of the scan's points
  const Reject r = checkScan(scan, scratch_, &beams_, &nearest);
  if (r != Reject::kNone) {
    scan_rejects_.add(r);
    return r;
  }
  // Older than the last accepted scan: rejected — unless by more than a second, which means time
  // went back (a simulator reset) or the last one's stamp was bogus (far in the future, e.g.
  // sec = 4294967295): then the scan history starts over, as the odometry's does, instead of
  // refusing every scan from now on.
  if (have_scan_ && scan.stamp < last_scan_stamp_ - 1.0) {
    obstacles_.reset();
    have_scan_ = false;
  }
  if (have_scan_ && !(scan.stamp > last_scan_stamp_ - 1e-9)) {
    scan_rejects_.add(Reject::kStampNotIncreasing);
    return Reject::kStampNotIncreasing;
  }
  scan_gap_ = have_scan_ ? scan.stamp - last_scan_stamp_ : 0.0;
  have_scan_ = true;
  last_scan_stamp_ = scan.stamp;
  // The stop zone: ahead of the footprint's front edge, as wide as the footprint plus margins.
  double front = -1e9, half_width = 0.0;
  for (const auto& p : geometry_.footprint.points) {
    front = std::max(front, p.x());
    half_width = std::max(half_width, std::abs(p.y()));
  }
  const double x_lo = front - 1e-9, x_hi = front + params_.stop_distance;
  const double y_hi = half_width + params_.stop_margin;
  // No point of the zone (a box) lies further from the laser than its furthest corner: a return
  // beyond that (plus 1 µm, far above the rounding of the transform) is surely outside it.
  const Vec2 at = laser_in_base.position();
  double reach = 0.0;
  for (const double cx : {x_lo, x_hi})
    for (const double cy : {-y_hi, y_hi}) reach = std::max(reach, (Vec2(cx, cy) - at).norm());
  const double reach2 = (reach + 1e-6) * (reach + 1e-6);
  obstacle_ahead_ = false;
  // Every point's squared norm is its range squared within a relative 1e-15 (the rounding of
  // d cos, d sin and their squares): when the nearest range is beyond reach with a margin of 1e-9,
  // no point passes the test below, and the loop is not needed (the usual scan).
  const bool all_beyond = nearest * nearest * (1.0 - 1e-9) > reach2;
  const PoseTransform mount(laser_in_base);
  for (std::size_t i = 0, n = all_beyond ? 0 : scratch_.size(); i < n; ++i) {
    const Vec2& pl = scratch_[i];
    if (!(pl.squaredNorm() <= reach2)) continue;
    const Vec2 p = mount.apply(pl);
    if (p.x() >= x_lo && p.x() <= x_hi && std::abs(p.y()) <= y_hi) {
      obstacle_ahead_ = true;
      break;
    }
  }
  // Placed in odom at the next odometry, with the pose at the scan's own stamp (the points' buffer
  // handed over, the old one taken back for the next scan).
  obstacles_.addScan(scan.stamp, std::move(scratch_), scan.angle_min, scan.angle_max,
                     scan.angle_increment, laser_in_base);
  return Reject::kNone;
}

TrackerStep TrackerCore::onTimer(double now) {
  TrackerStep s;
  s.stamp = now;
  s.mode = mode_;
  if (!have_odom_) return s;  // nothing is sent before the first odometry
  const double age = now - last_odom_stamp_;
  const bool stale = age > params_.odom_timeout || age < -params_.odom_timeout;
  if (!stale) return s;
  if (mode_ == TrackerMode::kTracking) mode_ = TrackerMode::kStopping;
  s.mode = mode_;
  s.fault = "stale_odometry";
  s.publish = true;
  const double dt = std::clamp(now - last_cmd_stamp_, 0.0, 0.5);
  last_cmd_stamp_ = now;
  last_cmd_ = s.command = decelerate(dt);
  return s;
}

}  // namespace pioneer_tracking
