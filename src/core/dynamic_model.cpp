#include "pioneer_tracking/core/dynamic_model.hpp"

#include <cmath>

namespace pioneer_tracking {

Theta Theta::nominal() { return Theta{}; }

Theta Theta::laser() { return Theta{0.2604, 0.2509, -0.0005, 0.9965, 0.0026, 1.0768}; }

Theta Theta::loaded() { return Theta{0.5338, 0.2168, -0.0134, 0.9560, -0.0843, 1.0590}; }

std::vector<std::string> Theta::names() { return {"nominal", "laser", "loaded"}; }

Theta Theta::named(const std::string& name) {
  if (name == "nominal") return nominal();
  if (name == "laser") return laser();
  if (name == "loaded") return loaded();
  throw InvalidParameter(
      {{"theta_set", "'" + name + "'", "one of nominal, laser, loaded", "unknown set"}});
}

const ParamTable<Theta>& Theta::params() {
  static const ParamTable<Theta> table = {
      makeParam("theta1", &Theta::theta1, Range::positive(), "s",
                "theta1 of eq. (1): inertia of the linear velocity loop"),
      makeParam("theta2", &Theta::theta2, Range::positive(), "s",
                "theta2 of eq. (1): inertia of the angular velocity loop"),
      makeParam("theta3", &Theta::theta3, Range::finite(), "s*m/rad^2",
                "theta3 of eq. (1): centripetal term omega^2 in the u row"),
      makeParam("theta4", &Theta::theta4, Range::finite(), "", "theta4 of eq. (1): damping of u"),
      makeParam("theta5", &Theta::theta5, Range::finite(), "s/m",
                "theta5 of eq. (1): coupling u*omega in the omega row"),
      makeParam("theta6", &Theta::theta6, Range::finite(), "",
                "theta6 of eq. (1): damping of omega"),
  };
  return table;
}

ParamErrors Theta::validate() const { return validateTable(*this, params()); }

const ParamTable<ModelParams>& ModelParams::params() {
  static const ParamTable<ModelParams> table = [] {
    ParamTable<ModelParams> t = {
        makeParam("a", &ModelParams::a, Range::openClosed(0.0, 1.0), "m",
                  "distance of the controlled point ahead of the wheel-axle centre"),
    };
    for (auto& s : nestParams(Theta::params(), "", &ModelParams::theta)) t.push_back(s);
    return t;
  }();
  return table;
}

ParamErrors ModelParams::validate() const { return validateTable(*this, params()); }

DynamicModel::DynamicModel(const ModelParams& params) : params_(params) {
  throwIfInvalid(params_.validate());
}

State DynamicModel::derivative(const State& s, const Command& cmd, const Disturbance& d) const {
  const Theta& th = params_.theta;
  const double a = params_.a;
  const double c = std::cos(s.psi);
  const double sn = std::sin(s.psi);
  State r;
  r.x = s.u * c - a * s.omega * sn + d.dx;
  r.y = s.u * sn + a * s.omega * c + d.dy;
  r.psi = s.omega;
  r.u = (th.theta3 / th.theta1) * s.omega * s.omega - (th.theta4 / th.theta1) * s.u +
        cmd.u / th.theta1 + d.du;
  r.omega = -(th.theta5 / th.theta2) * s.u * s.omega - (th.theta6 / th.theta2) * s.omega +
            cmd.omega / th.theta2 + d.domega;
  return r;
}

namespace {
State axpy(const State& s, double h, const State& r) {
  return {s.x + h * r.x, s.y + h * r.y, s.psi + h * r.psi, s.u + h * r.u, s.omega + h * r.omega};
}
}  // namespace

State DynamicModel::eulerStep(const State& s, const Command& cmd, double dt,
                              const Disturbance& d) const {
  return axpy(s, dt, derivative(s, cmd, d));
}

State DynamicModel::rk4Step(const State& s, const Command& cmd, double dt, int substeps,
                            const Disturbance& d) const {
  const int n = substeps < 1 ? 1 : substeps;
  const double h = dt / n;
  State x = s;
  for (int i = 0; i < n; ++i) {
    const State k1 = derivative(x, cmd, d);
    const State k2 = derivative(axpy(x, 0.5 * h, k1), cmd, d);
    const State k3 = derivative(axpy(x, 0.5 * h, k2), cmd, d);
    const State k4 = derivative(axpy(x, h, k3), cmd, d);
    x.x += h / 6.0 * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x);
    x.y += h / 6.0 * (k1.y + 2.0 * k2.y + 2.0 * k3.y + k4.y);
    x.psi += h / 6.0 * (k1.psi + 2.0 * k2.psi + 2.0 * k3.psi + k4.psi);
    x.u += h / 6.0 * (k1.u + 2.0 * k2.u + 2.0 * k3.u + k4.u);
    x.omega += h / 6.0 * (k1.omega + 2.0 * k2.omega + 2.0 * k3.omega + k4.omega);
  }
  return x;
}

}  // namespace pioneer_tracking
