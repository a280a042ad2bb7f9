// Nonlinear MPC on eq. (1) with Ipopt (nmpc.hpp). The only file of the core that sees Ipopt.
#include "pioneer_tracking/core/nmpc.hpp"

// Ipopt 3.11's headers want to be told that <cstddef> exists (its pkg-config adds the define; the
// core's ROS-free scan compiles this file without it).
#ifndef HAVE_CSTDDEF
#define HAVE_CSTDDEF
#endif
#include <time.h>
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <mutex>

namespace pioneer_tracking {

namespace {

using Ipopt::Index;
using Ipopt::Number;

double threadCpuTime() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

// A dual number v + d ε (ε² = 0): forward-mode differentiation of the exact gradient below gives
// the exact Hessian, one column per seeded input.
struct Dual {
  double v = 0.0, d = 0.0;
  Dual() = default;
  Dual(double x) : v(x) {}  // NOLINT: a constant
  Dual(double x, double dx) : v(x), d(dx) {}
  Dual& operator+=(const Dual& o) {
    v += o.v;
    d += o.d;
    return *this;
  }
  Dual& operator-=(const Dual& o) {
    v -= o.v;
    d -= o.d;
    return *this;
  }
  Dual& operator*=(const Dual& o) {
    d = d * o.v + v * o.d;
    v *= o.v;
    return *this;
  }
  Dual& operator/=(const Dual& o) {
    d = (d * o.v - v * o.d) / (o.v * o.v);
    v /= o.v;
    return *this;
  }
};
inline Dual operator+(Dual a, const Dual& b) { return a += b; }
inline Dual operator-(Dual a, const Dual& b) { return a -= b; }
inline Dual operator*(Dual a, const Dual& b) { return a *= b; }
inline Dual operator/(Dual a, const Dual& b) { return a /= b; }
inline Dual operator-(const Dual& a) { return Dual(-a.v, -a.d); }
inline Dual sin(const Dual& a) { return Dual(std::sin(a.v), std::cos(a.v) * a.d); }
inline Dual cos(const Dual& a) { return Dual(std::cos(a.v), -std::sin(a.v) * a.d); }
inline bool operator==(const Dual& a, const Dual& b) { return a.v == b.v && a.d == b.d; }
inline bool operator!=(const Dual& a, const Dual& b) { return !(a == b); }

}  // namespace pioneer_tracking

namespace Eigen {
template <>
struct NumTraits<pioneer_tracking::Dual> : NumTraits<double> {
  typedef pioneer_tracking::Dual Real;
  typedef pioneer_tracking::Dual NonInteger;
  typedef pioneer_tracking::Dual Literal;
  typedef pioneer_tracking::Dual Nested;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2,
    AddCost = 2,
    MulCost = 4
  };
};
}  // namespace Eigen

