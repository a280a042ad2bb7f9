// pioneer_tracking_run: run a scenario headless, at full speed, without ROS.
//
//   pioneer_tracking_run SCENARIO.yaml [--profile ideal|lab|lab_jitter] [--plant
//   nominal|laser|loaded]
//                        [--preset paper|default] [--seed N] [--set KEY=VALUE]...
//                        [--out DIR] [--quiet]
// --set merges a value into the scenario before it is checked (e.g. --set controller.k_x=0.8).
//   pioneer_tracking_run --format      (prints the scenario format reference, Markdown)
//
// Writes DIR/log.csv (one row per sample) and DIR/summary.json, and prints a one-line summary.
// The same scenario, options and seed give byte-identical files — all but DIR/timing.json, the
// wall-clock time per decision (not deterministic). Exit status: 0 done, 2 bad
// arguments or a malformed scenario (one line on stderr: FILE:LINE: KEY: PROBLEM), 1 when the
// output cannot be written.
#include <sys/stat.h>
#include <algorithm>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "pioneer_tracking/io/run_output.hpp"
#include "pioneer_tracking/io/scenario_loader.hpp"
#include "pioneer_tracking/sim/closed_loop.hpp"

using namespace pioneer_tracking;

namespace {

const char* kUsage =
    "usage: pioneer_tracking_run SCENARIO.yaml [--profile ideal|lab|lab_jitter] "
    "[--plant nominal|laser|loaded] [--preset paper|default] [--seed N] [--set KEY=VALUE]... "
    "[--out DIR] [--quiet]\n"
    "       pioneer_tracking_run --format\n";

int bad(const std::string& problem) {
  std::cerr << "pioneer_tracking_run: " << problem << "\n" << kUsage;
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

// What the command line asks for.
struct Options {
  std::string file, out;
  ScenarioOverrides overrides;
  std::vector<std::string> sets;
  bool quiet = false;
};

// Checks the value of an option that takes one (--profile, --plant, --preset, --seed, --out) and
// stores it; 0 when it is good, else bad()'s status.
int optionValue(const std::string& arg, const std::string& s, Options& o) {
  ScenarioOverrides& ov = o.overrides;
  if (arg == "--profile") {
    const auto names = ProfileParams::names();
    if (std::find(names.begin(), names.end(), s) == names.end())
      return bad("--profile must be one of " + joinNames(names) + ", not '" + s + "'");
    ov.profile = s;
  } else if (arg == "--plant") {
    if (s != "nominal" && s != "laser" && s != "loaded") {
      return bad("--plant must be nominal, laser or loaded, not '" + s + "'");
    }
    ov.plant = s;
  } else if (arg == "--preset") {
    if (s != "paper" && s != "default")
      return bad("--preset must be paper or default, not '" + s + "'");
    ov.preset = s;
  } else if (arg == "--seed") {
    char* end = nullptr;
    errno = 0;
    const unsigned long long n = std::strtoull(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || errno != 0 || s[0] == '-') {
      return bad("--seed must be a non-negative integer, not '" + s + "'");
    }
    ov.has_seed = true;
    ov.seed = n;
  } else {
    o.out = s;
  }
  return 0;
}

// Reads the command line into `o`. Returns -1 to go on, else the exit status (--format and --help
// print and end with 0; a bad argument ends with 2).
int parseArgs(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--format") {
      std::cout << scenarioFormatMarkdown();
      return 0;
    } else if (arg == "-h" || arg == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (arg == "--profile" || arg == "--plant" || arg == "--preset" || arg == "--seed" ||
               arg == "--out") {
      if (i + 1 >= argc) return bad(arg + " needs a value");
      const int status = optionValue(arg, argv[++i], o);
      if (status != 0) return status;
    } else if (arg == "--set") {
      if (i + 1 >= argc) return bad("--set needs KEY=VALUE");
      o.sets.push_back(argv[++i]);
    } else if (arg == "--quiet") {
      o.quiet = true;
    } else if (!arg.empty() && arg[0] == '-') {
      return bad("unknown option '" + arg + "'");
    } else if (o.file.empty()) {
      o.file = arg;
    } else {
      return bad("only one scenario file, got '" + o.file + "' and '" + arg + "'");
    }
  }
  if (o.file.empty()) return bad("no scenario file given");
  return -1;
}

// DIR/log.csv, DIR/summary.json and DIR/timing.json; 0 when written, else 1 (with a message).
int writeOutputs(const std::string& out, const Scenario& sc, const ClosedLoopResult& result) {
  if (!makeDirs(out)) {
    std::cerr << "pioneer_tracking_run: cannot create " << out << ": " << std::strerror(errno)
              << "\n";
    return 1;
  }
  std::ofstream csv(out + "/log.csv");
  writeRunCsv(csv, result);
  std::ofstream js(out + "/summary.json");
  writeRunSummaryJson(js, sc, result);
  std::ofstream tj(out + "/timing.json");  // wall-clock: the one output that is not deterministic
  writeRunTimingJson(tj, sc, result);
  csv.close();
  js.close();
  tj.close();
  if (!csv || !js || !tj) {
    std::cerr << "pioneer_tracking_run: could not write " << out << "/log.csv or summary.json\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  const int args_status = parseArgs(argc, argv, o);
  if (args_status >= 0) return args_status;

  Scenario sc;
  try {
    sc = loadScenario(o.file, o.overrides, o.sets);
  } catch (const ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  const std::string out = o.out.empty() ? "results/run/" + sc.name : o.out;

  ClosedLoopResult result;
  try {
    const auto controller = makeController(sc.controller);
    result = runClosedLoop(*sc.trajectory, *controller, sc.closedLoopConfig());
  } catch (const InvalidParameter& e) {  // validated by the loader; kept as a last line of defence
    std::cerr << o.file << ": " << e.what() << "\n";
    return 2;
  }
  const int write_status = writeOutputs(out, sc, result);
  if (write_status != 0) return write_status;
  if (!o.quiet) std::cout << runSummaryLine(sc, result) << " -> " << out << "/\n";
  return 0;
}
