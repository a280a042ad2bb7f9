// tracker_node: the linear-algebra trajectory tracker for the Pioneer 3-DX behind RosAria.
//   rosrun pioneer_tracking tracker_node [--print-params]
// See include/pioneer_tracking/ros/tracker.hpp and the README ("tracker_node").
#include <ros/ros.h>
#include <signal.h>

#include <cstring>
#include <iostream>

#include "pioneer_tracking/ros/tracker.hpp"

namespace {
pioneer_tracking::Tracker* g_tracker = nullptr;

// On Ctrl-C / SIGTERM: send zero before the connections close.
void onSignal(int) {
  if (g_tracker) g_tracker->publishZero();
  ros::shutdown();
}
}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--print-params") == 0) {
      std::cout << pioneer_tracking::trackerParamsYaml();
      return 0;
    }
    if (std::strcmp(argv[i], "--print-cfg") == 0 && i + 1 < argc) {
      std::cout << pioneer_tracking::dynamicReconfigureCfg(argv[i + 1]);
      return 0;
    }
  }
  ros::init(argc, argv, "tracker", ros::init_options::NoSigintHandler);
  pioneer_tracking::Tracker tracker;
  try {
    if (!tracker.init(ros::NodeHandle(), ros::NodeHandle("~"))) return 1;
  } catch (const std::exception& e) {
    ROS_FATAL("tracker: %s", e.what());
    return 1;
  }
  g_tracker = &tracker;
  signal(SIGINT, onSignal);
  signal(SIGTERM, onSignal);
  ros::spin();
  g_tracker = nullptr;
  return 0;
}
