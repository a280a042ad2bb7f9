// config/tracker.yaml is generated from the parameter tables (one source of truth): it must be
// current, and it must name every parameter of the tables.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "pioneer_tracking/core/param_text.hpp"
#include "pioneer_tracking/ros/param_reader.hpp"
#include "pioneer_tracking/ros/reconfigure.hpp"
#include "pioneer_tracking/ros/tracker.hpp"

using namespace pioneer_tracking;

TEST(TrackerYaml, CommittedFileIsCurrent) {
  std::ifstream f(std::string(PT_SOURCE_DIR) + "/config/tracker.yaml");
  ASSERT_TRUE(f);
  std::stringstream b;
  b << f.rdbuf();
  EXPECT_EQ(b.str(), trackerParamsYaml())
      << "regenerate: rosrun pioneer_tracking tracker_node --print-params > config/tracker.yaml";
}

TEST(TrackerYaml, EveryTableParameterIsThere) {
  const std::string y = trackerParamsYaml();
  for (const auto& p : TrackerParams::params()) {
    EXPECT_NE(y.find("\n" + p.name + ": "), std::string::npos) << p.name;
  }
  for (const auto& p : ControllerParams::params()) {
    const std::string leaf = p.name.substr(p.name.find('/') + 1);
    EXPECT_NE(y.find(" " + leaf + ": "), std::string::npos) << p.name;
  }
}

// cfg/Controller.cfg, cfg/Safety.cfg and cfg/Avoidance.cfg are generated from the same tables.
TEST(TrackerYaml, DynamicReconfigureFilesAreCurrent) {
  for (const char* which : {"Controller", "Safety", "Avoidance"}) {
    std::ifstream f(std::string(PT_SOURCE_DIR) + "/cfg/" + which + ".cfg");
    ASSERT_TRUE(f) << which;
    std::stringstream b;
    b << f.rdbuf();
    EXPECT_EQ(b.str(), dynamicReconfigureCfg(which))
        << "regenerate: tracker_node --print-cfg " << which << " > cfg/" << which << ".cfg";
  }
  // The live parameters have the names, defaults and ranges of tracker.yaml's tables.
  const std::string c = dynamicReconfigureCfg("Controller");
  EXPECT_NE(c.find("gen.add(\"k_x\", double_t, 0, "), std::string::npos);
  EXPECT_NE(c.find(", 0.9, 0, 1)"), std::string::npos);
  EXPECT_NE(c.find("gen.add(\"u_max\", double_t, 0, "), std::string::npos);
  EXPECT_NE(c.find(", 0.6, 0, 2.2)"), std::string::npos);
}

// A relative scenario_file:= names a file where roslaunch was started ($PWD), not in ROS_HOME
// where the nodes run.
TEST(UserPath, RelativeIsFoundFromWhereRoslaunchWasStarted) {
  const std::string dir = ::testing::TempDir() + "/pt_user_path";
  ASSERT_EQ(std::system(("mkdir -p '" + dir + "/launched_here' '" + dir + "/ros_home'").c_str()),
            0);
  { std::ofstream(dir + "/launched_here/my.yaml") << "name: x\n"; }
  char cwd[4096];
  ASSERT_NE(getcwd(cwd, sizeof(cwd)), nullptr);
  const char* old_pwd = std::getenv("PWD");
  const std::string restore = old_pwd ? old_pwd : "";
  ASSERT_EQ(chdir((dir + "/ros_home").c_str()), 0);
  setenv("PWD", (dir + "/launched_here").c_str(), 1);
  std::string note;
  EXPECT_EQ(pioneer_tracking::resolveUserPath("my.yaml", note), dir + "/launched_here/my.yaml");
  EXPECT_EQ(note, "");
  EXPECT_EQ(pioneer_tracking::resolveUserPath("/abs/x.yaml", note), "/abs/x.yaml");
  EXPECT_EQ(pioneer_tracking::resolveUserPath("missing.yaml", note), "missing.yaml");
  EXPECT_NE(note.find("$PWD " + dir + "/launched_here"), std::string::npos) << note;
  ASSERT_EQ(chdir(cwd), 0);
  setenv("PWD", restore.c_str(), 1);
}

// Every live name is an entry of its table, and a Config carries the values both ways: what the
// server reports is what the core has.
TEST(TrackerReconfigure, LiveValuesRoundTripThroughTheConfig) {
  ControllerParams cp = ControllerParams::defaults();
  for (const auto& name : liveParams(&cp).names)
    EXPECT_NE(findParam(ControllerParams::params(), name), nullptr) << name;
  cp.k_x = 0.55;
  cp.u_max = 0.31;
  cp.allow_reverse = !cp.allow_reverse;
  cp.method = TrackingMethod::kKanayama;
  const auto cfg = toConfig<pioneer_tracking::ControllerConfig>(cp);
  EXPECT_DOUBLE_EQ(cfg.k_x, 0.55);
  EXPECT_EQ(cfg.allow_reverse, cp.allow_reverse);
  EXPECT_EQ(cfg.method, static_cast<int>(TrackingMethod::kKanayama));
  const ControllerParams back = applied(cfg, ControllerParams::defaults());
  EXPECT_DOUBLE_EQ(back.k_x, 0.55);
  EXPECT_DOUBLE_EQ(back.u_max, 0.31);
  EXPECT_EQ(back.allow_reverse, cp.allow_reverse);
  EXPECT_EQ(back.method, TrackingMethod::kKanayama);
  // A value outside the live lists stays as it was.
  ControllerParams other = ControllerParams::defaults();
  other.period = 0.2;
  EXPECT_DOUBLE_EQ(applied(cfg, other).period, 0.2);
  TrackerParams tp;
  tp.stop_distance = 0.42;
  EXPECT_DOUBLE_EQ(
      applied(toConfig<pioneer_tracking::SafetyConfig>(tp), TrackerParams{}).stop_distance, 0.42);
}

// The one formatting of a table entry that tracker.yaml and the .cfg files are written with.
TEST(TrackerYaml, ParamTextOfEachKind) {
  const ControllerParams def = ControllerParams::defaults();
  const ParamText kx = paramText(*findParam(ControllerParams::params(), "k_x"), def);
  EXPECT_EQ(kx.value, "0.8");
  EXPECT_EQ(kx.range, "(0, 1)");
  EXPECT_EQ(kx.allowed, "range (0, 1)");
  EXPECT_EQ(kx.unit, "");
  const ParamText rev = paramText(*findParam(ControllerParams::params(), "allow_reverse"), def);
  EXPECT_EQ(rev.allowed, "bool");
  EXPECT_TRUE(rev.value == "true" || rev.value == "false") << rev.value;
  const ParamText m = paramText(*findParam(ControllerParams::params(), "method"), def);
  EXPECT_EQ(m.value, "linear_algebra");
  EXPECT_EQ(m.allowed.rfind("one of linear_algebra, kanayama", 0), 0u) << m.allowed;
  const ParamText u = paramText(*findParam(ControllerParams::params(), "u_max"), def);
  EXPECT_EQ(u.unit, "[m/s]");
}
