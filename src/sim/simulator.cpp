#include "pioneer_tracking/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pioneer_tracking {

const ParamTable<SimulatorParams>& SimulatorParams::params() {
  static const ParamTable<SimulatorParams> table = {
      makeParam("period", &SimulatorParams::period, Range::openClosed(0.0, 1.0), "s",
                "sim time per step: the robot's odometry cycle"),
  };
  return table;
}

ParamErrors SimulatorParams::validate() const { return validateTable(*this, params()); }

namespace {
// Independent streams from one seed (SplitMix64 finaliser of seed + constant).
std::uint64_t deriveSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}
}  // namespace

Simulator::Simulator(World world, const SimulatorParams& params, const ProfileParams& profile,
                     std::uint64_t seed)
    : world_(std::move(world)),
      params_(params),
      profile_(profile),
      seed_(seed),
      odom_noise_(seed),
      laser_noise_(deriveSeed(seed, 1)),
      latency_noise_(deriveSeed(seed, 2)) {
  throwIfInvalid(params_.validate());
  throwIfInvalid(profile_.validate());
  initial_world_ = world_;
}

std::size_t Simulator::addRobot(const std::string& name, const ModelParams& model,
                                const SimRobotParams& params, const RobotGeometry& geometry,
                                const LaserParams& laser, const State& initial) {
  const Vec2 axle = axleFromControlledPoint(initial, model.a);
  Entry e{std::make_unique<SimRobot>(name, model, params, geometry,
                                     Pose2{axle.x(), axle.y(), initial.psi}),
          LaserModel(laser),
          initial,
          {},
          model.theta};
  e.robot->resetState(initial);
  if (profile_.dynamics == PlantDynamics::kDriver) {
    e.robot->setDriverLoop(DriverLoop{profile_.driver_accel, profile_.driver_decel,
                                      profile_.driver_rot_accel, profile_.driver_rot_decel});
  }
  robots_.push_back(std::move(e));
  return robots_.size() - 1;
}

int Simulator::findRobot(const std::string& name) const {
  for (size_t i = 0; i < robots_.size(); ++i) {
    if (robots_[i].robot->name() == name) return static_cast<int>(i);
  }
  return -1;
}

bool Simulator::command(std::size_t i, const Command& c) {
  Entry& e = robots_.at(i);
  if (!c.isFinite()) return e.robot->command(c, time_);  // counted and ignored by the robot
  double due = time_ + profile_.latency_samples * params_.period;
  if (profile_.latency_jitter > 0.0) {
    due = std::max(time_, due + profile_.latency_jitter * latency_noise_.uniform());
    if (!e.queue.empty()) due = std::max(due, e.queue.back().first);  // in order
  }
  // The protocol's resolution (the Pioneer's VEL in mm/s, RVEL in degrees per second).
  const Command sent{quantise(c.u, profile_.command_step_u),
                     quantise(c.omega, profile_.command_step_omega)};
  e.queue.emplace_back(due, sent);
  return true;
}

double Simulator::clearanceOf(std::size_t i, std::vector<Shape>& scratch) const {
  shapesFor(i, scratch, nullptr);
  const Shape fp = robot(i).footprintNow();
  double c = std::numeric_limits<double>::infinity();
  for (const auto& sh : scratch) c = std::min(c, clearance(fp, sh));
  return c;
}

void Simulator::shapesFor(std::size_t i, std::vector<Shape>& shapes,
                          std::vector<std::string>* names) const {
  world_.shapesAt(time_, shapes);
  if (names) {
    names->clear();
    for (const auto& o : world_.obstacles) names->push_back(o.name);
  }
  for (size_t j = 0; j < robots_.size(); ++j) {
    if (j == i) continue;
    shapes.push_back(robots_[j].robot->footprintNow());
    if (names) names->push_back(robots_[j].robot->name());
  }
}

void Simulator::step() {
  const double eps = 1e-9 * params_.period;
  for (size_t i = 0; i < robots_.size(); ++i) {
    Entry& e = robots_[i];
    while (!e.queue.empty() && e.queue.front().first <= time_ + eps) {
      e.robot->command(e.queue.front().second, e.queue.front().first);
      e.queue.pop_front();
    }
  }
  // Every robot moves against the world and the others as they were at the step's start; a
  // command due inside the period (a jittering latency) switches the set-point there.
  for (size_t i = 0; i < robots_.size(); ++i) {
    shapesFor(i, scratch_shapes_, &scratch_names_);
    Entry& e = robots_[i];
    double t = time_;
    const double t_end = time_ + params_.period;
    while (!e.queue.empty() && e.queue.front().first < t_end - eps) {
      const double at = e.queue.front().first;
      if (at > t + eps) {
        e.robot->step(t, at - t, scratch_shapes_, scratch_names_, collisions_);
        t = at;
      }
      e.robot->command(e.queue.front().second, at);
      e.queue.pop_front();
    }
    e.robot->step(t, t_end - t, scratch_shapes_, scratch_names_, collisions_);
  }
  time_ += params_.period;
}

