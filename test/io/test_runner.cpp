// The headless runner: determinism, exit codes, the ideal loop on the paper's circle, and the
// realism profile's noise and latency as configured — all measured from what the runner writes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "pioneer_tracking/io/run_output.hpp"
#include "pioneer_tracking/io/scenario_loader.hpp"

using namespace pioneer_tracking;

namespace {

std::string scenarioPath(const std::string& name) {
  return std::string(PT_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml";
}

std::string readFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream b;
  b << f.rdbuf();
  return b.str();
}

std::string runToCsv(const Scenario& sc) {
  LinearAlgebraController c(sc.controller);
  const ClosedLoopResult r = runClosedLoop(*sc.trajectory, c, sc.closedLoopConfig());
  std::ostringstream os;
  writeRunCsv(os, r);
  return os.str();
}

// The CSV as columns by name.
std::map<std::string, std::vector<double>> parseCsv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    size_t i = 0;
    for (std::string c; std::getline(ls, c, ','); ++i) cols[names.at(i)].push_back(std::stod(c));
  }
  return cols;
}

int runBinary(const std::string& args, const std::string& stderr_file) {
  const std::string cmd =
      std::string(PT_RUN_BINARY) + " " + args + " > /dev/null 2> " + stderr_file;
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(Runner, SameSeedSameCsvDifferentSeedDifferentCsv) {
  ScenarioOverrides ov;
  ov.profile = "lab";
  ov.has_seed = true;
  ov.seed = 3;
  const Scenario a = loadScenario(scenarioPath("eight"), ov);
  const std::string csv1 = runToCsv(a);
  const std::string csv2 = runToCsv(a);
  EXPECT_EQ(csv1, csv2);
  ov.seed = 4;
  EXPECT_NE(csv1, runToCsv(loadScenario(scenarioPath("eight"), ov)));
}

TEST(Runner, BinaryIsDeterministicBitForBit) {
  const std::string dir = ::testing::TempDir();
  const std::string args = scenarioPath("circle") + " --profile lab --plant laser --seed 11 --out ";
  ASSERT_EQ(runBinary(args + dir + "/run1", dir + "/err1"), 0) << readFile(dir + "/err1");
  ASSERT_EQ(runBinary(args + dir + "/run2", dir + "/err2"), 0) << readFile(dir + "/err2");
  const std::string c1 = readFile(dir + "/run1/log.csv");
  EXPECT_GT(c1.size(), 10000u);
  EXPECT_EQ(c1, readFile(dir + "/run2/log.csv"));
  const std::string j1 = readFile(dir + "/run1/summary.json");
  EXPECT_NE(j1.find("\"max_error_m\""), std::string::npos);
  EXPECT_NE(j1.find("\"plant\": \"laser\""), std::string::npos);
  EXPECT_NE(j1.find("\"seed\": 11"), std::string::npos);
  EXPECT_EQ(j1, readFile(dir + "/run2/summary.json"));
}

TEST(Runner, MalformedScenarioExitsTwoWithOneLine) {
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream f(dir + "/bad.yaml");
    f << "trajectory: {type: circle}\ncontroller: {k_x: 1.5}\n";
  }
  EXPECT_EQ(runBinary(dir + "/bad.yaml --out " + dir + "/badrun", dir + "/bad.err"), 2);
  const std::string err = readFile(dir + "/bad.err");
  EXPECT_EQ(err, dir + "/bad.yaml:2: controller.k_x: 1.5 is out of range: allowed (0, 1)\n");
  EXPECT_EQ(runBinary(dir + "/missing.yaml", dir + "/miss.err"), 2);
  EXPECT_EQ(runBinary(scenarioPath("circle") + " --profile field", dir + "/arg.err"), 2);
  EXPECT_NE(readFile(dir + "/arg.err").find("--profile must be one of ideal, lab, lab_jitter"),
            std::string::npos);
  EXPECT_EQ(runBinary(scenarioPath("circle") + " --seed -3", dir + "/seed.err"), 2);
}

// Independent check of the loop: the paper preset, ideal profile, nominal plant, stays below
// 15 mm on the paper's circle after reaching it (its steady state is ≈ 11 mm: eq. (15) uses
// the heading at the start of the period, a bias that feedback turns into a steady error).
TEST(Runner, IdealCirclePaperPresetBelow15mm) {
  ScenarioOverrides ov;
  ov.profile = "ideal";
  ov.plant = "nominal";
  ov.preset = "paper";
  const Scenario sc = loadScenario(scenarioPath("circle"), ov);
  LinearAlgebraController c(sc.controller);
  const ClosedLoopResult r = runClosedLoop(*sc.trajectory, c, sc.closedLoopConfig());
  ASSERT_TRUE(r.summary.reached);
  EXPECT_LT(r.summary.max_error, 0.015);
  EXPECT_GT(r.summary.max_error, 0.005);  // the one-sample delay leaves a real lag
  RecordProperty("max_error_mm", std::to_string(1000.0 * r.summary.max_error));
}

