// config/simulator.yaml is generated from simulator_node's parameter table (one source of truth):
// it must be current, name every parameter, and load as a parameter file.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "pioneer_tracking/ros/simulator_node.hpp"

using namespace pioneer_tracking;

TEST(SimulatorYaml, CommittedFileIsCurrent) {
  std::ifstream f(std::string(PT_SOURCE_DIR) + "/config/simulator.yaml");
  ASSERT_TRUE(f);
  std::stringstream b;
  b << f.rdbuf();
  EXPECT_EQ(b.str(), simulatorParamsYaml()) << "regenerate: rosrun pioneer_tracking simulator_node "
                                               "--print-params > config/simulator.yaml";
}

TEST(SimulatorYaml, EveryParameterIsThereWithItsDefault) {
  const std::string y = simulatorParamsYaml();
  const YAML::Node doc = YAML::Load(y);
  ASSERT_TRUE(doc.IsMap());
  const SimulatorNodeParams def;
  size_t set = 0;
  for (const auto& s : simulatorNodeParams()) {
    if (s.kind == SimulatorParamSpec::Kind::kDocOnly) {
      // documented, commented out: loading the file must not set it
      EXPECT_NE(y.find("\n# " + s.name + ": "), std::string::npos) << s.name;
      EXPECT_FALSE(doc[s.name]) << s.name;
      continue;
    }
    ++set;
    ASSERT_TRUE(doc[s.name]) << s.name;
    if (s.number) {
      EXPECT_EQ(doc[s.name].as<double>(), def.*s.number) << s.name;
    }
    if (s.integer) {
      EXPECT_EQ(doc[s.name].as<int>(), def.*s.integer) << s.name;
    }
    if (s.text) {
      EXPECT_EQ(doc[s.name].as<std::string>(), def.*s.text) << s.name;
    }
    if (s.list) {
      EXPECT_EQ(doc[s.name].as<std::vector<std::string>>(), def.*s.list) << s.name;
    }
  }
  EXPECT_EQ(doc.size(), set);
}

TEST(SimulatorYaml, DefaultsPassTheirOwnRules) {
  const SimulatorNodeParams def;
  for (const auto& s : simulatorNodeParams()) {
    if (s.fits) {
      EXPECT_TRUE(s.fits(def)) << s.name;
    }
    if (s.kind == SimulatorParamSpec::Kind::kNames) continue;  // its text is also for its type
    EXPECT_EQ(s.fits == nullptr, s.allowed.empty())
        << s.name << ": a rule needs its text and the text its rule";
  }
}

TEST(SimulatorYaml, RobotNamesAreOneSegment) {
  EXPECT_TRUE(validRobotName("robot_0"));
  EXPECT_TRUE(validRobotName("r"));
  EXPECT_FALSE(validRobotName(""));
  EXPECT_FALSE(validRobotName("0robot"));
  EXPECT_FALSE(validRobotName("a/b"));
  EXPECT_FALSE(validRobotName("_a"));
}
