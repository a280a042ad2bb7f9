// pioneer_tracking_identify: estimate θ1..θ6 of eq. (1) from a short excitation run, so that a lab
// identifies its own robot (as the paper's authors did) and gives the tracker the result.
//
//   pioneer_tracking_identify LOG.csv [--period To] [--latency SAMPLES|auto] [--latency-max N]
//                             [--prior NAME] [--out FILE]
//
// LOG.csv: a header row, then one row per sample at the period To (0.1 s): the velocities the robot
// measured and the command that acted over the next period. Columns by name: `u_meas`,
// `omega_meas` (else `u`, `omega`) and `u_applied`, `omega_applied` (else `u_c`, `omega_c`, the
// commands sent, shifted by --latency samples) — the runner's log.csv has them all; from a bag of
// a real run, write RosAria/pose's twist and RosAria/cmd_vel per sample. The estimator is the
// online one (core/identification.hpp) without forgetting, i.e. instrumental-variable least
// squares over the whole log. Prints θ with relative standard errors (θ1, θ2) and writes FILE
// (default theta.yaml) as a tracker parameter overlay, which applies on top of a scenario too:
//   roslaunch pioneer_tracking robot.launch scenario_file:=... overlay:=theta.yaml
// A log that did not excite the model enough gives no estimate: nothing is printed as one and
// nothing is written (an existing FILE stays as it was). --latency shifts the commands sent
// (u_c, omega_c); with u_applied/omega_applied (what acted) it has nothing to shift: an error.
// --latency auto identifies the latency too (core/calibration.hpp: each of 0 … --latency-max
// samples, default 5, the one whose model explains the velocity changes best, with a margin) and
// writes θ and the latency (controller/latency) as a calibration file, the format calibrate_node
// writes; it is trusted only when the latency is clear too, and says why not.
// Exit status: 0 trusted estimate written, 3 not trusted (nothing written; excite more),
// 2 bad arguments or an unreadable log (one line on stderr).
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "pioneer_tracking/core/calibration.hpp"
#include "pioneer_tracking/core/identification.hpp"
#include "pioneer_tracking/io/calibration_file.hpp"

using namespace pioneer_tracking;

