#include "pioneer_tracking/io/run_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace pioneer_tracking {

namespace {

// Fixed, locale-independent number formatting: 10 significant digits.
// Values below 1e-200 in magnitude are written as 0: a state decaying at rest reaches subnormal
// numbers, which strtod-based readers (std::stod) reject as out of range.
std::string f(double v) {
  if (std::abs(v) < 1e-200) v = 0.0;
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

// The length of the whole run's true path (also after the trajectory's end): Table I's "cover
// distance".
double coverDistance(const ClosedLoopResult& r) {
  double cover = 0.0;
  for (size_t i = 1; i < r.log.size(); ++i)
    cover += (r.log[i].state.position() - r.log[i - 1].state.position()).norm();
  return cover;
}

// JSON has no NaN/Inf: write null for them.
std::string jnum(double v) { return std::isfinite(v) ? f(v) : "null"; }

// The scenario's identity and settings: what ran, under which profile, plant, preset and seed.
void writeScenarioHead(std::ostream& os, const Scenario& sc) {
  os << "  \"scenario\": " << jsonString(sc.name) << ",\n";
  os << "  \"source\": " << jsonString(sc.source) << ",\n";
  os << "  \"description\": " << jsonString(sc.description) << ",\n";
  os << "  \"trajectory\": " << jsonString(sc.trajectory ? sc.trajectory->describe() : "") << ",\n";
  os << "  \"profile\": " << jsonString(sc.profile_name) << ",\n";
  os << "  \"plant\": "
     << jsonString(sc.plant_name == "auto" ? sc.profile.default_plant : sc.plant_name) << ",\n";
  if (sc.load_change_time >= 0.0) {
    os << "  \"load_change\": {\"time\": " << sc.load_change_time
       << ", \"theta\": " << jsonString(sc.load_change_name) << "},\n";
  }
  os << "  \"preset\": " << jsonString(sc.preset) << ",\n";
  os << "  \"method\": " << jsonString(toString(sc.controller.method)) << ",\n";
  os << "  \"controller_theta\": " << jsonString(sc.controller_theta_name) << ",\n";
  os << "  \"seed\": " << sc.seed << ",\n";
}

// The controller's and the profile's parameter tables, every entry by name.
void writeParamTables(std::ostream& os, const Scenario& sc) {
  os << "  \"controller_params\": {";
  bool first = true;
  for (const auto& p : ControllerParams::params()) {
    os << (first ? "" : ",") << "\n    " << jsonString(p.name) << ": ";
    if (p.type == ParamType::kBool) {
      os << (p.get(sc.controller) != 0.0 ? "true" : "false");
    } else if (p.type == ParamType::kEnum) {
      os << jsonString(enumName(p, p.get(sc.controller)));
    } else {
      os << jnum(p.get(sc.controller));
    }
    first = false;
  }
  os << "\n  },\n";
  os << "  \"profile_params\": {";
  first = true;
  for (const auto& p : ProfileParams::params()) {
    os << (first ? "" : ",") << "\n    " << jsonString(p.name) << ": " << jnum(p.get(sc.profile));
    first = false;
  }
  os << "\n  },\n";
}

// The tracking metrics of Remarks 5 and 6, the commands at a limit once on the path (a limit
// cycle saturates), how the law adapted, and the intervals the metrics leave out.
void writeTrackingMetrics(std::ostream& os, const ClosedLoopResult& r) {
  const TrackingSummary& m = r.summary;
  os << "  \"reached\": " << (m.reached ? "true" : "false") << ",\n";
  os << "  \"reach_time_s\": " << (m.reached ? jnum(m.reach_time) : "null") << ",\n";
  os << "  \"max_error_m\": " << (m.reached ? jnum(m.max_error) : "null") << ",\n";
  os << "  \"max_error_time_s\": " << (m.reached ? jnum(m.max_error_time) : "null") << ",\n";
  os << "  \"rms_error_m\": " << (m.reached ? jnum(m.rms_error) : "null") << ",\n";
  os << "  \"integral_error_m_s\": " << (m.reached ? jnum(m.integral_error) : "null") << ",\n";
  os << "  \"final_error_m\": " << jnum(m.final_error) << ",\n";
  std::size_t on_path = 0, at_limit = 0;
  bool degraded = false;
  for (const auto& smp : r.log) {
    degraded = degraded || smp.output.degraded;
    if (!m.reached || smp.t < m.reach_time) continue;
    ++on_path;
    at_limit += smp.output.saturated_u || smp.output.saturated_omega;
  }
  os << "  \"saturated_fraction\": "
     << (on_path ? jnum(static_cast<double>(at_limit) / static_cast<double>(on_path)) : "null")
     << ",\n";
  os << "  \"limit_cycle_guard_tripped\": " << (degraded ? "true" : "false") << ",\n";
  if (!r.log.empty()) {
    const ControllerOutput& last = r.log.back().output;
    os << "  \"latency_in_use_s\": " << jnum(last.latency) << ",\n";
    os << "  \"response_scale\": [" << jnum(last.response_scale.x()) << ", "
       << jnum(last.response_scale.y()) << "],\n";
  }
  os << "  \"excluded_time_s\": " << jnum(m.excluded_time) << ",\n";
  os << "  \"excluded_intervals\": [";
  for (size_t i = 0; i < m.excluded.size(); ++i) {
    os << (i ? ", " : "") << "[" << jnum(m.excluded[i].begin) << ", " << jnum(m.excluded[i].end)
       << "]";
  }
  os << "],\n";
}

// The world, the nearest laser return and clearance, and every collision.
void writeWorldAndCollisions(std::ostream& os, const Scenario& sc, const ClosedLoopResult& r) {
  double min_range = kInf;
  for (const auto& smp : r.log) min_range = std::min(min_range, smp.min_range);
  os << "  \"world\": " << jsonString(sc.world.name) << ",\n";
  os << "  \"obstacles\": " << sc.world.obstacles.size() << ",\n";
  os << "  \"min_laser_range_m\": " << jnum(min_range) << ",\n";
  os << "  \"min_clearance_m\": " << jnum(r.min_clearance) << ",\n";
  size_t at_fault = 0;
  for (const auto& c : r.collisions) at_fault += c.robot_at_fault;
  os << "  \"collisions\": " << r.collisions.size() << ",\n";
  os << "  \"collisions_robot_at_fault\": " << at_fault << ",\n";
  os << "  \"collision_list\": [";
  for (size_t i = 0; i < r.collisions.size(); ++i) {
    const Collision& c = r.collisions[i];
    os << (i ? ", " : "") << "{\"t\": " << jnum(c.time)
       << ", \"obstacle\": " << jsonString(c.obstacle) << ", \"x\": " << jnum(c.position.x())
       << ", \"y\": " << jnum(c.position.y()) << ", \"closing_speed\": " << jnum(c.closing_speed)
       << ", \"robot_at_fault\": " << (c.robot_at_fault ? "true" : "false") << "}";
  }
  os << "],\n";
}

// The whole run (also after the trajectory's end): the avoidance episodes, what the paper's
// Table I calls the cover distance, where the robot ended, and the sample counts.
void writeWholeRun(std::ostream& os, const Scenario& sc, const ClosedLoopResult& r) {
  const TrackingSummary& m = r.summary;
  const double cover = coverDistance(r);
  double avoiding = 0.0;
  int avoidances = 0;
  for (size_t i = 1; i < r.log.size(); ++i) {
    const bool on = r.log[i].avoidance.mode == AvoidanceMode::kAvoiding;
    if (on) avoiding += r.log[i].t - r.log[i - 1].t;
    if (on && r.log[i - 1].avoidance.mode != AvoidanceMode::kAvoiding) ++avoidances;
  }
  const double t_end = sc.trajectory ? sc.trajectory->duration() : 0.0;
  const double to_end =
      r.log.empty() || !sc.trajectory
          ? kInf
          : (r.log.back().state.position() - sc.trajectory->position(t_end)).norm();
  os << "  \"avoidance_enabled\": " << (sc.laser_enabled && sc.avoidance.enabled ? "true" : "false")
     << ",\n";
  os << "  \"avoidances\": " << avoidances << ",\n";
  os << "  \"avoiding_time_s\": " << jnum(avoiding) << ",\n";
  os << "  \"cover_distance_m\": " << jnum(cover) << ",\n";
  os << "  \"final_distance_to_end_m\": " << jnum(to_end) << ",\n";
  os << "  \"path_length_m\": " << jnum(m.path_length) << ",\n";
  os << "  \"duration_s\": " << jnum(m.duration) << ",\n";
  std::size_t fallbacks = 0;
  for (const auto& s : r.log) fallbacks += s.output.fallback ? 1 : 0;
  os << "  \"solver_fallbacks\": " << fallbacks << ",\n";
  os << "  \"samples\": " << m.samples << ",\n";
  os << "  \"counted_samples\": " << m.counted << "\n";
}

}  // namespace

std::string runCsvHeader() {
  return "t,x,y,psi,u,omega,x_meas,y_meas,psi_meas,u_meas,omega_meas,x_ref,y_ref,x_d,y_d,"
         "u_c,omega_c,u_applied,omega_applied,u_d,omega_d,error,valid,saturated_u,"
         "saturated_omega,counted,excluded,min_range,avoidance,x_alpha,y_alpha,force,alpha,dist,"
         "escape,"
         "obstacle_ahead,obstacle_moving,obstacle_vx,obstacle_vy,adapted,clearance,latency,"
         "scale_theta1,scale_theta2,degraded,solver_fallback";
}

void writeRunCsv(std::ostream& os, const ClosedLoopResult& r) {
  os << runCsvHeader() << '\n';
  const TrackingSummary& m = r.summary;
  for (const auto& s : r.log) {
    const ForceFieldOutput& a = s.avoidance;
    const bool counted = m.reached && s.t >= m.reach_time && !a.excluded;
    const ControllerOutput& o = s.output;
    os << f(s.t) << ',' << f(s.state.x) << ',' << f(s.state.y) << ',' << f(s.state.psi) << ','
       << f(s.state.u) << ',' << f(s.state.omega) << ',' << f(s.measured.x) << ','
       << f(s.measured.y) << ',' << f(s.measured.psi) << ',' << f(s.measured.u) << ','
       << f(s.measured.omega) << ',' << f(s.reference.x()) << ',' << f(s.reference.y()) << ','
       << f(o.desired.x()) << ',' << f(o.desired.y()) << ',' << f(o.command.u) << ','
       << f(o.command.omega) << ',' << f(s.applied.u) << ',' << f(s.applied.omega) << ','
       << f(o.u_d) << ',' << f(o.omega_d) << ',' << f(s.error) << ',' << o.valid << ','
       << o.saturated_u << ',' << o.saturated_omega << ',' << counted << ',' << a.excluded << ','
       << f(s.min_range) << ',' << static_cast<int>(a.mode) << ',' << f(a.reference.now.x()) << ','
       << f(a.reference.now.y()) << ',' << f(a.force) << ',' << f(a.alpha) << ',' << f(a.dist)
       << ',' << a.escape << ',' << s.obstacle_ahead << ',' << a.moving << ','
       << f(a.obstacle_velocity.x()) << ',' << f(a.obstacle_velocity.y()) << ',' << o.adapted << ','
       << f(s.clearance) << ',' << f(o.latency) << ',' << f(o.response_scale.x()) << ','
       << f(o.response_scale.y()) << ',' << o.degraded << ',' << o.fallback << '\n';
  }
}

void writeRunSummaryJson(std::ostream& os, const Scenario& sc, const ClosedLoopResult& r) {
  os << "{\n";
  writeScenarioHead(os, sc);
  writeParamTables(os, sc);
  writeTrackingMetrics(os, r);
  writeWorldAndCollisions(os, sc, r);
  writeWholeRun(os, sc, r);
  os << "}\n";
}

std::string runSummaryLine(const Scenario& sc, const ClosedLoopResult& r) {
  const TrackingSummary& m = r.summary;
  std::ostringstream os;
  char buf[256];
  os << sc.name << " [profile " << sc.profile_name << ", plant "
     << (sc.plant_name == "auto" ? sc.profile.default_plant : sc.plant_name) << ", preset "
     << sc.preset
     << (sc.controller.method == TrackingMethod::kLinearAlgebra
             ? std::string()
             : std::string(", method ") + toString(sc.controller.method))
     << ", seed " << sc.seed << "]: ";
  if (m.reached) {
    std::snprintf(buf, sizeof(buf),
                  "reached at %.1f s; after it max %.1f mm (at %.1f s), RMS %.1f mm; path %.2f m "
                  "in %.1f s",
                  m.reach_time, 1000.0 * m.max_error, m.max_error_time, 1000.0 * m.rms_error,
                  m.path_length, m.duration);
  } else {
    std::snprintf(buf, sizeof(buf),
                  "never reached the path (final error %.1f mm); path %.2f m in %.1f s",
                  1000.0 * m.final_error, m.path_length, m.duration);
  }
  os << buf;
  if (!sc.world.obstacles.empty() && !r.log.empty() && sc.trajectory) {
    const double cover = coverDistance(r);
    const Vec2 end = sc.trajectory->position(sc.trajectory->duration());
    std::snprintf(buf, sizeof(buf), "; cover %.2f m, ends %.2f m from the end, clearance %.3f m",
                  cover, (r.log.back().state.position() - end).norm(), r.min_clearance);
    os << buf;
  }
  if (!r.collisions.empty()) {
    size_t at_fault = 0;
    for (const auto& c : r.collisions) at_fault += c.robot_at_fault;
    os << "; " << r.collisions.size() << " collision(s), " << at_fault << " at fault";
  }
  return os.str();
}

void writeRunTimingJson(std::ostream& os, const Scenario& sc, const ClosedLoopResult& r) {
  std::vector<double> t = r.cycle_wall_time;
  std::sort(t.begin(), t.end());
  double sum = 0.0;
  for (double v : t) sum += v;
  auto q = [&](double f) {
    return t.empty() ? 0.0 : t[std::min(t.size() - 1, static_cast<size_t>(f * (t.size() - 1)))];
  };
  const bool avoid = sc.laser_enabled && sc.avoidance.enabled;
  os << "{\n";
  os << "  \"note\": \"wall-clock time, NOT deterministic (log.csv and summary.json are)\",\n";
  os << "  \"what\": "
     << jsonString(avoid ? "TrackerCore::onOdometry: obstacles, avoidance, controller"
                         : "the controller's step")
     << ",\n";
  os << "  \"avoidance_method\": " << jsonString(avoid ? toString(sc.avoidance.method) : "none")
     << ",\n";
  os << "  \"calls\": " << t.size() << ",\n";
  os << "  \"mean_s\": " << jnum(t.empty() ? 0.0 : sum / static_cast<double>(t.size())) << ",\n";
  os << "  \"median_s\": " << jnum(q(0.5)) << ",\n";
  os << "  \"p95_s\": " << jnum(q(0.95)) << ",\n";
  os << "  \"max_s\": " << jnum(t.empty() ? 0.0 : t.back()) << "\n";
  os << "}\n";
}

}  // namespace pioneer_tracking
