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