namespace {

int bad(const std::string& problem) {
  std::cerr << "pioneer_tracking_identify: " << problem << "\n"
            << "usage: pioneer_tracking_identify LOG.csv [--period To] [--latency SAMPLES|auto] "
               "[--latency-max N] [--prior nominal|laser|loaded] [--out FILE]\n";
  return 2;
}

// The log as columns by name; false (with a message) when it cannot be read.
bool readCsv(const std::string& path, std::map<std::string, std::vector<double>>& cols,
             std::string& error) {
  std::ifstream f(path);
  if (!f) {
    error = path + ": cannot open";
    return false;
  }
  std::string line;
  std::vector<std::string> names;
  auto chomp = [](std::string& l) {
    if (!l.empty() && l.back() == '\r') l.pop_back();  // CRLF files
  };
  while (std::getline(f, line)) {
    chomp(line);
    if (line.empty() || line[0] == '#') continue;
    std::stringstream hs(line);
    for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
    break;
  }
  if (names.empty()) {
    error = path + ": no header row";
    return false;
  }
  int row = 1;
  while (std::getline(f, line)) {
    ++row;
    chomp(line);
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ls(line);
    std::size_t i = 0;
    for (std::string c; std::getline(ls, c, ','); ++i) {
      if (i >= names.size()) {
        error = path + ":" + std::to_string(row) + ": more values than columns";
        return false;
      }
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      if (end == c.c_str()) {
        error = path + ":" + std::to_string(row) + ": not a number in column " + names[i];
        return false;
      }
      cols[names[i]].push_back(v);
    }
    if (i != names.size()) {
      error = path + ":" + std::to_string(row) + ": " + std::to_string(i) + " of " +
              std::to_string(names.size()) + " values";
      return false;
    }
  }
  return true;
}

const std::vector<double>* column(const std::map<std::string, std::vector<double>>& cols,
                                  const std::string& a, const std::string& b) {
  auto nonzero = [](const std::vector<double>& v) {
    for (double x : v)
      if (x != 0.0) return true;
    return false;
  };
  const auto ia = cols.find(a);
  if (ia != cols.end() && nonzero(ia->second)) return &ia->second;
  const auto ib = cols.find(b);
  if (ib != cols.end()) return &ib->second;
  return ia != cols.end() ? &ia->second : nullptr;  // present, all zero (a robot at rest)
}

// What the command line asks for.
struct Options {
  std::string log, out = "theta.yaml", prior_name = "nominal";
  double period = 0.1;
  int latency = 0, latency_max = CalibrationParams{}.latency_max;
  bool latency_given = false, latency_auto = false;
};

// Reads and checks the command line; -1 to go on, else bad()'s status.
int parseArgs(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--period" || a == "--latency" || a == "--prior" || a == "--out" ||
        a == "--latency-max") {
      const char* v = value();
      if (!v) return bad(a + " needs a value");
      if (a == "--period") o.period = std::atof(v);
      if (a == "--latency") {
        o.latency_auto = std::string(v) == "auto";
        o.latency = o.latency_auto ? 0 : std::atoi(v);
        o.latency_given = true;
      }
      if (a == "--latency-max") o.latency_max = std::atoi(v);
      if (a == "--prior") o.prior_name = v;
      if (a == "--out") o.out = v;
    } else if (!a.empty() && a[0] == '-') {
      return bad("unknown option " + a);
    } else if (o.log.empty()) {
      o.log = a;
    } else {
      return bad("one log only");
    }
  }
  if (o.log.empty()) return bad("no log given");
  if (!(o.period > 0.0) || o.latency < 0 || o.latency > 50) return bad("bad --period or --latency");
  if (o.latency_max < 0 || o.latency_max > 20) return bad("bad --latency-max (0 .. 20)");
  return -1;
}

// The columns the estimators read: measured velocities and the commands.
struct Columns {
  const std::vector<double>* u = nullptr;
  const std::vector<double>* w = nullptr;
  const std::vector<double>* uc = nullptr;
  const std::vector<double>* wc = nullptr;
  bool applied = false;  ///< the commands are u_applied/omega_applied (what acted), not u_c/omega_c
};

// θ and the latency together (core/calibration.hpp), written as a calibration file.
int calibrateWithLatency(const Options& o, const Theta& prior, const Columns& c) {
  std::vector<CalibrationSample> samples;
  for (std::size_t k = 0; k < c.u->size(); ++k)
    samples.push_back({(*c.u)[k], (*c.w)[k], (*c.uc)[k], (*c.wc)[k]});
  CalibrationParams cal;
  cal.latency_max = o.latency_max;
  const CalibrationResult r = calibrate(samples, prior, o.period, cal);
  if (!r.trusted) {
    std::string why;
    for (const auto& s : r.reasons) why += (why.empty() ? "" : "; ") + s;
    std::printf("%s: NOT trusted (%s): %s; nothing written to %s\n", o.log.c_str(),
                r.summary().c_str(), why.c_str(), o.out.c_str());
    return 3;
  }
  std::printf("%s: %s\n", o.log.c_str(), r.summary().c_str());
  std::ofstream f(o.out);
  f << calibrationYaml(r, o.period, "pioneer_tracking_identify --latency auto " + o.log, "");
  if (!f) return bad(o.out + ": cannot write");
  return 0;
}

