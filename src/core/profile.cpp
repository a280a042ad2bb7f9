#include "pioneer_tracking/core/profile.hpp"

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

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}

std::vector<std::string> ProfileParams::names() { return {"ideal", "lab", "lab_jitter"}; }

ProfileParams ProfileParams::named(const std::string& name) {
  if (name == "ideal") return ideal();
  if (name == "lab") return lab();
  if (name == "lab_jitter") return labJitter();
  throw InvalidParameter(
      {{"profile", "'" + name + "'", "one of ideal, lab, lab_jitter", "unknown profile"}});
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
  };
  return table;
}

ParamErrors ProfileParams::validate() const { return validateTable(*this, params()); }

bool ProfileParams::isIdeal() const {
  return position_noise == 0.0 && heading_noise == 0.0 && velocity_noise == 0.0 &&
         angular_velocity_noise == 0.0 && latency_samples == 0 && latency_jitter == 0.0;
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