namespace pioneer_tracking {
namespace {

using std::cos;
using std::sin;

// Eq. (1) (the same right-hand side as DynamicModel::derivative, δ = 0) on (x, y, ψ, u, ω), its
// Jacobian in the state and (constant) in the input; T = double, or Dual for the Hessian.
template <class T>
struct Model {
  using V5 = Eigen::Matrix<T, 5, 1>;
  using V2 = Eigen::Matrix<T, 2, 1>;
  using M55 = Eigen::Matrix<T, 5, 5>;
  using M52 = Eigen::Matrix<T, 5, 2>;
  Theta th;
  double a = 0.2;
  V5 f(const V5& s, const V2& c) const {
    const T cs = cos(s(2)), sn = sin(s(2));
    V5 r;
    r(0) = s(3) * cs - T(a) * s(4) * sn;
    r(1) = s(3) * sn + T(a) * s(4) * cs;
    r(2) = s(4);
    r(3) = T(th.theta3 / th.theta1) * s(4) * s(4) - T(th.theta4 / th.theta1) * s(3) +
           c(0) / T(th.theta1);
    r(4) = -T(th.theta5 / th.theta2) * s(3) * s(4) - T(th.theta6 / th.theta2) * s(4) +
           c(1) / T(th.theta2);
    return r;
  }
  M55 fx(const V5& s) const {
    const T cs = cos(s(2)), sn = sin(s(2));
    M55 J = M55::Constant(T(0.0));
    J(0, 2) = -s(3) * sn - T(a) * s(4) * cs;
    J(0, 3) = cs;
    J(0, 4) = -T(a) * sn;
    J(1, 2) = s(3) * cs - T(a) * s(4) * sn;
    J(1, 3) = sn;
    J(1, 4) = T(a) * cs;
    J(2, 4) = T(1.0);
    J(3, 3) = T(-th.theta4 / th.theta1);
    J(3, 4) = T(2.0 * th.theta3 / th.theta1) * s(4);
    J(4, 3) = -T(th.theta5 / th.theta2) * s(4);
    J(4, 4) = -T(th.theta5 / th.theta2) * s(3) - T(th.theta6 / th.theta2);
    return J;
  }
  M52 fu() const {
    M52 B = M52::Constant(T(0.0));
    B(3, 0) = T(1.0 / th.theta1);
    B(4, 1) = T(1.0 / th.theta2);
    return B;
  }
  // One period: RK4 in `n` sub-steps (the arithmetic of DynamicModel::rk4Step), with the exact
  // Jacobians A = ∂x1/∂x0, B = ∂x1/∂c of that discrete map, stage by stage.
  void step(const V5& x0, const V2& c, double To, int n, V5& x1, M55& A, M52& B) const {
    const double hd = To / n;
    const T h(hd), h2(0.5 * hd), h6(hd / 6.0), two(2.0);
    const M52 Fu = fu();
    const M55 I = M55::Identity();
    V5 x = x0;
    A = I;
    B = M52::Constant(T(0.0));
    for (int i = 0; i < n; ++i) {
      const V5 k1 = f(x, c);
      const M55 K1x = fx(x);
      const M52 K1u = Fu;
      const V5 x2 = x + h2 * k1;
      const V5 k2 = f(x2, c);
      const M55 F2 = fx(x2);
      const M55 K2x = F2 * (I + h2 * K1x);
      const M52 K2u = F2 * (h2 * K1u) + Fu;
      const V5 x3 = x + h2 * k2;
      const V5 k3 = f(x3, c);
      const M55 F3 = fx(x3);
      const M55 K3x = F3 * (I + h2 * K2x);
      const M52 K3u = F3 * (h2 * K2u) + Fu;
      const V5 x4 = x + h * k3;
      const V5 k4 = f(x4, c);
      const M55 F4 = fx(x4);
      const M55 K4x = F4 * (I + h * K3x);
      const M52 K4u = F4 * (h * K3u) + Fu;
      x += h6 * (k1 + two * k2 + two * k3 + k4);
      const M55 Js = I + h6 * (K1x + two * K2x + two * K3x + K4x);
      const M52 Ju = h6 * (K1u + two * K2u + two * K3u + K4u);
      B = Js * B + Ju;  // the chain over the sub-steps
      A = Js * A;
    }
    x1 = x;
  }
};

// The problem's data (one solve).
struct Problem {
  Theta th;
  double a = 0.2, To = 0.1;
  int N = 15;
  Eigen::Matrix<double, 5, 1> x0 = Eigen::Matrix<double, 5, 1>::Zero();
  std::vector<Vec2> refs;    // r_1 … r_N
  Vec2 prev = Vec2::Zero();  // c_{−1}
  double rate_weight = 0.0, terminal_weight = 0.0;
};

// The gradient of the Lagrangian L = σ J + Σ_j (λ_{2j} u_{j+1} + λ_{2j+1} ω_{j+1}) in the inputs
// v (2N), by the adjoint recursion; J itself and the velocities g (2N) on the way. T = Dual
// differentiates it once more (the Hessian's columns).
template <class T>
void lagrangianGradient(const Problem& P, const T* v, double sigma, const double* lambda, T* grad,
                        T* J_out, T* g_out) {
  using Mo = Model<T>;
  Mo model;
  model.th = P.th;
  model.a = P.a;
  const std::size_t N = static_cast<std::size_t>(P.N);
  thread_local std::vector<typename Mo::V5> xs;
  thread_local std::vector<typename Mo::M55> As;
  thread_local std::vector<typename Mo::M52> Bs;
  xs.resize(N + 1);
  As.resize(N);
  Bs.resize(N);
  for (int i = 0; i < 5; ++i) xs[0](i) = T(P.x0(i));
  const T s(1.0 / (NmpcController::kLengthScale * NmpcController::kLengthScale));
  const T a2(P.a * P.a), rho(P.rate_weight), two(2.0);
  T J(0.0);
  typename Mo::V2 cp(T(P.prev.x()), T(P.prev.y()));
  for (std::size_t j = 0; j < N; ++j) {
    const typename Mo::V2 c(v[2 * j], v[2 * j + 1]);
    model.step(xs[j], c, P.To, NmpcController::kSubsteps, xs[j + 1], As[j], Bs[j]);
    const T w(j + 1 == N ? 1.0 + P.terminal_weight : 1.0);
    const T ex = xs[j + 1](0) - T(P.refs[j].x()), ey = xs[j + 1](1) - T(P.refs[j].y());
    const T du = c(0) - cp(0), dw = c(1) - cp(1);
    J += s * w * (ex * ex + ey * ey) + rho * s * (du * du + a2 * dw * dw);
    cp = c;
  }
  if (J_out) *J_out = J;
  if (g_out)
    for (std::size_t j = 1; j <= N; ++j) {
      g_out[2 * (j - 1)] = xs[j](3);
      g_out[2 * (j - 1) + 1] = xs[j](4);
    }
  if (!grad) return;
  const T sg(sigma);
  typename Mo::V5 lam = Mo::V5::Constant(T(0.0));
  for (std::size_t j = N; j >= 1; --j) {
    if (j < N) lam = As[j].transpose() * lam;
    const T w(j == N ? 1.0 + P.terminal_weight : 1.0);
    lam(0) += sg * two * s * w * (xs[j](0) - T(P.refs[j - 1].x()));
    lam(1) += sg * two * s * w * (xs[j](1) - T(P.refs[j - 1].y()));
    if (lambda) {
      lam(3) += T(lambda[2 * (j - 1)]);
      lam(4) += T(lambda[2 * (j - 1) + 1]);
    }
    const typename Mo::V2 g = Bs[j - 1].transpose() * lam;
    grad[2 * (j - 1)] = g(0);
    grad[2 * (j - 1) + 1] = g(1);
  }
  for (std::size_t j = 0; j < N; ++j) {
    const T cu = v[2 * j], cw = v[2 * j + 1];
    const T pu = j == 0 ? T(P.prev.x()) : v[2 * j - 2], pw = j == 0 ? T(P.prev.y()) : v[2 * j - 1];
    T du = cu - pu, dw = cw - pw;
    if (j + 1 < N) {
      du -= v[2 * j + 2] - cu;
      dw -= v[2 * j + 3] - cw;
    }
    grad[2 * j] += sg * two * rho * s * du;
    grad[2 * j + 1] += sg * two * rho * s * a2 * dw;
  }
}

// The single-shooting NLP: variables c_0 … c_{N−1} (uc, ωc interleaved), constraints u_j, ω_j.
class ShootingNlp : public Ipopt::TNLP {
 public:
  using V5 = Model<double>::V5;
  using M55 = Model<double>::M55;
  using M52 = Model<double>::M52;
  Problem P;
  double u_lo = 0.0, u_hi = 0.6, w_hi = 1.0;
  std::vector<double> guess;  // 2N
  // The result.
  std::vector<double> solution;
  double objective = 0.0;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = 2 * P.N;
    m = 2 * P.N;
    nnz_jac_g = 2 * P.N * (P.N + 1);  // row pair j (1..N) depends on inputs 0 … j−1 (2 each)
    nnz_h_lag = n * (n + 1) / 2;      // dense lower triangle
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; i += 2) {
      x_l[i] = u_lo;
      x_u[i] = u_hi;
      x_l[i + 1] = -w_hi;
      x_u[i + 1] = w_hi;
    }
    for (Index i = 0; i < m; i += 2) {
      g_l[i] = -u_hi;
      g_u[i] = u_hi;
      g_l[i + 1] = -w_hi;
      g_u[i + 1] = w_hi;
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool /*init_z*/, Number* /*z_L*/,
                          Number* /*z_U*/, Index /*m*/, bool /*init_lambda*/,
                          Number* /*lambda*/) override {
    if (init_x)
      for (Index i = 0; i < n; ++i) x[i] = guess[static_cast<std::size_t>(i)];
    return true;
  }
  bool eval_f(Index n, const Number* v, bool new_x, Number& obj) override {
    if (new_x || !have_) rollout(n, v);
    obj = f_;
    return std::isfinite(f_);
  }
  bool eval_grad_f(Index /*n*/, const Number* v, bool /*new_x*/, Number* grad) override {
    lagrangianGradient<double>(P, v, 1.0, nullptr, grad, nullptr, nullptr);
    return true;
  }
  bool eval_g(Index n, const Number* v, bool new_x, Index /*m*/, Number* g) override {
    if (new_x || !have_) rollout(n, v);
    for (int j = 1; j <= P.N; ++j) {
      g[2 * (j - 1)] = x_[static_cast<std::size_t>(j)](3);
      g[2 * (j - 1) + 1] = x_[static_cast<std::size_t>(j)](4);
    }
    return true;
  }
  bool eval_jac_g(Index n, const Number* v, bool new_x, Index /*m*/, Index /*nele*/, Index* iRow,
                  Index* jCol, Number* values) override {
    const int N = P.N;
    if (values == nullptr) {  // the structure, in the order the values are written below
      Index k = 0;
      for (int j = 1; j <= N; ++j)
        for (int r = 0; r < 2; ++r)
          for (int i = 0; i < j; ++i)
            for (int ch = 0; ch < 2; ++ch) {
              iRow[k] = 2 * (j - 1) + r;
              jCol[k] = 2 * i + ch;
              ++k;
            }
      return true;
    }
    if (new_x || !have_) rollout(n, v);
    // Forward sensitivities: S_i = ∂x_j/∂c_i, advanced by A_{j−1} as j grows.
    sens_.resize(static_cast<std::size_t>(N));
    Index k = 0;
    for (int j = 1; j <= N; ++j) {
      const std::size_t jm = static_cast<std::size_t>(j - 1);
      for (std::size_t i = 0; i < jm; ++i) sens_[i] = A_[jm] * sens_[i];
      sens_[jm] = B_[jm];
      for (int r = 0; r < 2; ++r)
        for (int i = 0; i < j; ++i)
          for (int ch = 0; ch < 2; ++ch)
            values[k++] = sens_[static_cast<std::size_t>(i)](3 + r, ch);
    }
    return true;
  }
  // The exact Hessian of σ J + λᵀ g: the gradient above differentiated once more in forward mode
  // (dual numbers), one input direction at a time; the dense lower triangle.
  bool eval_h(Index n, const Number* v, bool /*new_x*/, Number obj_factor, Index /*m*/,
              const Number* lambda, bool /*new_lambda*/, Index /*nele*/, Index* iRow, Index* jCol,
              Number* values) override {
    if (values == nullptr) {
      Index k = 0;
      for (Index r = 0; r < n; ++r)
        for (Index c = 0; c <= r; ++c) {
          iRow[k] = r;
          jCol[k] = c;
          ++k;
        }
      return true;
    }
    const std::size_t nu = static_cast<std::size_t>(n);
    H_.assign(nu * nu, 0.0);
    dv_.resize(nu);
    dg_.resize(nu);
    for (std::size_t i = 0; i < nu; ++i) {
      for (std::size_t q = 0; q < nu; ++q) dv_[q] = Dual(v[q], q == i ? 1.0 : 0.0);
      lagrangianGradient<Dual>(P, dv_.data(), obj_factor, lambda, dg_.data(), nullptr, nullptr);
      for (std::size_t r = 0; r < nu; ++r) H_[r * nu + i] = dg_[r].d;  // column i
    }
    Index k = 0;
    for (std::size_t r = 0; r < nu; ++r)
      for (std::size_t c = 0; c <= r; ++c) values[k++] = 0.5 * (H_[r * nu + c] + H_[c * nu + r]);
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn /*status*/, Index n, const Number* v,
                         const Number* /*z_L*/, const Number* /*z_U*/, Index /*m*/,
                         const Number* /*g*/, const Number* /*lambda*/, Number obj,
                         const Ipopt::IpoptData* /*ip_data*/,
                         Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) override {
    solution.assign(v, v + n);
    objective = obj;
  }
  void invalidate() { have_ = false; }