// The lab profile's noise, measured from the CSV log (measured minus true), has the configured
// σ: with N ≈ 2000 samples the standard error of a σ estimate is σ/√(2N) ≈ 1.6 %, so ±8 %
// (5 standard errors) would fail for a wrong σ and not by chance. The latency is exactly one
// sample: the applied command is the previous sample's computed one.
TEST(Runner, LabProfileNoiseHasConfiguredSigmaAndLatency) {
  ScenarioOverrides ov;
  ov.profile = "lab";
  ov.has_seed = true;
  ov.seed = 21;
  Scenario sc = loadScenario(scenarioPath("circle"), ov);
  sc.duration = 200.0;  // past the trajectory's end: samples still logged (robot at rest)
  const auto cols = parseCsv(runToCsv(sc));
  const ProfileParams lab = ProfileParams::lab();
  auto check = [&](const std::string& meas, const std::string& truth, double sigma) {
    const auto& m = cols.at(meas);
    const auto& t = cols.at(truth);
    ASSERT_EQ(m.size(), t.size());
    const double n = static_cast<double>(m.size());
    double sum = 0, sum2 = 0;
    for (size_t i = 0; i < m.size(); ++i) {
      const double d = m[i] - t[i];
      sum += d;
      sum2 += d * d;
    }
    const double mean = sum / n;
    const double sd = std::sqrt(sum2 / n - mean * mean);
    EXPECT_NEAR(sd, sigma, 0.08 * sigma) << meas;
    EXPECT_NEAR(mean, 0.0, 5.0 * sigma / std::sqrt(n)) << meas;
    RecordProperty("sigma_" + meas, std::to_string(sd));
  };
  ASSERT_GT(cols.at("t").size(), 1900u);
  // The CSV keeps 10 significant digits: rounding adds < 1e-10 m, negligible against σ.
  check("x_meas", "x", lab.position_noise);
  check("y_meas", "y", lab.position_noise);
  check("u_meas", "u", lab.velocity_noise);
  check("omega_meas", "omega", lab.angular_velocity_noise);
  const auto& psi_m = cols.at("psi_meas");
  const auto& psi = cols.at("psi");
  for (size_t i = 0; i < psi.size(); ++i) ASSERT_EQ(psi_m[i], psi[i]);  // heading_noise 0 in lab
  const auto& uc = cols.at("u_c");
  const auto& ua = cols.at("u_applied");
  EXPECT_EQ(ua[0], 0.0);
  for (size_t i = 1; i < uc.size(); ++i) ASSERT_EQ(ua[i], uc[i - 1]) << i;
}

// The ideal profile adds nothing: measured == true, applied == computed.
TEST(Runner, IdealProfileIsExact) {
  const Scenario sc = loadScenario(scenarioPath("eight"));
  const auto cols = parseCsv(runToCsv(sc));
  for (const char* c : {"x", "y", "psi", "u", "omega"}) {
    EXPECT_EQ(cols.at(c), cols.at(std::string(c) + "_meas")) << c;
  }
  EXPECT_EQ(cols.at("u_c"), cols.at("u_applied"));
}

// The runner with a world: a line straight into a wall is a collision at fault, recorded in the
// summary, and the laser's nearest return (logged per sample) shrinks to the wall's distance.
TEST(Runner, WorldAndLaserInTheHeadlessRun) {
  const Scenario sc = parseScenario(R"(
trajectory: {type: line, start: [0.2, 0.0], end: [4.0, 0.0], speed: 0.3}
avoidance: {enabled: false}   # nothing stops it: the collision is the point
world:
  obstacles:
    - {name: wall, type: segment, points: [[2.0, -1.0], [2.0, 1.0]]}
)",
                                    "wall.yaml", ".");
  LinearAlgebraController c(sc.controller);
  const ClosedLoopResult r = runClosedLoop(*sc.trajectory, c, sc.closedLoopConfig());
  ASSERT_FALSE(r.collisions.empty());
  EXPECT_EQ(r.collisions[0].obstacle, "wall");
  EXPECT_TRUE(r.collisions[0].robot_at_fault);
  // The controlled point starts at the origin, so the axle is at -0.2 m and the laser at -0.18 m
  // (laser noise sigma 5 mm).
  EXPECT_NEAR(r.log.front().min_range, 2.0 - (-0.2 + 0.02), 0.03);
  EXPECT_LT(r.log.back().min_range, 0.3);
  // The bumper put it back to its last free pose: within one RK4 sub-step (≤ 6 cm/s · 0.01 s…) of
  // the wall, well under 2 cm.
  EXPECT_LT(r.min_clearance, 0.02);
  EXPECT_GE(r.min_clearance, 0.0);
  std::ostringstream js;
  writeRunSummaryJson(js, sc, r);
  EXPECT_NE(js.str().find("\"collisions_robot_at_fault\": 1"), std::string::npos) << js.str();
  EXPECT_NE(js.str().find("\"min_clearance_m\": "), std::string::npos) << js.str();
}

// The paper's V (Fig. 10) under the lab profile, ten seeds: every run gets out of the V and to
// the line's end without touching it. (The limit-cycle guard once took the field's saturated
// swings inside the V for the law hunting the path, halved θ1 and θ2, and the robot stayed in the
// V until it touched an arm: seed 7.)
TEST(Runner, LabVShapeEverySeedArrivesWithoutContact) {
  const std::string dir = ::testing::TempDir() + "/pt_vshape";
  for (int seed = 1; seed <= 10; ++seed) {
    const std::string out = dir + "/" + std::to_string(seed);
    ASSERT_EQ(runBinary(scenarioPath("vshape") + " --profile lab --seed " + std::to_string(seed) +
                            " --out " + out + " --quiet",
                        dir + ".err"),
              0)
        << readFile(dir + ".err");
    const std::string js = readFile(out + "/summary.json");
    EXPECT_NE(js.find("\"collisions\": 0,"), std::string::npos) << "seed " << seed;
    EXPECT_NE(js.find("\"limit_cycle_guard_tripped\": false"), std::string::npos)
        << "seed " << seed;
    const auto at = js.find("\"final_distance_to_end_m\": ");
    ASSERT_NE(at, std::string::npos);
    EXPECT_LT(std::stod(js.substr(at + 27)), 0.05) << "seed " << seed;
  }
}
