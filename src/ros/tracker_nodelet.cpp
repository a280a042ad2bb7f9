// The tracker as a nodelet (pioneer_tracking/TrackerNodelet), so it can share a process with a
// driver: the same Tracker class as tracker_node.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include <memory>

#include "pioneer_tracking/ros/tracker.hpp"

namespace pioneer_tracking {

class TrackerNodelet : public nodelet::Nodelet {
 public:
  ~TrackerNodelet() override {
    if (tracker_) tracker_->publishZero();
  }

 private:
  void onInit() override {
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
  std::unique_ptr<Tracker> tracker_;
};

}  // namespace pioneer_tracking

PLUGINLIB_EXPORT_CLASS(pioneer_tracking::TrackerNodelet, nodelet::Nodelet)