 private:
  void rollout(Index /*n*/, const Number* v) {
    const std::size_t N = static_cast<std::size_t>(P.N);
    Model<double> model;
    model.th = P.th;
    model.a = P.a;
    x_.resize(N + 1);
    A_.resize(N);
    B_.resize(N);
    x_[0] = P.x0;
    const double s = 1.0 / (NmpcController::kLengthScale * NmpcController::kLengthScale);
    const double a2 = P.a * P.a;
    double J = 0.0;
    Vec2 cp = P.prev;
    for (std::size_t j = 0; j < N; ++j) {
      const Vec2 c(v[2 * j], v[2 * j + 1]);
      model.step(x_[j], c, P.To, NmpcController::kSubsteps, x_[j + 1], A_[j], B_[j]);
      const double w = j + 1 == N ? 1.0 + P.terminal_weight : 1.0;
      const double ex = x_[j + 1](0) - P.refs[j].x(), ey = x_[j + 1](1) - P.refs[j].y();
      const Vec2 d = c - cp;
      J += s * w * (ex * ex + ey * ey) + P.rate_weight * s * (d(0) * d(0) + a2 * d(1) * d(1));
      cp = c;
    }
    f_ = J;
    have_ = true;
  }
  bool have_ = false;
  double f_ = 0.0;
  std::vector<V5> x_;
  std::vector<M55> A_;
  std::vector<M52> B_;
  std::vector<M52> sens_;
  std::vector<double> H_;
  std::vector<Dual> dv_, dg_;
};

std::mutex& solverMutex() {
  static std::mutex m;  // the sequential MUMPS keeps global state: one solve at a time
  return m;
}

ParamErrors checkNmpc(const ControllerParams& p) {
  ParamErrors e = p.validate();
  if (e.empty() && p.method != TrackingMethod::kNmpc)
    e.push_back({"method", toString(p.method), "nmpc",
                 "this controller runs the NMPC law (makeController() builds the right one)"});
  return e;
}

}  // namespace

