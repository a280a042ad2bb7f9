// The calibration file (io/calibration_file.hpp): what calibrate_node writes reads back the same;
// a file that cannot be used says why in one line; config/calibrate.yaml is current.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "pioneer_tracking/io/calibration_file.hpp"

using namespace pioneer_tracking;

namespace {

std::string writeTemp(const std::string& text) {
  char name[] = "/tmp/pt_calibration_XXXXXX";
  const int fd = mkstemp(name);
  if (fd >= 0) close(fd);
  std::ofstream(name) << text;
  return name;
}

// The one-line error of loading `text`, without the file name ("" when it loads).
std::string error(const std::string& text) {
  const std::string path = writeTemp(text);
  std::string e;
  try {
    loadCalibrationFile(path);
  } catch (const CalibrationFileError& x) {
    e = x.what();
    EXPECT_EQ(e.rfind(path, 0), 0u) << e;  // it names the file
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    e = e.substr(path.size());
  }
  std::remove(path.c_str());
  return e;
}

const char* kGood =
    "controller:\n  latency: 0.3\n  latency_max: 0.3\n  model:\n    theta1: 0.1\n    theta2: "
    "0.11\n    theta3: -0.001\n    theta4: 0.99\n    theta5: -0.003\n    theta6: 1.09\n"
    "calibration:\n  latency_samples: 3\n  period: 0.1\n  trusted: true\n  summary: \"s\"\n"
    "  written: \"2026-12-17T04:00:00Z\"\n";

}  // namespace

TEST(CalibrationFile, WrittenResultReadsBackAndApplies) {
  CalibrationResult r;
  r.trusted = true;
  r.latency = 4;
  r.latency_clear = true;
  r.estimate.physical = true;
  r.estimate.theta = Theta::loaded();
  r.estimate.fitted = Theta::loaded();
  const std::string path = writeTemp(calibrationYaml(r, 0.1, "a test", "2026-12-17T04:00:00Z"));
  const CalibrationFile f = loadCalibrationFile(path);
  std::remove(path.c_str());
  EXPECT_NEAR(f.theta.theta1, Theta::loaded().theta1, 1e-5 * Theta::loaded().theta1);
  EXPECT_NEAR(f.theta.theta6, Theta::loaded().theta6, 1e-5 * Theta::loaded().theta6);
  EXPECT_NEAR(f.latency, 0.4, 1e-12);
  EXPECT_EQ(f.latency_samples, 4);
  EXPECT_EQ(f.written, "2026-12-17T04:00:00Z");
  // Applied: θ and the latency, and latency_max (0.3 by default) raised to hold it.
  ControllerParams cp = ControllerParams::defaults();
  f.applyTo(cp);
  EXPECT_EQ(cp.model.theta.theta1, f.theta.theta1);
  EXPECT_EQ(cp.latency, f.latency);
  EXPECT_GE(cp.latency_max, f.latency);
  EXPECT_TRUE(cp.estimate_latency);  // the estimator stays on, starting from the calibration
  EXPECT_TRUE(cp.validate().empty());
}

TEST(CalibrationFile, AFileThatCannotBeUsedSaysWhyInOneLine) {
  EXPECT_EQ(error(kGood), "");
  EXPECT_EQ(error("controller: [1, 2\n").rfind(":", 0), 0u);  // not YAML (a line number)
  EXPECT_NE(error("- 1\n- 2\n").find("not a calibration file"), std::string::npos);
  EXPECT_NE(error(std::string(kGood) + "extra: 1\n").find("extra: unknown key"), std::string::npos);
  std::string s = kGood;
  EXPECT_NE(
      error(s.replace(s.find("theta1: 0.1"), 11, "theta1: -1")).find("controller.model.theta1"),
      std::string::npos);
  s = kGood;
  EXPECT_NE(error(s.replace(s.find("latency: 0.3"), 12, "latency: 2")).find("controller.latency"),
            std::string::npos);
  s = kGood;
  EXPECT_NE(error(s.replace(s.find("    theta6: 1.09\n"), 17, "")).find("theta6: missing"),
            std::string::npos);
  s = kGood;
  EXPECT_NE(error(s.replace(s.find("trusted: true"), 13, "trusted: false")).find("not trusted"),
            std::string::npos);
  EXPECT_THROW(loadCalibrationFile("/nonexistent/calibration.yaml"), CalibrationFileError);
}

TEST(CalibrationFile, CalibrateYamlIsCurrent) {
  std::ifstream f(std::string(PT_SOURCE_DIR) + "/config/calibrate.yaml");
  std::stringstream text;
  text << f.rdbuf();
  EXPECT_EQ(text.str(), calibrateParamsYaml())
      << "regenerate: rosrun pioneer_tracking calibrate_node --print-params > "
         "config/calibrate.yaml";
}
