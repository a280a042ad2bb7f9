// pioneer_tracking_example: one headless closed loop of the core, written to files.
//
//   pioneer_tracking_example [--trajectory circle|eight] [--plant nominal|laser|loaded]
//                            [--kinematic] [--out DIR]
//
// Runs the paper's circle (Fig. 3) or eight (Fig. 4) with the "paper" controller preset (nominal
// θ in the controller) against an RK4 plant with the chosen θ set, and writes DIR/log.csv (one
// row per sample) and DIR/summary.json (metrics of Remarks 5/6). Exit code 2 on bad arguments.
#include <sys/stat.h>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>

#include "pioneer_tracking/core/closed_loop.hpp"

using namespace pioneer_tracking;

namespace {

int usage(const std::string& problem) {
  std::cerr << "pioneer_tracking_example: " << problem << "\n"
            << "usage: pioneer_tracking_example [--trajectory circle|eight] "
               "[--plant nominal|laser|loaded] [--preset paper|default] [--kinematic] [--reverse] "
               "[--reach-threshold M] [--out DIR]\n";
  return 2;
}

bool makeDirs(const std::string& path) {
  std::string partial;
  for (size_t i = 0; i <= path.size(); ++i) {
    if (i == path.size() || path[i] == '/') {
      if (!partial.empty() && mkdir(partial.c_str(), 0755) != 0 && errno != EEXIST) return false;
    }
    if (i < path.size()) partial += path[i];
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::string trajectory = "eight", plant = "loaded", out = "results/example", preset = "paper";
  bool kinematic = false, reverse = false;
  double reach = MetricsParams{}.reach_threshold;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](std::string& dst) {
      if (i + 1 >= argc) return false;
      dst = argv[++i];
      return true;
    };
    if (arg == "--trajectory") {
      if (!value(trajectory)) return usage("--trajectory needs a value");
    } else if (arg == "--plant") {
      if (!value(plant)) return usage("--plant needs a value");
    } else if (arg == "--out") {
      if (!value(out)) return usage("--out needs a value");
    } else if (arg == "--preset") {
      if (!value(preset)) return usage("--preset needs a value");
      if (preset != "paper" && preset != "default")
        return usage("--preset must be paper or default");
    } else if (arg == "--kinematic") {
      kinematic = true;
    } else if (arg == "--reverse") {
      reverse = true;
    } else if (arg == "--reach-threshold") {
      std::string v;
      if (!value(v)) return usage("--reach-threshold needs a value in metres");
      reach = std::atof(v.c_str());
    } else if (arg == "-h" || arg == "--help") {
      usage("help");
      return 0;
    } else {
      return usage("unknown argument '" + arg + "'");
    }
  }
  if (trajectory != "circle" && trajectory != "eight") {
    return usage("--trajectory must be circle or eight, not '" + trajectory + "'");
  }

  try {
    ClosedLoopConfig cfg;
    cfg.plant.theta = Theta::named(plant);
    TrajectoryPtr traj;
    if (trajectory == "circle") {
      CircleSpec cs;
      cs.duration = 2.0 * cs.duration;  // two laps
      traj = makeCircle(cs);
      cfg.initial = State{};  // Fig. 3: x0 = 0
    } else {
      traj = makeEight(EightSpec{});
      cfg.initial = State{0.5, 0.0, 0.0, 0.0, 0.0};  // Fig. 4: x0 = (0.5 m, 0, 0)
    }
    ControllerParams cp =
        preset == "paper" ? ControllerParams::paperPreset() : ControllerParams::defaults();
    cp.kinematic_only = kinematic;
    if (reverse) cp.allow_reverse = true;
    cfg.metrics.reach_threshold = reach;
    LinearAlgebraController ctrl(cp);
    const ClosedLoopResult r = runClosedLoop(*traj, ctrl, cfg);

    if (!makeDirs(out)) {
      std::cerr << "pioneer_tracking_example: cannot create " << out << ": " << std::strerror(errno)
                << "\n";
      return 1;
    }
    std::ofstream csv(out + "/log.csv");
    csv << "t,x,y,psi,u,omega,x_ref,y_ref,u_c,omega_c,u_d,omega_d,error,saturated\n";
    csv.precision(9);
    for (const auto& s : r.log) {
      csv << s.t << ',' << s.state.x << ',' << s.state.y << ',' << s.state.psi << ',' << s.state.u
          << ',' << s.state.omega << ',' << s.reference.x() << ',' << s.reference.y() << ','
          << s.output.command.u << ',' << s.output.command.omega << ',' << s.output.u_d << ','
          << s.output.omega_d << ',' << s.error << ','
          << (s.output.saturated_u || s.output.saturated_omega) << '\n';
    }
    const TrackingSummary& m = r.summary;
    std::ofstream js(out + "/summary.json");
    js.precision(9);
    js << "{\n"
       << "  \"trajectory\": \"" << trajectory << "\",\n"
       << "  \"plant\": \"" << plant << "\",\n"
       << "  \"preset\": \"" << preset << "\",\n"
       << "  \"kinematic_only\": " << (kinematic ? "true" : "false") << ",\n"
       << "  \"allow_reverse\": " << (cp.allow_reverse ? "true" : "false") << ",\n"
       << "  \"reached\": " << (m.reached ? "true" : "false") << ",\n"
       << "  \"reach_time_s\": " << m.reach_time << ",\n"
       << "  \"max_error_m\": " << m.max_error << ",\n"
       << "  \"rms_error_m\": " << m.rms_error << ",\n"
       << "  \"integral_error_m_s\": " << m.integral_error << ",\n"
       << "  \"path_length_m\": " << m.path_length << ",\n"
       << "  \"duration_s\": " << m.duration << ",\n"
       << "  \"samples\": " << m.samples << "\n"
       << "}\n";
    if (!csv || !js) {
      std::cerr << "pioneer_tracking_example: could not write into " << out << "\n";
      return 1;
    }
    std::printf(
        "%s, %s plant, %s%s preset: reached at %.1f s, max error %.1f mm, RMS %.1f mm "
        "(after reaching), path %.2f m in %.1f s -> %s/\n",
        trajectory.c_str(), plant.c_str(), kinematic ? "kinematic-only, " : "", preset.c_str(),
        m.reach_time, 1000.0 * m.max_error, 1000.0 * m.rms_error, m.path_length, m.duration,
        out.c_str());
    if (!m.reached)
      std::printf("  (the robot never reached the path: max/RMS are not meaningful)\n");
  } catch (const InvalidParameter& e) {
    return usage(e.what());
  }
  return 0;
}