struct NmpcController::Solver {
  Ipopt::SmartPtr<ShootingNlp> nlp = new ShootingNlp();
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  bool ok = false;
  void configure(const ControllerParams& p) {
    Ipopt::OptionsList& o = *app->Options();
    o.SetIntegerValue("print_level", 0);
    o.SetStringValue("sb", "yes");
    o.SetStringValue("hessian_approximation", "exact");
    o.SetIntegerValue("max_iter", p.nmpc_max_iterations);
    o.SetNumericValue("max_cpu_time", p.nmpc_time_budget > 0.0 ? p.nmpc_time_budget : 1e6);
    o.SetNumericValue("tol", 1e-6);
    // The monotone barrier from a small start: the solves are warm-started (measured: fewer
    // iterations and less time than the adaptive strategy or a larger start).
    o.SetStringValue("mu_strategy", "monotone");
    o.SetNumericValue("mu_init", 1e-3);
    // A warm start is close to the solution: do not push it far into the box's interior.
    o.SetNumericValue("bound_push", 1e-6);
    o.SetNumericValue("bound_frac", 1e-6);
  }
};

NmpcController::NmpcController(const ControllerParams& params)
    : params_(params), solver_(std::make_unique<Solver>()) {
  throwIfInvalid(checkNmpc(params));
  {
    std::lock_guard<std::mutex> lock(solverMutex());
    solver_->ok = solver_->app->Initialize() == Ipopt::Solve_Succeeded;
  }
  solver_->configure(params_);
}

