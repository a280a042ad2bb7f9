#include "pioneer_tracking/sim/sim_robot.hpp"

#include <algorithm>
#include <cmath>

namespace pioneer_tracking {

const ParamTable<SimRobotParams>& SimRobotParams::params() {
  using P = SimRobotParams;
  static const ParamTable<P> table = {
      makeParam("watchdog_timeout", &P::watchdog_timeout, Range::openClosed(0.0, 60.0), "s",
                "the robot is commanded zero this long after the last cmd_vel (RosAria: 0.6 s)"),
      makeParam(
          "accel_limits", &P::accel_limits, Range{}, "",
          "limit the set-point's rate of change (off: the identified model has the response)"),
      makeParam("trans_accel", &P::trans_accel, Range::positive(), "m/s^2",
                "set-point acceleration limit (RosAria trans_accel)"),
      makeParam("trans_decel", &P::trans_decel, Range::positive(), "m/s^2",
                "set-point deceleration limit (RosAria trans_decel)"),
      makeParam("rot_accel", &P::rot_accel, Range::positive(), "rad/s^2",
                "angular set-point acceleration limit (RosAria rot_accel)"),
      makeParam("rot_decel", &P::rot_decel, Range::positive(), "rad/s^2",
                "angular set-point deceleration limit (RosAria rot_decel)"),
      makeParam("odom_scale_error", &P::odom_scale_error, Range::closed(-0.5, 0.5), "",
                "odometry distance = true distance x (1 + this)"),
      makeParam("odom_heading_drift", &P::odom_heading_drift, Range::closed(-1.0, 1.0), "rad/m",
                "heading error the odometry accumulates per metre travelled"),
      makeParam("fault_speed", &P::fault_speed, Range::closed(0.0, 10.0), "m/s",
                "closing speed above which a contact counts as the robot's fault"),
      makeParam("substeps", &P::substeps, Range::closed(1, 1000), "",
                "RK4 sub-steps per step; the footprint is checked for contact at each"),
  };
  return table;
}

ParamErrors SimRobotParams::validate() const { return validateTable(*this, params()); }

SimRobot::SimRobot(std::string name, const ModelParams& model, const SimRobotParams& params,
                   const RobotGeometry& geometry, const Pose2& initial)
    : name_(std::move(name)), model_(model), params_(params), geometry_(geometry) {
  throwIfInvalid(params_.validate());
  reset(initial);
}

void SimRobot::reset(const Pose2& pose) {
  const Vec2 cp = controlledPointFromAxle(pose.position(), pose.yaw, model_.params().a);
  state_ = State{cp.x(), cp.y(), pose.yaw, 0.0, 0.0};
  odom_ = pose;
  commanded_ = setpoint_ = Command{};
  last_command_time_ = -1e300;
  in_contact_ = false;
}

void SimRobot::resetState(const State& s) {
  const Vec2 axle = axleFromControlledPoint(s, model_.params().a);
  reset(Pose2{axle.x(), axle.y(), s.psi});
  state_ = s;
}

void SimRobot::setTheta(const Theta& theta) {
  model_ = DynamicModel(ModelParams{theta, model_.params().a});
}

Pose2 SimRobot::truePose() const {
  const Vec2 axle = axleFromControlledPoint(state_, model_.params().a);
  return {axle.x(), axle.y(), state_.psi};
}

bool SimRobot::command(const Command& c, double t) {
  if (!c.isFinite()) {
    ++rejected_;
    return false;
  }
  commanded_ = c;
  last_command_time_ = t;
  return true;
}

bool SimRobot::watchdogTripped(double t) const {
  return t - last_command_time_ > params_.watchdog_timeout + 1e-9;
}

namespace {
double slew(double current, double target, double accel, double decel, double h) {
  // Accelerating means moving away from zero; decelerating toward it.
  const bool speeding_up = std::abs(target) > std::abs(current) && target * current >= 0.0;
  const double limit = (speeding_up ? accel : decel) * h;
  return current + std::clamp(target - current, -limit, limit);
}

// The driver model over h: the velocities ramp toward the set-point at the loop's limits; the
// controlled point moves with the mean velocities over h at the mid heading (eq. 1's kinematic
// rows, second order in h).
State driverStep(const State& s, const Command& sp, const DriverLoop& loop, double a, double h) {
  State n = s;
  n.u = slew(s.u, sp.u, loop.accel, loop.decel, h);
  n.omega = slew(s.omega, sp.omega, loop.rot_accel, loop.rot_decel, h);
  const double u = 0.5 * (s.u + n.u), w = 0.5 * (s.omega + n.omega);
  const double mid = s.psi + 0.5 * w * h;
  n.x = s.x + h * (u * std::cos(mid) - a * w * std::sin(mid));
  n.y = s.y + h * (u * std::sin(mid) + a * w * std::cos(mid));
  n.psi = s.psi + w * h;
  return n;
}
}  // namespace

void SimRobot::step(double t, double dt, const std::vector<Shape>& shapes,
                    const std::vector<std::string>& names, std::vector<Collision>& collisions) {
  const Command target = watchdogTripped(t) ? Command{} : commanded_;
  const int n = std::max(1, params_.substeps);
  const double h = dt / n;
  bool contact_this_step = false;
  // The footprint only when there is something to hit, and each sub-step's end pose is the next
  // one's start: transformed once (it was 2 of every 3 sin/cos of a run without obstacles).
  const bool anything = !shapes.empty();
  Shape fp_next;
  bool have_fp = false;
  for (int i = 0; i < n; ++i) {
    if (params_.accel_limits) {
      setpoint_.u = slew(setpoint_.u, target.u, params_.trans_accel, params_.trans_decel, h);
      setpoint_.omega =
          slew(setpoint_.omega, target.omega, params_.rot_accel, params_.rot_decel, h);
    } else {
      setpoint_ = target;
    }
    const State before = state_;
    const Pose2 pose_before = truePose();
    Shape fp_before, fp;
    if (anything) fp_before = have_fp ? std::move(fp_next) : footprintNow();
    state_ = driver_ ? driverStep(state_, setpoint_, *driver_, model_.params().a, h)
                     : model_.rk4Step(state_, setpoint_, h, 1);
    const Pose2 pose_after = truePose();
    if (anything) fp = footprintNow();
    if (contacts(t + (i + 1) * h, before, pose_before, fp_before, fp, shapes, names, collisions,
                 contact_this_step)) {
      // The bumper: back to the last free pose, stopped.
      state_ = before;
      state_.u = state_.omega = 0.0;
      setpoint_ = Command{};
      break;
    }
    advanceOdometry(before, pose_before, pose_after);
    if (anything) {
      fp_next = std::move(fp);
      have_fp = true;
    }
  }
  if (!contact_this_step) in_contact_ = false;
}

bool SimRobot::contacts(double t_contact, const State& before, const Pose2& pose_before,
                        const Shape& fp_before, const Shape& fp, const std::vector<Shape>& shapes,
                        const std::vector<std::string>& names, std::vector<Collision>& collisions,
                        bool& contact) {
  bool blocked = false;
  for (size_t j = 0; j < shapes.size(); ++j) {
    if (!overlaps(fp, shapes[j])) continue;
    // Where and how fast the robot meets it: the obstacle's point closest to the axle centre,
    // and the velocity of the robot's body there (before the stop), toward that point.
    const Vec2 axle = pose_before.position();
    const Vec2 c = closestPoint(shapes[j], axle);
    Vec2 nrm = c - axle;
    const double dist = nrm.norm();
    nrm = dist > 1e-9 ? Vec2(nrm / dist) : Vec2(std::cos(before.psi), std::sin(before.psi));
    const Vec2 r = c - axle;
    const Vec2 v_body = before.u * Vec2(std::cos(before.psi), std::sin(before.psi)) +
                        before.omega * Vec2(-r.y(), r.x());
    const double closing = v_body.dot(nrm);
    // An obstacle that moved onto a robot standing or driving away does not block it, but the
    // contact is still recorded (not the robot's fault).
    const bool came_onto_us = overlaps(fp_before, shapes[j]);
    const bool blocking = !(came_onto_us && closing <= params_.fault_speed);
    contact = true;
    if (!in_contact_) {
      Collision col;
      col.time = t_contact;
      col.position = c;
      col.robot = name_;
      col.obstacle = j < names.size() ? names[j] : "obstacle";
      col.closing_speed = closing;
      col.robot_at_fault = closing > params_.fault_speed;
      collisions.push_back(col);
      in_contact_ = true;
    }
    blocked = blocked || blocking;
  }
  return blocked;
}

void SimRobot::advanceOdometry(const State& before, const Pose2& pose_before,
                               const Pose2& pose_after) {
  // Odometry integrates the true increment with its errors.
  const Vec2 dp = pose_after.position() - pose_before.position();
  const double heading = std::cos(before.psi) * dp.x() + std::sin(before.psi) * dp.y();
  const double ds = std::copysign(dp.norm(), heading) * (1.0 + params_.odom_scale_error);
  const double dyaw =
      (pose_after.yaw - pose_before.yaw) + params_.odom_heading_drift * std::abs(ds);
  const double mid = odom_.yaw + 0.5 * dyaw;
  odom_.x += ds * std::cos(mid);
  odom_.y += ds * std::sin(mid);
  odom_.yaw += dyaw;
}

}  // namespace pioneer_tracking
