#include "pioneer_tracking/sim/profile.hpp"

#include <cmath>

namespace pioneer_tracking {

ProfileParams ProfileParams::ideal() { return ProfileParams{}; }

ProfileParams ProfileParams::lab() {
  ProfileParams p;
  p.position_noise = 0.002;
  p.heading_noise = 0.0;
  p.velocity_noise = 0.01;
  p.angular_velocity_noise = 0.01;
  p.latency_samples = 1;
  p.default_plant = "laser";
  return p;
}

ProfileParams ProfileParams::labJitter() {
  ProfileParams p = lab();
  p.latency_jitter = 0.02;
  return p;
}

ProfileParams ProfileParams::driver() {
  ProfileParams p = lab();
  p.latency_samples = 3;
  p.default_plant = "nominal";  // θ is not used by the driver dynamics
  p.dynamics = PlantDynamics::kDriver;
  // As measured behind RosAria on AMRISim (docs/integration.md): VEL in whole mm/s, RVEL in whole
  // degrees per second; the twist's u in 0.5 mm/s (the mean of two wheel speeds in whole mm/s),
  // its ω in whole degrees per second, positions in ≈ 0.5 mm steps, the heading on no coarse grid.
  p.command_step_u = 0.001;
  p.command_step_omega = M_PI / 180.0;
  p.odom_step_position = 0.0005;
  p.odom_step_heading = 0.0;
  p.odom_step_velocity = 0.0005;
  p.odom_step_omega = M_PI / 180.0;
  return p;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}

std::vector<std::string> ProfileParams::names() { return {"ideal", "lab", "lab_jitter", "driver"}; }

ProfileParams ProfileParams::named(const std::string& name) {
  if (name == "ideal") return ideal();
  if (name == "lab") return lab();
  if (name == "lab_jitter") return labJitter();
  if (name == "driver") return driver();
  throw InvalidParameter(
      {{"profile", "'" + name + "'", "one of " + joinNames(names()), "unknown profile"}});
}

const ParamTable<ProfileParams>& ProfileParams::params() {
  using P = ProfileParams;
  static const ParamTable<P> table = {
      makeParam("position_noise", &P::position_noise, Range::closed(0.0, 1.0), "m",
                "standard deviation of the measured x and y of the controlled point"),
      makeParam("heading_noise", &P::heading_noise, Range::closed(0.0, 1.0), "rad",
                "standard deviation of the measured heading"),
      makeParam("velocity_noise", &P::velocity_noise, Range::closed(0.0, 1.0), "m/s",
                "standard deviation of the measured linear velocity"),
      makeParam("angular_velocity_noise", &P::angular_velocity_noise, Range::closed(0.0, 1.0),
                "rad/s", "standard deviation of the measured angular velocity"),
      makeParam("latency_samples", &P::latency_samples, Range::closed(0, 50), "samples",
                "actuation latency: a command computed at k acts from k + latency_samples"),
      makeParam("latency_jitter", &P::latency_jitter, Range::closed(0.0, 1.0), "s",
                "each command's latency varies uniformly by +- this (in order)"),
      makeEnumParam("dynamics", &P::dynamics, {"theta", "driver"},
                    "the plant: theta = eq. (1) with the plant's theta; driver = the velocity "
                    "follows the set-point ramped at the driver_* limits (theta unused)"),
      makeParam("driver_accel", &P::driver_accel, Range::positive(), "m/s^2",
                "driver: the firmware's ramp of u while speeding up"),
      makeParam("driver_decel", &P::driver_decel, Range::positive(), "m/s^2",
                "driver: the ramp of u while slowing down"),
      makeParam("driver_rot_accel", &P::driver_rot_accel, Range::positive(), "rad/s^2",
                "driver: the ramp of omega while speeding up"),
      makeParam("driver_rot_decel", &P::driver_rot_decel, Range::positive(), "rad/s^2",
                "driver: the ramp of omega while slowing down"),
      makeParam("command_step_u", &P::command_step_u, Range::closed(0.0, 1.0), "m/s",
                "commands reach the robot rounded to this (driver: 1 mm/s); 0: exactly"),
      makeParam("command_step_omega", &P::command_step_omega, Range::closed(0.0, 1.0), "rad/s",
                "the same for omega (driver: 1 deg/s)"),
      makeParam("odom_step_position", &P::odom_step_position, Range::closed(0.0, 1.0), "m",
                "odometry reports base_link's x, y rounded to this (driver: 0.5 mm); 0: exactly"),
      makeParam("odom_step_heading", &P::odom_step_heading, Range::closed(0.0, 1.0), "rad",
                "the same for the heading (driver: 0, no coarse grid)"),
      makeParam("odom_step_velocity", &P::odom_step_velocity, Range::closed(0.0, 1.0), "m/s",
                "the same for u (driver: 0.5 mm/s)"),
      makeParam("odom_step_omega", &P::odom_step_omega, Range::closed(0.0, 1.0), "rad/s",
                "the same for omega (driver: 1 deg/s)"),
  };
  return table;
}

ParamErrors ProfileParams::validate() const { return validateTable(*this, params()); }

bool ProfileParams::isIdeal() const {
  return position_noise == 0.0 && heading_noise == 0.0 && velocity_noise == 0.0 &&
         angular_velocity_noise == 0.0 && latency_samples == 0 && latency_jitter == 0.0 &&
         dynamics == PlantDynamics::kTheta && command_step_u == 0.0 && command_step_omega == 0.0 &&
         odom_step_position == 0.0 && odom_step_heading == 0.0 && odom_step_velocity == 0.0 &&
         odom_step_omega == 0.0;
}

NoiseSource::NoiseSource(std::uint64_t seed) : gen_(seed) {}

double NoiseSource::uniform() {
  // 53 random bits -> [0, 1) exactly representable, then to (-1, 1).
  const double u01 = static_cast<double>(gen_() >> 11) * (1.0 / 9007199254740992.0);
  return 2.0 * u01 - 1.0;
}

double NoiseSource::normal() {
  if (have_spare_) {
    have_spare_ = false;
    return spare_;
  }
  double u, v, s;
  do {
    u = uniform();
    v = uniform();
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double f = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * f;
  have_spare_ = true;
  return u * f;
}

}  // namespace pioneer_tracking