NmpcController::~NmpcController() = default;

ParamErrors NmpcController::setParams(const ControllerParams& params) {
  ParamErrors e = checkNmpc(params);
  if (!e.empty()) return e;
  if (params.nmpc_horizon != params_.nmpc_horizon) plan_.clear();
  params_ = params;
  solver_->configure(params_);
  return e;
}

void NmpcController::reset() {
  sent_.clear();
  plan_.clear();
  info_ = NmpcSolveInfo{};
}

void NmpcController::sent(const Command& c) { replaceLastSent(sent_, c); }

ControllerOutput NmpcController::remember(ControllerOutput out) {
  rememberSent(sent_, out.command, params_.latency, params_.period);
  return out;
}

ControllerOutput NmpcController::step(const State& x, const Trajectory& traj, double t,
                                      const Vec2& offset) {
  const double L = params_.latency, To = params_.period;
  const int N = params_.nmpc_horizon;
  if (!x.isFinite() || !std::isfinite(t) || !offset.allFinite()) return remember({});
  // Beyond the trajectory's end the horizon sees the trajectory continued (second order, from its
  // velocity and acceleration there) while the law's own instant is still on it — as the
  // linear-algebra law's x_ref(k+2) — so that the preview does not brake for the end before the
  // end; once past it, the end at rest.
  const double te = traj.duration(), tl = t + L;
  const TrajectorySample end = traj.sample(te - 1e-9);
  std::vector<Vec2> refs(static_cast<std::size_t>(N));
  for (int j = 1; j <= N; ++j) {
    const double tj = tl + j * To, d = tj - te;
    Vec2& r = refs[static_cast<std::size_t>(j - 1)];
    r = (d > 0.0 && tl <= te + 1e-9 ? Vec2(traj.position(te) + end.v * d + 0.5 * end.a * d * d)
                                    : traj.position(tj)) +
        offset;
    if (!r.allFinite()) return remember({});
  }
  const State xp = predictAhead(params_.model, sent_, x, L, To);
  return remember(solve(xp, refs));
}

