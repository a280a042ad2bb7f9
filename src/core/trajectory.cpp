#include "pioneer_tracking/core/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "pioneer_tracking/core/parameters.hpp"

namespace pioneer_tracking {

ReferenceVelocities referenceVelocities(const TrajectorySample& s) {
  ReferenceVelocities r;
  const double v2 = s.v.squaredNorm();
  r.u = std::sqrt(v2);
  if (v2 > 1e-18) {
    r.psi = std::atan2(s.v.y(), s.v.x());
    r.omega = (s.v.x() * s.a.y() - s.v.y() * s.a.x()) / v2;
  }
  return r;
}

namespace {

void check(ParamErrors& errors, bool ok, const std::string& name, double value,
           const std::string& allowed) {
  if (!ok) errors.push_back({name, formatValue(value), allowed, ""});
}

bool finite2(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

/// Common clamping: the trajectory is evaluated on [0, T] and held outside.
class ClampedTrajectory : public Trajectory {
 public:
  TrajectorySample sample(double t) const final {
    if (!(t > 0.0)) return held(0.0);  // also catches NaN: a defined, finite answer
    if (t >= duration()) return held(duration());
    return evaluate(t);
  }

 protected:
  virtual TrajectorySample evaluate(double t) const = 0;

 private:
  TrajectorySample held(double t) const {
    TrajectorySample s;
    s.p = evaluate(t).p;
    return s;
  }
};

class Circle final : public ClampedTrajectory {
 public:
  explicit Circle(const CircleSpec& s) : s_(s) {}
  double duration() const override { return s_.duration; }
  std::string describe() const override {
    std::ostringstream os;
    os << "circle: centre (" << s_.center.x() << ", " << s_.center.y() << ") m, r " << s_.radius
       << " m, omega_r " << s_.angular_rate << " rad/s, phase " << s_.phase << " rad, duration "
       << s_.duration << " s";
    return os.str();
  }

 protected:
  TrajectorySample evaluate(double t) const override {
    const double th = s_.angular_rate * t + s_.phase;
    const double w = s_.angular_rate;
    const double c = std::cos(th), sn = std::sin(th);
    TrajectorySample r;
    r.p = s_.center + s_.radius * Vec2(c, sn);
    r.v = s_.radius * w * Vec2(-sn, c);
    r.a = -s_.radius * w * w * Vec2(c, sn);
    return r;
  }

 private:
  CircleSpec s_;
};

class Eight final : public ClampedTrajectory {
 public:
  explicit Eight(const EightSpec& s) : s_(s) {}
  double duration() const override { return s_.duration; }
  std::string describe() const override {
    std::ostringstream os;
    os << "eight: centre (" << s_.center.x() << ", " << s_.center.y() << ") m, r " << s_.radius
       << " m, omega_r " << s_.angular_rate << " rad/s, duration " << s_.duration << " s";
    return os.str();
  }

 protected:
  TrajectorySample evaluate(double t) const override {
    const double r = s_.radius, w = s_.angular_rate;
    TrajectorySample out;
    out.p = s_.center + Vec2(r * std::sin(w * t), r * std::cos(0.5 * w * t));
    out.v = Vec2(r * w * std::cos(w * t), -0.5 * r * w * std::sin(0.5 * w * t));
    out.a = Vec2(-r * w * w * std::sin(w * t), -0.25 * r * w * w * std::cos(0.5 * w * t));
    return out;
  }

 private:
  EightSpec s_;
};

/// Constant-speed motion along a chain of segments (a line is a chain of one).
class Polyline final : public ClampedTrajectory {
 public:
  Polyline(std::vector<Vec2> pts, double speed, std::string kind)
      : pts_(std::move(pts)), speed_(speed), kind_(std::move(kind)) {
    cum_.push_back(0.0);
    for (size_t i = 1; i < pts_.size(); ++i)
      cum_.push_back(cum_.back() + (pts_[i] - pts_[i - 1]).norm());
    duration_ = cum_.back() / speed_;
  }
  double duration() const override { return duration_; }
  std::string describe() const override {
    std::ostringstream os;
    os << kind_ << ": " << pts_.size() << " points, length " << cum_.back() << " m, speed "
       << speed_ << " m/s, duration " << duration_ << " s";
    return os.str();
  }

 protected:
  TrajectorySample evaluate(double t) const override {
    const double s = std::min(speed_ * t, cum_.back());
    size_t i = static_cast<size_t>(std::upper_bound(cum_.begin(), cum_.end(), s) - cum_.begin());
    i = std::min(std::max<size_t>(i, 1), pts_.size() - 1);  // segment [i-1, i]
    const Vec2 dir = (pts_[i] - pts_[i - 1]) / (cum_[i] - cum_[i - 1]);
    TrajectorySample r;
    r.p = pts_[i - 1] + (s - cum_[i - 1]) * dir;
    r.v = speed_ * dir;
    return r;
  }

 private:
  std::vector<Vec2> pts_;
  std::vector<double> cum_;
  double speed_;
  double duration_ = 0.0;
  std::string kind_;
};

/// Natural cubic spline in each coordinate over time.
class Spline final : public ClampedTrajectory {
 public:
  Spline(const std::vector<TimedPoint>& pts, std::string source) : source_(std::move(source)) {
    const double t0 = pts.front().t;
    for (const auto& p : pts) {
      t_.push_back(p.t - t0);
      x_.push_back(p.p.x());
      y_.push_back(p.p.y());
    }
    mx_ = secondDerivatives(x_);
    my_ = secondDerivatives(y_);
  }
  double duration() const override { return t_.back(); }
  std::string describe() const override {
    std::ostringstream os;
    os << "spline through " << t_.size() << " timed points from " << source_ << ", duration "
       << t_.back() << " s";
    return os.str();
  }

 protected:
  TrajectorySample evaluate(double t) const override {
    size_t i = static_cast<size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
    i = std::min(std::max<size_t>(i, 1), t_.size() - 1);  // interval [i-1, i]
    TrajectorySample r;
    double p, v, a;
    eval(x_, mx_, i, t, p, v, a);
    r.p.x() = p, r.v.x() = v, r.a.x() = a;
    eval(y_, my_, i, t, p, v, a);
    r.p.y() = p, r.v.y() = v, r.a.y() = a;
    return r;
  }

 private:
  // Second derivatives M of the natural spline (M_0 = M_{n-1} = 0), Thomas algorithm.
  std::vector<double> secondDerivatives(const std::vector<double>& y) const {
    const size_t n = y.size();
    std::vector<double> m(n, 0.0);
    if (n < 3) return m;
    std::vector<double> c(n, 0.0), d(n, 0.0);
    for (size_t i = 1; i + 1 < n; ++i) {
      const double h0 = t_[i] - t_[i - 1], h1 = t_[i + 1] - t_[i];
      const double sub = h0 / 6.0, diag = (h0 + h1) / 3.0, sup = h1 / 6.0;
      const double rhs = (y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0;
      const double denom = diag - sub * c[i - 1];
      c[i] = sup / denom;
      d[i] = (rhs - sub * d[i - 1]) / denom;
    }
    for (size_t i = n - 2; i >= 1; --i) {
      m[i] = d[i] - c[i] * m[i + 1];
      if (i == 1) break;
    }
    return m;
  }
  void eval(const std::vector<double>& y, const std::vector<double>& m, size_t i, double t,
            double& p, double& v, double& a) const {
    const double h = t_[i] - t_[i - 1];
    const double A = (t_[i] - t) / h, B = (t - t_[i - 1]) / h;
    p = A * y[i - 1] + B * y[i] +
        ((A * A * A - A) * m[i - 1] + (B * B * B - B) * m[i]) * h * h / 6.0;
    v = (y[i] - y[i - 1]) / h - (3.0 * A * A - 1.0) / 6.0 * h * m[i - 1] +
        (3.0 * B * B - 1.0) / 6.0 * h * m[i];
    a = A * m[i - 1] + B * m[i];
  }

  std::vector<double> t_, x_, y_, mx_, my_;
  std::string source_;
};

}  // namespace

TrajectoryPtr makeCircle(const CircleSpec& s) {
  ParamErrors e;
  check(e, finite2(s.center), "circle/center", s.center.norm(), "finite coordinates");
  check(e, Range::positive().contains(s.radius), "circle/radius", s.radius,
        Range::positive().str());
  check(e, std::isfinite(s.angular_rate) && s.angular_rate != 0.0, "circle/angular_rate",
        s.angular_rate, "finite and non-zero");
  check(e, std::isfinite(s.phase), "circle/phase", s.phase, Range::finite().str());
  check(e, Range::positive().contains(s.duration), "circle/duration", s.duration,
        Range::positive().str());
  throwIfInvalid(e);
  return std::make_shared<Circle>(s);
}

TrajectoryPtr makeEight(const EightSpec& s) {
  ParamErrors e;
  check(e, finite2(s.center), "eight/center", s.center.norm(), "finite coordinates");
  check(e, Range::positive().contains(s.radius), "eight/radius", s.radius, Range::positive().str());
  check(e, std::isfinite(s.angular_rate) && s.angular_rate != 0.0, "eight/angular_rate",
        s.angular_rate, "finite and non-zero");
  check(e, Range::positive().contains(s.duration), "eight/duration", s.duration,
        Range::positive().str());
  throwIfInvalid(e);
  return std::make_shared<Eight>(s);
}

TrajectoryPtr makeLine(const LineSpec& s) {
  ParamErrors e;
  check(e, finite2(s.start), "line/start", s.start.norm(), "finite coordinates");
  check(e, finite2(s.end), "line/end", s.end.norm(), "finite coordinates");
  check(e, (s.end - s.start).norm() > 1e-9, "line/end", (s.end - s.start).norm(),
        "a point other than line/start (distance > 1e-9 m)");
  check(e, Range::positive().contains(s.speed), "line/speed", s.speed, Range::positive().str());
  throwIfInvalid(e);
  return std::make_shared<Polyline>(std::vector<Vec2>{s.start, s.end}, s.speed, "line");
}

TrajectoryPtr makePolyline(const PolylineSpec& s) {
  ParamErrors e;
  check(e, s.waypoints.size() >= 2, "polyline/waypoints", static_cast<double>(s.waypoints.size()),
        "at least 2 points");
  for (size_t i = 0; i < s.waypoints.size(); ++i) {
    const std::string n = "polyline/waypoints[" + std::to_string(i) + "]";
    check(e, finite2(s.waypoints[i]), n, s.waypoints[i].norm(), "finite coordinates");
    if (i > 0) {
      check(e, (s.waypoints[i] - s.waypoints[i - 1]).norm() > 1e-9, n,
            (s.waypoints[i] - s.waypoints[i - 1]).norm(),
            "a point other than the previous one (distance > 1e-9 m)");
    }
  }
  check(e, Range::positive().contains(s.speed), "polyline/speed", s.speed, Range::positive().str());
  throwIfInvalid(e);
  return std::make_shared<Polyline>(s.waypoints, s.speed, "polyline");
}

TrajectoryPtr makeSpline(const std::vector<TimedPoint>& points, const std::string& source) {
  ParamErrors e;
  check(e, points.size() >= 2, "spline/points", static_cast<double>(points.size()),
        "at least 2 timed points");
  for (size_t i = 0; i < points.size(); ++i) {
    const std::string n = "spline/points[" + std::to_string(i) + "]";
    check(e, std::isfinite(points[i].t) && finite2(points[i].p), n, points[i].t, "finite t, x, y");
    if (i > 0) {
      check(e, points[i].t > points[i - 1].t, n + "/t", points[i].t,
            "greater than the previous time " + formatValue(points[i - 1].t));
    }
  }
  throwIfInvalid(e);
  return std::make_shared<Spline>(points, source);
}

std::vector<TimedPoint> parseTrajectoryCsv(const std::string& text, const std::string& source) {
  std::vector<TimedPoint> pts;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  bool first_content = true;
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(source + ":" + std::to_string(lineno) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    std::vector<double> vals;
    bool numeric = true;
    for (auto& c : cells) {
      size_t used = 0;
      double v = 0.0;
      try {
        v = std::stod(c, &used);
      } catch (const std::exception&) {
        numeric = false;
        break;
      }
      if (c.find_first_not_of(" \t", used) != std::string::npos) {
        numeric = false;
        break;
      }
      vals.push_back(v);
    }
    if (!numeric) {
      if (first_content) {  // a header line
        first_content = false;
        continue;
      }
      fail("not a number in '" + line + "' (expected t, x, y)");
    }
    first_content = false;
    if (vals.size() != 3) fail("expected 3 columns t, x, y, found " + std::to_string(vals.size()));
    for (double v : vals) {
      if (!std::isfinite(v)) fail("value is not finite");
    }
    if (!pts.empty() && !(vals[0] > pts.back().t)) {
      fail("time " + formatValue(vals[0]) + " s is not after the previous " +
           formatValue(pts.back().t) + " s");
    }
    pts.push_back({vals[0], Vec2(vals[1], vals[2])});
  }
  if (pts.size() < 2) {
    lineno = std::max(lineno, 1);
    fail("need at least 2 data rows t, x, y, found " + std::to_string(pts.size()));
  }
  return pts;
}

TrajectoryPtr loadCsvTrajectory(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open trajectory file");
  std::stringstream buf;
  buf << f.rdbuf();
  return makeSpline(parseTrajectoryCsv(buf.str(), path), path);
}

}  // namespace pioneer_tracking
