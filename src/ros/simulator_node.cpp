// simulator_node's entry point (the node: include/pioneer_tracking/ros/simulator_node.hpp).
//   rosrun pioneer_tracking simulator_node [--print-params]
// --print-params writes config/simulator.yaml (every parameter, its default and meaning) to
// stdout.
#include <cstring>
#include <iostream>

#include "pioneer_tracking/ros/simulator_node.hpp"

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--print-params") == 0) {
      std::cout << pioneer_tracking::simulatorParamsYaml();
      return 0;
    }
  }
  ros::init(argc, argv, "simulator_node");
  try {
    pioneer_tracking::SimulatorNode node;
    if (!node.init()) return 1;
    node.run();
  } catch (const std::exception& e) {
    ROS_FATAL("simulator_node: %s", e.what());
    return 1;
  }
  return 0;
}
