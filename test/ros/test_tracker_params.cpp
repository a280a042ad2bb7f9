// config/tracker.yaml is generated from the parameter tables (one source of truth): it must be
// current, and it must name every parameter of the tables.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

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