Measurement Simulator::measure(std::size_t i) {
  const SimRobot& r = *robots_.at(i).robot;
  Measurement m;
  m.time = time_;
  m.truth = r.trueState();
  m.true_base = r.truePose();
  m.measured = m.truth;
  m.measured.x += odom_noise_.normal(profile_.position_noise);
  m.measured.y += odom_noise_.normal(profile_.position_noise);
  m.measured.psi += odom_noise_.normal(profile_.heading_noise);
  m.measured.u += odom_noise_.normal(profile_.velocity_noise);
  m.measured.omega += odom_noise_.normal(profile_.angular_velocity_noise);
  // The odometry's base_link pose carries the same noise as the controlled point.
  const Pose2 odom = r.odomPose();
  const double a = r.model().params().a;
  const Vec2 cp_odom = controlledPointFromAxle(odom.position(), odom.yaw, a) +
                       Vec2(m.measured.x - m.truth.x, m.measured.y - m.truth.y);
  const double yaw = odom.yaw + (m.measured.psi - m.truth.psi);
  const Vec2 base = cp_odom - a * Vec2(std::cos(yaw), std::sin(yaw));
  m.odom_base = Pose2{base.x(), base.y(), yaw};
  quantiseOdometry(m, a);
  return m;
}

void Simulator::quantiseOdometry(Measurement& m, double a) const {
  const ProfileParams& p = profile_;
  if (p.odom_step_position > 0.0 || p.odom_step_heading > 0.0) {
    // The robot reports its base_link pose; the controlled point follows from the rounded pose.
    auto round = [&](Pose2 pose) {
      return Pose2{quantise(pose.x, p.odom_step_position), quantise(pose.y, p.odom_step_position),
                   quantise(pose.yaw, p.odom_step_heading)};
    };
    const Vec2 axle = axleFromControlledPoint(m.measured, a);
    const Pose2 base = round(Pose2{axle.x(), axle.y(), m.measured.psi});
    const Vec2 cp = controlledPointFromAxle(base.position(), base.yaw, a);
    m.measured.x = cp.x();
    m.measured.y = cp.y();
    m.measured.psi = base.yaw;
    m.odom_base = round(m.odom_base);
  }
  m.measured.u = quantise(m.measured.u, p.odom_step_velocity);
  m.measured.omega = quantise(m.measured.omega, p.odom_step_omega);
}

void Simulator::scanExact(std::size_t i, std::vector<double>& ranges) const {
  std::vector<Shape> shapes;
  shapesFor(i, shapes, nullptr);
  const Entry& e = robots_.at(i);
  e.laser.castExact(e.robot->laserPose(), shapes, ranges);
}

void Simulator::scan(std::size_t i, std::vector<double>& ranges) {
  shapesFor(i, scratch_shapes_, nullptr);
  Entry& e = robots_.at(i);
  e.laser.scan(e.robot->laserPose(), scratch_shapes_, laser_noise_, ranges);
}

void Simulator::reset() {
  world_ = initial_world_;
  time_ = 0.0;
  collisions_.clear();
  odom_noise_ = NoiseSource(seed_);
  laser_noise_ = NoiseSource(deriveSeed(seed_, 1));
  latency_noise_ = NoiseSource(deriveSeed(seed_, 2));
  for (auto& e : robots_) {
    e.queue.clear();
    e.robot->setTheta(e.initial_theta);
    e.robot->resetState(e.initial);
  }
}

bool Simulator::setRobotTheta(std::size_t i, const Theta& theta) {
  if (i >= robots_.size()) return false;
  robots_[i].robot->setTheta(theta);
  return true;
}

bool Simulator::setRobotPose(std::size_t i, const Pose2& base_pose) {
  if (i >= robots_.size()) return false;
  robots_[i].queue.clear();
  robots_[i].robot->reset(base_pose);
  return true;
}

bool Simulator::setObstaclePose(const std::string& name, const Pose2& pose) {
  for (auto& o : world_.obstacles) {
    if (o.name != name) continue;
    if (o.moving) {
      const Vec2 off = pose.position() - o.path.at(time_).position();
      o.path.center += off;
      for (auto& p : o.path.points) p += off;
    } else {
      Vec2 anchor;
      double r;
      o.shape.boundingCircle(anchor, r);
      if (o.shape.kind == Shape::Kind::kCircle) anchor = o.shape.center;
      // Move the shape so its anchor lands on the pose, rotated by yaw about the anchor.
      Shape local = o.shape.transformed(Pose2{-anchor.x(), -anchor.y(), 0.0});
      o.shape = local.transformed(pose);
    }
    return true;
  }
  return false;
}

}  // namespace pioneer_tracking
