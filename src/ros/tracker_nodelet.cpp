#include "pioneer_tracking/ros/tracker_nodelet.hpp"

#include <pluginlib/class_list_macros.hpp>

namespace pioneer_tracking {

TrackerNodelet::~TrackerNodelet() {
  if (tracker_) tracker_->publishZero();
}

void TrackerNodelet::onInit() {
  tracker_ = std::make_unique<Tracker>();
  try {
    if (!tracker_->init(getNodeHandle(), getPrivateNodeHandle())) {
      tracker_.reset();  // inert: nothing is published (the manager keeps running)
    }
  } catch (const std::exception& e) {
    NODELET_FATAL("tracker: %s", e.what());
    tracker_.reset();
  }
}

}  // namespace pioneer_tracking

PLUGINLIB_EXPORT_CLASS(pioneer_tracking::TrackerNodelet, nodelet::Nodelet)