ControllerOutput NmpcController::step(const State& x, const ReferencePair& ref) {
  // The pair is the reference `latency` ahead already (TrackerCore takes it at latencyInUse()).
  if (!x.isFinite() || !ref.now.allFinite() || !ref.next.allFinite()) return remember({});
  const int N = params_.nmpc_horizon;
  const Vec2 r2 = ref.afterOrExtrapolated(), v = r2 - ref.next;
  std::vector<Vec2> refs(static_cast<std::size_t>(N));
  for (int j = 1; j <= N; ++j) refs[static_cast<std::size_t>(j - 1)] = ref.next + (j - 1) * v;
  const State xp = predictAhead(params_.model, sent_, x, params_.latency, params_.period);
  return remember(solve(xp, refs));
}

ControllerOutput NmpcController::solve(const State& xp, const std::vector<Vec2>& refs) {
  setUpProblem(xp, refs);
  const bool solved = runSolver();
  return outputOf(xp, refs, solved);
}

void NmpcController::setUpProblem(const State& xp, const std::vector<Vec2>& refs) {
  const ControllerParams& p = params_;
  const int N = p.nmpc_horizon;
  const double u_lo = uMin();
  ShootingNlp& nlp = *solver_->nlp;
  Problem& P = nlp.P;
  P.th = p.model.theta;
  P.a = p.model.a;
  P.To = p.period;
  P.N = N;
  P.x0 << xp.x, xp.y, xp.psi, xp.u, xp.omega;
  P.refs = refs;
  const Command last = sent_.empty() ? Command{} : sent_.back();
  P.prev = Vec2(last.u, last.omega);
  P.rate_weight = p.nmpc_rate_weight;
  P.terminal_weight = p.nmpc_terminal_weight;
  nlp.u_lo = u_lo;
  nlp.u_hi = p.u_max;
  nlp.w_hi = p.omega_max;
  // The plan of the previous sample, shifted by one: its input for this sample first.
  if (!plan_.empty()) plan_.erase(plan_.begin());
  nlp.guess.assign(static_cast<std::size_t>(2 * N), 0.0);
  for (int j = 0; j < N; ++j) {
    Command c = last;
    if (p.nmpc_warm_start && !plan_.empty())
      c = plan_[std::min(static_cast<std::size_t>(j), plan_.size() - 1)];
    nlp.guess[static_cast<std::size_t>(2 * j)] = std::clamp(c.u, u_lo, p.u_max);
    nlp.guess[static_cast<std::size_t>(2 * j + 1)] = std::clamp(c.omega, -p.omega_max, p.omega_max);
  }
  nlp.invalidate();
  nlp.solution.clear();
}