// θ alone (the latency as given), written as a tracker parameter overlay.
int identifyTheta(const Options& o, const Theta& prior, const Columns& c) {
  IdentificationParams ip;
  ip.forgetting = 1.0;  // the whole log counts alike
  ThetaIdentifier id(prior, o.period, ip);
  // u_applied is the set-point that acted over [k, k+1]; u_c the command sent at k, which acts
  // `latency` samples later.
  const int shift = c.applied ? 0 : o.latency;
  const std::size_t n = c.u->size();
  for (std::size_t k = static_cast<std::size_t>(shift); k + 1 < n; ++k) {
    const std::size_t j = k - static_cast<std::size_t>(shift);
    id.add((*c.u)[k], (*c.w)[k], Command{(*c.uc)[j], (*c.wc)[j]}, (*c.u)[k + 1], (*c.w)[k + 1]);
  }
  const ThetaEstimate e = id.estimate();
  const Theta& t = e.theta;
  if (!e.trusted) {
    // The estimator keeps the prior until the data excite it: printing that as an estimate (with
    // a standard error of 0 %) would pass the prior off as the robot's.
    std::printf(
        "%s: %ld samples, NOT trusted: the log does not excite the model enough to estimate theta "
        "(excite the robot more: turns and speed steps, forward and back in speed); nothing "
        "written to %s\n",
        o.log.c_str(), e.samples, o.out.c_str());
    return 3;
  }
  std::printf(
      "%s: %ld samples, theta1 %.4f (+-%.0f %%), theta2 %.4f (+-%.0f %%), theta3 %.4f, "
      "theta4 %.4f, theta5 %.4f, theta6 %.4f; trusted%s\n",
      o.log.c_str(), e.samples, t.theta1, 100.0 * e.error_theta1, t.theta2, 100.0 * e.error_theta2,
      t.theta3, t.theta4, t.theta5, t.theta6,
      c.applied ? " (u_applied/omega_applied)"
                : (" (u_c/omega_c shifted by " + std::to_string(o.latency) + " samples)").c_str());
  std::ofstream f(o.out);
  f << "# theta identified by pioneer_tracking_identify from " << o.log << " (" << e.samples
    << " samples; relative standard errors theta1 " << e.error_theta1 << ", theta2 "
    << e.error_theta2 << ").\n"
    << "# A tracker overlay (on top of a scenario too): roslaunch pioneer_tracking robot.launch "
       "overlay:="
    << o.out << "\n"
    << "controller:\n  model:\n";
  char buf[64];
  const double v[6] = {t.theta1, t.theta2, t.theta3, t.theta4, t.theta5, t.theta6};
  for (int i = 0; i < 6; ++i) {
    std::snprintf(buf, sizeof(buf), "    theta%d: %.6g\n", i + 1, v[i]);
    f << buf;
  }
  if (!f) return bad(o.out + ": cannot write");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  const int args_status = parseArgs(argc, argv, o);
  if (args_status >= 0) return args_status;
  Theta prior;
  try {
    prior = Theta::named(o.prior_name);
  } catch (const InvalidParameter& e) {
    return bad(e.what());
  }
  std::map<std::string, std::vector<double>> cols;
  std::string error;
  if (!readCsv(o.log, cols, error)) return bad(error);
  Columns c;
  c.u = column(cols, "u_meas", "u");
  c.w = column(cols, "omega_meas", "omega");
  c.uc = column(cols, "u_applied", "u_c");
  c.wc = column(cols, "omega_applied", "omega_c");
  c.applied = cols.count("u_applied") && c.uc == &cols.at("u_applied");
  if (!c.u || !c.w || !c.uc || !c.wc) {
    return bad(o.log +
               ": needs columns u_meas|u, omega_meas|omega, u_applied|u_c, "
               "omega_applied|omega_c");
  }
  if (c.applied && o.latency_given) {
    return bad("--latency shifts the commands sent (u_c, omega_c), but " + o.log +
               " has u_applied/omega_applied, the set-points that acted: nothing to shift; "
               "leave --latency out (or give the log without the u_applied columns)");
  }
  return o.latency_auto ? calibrateWithLatency(o, prior, c) : identifyTheta(o, prior, c);
}