bool NmpcController::runSolver() {
  const int N = params_.nmpc_horizon;
  ShootingNlp& nlp = *solver_->nlp;
  info_ = NmpcSolveInfo{};
  const double cpu0 = threadCpuTime();
  Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
  if (solver_->ok) {
    try {
      std::lock_guard<std::mutex> lock(solverMutex());
      // (Not ReOptimizeTNLP: in Ipopt 3.11 it does not restart the max_cpu_time clock, so every
      // solve after the first ones ran out of the budget at once — measured.)
      status = solver_->app->OptimizeTNLP(solver_->nlp);
      if (Ipopt::SmartPtr<Ipopt::SolveStatistics> st = solver_->app->Statistics(); IsValid(st))
        info_.iterations = st->IterationCount();
    } catch (...) {  // nothing leaves a control step
      status = Ipopt::Internal_Error;
    }
  }
  info_.cpu_time = threadCpuTime() - cpu0;
  info_.status = static_cast<int>(status);
  info_.objective = nlp.objective;
  return (status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level) &&
         nlp.solution.size() == static_cast<std::size_t>(2 * N) &&
         std::all_of(nlp.solution.begin(), nlp.solution.end(),
                     [](double v) { return std::isfinite(v); });
}

ControllerOutput NmpcController::outputOf(const State& xp, const std::vector<Vec2>& refs,
                                          bool solved) {
  const ControllerParams& p = params_;
  const int N = p.nmpc_horizon;
  const double u_lo = uMin();
  const ShootingNlp& nlp = *solver_->nlp;
  ControllerOutput out;
  out.desired = refs.front();
  if (solved) {
    plan_.resize(static_cast<std::size_t>(N));
    for (int j = 0; j < N; ++j)
      plan_[static_cast<std::size_t>(j)] =
          Command{nlp.solution[static_cast<std::size_t>(2 * j)],
                  nlp.solution[static_cast<std::size_t>(2 * j + 1)]};
    out.raw = plan_.front();
  } else {
    // The safe command: the previous plan's input for this sample, else zero.
    out.raw = plan_.empty() ? Command{} : plan_.front();
    out.fallback = true;
    ++fallbacks_;
  }
  info_.solved = solved;
  info_.fallback = !solved;
  out.solver_iterations = info_.iterations;
  out.u_d = out.raw.u;
  out.omega_d = out.raw.omega;
  out.command.u = std::clamp(out.raw.u, u_lo, p.u_max);
  out.command.omega = std::clamp(out.raw.omega, -p.omega_max, p.omega_max);
  out.saturated_u = out.command.u <= u_lo + 1e-9 * p.u_max || out.command.u >= p.u_max * (1 - 1e-9);
  out.saturated_omega = std::abs(out.command.omega) >= p.omega_max * (1 - 1e-9);
  // The heading predicted at k+1 under the command sent.
  const DynamicModel model(p.model);
  const State next = model.rk4Step(xp, out.command, p.period, kSubsteps);
  out.psi_ez = out.psi_d = next.psi;
  out.delta_psi = next.psi - xp.psi;
  out.predicted = xp;
  out.valid = out.command.isFinite();
  if (!out.valid) {
    out = ControllerOutput{};
    out.fallback = true;
  }
  return out;
}

}  // namespace pioneer_tracking
